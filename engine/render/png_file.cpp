#include "engine/render/png_file.h"

#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"

namespace periskin::render {
namespace {

struct Buffer {
  std::string bytes;
};

void write_to_buffer(png_structp png, png_bytep data, png_size_t length) {
  auto* b = static_cast<Buffer*>(png_get_io_ptr(png));
  b->bytes.append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

[[noreturn]] void png_fail(png_structp png, png_const_charp message) {
  auto* what = static_cast<std::string*>(png_get_error_ptr(png));
  if (what) *what = message ? message : "libpng error";
  png_longjmp(png, 1);
}

void png_warn(png_structp, png_const_charp) {}

// Encodes rows of `bit_depth` bits (big-endian for 16) and `color_type` into PNG bytes.
std::string encode(int width, int height, int bit_depth, int color_type,
                   const std::vector<const png_byte*>& rows) {
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, png_fail, png_warn);
  if (!png) throw core::Error("png: cannot create a writer");
  png_infop info = png_create_info_struct(png);
  Buffer buffer;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw core::Error("png: " + error);
  }
  png_set_write_fn(png, &buffer, write_to_buffer, flush_nothing);
  png_set_compression_level(png, 6);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP | PNG_FILTER_PAETH);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (const png_byte* row : rows) png_write_row(png, row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return buffer.bytes;
}

}  // namespace

void write_png(const std::filesystem::path& file, const ColorImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw core::Error("png: " + file.string() + ": image has no pixels or the wrong size");
  }
  std::vector<const png_byte*> rows(static_cast<std::size_t>(image.height));
  for (int j = 0; j < image.height; ++j) rows[j] = image.at(0, j);
  core::write_file_atomic(file, encode(image.width, image.height, 8, PNG_COLOR_TYPE_RGB, rows));
}

void write_depth_png_mm(const std::filesystem::path& file, const DepthImage& depth) {
  if (depth.width <= 0 || depth.height <= 0 ||
      depth.z_m.size() != static_cast<std::size_t>(depth.width) * depth.height) {
    throw core::Error("png: " + file.string() + ": depth image has no pixels or the wrong size");
  }
  std::vector<png_byte> data(depth.z_m.size() * 2);
  for (std::size_t i = 0; i < depth.z_m.size(); ++i) {
    const double mm = std::round(static_cast<double>(depth.z_m[i]) * 1000.0);
    const auto v = static_cast<std::uint16_t>(!(mm > 0) ? 0 : mm > 65535 ? 65535 : mm);
    data[2 * i] = static_cast<png_byte>(v >> 8);  // PNG stores 16-bit samples big-endian
    data[2 * i + 1] = static_cast<png_byte>(v & 0xff);
  }
  std::vector<const png_byte*> rows(static_cast<std::size_t>(depth.height));
  for (int j = 0; j < depth.height; ++j) rows[j] = &data[static_cast<std::size_t>(j) * depth.width * 2];
  core::write_file_atomic(file, encode(depth.width, depth.height, 16, PNG_COLOR_TYPE_GRAY, rows));
}

namespace {

// Reads a PNG into `out` as 8-bit RGB.
void decode_rgb8(const std::filesystem::path& file, int& width, int& height,
            std::vector<png_byte>& out) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    throw core::InputError(file.string() + ": not a readable PNG (" + image.message + ")");
  }
  image.format = PNG_FORMAT_RGB;
  out.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw core::InputError(file.string() + ": not a readable PNG (" + why + ")");
  }
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
}

}  // namespace

ColorImage read_png(const std::filesystem::path& file) {
  ColorImage c;
  std::vector<png_byte> data;
  decode_rgb8(file, c.width, c.height, data);
  c.rgb.assign(data.begin(), data.end());
  return c;
}

std::vector<std::uint16_t> read_png_gray16(const std::filesystem::path& file, int& width,
                                           int& height) {
  // The simplified API converts to linear light; read raw samples with the classic API.
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw core::InputError(file.string() + ": cannot open");
  std::unique_ptr<FILE, int (*)(FILE*)> closer(f, std::fclose);
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_fail, png_warn);
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint16_t> out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw core::InputError(file.string() + ": not a readable PNG (" + error + ")");
  }
  png_init_io(png, f);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw core::InputError(file.string() + ": expected a 16-bit grey PNG");
  }
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  std::vector<png_byte> row(static_cast<std::size_t>(width) * 2);
  out.reserve(static_cast<std::size_t>(width) * height);
  for (int j = 0; j < height; ++j) {
    png_read_row(png, row.data(), nullptr);
    for (int i = 0; i < width; ++i) out.push_back(static_cast<std::uint16_t>((row[2 * i] << 8) | row[2 * i + 1]));
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return out;
}

}  // namespace periskin::render
