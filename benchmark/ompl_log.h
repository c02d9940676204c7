#pragma once
// The benchmark's runs as an OMPL benchmark log (the text format ompl::tools::Benchmark writes and
// OMPL's ompl_benchmark_statistics turns into the SQLite database Planner Arena reads).
// One experiment per scenario; one planner block per planner instance; one run per seed. Run
// properties are typed REAL / INTEGER / BOOLEAN / ENUM ("time REAL", "solved BOOLEAN",
// "status ENUM", ...); values are written each followed by "; "; a missing value is empty (NULL in
// SQLite). The swarm's entering/coverage curves are the progress properties (time, entering,
// coverage).
// ompl_benchmark_statistics reads one experiment per file, so every scenario gets its own file
// ompl/<scenario>.log, and results.log holds all runs as one experiment named after the bench, with
// the scenario as an ENUM run property.
#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/run_row.h"
#include "benchmark/sweep_config.h"

namespace swarmform::benchmark {

// One experiment named `experiment` holding `rows` (any scenarios). With `scenario_property`, a
// "scenario ENUM" run property (the config's scenario order) tells the scenarios apart.
std::string omplLogText(const std::string& experiment, const BenchConfig& config, const std::vector<RunRow>& rows,
                        bool scenario_property);
// Writes out_dir/results.log and out_dir/ompl/<scenario>.log. Throws std::runtime_error on I/O errors.
void writeOmplLogs(const std::string& out_dir, const BenchConfig& config, const std::vector<RunRow>& rows);

// The "name TYPE" lines of the run properties, in the log's order: the run figures with an OMPL
// property (sim/metric_table.h) and the fixed ones (seed, status, ...); "scenario ENUM" last when
// `scenario_enum` is not empty.
std::vector<std::string> omplRunPropertyNames(const std::vector<std::string>& scenario_enum);

// The log's `solved`: an exact or approximate plan with a collision-free path (path clearance >= 0;
// no clearance, as without obstacles, counts as free).
bool omplSolved(const RunRow& r);
// A seed list as one token: consecutive runs joined ("1-5"), others by commas ("1,3,7-9"); "0" if empty.
std::string seedListText(const std::vector<std::uint64_t>& seeds);

// A file-name-safe version of a name ([A-Za-z0-9_.-], others -> '_'); a name of dots only ("." or
// "..", which name no folder of its own) becomes as many '_'.
std::string safeFileName(const std::string& name);

}  // namespace swarmform::benchmark
