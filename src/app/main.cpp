// rigscope's command line: subcommands parsed with CLI11.

#include <cstdio>
#include <map>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/rig_source.h"

namespace {

const std::map<std::string, rig::Candidates> kCandidateNames = {{"bones", rig::Candidates::kBones},
                                                                {"all", rig::Candidates::kAllJoints}};
const std::map<std::string, rig::Scheme> kSchemeNames = {{"authored", rig::Scheme::kAuthored},
                                                         {"nearest", rig::Scheme::kNearest},
                                                         {"two-bone", rig::Scheme::kTwoBone}};

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"rigscope: inspect skeletal rigs, their animation and their skinning weights"};
  cli.require_subcommand(0, 1);

  app::InspectArgs inspect;
  inspect.source = app::kDefaultSource;
  CLI::App* inspect_cmd = cli.add_subcommand("inspect", "Print meshes, joints, clips, weight statistics and warnings");
  inspect_cmd->add_option("FILE", inspect.source, "Model file, or demo:arm / demo:mannequin")
      ->capture_default_str();
  inspect_cmd->add_flag("--json", inspect.json, "Print JSON instead of text");
  inspect_cmd->add_option("--candidates", inspect.candidates, "Joints the computed schemes may bind to")
      ->transform(CLI::CheckedTransformer(kCandidateNames, CLI::ignore_case))
      ->default_str("bones");

  app::WeightsArgs weights;
  weights.source = app::kDefaultSource;
  CLI::App* weights_cmd = cli.add_subcommand("weights", "Write every vertex's weights under one scheme as JSON");
  weights_cmd->add_option("FILE", weights.source, "Model file, or demo:arm / demo:mannequin")->capture_default_str();
  weights_cmd->add_option("--scheme", weights.scheme, "Weighting scheme")
      ->transform(CLI::CheckedTransformer(kSchemeNames, CLI::ignore_case))
      ->default_str("two-bone");
  weights_cmd->add_option("--candidates", weights.candidates, "Joints the computed schemes may bind to")
      ->transform(CLI::CheckedTransformer(kCandidateNames, CLI::ignore_case))
      ->default_str("bones");
  weights_cmd->add_option("--output,-o", weights.output, "JSON file to write")->required();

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

  if (*weights_cmd) return app::run_weights(weights);
  // Without a subcommand rigscope inspects; the editor takes this place once it exists.
  return app::run_inspect(inspect);
}
