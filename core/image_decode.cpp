// PGM and PNG decoding to 8-bit gray (see image_decode.h for the conversion rules).
#include "core/image_decode.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/input_file.h"

namespace swarmform::core {

namespace {

std::string withExpected(const std::string& problem, const std::string& expected) {
  return expected.empty() ? problem : problem + " (expected " + expected + ")";
}

std::string sizeText(long long w, long long h) { return std::to_string(w) + " x " + std::to_string(h); }

void checkSize(long long w, long long h) {
  if (w <= 0 || h <= 0) throw ImageDecodeError("image has zero size (" + sizeText(w, h) + ")", "width and height >= 1");
  if (w > kMaxImageSide || h > kMaxImageSide)
    throw ImageDecodeError("image too large (" + sizeText(w, h) + ")",
                           "at most " + sizeText(kMaxImageSide, kMaxImageSide) + " pixels");
}

// ---------------------------------------------------------------------------------------------
// PGM (netpbm): "P2"/"P5", width, height, maxval as decimal integers separated by white space and
// '#' comments (to the end of the line); P5 then has one white-space byte and the raw samples
// (big-endian 16-bit when maxval > 255), P2 the samples as decimal integers.

class PgmReader {
 public:
  explicit PgmReader(const std::string& data) : d_(data) {}

  std::size_t pos = 2;  // after the magic

  void skipSpaceAndComments() {
    while (pos < d_.size()) {
      if (d_[pos] == '#') {
        while (pos < d_.size() && d_[pos] != '\n' && d_[pos] != '\r') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(d_[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
  }
  bool atEnd() const { return pos >= d_.size(); }
  bool atDigit() const { return pos < d_.size() && std::isdigit(static_cast<unsigned char>(d_[pos])); }
  // The text at pos up to the next white space (at most 16 characters), for messages.
  std::string word() const {
    std::size_t e = pos;
    while (e < d_.size() && e - pos < 16 && !std::isspace(static_cast<unsigned char>(d_[e]))) ++e;
    return d_.substr(pos, e - pos);
  }
  // Reads a run of digits at pos (the caller checked atDigit()); false when it exceeds 2^31 - 1.
  bool digits(long long& v) {
    v = 0;
    bool fits = true;
    while (atDigit()) {
      if (fits) v = v * 10 + (d_[pos] - '0');
      if (v > std::numeric_limits<int>::max()) fits = false;
      ++pos;
    }
    return fits;
  }

  long long headerNumber(const char* what) {
    skipSpaceAndComments();
    if (atEnd())
      throw ImageDecodeError(std::string("truncated PGM header: missing ") + what,
                             "P2/P5, width, height, maxval, then the pixels");
    if (!atDigit())
      throw ImageDecodeError(std::string("malformed PGM header: ") + what + " is '" + word() + "'",
                             "a non-negative integer");
    const std::string text = word();
    long long v = 0;
    if (!digits(v))
      throw ImageDecodeError(std::string("PGM ") + what + " " + text + " out of range", "a value below 2^31");
    return v;
  }

 private:
  const std::string& d_;
};

GrayImage decodePgm(const std::string& data) {
  const bool binary = data[1] == '5';
  PgmReader in(data);
  const long long w = in.headerNumber("width");
  const long long h = in.headerNumber("height");
  checkSize(w, h);
  const long long maxval = in.headerNumber("maxval");
  if (maxval < 1 || maxval > 65535)
    throw ImageDecodeError("PGM maxval " + std::to_string(maxval) + " out of range", "1..65535");

  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::string want = sizeText(w, h) + " pixels";
  const std::string range = "0.." + std::to_string(maxval);
  auto aboveMaxval = [&](const std::string& value) {
    return ImageDecodeError("PGM pixel value " + value + " above maxval", range);
  };
  // Rounded to 0..255; v < maxval / 2 exactly when the result is < 128 (odd and even maxval).
  const auto m = static_cast<std::uint32_t>(maxval);
  auto scale = [m](std::uint32_t v) { return static_cast<std::uint8_t>((v * 255u + m / 2u) / m); };
  img.pixels.resize(n);
  if (binary) {
    if (in.atEnd()) throw ImageDecodeError("truncated PGM: no pixel data", want);
    if (!std::isspace(static_cast<unsigned char>(data[in.pos])))
      throw ImageDecodeError("malformed PGM header: '" + in.word() + "' after maxval",
                             "one white-space byte, then the pixels");
    const std::size_t pos = in.pos + 1;
    const std::size_t bytes = maxval < 256 ? 1 : 2;
    if (data.size() - pos < n * bytes)
      throw ImageDecodeError(
          "truncated PGM: " + std::to_string((data.size() - pos) / bytes) + " of " + std::to_string(n) + " pixels",
          want);
    const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + pos;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = bytes == 1 ? p[i] : (static_cast<std::uint32_t>(p[2 * i]) << 8) | p[2 * i + 1];
      if (v > m) throw aboveMaxval(std::to_string(v));
      img.pixels[i] = scale(v);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      in.skipSpaceAndComments();
      if (in.atEnd())
        throw ImageDecodeError("truncated PGM: " + std::to_string(i) + " of " + std::to_string(n) + " pixels", want);
      if (!in.atDigit())
        throw ImageDecodeError(
            "PGM pixel " + std::to_string(i + 1) + " of " + std::to_string(n) + " is '" + in.word() + "'",
            "an integer in " + range);
      const std::string text = in.word();
      long long v = 0;
      if (!in.digits(v) || v > maxval) throw aboveMaxval(text);
      img.pixels[i] = scale(static_cast<std::uint32_t>(v));
    }
  }
  return img;
}

// ---------------------------------------------------------------------------------------------
// PNG through libpng's simplified API (expands palettes and low bit depths, applies tRNS).

// Frees the png_image on every exit (a second free after png_image_finish_read is a no-op).
struct PngImage {
  png_image png{};
  PngImage() { png.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&png); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

std::uint8_t overWhite(unsigned gray, unsigned alpha) {
  return static_cast<std::uint8_t>((gray * alpha + 255u * (255u - alpha) + 127u) / 255u);
}

GrayImage decodePng(const std::string& data, const ImageDecodeOptions& options) {
  PngImage guard;
  png_image& png = guard.png;
  if (!png_image_begin_read_from_memory(&png, data.data(), data.size()))
    throw ImageDecodeError(std::string("PNG does not decode: ") + png.message, "a valid PNG file");
  checkSize(png.width, png.height);
  // IHDR is the first chunk (libpng checked it): bit depth at byte 24, colour type at 25.
  if (data.size() >= 26 && pngTooSmallForHeader(data.size(), static_cast<unsigned char>(data[24]),
                                                static_cast<unsigned char>(data[25]), png.width, png.height))
    throw ImageDecodeError("truncated PNG: " + sizeText(png.width, png.height) + " pixels in a " +
                               std::to_string(data.size()) + "-byte file",
                           "a complete PNG file");
  GrayImage img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  img.pixels.resize(n);
  auto finish = [&](void* buffer) {
    if (!png_image_finish_read(&png, nullptr, buffer, 0, nullptr))
      throw ImageDecodeError(std::string("PNG does not decode (truncated or corrupt): ") + png.message,
                             "a complete PNG file");
  };
  const bool over_white = options.alpha == AlphaRule::kOverWhite;
  if (options.gray == GrayRule::kLuminance) {
    png.format = PNG_FORMAT_GA;  // 8-bit gray + alpha, sRGB-encoded, not premultiplied
    std::vector<png_byte> ga(PNG_IMAGE_SIZE(png));
    finish(ga.data());
    for (std::size_t i = 0; i < n; ++i) img.pixels[i] = over_white ? overWhite(ga[2 * i], ga[2 * i + 1]) : ga[2 * i];
  } else if (png.format & PNG_FORMAT_FLAG_LINEAR) {
    // 16-bit files: libpng treats them as linear; reading them as 8-bit sRGB would re-encode the
    // values, so read 16-bit linear (alpha-premultiplied) and undo the premultiplication.
    png.format = PNG_FORMAT_LINEAR_RGB_ALPHA;
    std::vector<std::uint16_t> rgba(PNG_IMAGE_SIZE(png) / 2);
    finish(rgba.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double a = rgba[4 * i + 3];
      const double mean = (static_cast<double>(rgba[4 * i]) + rgba[4 * i + 1] + rgba[4 * i + 2]) / 3.0;
      const auto gray = a > 0 ? static_cast<std::uint8_t>(std::lround(std::min(255.0, mean / a * 255.0))) : 255;
      img.pixels[i] = over_white ? overWhite(gray, (rgba[4 * i + 3] * 255u + 32767u) / 65535u) : gray;
    }
  } else {
    png.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
    finish(rgba.data());
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned gray = (rgba[4 * i] + rgba[4 * i + 1] + rgba[4 * i + 2] + 1u) / 3u;
      img.pixels[i] = over_white ? overWhite(gray, rgba[4 * i + 3]) : static_cast<std::uint8_t>(gray);
    }
  }
  return img;
}

}  // namespace

ImageDecodeError::ImageDecodeError(const std::string& problem, const std::string& expected)
    : std::runtime_error(withExpected(problem, expected)), problem_(problem), expected_(expected) {}

bool pngTooSmallForHeader(std::size_t file_bytes, unsigned bit_depth, unsigned color_type, std::uint32_t width,
                          std::uint32_t height) {
  const unsigned channels = color_type == 2 ? 3 : color_type == 4 ? 2 : color_type == 6 ? 4 : 1;
  const double row_bytes = 1.0 + std::ceil(static_cast<double>(width) * channels * bit_depth / 8.0);
  const double raw = static_cast<double>(height) * row_bytes;
  return raw > 1032.0 * static_cast<double>(file_bytes) + 1024.0;
}

GrayImage decodeImage(const std::string& bytes, const ImageDecodeOptions& options) {
  static const unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) return decodePgm(bytes);
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0) return decodePng(bytes, options);
  if (bytes.empty()) throw ImageDecodeError("image file is empty", "a P2/P5 PGM or a PNG file");
  throw ImageDecodeError("not an image: not a PGM (P2/P5) or PNG signature", "a P2/P5 PGM or a PNG file");
}

GrayImage readImageFile(const std::string& path, const ImageDecodeOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found)
    throw ImageDecodeError("cannot open the image file (not found)", "an existing PGM or PNG file");
  if (st.type() == fs::file_type::directory)
    throw ImageDecodeError("cannot open the image file (it is a directory)", "a PGM or PNG file");
  if (st.type() != fs::file_type::regular)
    throw ImageDecodeError("the image file is not a regular file (a FIFO, socket or device)", "a PGM or PNG file");
  if (fs::file_size(path, ec) > kMaxDataFileBytes)
    throw ImageDecodeError("the image file is over the input limit of " + byteLimitText(kMaxDataFileBytes),
                           "a file of at most " + byteLimitText(kMaxDataFileBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageDecodeError("cannot open the image file for reading");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ImageDecodeError("error while reading the image file");
  return decodeImage(data, options);
}

}  // namespace swarmform::core
