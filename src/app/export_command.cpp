#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/export_file.h"
#include "app/output_file.h"
#include "app/progress_line.h"
#include "io/export.h"
#include "rig/candidates.h"
#include "session/rig_source.h"
#include "session/weight_set.h"

namespace app {

using session::load_source;

int run_export(const ExportArgs& args) {
  if (args.format.empty() && io::export_format_for(args.output).empty()) {
    std::fprintf(stderr,
                 "rigscope: cannot tell the format of '%s': use .glb, .gltf, .dae, .fbx or .assbin, or --format\n",
                 args.output.c_str());
    return kExitBadInput;
  }
  if (const std::string refused = refuse_input_overwrite(args.output, {args.source}); !refused.empty())
    return fail(refused);
  io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  if (args.scheme != rig::Scheme::kAuthored) {
    // The computed weights take the authored ones' place; the exporter then cuts them as it
    // cuts any (glTF's 4 per vertex, renormalised) and says how many vertices lost one.
    rig::Rig& r = *loaded.rig;
    session::WeightSet set = compute_with_progress(r, {args.scheme, args.candidates, args.settings}, nullptr);
    for (size_t m = 0; m < r.meshes.size(); ++m) r.meshes[m].authored = std::move(set.weights[m]);
    if (!set.notes.empty())
      std::fprintf(stderr, "rigscope: note: %s: %s\n", rig::to_string(args.scheme), set.notes.c_str());
  }
  std::vector<std::string> notes;
  if (const std::string error =
          export_rig_file(*loaded.rig, args.output, args.format, loaded.rig->source_files, &notes);
      !error.empty())
    return fail(error);
  // What the format could not hold as given (names made unique, influences cut), after the write.
  for (const std::string& note : notes) std::fprintf(stderr, "rigscope: note: %s\n", note.c_str());
  if (args.output != "-") std::cout << args.output << "\n";
  return kExitOk;
}

}  // namespace app
