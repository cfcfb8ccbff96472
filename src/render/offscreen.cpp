#include "render/offscreen.h"

#include <algorithm>
#include <cstdio>

#include <glad/gl.h>
#include <stb/stb_image_write.h>

namespace render {

Offscreen::~Offscreen() {
  release();
}

void Offscreen::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteRenderbuffers(1, &color_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  fbo_ = color_ = depth_ = 0;
}

bool Offscreen::create(int width, int height, std::string* error) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size) {
    *error = "resolution " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
             std::to_string(max_size);
    return false;
  }
  release();
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    *error = "the offscreen framebuffer is incomplete";
    return false;
  }
  width_ = width;
  height_ = height;
  return true;
}

void Offscreen::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void read_pixels_top_down(int width, int height, std::vector<uint8_t>* out) {
  const size_t row = static_cast<size_t>(width) * 4;
  out->resize(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out->data());
  // GL's rows run bottom to top.
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < height / 2; ++y) {
    uint8_t* a = out->data() + static_cast<size_t>(y) * row;
    uint8_t* b = out->data() + static_cast<size_t>(height - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
}

void Offscreen::read_rgba(std::vector<uint8_t>* out) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  read_pixels_top_down(width_, height_, out);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

bool encode_png(int width, int height, const std::vector<uint8_t>& rgba, std::string* png) {
  png->clear();
  if (width < 1 || height < 1 || rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4)
    return false;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  return stbi_write_png_to_func(append, png, width, height, 4, rgba.data(), width * 4) != 0;
}

}  // namespace render
