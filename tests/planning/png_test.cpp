// The run picture's PNG writer (libpng at its fastest level) against cairo's own: an image with
// opaque, clear and half-transparent pixels reads back the same from both files; a file that
// cannot be written and a surface that is not an image are errors.
#include "picture/png.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace manobra::planning::picture {
namespace {

/// The pixels of a PNG file as cairo reads it.
std::vector<unsigned char> read_back(const std::string& file, int& width, int& height) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  std::vector<unsigned char> out;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    width = cairo_image_surface_get_width(s);
    height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < height; ++y)
      out.insert(out.end(), data + y * stride, data + y * stride + width * 4);
  }
  cairo_surface_destroy(s);
  return out;
}

TEST(Png, ReadsBackAsCairosOwnWriter) {
  const manobra::test::TempDir dir("png");
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 97, 61);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgba(cr, 0.9, 0.2, 0.1, 1.0);  // opaque
  cairo_rectangle(cr, 0, 0, 40, 61);
  cairo_fill(cr);
  cairo_set_source_rgba(cr, 0.1, 0.5, 0.8, 0.37);  // half-transparent, over the opaque and clear
  cairo_arc(cr, 45, 30, 25, 0, 6.3);
  cairo_fill(cr);
  cairo_set_source_rgba(cr, 0.3, 0.9, 0.3, 0.02);  // nearly clear
  cairo_rectangle(cr, 70, 5, 20, 50);
  cairo_fill(cr);
  cairo_destroy(cr);
  const std::string ours = (dir / "ours.png").string(), theirs = (dir / "cairo.png").string();
  EXPECT_EQ(write_png(s, ours), "");
  ASSERT_EQ(cairo_surface_write_to_png(s, theirs.c_str()), CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(s);
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  const auto a = read_back(ours, w1, h1), b = read_back(theirs, w2, h2);
  ASSERT_EQ(w1, 97);
  ASSERT_EQ(h1, 61);
  EXPECT_EQ(w1, w2);
  EXPECT_EQ(h1, h2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the pixels differ";
}

TEST(Png, ErrorsAreSaid) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 8, 8);
  EXPECT_EQ(write_png(s, "/nonexistent/dir/p.png"), std::strerror(ENOENT));
  cairo_surface_destroy(s);
  cairo_surface_t* grey = cairo_image_surface_create(CAIRO_FORMAT_A8, 8, 8);
  EXPECT_EQ(write_png(grey, "/nonexistent/dir/p.png"), "not an ARGB32 image");
  cairo_surface_destroy(grey);
  if (std::FILE* full = std::fopen("/dev/full", "wb"); full != nullptr) {
    std::fclose(full);
    cairo_surface_t* big = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 512, 512);
    EXPECT_NE(write_png(big, "/dev/full"), "");  // the device is full: never a silent success
    cairo_surface_destroy(big);
  }
}

}  // namespace
}  // namespace manobra::planning::picture
