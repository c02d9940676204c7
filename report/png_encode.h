#pragma once
// PNG encoding of the figures' pixels with libpng at a fast setting. Cairo's own writer uses zlib's
// default level and libpng's adaptive per-row filter choice, which is most of a figure's cost; a low
// level with one fixed filter gives the same pixels in a file a little larger.
#include <cstdint>
#include <string>

namespace swarmform::report {

// Writes an opaque 8-bit RGB PNG from 32-bit pixels laid out as Cairo's CAIRO_FORMAT_RGB24 (native-endian
// 0x00RRGGBB), `stride` bytes per row. Throws std::runtime_error naming the path if it cannot be written.
void writeRgb24Png(const std::string& path, const unsigned char* data, int width, int height, int stride);

}  // namespace swarmform::report
