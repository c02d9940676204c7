// EntryReader over yaml-cpp. The messages (and which line each names) are part of the interface:
// the tests check many of them byte for byte.
#include "collision/yaml_entry_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "collision/geometry_registry.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_budget.h"
#include "core/yaml_errors.h"
#include "core/yaml_read.h"

namespace swarmform::collision {

using core::InputError;
using core::Vec2;

namespace {

int lineOf(const YAML::Node& node) { return core::yamlLine(node); }

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) {
    const std::string& v = node.Scalar();
    return "'" + (v.size() <= 80 ? v : v.substr(0, 80) + "... (" + std::to_string(v.size()) + " bytes)") + "'";
  }
  // Where a point is expected, the length is what is wrong with a list: "a list of 1 value".
  if (node.IsSequence()) return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " value" : " values");
  return "a mapping";
}

class YamlEntryReader final : public EntryReader {
 public:
  YamlEntryReader(YAML::Node node, GeometrySource source, std::string type = {})
      : EntryReader(std::move(source), std::move(type)), node_(std::move(node)) {}

  int line(const std::string& key) const override {
    if (key.empty() || !has(key)) return lineOf(node_);
    return lineOf(node_[key]);
  }
  bool isMapping() const override { return node_.IsMap(); }
  bool has(const std::string& key) const override { return node_.IsMap() && node_[key].IsDefined(); }
  std::optional<std::string> scalar(const std::string& key) const override {
    if (!has(key) || !node_[key].IsScalar()) return std::nullopt;
    return node_[key].Scalar();
  }

  void checkKeys(const std::vector<std::string>& allowed) const override {
    if (!node_.IsMap()) failAtNode(node_, "obstacle entry is " + describe(node_), "a mapping with a 'type' key");
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (key == "type" || key == "name" || key == "label") continue;
      if (!child_ && (key == "motion" || key == "known")) continue;  // any obstacle (buildObstacles)
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      failAt(kv.first, lineOf(node_), "unknown key '" + key + "'", "one of: " + list);
    }
  }

  double number(const std::string& key) const override {
    return toNumber(required(key, key + ": a number"), "'" + key + "'", lineOf(node_));
  }
  double number(const std::string& key, double fallback) const override {
    if (!has(key)) return fallback;
    return toNumber(node_[key], "'" + key + "'", lineOf(node_));
  }
  bool boolean(const std::string& key, bool fallback) const override {
    if (!has(key)) return fallback;
    const YAML::Node v = node_[key];
    try {
      if (v.IsScalar()) return v.as<bool>();
    } catch (const YAML::Exception&) {
    }
    // ROS map yaml files write negate as 0/1.
    if (v.IsScalar() && (v.Scalar() == "0" || v.Scalar() == "1")) return v.Scalar() == "1";
    failAt(v, lineOf(node_), "'" + key + "' is " + describe(v), "true or false");
  }
  std::string text(const std::string& key) const override {
    const YAML::Node v = required(key, key + ": a string");
    if (!v.IsScalar() || v.Scalar().empty())
      failAt(v, lineOf(node_), "'" + key + "' is " + describe(v), "a non-empty string");
    return v.Scalar();
  }
  Vec2 point(const std::string& key) const override {
    const YAML::Node v = required(key, key + ": [x, y]");
    if (!v.IsSequence() || v.size() != 2) failAt(v, lineOf(node_), "'" + key + "' is " + describe(v), "[x, y]");
    return vec2(v, "'" + key + "'");
  }
  std::vector<Vec2> points(const std::string& key) const override {
    return pointsOf(required(key, key + ": [[x, y], ...]"), "'" + key + "'");
  }
  core::Vec3 point3(const std::string& key) const override {
    return vec3(required(key, key + ": [x, y, z]"), "'" + key + "'");
  }
  std::vector<core::Vec3> points3(const std::string& key) const override {
    const YAML::Node v = required(key, key + ": [[x, y, z], ...]");
    if (!v.IsSequence()) failAt(v, lineOf(node_), "'" + key + "' is " + describe(v), "a list of [x, y, z]");
    std::vector<core::Vec3> pts;
    pts.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) pts.push_back(vec3(v[i], key + "[" + std::to_string(i) + "]"));
    return pts;
  }
  std::vector<std::vector<Vec2>> pointLists(const std::string& key) const override {
    const std::string expected = key + ": [[[x, y], ...], ...]";
    const YAML::Node h = required(key, expected);
    if (!h.IsSequence()) failAtNode(h, "'" + key + "' is not a list", expected);
    std::vector<std::vector<Vec2>> lists;
    for (std::size_t i = 0; i < h.size(); ++i) lists.push_back(pointsOf(h[i], key + "[" + std::to_string(i) + "]"));
    return lists;
  }
  long listSize(const std::string& key) const override {
    if (!has(key) || !node_[key].IsSequence()) return -1;
    return static_cast<long>(node_[key].size());
  }
  double numberAt(const std::string& key, std::size_t index, const std::string& what) const override {
    return toNumber(node_[key][index], what, 0);
  }

  std::unique_ptr<EntryReader> openFile(const std::string& path, const std::string& what) const override {
    YAML::Node doc;
    core::checkInputFile(path, "the " + what, core::kMaxYamlFileBytes);
    try {
      doc = YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
      throw InputError(
          path, 0,
          "cannot open the " + what + " (referenced from " + source().file + ":" + std::to_string(lineOf(node_)) + ")");
    } catch (const YAML::Exception& e) {
      throw core::yamlSyntaxError(path, e);
    }
    core::checkYamlExpansion(doc, path);
    core::refuseDuplicateKeys(doc, path);
    return std::make_unique<YamlEntryReader>(
        doc, GeometrySource{path, std::filesystem::path(path).parent_path().string(), source().name,
                            source().dimensions, source().min_z, source().max_z}, type());
  }

  std::unique_ptr<EntryReader> child(const std::string& key) const override {
    if (!has(key)) return nullptr;
    GeometrySource src = source();
    src.name += (src.name.empty() ? "" : ".") + key;
    auto r = std::make_unique<YamlEntryReader>(node_[key], src, type());
    r->child_ = true;
    return r;
  }

 private:
  [[noreturn]] void failAtNode(const YAML::Node& at, const std::string& problem, const std::string& expected) const {
    throw InputError(source().file, lineOf(at), prefixed(problem), expected);
  }
  // As failAtNode, naming `fallback_line` when `at` has no line.
  [[noreturn]] void failAt(const YAML::Node& at, int fallback_line, const std::string& problem,
                           const std::string& expected) const {
    const int line = lineOf(at) > 0 ? lineOf(at) : fallback_line;
    throw InputError(source().file, line, prefixed(problem), expected);
  }

  YAML::Node required(const std::string& key, const std::string& expected) const {
    if (!has(key)) failAtNode(node_, "missing key '" + key + "'", expected);
    return node_[key];
  }

  double toNumber(const YAML::Node& v, const std::string& what, int fallback_line) const {
    double d = 0.0;
    switch (core::readYamlNumber(v, d)) {
      case core::YamlNumber::kOk:
        return d;
      case core::YamlNumber::kNotFinite:
        failAt(v, fallback_line, what + " is " + describe(v), "a finite number");
      case core::YamlNumber::kNotScalar:
      case core::YamlNumber::kNotNumber:
        break;
    }
    failAt(v, fallback_line, what + " is " + describe(v), "a number");
  }

  Vec2 vec2(const YAML::Node& value, const std::string& what) const {
    if (!value.IsSequence() || value.size() != 2) failAtNode(value, what + " is " + describe(value), "[x, y]");
    return {toNumber(value[0], what + "[0]", lineOf(value)), toNumber(value[1], what + "[1]", lineOf(value))};
  }

  core::Vec3 vec3(const YAML::Node& value, const std::string& what) const {
    if (!value.IsSequence() || value.size() != 3) failAtNode(value, what + " is " + describe(value), "[x, y, z]");
    return {toNumber(value[0], what + "[0]", lineOf(value)), toNumber(value[1], what + "[1]", lineOf(value)),
            toNumber(value[2], what + "[2]", lineOf(value))};
  }

  std::vector<Vec2> pointsOf(const YAML::Node& value, const std::string& what) const {
    if (!value.IsSequence()) failAtNode(value, what + " is " + describe(value), "a list of [x, y]");
    std::vector<Vec2> pts;
    pts.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) pts.push_back(vec2(value[i], what + "[" + std::to_string(i) + "]"));
    return pts;
  }

  YAML::Node node_;
  bool child_ = false;  // a nested mapping (motion:), not an obstacle entry
};

}  // namespace

std::unique_ptr<EntryReader> yamlEntryReader(const YAML::Node& entry, const GeometrySource& source) {
  return std::make_unique<YamlEntryReader>(entry, source);
}

void buildObstacles(const YAML::Node& entry, const GeometrySource& source, std::vector<Obstacle>& out) {
  YamlEntryReader reader(entry, source);
  // yaml-cpp's own exceptions past the reader's checks (e.g. a bad conversion deep in an entry) are
  // input errors too.
  core::guardYaml(source.file, [&] { buildObstacles(reader, out); });
}

}  // namespace swarmform::collision
