// core::decodeImage: the same PGM/PNG bytes through the occupancy convention (mean of RGB,
// alpha ignored) and the shape convention (luminance, alpha over white), hand-checked pixel values,
// PGM maxval scaling, and the errors.
#include "core/image_decode.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>


namespace swarmform::core {
namespace {

const ImageDecodeOptions kOccupancy{GrayRule::kMeanRgb, AlphaRule::kIgnore};
const ImageDecodeOptions kShape{GrayRule::kLuminance, AlphaRule::kOverWhite};

std::vector<int> pixels(const std::string& bytes, const ImageDecodeOptions& options) {
  const GrayImage img = decodeImage(bytes, options);
  EXPECT_EQ(img.pixels.size(), static_cast<std::size_t>(img.width) * img.height);
  return {img.pixels.begin(), img.pixels.end()};
}

// A PNG in memory through libpng's simplified writer (linear formats take premultiplied 16-bit samples).
std::string png(int w, int h, png_uint_32 format, const void* px, const void* colormap = nullptr, int entries = 0) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = format;
  img.colormap_entries = static_cast<png_uint_32>(entries);
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&img, nullptr, &size, 0, px, 0, colormap)) << img.message;
  std::string out(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&img, out.data(), &size, 0, px, 0, colormap)) << img.message;
  out.resize(size);
  return out;
}

// libpng's luminance as documented: Y = 0.2126 R + 0.7152 G + 0.0722 B in linear light, re-encoded
// with gamma 1/2.2. libpng rounds through 16-bit tables, so its result is within 2 of this.
double luminance(double r, double g, double b) {
  auto lin = [](double c) {
    c /= 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  return 255.0 * std::pow(0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b), 1.0 / 2.2);
}

std::string errorOf(const std::string& bytes) {
  try {
    decodeImage(bytes, kShape);
  } catch (const ImageDecodeError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  return "no error";
}

TEST(ImageDecode, PgmIsTheSameInBothConventions) {
  // maxval 10: v -> (255 v + 5) / 10, i.e. 0 -> 0, 4 -> 102, 5 -> 128, 10 -> 255, 3 -> 77, 6 -> 153.
  const std::string p2 = "P2\n# comment\n3 2 # trailing\n10\n0 4 5\n10 3 6\n";
  const std::vector<int> want = {0, 102, 128, 255, 77, 153};
  EXPECT_EQ(pixels(p2, kOccupancy), want);
  EXPECT_EQ(pixels(p2, kShape), want);
  const GrayImage img = decodeImage(p2, kShape);
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.height, 2);
  // 16-bit P5, maxval 1000: 499 -> (127245 + 500) / 1000 = 127, 500 -> 128, 1000 -> 255.
  std::string p5 = "P5 3 1 1000\n";
  for (int v : {499, 500, 1000}) p5 += std::string{static_cast<char>(v >> 8), static_cast<char>(v & 0xff)};
  EXPECT_EQ(pixels(p5, kOccupancy), (std::vector<int>{127, 128, 255}));
  EXPECT_EQ(pixels(p5, kShape), (std::vector<int>{127, 128, 255}));
}

TEST(ImageDecode, PgmScalingKeepsTheHalfMaxvalThreshold) {
  // The shape loader calls a pixel black when v < maxval / 2; after scaling that must be exactly
  // "pixel < 128", for odd and even maxval (checked offline for every maxval up to 65535).
  for (int maxval : {1, 2, 3, 10, 255, 256, 257, 1001, 65534, 65535}) {
    SCOPED_TRACE(maxval);
    // Every value 0..maxval once, in rows of 256 (the last row padded with maxval).
    const int rows = maxval / 256 + 1;
    std::string p5 = "P5 256 " + std::to_string(rows) + " " + std::to_string(maxval) + "\n";
    for (int i = 0; i < 256 * rows; ++i) {
      const int v = std::min(i, maxval);
      if (maxval > 255) p5 += static_cast<char>(v >> 8);
      p5 += static_cast<char>(v & 0xff);
    }
    const std::vector<int> px = pixels(p5, kOccupancy);
    ASSERT_EQ(px.size(), static_cast<std::size_t>(256 * rows));
    for (int v = 0; v <= maxval; ++v) {
      ASSERT_EQ(px[v], (v * 255 + maxval / 2) / maxval) << v;
      ASSERT_EQ(px[v] < 128, 2 * v < maxval) << v;
    }
  }
}

TEST(ImageDecode, RgbMeanVersusLuminance) {
  // Blue, green, red, (30, 60, 90), gray 200.
  const unsigned char rgb[15] = {0, 0, 255, 0, 255, 0, 255, 0, 0, 30, 60, 90, 200, 200, 200};
  const std::string bytes = png(5, 1, PNG_FORMAT_RGB, rgb);
  // Mean: (R + G + B + 1) / 3 -> 256 / 3 = 85 for each primary, 181 / 3 = 60, 200.
  EXPECT_EQ(pixels(bytes, kOccupancy), (std::vector<int>{85, 85, 85, 60, 200}));
  const std::vector<int> lum = pixels(bytes, kShape);
  ASSERT_EQ(lum.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(lum[i], luminance(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]), 2.0) << i;
  EXPECT_EQ(lum[4], 200);  // gray stays gray
  EXPECT_LT(lum[0], 128);  // blue is dark (~77) ...
  EXPECT_GT(lum[1], 128);  // ... green light (~219): the mean would make both 85
}

TEST(ImageDecode, GrayAlphaIgnoredVersusOverWhite) {
  // (gray, alpha): (0, 255), (0, 200), (100, 100), (0, 0).
  const unsigned char ga[8] = {0, 255, 0, 200, 100, 100, 0, 0};
  const std::string bytes = png(4, 1, PNG_FORMAT_GA, ga);
  EXPECT_EQ(pixels(bytes, kOccupancy), (std::vector<int>{0, 0, 100, 0}));
  // Over white: (g a + 255 (255 - a) + 127) / 255 -> 0; (14025 + 127) / 255 = 55;
  // (10000 + 39525 + 127) / 255 = 194; 255.
  EXPECT_EQ(pixels(bytes, kShape), (std::vector<int>{0, 55, 194, 255}));
  // The two other combinations: gray input has no colour to convert, so the gray rule does not matter.
  EXPECT_EQ(pixels(bytes, {GrayRule::kLuminance, AlphaRule::kIgnore}), (std::vector<int>{0, 0, 100, 0}));
  EXPECT_EQ(pixels(bytes, {GrayRule::kMeanRgb, AlphaRule::kOverWhite}), (std::vector<int>{0, 55, 194, 255}));
}

TEST(ImageDecode, RgbaAndPaletteWithAlpha) {
  // (0, 0, 255, 128), transparent white, opaque (90, 90, 90).
  const unsigned char rgba[12] = {0, 0, 255, 128, 255, 255, 255, 0, 90, 90, 90, 255};
  const std::string bytes = png(3, 1, PNG_FORMAT_RGBA, rgba);
  EXPECT_EQ(pixels(bytes, kOccupancy), (std::vector<int>{85, 255, 90}));
  // Mean over white: (85 128 + 255 127 + 127) / 255 = 43392 / 255 = 170.
  EXPECT_EQ(pixels(bytes, {GrayRule::kMeanRgb, AlphaRule::kOverWhite}), (std::vector<int>{170, 255, 90}));
  const std::vector<int> shape = pixels(bytes, kShape);
  const std::vector<int> lum = pixels(bytes, {GrayRule::kLuminance, AlphaRule::kIgnore});
  ASSERT_EQ(shape.size(), 3u);
  ASSERT_EQ(lum.size(), 3u);
  EXPECT_NEAR(lum[0], luminance(0, 0, 255), 2.0);
  EXPECT_EQ(shape[0], (lum[0] * 128 + 255 * 127 + 127) / 255);
  EXPECT_EQ(shape[1], 255);
  EXPECT_EQ(shape[2], 90);
  // Palette with alpha: entry 0 black at alpha 100, entry 1 opaque white; pixels 0, 1.
  const unsigned char cmap[8] = {0, 0, 0, 100, 255, 255, 255, 255};
  const unsigned char idx[2] = {0, 1};
  const std::string pal = png(2, 1, PNG_FORMAT_RGBA_COLORMAP, idx, cmap, 2);
  EXPECT_EQ(pixels(pal, kOccupancy), (std::vector<int>{0, 255}));
  EXPECT_EQ(pixels(pal, kShape), (std::vector<int>{155, 255}));  // (255 155 + 127) / 255 = 155
}

TEST(ImageDecode, MeanRgbRoundsToNearest) {
  // Sums 383, 382 and 385: means 127.67 -> 128 (white at the 128 threshold), 127.33 -> 127,
  // 128.33 -> 128. Truncation would make the first 127 and flip it to black.
  const unsigned char rgb[12] = {128, 128, 127, 255, 128, 127, 127, 255, 129, 128, 128, 255};
  EXPECT_EQ(pixels(png(3, 1, PNG_FORMAT_RGBA, rgb), kOccupancy), (std::vector<int>{128, 127, 128}));
}

TEST(ImageDecode, SixteenBitPng) {
  // 16-bit files are linear. Mean-RGB keeps the stored value: 32768 / 65535 * 255 = 127.5 -> 128.
  // Luminance re-encodes it: 0.5^(1/2.2) * 255 = 186.
  const png_uint_16 y[3] = {0, 32768, 65535};
  const std::string bytes = png(3, 1, PNG_FORMAT_LINEAR_Y, y);
  EXPECT_EQ(pixels(bytes, kOccupancy), (std::vector<int>{0, 128, 255}));
  EXPECT_EQ(pixels(bytes, kShape), (std::vector<int>{0, 186, 255}));
  // Gray + alpha (premultiplied input): gray 0.5 at alpha 0.5, then a fully transparent pixel.
  const png_uint_16 ya[4] = {16384, 32768, 0, 0};
  const std::string alpha = png(2, 1, PNG_FORMAT_LINEAR_Y_ALPHA, ya);
  // Premultiplication undone: 16384 / 32768 * 255 = 127.5 -> 128; the transparent pixel reads 255.
  EXPECT_EQ(pixels(alpha, kOccupancy), (std::vector<int>{128, 255}));
  // Mean over white, alpha 32768 -> 128: (128 128 + 255 127 + 127) / 255 = 191.
  EXPECT_EQ(pixels(alpha, {GrayRule::kMeanRgb, AlphaRule::kOverWhite}), (std::vector<int>{191, 255}));
  // Luminance over white: (186 128 + 255 127 + 127) / 255 = 220.
  EXPECT_EQ(pixels(alpha, kShape), (std::vector<int>{220, 255}));
}

TEST(ImageDecode, Errors) {
  struct Case {
    std::string bytes, message;  // message: a part of what()
  };
  const Case cases[] = {
      {"", "image file is empty"},
      {"hello", "not an image: not a PGM"},
      {"P2 0 3 255\n", "zero size (0 x 3)"},
      {"P5 20001 5 255\n", "too large (20001 x 5) (expected at most 20000 x 20000"},
      {"P2 3 ", "truncated PGM header: missing height"},
      {"P2 2x1 255 0 0", "malformed PGM header: height is 'x1'"},
      {"P2 99999999999 1 255", "PGM width 99999999999 out of range"},
      {"P2 1 1 70000 0", "PGM maxval 70000 out of range (expected 1..65535)"},
      {"P2 1 1 0 0", "PGM maxval 0 out of range"},
      {"P2 3 3 255\n0 0 0 0", "truncated PGM: 4 of 9 pixels (expected 3 x 3 pixels)"},
      {"P5 3 3 255\n\x01\x02", "truncated PGM: 2 of 9 pixels"},
      {"P5 2 1 255", "truncated PGM: no pixel data"},
      {"P5 2 1 255XY", "'XY' after maxval"},
      {"P2 2 1 255 0 x", "PGM pixel 2 of 2 is 'x' (expected an integer in 0..255)"},
      {"P2 2 1 255 +5 0", "PGM pixel 1 of 2 is '+5'"},
      {"P2 1 1 9 10", "PGM pixel value 10 above maxval (expected 0..9)"},
      {"P5 1 1 100\n\xc8", "PGM pixel value 200 above maxval"},  // binary samples too
  };
  for (const Case& c : cases) EXPECT_NE(errorOf(c.bytes).find(c.message), std::string::npos) << errorOf(c.bytes);
  // A PNG cut after its header, and a header bomb (IHDR claims 20000 x 20000 in a few bytes).
  std::vector<unsigned char> px(64 * 64, 0);
  const std::string full = png(64, 64, PNG_FORMAT_GRAY, px.data());
  EXPECT_NE(errorOf(full.substr(0, 40)).find("PNG does not decode"), std::string::npos);
  EXPECT_TRUE(pngTooSmallForHeader(57, 8, 0, 20000, 20000));
  EXPECT_FALSE(pngTooSmallForHeader(full.size(), 8, 0, 64, 64));
}

TEST(ImageDecode, FilesAndTheOccupancyReader) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swarmform_image_decode_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "a.pgm").string();
  std::ofstream(file, std::ios::binary) << "P2 2 1 10 5 10\n";
  EXPECT_EQ(readImageFile(file, kShape).pixels, (std::vector<std::uint8_t>{128, 255}));
  try {
    readImageFile((dir / "missing.png").string(), kOccupancy);
    ADD_FAILURE() << "a missing file decoded";
  } catch (const ImageDecodeError& e) {
    EXPECT_EQ(e.problem(), "cannot open the image file (not found)");
    EXPECT_EQ(e.expected(), "an existing PGM or PNG file");
  }
  EXPECT_THROW(readImageFile(dir.string(), kOccupancy), ImageDecodeError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::core
