// Shape rasters: image loading (PGM, PNG), polygon rasterisation, PGM writing.
#include "formation/shape_raster.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image_decode.h"

namespace swarmform::formation {

using core::InputError;

namespace {

constexpr long long kMaxSide = core::kMaxImageSide;  // refuse larger rasters before allocating

void requireBlack(const ShapeRaster& r, const std::string& path) {
  if (r.blackCount() == 0)
    throw InputError(path, 0, "shape has no black pixels", "at least one pixel darker than half the maximum");
}

}  // namespace

std::size_t ShapeRaster::blackCount() const {
  return static_cast<std::size_t>(std::count(black.begin(), black.end(), std::uint8_t{1}));
}

ShapeRaster loadShapeImage(const std::string& path) {
  core::GrayImage img;
  try {
    img = core::readImageFile(path, {core::GrayRule::kLuminance, core::AlphaRule::kOverWhite});
  } catch (const core::ImageDecodeError& e) {
    throw InputError(path, 0, e.problem(), e.expected());
  }
  ShapeRaster r;
  r.width = img.width;
  r.height = img.height;
  r.black.resize(img.pixels.size());
  // Black below half the maximum: gray < 127.5 (the decoder's rounding keeps this exact for any
  // PGM maxval and for the alpha composite).
  for (std::size_t i = 0; i < img.pixels.size(); ++i) r.black[i] = img.pixels[i] < 128 ? 1 : 0;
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
