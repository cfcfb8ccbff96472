#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/rig_source.h"
#include "io/export.h"

namespace app {

int run_export(const ExportArgs& args) {
  const std::string format = args.format.empty() ? io::export_format_for(args.output) : args.format;
  if (format.empty()) {
    std::fprintf(stderr, "rigscope: cannot tell the format of '%s': use .glb, .gltf, .dae, .fbx or .assbin, or --format\n",
                 args.output.c_str());
    return kExitBadInput;
  }
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const std::string error = io::export_rig(*loaded.rig, args.output, format);
  if (!error.empty()) {
    std::fprintf(stderr, "rigscope: cannot export to '%s': %s\n", args.output.c_str(), error.c_str());
    return kExitBadInput;
  }
  std::cout << args.output << "\n";
  return kExitOk;
}

}  // namespace app
