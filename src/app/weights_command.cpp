#include <cstdio>

#include "app/commands.h"
#include "app/output_file.h"
#include "app/rig_json.h"
#include "session/rig_source.h"

namespace app {

using session::load_source;

int run_weights(const WeightsArgs& args) {
  if (const std::string refused = refuse_input_overwrite(args.output, {args.source}); !refused.empty())
    return fail(refused);
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, args.candidates);
  std::vector<rig::VertexWeights> weights;
  weights.reserve(r.meshes.size());
  for (const rig::Mesh& m : r.meshes) weights.push_back(rig::compute_weights(args.scheme, m, candidates));
  std::string text = weights_json_text(r, args.scheme, args.candidates, weights);
  text += '\n';
  if (const std::string error = write_output(args.output, text, r.source_files); !error.empty()) return fail(error);
  return kExitOk;
}

}  // namespace app
