// Images read back from a RenderTarget, rows top to bottom (row 0 is the image's top row,
// pixel (i, j) = column i, row j; see camera_intrinsics.h for the pixel convention).
#pragma once

#include <cstdint>
#include <vector>

namespace periskin::render {

/// 8-bit RGB, 3 bytes per pixel, rows packed (stride 3 * width).
struct ColorImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int i, int j) const { return &rgb[(static_cast<std::size_t>(j) * width + i) * 3]; }
};

/// Metric depth: z of the visible surface along the camera's +z axis (m), per pixel; 0 where
/// nothing lies between the near and far clip planes.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> z_m;
  float at(int i, int j) const { return z_m[static_cast<std::size_t>(j) * width + i]; }
};

}  // namespace periskin::render
