#include "sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/csv.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/param_spec.h"
#include "core/yaml_budget.h"
#include "core/text_input.h"
#include "core/yaml_read.h"
#include "core/yaml_errors.h"
#include "collision/geometry_registry.h"
#include "collision/solid_world.h"
#include "collision/world.h"
#include "collision/yaml_entry_reader.h"
#include "sim/world_limits.h"

namespace swarmform::sim {

using core::InputError;

std::size_t Scenario::steps() const { return static_cast<std::size_t>(std::llround(duration / dt)); }

namespace {


// Longest piece of a typed value quoted back in a message (a 10 MB value must not make a 10 MB line).
constexpr std::size_t kQuotedValueChars = 80;

std::string quotedValue(const std::string& v) {
  return v.size() <= kQuotedValueChars ? v : v.substr(0, kQuotedValueChars) + "... (" + std::to_string(v.size()) + " bytes)";
}

// "obstacles[0].radius" -> "obstacles.0.radius", the spelling of a --set key.
std::string dottedPath(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == '[') {
      out += '.';
    } else if (c != ']') {
      out += c;
    }
  }
  return out;
}

// One --set as applied: what the user typed and every node it put into the tree.
struct AppliedOverride {
  std::string key, value;
  std::vector<YAML::Node> nodes;  // the parsed value and everything under it
  std::string label() const { return "--set " + key + "=" + quotedValue(value); }
};

void collectNodes(const YAML::Node& n, std::vector<YAML::Node>& out) {
  out.push_back(n);
  if (out.size() > 100000) return;  // a huge value: its top nodes are enough to recognise it
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) collectNodes(n[i], out);
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      collectNodes(it->first, out);
      collectNodes(it->second, out);
    }
  }
}

// Reads the YAML tree with the dotted key path of every node, for "file:line: key ..." messages.
class Reader {
 public:
  Reader(std::string file, std::vector<AppliedOverride> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& problem,
                         const std::string& expected = "") const {
    if (const AppliedOverride* o = overrideOf(node, path)) throw InputError(o->label(), 0, problem, expected);
    throw InputError(file_, line(node), problem, expected);
  }
  // The --set that wrote `node` (or the key `path`, "obstacles[0].radius" or "obstacles.0.radius"),
  // so its errors name what the user typed rather than a line of the file.
  const AppliedOverride* overrideOf(const YAML::Node& node, const std::string& path) const {
    for (const AppliedOverride& o : overrides_)
      for (const YAML::Node& n : o.nodes)
        if (node.IsDefined() && n.is(node)) return &o;
    const std::string dotted = dottedPath(path);
    for (const AppliedOverride& o : overrides_)
      if (dotted == o.key || dotted.rfind(o.key + ".", 0) == 0) return &o;
    return nullptr;
  }
  const std::vector<AppliedOverride>& overrides() const { return overrides_; }
  int line(const YAML::Node& node) const {
    if (!node.IsDefined()) return 0;
    const YAML::Mark m = node.Mark();
    return m.line >= 0 ? m.line + 1 : 0;
  }

  void requireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap())
      fail(node, path, path.empty() ? "the top level is not a mapping" : path + " is not a mapping", "key: value pairs");
  }
  // Unknown keys are errors (a typo must not silently fall back to a default).
  void checkKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.Scalar();
      bool ok = false;
      for (const std::string& a : allowed) ok = ok || a == key;
      if (!ok) {
        const std::string full = path.empty() ? key : path + "." + key;
        // A --set whose key path runs through the unknown key made it (--set nosuch.key=1).
        const std::string dotted = dottedPath(full);
        for (const AppliedOverride& o : overrides_)
          if (o.key.rfind(dotted + ".", 0) == 0)
            throw InputError(o.label(), 0, "unknown key '" + full + "'", "one of: " + core::joined(allowed, ", "));
        fail(it->first, full, "unknown key '" + full + "'", "one of: " + core::joined(allowed, ", "));
      }
    }
  }
  static std::string child(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  double real(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, path + " is not a number", "a real number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, path, path + " = '" + quotedValue(n.Scalar()) + "' is not a number", "a real number");
    }
    if (!std::isfinite(v))
      fail(n, path, path + " = '" + quotedValue(n.Scalar()) + "' is not finite", "a finite real number");
    return v;
  }
  long long integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, path + " is not an integer", "a whole number");
    long long v = 0;
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      // 1e9 is a whole number written as a real: take it, so a limit can say what is wrong with it.
      double d = 0.0;
      const bool real_number = core::readYamlNumber(n, d) == core::YamlNumber::kOk;
      if (real_number && d == std::floor(d) && std::abs(d) < 9.2e18) return static_cast<long long>(d);
      if (real_number && d == std::floor(d))
        fail(n, path, path + " = " + quotedValue(n.Scalar()) + " is too large", "a whole number below 9.2e18");
      fail(n, path, path + " = '" + quotedValue(n.Scalar()) + "' is not an integer", "a whole number");
    }
    return v;
  }
  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, path + " is not a string", "a text value");
    return n.Scalar();
  }
  Vec2 vec2(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, path, path + " is not a point", "[x, y]");
    return {real(n[0], path + "[0]"), real(n[1], path + "[1]")};
  }

  // Optional getters: the default when absent.
  double real(const YAML::Node& map, const std::string& path, const char* key, double def) const {
    const YAML::Node n = map[key];
    return n.IsDefined() && !n.IsNull() ? real(n, child(path, key)) : def;
  }
  // A boolean at `key`: the default when absent; present, it must be true or false (null is not).
  bool boolean(const YAML::Node& map, const std::string& path, const char* key, bool def) const {
    const YAML::Node e = map[key];
    if (!e.IsDefined()) return def;
    const std::string name = child(path, key);
    bool v = def;
    if (!e.IsScalar() || !YAML::convert<bool>::decode(e, v))
      fail(e, name, name + " = '" + (e.IsScalar() ? e.Scalar() : std::string("?")) + "' is not a boolean",
           "true or false");
    return v;
  }
  double positive(const YAML::Node& map, const std::string& path, const char* key, double def) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return def;
    const double v = real(n, child(path, key));
    if (!(v > 0.0)) fail(n, child(path, key), child(path, key) + " = " + core::messageNumber(v) + " is not positive", "> 0");
    return v;
  }
  double nonNegative(const YAML::Node& map, const std::string& path, const char* key, double def) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return def;
    const double v = real(n, child(path, key));
    if (v < 0.0) fail(n, child(path, key), child(path, key) + " = " + core::messageNumber(v) + " is negative", ">= 0");
    return v;
  }
  // Lengths and speeds far beyond any sane world are refused by key (sim/world_limits.h): they
  // would overflow to inf in the sums of a step or of a noise draw.
  void capLength(const YAML::Node& map, const std::string& path, const char* key, double v, const core::Bounds& b) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull() || v <= reachSpan(b)) return;
    fail(n, child(path, key), child(path, key) + " = " + core::messageNumber(v) + " m is larger than the map with its margin",
         "at most " + core::messageNumber(reachSpan(b)) + " m; " + reachExpected(b));
  }
  void capSpeed(const YAML::Node& map, const std::string& path, const char* key, double v) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull() || v <= kMaxSpeed) return;
    fail(n, child(path, key), child(path, key) + " = " + core::messageNumber(v) + " m/s is above the speed limit",
         "at most " + core::messageNumber(kMaxSpeed) + " m/s");
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<AppliedOverride> overrides_;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

bool isIndex(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// --set key.path=value: the value is parsed as YAML and put into the tree (maps are created).
AppliedOverride applyOverride(YAML::Node& root, const std::string& kv) {
  const std::size_t eq = kv.find('=');
  const std::string who = "--set " + quotedValue(kv);
  if (eq == std::string::npos || eq == 0) {
    throw InputError(who, 0, eq == 0 ? "the key before '=' is empty" : "no '=' between the key and the value",
                     "key.path=value, e.g. swarm.n=50");
  }
  AppliedOverride applied;
  applied.key = kv.substr(0, eq);
  applied.value = kv.substr(eq + 1);
  const std::string& key = applied.key;
  const std::string label = applied.label();
  YAML::Node parsed;
  try {
    parsed = YAML::Load(applied.value);
  } catch (const YAML::Exception& e) {
    throw InputError(label, 0, "the value is not valid YAML: " + e.msg, "a YAML scalar, list or mapping");
  }
  const std::vector<std::string> parts = split(key, '.');
  for (const std::string& p : parts) {
    if (p.empty()) throw InputError(label, 0, "the key '" + quotedValue(key) + "' has an empty part", "key.path=value");
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // "obstacles.20" where the list has 10 entries.
  const auto noSuchIndex = [&](std::size_t upto, const std::string& index, std::size_t size) {
    std::string list;
    for (std::size_t k = 0; k < upto; ++k) list += (k ? "." : "") + parts[k];
    return InputError(label, 0,
                      "there is no " + list + "." + quotedValue(index) + ": " + (list.empty() ? "the list" : list) +
                          " has " + std::to_string(size) + (size == 1 ? " entry" : " entries"),
                      size == 0 ? "a key path into an existing entry"
                                : "an index from 0 to " + std::to_string(size - 1));
  };
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (node.IsSequence()) {
      if (!isIndex(parts[i]) || std::stoul(parts[i]) >= node.size()) throw noSuchIndex(i, parts[i], node.size());
      next.reset(node[std::stoul(parts[i])]);
    } else {
      if (!node[parts[i]].IsDefined() || node[parts[i]].IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[parts[i]]);
    }
    node.reset(next);
  }
  const std::string& last = parts.back();
  if (node.IsSequence()) {
    if (!isIndex(last) || std::stoul(last) >= node.size()) throw noSuchIndex(parts.size() - 1, last, node.size());
    node[std::stoul(last)] = parsed;
  } else if (node.IsMap()) {
    node[last] = parsed;
  } else {
    throw InputError(label, 0, "the key goes through a value that is not a mapping", "a key path into mappings and lists");
  }
  collectNodes(parsed, applied.nodes);
  return applied;
}

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  namespace fs = std::filesystem;
  const fs::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (fs::path(base_dir) / path).lexically_normal().string();
}

PluginLoader& pluginLoader() {
  static PluginLoader loader;
  return loader;
}

void parseSwarm(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node sw = root["swarm"];
  if (!sw.IsDefined() || sw.IsNull()) r.fail(root, "swarm", "missing key 'swarm'", "swarm: {n: ...}");
  r.requireMap(sw, "swarm");
  r.checkKeys(sw, "swarm", {"n", "placement", "body_radius", "r_avoid", "r_sense", "v_max", "informed_fraction"});
  const YAML::Node nn = sw["n"];
  if (!nn.IsDefined()) r.fail(sw, "swarm.n", "missing key 'swarm.n'", "the number of agents, >= 1");
  const long long n = r.integer(nn, "swarm.n");
  if (n < 1) r.fail(nn, "swarm.n", "swarm.n = " + std::to_string(n) + " is too small", "N >= 1");
  if (static_cast<unsigned long long>(n) > kMaxAgents) {
    r.fail(nn, "swarm.n", "swarm.n = " + std::to_string(n) + " is absurdly large",
           "N <= " + std::to_string(kMaxAgents));
  }
  s.n = static_cast<std::size_t>(n);
  s.agents.body_radius = r.positive(sw, "swarm", "body_radius", s.agents.body_radius);
  s.agents.r_avoid = r.positive(sw, "swarm", "r_avoid", s.agents.r_avoid);
  s.agents.r_sense = r.positive(sw, "swarm", "r_sense", s.agents.r_sense);
  s.agents.v_max = r.positive(sw, "swarm", "v_max", s.agents.v_max);
  r.capLength(sw, "swarm", "body_radius", s.agents.body_radius, s.bounds);
  r.capLength(sw, "swarm", "r_avoid", s.agents.r_avoid, s.bounds);
  r.capLength(sw, "swarm", "r_sense", s.agents.r_sense, s.bounds);
  r.capSpeed(sw, "swarm", "v_max", s.agents.v_max);
  if (!(s.agents.r_avoid > 2.0 * s.agents.body_radius)) {
    r.fail(sw["r_avoid"].IsDefined() ? sw["r_avoid"] : sw, "swarm.r_avoid",
           "swarm.r_avoid = " + core::messageNumber(s.agents.r_avoid) + " does not exceed the body diameter " +
               core::messageNumber(2.0 * s.agents.body_radius),
           "r_avoid > 2 * body_radius, or the avoidance cannot keep bodies apart");
  }
  if (!(s.agents.r_sense >= s.agents.r_avoid)) {
    r.fail(sw["r_sense"].IsDefined() ? sw["r_sense"] : sw, "swarm.r_sense",
           "swarm.r_sense = " + core::messageNumber(s.agents.r_sense) + " is smaller than r_avoid " +
               core::messageNumber(s.agents.r_avoid),
           "r_sense >= r_avoid: agents must sense what they avoid");
  }
  const YAML::Node inf = sw["informed_fraction"];
  if (inf.IsDefined() && !inf.IsNull()) {
    s.informed_fraction = r.real(inf, "swarm.informed_fraction");
    if (!(s.informed_fraction > 0.0 && s.informed_fraction <= 1.0)) {
      r.fail(inf, "swarm.informed_fraction",
             "swarm.informed_fraction = " + core::messageNumber(s.informed_fraction) + " is out of range",
             "0 < fraction <= 1");
    }
  }
  PlacementSpec& pl = s.placement;
  pl.center = s.start;
  pl.min_distance = 2.0 * s.agents.body_radius + 0.4;
  const YAML::Node p = sw["placement"];
  pl.line = r.line(p.IsDefined() ? p : sw);
  if (p.IsDefined() && !p.IsNull()) {
    r.requireMap(p, "swarm.placement");
    r.checkKeys(p, "swarm.placement", {"type", "center", "radius", "spacing", "size", "min_distance", "path"});
    if (p["type"].IsDefined()) pl.type = r.text(p["type"], "swarm.placement.type");
    if (pl.type != "disc" && pl.type != "grid" && pl.type != "random_box" && pl.type != "file") {
      r.fail(p["type"], "swarm.placement.type", "unknown placement type '" + pl.type + "'",
             "disc, grid, random_box or file");
    }
    if (pl.type == "file") {
      if (!p["path"].IsDefined())
        r.fail(p, "swarm.placement", "placement type 'file' needs 'path'", "path: positions.csv");
      pl.path = resolvePath(s.base_dir, r.text(p["path"], "swarm.placement.path"));
    } else if (p["path"].IsDefined()) {
      r.fail(p["path"], "swarm.placement.path", "'path' is only for placement type 'file'", "type: file");
    }
    if (p["center"].IsDefined()) pl.center = r.vec2(p["center"], "swarm.placement.center");
    pl.radius = r.nonNegative(p, "swarm.placement", "radius", 0.0);
    pl.spacing = r.positive(p, "swarm.placement", "spacing", pl.spacing);
    if (p["size"].IsDefined()) {
      pl.size = r.vec2(p["size"], "swarm.placement.size");
      if (!(pl.size.x > 0.0 && pl.size.y > 0.0)) {
        r.fail(p["size"], "swarm.placement.size", "swarm.placement.size is not positive", "[width > 0, height > 0]");
      }
    }
    pl.min_distance = r.positive(p, "swarm.placement", "min_distance", pl.min_distance);
    // Far-away placements are refused before any agent is placed (sim/world_limits.h).
    if (p["center"].IsDefined()) {
      const std::string far = pointReachProblem(pl.center, "swarm.placement.center", s.bounds);
      if (!far.empty()) r.fail(p["center"], "swarm.placement.center", far, reachExpected(s.bounds));
    }
    r.capLength(p, "swarm.placement", "radius", pl.radius, s.bounds);
    r.capLength(p, "swarm.placement", "spacing", pl.spacing, s.bounds);
    r.capLength(p, "swarm.placement", "min_distance", pl.min_distance, s.bounds);
    r.capLength(p, "swarm.placement", "size", std::max(pl.size.x, pl.size.y), s.bounds);
  }
  // A placement that lets bodies overlap at t = 0 (min_distance or grid spacing <= 2 body_radius) is
  // accepted: the run reports the overlaps (a warning and summary.initial_overlaps) and the avoidance
  // separates the agents (issue 7).
}

void parseShape(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node sh = root["shape"];
  if (!sh.IsDefined() || sh.IsNull())
    r.fail(root, "shape", "missing key 'shape'", "shape: {file: IMAGE} or {polygon: ...}");
  r.requireMap(sh, "shape");
  // A shape source (formation/shape_source.h, from a plugin): `type` plus its declared parameters.
  const formation::ShapeSourceType* source = nullptr;
  if (sh["type"].IsDefined()) {
    const std::string name = r.text(sh["type"], "shape.type");
    source = formation::ShapeSourceRegistry::instance().find(name);
    if (source == nullptr)
      r.fail(sh["type"], "shape.type", "unknown shape source '" + name + "'",
             "one of " + formation::ShapeSourceRegistry::instance().nameList() + " (swarmform list shapes)");
    std::vector<std::string> keys = {"type", "K", "heading", "placement"};
    for (const core::ParamSpec& p : source->params) keys.push_back(p.name);
    r.checkKeys(sh, "shape", keys);
  } else {
    r.checkKeys(sh, "shape", {"file", "polygon", "resolution", "K", "heading", "placement"});
  }
  ShapeSpec& spec = s.shape;
  if (sh["K"].IsDefined()) {
    const long long k = r.integer(sh["K"], "shape.K");
    if (k < 1 || k > 1000)
      r.fail(sh["K"], "shape.K", "shape.K = " + std::to_string(k) + " is out of range", "1 <= K <= 1000");
    spec.K = static_cast<int>(k);
  }
  spec.heading = r.real(sh, "shape", "heading", 0.0);
  if (sh["placement"].IsDefined()) {
    spec.placement = r.text(sh["placement"], "shape.placement");
    if (spec.placement != "goal" && spec.placement != "travel" && spec.placement != "auto") {
      r.fail(sh["placement"], "shape.placement", "unknown shape placement '" + spec.placement + "'",
             "goal, travel or auto");
    }
  }
  if (source != nullptr) {
    formation::ShapeParams values;
    for (const core::ParamSpec& p : source->params)
      if (sh[p.name].IsDefined()) values[p.name] = r.real(sh[p.name], "shape." + p.name);
    spec.source = source->name;
    try {
      spec.source_params = formation::ShapeSourceRegistry::instance().validate(source->name, values);
      spec.raster = formation::ShapeSourceRegistry::instance().create(source->name, spec.source_params);
    } catch (const std::invalid_argument& e) {
      r.fail(sh["type"], "shape", e.what());
    }
    return;
  }
  const YAML::Node file = sh["file"], poly = sh["polygon"];
  if (file.IsDefined() == poly.IsDefined()) {
    r.fail(sh, "shape", "shape needs exactly one of 'file' and 'polygon'", "shape.file: IMAGE or shape.polygon: rings");
  }
  if (file.IsDefined()) {
    spec.file = resolvePath(s.base_dir, r.text(file, "shape.file"));
    try {
      spec.raster = formation::loadShapeFile(spec.file);
    } catch (const InputError& e) {
      r.fail(file, "shape.file", std::string("shape.file: ") + e.what());
    } catch (const std::exception& e) {
      r.fail(file, "shape.file", std::string("shape.file: cannot read '") + spec.file + "': " + e.what(),
             "a P2/P5 PGM or PNG image");
    }
  } else {
    if (!poly.IsSequence() || poly.size() == 0)
      r.fail(poly, "shape.polygon", "shape.polygon is not a list", "[[x, y], ...] or a list of rings");
    const bool one_ring = poly[0].IsSequence() && poly[0].size() == 2 && poly[0][0].IsScalar();
    std::vector<YAML::Node> rings;
    if (one_ring) {
      rings.push_back(poly);
    } else {
      for (std::size_t i = 0; i < poly.size(); ++i) rings.push_back(poly[i]);
    }
    std::size_t vertices = 0;
    for (const YAML::Node& ring : rings) vertices += ring.IsSequence() ? ring.size() : 0;
    if (vertices > kMaxShapeVertices)
      r.fail(poly, "shape.polygon",
             "shape.polygon has " + std::to_string(vertices) + " vertices, over the budget of " +
                 std::to_string(kMaxShapeVertices),
             "at most " + std::to_string(kMaxShapeVertices) + " vertices over all rings");
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const std::string path = "shape.polygon" + (one_ring ? std::string() : "[" + std::to_string(k) + "]");
      if (!rings[k].IsSequence() || rings[k].size() < 3)
        r.fail(rings[k], path, path + " has fewer than 3 vertices", "a ring of >= 3 [x, y] points");
      std::vector<Vec2> ring;
      for (std::size_t i = 0; i < rings[k].size(); ++i)
        ring.push_back(r.vec2(rings[k][i], path + "[" + std::to_string(i) + "]"));
      spec.polygon.push_back(std::move(ring));
    }
    double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
    for (const Vec2& v : spec.polygon[0]) {
      min_x = std::min(min_x, v.x);
      max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y);
      max_y = std::max(max_y, v.y);
    }
    const double extent = std::max(max_x - min_x, max_y - min_y);
    spec.polygon_resolution = r.positive(sh, "shape", "resolution", extent > 0.0 ? extent / 100.0 : 1.0);
    if (extent / spec.polygon_resolution > 4000.0) {
      r.fail(sh["resolution"], "shape.resolution", "shape.resolution makes a raster over 4000 cells wide",
             "resolution >= extent / 4000");
    }
    try {
      spec.raster = formation::rasterizePolygon(spec.polygon, spec.polygon_resolution, r.file() + ": shape.polygon");
    } catch (const InputError& e) {
      r.fail(poly, "shape.polygon", std::string("shape.polygon: ") + e.what());
    }
  }
  if (spec.raster.blackCount() == 0) {
    r.fail(file.IsDefined() ? file : poly, "shape", "the shape has no black pixels", "at least one black cell");
  }
}

// What a geometry builder reported about obstacle entry `index`, reworded to name what the user
// wrote: the entry's `name:` beside its key path, and the --set that wrote the entry (or the key the
// error is on) instead of a line of the file.
InputError obstacleEntryError(const Reader& r, const YAML::Node& entry, std::size_t index, const std::string& label,
                              const InputError& e) {
  std::string problem = e.problem();
  const YAML::Node name = entry["name"];
  if (name.IsDefined() && name.IsScalar() && !name.Scalar().empty() && problem.rfind(label, 0) == 0)
    problem = label + " '" + quotedValue(name.Scalar()) + "'" + problem.substr(label.size());
  const bool in_this_file = e.file() == r.file();
  const AppliedOverride* by = in_this_file ? r.overrideOf(entry, label) : nullptr;
  if (by == nullptr && in_this_file) {
    // A --set of one key of the entry: its value's nodes carry the lines of the --set text.
    const std::string entry_key = "obstacles." + std::to_string(index) + ".";
    for (const AppliedOverride& o : r.overrides()) {
      if (o.key.rfind(entry_key, 0) != 0 || o.nodes.empty()) continue;
      const std::string last = o.key.substr(o.key.rfind('.') + 1);
      if (r.line(o.nodes.front()) == e.line() || problem.find("'" + last + "'") != std::string::npos) by = &o;
    }
  }
  if (by != nullptr) return InputError(by->label(), 0, problem, e.expected());
  if (!in_this_file) {
    // A file the entry names (a trajectory, an image): "referenced from" the --set that wrote the entry.
    if (const AppliedOverride* o = r.overrideOf(entry, label)) {
      const std::string from = "(referenced from " + r.file() + ":";
      const std::size_t at = problem.find(from);
      const std::size_t close = at == std::string::npos ? at : problem.find(')', at);
      if (close != std::string::npos) problem.replace(at, close + 1 - at, "(referenced from " + o->label() + ")");
    }
  }
  return InputError(e.file(), e.line(), problem, e.expected());
}

// controller: {name, gains: {...} (for the selected controller), <controller name>: {...} (a gain set
// per controller, used when that controller is selected, so --controller can switch between tuned sets)}.
void parseController(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node c = root["controller"];
  if (!c.IsDefined() || c.IsNull()) return;
  r.requireMap(c, "controller");
  std::vector<std::string> keys{"name", "gains"}, names;
  for (const formation::ControllerType& t : formation::controllerTypes()) {
    keys.push_back(t.name);
    names.push_back(t.name);
  }
  r.checkKeys(c, "controller", keys);
  if (c["name"].IsDefined()) s.controller = r.text(c["name"], "controller.name");
  const formation::ControllerType* type = nullptr;
  for (const formation::ControllerType& t : formation::controllerTypes()) {
    if (t.name == s.controller) type = &t;
  }
  if (!type)
    r.fail(c["name"], "controller.name", "unknown controller '" + s.controller + "'", "one of: " + core::joined(names, ", "));
  auto readGains = [&](const YAML::Node& g, const std::string& path, const formation::ControllerType& t,
                       formation::Gains* into) {
    if (!g.IsDefined() || g.IsNull()) return;
    r.requireMap(g, path);
    std::vector<std::string> gain_names;
    for (const core::ParamSpec& spec : t.params) gain_names.push_back(spec.name);
    r.checkKeys(g, path, gain_names);
    for (auto it = g.begin(); it != g.end(); ++it) {
      const std::string key = it->first.Scalar();
      const double v = r.real(it->second, path + "." + key);
      // The range here, on the gain's own key, so the message names its line (or its --set).
      for (const core::ParamSpec& spec : t.params)
        if (spec.name == key && !core::inRange(spec, v))
          r.fail(it->second, path + "." + key,
                 path + "." + key + " = " + core::messageNumber(v) + " is out of range " + core::rangeText(spec) +
                     " for controller '" + t.name + "'",
                 "gains in the ranges of docs/controllers.md");
      if (into) (*into)[key] = v;
    }
  };
  // Every per-controller set is validated (a typo in an unused set is still an error).
  for (const formation::ControllerType& t : formation::controllerTypes()) {
    readGains(c[t.name], "controller." + t.name, t, t.name == s.controller ? &s.gains : nullptr);
  }
  readGains(c["gains"], "controller.gains", *type, &s.gains);
}

// Builds the layers and the controller once, so bad gain values (ranges checked by the controller)
// and unusable shapes are input errors now, not exceptions in the middle of a run.
// They are kept in `parts` (when given) for the run.
void checkControllerBuilds(const Reader& r, const YAML::Node& root, const Scenario& s, ScenarioParts* parts) {
  const YAML::Node c = root["controller"];
  try {
    auto layers = std::make_shared<const formation::ShapeLayers>(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
    formation::AgentParams agents = s.agents;
    agents.dt = s.dt;
    std::shared_ptr<const formation::Controller> controller =
        formation::makeController(s.controller, s.gains, *layers, agents);
    if (parts) {
      parts->layers = std::move(layers);
      parts->controller = std::move(controller);
    }
  } catch (const InputError& e) {
    r.fail(root["shape"], "shape", std::string("shape: ") + e.what());
  } catch (const std::exception& e) {
    r.fail(c.IsDefined() ? c : root, "controller", std::string("controller: ") + e.what(),
           "gains in the ranges of docs/controllers.md");
  }
}

// The uncertainty sections (docs/uncertainty.md): sensing, communication, actuation, faults.
void parseUncertainty(const Reader& r, const YAML::Node& root, Scenario& s) {
  UncertaintySpec& u = s.uncertainty;
  auto probability = [&](const YAML::Node& map, const std::string& path, const char* key, double def) {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return def;
    const std::string full = Reader::child(path, key);
    const double v = r.real(n, full);
    if (!(v >= 0.0 && v <= 1.0)) r.fail(n, full, full + " = " + core::messageNumber(v) + " is not a probability", "0 <= p <= 1");
    return v;
  };
  auto steps = [&](const YAML::Node& map, const std::string& path, const char* key, int def, int lo) {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) return def;
    const std::string full = Reader::child(path, key);
    const long long v = r.integer(n, full);
    if (v < lo || v > 1'000'000)
      r.fail(n, full, full + " = " + std::to_string(v) + " is out of range", std::to_string(lo) + " <= steps <= 1000000");
    return static_cast<int>(v);
  };
  auto kindOf = [&](const YAML::Node& n, const std::string& path) {
    const std::string k = r.text(n, path);
    if (k == "stop") return FaultKind::kStop;
    if (k == "vanish") return FaultKind::kVanish;
    if (k == "drift") return FaultKind::kDrift;
    r.fail(n, path, "unknown fault kind '" + k + "' at " + path, "stop, vanish or drift");
  };
  const YAML::Node sn = root["sensing"];
  if (sn.IsDefined() && !sn.IsNull()) {
    r.requireMap(sn, "sensing");
    r.checkKeys(sn, "sensing", {"position_noise", "neighbour_noise", "obstacle_noise", "velocity_noise",
                                      "detection_probability", "fov_deg", "scan_rate_deg_s"});
    u.sensing.position_noise = r.nonNegative(sn, "sensing", "position_noise", 0.0);
    u.sensing.neighbour_noise = r.nonNegative(sn, "sensing", "neighbour_noise", 0.0);
    u.sensing.obstacle_noise = r.nonNegative(sn, "sensing", "obstacle_noise", 0.0);
    u.sensing.velocity_noise = r.nonNegative(sn, "sensing", "velocity_noise", 0.0);
    u.sensing.scan_rate_deg_s = r.nonNegative(sn, "sensing", "scan_rate_deg_s", u.sensing.scan_rate_deg_s);
    r.capLength(sn, "sensing", "position_noise", u.sensing.position_noise, s.bounds);
    r.capLength(sn, "sensing", "neighbour_noise", u.sensing.neighbour_noise, s.bounds);
    r.capLength(sn, "sensing", "obstacle_noise", u.sensing.obstacle_noise, s.bounds);
    r.capSpeed(sn, "sensing", "velocity_noise", u.sensing.velocity_noise);
    // A scan rate is an angle per second: capped like the trajectory's heading (1e6 rad), in degrees.
    if (u.sensing.scan_rate_deg_s > 1e6)
      r.fail(sn["scan_rate_deg_s"], "sensing.scan_rate_deg_s",
             "sensing.scan_rate_deg_s = " + core::messageNumber(u.sensing.scan_rate_deg_s) + " is out of range",
             "0 <= scan_rate_deg_s <= 1e6");
    u.sensing.detection = probability(sn, "sensing", "detection_probability", 1.0);
    u.sensing.fov_deg = r.positive(sn, "sensing", "fov_deg", 360.0);
    if (u.sensing.fov_deg > 360.0)
      r.fail(sn["fov_deg"], "sensing.fov_deg", "sensing.fov_deg = " + core::messageNumber(u.sensing.fov_deg) + " is out of range",
             "0 < fov_deg <= 360");
  }
  const YAML::Node cm = root["communication"];
  if (cm.IsDefined() && !cm.IsNull()) {
    r.requireMap(cm, "communication");
    r.checkKeys(cm, "communication", {"r_comm", "loss", "delay_steps", "period_steps", "stale_steps"});
    if (cm["r_comm"].IsDefined() && !cm["r_comm"].IsNull()) {
      u.comm.r_comm = r.positive(cm, "communication", "r_comm", s.agents.r_sense);
      u.comm.explicit_range = u.comm.r_comm != s.agents.r_sense;
    }
    u.comm.loss = probability(cm, "communication", "loss", 0.0);
    u.comm.delay_steps = steps(cm, "communication", "delay_steps", 0, 0);
    u.comm.period_steps = steps(cm, "communication", "period_steps", 1, 1);
    u.comm.stale_steps = steps(cm, "communication", "stale_steps", 0, 0);
  }
  const YAML::Node ac = root["actuation"];
  if (ac.IsDefined() && !ac.IsNull()) {
    r.requireMap(ac, "actuation");
    r.checkKeys(ac, "actuation", {"velocity_noise", "speed_spread", "response_time"});
    u.actuation.velocity_noise = r.nonNegative(ac, "actuation", "velocity_noise", 0.0);
    r.capSpeed(ac, "actuation", "velocity_noise", u.actuation.velocity_noise);
    u.actuation.speed_spread = r.nonNegative(ac, "actuation", "speed_spread", 0.0);
    if (!(u.actuation.speed_spread < 1.0))
      r.fail(ac["speed_spread"], "actuation.speed_spread",
             "actuation.speed_spread = " + core::messageNumber(u.actuation.speed_spread) + " is out of range", "0 <= spread < 1");
    u.actuation.response_time = r.nonNegative(ac, "actuation", "response_time", 0.0);
  }
  const YAML::Node fa = root["faults"];
  if (fa.IsDefined() && !fa.IsNull()) {
    r.requireMap(fa, "faults");
    r.checkKeys(fa, "faults", {"events", "fraction", "at", "rate", "kind", "drift_speed"});
    u.faults.fraction = probability(fa, "faults", "fraction", 0.0);
    u.faults.fraction_at_s = r.nonNegative(fa, "faults", "at", 0.0);
    u.faults.rate = r.nonNegative(fa, "faults", "rate", 0.0);
    if (fa["kind"].IsDefined()) u.faults.kind = kindOf(fa["kind"], "faults.kind");
    u.faults.drift_speed = r.nonNegative(fa, "faults", "drift_speed", u.faults.drift_speed);
    r.capSpeed(fa, "faults", "drift_speed", u.faults.drift_speed);
    const YAML::Node ev = fa["events"];
    if (ev.IsDefined() && !ev.IsNull()) {
      if (!ev.IsSequence()) r.fail(ev, "faults.events", "faults.events is not a list", "[{agent: 3, at: 8, kind: stop}, ...]");
      for (std::size_t k = 0; k < ev.size(); ++k) {
        const std::string path = "faults.events[" + std::to_string(k) + "]";
        const YAML::Node e = ev[k];
        r.requireMap(e, path);
        r.checkKeys(e, path, {"agent", "at", "kind"});
        if (!e["agent"].IsDefined()) r.fail(e, path + ".agent", "missing key '" + path + ".agent'", "an agent index");
        const long long a = r.integer(e["agent"], path + ".agent");
        if (a < 0 || static_cast<unsigned long long>(a) >= s.n)
          r.fail(e["agent"], path + ".agent", path + ".agent = " + std::to_string(a) + " is not an agent",
                 "0 <= agent < swarm.n = " + std::to_string(s.n));
        FaultEvent fe;
        fe.agent = static_cast<std::size_t>(a);
        fe.at_s = r.nonNegative(e, path, "at", 0.0);
        if (e["kind"].IsDefined()) fe.kind = kindOf(e["kind"], path + ".kind");
        u.faults.events.push_back(fe);
      }
    }
  }
}

// False (with the message parts) when `id` is neither a declared instance nor a registered type.
bool plannerIdProblem(const Scenario& s, const std::string& id, std::string& problem, std::string& expected) {
  const planners::PlannerRegistry& reg = planners::PlannerRegistry::instance();
  std::vector<std::string> valid;
  for (const planners::PlannerInstance& inst : s.planner.instances) {
    if (inst.id == id) return true;
    valid.push_back(inst.id);
  }
  if (reg.find(id)) return true;
  for (const std::string& t : reg.typeIds()) valid.push_back(t);
  problem = "unknown planner '" + id + "'";
  // The short name of an OMPL type (as some scenarios name their instances): say which type it is.
  if (reg.find("ompl_" + id)) problem += "; did you mean 'ompl_" + id + "'?";
  expected = "one of: " + core::joined(valid, ", ");
  return false;
}

void parsePlanner(const Reader& r, const YAML::Node& root, Scenario& s) {
  PlannerSpec& ps = s.planner;
  const YAML::Node p = root["planner"];
  YAML::Node id_node;
  // Built-in instance: `astar` is the paper's grid A* with its defaults.
  ps.instances.push_back({"astar", "grid_astar", {}});
  if (p.IsDefined() && !p.IsNull()) {
    r.requireMap(p, "planner");
    r.checkKeys(p, "planner", {"id", "clearance", "time_budget_s", "instances"});
    if (p["id"].IsDefined()) {
      id_node.reset(p["id"]);
      ps.id = r.text(p["id"], "planner.id");
    }
    ps.clearance = r.nonNegative(p, "planner", "clearance", -1.0);
    r.capLength(p, "planner", "clearance", ps.clearance, s.bounds);
    ps.time_budget_s = r.positive(p, "planner", "time_budget_s", ps.time_budget_s);
    const YAML::Node inst = p["instances"];
    if (inst.IsDefined() && !inst.IsNull()) {
      r.requireMap(inst, "planner.instances");
      for (auto it = inst.begin(); it != inst.end(); ++it) {
        const std::string id = it->first.Scalar();
        const std::string path = "planner.instances." + id;
        const YAML::Node body = it->second;
        r.requireMap(body, path);
        if (!body["type"].IsDefined())
          r.fail(body, path + ".type", "missing key '" + path + ".type'", "a planner type id");
        planners::PlannerInstance pi{id, r.text(body["type"], path + ".type"), {}};
        for (auto kv = body.begin(); kv != body.end(); ++kv) {
          const std::string key = kv->first.Scalar();
          if (key == "type") continue;
          pi.params[key] = r.text(kv->second, path + "." + key);
        }
        const planners::PlannerRegistry& reg = planners::PlannerRegistry::instance();
        if (!reg.find(pi.type)) {
          r.fail(body["type"], path + ".type", "unknown planner type '" + pi.type + "'",
                 "one of: " + core::joined(reg.typeIds(), ", "));
        }
        try {
          ps.validated[id] = reg.validate(pi.type, pi.params);
        } catch (const std::invalid_argument& e) {
          r.fail(body, path, path + ": " + e.what());
        }
        bool replaced = false;
        for (planners::PlannerInstance& existing : ps.instances) {
          if (existing.id == id) {
            existing = pi;
            replaced = true;
          }
        }
        if (!replaced) ps.instances.push_back(std::move(pi));
      }
    }
  }
  std::string problem, expected;
  if (!plannerIdProblem(s, ps.id, problem, expected)) {
    r.fail(id_node.IsDefined() ? id_node : (p.IsDefined() ? p : root), "planner.id", problem, expected);
  }
  try {
    selectPlanner(s, ps.id);
  } catch (const InputError& e) {
    r.fail(id_node.IsDefined() ? id_node : (p.IsDefined() ? p : root), "planner.id", e.problem(), e.expected());
  }
}

// A 3D scenario's world (docs/3d.md): the obstacles in FCL's 3D geometry, and its start and goal
// inside the map and farther than body_radius from every obstacle. The swarm itself flies in 2D only
// (swarmform run refuses a 3D scenario), so nothing of the 2D world is built.
void finishSolidWorld(const Reader& r, const YAML::Node& root, const YAML::Node& obs, const Scenario& s,
                      ScenarioParts* parts) {
  auto solids = std::make_shared<collision::SolidWorld>();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    try {
      solids->add(s.obstacles[i]);
    } catch (const std::exception& e) {
      r.fail(obs, "obstacles", "obstacle '" + s.obstacles[i].name + "': " + e.what(), "a valid obstacle");
    }
  }
  const core::Bounds3 box = bounds3(s);
  for (const char* key : {"start", "goal"}) {
    const core::Vec3 p = std::string(key) == "start" ? start3(s) : goal3(s);
    const std::string where = std::string(key) + " (" + core::messageNumber(p.x) + ", " + core::messageNumber(p.y) +
                              ", " + core::messageNumber(p.z) + ")";
    if (!box.contains(p)) r.fail(root[key], key, where + " is outside the map", "a point inside map.bounds");
    if (!solids->sphereFree(p, s.agents.body_radius))
      r.fail(root[key], key,
             where + " is inside an obstacle (distance " + core::messageNumber(solids->distance(p)) + " m)",
             "a point farther than body_radius " + core::messageNumber(s.agents.body_radius) + " m from every obstacle");
  }
  if (parts) parts->solids = std::move(solids);
}

Scenario parseRoot(const YAML::Node& root, const Reader& r, Scenario s, ScenarioParts* parts) {
  if (!root.IsDefined() || root.IsNull()) throw InputError(r.file(), 0, "the scenario is empty", "a YAML mapping");
  r.requireMap(root, "");
  r.checkKeys(root, "",
              {"name", "seed", "map", "obstacles", "start", "goal", "swarm", "dt", "duration", "record_every", "shape",
               "controller", "reference", "planner", "plugins", "success", "sensing", "communication", "actuation",
               "faults", "replan"});
  if (root["name"].IsDefined()) s.name = r.text(root["name"], "name");
  if (root["seed"].IsDefined()) {
    const long long seed = r.integer(root["seed"], "seed");
    if (seed < 0) r.fail(root["seed"], "seed", "seed = " + std::to_string(seed) + " is negative", "an integer >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  // map
  const YAML::Node map = root["map"];
  if (!map.IsDefined() || map.IsNull())
    r.fail(root, "map", "missing key 'map'", "map: {bounds: [min_x, min_y, max_x, max_y]}");
  r.requireMap(map, "map");
  r.checkKeys(map, "map", {"bounds"});
  const YAML::Node b = map["bounds"];
  const char* kBoundsForms = "[min_x, min_y, max_x, max_y] (2D) or [min_x, min_y, min_z, max_x, max_y, max_z] (3D)";
  if (!b.IsDefined()) r.fail(map, "map.bounds", "missing key 'map.bounds'", kBoundsForms);
  if (!b.IsSequence() || (b.size() != 4 && b.size() != 6))
    r.fail(b, "map.bounds", "map.bounds is not a list of 4 or 6 numbers", kBoundsForms);
  if (b.size() == 6) {
    // Six numbers make the scenario 3D (docs/3d.md); `bounds` keeps the xy part.
    s.dimensions = 3;
    s.bounds = {r.real(b[0], "map.bounds[0]"), r.real(b[1], "map.bounds[1]"), r.real(b[3], "map.bounds[3]"),
                r.real(b[4], "map.bounds[4]")};
    s.min_z = r.real(b[2], "map.bounds[2]");
    s.max_z = r.real(b[5], "map.bounds[5]");
    if (!(s.bounds.max_x > s.bounds.min_x && s.bounds.max_y > s.bounds.min_y && s.max_z > s.min_z))
      r.fail(b, "map.bounds", "map.bounds is empty", "min_x < max_x, min_y < max_y and min_z < max_z");
    if (const std::string far = mapBoundsProblem({s.min_z, s.min_z, s.max_z, s.max_z}); !far.empty())
      r.fail(b, "map.bounds", far, "a map within +-" + core::messageNumber(kMaxMapCoordinate) + " m (docs/reliability.md)");
  } else {
    s.bounds = {r.real(b[0], "map.bounds[0]"), r.real(b[1], "map.bounds[1]"), r.real(b[2], "map.bounds[2]"),
                r.real(b[3], "map.bounds[3]")};
    if (!(s.bounds.max_x > s.bounds.min_x && s.bounds.max_y > s.bounds.min_y)) {
      r.fail(b, "map.bounds", "map.bounds is empty", "min_x < max_x and min_y < max_y");
    }
  }
  if (const std::string far = mapBoundsProblem(s.bounds); !far.empty())
    r.fail(b, "map.bounds", far, "a map within +-" + core::messageNumber(kMaxMapCoordinate) + " m (docs/reliability.md)");
  // start, goal: as many numbers as the map has dimensions.
  for (const char* key : {"start", "goal"}) {
    const YAML::Node n = root[key];
    const bool is_start = std::string(key) == "start";
    if (s.dimensions == 3) {
      if (!n.IsDefined()) r.fail(root, key, std::string("missing key '") + key + "'", "[x, y, z] in metres");
      if (n.IsSequence() && n.size() == 2)
        r.fail(n, key, std::string(key) + " has 2 numbers, the scenario is 3D (map.bounds has 6)", "[x, y, z] in metres");
      if (!n.IsSequence() || n.size() != 3) r.fail(n, key, std::string(key) + " is not a point", "[x, y, z]");
      const double x = r.real(n[0], std::string(key) + "[0]");
      const double y = r.real(n[1], std::string(key) + "[1]");
      const double z = r.real(n[2], std::string(key) + "[2]");
      (is_start ? s.start : s.goal) = Vec2{x, y};
      (is_start ? s.start_z : s.goal_z) = z;
      continue;
    }
    if (!n.IsDefined()) r.fail(root, key, std::string("missing key '") + key + "'", "[x, y] in metres");
    if (n.IsSequence() && n.size() == 3)
      r.fail(n, key, std::string(key) + " has 3 numbers, the scenario is 2D (map.bounds has 4)",
             "[x, y] in metres, or map.bounds with 6 numbers for a 3D scenario");
    (is_start ? s.start : s.goal) = r.vec2(n, key);
  }
  // time
  s.dt = r.real(root, "", "dt", s.dt);
  if (!(s.dt > 0.0)) r.fail(root["dt"], "dt", "dt = " + core::messageNumber(s.dt) + " is not positive", "dt > 0 seconds");
  s.duration = r.real(root, "", "duration", s.duration);
  if (!(s.duration > 0.0)) {
    r.fail(root["duration"], "duration", "duration = " + core::messageNumber(s.duration) + " is not positive",
           "duration > 0 seconds");
  }
  if (s.duration / s.dt > static_cast<double>(kMaxSteps)) {
    r.fail(root["duration"], "duration", "duration / dt = " + core::messageNumber(s.duration / s.dt) + " steps is too many",
           "at most " + std::to_string(kMaxSteps) + " steps");
  }
  if (s.steps() < 1) r.fail(root["duration"], "duration", "duration is shorter than one step dt", "duration >= dt");
  if (root["record_every"].IsDefined()) {
    const long long re = r.integer(root["record_every"], "record_every");
    if (re < 1)
      r.fail(root["record_every"], "record_every", "record_every = " + std::to_string(re) + " is too small",
             ">= 1 step");
    s.record_every = static_cast<int>(std::min<long long>(re, 1'000'000'000));
  }
  s.agents.dt = s.dt;

  // plugins first: they may add the planner, geometry, controller and shape types the sections name.
  const YAML::Node plugins = root["plugins"];
  if (plugins.IsDefined() && !plugins.IsNull()) {
    if (!plugins.IsSequence()) r.fail(plugins, "plugins", "plugins is not a list", "[path/to/plugin.so, ...]");
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      const std::string entry = "plugins[" + std::to_string(i) + "]";
      const std::string given = r.text(plugins[i], entry);
      if (given.empty()) r.fail(plugins[i], "plugins", entry + " is empty", "path/to/plugin.so");
      const std::string path = resolvePath(s.base_dir, given);
      try {
        if (pluginLoader()) pluginLoader()(path);
      } catch (const std::exception& e) {
        r.fail(plugins[i], "plugins", e.what(), "a swarmform plugin library");
      }
      s.plugins.push_back(path);
    }
  }

  parseSwarm(r, root, s);
  parseUncertainty(r, root, s);
  parseShape(r, root, s);
  parseController(r, root, s);
  parsePlanner(r, root, s);
  checkControllerBuilds(r, root, s, parts);

  // reference
  const YAML::Node ref = root["reference"];
  if (ref.IsDefined() && !ref.IsNull()) {
    r.requireMap(ref, "reference");
    r.checkKeys(ref, "reference", {"speed", "lookahead_steps", "informed_gain", "consensus_fraction", "heading_estimates"});
    s.reference.speed = r.positive(ref, "reference", "speed", s.reference.speed);
    r.capSpeed(ref, "reference", "speed", s.reference.speed);
    if (ref["lookahead_steps"].IsDefined()) {
      const long long m = r.integer(ref["lookahead_steps"], "reference.lookahead_steps");
      if (m < 0 || m > 100'000'000)
        r.fail(ref["lookahead_steps"], "reference.lookahead_steps", "reference.lookahead_steps is out of range",
               "0 <= m <= 1e8");
      s.reference.lookahead_steps = static_cast<int>(m);
    }
    s.reference.informed_gain = r.real(ref, "reference", "informed_gain", s.reference.informed_gain);
    if (!(s.reference.informed_gain >= 0.0 && s.reference.informed_gain <= 1.0)) {
      r.fail(ref["informed_gain"], "reference.informed_gain", "reference.informed_gain is out of range",
             "0 <= gain <= 1");
    }
    s.reference.consensus_fraction = r.real(ref, "reference", "consensus_fraction", s.reference.consensus_fraction);
    if (!(s.reference.consensus_fraction > 0.0 && s.reference.consensus_fraction <= 1.0)) {
      r.fail(ref["consensus_fraction"], "reference.consensus_fraction", "reference.consensus_fraction is out of range",
             "0 < fraction <= 1 (eps < 1 / d_max)");
    }
    if (ref["heading_estimates"].IsDefined()) {
      const std::string h = r.text(ref["heading_estimates"], "reference.heading_estimates");
      if (h != "zero" && h != "random" && h != "negotiated")
        r.fail(ref["heading_estimates"], "reference.heading_estimates", "unknown heading estimates '" + h + "'",
               "zero, random or negotiated");
      s.reference.heading_estimates = h;
    }
  }
  if (s.reference.speed < 0.0) s.reference.speed = s.agents.v_max;
  s.planner.clearance = planClearance(s);
  // success
  const YAML::Node suc = root["success"];
  if (suc.IsDefined() && !suc.IsNull()) {
    r.requireMap(suc, "success");
    r.checkKeys(suc, "success", {"entering", "coverage", "within_s", "allow_collisions"});
    s.success.entering = r.real(suc, "success", "entering", s.success.entering);
    s.success.coverage = r.real(suc, "success", "coverage", s.success.coverage);
    s.success.within_s = r.real(suc, "success", "within_s", s.success.within_s);
    s.success.allow_collisions = r.boolean(suc, "success", "allow_collisions", s.success.allow_collisions);
  }
  // replan (docs/dynamic.md)
  const YAML::Node rp = root["replan"];
  if (rp.IsDefined() && !rp.IsNull()) {
    r.requireMap(rp, "replan");
    r.checkKeys(rp, "replan",
                {"enabled", "lookahead_m", "check_period_s", "stall_s", "stall_progress_m", "stall_lag_m", "period_s",
                 "horizon_s", "min_interval_s", "sense_range", "navigation_field"});
    ReplanSpec& q = s.replan;
    q.line = r.line(rp);
    q.enabled = r.boolean(rp, "replan", "enabled", q.enabled);
    q.navigation_field = r.boolean(rp, "replan", "navigation_field", q.navigation_field);
    q.lookahead_m = r.nonNegative(rp, "replan", "lookahead_m", q.lookahead_m);
    q.check_period_s = r.positive(rp, "replan", "check_period_s", q.check_period_s);
    q.stall_s = r.nonNegative(rp, "replan", "stall_s", q.stall_s);
    q.stall_progress_m = r.nonNegative(rp, "replan", "stall_progress_m", q.stall_progress_m);
    q.stall_lag_m = r.nonNegative(rp, "replan", "stall_lag_m", q.stall_lag_m);
    q.period_s = r.nonNegative(rp, "replan", "period_s", q.period_s);
    q.horizon_s = r.nonNegative(rp, "replan", "horizon_s", q.horizon_s);
    q.min_interval_s = r.nonNegative(rp, "replan", "min_interval_s", q.min_interval_s);
    if (rp["sense_range"].IsDefined()) q.sense_range = r.positive(rp, "replan", "sense_range", 1.0);
    r.capLength(rp, "replan", "lookahead_m", q.lookahead_m, s.bounds);
    r.capLength(rp, "replan", "sense_range", q.sense_range, s.bounds);
  }

  // obstacles (each entry through the geometry registry)
  const YAML::Node obs = root["obstacles"];
  std::vector<std::size_t> named;  // obstacles labelled by their entry's name:
  if (obs.IsDefined() && !obs.IsNull()) {
    if (!obs.IsSequence()) r.fail(obs, "obstacles", "obstacles is not a list", "a list of {type: ..., ...} entries");
    if (obs.size() > kMaxObstacleEntries)
      r.fail(obs, "obstacles",
             "obstacles has " + std::to_string(obs.size()) + " entries, over the budget of " +
                 std::to_string(kMaxObstacleEntries),
             "at most " + std::to_string(kMaxObstacleEntries) + " entries");
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const std::string label = "obstacles[" + std::to_string(i) + "]";
      if (!obs[i].IsMap()) r.fail(obs[i], label, label + " is not a mapping", "{type: point, position: [x, y]}");
      const std::size_t first = s.obstacles.size();
      try {
        collision::buildObstacles(
            obs[i], collision::GeometrySource{r.file(), s.base_dir, label, s.dimensions, s.min_z, s.max_z},
            s.obstacles);
      } catch (const InputError& e) {
        throw obstacleEntryError(r, obs[i], i, label, e);
      } catch (const std::exception& e) {
        r.fail(obs[i], label, label + ": " + e.what());
      }
      // Far-away geometry or motion is refused here, before the world (FCL) sees it.
      for (std::size_t k = first; k < s.obstacles.size(); ++k) {
        const ReachProblem far = obstacleReachProblem(s.obstacles[k], s.obstacles[k].name, s.bounds);
        if (far.what.empty()) continue;
        if (!far.file.empty()) throw InputError(far.file, far.line, far.what + " (referenced from " + r.file() + ":" +
                                                    std::to_string(r.line(obs[i])) + ")", reachExpected(s.bounds));
        r.fail(obs[i], label, far.what, reachExpected(s.bounds));
      }
      // The entry's `name:` labels its obstacles (figures, errors) in place of the key path: "door",
      // "door#1" for the pieces of one entry.
      const YAML::Node name = obs[i]["name"];
      if (name.IsDefined() && name.IsScalar() && !name.Scalar().empty())
        for (std::size_t k = first; k < s.obstacles.size(); ++k) {
          std::string& n = s.obstacles[k].name;
          n = n.rfind(label, 0) == 0 ? name.Scalar() + n.substr(label.size()) : name.Scalar();
          named.push_back(k);
        }
    }
  }
  // A constant-velocity obstacle bounces at the map edge (issue 14).
  for (collision::Obstacle& o : s.obstacles)
    if (o.motion.kind == collision::Motion::Kind::kVelocity) o.motion.bounce = s.bounds;
  if (s.dimensions == 3) {
    finishSolidWorld(r, root, obs, s, parts);
    return s;
  }
  auto world_ptr = std::make_shared<collision::ObstacleWorld>();
  collision::ObstacleWorld& world = *world_ptr;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    try {
      world.add(s.obstacles[i]);
    } catch (const std::exception& e) {
      r.fail(obs, "obstacles", "obstacle '" + s.obstacles[i].name + "': " + e.what(), "a valid obstacle");
    }
  }
  for (const char* key : {"start", "goal"}) {
    const Vec2 p = std::string(key) == "start" ? s.start : s.goal;
    const std::string where = std::string(key) + " (" + core::messageNumber(p.x) + ", " + core::messageNumber(p.y) + ")";
    if (!s.bounds.contains(p)) r.fail(root[key], key, where + " is outside the map", "a point inside map.bounds");
    if (!world.empty()) {
      const collision::NearestPoint np = world.nearest(p);
      if (np.distance <= s.agents.body_radius) {
        std::string name = np.obstacle < s.obstacles.size() ? s.obstacles[np.obstacle].name : "an obstacle";
        if (std::find(named.begin(), named.end(), np.obstacle) != named.end()) name = "'" + name + "'";
        r.fail(root[key], key,
               where + " is inside obstacle " + name + " (distance " + core::messageNumber(np.distance) + " m)",
               "a point farther than body_radius " + core::messageNumber(s.agents.body_radius) + " m from every obstacle");
      }
    }
  }
  // The placement centre defaults to the start. Look the key up level by level: chaining
  // operator[] through a missing key, or asking a missing node its type, throws yaml-cpp's InvalidNode.
  const YAML::Node swarm_node = root["swarm"];
  const bool has_center = swarm_node.IsDefined() && swarm_node.IsMap() && swarm_node["placement"].IsDefined() &&
                          swarm_node["placement"].IsMap() && swarm_node["placement"]["center"].IsDefined();
  if (!has_center) s.placement.center = s.start;
  // A moving obstacle must not start on the swarm (issue 14): placement would only dodge it at t = 0.
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (!s.obstacles[i].motion.moves() || !world.present(i)) continue;
    const PlacementSpec& pl = s.placement;
    const double md = pl.min_distance > 0.0 ? pl.min_distance : 2.0 * s.agents.body_radius + 0.4;
    const double fill = std::sqrt(static_cast<double>(std::max<std::size_t>(1, s.n)));
    double reach = pl.type == "grid"         ? 0.71 * pl.spacing * std::ceil(fill)
                   : pl.type == "random_box" ? 0.5 * std::hypot(pl.size.x > 0 ? pl.size.x : 1.6 * md * fill,
                                                                pl.size.y > 0 ? pl.size.y : 1.6 * md * fill)
                                             : (pl.radius > 0.0 ? pl.radius : 0.9 * md * fill);
    reach += s.agents.body_radius;
    const double d = world.nearestTo(i, pl.center).distance;
    if (d < reach)
      r.fail(obs, "obstacles",
             "moving obstacle " + s.obstacles[i].name + " starts on the swarm (" + core::messageNumber(d) +
                 " m from the placement centre, the swarm reaches " + core::messageNumber(reach) + " m)",
             "a moving obstacle that starts clear of the swarm's placement");
  }
  if (parts) parts->world = std::move(world_ptr);
  return s;
}

Scenario loadFromNode(YAML::Node root, const std::string& file, const std::string& base_dir,
                      const std::vector<std::string>& overrides, ScenarioParts* parts) {
  std::vector<AppliedOverride> applied;
  core::checkYamlExpansion(root, file);  // before --set: an override walks the tree too
  for (const std::string& kv : overrides) applied.push_back(applyOverride(root, kv));
  if (!overrides.empty()) core::checkYamlExpansion(root, file);
  Reader reader(file, applied);
  Scenario s;
  s.file = file;
  s.base_dir = base_dir;
  try {
    return parseRoot(root, reader, std::move(s), parts);
  } catch (const InputError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "bad YAML: " + core::yamlMessage(e));
  }
}

}  // namespace

namespace {

// A 3D scenario takes only planners that plan in 3D (Capabilities::plans_3d).
void requireDimensions(const Scenario& s, const std::string& id, const std::string& type) {
  if (s.dimensions != 3) return;
  const planners::PlannerRegistry& reg = planners::PlannerRegistry::instance();
  const planners::PlannerType* t = reg.find(type);
  if (t == nullptr || t->capabilities.plans_3d) return;
  std::string three;
  for (const auto& [name, other] : reg.all())
    if (other.capabilities.plans_3d) three += (three.empty() ? "" : ", ") + name;
  throw InputError(s.file, 0,
                   "planner '" + id + "'" + (id == type ? "" : " (" + type + ")") +
                       " plans in 2D only, the scenario is 3D (map.bounds has 6 numbers)",
                   "a planner that plans in 3D: " + (three.empty() ? std::string("none is registered") : three));
}

}  // namespace

void selectPlanner(Scenario& s, const std::string& id) {
  PlannerSpec& ps = s.planner;
  for (const planners::PlannerInstance& inst : ps.instances) {
    if (inst.id == id) {
      requireDimensions(s, id, inst.type);
      ps.id = id;
      ps.type = inst.type;
      ps.params = inst.params;
      return;
    }
  }
  const planners::PlannerRegistry& reg = planners::PlannerRegistry::instance();
  if (reg.find(id)) {
    requireDimensions(s, id, id);
    ps.id = id;
    ps.type = id;
    ps.params.clear();
    return;
  }
  std::string problem, expected;
  plannerIdProblem(s, id, problem, expected);
  throw InputError(s.file, 0, problem, expected);
}

void setPluginLoader(PluginLoader loader) { pluginLoader() = std::move(loader); }

Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& file, const std::string& base_dir,
                                const std::vector<std::string>& overrides, ScenarioParts* parts) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "bad YAML: " + core::yamlMessage(e),
                     "a YAML mapping");
  }
  // A second `replan:` (or planner instance) would otherwise be dropped without a word.
  core::refuseDuplicateKeys(root, file);
  // yaml-cpp's exceptions past the reader's checks (e.g. a --set path through a scalar) are input errors too.
  return core::guardYaml(file, [&] { return loadFromNode(root, file, base_dir, overrides, parts); });
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides, ScenarioParts* parts) {
  core::checkInputFile(path, "the scenario file", core::kMaxYamlFileBytes);
  const std::string text = core::readTextInput(path, "scenario file", "a readable YAML file");
  const std::string base = std::filesystem::path(path).parent_path().string();
  return loadScenarioFromString(text, path, base, overrides, parts);
}

}  // namespace swarmform::sim

namespace swarmform::sim {

namespace {

// `node` as YAML text that reads back the same: a quoted scalar stays quoted (yaml-cpp's own node
// emitter drops the quotes, so a name "007" would read back as the number 7).
void emitNode(YAML::Emitter& out, const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      if (node.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
      out << YAML::BeginMap;
      for (const auto& kv : node) {
        out << YAML::Key;
        emitNode(out, kv.first);
        out << YAML::Value;
        emitNode(out, kv.second);
      }
      out << YAML::EndMap;
      break;
    case YAML::NodeType::Sequence:
      if (node.Style() == YAML::EmitterStyle::Flow) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : node) emitNode(out, item);
      out << YAML::EndSeq;
      break;
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") out << YAML::DoubleQuoted;
      out << node.Scalar();
      break;
    default:
      out << YAML::Null;
  }
}

}  // namespace

std::string applyOverridesToYaml(const std::string& yaml_text, const std::string& file,
                                 const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "bad YAML: " + core::yamlMessage(e),
                     "a YAML mapping");
  }
  return core::guardYaml(file, [&] {
    core::checkYamlExpansion(root, file);
    for (const std::string& kv : overrides) applyOverride(root, kv);
    YAML::Emitter out;
    emitNode(out, root);
    return std::string(out.c_str());
  });
}

}  // namespace swarmform::sim
