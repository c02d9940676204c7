// Shape rasters: image loading (PGM, PNG), polygon rasterisation, PGM writing.
#include "formation/shape_raster.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "collision/builder_util.h"
#include "collision/error.h"

namespace swarmform::formation {

using collision::InputError;

namespace {

constexpr long long kMaxSide = 20000;  // refuse larger images before allocating

void checkSize(const std::string& path, long long w, long long h) {
  if (w <= 0 || h <= 0)
    throw InputError(path, 0, "image has zero size (" + std::to_string(w) + " x " + std::to_string(h) + ")",
                     "width and height >= 1");
  if (w > kMaxSide || h > kMaxSide)
    throw InputError(path, 0, "image too large (" + std::to_string(w) + " x " + std::to_string(h) + ")",
                     "at most 20000 x 20000 pixels");
}

void requireBlack(const ShapeRaster& r, const std::string& path) {
  if (r.blackCount() == 0)
    throw InputError(path, 0, "shape has no black pixels", "at least one pixel darker than half the maximum");
}

// PGM header token reader: skips whitespace and '#' comments (to end of line).
class PgmHeader {
 public:
  PgmHeader(const std::string& data, const std::string& path) : d_(data), path_(path) {}
  std::size_t pos = 2;  // after the magic

  long long number(const char* what) {
    for (;;) {
      while (pos < d_.size() && std::isspace(static_cast<unsigned char>(d_[pos]))) ++pos;
      if (pos < d_.size() && d_[pos] == '#') {
        while (pos < d_.size() && d_[pos] != '\n' && d_[pos] != '\r') ++pos;
        continue;
      }
      break;
    }
    if (pos >= d_.size()) throw InputError(path_, 0, std::string("truncated PGM header: missing ") + what);
    if (!std::isdigit(static_cast<unsigned char>(d_[pos])))
      throw InputError(path_, 0, std::string("malformed PGM header at ") + what, "a non-negative integer");
    long long v = 0;
    while (pos < d_.size() && std::isdigit(static_cast<unsigned char>(d_[pos]))) {
      v = v * 10 + (d_[pos] - '0');
      if (v > std::numeric_limits<int>::max())
        throw InputError(path_, 0, std::string("PGM ") + what + " out of range", "a value below 2^31");
      ++pos;
    }
    return v;
  }

 private:
  const std::string& d_;
  const std::string& path_;
};

ShapeRaster loadPgm(const std::string& data, const std::string& path) {
  const bool binary = data[1] == '5';
  PgmHeader hdr(data, path);
  const long long w = hdr.number("width");
  const long long h = hdr.number("height");
  checkSize(path, w, h);
  const long long maxval = hdr.number("maxval");
  if (maxval < 1 || maxval > 65535)
    throw InputError(path, 0, "PGM maxval " + std::to_string(maxval) + " out of range", "1..65535");

  ShapeRaster r;
  r.width = static_cast<int>(w);
  r.height = static_cast<int>(h);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  // Black when value < maxval / 2, i.e. 2 * value < maxval (integer-exact).
  if (binary) {
    std::size_t pos = hdr.pos;
    if (pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[pos])))
      throw InputError(path, 0, "truncated PGM: no pixel data");
    ++pos;  // exactly one whitespace byte before the raster
    const std::size_t bytes = maxval < 256 ? 1 : 2;
    if (data.size() - pos < n * bytes)
      throw InputError(
          path, 0,
          "truncated PGM: " + std::to_string((data.size() - pos) / bytes) + " of " + std::to_string(n) + " pixels",
          std::to_string(w) + " x " + std::to_string(h) + " pixels");
    r.black.resize(n);
    const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + pos;
    for (std::size_t i = 0; i < n; ++i) {
      const long long v = bytes == 1 ? p[i] : (static_cast<long long>(p[2 * i]) << 8) | p[2 * i + 1];
      r.black[i] = 2 * v < maxval ? 1 : 0;
    }
  } else {
    r.black.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      long long v = 0;
      try {
        v = hdr.number("pixel value");
      } catch (const InputError&) {
        if (hdr.pos >= data.size())
          throw InputError(path, 0, "truncated PGM: " + std::to_string(i) + " of " + std::to_string(n) + " pixels",
                           std::to_string(w) + " x " + std::to_string(h) + " pixels");
        throw;
      }
      if (v > maxval)
        throw InputError(path, 0, "PGM pixel value " + std::to_string(v) + " above maxval",
                         "0.." + std::to_string(maxval));
      r.black[i] = 2 * v < maxval ? 1 : 0;
    }
  }
  return r;
}

// Deflate cannot compress better than 1032:1, so a PNG whose header promises more raw scanline bytes
// than 1032 x its file size is truncated: refuse it before allocating the pixel buffer (a 57-byte file
// claiming 20000 x 20000 pixels would otherwise allocate 800 MB first). IHDR is the first chunk
// (libpng checked it): width, height at bytes 16..23, bit depth at 24, colour type at 25.
void checkPngDataSize(const std::string& data, const std::string& path, unsigned w, unsigned h) {
  if (data.size() < 26) return;
  if (collision::build::pngTooSmallForHeader(data.size(), static_cast<unsigned char>(data[24]),
                                             static_cast<unsigned char>(data[25]), w, h)) {
    throw InputError(path, 0,
                     "truncated PNG: " + std::to_string(w) + " x " + std::to_string(h) + " pixels in a " +
                         std::to_string(data.size()) + "-byte file",
                     "a complete PNG file");
  }
}

ShapeRaster loadPng(const std::string& data, const std::string& path) {
  // libpng's simplified API: expands palettes, strips 16-bit, converts colour to gray (luminance)
  // and keeps alpha, whatever the file's colour type and bit depth.
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, data.data(), data.size())) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw InputError(path, 0, "unreadable PNG: " + msg);
  }
  try {
    checkSize(path, img.width, img.height);
    checkPngDataSize(data, path, img.width, img.height);
  } catch (...) {
    png_image_free(&img);
    throw;
  }
  img.format = PNG_FORMAT_GA;  // 8-bit gray + alpha, sRGB-encoded, not premultiplied
  std::vector<png_byte> buf(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw InputError(path, 0, "unreadable PNG (truncated or corrupt): " + msg);
  }
  ShapeRaster r;
  r.width = static_cast<int>(img.width);
  r.height = static_cast<int>(img.height);
  const std::size_t n = static_cast<std::size_t>(r.width) * r.height;
  r.black.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int g = buf[2 * i], a = buf[2 * i + 1];
    // Composite over white: value = (g a + 255 (255 - a)) / 255; black when value < 255 / 2.
    const int v255 = g * a + 255 * (255 - a);  // value * 255
    r.black[i] = 2 * v255 < 255 * 255 ? 1 : 0;
  }
  png_image_free(&img);
  return r;
}

}  // namespace

std::size_t ShapeRaster::blackCount() const {
  return static_cast<std::size_t>(std::count(black.begin(), black.end(), std::uint8_t{1}));
}

ShapeRaster loadShapeImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "shape image not found", "an existing file");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "shape image is a directory", "a PGM or PNG file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open shape image for reading");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, "error while reading shape image");

  ShapeRaster r;
  static const unsigned char kPngSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (data.size() >= 2 && data[0] == 'P' && (data[1] == '2' || data[1] == '5')) {
    r = loadPgm(data, path);
  } else if (data.size() >= 8 && std::memcmp(data.data(), kPngSig, 8) == 0) {
    r = loadPng(data, path);
  } else {
    throw InputError(path, 0, data.empty() ? "shape image is empty" : "not an image", "a P2/P5 PGM or a PNG file");
  }
  requireBlack(r, path);
  return r;
}

ShapeRaster rasterizePolygon(const std::vector<std::vector<Vec2>>& rings, double cell_size, const std::string& source) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw InputError(source, 0, "cell size " + std::to_string(cell_size) + " invalid", "a finite value > 0");
  if (rings.empty()) throw InputError(source, 0, "polygon has no ring", "an outer ring of >= 3 points");
  double minx = std::numeric_limits<double>::infinity(), miny = minx, maxx = -minx, maxy = -minx;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    if (rings[k].size() < 3)
      throw InputError(source, 0,
                       "polygon ring " + std::to_string(k) + " has " + std::to_string(rings[k].size()) + " points",
                       "at least 3");
    for (const Vec2& p : rings[k]) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw InputError(source, 0, "polygon ring " + std::to_string(k) + " has a non-finite coordinate");
      minx = std::min(minx, p.x), maxx = std::max(maxx, p.x);
      miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
    }
  }
  const double wc = std::ceil((maxx - minx) / cell_size), hc = std::ceil((maxy - miny) / cell_size);
  if (!(wc <= kMaxSide) || !(hc <= kMaxSide))
    throw InputError(source, 0,
                     "polygon raster too large (" + std::to_string(wc) + " x " + std::to_string(hc) + " cells)",
                     "at most 20000 x 20000; use a larger cell size");
  ShapeRaster r;
  r.width = std::max(1, static_cast<int>(wc));
  r.height = std::max(1, static_cast<int>(hc));
  r.black.assign(static_cast<std::size_t>(r.width) * r.height, 0);
  // The grid is centred on the bounding box: cell (c, r) has its centre at
  // (cx + (c - (W-1)/2) s, cy + ((H-1)/2 - r) s), row 0 at the top.
  const double cx = 0.5 * (minx + maxx), cy = 0.5 * (miny + maxy);
  std::vector<double> xs;
  for (int row = 0; row < r.height; ++row) {
    const double y = cy + (0.5 * (r.height - 1) - row) * cell_size;
    xs.clear();
    // Even-odd scanline: crossings of the horizontal line at y with every edge of every ring.
    for (const auto& ring : rings) {
      for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % n];
        if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x lies in [xs[k], xs[k+1]).
      const double c0 = std::ceil((xs[k] - cx) / cell_size + 0.5 * (r.width - 1));
      const double c1 = std::ceil((xs[k + 1] - cx) / cell_size + 0.5 * (r.width - 1)) - 1;
      const int lo = static_cast<int>(std::max(0.0, c0)), hi = static_cast<int>(std::min<double>(r.width - 1, c1));
      for (int c = lo; c <= hi; ++c) r.black[static_cast<std::size_t>(row) * r.width + c] = 1;
    }
  }
  if (r.blackCount() == 0)
    throw InputError(source, 0, "polygon covers no cell centre at cell size " + std::to_string(cell_size),
                     "a smaller cell size or a larger polygon");
  return r;
}

void writePgm(const ShapeRaster& raster, const std::string& path) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.black.size() != static_cast<std::size_t>(raster.width) * raster.height)
    throw InputError(path, 0, "cannot write an empty or inconsistent raster");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, 0, "cannot open for writing");
  out << "P5\n" << raster.width << ' ' << raster.height << "\n255\n";
  std::vector<char> row(static_cast<std::size_t>(raster.width));
  for (int r = 0; r < raster.height; ++r) {
    for (int c = 0; c < raster.width; ++c)
      row[c] = raster.black[static_cast<std::size_t>(r) * raster.width + c] ? 0 : static_cast<char>(255);
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  if (!out) throw InputError(path, 0, "write failed");
}

}  // namespace swarmform::formation
