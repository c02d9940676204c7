// loadShapeFile: image shapes by extension, polygon shapes from a small YAML file.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_budget.h"
#include "core/yaml_read.h"
#include "core/yaml_errors.h"
#include "formation/shape_raster.h"

namespace swarmform::formation {

using core::InputError;

namespace {

int lineOf(const YAML::Node& n) { return core::yamlLine(n); }

std::vector<Vec2> readRing(const YAML::Node& node, const std::string& path, const std::string& what) {
  if (!node.IsSequence()) throw InputError(path, lineOf(node), what + " is not a list of points", "[[x, y], ...]");
  std::vector<Vec2> ring;
  for (const YAML::Node& pt : node) {
    if (!pt.IsSequence() || pt.size() != 2)
      throw InputError(path, lineOf(pt), what + " has a point that is not [x, y]", "[x, y]");
    try {
      ring.push_back({pt[0].as<double>(), pt[1].as<double>()});
    } catch (const YAML::Exception&) {
      throw InputError(path, lineOf(pt), what + " has a non-numeric coordinate", "numbers");
    }
  }
  if (ring.size() < 3) throw InputError(path, lineOf(node), what + " has fewer than 3 points", ">= 3 points");
  return ring;
}

}  // namespace

namespace {
ShapeRaster readShapeFile(const std::string& path);
}  // namespace

// yaml-cpp's exceptions past the checks below (e.g. a key that is a list) are input errors too.
ShapeRaster loadShapeFile(const std::string& path) {
  return core::guardYaml(path, [&] { return readShapeFile(path); });
}

namespace {
ShapeRaster readShapeFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pgm" || ext == ".png") return loadShapeImage(path);
  if (ext != ".yaml" && ext != ".yml")
    throw InputError(path, 0, "unknown shape file type '" + ext + "'", ".pgm, .png, .yaml or .yml");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "shape file not found", "an existing file");
  core::checkInputFile(path, "the shape file", core::kMaxYamlFileBytes);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw core::yamlSyntaxError(path, e);
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, std::string("cannot read shape file: ") + e.what());
  }
  core::checkYamlExpansion(root, path);
  core::refuseDuplicateKeys(root, path);
  if (!root.IsMap()) throw InputError(path, lineOf(root), "shape file is not a mapping", "keys polygon, cell_size");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "polygon" && key != "holes" && key != "cell_size")
      throw InputError(path, lineOf(kv.first), "unknown key '" + key + "'", "polygon, holes, cell_size");
  }
  if (!root["polygon"]) throw InputError(path, 0, "missing key 'polygon'", "polygon: [[x, y], ...]");
  if (!root["cell_size"]) throw InputError(path, 0, "missing key 'cell_size'", "cell_size: a number > 0");
  std::vector<std::vector<Vec2>> rings;
  rings.push_back(readRing(root["polygon"], path, "polygon"));
  if (const YAML::Node holes = root["holes"]) {
    if (!holes.IsSequence()) throw InputError(path, lineOf(holes), "holes is not a list of rings", "[[[x, y], ...]]");
    for (std::size_t k = 0; k < holes.size(); ++k)
      rings.push_back(readRing(holes[k], path, "hole " + std::to_string(k)));
  }
  double cell = 0.0;
  try {
    cell = root["cell_size"].as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(path, lineOf(root["cell_size"]), "cell_size is not a number", "a number > 0");
  }
  if (!(cell > 0.0)) throw InputError(path, lineOf(root["cell_size"]), "cell_size must be > 0", "a number > 0");
  return rasterizePolygon(rings, cell, path);
}
}  // namespace

}  // namespace swarmform::formation
