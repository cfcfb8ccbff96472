#pragma once
// The Assimp importer settings io::load_rig reads every file with, in one place, so that the
// tests' reference import, the import fuzzer and the load benchmarks read files exactly as the
// product does. Internal to src/io and those tools (it names an Assimp type).

namespace Assimp {
class Importer;
}

namespace io::detail {

// Sets on `importer`: Collada joints by their human names; FBX pivot helpers folded (or kept,
// with `preserve_fbx_pivots`); no mesh invented for a file that has none; FBX curves that hold
// a node at rest kept. Post-processing is chosen at ReadFile (rigscope asks for none).
void apply_import_settings(Assimp::Importer* importer, bool preserve_fbx_pivots);

}  // namespace io::detail
