// `swarmform bench` end to end through the built executable: config errors stop before any run with
// exit code 2 and one line; a sweep writes every output; shards merged equal the unsharded sweep;
// --resume skips what is done; progress lines on a non-terminal stderr, none with --quiet.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(SWARMFORM_TEST_DATA) + "/bench";

using Result = swarmform::test::CliResult;
using swarmform::test::runSwarmform;
std::string readFile(const fs::path& p) { return swarmform::test::slurp(p); }
std::string q(const std::string& s) { return swarmform::test::shellQuote(s); }

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_benchcli_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Result run(const std::string& args, const fs::path& scratch) { return runSwarmform(args, scratch); }

// runs.csv without the wall-clock columns (plan_time_s, sim_wall_s); the fixture has no quoted fields.
std::string withoutTiming(const fs::path& csv) {
  std::istringstream in(readFile(csv));
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (header) {
      for (const auto& name : f) keep.push_back(name != "plan_time_s" && name != "sim_wall_s");
      header = false;
    }
    for (std::size_t i = 0; i < f.size(); ++i)
      if (i >= keep.size() || keep[i]) out += f[i] + ",";
    out += "\n";
  }
  return out;
}

std::size_t lineCount(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

TEST(BenchCli, ConfigErrorsStopBeforeAnyRunWithExitCode2) {
  const fs::path dir = tempDir("errors");
  fs::copy_file(kFixtures + "/tiny.yaml", dir / "tiny.yaml");
  writeFile(dir / "unknown_planner.yaml",
            "seeds: [1]\nplanners:\n  a: {type: straight}\n  b: {type: warp_drive}\nscenarios: [tiny.yaml]\n");
  writeFile(dir / "missing_scenario.yaml",
            "seeds: [1]\nplanners:\n  a: {type: straight}\nscenarios:\n  - file: nope.yaml\n");
  writeFile(dir / "bad_seeds.yaml", "seeds: [1, -2]\nplanners:\n  a: {type: straight}\nscenarios: [tiny.yaml]\n");
  writeFile(dir / "a_file", "not a folder");
  // A scenario file that exists but is invalid is caught when the scenarios are validated, still
  // before any run.
  writeFile(dir / "broken.yaml", "name: broken\nmap: {bounds: [0, 0, 10, 10]}\nwarp: 9\n");
  writeFile(dir / "broken_scenario.yaml", "seeds: [1]\nplanners:\n  a: {type: straight}\nscenarios: [broken.yaml]\n");
  const std::string tiny = kFixtures + "/tiny_bench.yaml";
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {q((dir / "unknown_planner.yaml").string()),
       "unknown_planner.yaml:4: planner 'b': unknown planner type 'warp_drive'"},
      {q((dir / "missing_scenario.yaml").string()),
       "missing_scenario.yaml:5: scenario file 'nope.yaml' does not exist"},
      {q((dir / "bad_seeds.yaml").string()), "bad_seeds.yaml:1: seed '-2' is not an integer >= 0"},
      {q((dir / "no_such_config.yaml").string()), "no_such_config.yaml: cannot read the bench config"},
      {q((dir / "broken_scenario.yaml").string()), "broken.yaml:"},
      {q(tiny) + " --seeds 5-1", "--seeds: seed range '5-1' is reversed"},
      {q(tiny) + " --shard 3/2", "--shard: '3/2' is out of range"},
      {q(tiny) + " --out " + q((dir / "a_file" / "sub").string()), "cannot create the output folder"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    // Point every sweep at a fresh folder so "nothing ran" is visible as "no runs.csv".
    std::string args = "bench ";
    args += c.args;
    if (c.args.find("--out") == std::string::npos) args += " --out " + q(out.string());
    const Result r = run(args, dir);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "runs.csv")) << args;
  }
  fs::remove_all(dir);
}

// bench --keep-runs (issue 17): every run's folder with its replay, linked from summary.html.
TEST(BenchCli, KeepRunsWritesEachRunsReplayAndLinksIt) {
  const fs::path dir = tempDir("keep_runs");
  const fs::path out = dir / "out";
  const Result r = run("bench " + q(kFixtures + "/tiny_bench.yaml") + " --quiet --no-plots --keep-runs --out " +
                           q(out.string()),
                       dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = readFile(out / "summary.html");
  // 1 scenario x 2 planners x 3 seeds: 6 folders, 6 links, in scenario / planner / seed order.
  std::size_t last = 0;
  for (const char* planner : {"astar", "straight"})
    for (int seed = 1; seed <= 3; ++seed) {
      const std::string rel = std::string("runs/tiny/") + planner + "/seed_" + std::to_string(seed);
      for (const char* f : {"replay.html", "summary.json", "trajectories.csv"})
        EXPECT_TRUE(fs::exists(out / rel / f)) << rel << "/" << f;
      EXPECT_FALSE(fs::exists(out / rel / "fig_path.png")) << rel;  // no figures
      const std::size_t at = html.find("href=\"" + rel + "/replay.html\"");
      ASSERT_NE(at, std::string::npos) << rel;
      EXPECT_GT(at, last) << rel;
      last = at;
    }
  // The kept run is the bench's run: the same seed in its summary.
  EXPECT_NE(readFile(out / "runs/tiny/astar/seed_2/summary.json").find("\"seed\": 2"), std::string::npos);
  // Without the flag: no runs/ folder and no Runs table.
  const fs::path plain = dir / "plain";
  ASSERT_EQ(run("bench " + q(kFixtures + "/tiny_bench.yaml") + " --quiet --no-plots --out " + q(plain.string()), dir).code, 0);
  EXPECT_FALSE(fs::exists(plain / "runs"));
  EXPECT_EQ(readFile(plain / "summary.html").find("<h2>Runs</h2>"), std::string::npos);
}

TEST(BenchCli, SweepShardsMergeAndResume) {
  const fs::path dir = tempDir("sweep");
  const std::string tiny = q(kFixtures + "/tiny_bench.yaml");
  const fs::path full = dir / "full", s1 = dir / "s1", s2 = dir / "s2", merged = dir / "merged";

  Result r = run("bench " + tiny + " --jobs 2 --out " + q(full.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  // Not a terminal: plain progress lines, one per run, then the totals.
  EXPECT_NE(r.err.find("bench: 6 runs to do"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bench: [6/6] "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bench: 6 runs (6 executed, 0 resumed, 0 failed)"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, (full / "summary.md").string() + "\n");
  for (const char* f : {"runs.csv", "progress.csv", "summary.md", "summary.csv", "summary.json", "bench.json",
                        "results.log", "ompl/tiny.log", "plots/tiny_success_by_planner.png", "plots/tiny_plan_time_by_planner.png",
                        "plots/tiny_path_length_by_planner.png", "plots/tiny_t_enter95_by_planner.png",
                        "plots/success_by_scenario.png", "plots/t_enter95_by_scenario.png"})
    EXPECT_TRUE(fs::exists(full / f)) << f;
  EXPECT_EQ(lineCount(readFile(full / "runs.csv")), 7u);  // header + 6 runs

  r = run("bench " + tiny + " --quiet --jobs 1 --shard 1/2 --out " + q(s1.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  r = run("bench " + tiny + " --quiet --jobs 2 --shard 2/2 --out " + q(s2.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lineCount(readFile(s1 / "runs.csv")), 4u);
  r = run("bench merge " + q(s2.string()) + " " + q(s1.string()) + " --out " + q(merged.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(withoutTiming(merged / "runs.csv"), withoutTiming(full / "runs.csv"));
  EXPECT_TRUE(fs::exists(merged / "summary.md"));
  EXPECT_TRUE(fs::exists(merged / "results.log"));
  // A single shard merged alone is incomplete: exit code 1 and a warning.
  r = run("bench merge " + q(s1.string()) + " --out " + q((dir / "partial").string()), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("3 runs of the sweep are in none of the folders"), std::string::npos) << r.err;

  // Resume into the shard-1 folder: only shard 2's runs execute, and the result equals the full sweep.
  r = run("bench " + tiny + " --resume --jobs 2 --out " + q(s1.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("bench: 6 runs (3 executed, 3 resumed, 0 failed)"), std::string::npos) << r.err;
  EXPECT_EQ(withoutTiming(s1 / "runs.csv"), withoutTiming(full / "runs.csv"));
  fs::remove_all(dir);
}

TEST(BenchCli, HelpNamesEveryOption) {
  const fs::path dir = tempDir("help");
  const Result r = run("bench --help", dir);
  EXPECT_EQ(r.code, 0);
  for (const char* opt : {"--jobs", "--out", "--shard", "--resume", "--quiet", "--seeds", "merge"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  fs::remove_all(dir);
}

}  // namespace

namespace {

// The first line of `text` that contains `needle`, "" when none does.
std::string lineWith(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find(needle) != std::string::npos) return line;
  return "";
}

}  // namespace

// Issue 31 part 3 on the bundled u_trap: the straight segment runs through the cup (clearance < 0)
// and its swarm stays in the trap (0% success). Its path is the shortest, yet it is marked invalid
// in the tables and plots and never bold; the best path length is A*'s, the shortest collision-free
// one. Before the fix the straight line's 27 m path was bold in summary.md.
TEST(BenchCli, InvalidRunsAreMarkedAndNeverBest) {
  const fs::path dir = tempDir("u_trap");
  const fs::path config = dir / "u_trap_bench.yaml";
  std::ofstream(config) << "name: trap\nseeds: \"1-2\"\nwall_limit_s: 120\nplanners:\n"
                           "  straight: {type: straight}\n  astar: {type: grid_astar, resolution: 0.5}\n"
                           "scenarios:\n  - file: "
                        << SWARMFORM_SOURCE_DIR << "/data/bench/scenarios/u_trap.yaml\n"
                        << "    time_limit_s: 22\n    success: {entering: 0.95, within_s: 22}\n";
  const fs::path out = dir / "out";
  const Result r = run("bench " + q(config.string()) + " --quiet --format svg --out " + q(out.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = readFile(out / "summary.md");
  const std::string straight = lineWith(md, "| straight \xe2\x9c\x97 | straight |");
  const std::string astar = lineWith(md, "| astar | grid_astar |");
  ASSERT_FALSE(straight.empty()) << md;  // marked invalid
  ASSERT_FALSE(astar.empty()) << md;
  EXPECT_EQ(straight.find("**"), std::string::npos) << straight;  // nothing of it bold
  EXPECT_NE(straight.find("0% (0/2)"), std::string::npos) << straight;
  EXPECT_NE(straight.find("2 paths collide"), std::string::npos) << straight;
  // A*'s path-length cell (the fifth cell: planner, type, success, plan time, path length) is bold.
  std::vector<std::string> cells;
  for (std::size_t a = 0, b; (b = astar.find('|', a + 1)) != std::string::npos; a = b) cells.push_back(astar.substr(a + 1, b - a - 1));
  ASSERT_GT(cells.size(), 4u) << astar;
  EXPECT_EQ(cells[4].rfind(" **", 0), 0u) << cells[4];
  EXPECT_NE(md.find("\xe2\x9c\x97 invalid: no run met the success rule with a collision-free path"), std::string::npos);
  // summary.csv and summary.json carry the mark; straight is best in nothing.
  const std::string csv = readFile(out / "summary.csv");
  const std::string csv_straight = lineWith(csv, "u_trap,straight,");
  EXPECT_NE(csv_straight.find(",0,0,0,2,1,"), std::string::npos) << csv_straight;  // errors, timeouts 0; valid 0, 2 collide, invalid
  EXPECT_EQ(csv_straight.substr(csv_straight.size() - 2), ",,") << csv_straight;  // no best, better than nobody
  EXPECT_NE(readFile(out / "summary.json").find("\"invalid\": true"), std::string::npos);
  // The plots: the label carries the mark and a legend line says what it means (the SVG's <desc>
  // holds the drawn text); the overview marks it too.
  for (const char* svg : {"plots/u_trap_path_length_by_planner.svg", "plots/u_trap_success_by_planner.svg",
                          "plots/path_length_by_scenario.svg"}) {
    const std::string text = readFile(out / svg);
    EXPECT_NE(text.find("\xe2\x9c\x97 invalid"), std::string::npos) << svg;
  }
  const std::string box = readFile(out / "plots/u_trap_path_length_by_planner.svg");
  EXPECT_NE(box.find("\nstraight \xe2\x9c\x97\n"), std::string::npos);
  EXPECT_NE(box.find("\nastar\n"), std::string::npos);
  fs::remove_all(dir);
}
