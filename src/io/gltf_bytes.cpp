// The byte layer of the glTF sampler reader: files, data: URIs, relative URIs, GLB chunks and
// accessor components. Every offset is checked against the bytes at hand before it is read.

#include "io/gltf_bytes.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace io::detail {

namespace {

constexpr uint32_t kGlbChunkJson = 0x4E4F534Au;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942u;   // "BIN\0"

int base64_digit(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

uint32_t read_u32le(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

uint64_t component_bytes(uint64_t type) {
  switch (type) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
    default:
      return 0;
  }
}

uint32_t type_components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

float decode_component(const uint8_t* p, uint64_t type) {
  switch (type) {
    case kFloat: {
      const uint32_t bits = read_u32le(p);
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return f;
    }
    case kByte: {
      const int v = p[0] < 128 ? int{p[0]} : int{p[0]} - 256;
      return std::max(static_cast<float>(v) / 127.0f, -1.0f);
    }
    case kUnsignedByte:
      return static_cast<float>(p[0]) / 255.0f;
    case kShort: {
      const int u = int{p[0]} | (int{p[1]} << 8);
      const int v = u < 32768 ? u : u - 65536;
      return std::max(static_cast<float>(v) / 32767.0f, -1.0f);
    }
    case kUnsignedShort:
      return static_cast<float>(int{p[0]} | (int{p[1]} << 8)) / 65535.0f;
    default:
      return 0.0f;
  }
}

bool read_regular_file(const std::string& path, uint64_t max_bytes, std::vector<uint8_t>* out, bool* more,
                       std::string* why) {
  out->clear();
  *more = false;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const bool there = std::filesystem::exists(path, ec);
    *why = "cannot read '" + path + "': " + (there ? "not a regular file" : "no such file");
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    *why = "cannot read '" + path + "': cannot open it";
    return false;
  }
  uint8_t chunk[1 << 16];
  for (;;) {
    const uint64_t left = max_bytes - out->size();
    if (left == 0) {
      *more = std::fread(chunk, 1, 1, f) == 1;
      break;
    }
    const size_t want = static_cast<size_t>(std::min<uint64_t>(left, sizeof chunk));
    const size_t n = std::fread(chunk, 1, want, f);
    out->insert(out->end(), chunk, chunk + n);
    if (n < want) break;
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) *why = "cannot read '" + path + "': read error";
  return !failed;
}

bool decode_base64(const char* s, size_t n, std::vector<uint8_t>* out) {
  out->clear();
  out->reserve(n / 4 * 3 + 3);
  uint32_t acc = 0;
  int bits = 0;
  size_t i = 0;
  for (; i < n && s[i] != '='; ++i) {
    const int d = base64_digit(s[i]);
    if (d < 0) return false;
    acc = (acc << 6) | static_cast<uint32_t>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out->push_back(static_cast<uint8_t>(acc >> bits));
      acc &= (uint32_t{1} << bits) - 1;
    }
  }
  const size_t digits = i;
  for (; i < n; ++i)
    if (s[i] != '=') return false;
  const size_t padding = n - digits;
  if (digits % 4 == 1 || padding > 2) return false;
  if (padding > 0 && (digits + padding) % 4 != 0) return false;
  return true;
}

bool percent_decode(const std::string& in, std::string* out) {
  out->clear();
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out->push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = hex_digit(in[i + 1]), lo = hex_digit(in[i + 2]);
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return false;
    out->push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return true;
}

bool split_glb(const std::vector<uint8_t>& file, size_t* json_begin, size_t* json_size, std::vector<uint8_t>* bin,
               bool* has_bin, std::string* error) {
  if (file.size() < 20) {
    *error = "the GLB is " + std::to_string(file.size()) + " bytes, too short for a header and a chunk";
    return false;
  }
  const uint32_t version = read_u32le(file.data() + 4);
  const uint64_t length = read_u32le(file.data() + 8);
  if (version != 2) {
    *error = "GLB version " + std::to_string(version) + " is not supported (only 2)";
    return false;
  }
  if (length > file.size()) {
    *error = "the GLB is truncated: its header says " + std::to_string(length) + " bytes, the file has " +
             std::to_string(file.size());
    return false;
  }
  uint64_t at = 12;
  bool first = true;
  *has_bin = false;
  while (at < length) {
    if (length - at < 8) {
      *error = "the GLB ends inside a chunk header at byte " + std::to_string(at);
      return false;
    }
    const uint64_t size = read_u32le(file.data() + at);
    const uint32_t type = read_u32le(file.data() + at + 4);
    if (size > length - at - 8) {
      *error = "a GLB chunk at byte " + std::to_string(at) + " claims " + std::to_string(size) +
               " bytes, past the end of the file";
      return false;
    }
    if (first) {
      if (type != kGlbChunkJson) {
        *error = "the GLB's first chunk is not JSON";
        return false;
      }
      *json_begin = static_cast<size_t>(at + 8);
      *json_size = static_cast<size_t>(size);
      first = false;
    } else if (type == kGlbChunkBin && !*has_bin) {
      bin->assign(file.begin() + static_cast<std::ptrdiff_t>(at + 8),
                  file.begin() + static_cast<std::ptrdiff_t>(at + 8 + size));
      *has_bin = true;
    }
    at += 8 + size;
  }
  if (first) {
    *error = "the GLB has no JSON chunk";
    return false;
  }
  return true;
}

}  // namespace io::detail
