// rigscope's command line: subcommands parsed with CLI11. The names --scheme, --view and
// --skinning accept, and their --help text, come from the tables of rig/schemes.h,
// render/view_modes.h and rig/skinning_methods.h.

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
#include "render/view_modes.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"
#include "session/rig_source.h"
#include "session/size_limits.h"

namespace {

const std::map<std::string, rig::Candidates> kCandidateNames = {{"bones", rig::Candidates::kBones},
                                                                {"all", rig::Candidates::kAllJoints}};
const std::map<std::string, session::CameraView> kCameraNames = {{"three-quarter", session::CameraView::kThreeQuarter},
                                                                 {"front", session::CameraView::kFront},
                                                                 {"side", session::CameraView::kSide},
                                                                 {"top", session::CameraView::kTop}};

// The names of a table's rows and their ids.
template <class Row, size_t N>
auto names_of(const std::array<Row, N>& rows) {
  std::map<std::string, decltype(Row::id)> names;
  for (const Row& row : rows) names[row.name] = row.id;
  return names;
}

// "TOPIC: NAME (what it is), NAME (...)" for --help, in table order; `what` gives a row's text.
template <class Row, size_t N, class What>
std::string described(const char* topic, const std::array<Row, N>& rows, What what) {
  std::string out = std::string(topic) + ":";
  for (const Row& row : rows) out += std::string(&row == rows.data() ? " " : ", ") + row.name + " (" + what(row) + ")";
  return out;
}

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

// The options several subcommands share, defined once. `prefix` starts the help text ("Editor: ").
void add_source(CLI::App* cmd, std::string* source) {
  cmd->add_option("FILE", *source, "Model file, demo:arm / demo:mannequin / demo:tentacle, or synthetic:VxJ")
      ->capture_default_str();
}
void add_scheme(CLI::App* cmd, rig::Scheme* scheme, const std::string& prefix) {
  const std::string help =
      prefix + described("Weighting scheme", rig::schemes(), [](const rig::SchemeInfo& r) { return r.summary; });
  cmd->add_option("--scheme", *scheme, help)
      ->transform(one_of(names_of(rig::schemes())))
      ->default_str(rig::to_string(*scheme));
}
void add_view(CLI::App* cmd, render::ViewMode* view, const std::string& prefix) {
  const std::string help = prefix + described("What the mesh colour shows", render::view_modes(),
                                              [](const render::ViewModeInfo& r) { return r.label; });
  cmd->add_option("--view", *view, help)
      ->transform(one_of(names_of(render::view_modes())))
      ->default_str(render::to_string(*view));
}
void add_skinning(CLI::App* cmd, rig::SkinningMethod* method, const std::string& prefix) {
  const std::string help = prefix + described("Skinning method", rig::skinning_methods(),
                                              [](const rig::SkinningMethodInfo& r) { return r.summary; });
  cmd->add_option("--skinning", *method, help)
      ->transform(one_of(names_of(rig::skinning_methods())))
      ->default_str(rig::to_string(*method));
}
void add_candidates(CLI::App* cmd, rig::Candidates* candidates) {
  cmd->add_option("--candidates", *candidates, "Joints the computed schemes may bind to: bones or all")
      ->transform(one_of(kCandidateNames))
      ->default_str("bones");
}

// The solving schemes' settings (rig::SchemeSettings), each checked against its range.
void add_settings(CLI::App* cmd, rig::SchemeSettings* settings, const std::string& prefix) {
  cmd->add_option("--max-influences", settings->max_influences,
                  prefix + "heat and voxel: most influences kept per vertex (1-8)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--prune", settings->prune_below,
                  prefix + "heat and voxel: weights below this share of a vertex's sum are dropped (0-0.5)")
      ->check(CLI::Range(0.0f, 0.5f))
      ->capture_default_str();
  cmd->add_option("--voxel-resolution", settings->voxel_resolution,
                  prefix + "voxel: cells along the model's longest side (16-1024; 0 chooses from the model's size)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--voxel-smoothing", settings->voxel_smoothing,
                  prefix + "voxel: smoothing passes over the mesh's edges (0-16)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
}

// The editor's options, on the top-level command (no subcommand opens the editor).
void add_editor_options(CLI::App* cli, app::EditorArgs* editor, std::string* window_size) {
  editor->source = session::kDefaultSource;
  cli->add_option("FILE", editor->source,
                  "Model file to open in the editor, demo:arm / demo:mannequin / demo:tentacle, or synthetic:VxJ")
      ->capture_default_str();
  cli->add_option("--frames", editor->frames, "Editor: exit after N frames with the model loaded (0: run until closed)")
      ->capture_default_str();
  cli->add_option("--seconds", editor->seconds, "Editor: exit S seconds after the model is in (0: run until closed)")
      ->check(CLI::Range(0.0f, 86400.0f));
  cli->add_option("--screenshot", editor->screenshot, "Editor, with --frames: save the last frame as a PNG");
  cli->add_option("--script", editor->script, "Editor: replay this input script (docs/EDITOR.md), frame by frame");
  cli->add_option("--report", editor->report, "Editor, with --frames: write the editor's state at exit as JSON");
  cli->add_option("--joint", editor->joint, "Editor: select this joint at start");
  cli->add_option("--pose", editor->pose, "Editor: apply this hand pose JSON (docs/EDITOR.md) at start");
  add_scheme(cli, &editor->scheme, "Editor, at start: ");
  add_settings(cli, &editor->settings, "Editor, at start: ");
  add_view(cli, &editor->view, "Editor, at start: ");
  add_skinning(cli, &editor->skinning, "Editor, at start: ");
  cli->add_flag("--play", editor->play, "Editor: start playing");
  const std::map<std::string, app::EditorArgs::SkinningPath> paths = {{"cpu", app::EditorArgs::SkinningPath::kCpu},
                                                                      {"gpu", app::EditorArgs::SkinningPath::kGpu}};
  cli->add_option("--skinning-path", editor->skinning_path,
                  "Editor: skin in the vertex shader (gpu) or on the CPU with the SIMD kernels, uploading the posed "
                  "positions each frame (cpu)")
      ->transform(one_of(paths))
      ->default_str("gpu");
  cli->add_flag("!--no-bones", editor->bones, "Editor: start with the bone gizmos hidden");
  cli->add_option("--window-size", *window_size, "Editor: window size W,H in pixels")->capture_default_str();
  cli->add_flag("--timing", editor->timing, "Editor, with --frames: print frame timings (CPU part and whole frame)");
}

CLI::App* add_inspect_command(CLI::App* cli, app::InspectArgs* inspect) {
  inspect->source = session::kDefaultSource;
  CLI::App* cmd = cli->add_subcommand("inspect", "Print meshes, joints, clips, weight statistics and warnings");
  add_source(cmd, &inspect->source);
  cmd->add_flag("--json", inspect->json, "Print JSON instead of text");
  add_candidates(cmd, &inspect->candidates);
  cmd->add_flag("--solve", inspect->solve,
                "Also compute the solving schemes (heat, voxel), which can take seconds on a large mesh");
  return cmd;
}

CLI::App* add_weights_command(CLI::App* cli, app::WeightsArgs* weights) {
  weights->source = session::kDefaultSource;
  CLI::App* cmd = cli->add_subcommand("weights", "Write every vertex's weights under one scheme as JSON");
  add_source(cmd, &weights->source);
  add_scheme(cmd, &weights->scheme, "");
  add_candidates(cmd, &weights->candidates);
  add_settings(cmd, &weights->settings, "");
  cmd->add_option("--output,-o", weights->output, "JSON file to write")->required();
  return cmd;
}

CLI::App* add_render_command(CLI::App* cli, app::RenderArgs* render, std::string* resolution) {
  render->source = session::kDefaultSource;
  CLI::App* cmd =
      cli->add_subcommand("render", "Draw one frame offscreen and write a PNG (needs a display or xvfb-run)");
  add_source(cmd, &render->source);
  cmd->add_option("--output,-o", render->output, "PNG file to write")->required();
  cmd->add_option("--resolution", *resolution, "Image size W,H in pixels")->capture_default_str();
  add_scheme(cmd, &render->scheme, "");
  add_candidates(cmd, &render->candidates);
  add_settings(cmd, &render->settings, "");
  add_view(cmd, &render->view, "");
  add_skinning(cmd, &render->skinning, "");
  cmd->add_option("--joint", render->joint, "Selected joint (by name): the heatmap's joint, highlighted bones");
  cmd->add_option("--animation-index", render->animation_index, "Clip to pose (0-based)")->capture_default_str();
  cmd->add_option("--animation-time", render->animation_time_s, "Time in the clip, seconds (clamped to the clip)")
      ->capture_default_str();
  cmd->add_flag("--bones", render->bones, "Draw bone gizmos");
  cmd->add_flag("--xray", render->xray, "Draw bones over the mesh");
  cmd->add_flag("--wireframe", render->wireframe, "Draw triangle edges over the mesh");
  cmd->add_flag("--bind-pose", render->bind_pose, "Draw the bind pose instead of the clip");
  cmd->add_flag("!--no-grid", render->grid, "Hide the ground grid");
  cmd->add_flag("--dark-zero-weight", render->dark_zero, "Heatmap: paint zero-weight vertices dark, not blue");
  cmd->add_flag("--show-zero-weight", "Heatmap: paint zero-weight vertices blue (the default; kept for old scripts)");
  cmd->add_flag("--deforming-bones-only", render->deforming_only, "Bones: only the joints that weight a vertex");
  cmd->add_option("--pose", render->pose, "Hand pose JSON (docs/EDITOR.md): joint rotations on top of the clip");
  cmd->add_option("--camera", render->camera, "Camera direction")
      ->transform(one_of(kCameraNames))
      ->default_str("three-quarter");
  return cmd;
}

CLI::App* add_compare_command(CLI::App* cli, app::CompareArgs* compare) {
  compare->source = session::kDefaultSource;
  CLI::App* cmd = cli->add_subcommand(
      "compare", "Measure each computed scheme against the file's authored weights, and their 4 largest against all");
  add_source(cmd, &compare->source);
  std::map<std::string, std::string> names = {{"all", "all"}};
  for (const rig::SchemeInfo& row : rig::schemes()) names[row.name] = row.name;
  cmd->add_option("--scheme", compare->scheme,
                  described("Scheme to compare, or all (every computed one)", rig::schemes(),
                            [](const rig::SchemeInfo& r) { return r.summary; }))
      ->transform(one_of(names))
      ->default_str("all");
  add_candidates(cmd, &compare->candidates);
  add_settings(cmd, &compare->settings, "");
  cmd->add_flag("--json", compare->json, "Print JSON (docs/WEIGHTS.md) instead of text");
  return cmd;
}

CLI::App* add_export_command(CLI::App* cli, app::ExportArgs* exporting) {
  exporting->source = session::kDefaultSource;
  CLI::App* cmd =
      cli->add_subcommand("export", "Write the rig through Assimp's exporters (glb, gltf, dae, fbx, assbin)");
  add_source(cmd, &exporting->source);
  cmd->add_option("--output,-o", exporting->output, "File to write")->required();
  cmd->add_option("--format", exporting->format, "Assimp export id (default: from the extension)");
  add_scheme(cmd, &exporting->scheme, "Weights to write: ");
  add_candidates(cmd, &exporting->candidates);
  add_settings(cmd, &exporting->settings, "");
  return cmd;
}

// Parses "W,H" of `option` into `width` and `height`; prints the reason and returns false when
// it is not a valid size.
bool image_size(const char* option, const std::string& text, int* width, int* height) {
  const std::string error = session::parse_image_size(option, text, width, height);
  if (!error.empty()) std::fprintf(stderr, "rigscope: %s\n", error.c_str());
  return error.empty();
}

}  // namespace

int main(int argc, char** argv) {
  app::install_temp_file_cleanup();
  CLI::App cli{
      "rigscope: inspect skeletal rigs, their animation and their skinning weights.\n"
      "Without a subcommand it opens the editor on FILE (default demo:arm)."};
  cli.require_subcommand(0, 1);
  app::EditorArgs editor;
  std::string window_size = "1400,900", resolution = "800,600";
  add_editor_options(&cli, &editor, &window_size);
  app::InspectArgs inspect;
  CLI::App* inspect_cmd = add_inspect_command(&cli, &inspect);
  app::WeightsArgs weights;
  CLI::App* weights_cmd = add_weights_command(&cli, &weights);
  app::RenderArgs render;
  CLI::App* render_cmd = add_render_command(&cli, &render, &resolution);
  app::ExportArgs exporting;
  CLI::App* export_cmd = add_export_command(&cli, &exporting);
  app::CompareArgs compare;
  CLI::App* compare_cmd = add_compare_command(&cli, &compare);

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
    if (*compare_cmd) return app::run_compare(compare);
    if (*render_cmd) {
      if (!image_size("--resolution", resolution, &render.width, &render.height)) return app::kExitBadInput;
      render.animation_index_set = render_cmd->count("--animation-index") > 0;
      return app::run_render(render);
    }
    if (*inspect_cmd) return app::run_inspect(inspect);
    if (!image_size("--window-size", window_size, &editor.width, &editor.height)) return app::kExitBadInput;
    return app::run_editor(editor);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "rigscope: needs more memory than is available\n");
    return app::kExitBadInput;
  }
}
