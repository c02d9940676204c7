#pragma once
// The one image decoder for raster inputs (occupancy maps in collision/, shape images in
// formation/): P2/P5 PGM (maxval 1..65535, 8- or 16-bit samples) and PNG (any bit depth and colour
// type, palette and tRNS included), decoded to 8-bit gray with a caller-chosen conversion.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmform::core {

// How colour pixels become gray (PNG only; a PGM is gray already).
enum class GrayRule {
  kMeanRgb,    // (R + G + B) / 3 of the stored values (ROS map_server). 16-bit PNGs are read as
               // stored (linear), scaled to 0..255.
  kLuminance,  // libpng's luminance (colour converted in linear light, result sRGB-encoded); 16-bit
               // PNGs are linear and re-encoded to sRGB like any other.
};

// What happens to a PNG alpha channel (palette tRNS included).
enum class AlphaRule {
  kIgnore,     // the stored gray is kept whatever the alpha (a fully transparent 16-bit pixel reads
               // 255: its colour does not survive libpng's premultiplication)
  kOverWhite,  // composited over white: round((gray * alpha + 255 * (255 - alpha)) / 255)
};

struct ImageDecodeOptions {
  GrayRule gray = GrayRule::kMeanRgb;
  AlphaRule alpha = AlphaRule::kIgnore;
};

// 8-bit gray, row 0 on top, row-major.
struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
};

constexpr int kMaxImageSide = 20000;

// A decoding failure. what() is "problem (expected ...)" (no file name: callers add it);
// problem() and expected() give the parts for an InputError.
class ImageDecodeError : public std::runtime_error {
 public:
  explicit ImageDecodeError(const std::string& problem, const std::string& expected = "");
  const std::string& problem() const { return problem_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string problem_, expected_;
};

// Decodes the bytes of a PGM or PNG file (told apart by content). PGM samples v become
// (v * 255 + maxval / 2) / maxval, so "v < maxval / 2" and "pixel < 128" agree exactly.
// Throws ImageDecodeError: not an image, empty, zero or more than kMaxImageSide pixels a side, a
// malformed or truncated PGM, a sample above maxval, a PNG that libpng refuses or that is too short
// for its header.
GrayImage decodeImage(const std::string& bytes, const ImageDecodeOptions& options);
// Reads `path` and decodes it; a missing file, a directory or a read error also throw ImageDecodeError.
GrayImage readImageFile(const std::string& path, const ImageDecodeOptions& options);

// True when a PNG of `file_bytes` bytes cannot hold the pixels its IHDR header (bit depth, colour
// type, size) announces: deflate compresses at most ~1032:1, so such a file is truncated. Checking
// this before allocating the pixel buffer stops "header bombs" (a 57-byte file claiming 20000^2).
bool pngTooSmallForHeader(std::size_t file_bytes, unsigned bit_depth, unsigned color_type, std::uint32_t width,
                          std::uint32_t height);

}  // namespace swarmform::core
