#include "app/export_file.h"

#include "app/output_file.h"
#include "io/export.h"

namespace app {

std::string export_rig_file(const rig::Rig& rig, const std::string& output, const std::string& format,
                            const std::vector<std::string>& inputs, std::vector<std::string>* notes) {
  const std::string id = format.empty() ? io::export_format_for(output) : format;
  if (id.empty())
    return "cannot tell the format of '" + output + "': use .glb, .gltf, .dae, .fbx or .assbin, or --format";
  if (std::string refused = refuse_input_overwrite(output, inputs); !refused.empty()) return refused;
  std::vector<io::ExportedFile> exported;
  std::vector<std::string> own;
  if (const std::string error = io::export_rig(rig, output, id, &exported, notes ? notes : &own); !error.empty())
    return "cannot export to '" + output + "': " + error;
  std::vector<FilePart> parts;
  for (io::ExportedFile& f : exported) parts.push_back({std::move(f.path), std::move(f.bytes)});
  return write_output(parts, inputs);
}

}  // namespace app
