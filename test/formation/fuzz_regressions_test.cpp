// Replays fuzz/regressions/fuzz_image/ through the shape image loader and fuzz_shape_file/ through the
// YAML polygon shape loader, as the fuzz targets do: only core::InputError may escape. Also the
// inputs of issue 19 that make yaml-cpp throw past the shape file's checks.
#include "test/common/fuzz_regressions.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "formation/shape_raster.h"

namespace swarmform::formation {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, ShapeImage) {
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_image"))
    test::expectOnlyInputError(f, [&] { (void)loadShapeImage(f.string()); });
}

TEST(FuzzRegressions, ShapeFile) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_fuzz_shape_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_shape_file")) {
    fs::copy_file(f, dir / "shape.yaml", fs::copy_options::overwrite_existing);  // the loader goes by extension
    test::expectOnlyInputError(f, [&] { (void)loadShapeFile((dir / "shape.yaml").string()); });
  }
  fs::remove_all(dir);
}

std::string shapeFileError(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("swarmform_shape_tp_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(p, std::ios::binary) << text;
  std::string msg;
  try {
    (void)loadShapeFile(p.string());
    ADD_FAILURE() << "no error for " << text;
  } catch (const core::InputError& e) {
    msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(p.string() + ":", 0), 0u) << msg;
  }
  fs::remove(p);
  return msg;
}

TEST(ShapeFileThirdPartyErrors, KeyThatIsAListAndNumbersThatOverflow) {
  // A key that is a list: as<std::string>() threw yaml-cpp's TypedBadConversion past the checks.
  EXPECT_NE(shapeFileError("? [a, b]\n: 1\n").find("bad YAML"), std::string::npos);
  EXPECT_NE(shapeFileError("polygon: [[0, 0], [1, 0], [1e999999999, 1]]\ncell_size: 0.1\n").find("non-numeric"),
            std::string::npos);
  EXPECT_NE(shapeFileError("polygon: [[0, 0], [1, 0], [1, 1]]\ncell_size: .nan\n").find("cell"), std::string::npos);
  EXPECT_NE(shapeFileError("polygon: " + std::string(5000, '[') + "\n").find("YAML"), std::string::npos);
}

}  // namespace
}  // namespace swarmform::formation
