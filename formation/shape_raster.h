#pragma once
// A binary shape raster: black cells (the target Q_T, delta = 0) and white cells.
// Row 0 is the top row, as in an image file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmform::formation {

using core::Vec2;

struct ShapeRaster {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> black;  // row-major, index row * width + col; 1 = black

  bool isBlack(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height && black[static_cast<std::size_t>(row) * width + col];
  }
  std::size_t blackCount() const;
};

// Reads a P2/P5 PGM or a PNG (any bit depth / colour type; alpha composited on white): a pixel is
// black when its luminance is below half the maximum. Throws core::InputError naming the file
// (missing, unreadable, not an image, no black pixel, too large).
ShapeRaster loadShapeImage(const std::string& path);

// Rasterises a polygon given as rings (first the outer boundary, then holes; even-odd rule) with
// square cells of side `cell_size` (in the polygon's units). A cell is black when its centre is
// inside. The raster is the polygon's bounding box, centred. Throws InputError (via `source` for
// the message) when the polygon covers no cell.
ShapeRaster rasterizePolygon(const std::vector<std::vector<Vec2>>& rings, double cell_size,
                             const std::string& source = "<polygon>");

// Loads a shape by extension: .pgm/.png -> loadShapeImage; .yaml/.yml -> a polygon file
// `{polygon: [[x, y], ...], holes: [[[x, y], ...], ...], cell_size: s}` rasterised by
// rasterizePolygon (cell_size in the polygon's units; holes optional). Throws InputError naming the
// file (and the line for YAML problems).
ShapeRaster loadShapeFile(const std::string& path);

// Writes a P5 PGM (black = 0, white = 255); used by tools and tests.
void writePgm(const ShapeRaster& raster, const std::string& path);

}  // namespace swarmform::formation
