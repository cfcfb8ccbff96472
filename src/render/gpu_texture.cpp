#include "render/gpu_texture.h"

#include <utility>

#include <glad/gl.h>

namespace render {

GpuTexture::~GpuTexture() {
  release();
}

GpuTexture::GpuTexture(GpuTexture&& o) noexcept {
  *this = std::move(o);
}

GpuTexture& GpuTexture::operator=(GpuTexture&& o) noexcept {
  if (this != &o) {
    release();
    texture_ = std::exchange(o.texture_, 0);
  }
  return *this;
}

void GpuTexture::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
}

void GpuTexture::create(const rig::Texture& t) {
  release();
  if (!rig::validate(t).empty()) return;
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // RGBA8 rows are always whole 4-byte words
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GpuTexture::bind(int unit) const {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, texture_);
}

}  // namespace render
