#pragma once
// A base64 encoder for the tests that build glTF files with data: URIs (RFC 4648 alphabet).

#include <cstdint>
#include <string>
#include <vector>

namespace test_base64 {

// Encodes `bytes`; with `pad` the output is padded with '=' to a multiple of 4 characters.
inline std::string encode(const std::vector<uint8_t>& b, bool pad = true) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t n = (uint32_t{b[i]} << 16) | (i + 1 < b.size() ? uint32_t{b[i + 1]} << 8 : 0u) |
                       (i + 2 < b.size() ? uint32_t{b[i + 2]} : 0u);
    s += digits[(n >> 18) & 63];
    s += digits[(n >> 12) & 63];
    if (i + 1 < b.size()) {
      s += digits[(n >> 6) & 63];
    } else if (pad) {
      s += '=';
    }
    if (i + 2 < b.size()) {
      s += digits[n & 63];
    } else if (pad) {
      s += '=';
    }
  }
  return s;
}

}  // namespace test_base64
