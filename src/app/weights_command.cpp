#include <cstdio>

#include "app/commands.h"
#include "app/output_file.h"
#include "app/progress_line.h"
#include "app/rig_json.h"
#include "session/rig_source.h"
#include "session/weight_set.h"

namespace app {

using session::load_source;

int run_weights(const WeightsArgs& args) {
  if (const std::string refused = refuse_input_overwrite(args.output, {args.source}); !refused.empty())
    return fail(refused);
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  const session::WeightSet set = compute_with_progress(r, {args.scheme, args.candidates, args.settings}, nullptr);
  std::string text = weights_json_text(r, args.scheme, args.candidates, set.weights);
  text += '\n';
  if (const std::string error = write_output(args.output, text, r.source_files); !error.empty()) return fail(error);
  return kExitOk;
}

}  // namespace app
