#include <cstdio>

#include "app/atomic_file.h"
#include "app/commands.h"
#include "app/rig_json.h"
#include "app/rig_source.h"

namespace app {

int run_weights(const WeightsArgs& args) {
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, args.candidates);
  std::vector<rig::VertexWeights> weights;
  weights.reserve(r.meshes.size());
  for (const rig::Mesh& m : r.meshes) weights.push_back(rig::compute_weights(args.scheme, m, candidates));
  std::string text = weights_json_text(r, args.scheme, args.candidates, weights);
  text += '\n';
  const std::string error = write_file_atomically(args.output, text);
  if (!error.empty()) {
    std::fprintf(stderr, "rigscope: %s\n", error.c_str());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace app
