// Image loading (PGM P2/P5, PNG of several colour types), every image error, polygon rasterisation.
#include "formation/shape_raster.h"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "test/common/png_bytes.h"

namespace sf = swarmform::formation;
using swarmform::core::InputError;
using swarmform::core::Vec2;

namespace {

std::filesystem::path tmpDir() {
  auto d = std::filesystem::temp_directory_path() / ("swarmform_formation_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::string p = (tmpDir() / name).string();
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Expects InputError whose message names `file` and contains `needle`.
template <class F>
void expectInputError(F f, const std::string& file, const std::string& needle) {
  try {
    f();
    FAIL() << "no exception, expected: " << needle;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
  }
}

// Writes a PNG through libpng's simplified API in the given format from 8-bit or 16-bit samples.
std::string writePng(const std::string& name, int w, int h, png_uint_32 format, const void* pixels,
                     const void* colormap = nullptr, int colormap_entries = 0) {
  const std::string p = (tmpDir() / name).string();
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = format;
  img.colormap_entries = colormap_entries;
  EXPECT_TRUE(png_image_write_to_file(&img, p.c_str(), 0, pixels, 0, colormap)) << img.message;
  return p;
}

// Assembles a PNG by hand (any bit depth / colour type libpng's simplified writer cannot make):
// unfiltered scanlines `rows` (without the filter byte), zlib-compressed into one IDAT.
std::string handPng(int w, int h, int bit_depth, int colour_type, const std::vector<std::string>& rows,
                    const std::string& extra_chunks = "") {
  std::string raw;
  for (const auto& r : rows) raw += std::string(1, '\0') + r;
  uLongf len = compressBound(raw.size());
  std::string z(len, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &len, reinterpret_cast<const Bytef*>(raw.data()), raw.size());
  z.resize(len);
  const std::string ihdr =
      swarmform::test::be32(w) + swarmform::test::be32(h) + std::string{char(bit_depth), char(colour_type), 0, 0, 0};
  return swarmform::test::kPngSignature + swarmform::test::pngChunk("IHDR", ihdr) + extra_chunks +
         swarmform::test::pngChunk("IDAT", z) + swarmform::test::pngChunk("IEND", "");
}

std::vector<int> blackBits(const sf::ShapeRaster& r) { return {r.black.begin(), r.black.end()}; }

}  // namespace

TEST(ShapeImage, PgmP2WithCommentsAndThreshold) {
  // maxval 10: black when value < 5, i.e. 0..4 black, 5..10 white (5 is exactly half: white).
  const auto p = writeFile("a.pgm", "P2\n# a comment\n3 2 # trailing comment\n10\n0 4 5\n10 # c\n 3 6\n");
  const sf::ShapeRaster r = sf::loadShapeImage(p);
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(blackBits(r), (std::vector<int>{1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(r.blackCount(), 3u);
  EXPECT_TRUE(r.isBlack(0, 0));
  EXPECT_FALSE(r.isBlack(2, 0));
  EXPECT_TRUE(r.isBlack(1, 1));
  EXPECT_FALSE(r.isBlack(-1, 0));
  EXPECT_FALSE(r.isBlack(3, 0));
}

TEST(ShapeImage, PgmP5EightAndSixteenBitAndMaxvalOne) {
  // 8-bit: 127 < 127.5 black, 128 white.
  std::string b8 = "P5 2 2 255\n";
  b8 += std::string{char(127), char(128), char(0), char(255)};
  EXPECT_EQ(blackBits(sf::loadShapeImage(writeFile("b8.pgm", b8))), (std::vector<int>{1, 0, 1, 0}));
  // 16-bit big endian, maxval 1000: 499 black, 500 white, 0x0100 = 256 black, 999 white.
  std::string b16 = "P5\n#c\n4 1\n1000\n";
  for (int v : {499, 500, 256, 999}) b16 += std::string{char(v >> 8), char(v & 0xff)};
  EXPECT_EQ(blackBits(sf::loadShapeImage(writeFile("b16.pgm", b16))), (std::vector<int>{1, 0, 1, 0}));
  // maxval 1: 0 black, 1 white.
  EXPECT_EQ(blackBits(sf::loadShapeImage(writeFile("m1.pgm", "P2 2 1 1 0 1"))), (std::vector<int>{1, 0}));
  // maxval 65535.
  std::string big = "P5 2 1 65535\n";
  for (int v : {32767, 32768}) big += std::string{char(v >> 8), char(v & 0xff)};
  EXPECT_EQ(blackBits(sf::loadShapeImage(writeFile("m65535.pgm", big))), (std::vector<int>{1, 0}));
}

TEST(ShapeImage, PngGrayRgbAlphaPaletteSixteenBit) {
  {  // 8-bit gray
    const unsigned char px[4] = {0, 127, 128, 255};
    const auto p = writePng("g.png", 4, 1, PNG_FORMAT_GRAY, px);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 1, 0, 0}));
  }
  {  // RGB: luminance, not a channel mean. Pure blue (Y = 0.07, sRGB gray ~ 76) is black, pure green
     // (Y = 0.72, sRGB gray ~ 219) white: a plain (R+G+B)/3 would make both black (85).
    const unsigned char px[9] = {0, 0, 255, 0, 255, 0, 255, 255, 255};
    const auto p = writePng("rgb.png", 3, 1, PNG_FORMAT_RGB, px);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 0, 0}));
  }
  {  // Gray + alpha, composited over white: black opaque -> black; black fully transparent -> white;
     // black at alpha 200 -> 255 (55/255) = 55 -> black; black at alpha 100 -> 155 -> white.
    const unsigned char px[8] = {0, 255, 0, 0, 0, 200, 0, 100};
    const auto p = writePng("ga.png", 4, 1, PNG_FORMAT_GA, px);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 0, 1, 0}));
  }
  {  // RGBA
    const unsigned char px[8] = {0, 0, 0, 255, 255, 255, 255, 255};
    const auto p = writePng("rgba.png", 2, 1, PNG_FORMAT_RGBA, px);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 0}));
  }
  {  // 16-bit linear gray (stripped to 8 bits by the reader): 0 -> black, 65535 -> white.
    const png_uint_16 px[2] = {0, 65535};
    const auto p = writePng("g16.png", 2, 1, PNG_FORMAT_LINEAR_Y, px);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 0}));
  }
  {  // Palette (colour-mapped) image: indices 1, 0, 1 with entry 0 white, entry 1 black.
    const unsigned char cmap[6] = {255, 255, 255, 0, 0, 0};
    const unsigned char idx[3] = {1, 0, 1};
    const auto p = writePng("pal.png", 3, 1, PNG_FORMAT_RGB_COLORMAP, idx, cmap, 2);
    EXPECT_EQ(blackBits(sf::loadShapeImage(p)), (std::vector<int>{1, 0, 1}));
  }
}

TEST(ShapeImage, PngLowBitDepthSixteenBitRgbAndPaletteAlpha) {
  // 1-bit gray, 8 x 2: bits 1 = white. Row 0 = 0b10100000 (white, black, white, black x 5),
  // row 1 = 0b11111110 (seven white, one black).
  const auto p1 = writeFile("g1.png", handPng(8, 2, 1, 0, {std::string(1, char(0xA0)), std::string(1, char(0xFE))}));
  EXPECT_EQ(blackBits(sf::loadShapeImage(p1)), (std::vector<int>{0, 1, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1}));
  // 16-bit RGB (big endian), 2 x 1: (0x2000, 0x2000, 0x2000) dark -> black; (0xFFFF, 0xFFFF, 0xFFFF) white.
  const std::string px16 = std::string{0x20, 0, 0x20, 0, 0x20, 0} + std::string(6, char(0xff));
  const auto p16 = writeFile("rgb16.png", handPng(2, 1, 16, 2, {px16}));
  EXPECT_EQ(blackBits(sf::loadShapeImage(p16)), (std::vector<int>{1, 0}));
  // 2-bit palette with transparency (tRNS): entries 0 black opaque, 1 black fully transparent (-> white
  // over the white background), 2 white. Pixels 0, 1, 2, 0 packed in one byte: 00 01 10 00.
  const std::string plte =
      swarmform::test::pngChunk("PLTE", std::string{0, 0, 0, 0, 0, 0} + std::string(3, char(0xff)));
  const std::string trns = swarmform::test::pngChunk("tRNS", std::string{char(0xff), 0, char(0xff)});
  const auto pp = writeFile("pal2.png", handPng(4, 1, 2, 3, {std::string(1, char(0x18))}, plte + trns));
  EXPECT_EQ(blackBits(sf::loadShapeImage(pp)), (std::vector<int>{1, 0, 0, 1}));
}

TEST(ShapeImage, EveryError) {
  const std::string dir = tmpDir().string();
  const std::string missing = dir + "/does_not_exist.pgm";
  expectInputError([&] { sf::loadShapeImage(missing); }, missing, "not found");
  expectInputError([&] { sf::loadShapeImage(dir); }, dir, "directory");
  const auto txt = writeFile("text.pgm", "hello world");
  expectInputError([&] { sf::loadShapeImage(txt); }, txt, "not an image");
  const auto empty = writeFile("empty.png", "");
  expectInputError([&] { sf::loadShapeImage(empty); }, empty, "empty");
  const auto zero = writeFile("zero.pgm", "P2 0 3 255\n");
  expectInputError([&] { sf::loadShapeImage(zero); }, zero, "zero size");
  const auto huge = writeFile("huge.pgm", "P5 20001 5 255\n");
  expectInputError([&] { sf::loadShapeImage(huge); }, huge, "too large");
  const auto trunc5 = writeFile("trunc5.pgm", "P5 3 3 255\n\x01\x02");
  expectInputError([&] { sf::loadShapeImage(trunc5); }, trunc5, "truncated");
  const auto trunc2 = writeFile("trunc2.pgm", "P2 3 3 255\n0 0 0 0");
  expectInputError([&] { sf::loadShapeImage(trunc2); }, trunc2, "truncated");
  const auto hdr = writeFile("hdr.pgm", "P2 3 ");
  expectInputError([&] { sf::loadShapeImage(hdr); }, hdr, "truncated");
  const auto maxv = writeFile("maxv.pgm", "P2 1 1 70000 0");
  expectInputError([&] { sf::loadShapeImage(maxv); }, maxv, "maxval");
  const auto maxv0 = writeFile("maxv0.pgm", "P2 1 1 0 0");
  expectInputError([&] { sf::loadShapeImage(maxv0); }, maxv0, "maxval");
  const auto above = writeFile("above.pgm", "P2 1 1 9 10");
  expectInputError([&] { sf::loadShapeImage(above); }, above, "above maxval");
  const auto white = writeFile("white.pgm", "P2 2 1 255 255 200");
  expectInputError([&] { sf::loadShapeImage(white); }, white, "shape has no black pixels");
  {  // a white PNG
    const unsigned char px[2] = {255, 255};
    const auto p = writePng("white.png", 2, 1, PNG_FORMAT_GRAY, px);
    expectInputError([&] { sf::loadShapeImage(p); }, p, "shape has no black pixels");
  }
  {  // a truncated PNG: the valid file cut after its header chunk
    std::vector<unsigned char> px(64 * 64, 0);
    const auto p = writePng("full.png", 64, 64, PNG_FORMAT_GRAY, px.data());
    const std::string bytes = slurp(p);
    const auto t = writeFile("truncated.png", bytes.substr(0, 40));
    expectInputError([&] { sf::loadShapeImage(t); }, t, "PNG");
  }
  {  // a PNG whose IHDR claims 30000 x 4 (valid CRC): refused as too large before reading pixels
    const std::string png = swarmform::test::headerOnlyPng(30000, 4, 8, 0);
    const auto p = writeFile("wide.png", png);
    expectInputError([&] { sf::loadShapeImage(p); }, p, "too large");
  }
}

TEST(ShapeImage, WritePgmRoundTrip) {
  sf::ShapeRaster r;
  r.width = 3;
  r.height = 2;
  r.black = {1, 0, 1, 0, 0, 1};
  const std::string p = (tmpDir() / "rt.pgm").string();
  sf::writePgm(r, p);
  EXPECT_EQ(slurp(p).substr(0, 11), "P5\n3 2\n255\n");
  const sf::ShapeRaster back = sf::loadShapeImage(p);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.black, r.black);
}

TEST(Polygon, SquareAndHoleByHand) {
  // A 4 x 4 square at cell size 1: bounding box 4 x 4 -> 16 cells, all centres inside.
  const std::vector<Vec2> sq = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  sf::ShapeRaster r = sf::rasterizePolygon({sq}, 1.0);
  EXPECT_EQ(r.width, 4);
  EXPECT_EQ(r.height, 4);
  EXPECT_EQ(r.blackCount(), 16u);
  // A 2 x 2 hole in the middle removes the 4 centre cells (centres at 1.5 and 2.5).
  const std::vector<Vec2> hole = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  r = sf::rasterizePolygon({sq, hole}, 1.0);
  EXPECT_EQ(r.blackCount(), 12u);
  EXPECT_FALSE(r.isBlack(1, 1));
  EXPECT_FALSE(r.isBlack(2, 2));
  EXPECT_TRUE(r.isBlack(0, 0));
  EXPECT_TRUE(r.isBlack(3, 1));
}

TEST(Polygon, TriangleOrientationAndCentring) {
  // Right triangle (0,0), (4,0), (0,4) at cell 1: 4 x 4 raster; a cell (c, r) has its centre at
  // x = c + 0.5, y = 3.5 - r and is inside when x + y < 4: c + 0.5 + 3.5 - r < 4 <=> c < r.
  // Row 0 (top): none; row 1: c = 0; row 2: c = 0, 1; row 3: c = 0..2 -> 6 cells.
  const sf::ShapeRaster r = sf::rasterizePolygon({{{0, 0}, {4, 0}, {0, 4}}}, 1.0);
  ASSERT_EQ(r.width, 4);
  ASSERT_EQ(r.height, 4);
  EXPECT_EQ(r.blackCount(), 6u);
  for (int row = 0; row < 4; ++row)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(r.isBlack(c, row), c < row) << c << "," << row;
  // Cell size 1.5 on a 4-wide box: ceil(4 / 1.5) = 3 cells, the 4.5 m grid centred on the box:
  // centres at x = 2 + (c - 1) 1.5 = 0.5, 2, 3.5.
  const sf::ShapeRaster r2 = sf::rasterizePolygon({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}, 1.5);
  EXPECT_EQ(r2.width, 3);
  EXPECT_EQ(r2.blackCount(), 9u);
}

TEST(Polygon, Errors) {
  expectInputError(
      [] {
        sf::rasterizePolygon({{{0, 0}, {0.1, 0}, {0, 0.1}}}, 1.0, "tiny.yaml");
      },
      "tiny.yaml", "covers no cell");
  expectInputError([] { sf::rasterizePolygon({{{0, 0}, {1, 0}}}, 1.0, "two.yaml"); }, "two.yaml", "at least 3");
  expectInputError(
      [] {
        sf::rasterizePolygon({{{0, 0}, {1, 0}, {0, 1}}}, 0.0, "zero.yaml");
      },
      "zero.yaml", "cell size");
  expectInputError([] { sf::rasterizePolygon({}, 1.0, "none.yaml"); }, "none.yaml", "no ring");
  expectInputError(
      [] {
        sf::rasterizePolygon({{{0, 0}, {1e6, 0}, {0, 1e6}}}, 1.0, "big.yaml");
      },
      "big.yaml", "too large");
}

TEST(ShapeFile, YamlPolygonAndErrors) {
  const auto p = writeFile("sq.yaml",
                           "polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]\n"
                           "holes: [[[1, 1], [3, 1], [3, 3], [1, 3]]]\n"
                           "cell_size: 1.0\n");
  EXPECT_EQ(sf::loadShapeFile(p).blackCount(), 12u);
  const auto bad = writeFile("bad.yaml", "polygon: [[0, 0], [4, 0], [4, 4]]\ncell_size: 1.0\ncolour: red\n");
  expectInputError([&] { sf::loadShapeFile(bad); }, bad + ":3", "unknown key");
  const auto nocell = writeFile("nocell.yaml", "polygon: [[0, 0], [4, 0], [4, 4]]\n");
  expectInputError([&] { sf::loadShapeFile(nocell); }, nocell, "cell_size");
  const auto badpt = writeFile("badpt.yaml", "polygon:\n  - [0, 0]\n  - [4, x]\n  - [4, 4]\ncell_size: 1\n");
  expectInputError([&] { sf::loadShapeFile(badpt); }, badpt + ":3", "non-numeric");
  expectInputError([&] { sf::loadShapeFile("shape.bmp"); }, "shape.bmp", "unknown shape file type");
  const auto pgm = writeFile("viaext.pgm", "P2 1 1 1 0");
  EXPECT_EQ(sf::loadShapeFile(pgm).blackCount(), 1u);
}

TEST(BundledShapes, LoadWithSensibleSizesAndSymmetry) {
  const std::string dir = std::string(SWARMFORM_SOURCE_DIR) + "/data/shapes/";
  for (const char* name : {"snowflake.pgm", "star.yaml", "letter_a.yaml", "ring.yaml"}) {
    const sf::ShapeRaster r = sf::loadShapeFile(dir + name);
    EXPECT_GE(r.blackCount(), 150u) << name;
    EXPECT_LE(r.blackCount(), 400u) << name;
  }
  // The snowflake (an arm pointing up) is mirror-symmetric about both axes, and six-fold: rotating a
  // black pixel centre by 60 degrees lands on a black pixel or next to one (pixelation).
  const sf::ShapeRaster s = sf::loadShapeFile(dir + "snowflake.pgm");
  ASSERT_EQ(s.width, s.height);
  const int n = s.width;
  int mismatched = 0, black = 0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      EXPECT_EQ(s.isBlack(c, r), s.isBlack(n - 1 - c, r));
      EXPECT_EQ(s.isBlack(c, r), s.isBlack(c, n - 1 - r));
      if (!s.isBlack(c, r)) continue;
      ++black;
      const double h = (n - 1) / 2.0, x = c - h, y = h - r;
      const double a = 3.14159265358979 / 3;
      const double xr = std::cos(a) * x - std::sin(a) * y, yr = std::sin(a) * x + std::cos(a) * y;
      const int cr = static_cast<int>(std::lround(xr + h)), rr = static_cast<int>(std::lround(h - yr));
      bool near = false;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) near = near || s.isBlack(cr + dc, rr + dr);
      mismatched += !near;
    }
  EXPECT_EQ(mismatched, 0) << "of " << black;
}
