// Issues 31 and 32: errors name what the user typed (the --set, the option, the obstacle's name), read
// right, never carry a library's own wording or a 10 MB value, and the same mistake has the same exit
// code in every command. Each case through the built executable: exit code and the one line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::shellQuote;
using swarmform::test::slurp;
using swarmform::test::writeText;

const std::string kTinyBench = std::string(SWARMFORM_TEST_DATA) + "/bench/tiny_bench.yaml";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

class InputMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = swarmform::test::tempDir("input_messages");
    base = swarmform::test::minimalScenario(dir);
    writeText(dir / "mini.yaml", base + "success: {entering: 0, coverage: 0}\n");
    scenario = shellQuote((dir / "mini.yaml").string());
  }
  CliResult run(const std::string& args) { return swarmform::test::runSwarmform(args, dir); }
  // Exit `code`, exactly one line on stderr, and that line starts with `prefix` after "error: ".
  void expectError(const std::string& args, const std::string& line_start, int code = 2) {
    const CliResult r = run(args);
    EXPECT_EQ(r.code, code) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: " + line_start, 0), 0u) << args << "\n" << r.err;
  }
  std::string out() const { return " --quiet --no-figures --force --out " + shellQuote((dir / "o").string()); }
  fs::path dir;
  std::string base, scenario;
};

TEST_F(InputMessages, OverridesAreBlamedOnTheSetNotOnAFileLine) {
  // The whole entry written by --set: its errors are the --set's (before: "mini.yaml:1", a line of the file).
  expectError("run " + scenario + " --set 'obstacles.0={type: circle, center: [5, 5], radius: -1}'" + out(),
              "--set obstacles.0={type: circle, center: [5, 5], radius: -1}: obstacles[0] (circle): radius -1 is negative");
  // One key of an entry.
  expectError("run " + scenario + " --set obstacles.0.radius=1" + out(),
              "--set obstacles.0.radius=1: obstacles[0] (point): unknown key 'radius'");
  // A gain's range (before: the controller section's file line).
  expectError("run " + scenario + " --set controller.gains.c1=-3" + out(),
              "--set controller.gains.c1=-3: controller.gains.c1 = -3 is out of range [0, 1000]");
  // The same mistakes in the file name the file's line.
  writeText(dir / "gain.yaml", base + "controller:\n  gains: {c1: -3}\n");
  expectError("run " + shellQuote((dir / "gain.yaml").string()) + out(),
              (dir / "gain.yaml").string() + ":19: controller.gains.c1 = -3 is out of range");
}

TEST_F(InputMessages, OptionsAreNamedAsTyped) {
  // Before: "--set planner.id=a_star", which the user never typed; `plan` blamed the scenario file.
  expectError("run " + scenario + " --planner a_star" + out(), "--planner a_star: unknown planner 'a_star'");
  expectError("plan " + scenario + " --planner ompl_rrtstr", "--planner ompl_rrtstr: unknown planner 'ompl_rrtstr'");
  expectError("run " + scenario + " --controller nope" + out(), "--controller nope: unknown controller 'nope'");
}

TEST_F(InputMessages, IndexAndListMessagesReadRight) {
  // Before: "'20' is not an index of the list 20 (expected an index below 10)".
  expectError("run " + scenario + " --set obstacles.5.radius=1" + out(),
              "--set obstacles.5.radius=1: there is no obstacles.5: obstacles has 1 entry (expected an index from 0 to 0)");
  // Before: "'size' is a list (expected [x, y])" for size: [1].
  expectError("run " + scenario + " --set 'obstacles.0={type: box, center: [5, 5], size: [1]}'" + out(),
              "--set obstacles.0={type: box, center: [5, 5], size: [1]}: obstacles[0] (box): 'size' is a list of 1 value");
  // Before: "not an integer"; 1e9 is a whole number, too large for the limit.
  expectError("run " + scenario + " --set swarm.n=1e9" + out(),
              "--set swarm.n=1e9: swarm.n = 1000000000 is absurdly large (expected N <= 10000000)");
  expectError("run " + scenario + " --set swarm.n=1.5" + out(), "--set swarm.n=1.5: swarm.n = '1.5' is not an integer");
}

TEST_F(InputMessages, GeometryErrorsNameTheObstacle) {
  writeText(dir / "named.yaml",
            replace(base, "  - {type: point, position: [15, 12]}\n",
                    "  - {type: box, name: wall, center: [15, 12], size: [1, -2]}\n"));
  expectError("run " + shellQuote((dir / "named.yaml").string()) + out(),
              (dir / "named.yaml").string() + ":5: obstacles[0] 'wall' (box): size has a side <= 0");
}

TEST_F(InputMessages, LongValuesAreCutInMessages) {
  // A 100 KB value on the command line (a single argument may not be much longer) is quoted as its
  // first 80 characters and its size.
  writeText(dir / "long.txt", std::string(100'000, 'a'));
  const CliResult r = run("run " + scenario + " --set \"name=$(cat " + shellQuote((dir / "long.txt").string()) +
                          ")x: [\"" + out());
  EXPECT_EQ(r.code, 2) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 600u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("--set name=aaaa"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("... (100004 bytes)"), std::string::npos) << r.err.substr(0, 300);
  // A 10 MB value in a file, where a number belongs.
  writeText(dir / "big.yaml", replace(base, "dt: 0.01", "dt: " + std::string(10'000'000, 'b')));
  const CliResult f = run("run " + shellQuote((dir / "big.yaml").string()) + out());
  EXPECT_EQ(f.code, 2);
  EXPECT_LT(f.err.size(), 600u) << f.err.substr(0, 300);
  EXPECT_NE(f.err.find("... (10000000 bytes)"), std::string::npos) << f.err.substr(0, 300);
}

TEST_F(InputMessages, FilesAreReportedAsWhatTheyAre) {
  fs::create_directories(dir / "folder.yaml");
  expectError("run " + shellQuote((dir / "folder.yaml").string()) + out(),
              (dir / "folder.yaml").string() + ": is a folder, not a scenario file");
  writeText(dir / "cr.yaml", "name: x\rseed: 1\r");
  expectError("run " + shellQuote((dir / "cr.yaml").string()) + out(),
              (dir / "cr.yaml").string() + ": the scenario file has CR-only line endings");
  writeText(dir / "list.yaml", "- a\n- b\n");
  // Before: "list.yaml:1:  is not a mapping" (an empty name).
  expectError("run " + shellQuote((dir / "list.yaml").string()) + out(),
              (dir / "list.yaml").string() + ":1: the top level is not a mapping");
  // A trajectory given as a folder or with CR-only lines: named, with the scenario line that names it.
  fs::create_directories(dir / "traj_dir");
  const std::string moving = "  - {type: box, center: [25, 25], size: [1, 1], motion: {trajectory: ";
  writeText(dir / "t1.yaml", replace(base, "obstacles:\n", "obstacles:\n" + moving + "traj_dir}}\n"));
  expectError("run " + shellQuote((dir / "t1.yaml").string()) + out(),
              (dir / "traj_dir").string() + ": is a folder, not a trajectory file (referenced from " +
                  (dir / "t1.yaml").string() + ":5)");
  writeText(dir / "cr.csv", "t,x,y,theta\r0,25,25,0\r1,25,26,0\r");
  writeText(dir / "t2.yaml", replace(base, "obstacles:\n", "obstacles:\n" + moving + "cr.csv}}\n"));
  expectError("run " + shellQuote((dir / "t2.yaml").string()) + out(),
              (dir / "cr.csv").string() + ": the trajectory file has CR-only line endings");
  writeText(dir / "t3.yaml", replace(base, "obstacles:\n", "obstacles:\n" + moving + "absent.csv}}\n"));
  expectError("run " + shellQuote((dir / "t3.yaml").string()) + out(),
              (dir / "absent.csv").string() + ": cannot open the trajectory file (No such file or directory) (referenced from " +
                  (dir / "t3.yaml").string() + ":5)");
  // A placement file given as a folder (before: "the placement file is empty").
  fs::create_directories(dir / "place_dir");
  writeText(dir / "p.yaml", replace(base, "  placement: {type: disc, radius: 3}\n",
                                    "  placement: {type: file, path: place_dir}\n"));
  expectError("run " + shellQuote((dir / "p.yaml").string()) + out(),
              (dir / "place_dir").string() + ": is a folder, not a placement file");
}

TEST_F(InputMessages, AVelocityThatLeavesEveryDoubleIsRefusedAtLoad) {
  // Before: "spatial index: agent 1 has a non-finite position" in the middle of the run.
  writeText(dir / "fast.yaml",
            replace(base, "obstacles:\n",
                    "obstacles:\n  - {type: circle, center: [25, 25], radius: 1, motion: {velocity: [1.7e308, 0]}}\n"));
  expectError("run " + shellQuote((dir / "fast.yaml").string()) + out(),
              (dir / "fast.yaml").string() + ":5: obstacles[0].motion (circle): motion 'velocity' is faster than 100000 m/s");
}

TEST_F(InputMessages, SeedZeroIsASeedEverywhere) {
  // One rule: `run --seed 0`, a scenario's `seed: 0` and a bench seed list with 0 are all accepted.
  EXPECT_EQ(run("run " + scenario + " --seed 0" + out()).code, 0);
  const fs::path slurm = dir / "slurm_out";
  const CliResult b = run("bench " + shellQuote(kTinyBench) + " --seeds 0-2 --emit-slurm 2 --quiet --out " +
                          shellQuote(slurm.string()));
  EXPECT_EQ(b.code, 0) << b.err;
  // An empty list is refused, not read as "no override" (before: the config's seeds ran).
  expectError("bench " + shellQuote(kTinyBench) + " --seeds '' --out " + shellQuote((dir / "b").string()),
              "--seeds: the seed list is empty");
  EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST_F(InputMessages, EmitSlurmTaskCounts) {
  const std::string bench = "bench " + shellQuote(kTinyBench) + " --out " + shellQuote((dir / "s").string()) + " --emit-slurm ";
  // Before: CLI11's own words, a 300-digit range or "Could not convert".
  expectError(bench + "''", "--emit-slurm: the task count is empty");
  expectError(bench + "0", "--emit-slurm 0: at least one task is needed");
  expectError(bench + "-3", "--emit-slurm -3: not a whole number of tasks");
  expectError(bench + "1.5", "--emit-slurm 1.5: not a whole number of tasks");
  expectError(bench + "abc", "--emit-slurm abc: not a whole number of tasks");
  expectError(bench + "99999999999", "--emit-slurm 99999999999: more than 1000000 tasks");
  // tiny_bench: 2 planners x 3 seeds = 6 runs; a seventh task would have nothing to run.
  expectError(bench + "7", "--emit-slurm 7: more tasks than the sweep has runs (6) (expected a task count from 1 to 6)");
  EXPECT_FALSE(fs::exists(dir / "s"));
  EXPECT_EQ(run(bench + "6 --quiet").code, 0);
}

TEST_F(InputMessages, CliParseErrorsNeverLeakCli11Wording) {
  for (const std::string& args : {"run " + scenario + " --threads 1.5", "run " + scenario + " --threads 0",
                                  "run " + scenario + " --seed abc", "run " + scenario + " --seed -1",
                                  "plan --budget 0 " + scenario, std::string("bench --jobs x")}) {
    const CliResult r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const char* raw : {"Could not convert", "Value ", "not in range", "1.797693"})
      EXPECT_EQ(r.err.find(raw), std::string::npos) << args << ": " << r.err;
  }
  expectError("run " + scenario + " --threads 1.5", "--threads 1.5: not a whole number (expected a whole number in [1, 256]");
  expectError("plan --budget 0 " + scenario, "--budget 0: out of range (expected > 0");
  expectError("run " + scenario + " --seed -1", "--seed -1: out of range (expected >= 0");
}

TEST_F(InputMessages, OffMapGoalsExit2InPlanAndRun) {
  writeText(dir / "m.map", "type octile\nheight 4\nwidth 5\nmap\n.....\n.....\n.....\n.....\n");
  // Before: `plan --map` exited 1 (an "invalid goal") where `run` exits 2 for a goal off its map.
  expectError("plan --map " + shellQuote((dir / "m.map").string()) + " --start 0,0 --goal 500,46",
              "--goal 500,46: cell (500, 46) is outside the 5 x 4 map");
  expectError("run " + scenario + " --set goal=[500,46]" + out(), "--set goal=[500,46]: goal (500, 46) is outside the map");
  EXPECT_EQ(run("plan --map " + shellQuote((dir / "m.map").string()) + " --start 0,0 --goal 4,3").code, 0);
}

TEST_F(InputMessages, AFailedRunSaysWhyOnStderrForEveryKind) {
  // no_path: a wall across the map.
  std::string wall = "obstacles=[";
  for (int k = 0; k <= 30; ++k) wall += (k ? "," : "") + std::string("{type: circle, center: [") + std::to_string(k) + ", 15], radius: 0.8}";
  wall += "]";
  CliResult r = run("run " + scenario + " --set '" + wall + "'" + out());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("failed: plan no_path"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("failed:"), std::string::npos) << r.out;
  // invalid_goal: the goal within the clearance of an obstacle.
  r = run("run " + scenario + " --set 'obstacles=[{type: circle, center: [20, 21.5], radius: 0.5}]' --set planner.clearance=1.5" + out());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("failed: plan invalid_goal: "), std::string::npos) << r.err;
  // The success criterion missed; also with --quiet (a script still learns why).
  writeText(dir / "strict.yaml", base);
  r = run("run " + shellQuote((dir / "strict.yaml").string()) + out());
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("failed: the swarm missed the scenario's success criterion", 0), 0u) << r.err;
}

TEST_F(InputMessages, ScoreTimeAndHeadingMustBeUsable) {
  ASSERT_EQ(run("run " + scenario + out()).code, 0);
  const std::string score = "score --shape " + shellQuote((dir / "square.pgm").string()) + " --positions " +
                            shellQuote((dir / "o" / "trajectories.csv").string()) + " --center 20,20";
  EXPECT_EQ(run(score + " --time 0.5").code, 0);
  // The mini run lasts 1 s: t = 99 is past it (before: silently scored t = 1).
  expectError(score + " --time 99", "--time 99: is outside the times in ");
  expectError(score + " --time -1", "--time -1: is outside the times in ");
  for (const char* bad : {"nan", "inf"}) {
    expectError(score + " --time " + bad, std::string("--time ") + bad + ": the time is not a finite number");
    expectError(score + " --heading " + bad, std::string("--heading ") + bad + ": the heading is not a finite number");
  }
}

#if SWARMFORM_WITH_MPI
// Under mpirun every rank parses and validates the same input: one rank reports it, once, every rank
// exits 2, and no rank aborts the job (no MPI_ABORT banner).
TEST_F(InputMessages, UnderMpiAnInputErrorIsReportedOnce) {
  const std::string mpirun = std::string(SWARMFORM_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " +
                             shellQuote(swarmform::test::kSwarmformBinary);
  fs::create_directories(dir / "mine");
  writeText(dir / "mine" / "keep.txt", "keep\n");
  for (const std::string& args :
       {"bench " + shellQuote(kTinyBench) + " --seeds 5-1 --out " + shellQuote((dir / "x").string()),
        "bench " + shellQuote(kTinyBench) + " --emit-slurm abc",
        "bench " + shellQuote(kTinyBench) + " --out " + shellQuote((dir / "mine").string())}) {
    const fs::path log = dir / "mpi.txt";
    const int status = std::system(("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + mpirun + " " + args +
                                    " >" + shellQuote(log.string()) + " 2>&1 </dev/null")
                                       .c_str());
    const std::string text = slurp(log);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << text;
    std::size_t errors = 0;
    for (std::size_t at = text.find("error:"); at != std::string::npos; at = text.find("error:", at + 1)) ++errors;
    EXPECT_EQ(errors, 1u) << text;
    EXPECT_EQ(text.find("MPI_ABORT"), std::string::npos) << text;
  }
  EXPECT_EQ(slurp(dir / "mine" / "keep.txt"), "keep\n");
  EXPECT_FALSE(fs::exists(dir / "x"));
}
#endif

}  // namespace
