#pragma once
// Writing a rig to a model file through Assimp's exporters, whole or not at all and never over
// the files it was read from: `rigscope export` and the editor's Export button.

#include <string>
#include <vector>

#include "rig/rig.h"

namespace app {

// Exports `rig` (its meshes' `authored` weights, skeleton and clips) to `output` in Assimp export
// format `format` ("" = from the output's extension, io::export_format_for) through
// app::write_output, refusing any of `inputs` (the files the model was read from). Returns ""
// on success, with `notes` (may be null) holding what the format could not keep as given (names
// made unique, influences cut, with counts); otherwise one sentence saying why nothing was
// written. Allocates the whole file in memory first.
std::string export_rig_file(const rig::Rig& rig, const std::string& output, const std::string& format,
                            const std::vector<std::string>& inputs, std::vector<std::string>* notes);

}  // namespace app
