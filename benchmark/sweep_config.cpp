#include "benchmark/sweep_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/input_file.h"
#include "core/yaml_budget.h"
#include "core/parse_number.h"
#include "core/yaml_read.h"
#include "core/yaml_errors.h"

namespace swarmform::benchmark {


namespace {

using core::InputError;
namespace fs = std::filesystem;

std::string formatSeconds(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool parseUnsigned(const std::string& text, std::uint64_t& out) {
  if (text.empty() || text.size() > 19) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  out = std::strtoull(text.c_str(), nullptr, 10);
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem, const std::string& expected = "") const {
    throw InputError(file_, core::yamlLine(node), problem, expected);
  }

  void requireMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " is not a mapping", "key: value pairs");
  }

  std::string scalar(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, "'" + key + "' is not a scalar", "a single value");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key, double min, double max) const {
    double v = 0.0;
    if (!core::parseFiniteNumber(scalar(node, key), v))
      fail(node, "'" + key + "' = '" + node.Scalar() + "' is not a number");
    if (v < min || v > max)
      fail(node, "'" + key + "' = " + node.Scalar() + " is out of range",
           "a number in [" + formatSeconds(min) + ", " + formatSeconds(max) + "]");
    return v;
  }

  void checkKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where) const {
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (allowed.count(key) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' in " + where, "one of " + list);
      }
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

SuccessRule readSuccess(const Reader& r, const YAML::Node& node) {
  SuccessRule rule;
  r.requireMap(node, "'success'");
  r.checkKeys(node, {"entering", "coverage", "within_s", "max_collisions"}, "'success'");
  if (node["entering"]) rule.entering = r.number(node["entering"], "entering", 0.0, 1.0);
  if (node["coverage"]) rule.coverage = r.number(node["coverage"], "coverage", 0.0, 1.0);
  if (node["within_s"]) rule.within_s = r.number(node["within_s"], "within_s", 1e-9, 1e9);
  if (node["max_collisions"])
    rule.max_collisions = static_cast<long>(r.number(node["max_collisions"], "max_collisions", 0.0, 1e12));
  return rule;
}

std::vector<std::string> readOverrides(const Reader& r, const YAML::Node& node) {
  std::vector<std::string> out;
  if (node.IsMap()) {
    for (const auto& kv : node) out.push_back(kv.first.Scalar() + "=" + r.scalar(kv.second, kv.first.Scalar()));
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      const std::string s = r.scalar(item, "set");
      if (s.find('=') == std::string::npos || s.front() == '=') r.fail(item, "'" + s + "' is not key=value");
      out.push_back(s);
    }
  } else {
    r.fail(node, "'set' is neither a mapping nor a list", "{key: value} or [key=value, ...]");
  }
  return out;
}

std::vector<std::uint64_t> readSeeds(const Reader& r, const YAML::Node& node) {
  if (node.IsScalar()) return parseSeedList(node.Scalar(), r.file(), core::yamlLine(node));
  if (!node.IsSequence() || node.size() == 0) r.fail(node, "'seeds' is not a non-empty list", "[1, 2, 3] or \"1-5\"");
  std::string joined;
  for (const auto& item : node) {
    const std::string s = r.scalar(item, "seeds");
    std::uint64_t v = 0;
    if (!parseUnsigned(s, v)) r.fail(item, "seed '" + s + "' is not an integer >= 0");
    joined += (joined.empty() ? "" : ",") + s;
  }
  return parseSeedList(joined, r.file(), core::yamlLine(node));
}

}  // namespace

std::string SuccessRule::describe() const {
  std::ostringstream os;
  os << "entering>=" << entering;
  if (coverage) os << " & coverage>=" << *coverage;
  os << " by " << within_s << "s";
  if (max_collisions) os << ", collisions<=" << *max_collisions;
  return os.str();
}

std::string BenchPlanner::paramsText() const {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "" : ";") + k + "=" + v;
  return s;
}

std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& file, int line) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  // Seed 0 is a seed like any other (`run --seed 0` and a scenario's `seed: 0` take it too).
  const std::string expected = "a list of integers >= 0 and ranges, e.g. 0,2,5 or 1-5";
  if (trim(text).empty()) throw InputError(file, line, "the seed list is empty", expected);
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    std::uint64_t lo = 0, hi = 0;
    const auto dash = item.find('-');
    if (dash == std::string::npos) {
      if (!parseUnsigned(item, lo)) throw InputError(file, line, "seed '" + item + "' is not an integer", expected);
      hi = lo;
    } else {
      const std::string a = trim(item.substr(0, dash)), b = trim(item.substr(dash + 1));
      if (!parseUnsigned(a, lo) || !parseUnsigned(b, hi))
        throw InputError(file, line, "seed range '" + item + "' is not FROM-TO", expected);
      if (hi < lo) throw InputError(file, line, "seed range '" + item + "' is reversed", expected);
    }
    // runs.csv, bench.json and the tables hold seeds as numbers that must read back exactly.
    if (hi > kMaxSeed)
      throw InputError(file, line, "seed " + std::to_string(hi) + " is above 2^53 = " + std::to_string(kMaxSeed),
                       "seeds from 0 to 2^53, which every output stores exactly");
    if (hi - lo >= 100000 || seeds.size() + (hi - lo) >= 100000)
      throw InputError(file, line, "more than 100000 seeds", expected);
    for (std::uint64_t s = lo; s <= hi; ++s) {
      if (!seen.insert(s).second)
        throw InputError(file, line, "seed " + std::to_string(s) + " appears twice", expected);
      seeds.push_back(s);
    }
  }
  return seeds;
}

ShardSpec parseShard(const std::string& text) {
  const std::string expected = "K/N with 1 <= K <= N, e.g. 2/4";
  const auto slash = text.find('/');
  std::uint64_t k = 0, n = 0;
  if (slash == std::string::npos || !parseUnsigned(trim(text.substr(0, slash)), k) ||
      !parseUnsigned(trim(text.substr(slash + 1)), n))
    throw InputError("--shard", 0, "'" + text + "' is not K/N", expected);
  if (n == 0 || k == 0 || k > n || n > 1000000)
    throw InputError("--shard", 0, "'" + text + "' is out of range", expected);
  return ShardSpec{static_cast<int>(k), static_cast<int>(n)};
}

namespace {
BenchConfig readBenchConfig(const std::string& path);
}  // namespace

// yaml-cpp's exceptions past the reader's own checks (a subscripted scalar, a bad alias) are input errors too.
BenchConfig loadBenchConfig(const std::string& path) {
  return core::guardYaml(path, [&] { return readBenchConfig(path); });
}

namespace {
BenchConfig readBenchConfig(const std::string& path) {
  Reader r(path);
  YAML::Node root;
  {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, "cannot read the bench config", "a YAML file");
  }
  core::checkInputFile(path, "the bench config", core::kMaxYamlFileBytes);
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw core::yamlSyntaxError(path, e);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "cannot read the bench config", "a YAML file");
  }
  core::checkYamlExpansion(root, path);
  core::refuseDuplicateKeys(root, path);
  if (!root.IsMap())
    throw InputError(path, 1, "the bench config is not a mapping", "keys name, seeds, planners, scenarios");
  r.checkKeys(root, {"name", "seeds", "wall_limit_s", "planners", "scenarios", "description", "sweep"},
              "the bench config");

  BenchConfig config;
  config.file = path;
  const fs::path base = fs::path(path).parent_path();
  config.name = root["name"] ? r.scalar(root["name"], "name") : fs::path(path).stem().string();
  if (root["wall_limit_s"]) config.wall_limit_s = r.number(root["wall_limit_s"], "wall_limit_s", 1e-3, 1e7);

  if (!root["seeds"]) throw InputError(path, 1, "missing key 'seeds'", "a list of seeds, e.g. [1, 2, 3] or \"1-5\"");
  config.seeds = readSeeds(r, root["seeds"]);

  // Planner instances: id -> {type, time_budget_s?, parameters...}.
  const YAML::Node planners = root["planners"];
  if (!planners) throw InputError(path, 1, "missing key 'planners'", "a mapping id: {type: ..., params}");
  if (!planners.IsMap() || planners.size() == 0)
    r.fail(planners, "'planners' is not a non-empty mapping", "id: {type: grid_astar, ...}");
  const auto& registry = planners::PlannerRegistry::instance();
  for (const auto& kv : planners) {
    BenchPlanner p;
    p.id = kv.first.Scalar();
    p.line = core::yamlLine(kv.first);
    const YAML::Node spec = kv.second;
    if (spec.IsScalar()) {
      p.type = spec.Scalar();  // shorthand `astar: grid_astar`
    } else {
      r.requireMap(spec, "planner '" + p.id + "'");
      if (!spec["type"])
        r.fail(spec, "planner '" + p.id + "' has no 'type'", "type: one of the registered planner types");
      p.type = r.scalar(spec["type"], "type");
      for (const auto& param : spec) {
        const std::string key = param.first.Scalar();
        if (key == "type") continue;
        if (key == "time_budget_s") {
          p.time_budget_s = r.number(param.second, key, 1e-6, 1e6);
          continue;
        }
        if (key == "replan") {
          bool on = false;
          if (!param.second.IsScalar() || !YAML::convert<bool>::decode(param.second, on))
            r.fail(param.second, "planner '" + p.id + "': replan is not a boolean", "replan: true or replan: false");
          p.replan = on;
          continue;
        }
        p.params[key] = r.scalar(param.second, key);
      }
    }
    if (p.id.empty()) r.fail(kv.first, "empty planner id");
    for (const auto& other : config.planners)
      if (other.id == p.id) r.fail(kv.first, "planner id '" + p.id + "' appears twice");
    try {
      registry.validate(p.type, p.params);
    } catch (const std::invalid_argument& e) {
      throw InputError(path, p.line, std::string("planner '") + p.id + "': " + e.what());
    }
    config.planners.push_back(std::move(p));
  }

  const YAML::Node scenarios = root["scenarios"];
  if (!scenarios) throw InputError(path, 1, "missing key 'scenarios'", "a list of {file: ..., time_limit_s: ...}");
  if (!scenarios.IsSequence() || scenarios.size() == 0)
    r.fail(scenarios, "'scenarios' is not a non-empty list", "- file: scenario.yaml");
  for (const auto& entry : scenarios) {
    BenchScenario s;
    s.line = core::yamlLine(entry);
    // (Never assign one YAML::Node to another: yaml-cpp's operator= rewrites the referenced node.)
    if (!entry.IsScalar()) {
      r.requireMap(entry, "a scenario entry");
      r.checkKeys(entry, {"file", "name", "time_limit_s", "success", "set"}, "a scenario entry");
      if (!entry["file"]) r.fail(entry, "scenario entry has no 'file'", "file: path/to/scenario.yaml");
    }
    const YAML::Node node = entry.IsScalar() ? entry : entry["file"];
    if (entry.IsScalar()) {
      s.file = entry.Scalar();
    } else {
      s.file = r.scalar(entry["file"], "file");
      if (entry["name"]) s.name = r.scalar(entry["name"], "name");
      if (entry["time_limit_s"]) s.time_limit_s = r.number(entry["time_limit_s"], "time_limit_s", 1e-6, 1e6);
      if (entry["success"]) s.success = readSuccess(r, entry["success"]);
      if (entry["set"]) s.overrides = readOverrides(r, entry["set"]);
    }
    fs::path file(s.file);
    if (file.is_relative()) file = base / file;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      r.fail(node, "scenario file '" + s.file + "' does not exist", "a readable file");
    s.file = file.lexically_normal().string();
    if (s.name.empty()) s.name = fs::path(s.file).stem().string();
    for (const auto& other : config.scenarios)
      if (other.name == s.name)
        r.fail(entry, "scenario name '" + s.name + "' appears twice", "unique names (add name:)");
    if (s.success.within_s > 0.0 && s.time_limit_s > 0.0 && s.success.within_s > s.time_limit_s)
      r.fail(entry, "success.within_s is past the scenario's time_limit_s");
    config.scenarios.push_back(std::move(s));
  }
  // Sweep axes: every scenario entry becomes one entry per axis value, `name[key=value]`, with
  // key=value as its last override (one axis at a time from the entry's own values).
  const YAML::Node sweep = root["sweep"];
  if (sweep) {
    if (!sweep.IsSequence() || sweep.size() == 0)
      r.fail(sweep, "'sweep' is not a non-empty list", "- {key: sensing.position_noise, values: [0, 0.1]}");
    std::vector<BenchScenario> expanded;
    struct Axis {
      std::string key, unit;
      std::vector<std::string> values;
    };
    std::vector<Axis> axes;
    for (const auto& axis : sweep) {
      r.requireMap(axis, "a sweep axis");
      r.checkKeys(axis, {"key", "values", "unit"}, "a sweep axis");
      if (!axis["key"] || !axis["values"]) r.fail(axis, "a sweep axis needs 'key' and 'values'", "{key: K, values: [...]}");
      const std::string key = r.scalar(axis["key"], "key");
      if (key.empty() || key.find('=') != std::string::npos) r.fail(axis["key"], "sweep key '" + key + "' is not a key path");
      const YAML::Node values = axis["values"];
      if (!values.IsSequence() || values.size() == 0 || values.size() > 1000)
        r.fail(values, "sweep values of '" + key + "' are not a list of 1 to 1000 values", "[0, 0.05, 0.1]");
      std::vector<std::string> vs;
      for (const auto& v : values) vs.push_back(r.scalar(v, "values"));
      // The unit labels the plots' x axis ("sensing.neighbour_noise (m)"); optional, "" = none.
      const std::string unit = axis["unit"] ? r.scalar(axis["unit"], "unit") : std::string();
      axes.push_back({key, unit, vs});
    }
    for (const BenchScenario& s : config.scenarios) {
      for (const auto& [key, unit, vs] : axes) {
        for (const std::string& v : vs) {
          BenchScenario e = s;
          e.base = s.name, e.axis_key = key, e.axis_value = v, e.axis_unit = unit;
          e.name = s.name + "[" + key + "=" + v + "]";
          e.overrides.push_back(key + "=" + v);
          for (const auto& other : expanded)
            if (other.name == e.name) r.fail(sweep, "sweep entry '" + e.name + "' appears twice", "unique values");
          expanded.push_back(std::move(e));
        }
      }
    }
    config.scenarios = std::move(expanded);
  }
  return config;
}
}  // namespace

}  // namespace swarmform::benchmark
