#pragma once
// An offscreen framebuffer (RGBA8 colour, 24-bit depth) to render into and read back. Needs a
// current GL 3.3 context.

#include <cstdint>
#include <string>
#include <vector>

namespace render {

class Offscreen {
 public:
  Offscreen() = default;
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  // Creates (or resizes to) a width x height target. Returns false with a reason when the size is
  // not positive, exceeds GL_MAX_RENDERBUFFER_SIZE, or the framebuffer is incomplete.
  bool create(int width, int height, std::string* error);
  // Makes it the draw target and sets the viewport to its size.
  void bind() const;
  // Reads the colour buffer as RGBA8 rows from top to bottom into `out` (resized).
  void read_rgba(std::vector<uint8_t>* out) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

// Reads the bound read framebuffer's lower-left width x height pixels as RGBA8 rows from top to
// bottom into `out` (resized).
void read_pixels_top_down(int width, int height, std::vector<uint8_t>* out);

// Encodes width x height RGBA8 pixels (rows top to bottom) as the bytes of a PNG file into `png`.
// Returns false (and leaves `png` empty) when the sizes do not match or stb cannot encode. The
// app writes the bytes with app::write_output (app/output_file.h).
bool encode_png(int width, int height, const std::vector<uint8_t>& rgba, std::string* png);

}  // namespace render
