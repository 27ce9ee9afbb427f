#include "png.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace manobra::planning::picture {

namespace {

/// One cairo ARGB32 row (native-endian words, premultiplied alpha) as RGBA bytes.
void unpremultiply(const unsigned char* in, int width, unsigned char* out) {
  for (int i = 0; i < width; ++i) {
    std::uint32_t px = 0;
    std::memcpy(&px, in + 4 * i, 4);
    const unsigned a = px >> 24, r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, b = px & 0xff;
    unsigned char* o = out + 4 * i;
    if (a == 0) {
      o[0] = o[1] = o[2] = o[3] = 0;
    } else if (a == 255) {
      o[0] = static_cast<unsigned char>(r), o[1] = static_cast<unsigned char>(g);
      o[2] = static_cast<unsigned char>(b), o[3] = 255;
    } else {  // cairo's own rounding: (c * 255 + a / 2) / a
      o[0] = static_cast<unsigned char>((r * 255 + a / 2) / a);
      o[1] = static_cast<unsigned char>((g * 255 + a / 2) / a);
      o[2] = static_cast<unsigned char>((b * 255 + a / 2) / a);
      o[3] = static_cast<unsigned char>(a);
    }
  }
}

/// libpng's errors arrive by longjmp; their text is kept for the caller.
void on_error(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  *text = message != nullptr ? message : "libpng error";
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

}  // namespace

std::string write_png(cairo_surface_t* surface, const std::string& path) {
  cairo_surface_flush(surface);
  if (cairo_image_surface_get_format(surface) != CAIRO_FORMAT_ARGB32) return "not an ARGB32 image";
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  if (data == nullptr || width <= 0 || height <= 0) return "an empty image";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return std::strerror(errno);
  std::string error;
  std::vector<unsigned char> row(static_cast<std::size_t>(width) * 4);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  png_infop info = png == nullptr ? nullptr : png_create_info_struct(png);
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png)) != 0) {  // NOLINT(cert-err52-cpp): libpng reports errors so
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return error.empty() ? "libpng error" : error;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    unpremultiply(data + static_cast<std::ptrdiff_t>(y) * stride, width, row.data());
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file) != 0 || std::ferror(file) != 0) {
    const std::string why = std::strerror(errno);
    std::fclose(file);
    return why;
  }
  if (std::fclose(file) != 0) return std::strerror(errno);
  return {};
}

}  // namespace manobra::planning::picture
