// libFuzzer target: the YAML polygon shape file (formation::loadShapeFile on a .yaml: polygon, holes,
// cell_size), rasterised as the scenario's shape.file would be.
#include <cstddef>
#include <cstdint>
#include <string>

#include "formation/shape_raster.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string path = fuzz::writeFile("shape.yaml", data, size);
  fuzz::expectOnlyInputErrors([&] {
    const formation::ShapeRaster r = formation::loadShapeFile(path);
    if (r.black.size() != static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height)) __builtin_trap();
  });
  return 0;
}
