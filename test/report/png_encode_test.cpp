#include "report/png_encode.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace swarmform::report {
namespace {

// Pixels written by the fast encoder read back exactly as Cairo drew them: every channel of every pixel
// distinct (so a swapped channel, a wrong stride or an off-by-one row fails), an odd width (rows padded).
TEST(PngEncode, SamePixelsAsTheSurfaceAfterADecode) {
  const int w = 37, h = 11;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  ASSERT_GT(stride, w * 4 - 1);
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + y * stride);
    for (int x = 0; x < w; ++x) row[x] = (std::uint32_t(x * 7) << 16) | (std::uint32_t(y * 23) << 8) | (x + y) % 256;
  }
  cairo_surface_mark_dirty(img);
  const std::string path = (std::filesystem::temp_directory_path() / "swarmform_png_encode_test.png").string();
  writeRgb24Png(path, data, w, h, stride);
  cairo_surface_t* back = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(back), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(back), w);
  ASSERT_EQ(cairo_image_surface_get_height(back), h);
  const unsigned char* bdata = cairo_image_surface_get_data(back);
  const int bstride = cairo_image_surface_get_stride(back);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint32_t want = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x] & 0xFFFFFFu;
      const std::uint32_t got = reinterpret_cast<const std::uint32_t*>(bdata + y * bstride)[x] & 0xFFFFFFu;
      ASSERT_EQ(got, want) << "pixel (" << x << ", " << y << ")";
    }
  }
  cairo_surface_destroy(back);
  cairo_surface_destroy(img);
  std::filesystem::remove(path);
}

TEST(PngEncode, AnUnwritablePathIsNamed) {
  const unsigned char px[4] = {0, 0, 0, 0};
  try {
    writeRgb24Png("/nonexistent-folder/x.png", px, 1, 1, 4);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmform::report
