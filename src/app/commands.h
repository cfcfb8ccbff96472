#pragma once
// The subcommands of the rigscope executable. Each returns the process exit code: 0 on success,
// 2 on bad input after printing one line "rigscope: ..." to stderr.

#include <string>

#include "render/view_modes.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"
#include "session/camera_view.h"

namespace app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

struct InspectArgs {
  std::string source;  // file path or demo:NAME
  bool json = false;
  rig::Candidates candidates = rig::Candidates::kBones;
  // Also compute the solving schemes (heat, voxel: seconds on a large mesh); without it their
  // rows say they were not computed.
  bool solve = false;
};

// `rigscope inspect`: prints the report of the rig as text or JSON to stdout.
int run_inspect(const InspectArgs& args);

struct WeightsArgs {
  std::string source;
  rig::Scheme scheme = rig::Scheme::kTwoBone;
  rig::Candidates candidates = rig::Candidates::kBones;
  rig::SchemeSettings settings;  // the solving schemes' (--max-influences, --prune, --voxel-*)
  std::string output;            // JSON file, "-" or a stream (see app/output_file.h); never one of the inputs
};

// `rigscope weights`: writes every vertex's weights under one scheme as JSON.
int run_weights(const WeightsArgs& args);

struct CompareArgs {
  std::string source;
  std::string scheme = "all";  // a row name of rig/schemes.h, or "all": every computed scheme
  rig::Candidates candidates = rig::Candidates::kBones;
  rig::SchemeSettings settings;
  bool json = false;
};

// `rigscope compare`: each scheme's weights measured against the file's authored weights (the
// figures of rig/weight_compare.h, over distinct bind positions) and the authored weights'
// 4 largest against all of them, as text or JSON (schema in docs/WEIGHTS.md) on stdout. A file
// without authored weights says so and gives each scheme's own statistics.
int run_compare(const CompareArgs& args);

struct RenderArgs {
  std::string source;
  std::string output;  // PNG file, "-" or a stream (see app/output_file.h); never one of the inputs
  int width = 800, height = 600;
  rig::Scheme scheme = rig::Scheme::kAuthored;
  rig::Candidates candidates = rig::Candidates::kBones;
  rig::SchemeSettings settings;
  render::ViewMode view = render::ViewMode::kShaded;
  rig::SkinningMethod skinning = rig::SkinningMethod::kLinearBlend;
  std::string joint;        // selected joint by name ("" = none; heatmaps need one)
  int animation_index = 0;  // clip to pose; ignored for a rig without clips unless set
  bool animation_index_set = false;
  float animation_time_s = 0.0f;
  bool bones = false, xray = false, wireframe = false, bind_pose = false, grid = true, dark_zero = false;
  bool deforming_only = false;  // bones: only the joints that weight a vertex
  std::string pose;             // a hand pose file (app/pose_file.h) applied on top of the clip; "" none
  session::CameraView camera = session::CameraView::kThreeQuarter;
};

// `rigscope render`: draws one frame offscreen through the editor's renderer and writes a PNG,
// then prints its path (nothing when the output is "-", standard output). Needs a display (xvfb-run works); without one
// it exits 2 with a reason.
int run_render(const RenderArgs& args);

struct ExportArgs {
  std::string source;
  std::string output;
  std::string format;  // Assimp export id; "" = from the output's extension
  // The weights written: the file's own (kAuthored), or a computed scheme's over `candidates`
  // under `settings` in their place (issue 14), the skeleton and clips kept.
  rig::Scheme scheme = rig::Scheme::kAuthored;
  rig::Candidates candidates = rig::Candidates::kBones;
  rig::SchemeSettings settings;
};

// `rigscope export`: writes the rig (joints, meshes with authored or computed weights, clips) through
// Assimp's exporters into memory, then every file of the format through app::write_output (all
// parts or none). Exit 2 with one line when the format is unknown, the output is one of the
// inputs, or the write fails.
int run_export(const ExportArgs& args);

// Prints "rigscope: cannot load 'SOURCE': REASON" to stderr and returns kExitBadInput.
int report_load_failure(const std::string& source, const std::string& reason);

// Prints "rigscope: MESSAGE" to stderr and returns kExitBadInput.
int fail(const std::string& message);

}  // namespace app
