// Issue 13: the CLI behaves as the docs say: one-line parse errors, global options after the
// subcommand, score at the nearest recorded time, a pure --scen CSV, the bundled rooms64 problems,
// and the OS reason in "cannot open".
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::writeText;

const std::string kSource = SWARMFORM_SOURCE_DIR;

CliResult run(const std::string& args) {
  return swarmform::test::runSwarmform(args, swarmform::test::tempDir("cli_docs_io"));
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(CliDocs, UnknownSubcommandIsOneLineListingTheSubcommands) {
  const CliResult r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("error: unknown subcommand 'frobnicate' (expected one of run, score, plan, list, bench", 0),
            0u)
      << r.err;
  const CliResult none = run("");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("error: no subcommand given"), std::string::npos) << none.err;
}

TEST(CliDocs, OutOfRangeSeedNamesTheBoundNotDblMax) {
  const CliResult r = run("run '" + kSource + "/data/scenarios/paper.yaml' --seed -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("error: --seed -1: out of range (expected >= 0; see swarmform run --help)"),
            std::string::npos)
      << r.err;
  EXPECT_LT(r.err.size(), 120u) << r.err;
}

TEST(CliDocs, UnknownOptionIsOneLineWithTheHelpHint) {
  const CliResult r = run("list planners --frob");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: unknown argument --frob (see swarmform list --help)\n");
}

TEST(CliDocs, PluginIsAGlobalOptionBeforeOrAfterTheSubcommand) {
  const std::string plugin = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";
  if (!fs::exists(plugin)) GTEST_SKIP() << "example plugin not built";
  const std::string scenario = "'" + kSource + "/data/scenarios/paper.yaml'";
  const CliResult after = run("plan " + scenario + " --plugin '" + plugin + "' --planner example_visibility");
  EXPECT_EQ(after.code, 0) << after.err;
  EXPECT_NE(after.out.find("example_visibility"), std::string::npos) << after.out;
  const CliResult before = run("--plugin '" + plugin + "' plan " + scenario + " --planner example_visibility");
  EXPECT_EQ(before.code, 0) << before.err;
  EXPECT_EQ(before.out.substr(0, before.out.find("time_s")), after.out.substr(0, after.out.find("time_s")));
  const CliResult help = run("--help");
  EXPECT_NE(help.out.find("docs/plugins.md"), std::string::npos) << help.out;
}

TEST(CliDocs, ScoreBetweenRecordedTimesUsesTheNearestWithANote) {
  const fs::path dir = swarmform::test::tempDir("cli_docs_score");
  writeText(dir / "traj.csv", "t,agent,x,y\n0.0,0,40,40\n0.0,1,41,40\n0.1,0,40,40\n0.1,1,40.2,40\n");
  const std::string base = "score --shape '" + kSource + "/data/shapes/snowflake.pgm' --positions '" +
                           (dir / "traj.csv").string() + "' --center 40,40";
  const CliResult exact = run(base + " --time 0.1");
  ASSERT_EQ(exact.code, 0) << exact.err;
  EXPECT_EQ(exact.err, "");
  const CliResult between = run(base + " --time 0.07");
  ASSERT_EQ(between.code, 0) << between.err;
  EXPECT_EQ(between.out, exact.out);  // scored t = 0.1, the nearest recorded time
  EXPECT_NE(between.err.find("note: "), std::string::npos) << between.err;
  EXPECT_NE(between.err.find("nearest recorded time t = 0.1"), std::string::npos) << between.err;
  const CliResult missing = run("score --shape '" + kSource + "/data/shapes/snowflake.pgm' --positions '" +
                                (dir / "nope.csv").string() + "' --center 40,40");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot open the positions file (No such file or directory)"), std::string::npos)
      << missing.err;
}

// Every stdout line of `plan --scen` is the header or a row of 9 fields; the summary is on stderr.
void expectPureCsv(const std::string& csv, std::size_t rows) {
  std::istringstream in(csv);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
    EXPECT_EQ(line.find('#'), std::string::npos) << line;
    ++n;
  }
  EXPECT_EQ(n, rows + 1);  // the header and one row per problem
}

TEST(CliDocs, ScenCsvHoldsOnlyRowsAndTheBundledRoomsProblemsAllMatch) {
  const std::string scen = "'" + kSource + "/data/maps/rooms64.map.scen'";
  const CliResult r = run("plan --scen " + scen);
  ASSERT_EQ(r.code, 0) << r.err;
  expectPureCsv(r.out, 16);
  EXPECT_NE(r.err.find("matched 16/16 optimal lengths"), std::string::npos) << r.err;
  const fs::path dir = swarmform::test::tempDir("cli_docs_scen");
  const CliResult to_file = run("plan --scen " + scen + " --out '" + (dir / "r.csv").string() + "'");
  ASSERT_EQ(to_file.code, 0) << to_file.err;
  expectPureCsv(swarmform::test::slurp(dir / "r.csv"), 16);
  EXPECT_NE(to_file.err.find("matched 16/16"), std::string::npos) << to_file.err;
}

TEST(CliDocs, CannotOpenSaysWhy) {
  const CliResult scen = run("plan --scen /nonexistent/x.scen");
  EXPECT_EQ(scen.code, 2);
  EXPECT_NE(scen.err.find("cannot open the scenario file (No such file or directory)"), std::string::npos)
      << scen.err;
  const CliResult map = run("plan --map /nonexistent/x.map --start 1,1 --goal 2,2");
  EXPECT_EQ(map.code, 2);
  EXPECT_NE(map.err.find("cannot open the map file (No such file or directory)"), std::string::npos) << map.err;
}

}  // namespace

namespace {

// Item 15: a formation that fits the map but, placed at the goal, sticks out of it is warned about.
TEST(CliDocs, FormationStickingOutOfTheMapIsWarned) {
  const std::string scenario = "'" + kSource + "/data/scenarios/paper.yaml'";
  const fs::path dir = swarmform::test::tempDir("cli_docs_outside");
  // A 0.5 s run cannot meet the paper's criterion (exit 1); one it meets keeps the exit code at 0.
  const std::string met = " --set success.entering=0 --set success.coverage=0";
  fs::remove_all(dir / "edge");
  fs::remove_all(dir / "inside");
  const CliResult edge = run("run " + scenario + met +
                             " --set goal=[48,45] --set duration=0.5 --no-figures --quiet --out '" +
                             (dir / "edge").string() + "'");
  EXPECT_EQ(edge.code, 0) << edge.err;
  EXPECT_NE(edge.err.find("warning: the formation placed at the goal (48, 45) sticks out of the map by up to"),
            std::string::npos)
      << edge.err;
  const CliResult inside = run("run " + scenario + met + " --set duration=0.5 --no-figures --quiet --out '" +
                               (dir / "inside").string() + "'");
  EXPECT_EQ(inside.code, 0) << inside.err;
  EXPECT_EQ(inside.err.find("sticks out"), std::string::npos) << inside.err;
}

}  // namespace

namespace {

// Item 1: the bench configs name every planner as `--planner` takes it: the type id (as `list
// planners` prints it), or `astar`, the grid A* instance every scenario declares.
TEST(CliDocs, BenchPlannerNamesAreWhatPlannerTakes) {
  const CliResult list = run("list planners");
  ASSERT_EQ(list.code, 0) << list.err;
  const bool ompl = list.out.find("ompl_rrtstar") != std::string::npos;
  for (const char* config : {"/data/bench/default.yaml", "/data/bench/paper_planners.yaml"}) {
    std::ifstream in(kSource + config);
    std::string line;
    std::size_t n = 0;
    bool in_planners = false;
    while (std::getline(in, line)) {
      if (line.rfind("planners:", 0) == 0) in_planners = true;
      else if (!line.empty() && line[0] != ' ' && line[0] != '#') in_planners = false;
      const std::size_t colon = line.find(": {type: ");
      if (!in_planners || colon == std::string::npos) continue;
      const std::string id = line.substr(2, colon - 2);
      const std::string type = line.substr(colon + 9, line.find_first_of(",}", colon + 9) - colon - 9);
      ++n;
      const bool listed = type.rfind("ompl_", 0) != 0 || ompl;  // built without OMPL: no ompl_* types
      if (id == "astar") {
        EXPECT_EQ(type, "grid_astar") << config;
      } else {
        EXPECT_EQ(id, type) << config;
        if (listed) EXPECT_NE(list.out.find(type), std::string::npos) << type;
      }
      if (!listed) continue;
      const CliResult plan = run("plan '" + kSource + "/data/bench/scenarios/u_trap.yaml' --planner " + id);
      EXPECT_NE(plan.code, 2) << id << ": " << plan.err;
    }
    EXPECT_EQ(n, 10u) << config;
  }
  if (!ompl) return;
  // The short name is not an id, but the error says which one is.
  const CliResult short_name = run("plan '" + kSource + "/data/bench/scenarios/u_trap.yaml' --planner rrtstar");
  EXPECT_EQ(short_name.code, 2);
  EXPECT_NE(short_name.err.find("unknown planner 'rrtstar'; did you mean 'ompl_rrtstar'?"), std::string::npos)
      << short_name.err;
}

}  // namespace

namespace {

// Item 10: `plan --map` states points in the frame typed (MovingAI: column X, row Y from the top),
// not the planner's (y up): rooms64's cell (0, 0) is its top-left wall, internally (0.5, 63.5).
TEST(CliDocs, PlanOnAMapNamesTheStartAsTyped) {
  const CliResult r = run("plan --map '" + kSource + "/data/maps/rooms64.map' --start 0,0 --goal 58,5");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("message:    start (0, 0) "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("63.5"), std::string::npos) << r.out;
}

}  // namespace
