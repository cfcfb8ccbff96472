#pragma once
// Internal to src/io: the byte layer under the glTF sampler reader (gltf_samplers.cpp): reading a
// file with a size cap, decoding base64 data: URIs and %XX escapes, splitting a .glb into its
// chunks, and decoding little-endian accessor components. Nothing here knows JSON or Assimp;
// every function checks its input and none throws except on out of memory.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace io::detail {

// A .glb starts with these four bytes ("glTF") read as a little-endian uint32_t.
constexpr uint32_t kGlbMagic = 0x46546C67u;

// glTF accessor componentType values. 5124 (INT) is not a valid accessor componentType.
constexpr uint64_t kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
                   kFloat = 5126;

// The little-endian uint32_t in the four bytes at p; p must hold at least four bytes.
uint32_t read_u32le(const uint8_t* p);

// Bytes of one component of glTF componentType `type` (1, 2 or 4); 0 for any other value.
uint64_t component_bytes(uint64_t type);

// Components per element of glTF accessor type `type` ("SCALAR" 1 ... "MAT4" 16); 0 for any other
// string, compared case-sensitively.
uint32_t type_components(const std::string& type);

// One component at p as a float: FLOAT bit for bit, the integer types as glTF normalized values
// (unsigned c / MAX in [0, 1], signed max(c / MAX, -1)); UNSIGNED_INT and unknown types give 0.
// p must hold component_bytes(type) bytes.
float decode_component(const uint8_t* p, uint64_t type);

// Reads at most `max_bytes` bytes of the regular file at `path` into `out` and sets *more when
// the file goes on past them. Returns false with a sentence in *why when the path is missing, is
// not a regular file (a device, FIFO or folder is never opened), cannot be opened, or a read fails.
bool read_regular_file(const std::string& path, uint64_t max_bytes, std::vector<uint8_t>* out, bool* more,
                       std::string* why);

// Decodes the `n` characters at s as standard base64 (RFC 4648 alphabet, '=' padding optional,
// unused low bits of the last digit ignored) into `out`. Returns false on whitespace or any other
// character, on '=' before the end, or on a length no encoder produces; `out` is then unspecified.
bool decode_base64(const char* s, size_t n, std::vector<uint8_t>* out);

// Undoes the %XX escapes (hex digits in either case) of a relative URI into `out`, once, leaving
// every other character, '+' included, as it is. Returns false on a '%' without two hex digits
// after it or on %00; `out` is then unspecified.
bool percent_decode(const std::string& in, std::string* out);

// Splits the .glb `file` (whose magic the caller has checked) by its header's length: the first
// chunk, which must be JSON, is file[*json_begin, *json_begin + *json_size), and the first BIN
// chunk, when there is one, is copied to `bin` with *has_bin set; other chunks and bytes past the
// header's length are ignored. Returns false with a sentence in *error (outputs then unspecified)
// when the file is under 20 bytes, not version 2, shorter than its header says, or has no JSON
// first chunk or a chunk that does not fit.
bool split_glb(const std::vector<uint8_t>& file, size_t* json_begin, size_t* json_size, std::vector<uint8_t>* bin,
               bool* has_bin, std::string* error);

}  // namespace io::detail
