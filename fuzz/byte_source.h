#pragma once
// Reads fuzz input as a stream of small decisions; past the end every read gives zero, so any
// input decodes to something.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fuzz {

class ByteSource {
 public:
  ByteSource(const uint8_t* data, size_t size) : p_(data), left_(size) {}
  uint8_t byte() {
    if (left_ == 0) return 0;
    --left_;
    return *p_++;
  }
  // A count in [0, max].
  unsigned count(unsigned max) { return max == 0 ? 0 : byte() % (max + 1); }
  // A float that is usually ordinary and sometimes NaN, infinite, huge, tiny, zero or negative
  // zero, so that every degenerate value reaches the conversion.
  float number() {
    switch (byte() % 16) {
      case 0:
        return 0.0f;
      case 1:
        return -0.0f;
      case 2:
        return __builtin_nanf("");
      case 3:
        return __builtin_inff();
      case 4:
        return -__builtin_inff();
      case 5:
        return 3.0e38f;
      case 6:
        return 1.0e-40f;  // denormal
      case 7: {
        float f;
        uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits = bits << 8 | byte();
        std::memcpy(&f, &bits, sizeof f);
        return f;  // any bit pattern
      }
      default:
        return (static_cast<float>(byte()) - 128.0f) / 16.0f;
    }
  }
  bool empty() const { return left_ == 0; }

 private:
  const uint8_t* p_;
  size_t left_;
};

}  // namespace fuzz
