// Regression (issue 7, found with a hand-made header while testing the limits): a 57-byte PNG whose
// IHDR claims 20000 x 20000 pixels (inside the 20000 limit) made loadShapeImage allocate its 800 MB
// pixel buffer before libpng found that the data was missing. It must be refused from the header and
// the file size alone, with the one-line "truncated PNG" error.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "formation/shape_raster.h"
#include "test/common/png_bytes.h"

namespace swarmform::formation {
using namespace swarmform::core;
namespace {

// Signature, IHDR (w x h, 8-bit gray), an empty IDAT, IEND: 57 bytes.
std::string headerOnlyPng(std::uint32_t w, std::uint32_t h) { return test::headerOnlyPng(w, h, 8, 0); }

TEST(RegressionPngAlloc, HeaderOnlyPngIsRefusedBeforeAllocating) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "swarmform_regression_png_alloc.png";
  {
    std::ofstream out(p, std::ios::binary);
    out << headerOnlyPng(20000, 20000);
  }
  EXPECT_EQ(std::filesystem::file_size(p), 57u);
  try {
    loadShapeImage(p.string());
    FAIL() << "a header-only PNG loaded";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("truncated PNG: 20000 x 20000 pixels in a 57-byte file"), std::string::npos) << what;
  }
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace swarmform::formation
