#pragma once
// Internal to src/io: binary FBX as a tree of records, read and written back, for repairing
// what Assimp's writer produces (io/fbx_repair.h). The layout follows Blender's io_scene_fbx
// notes and Assimp's FBXBinaryTokenizer: a 27-byte header (magic, 0x1a 0x00, uint32 version),
// then records of end offset, property count and property bytes (uint32 each before version
// 7500, uint64 from 7500 on), a uint8 name length, the name, the properties, the nested records
// and a null record ending them; after the top-level records, a null record and the footer.

#include <cstdint>
#include <string>
#include <vector>

namespace io::detail {

struct FbxRecord {
  std::string name;
  uint64_t property_count = 0;
  std::string properties;  // the encoded properties, as in the file
  std::vector<FbxRecord> children;
};

struct FbxFile {
  uint32_t version = 0;
  std::string header;  // the first 27 bytes
  std::vector<FbxRecord> records;
  std::string footer;  // everything after the top-level records and their null record, if any
};

// Reads `bytes` into `file`, whether or not its record lists end with null records. A
// top-level record that does not fit in the file is taken as the start of the footer. Returns
// an empty string, or why the bytes are not binary FBX or a nested record does not fit.
std::string read_fbx(const std::string& bytes, FbxFile* file);

// Writes `file` back, ending with a null record the nested list of every record that has
// children, no properties, or is an AnimationStack or AnimationLayer (records that readers
// expect to be scopes even when empty; Blender's writer keeps the same list), and the top level.
std::string write_fbx(const FbxFile& file);

// One property of a record: its type code ('S' string, 'L' int64, 'd' double array, ...) and
// where its value lies in FbxRecord::properties (for arrays, after the count, encoding and
// length words; for strings and raw data, after the length).
struct FbxProperty {
  char type = 0;
  size_t at = 0, size = 0;
  uint32_t count = 0;     // arrays: elements
  uint32_t encoding = 0;  // arrays: 0 raw, 1 zlib
};

// Splits `properties` into its properties. Returns false when they do not parse.
bool split_properties(const std::string& properties, std::vector<FbxProperty>* out);

}  // namespace io::detail
