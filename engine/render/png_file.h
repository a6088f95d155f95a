// PNG files of rendered images (libpng): 8-bit RGB colour, 16-bit grey depth in
// millimetres. Written bytes depend only on the pixels (no time stamps, fixed compression
// settings), so the same image gives the same file. Writes are atomic (temp file + rename).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/render/image.h"

namespace periskin::render {

/// Throws core::Error when the file cannot be written.
void write_png(const std::filesystem::path& file, const ColorImage& image);

/// Depth as 16-bit grey: round(z * 1000) (mm), 0 where z is 0 (background) and clamped to
/// 65535 (65.5 m). Resolution 1 mm.
void write_depth_png_mm(const std::filesystem::path& file, const DepthImage& depth);

/// A PNG read back as 8-bit RGB (grey, alpha and palettes converted; 16-bit reduced to 8).
/// Throws core::InputError naming the file for anything that is not a readable PNG.
ColorImage read_png(const std::filesystem::path& file);

/// A 16-bit grey PNG (as write_depth_png_mm writes) back as raw values.
std::vector<std::uint16_t> read_png_gray16(const std::filesystem::path& file, int& width,
                                           int& height);

}  // namespace periskin::render
