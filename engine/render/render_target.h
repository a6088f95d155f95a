// RenderTarget: an off-screen framebuffer of one image size with a colour buffer (RGBA8),
// a metric-depth buffer (R32F: z in the optical frame, m; 0 = background) and a z-buffer,
// and their read-back into CPU images. Needs the GL context it was made in to be current.
#pragma once

#include <cstdint>

#include "engine/render/image.h"

namespace periskin::render {

class RenderTarget {
 public:
  /// Throws core::Error when the framebuffer cannot be made (size beyond GL limits).
  RenderTarget(int width, int height);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint32_t framebuffer() const { return fbo_; }

  ColorImage read_color() const;
  DepthImage read_depth() const;
  /// Into existing images (no allocation once they have the right size).
  void read_color(ColorImage& out) const;
  void read_depth(DepthImage& out) const;

 private:
  int width_, height_;
  std::uint32_t fbo_ = 0;
  std::uint32_t color_rb_ = 0, depth_m_rb_ = 0, zbuffer_rb_ = 0;
};

}  // namespace periskin::render
