#pragma once
// One rig texture on the GPU: a 2D RGBA8 texture with mipmaps, sampled with linear filtering
// and repeat wrapping (glTF's default sampler). Needs a current GL 3.3 context.

#include "rig/texture.h"

namespace render {

class GpuTexture {
 public:
  GpuTexture() = default;
  ~GpuTexture();
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
  GpuTexture(GpuTexture&& other) noexcept;
  GpuTexture& operator=(GpuTexture&& other) noexcept;

  // Uploads `texture` (rows from the top, as rig::Texture holds them: texture coordinate t = 0 is
  // the image's top row) and builds its mipmaps. Allocates GPU memory; call once per load. A
  // texture that rig::validate refuses is not uploaded, and bind() then binds nothing.
  void create(const rig::Texture& texture);
  // Binds the texture to texture unit `unit` (0 when it was never created).
  void bind(int unit) const;

 private:
  void release();
  unsigned texture_ = 0;
};

}  // namespace render
