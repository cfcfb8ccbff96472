// rigscope's command line: subcommands parsed with CLI11.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/editor.h"
#include "app/temp_files.h"
#include "session/rig_source.h"
#include "session/size_limits.h"

namespace {

const std::map<std::string, rig::Candidates> kCandidateNames = {{"bones", rig::Candidates::kBones},
                                                                {"all", rig::Candidates::kAllJoints}};
const std::map<std::string, rig::Scheme> kSchemeNames = {
    {"authored", rig::Scheme::kAuthored}, {"nearest", rig::Scheme::kNearest}, {"two-bone", rig::Scheme::kTwoBone}};

const std::map<std::string, render::ViewMode> kViewNames = {{"shaded", render::ViewMode::kShaded},
                                                            {"heatmap", render::ViewMode::kHeatmap},
                                                            {"dominant", render::ViewMode::kDominant},
                                                            {"influences", render::ViewMode::kInfluences},
                                                            {"weight-sum", render::ViewMode::kWeightSum}};
const std::map<std::string, session::CameraView> kCameraNames = {{"three-quarter", session::CameraView::kThreeQuarter},
                                                                 {"front", session::CameraView::kFront},
                                                                 {"side", session::CameraView::kSide},
                                                                 {"top", session::CameraView::kTop}};

// Accepts the names in `names` (any case) and stores their values. --help and the error for any
// other word list the names alone: CLI11's own text would print the enum values, single bytes, as
// characters (a 0 cut its message short).
template <class T>
CLI::Validator one_of(const std::map<std::string, T>& names) {
  std::string shown;
  for (const auto& entry : names) shown += (shown.empty() ? "" : ", ") + entry.first;
  shown = "{" + shown + "}";
  const CLI::Validator convert = CLI::CheckedTransformer(names, CLI::ignore_case);
  return CLI::Validator(
      [names, shown, convert](std::string& value) {
        std::string lower = value;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        return names.count(lower) ? convert(value) : "'" + value + "' is not one of " + shown;
      },
      shown);
}

// The options several subcommands share, defined once.
void add_source(CLI::App* cmd, std::string* source) {
  cmd->add_option("FILE", *source, "Model file, demo:arm / demo:mannequin / demo:tentacle, or synthetic:VxJ")
      ->capture_default_str();
}
void add_scheme(CLI::App* cmd, rig::Scheme* scheme, const char* default_name) {
  cmd->add_option("--scheme", *scheme, "Weighting scheme: authored, nearest or two-bone")
      ->transform(one_of(kSchemeNames))
      ->default_str(default_name);
}
void add_candidates(CLI::App* cmd, rig::Candidates* candidates) {
  cmd->add_option("--candidates", *candidates, "Joints the computed schemes may bind to: bones or all")
      ->transform(one_of(kCandidateNames))
      ->default_str("bones");
}

}  // namespace

int main(int argc, char** argv) {
  app::install_temp_file_cleanup();
  CLI::App cli{
      "rigscope: inspect skeletal rigs, their animation and their skinning weights.\n"
      "Without a subcommand it opens the editor on FILE (default demo:arm)."};
  cli.require_subcommand(0, 1);
  app::EditorArgs editor;
  editor.source = session::kDefaultSource;
  cli.add_option("FILE", editor.source, "Model file to open in the editor, or demo:arm / demo:mannequin")
      ->capture_default_str();
  cli.add_option("--frames", editor.frames, "Editor: exit after N frames (0: run until closed)")->capture_default_str();
  cli.add_option("--screenshot", editor.screenshot, "Editor, with --frames: save the last frame as a PNG");
  cli.add_option("--joint", editor.joint, "Editor: select this joint at start");
  cli.add_option("--scheme", editor.scheme, "Editor: weighting scheme at start")
      ->check(CLI::IsMember({"authored", "nearest", "two-bone"}))
      ->capture_default_str();
  cli.add_option("--view", editor.view, "Editor: view mode at start")
      ->check(CLI::IsMember({"shaded", "heatmap", "dominant", "influences", "weight-sum"}))
      ->capture_default_str();
  cli.add_flag("--play", editor.play, "Editor: start playing");
  cli.add_flag("!--no-bones", editor.bones, "Editor: start with the bone gizmos hidden");
  std::string window_size = "1400,900";
  cli.add_option("--window-size", window_size, "Editor: window size W,H in pixels")->capture_default_str();
  cli.add_flag("--timing", editor.timing, "Editor, with --frames: print frame timings (CPU part and whole frame)");

  app::InspectArgs inspect;
  inspect.source = session::kDefaultSource;
  CLI::App* inspect_cmd = cli.add_subcommand("inspect", "Print meshes, joints, clips, weight statistics and warnings");
  add_source(inspect_cmd, &inspect.source);
  inspect_cmd->add_flag("--json", inspect.json, "Print JSON instead of text");
  add_candidates(inspect_cmd, &inspect.candidates);

  app::WeightsArgs weights;
  weights.source = session::kDefaultSource;
  CLI::App* weights_cmd = cli.add_subcommand("weights", "Write every vertex's weights under one scheme as JSON");
  add_source(weights_cmd, &weights.source);
  add_scheme(weights_cmd, &weights.scheme, "two-bone");
  add_candidates(weights_cmd, &weights.candidates);
  weights_cmd->add_option("--output,-o", weights.output, "JSON file to write")->required();

  app::RenderArgs render;
  render.source = session::kDefaultSource;
  std::string resolution = "800,600";
  CLI::App* render_cmd =
      cli.add_subcommand("render", "Draw one frame offscreen and write a PNG (needs a display or xvfb-run)");
  add_source(render_cmd, &render.source);
  render_cmd->add_option("--output,-o", render.output, "PNG file to write")->required();
  render_cmd->add_option("--resolution", resolution, "Image size W,H in pixels")->capture_default_str();
  add_scheme(render_cmd, &render.scheme, "authored");
  add_candidates(render_cmd, &render.candidates);
  render_cmd->add_option("--view", render.view, "What the mesh colour shows")
      ->transform(one_of(kViewNames))
      ->default_str("shaded");
  render_cmd->add_option("--joint", render.joint, "Selected joint (by name): the heatmap's joint, highlighted bones");
  render_cmd->add_option("--animation-index", render.animation_index, "Clip to pose (0-based)")->capture_default_str();
  render_cmd->add_option("--animation-time", render.animation_time_s, "Time in the clip, seconds (clamped to the clip)")
      ->capture_default_str();
  render_cmd->add_flag("--bones", render.bones, "Draw bone gizmos");
  render_cmd->add_flag("--xray", render.xray, "Draw bones over the mesh");
  render_cmd->add_flag("--wireframe", render.wireframe, "Draw triangle edges over the mesh");
  render_cmd->add_flag("--bind-pose", render.bind_pose, "Draw the bind pose instead of the clip");
  render_cmd->add_flag("!--no-grid", render.grid, "Hide the ground grid");
  render_cmd->add_flag("!--show-zero-weight", render.dark_zero, "Heatmap: paint zero-weight vertices blue, not dark");
  render_cmd->add_option("--camera", render.camera, "Camera direction")
      ->transform(one_of(kCameraNames))
      ->default_str("three-quarter");

  app::ExportArgs exporting;
  exporting.source = session::kDefaultSource;
  CLI::App* export_cmd =
      cli.add_subcommand("export", "Write the rig through Assimp's exporters (glb, gltf, dae, fbx, assbin)");
  add_source(export_cmd, &exporting.source);
  export_cmd->add_option("--output,-o", exporting.output, "File to write")->required();
  export_cmd->add_option("--format", exporting.format, "Assimp export id (default: from the extension)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "rigscope: %s (see --help)\n", e.what());
    return app::kExitBadInput;
  }

  // Running out of memory anywhere in a command (on a worker of rig::parallel_for too, which
  // hands the exception back) is one line and exit 2, never an abort.
  try {
    if (*weights_cmd) return app::run_weights(weights);
    if (*export_cmd) return app::run_export(exporting);
    if (*render_cmd) {
      if (const std::string error =
              session::parse_image_size("--resolution", resolution, &render.width, &render.height);
          !error.empty()) {
        std::fprintf(stderr, "rigscope: %s\n", error.c_str());
        return app::kExitBadInput;
      }
      render.animation_index_set = render_cmd->count("--animation-index") > 0;
      return app::run_render(render);
    }
    if (*inspect_cmd) return app::run_inspect(inspect);
    if (const std::string error =
            session::parse_image_size("--window-size", window_size, &editor.width, &editor.height);
        !error.empty()) {
      std::fprintf(stderr, "rigscope: %s\n", error.c_str());
      return app::kExitBadInput;
    }
    return app::run_editor(editor);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "rigscope: needs more memory than is available\n");
    return app::kExitBadInput;
  }
}
