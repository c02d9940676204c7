#pragma once
// The benchmark configuration (`swarmform bench CONFIG.yaml`, docs/bench.md): which scenarios, which
// planner instances, which seeds, and how each scenario judges success. Loading validates everything
// a sweep needs before the first run starts (a config error never surfaces half way through a sweep).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planners/registry.h"

namespace swarmform::benchmark {

// When a run counts as a success: the plan is solved and the entering rate reaches `entering` at some
// time t <= within_s (and the coverage rate reaches `coverage` by then, when set), with at most
// `max_collisions` collisions when set.
struct SuccessRule {
  double entering = 0.95;
  std::optional<double> coverage;
  double within_s = 0.0;  // resolved: the scenario's time limit when the config does not say
  std::optional<long> max_collisions;
  // "entering>=0.95 by 15s", "entering>=0.95 & coverage>=0.9 by 20s, collisions<=0".
  std::string describe() const;
};

struct BenchScenario {
  std::string name;  // unique; the `name:` key or the file's stem
  std::string file;  // path as resolved against the config's folder
  // Simulated duration (s). 0 = the scenario file's own duration.
  double time_limit_s = 0.0;
  SuccessRule success;
  std::vector<std::string> overrides;  // "key=value" (--set style), applied after the file is read
  int line = 0;                        // line of the entry in the config (for errors)
  // A sweep axis (`sweep:` in the config, docs/bench.md): this entry is `base` with axis_key set to
  // axis_value (the last override). Empty without a sweep.
  std::string base, axis_key, axis_value;
  std::string axis_unit;  // the axis's `unit:` (for plot labels), "" when not given
};

struct BenchPlanner {
  std::string id;                // instance id, unique
  std::string type;              // registry type
  planners::ParamValues params;  // as given (defaults are the type's)
  // Planning time budget (s); <= 0 = the scenario's own.
  double time_budget_s = 0.0;
  // `replan: true|false`: replanning during the run on or off for this instance (the scenario's
  // replan.enabled otherwise), so one planner can run with and without it side by side.
  std::optional<bool> replan;
  int line = 0;
  // "k=v;k=v" in key order, "" with no parameters.
  std::string paramsText() const;
};

struct BenchConfig {
  std::string file;  // the config path
  std::string name;  // `name:` or the file's stem
  std::vector<BenchScenario> scenarios;
  std::vector<BenchPlanner> planners;
  std::vector<std::uint64_t> seeds;
  // A run taking longer than this wall time is cancelled and recorded as a timeout.
  double wall_limit_s = 120.0;
};

// Reads and validates a config: YAML syntax, required keys, known planner types and valid parameters
// (through the registry), existing scenario files, a valid seed list, unique ids and names.
// Throws core::InputError ("file:line: what is wrong (expected ...)").
// Scenario files are only checked for existence here; loading them is the runner's validation step
// (validateScenarios in sweep_runner.h).
BenchConfig loadBenchConfig(const std::string& path);

// "1,2,5", "1-5", "1-3,10,20-22": ascending or not, but unique positive integers. Throws InputError
// naming `file` and `line` (line <= 0: none) on an empty list, a non-integer, a reversed range, a
// duplicate, or more than 100000 seeds.
// The largest seed: 2^53, the last integer a double (JSON, runs.csv read back) holds exactly.
inline constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 53;
std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& file = "--seeds", int line = 0);

// "K/N" with 1 <= K <= N. Throws InputError("--shard: ...").
struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool contains(std::size_t run) const { return static_cast<int>(run % static_cast<std::size_t>(count)) == index - 1; }
};
ShardSpec parseShard(const std::string& text);

}  // namespace swarmform::benchmark
