#pragma once
// PNG files assembled byte by byte for the decoder tests (header bombs, bit depths and colour types
// libpng's simplified writer cannot make). Shared by the collision, formation and apps suites.
#include <cstdint>
#include <string>

namespace swarmform::test {
using namespace swarmform::core;

inline std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// PNG's CRC-32 (ISO 3309, reflected polynomial 0xedb88320) over chunk type and data.
inline std::uint32_t pngCrc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

// One chunk: length, type, data, CRC.
inline std::string pngChunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(pngCrc32(type + data));
}

inline const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

// Signature, IHDR (w x h, the given bit depth and colour type), an empty IDAT, IEND: 57 bytes that
// claim an image of any size (libpng reads the header up to the first IDAT).
inline std::string headerOnlyPng(std::uint32_t w, std::uint32_t h, int bit_depth, int colour_type) {
  const std::string ihdr =
      be32(w) + be32(h) + std::string{static_cast<char>(bit_depth), static_cast<char>(colour_type), 0, 0, 0};
  return kPngSignature + pngChunk("IHDR", ihdr) + pngChunk("IDAT", "") + pngChunk("IEND", "");
}

}  // namespace swarmform::test
