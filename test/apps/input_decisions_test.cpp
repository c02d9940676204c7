// Issue 32, "decide and document": inputs that could mean several things, and what swarmform decided
// they mean (docs/reliability.md, "Decisions on inputs that could mean several things").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::shellQuote;
using swarmform::test::slurp;
using swarmform::test::writeText;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

class InputDecisions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = swarmform::test::tempDir("input_decisions");
    base = swarmform::test::minimalScenario(dir);
  }
  CliResult run(const std::string& args) { return swarmform::test::runSwarmform(args, dir); }
  CliResult runFile(const std::string& name, const std::string& text, const std::string& extra = "") {
    writeText(dir / name, text);
    return run("run " + shellQuote((dir / name).string()) + " --quiet --no-figures --force --out " +
               shellQuote((dir / "o").string()) + extra);
  }
  void expectOneLine(const CliResult& r, const std::string& line_start) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: " + line_start, 0), 0u) << r.err;
  }
  // Four agents at the given rows of a placement file (the fixture's swarm has 12: n set to 4).
  std::string withPlacement(const std::string& csv) {
    writeText(dir / "pos.csv", csv);
    return replace(replace(base, "  n: 12\n", "  n: 4\n"), "  placement: {type: disc, radius: 3}\n",
                   "  placement: {type: file, path: pos.csv}\n");
  }
  fs::path dir;
  std::string base;
};

TEST_F(InputDecisions, DuplicateKeysAreRefusedNamingBothLines) {
  // A second `duration:` (line 18) would silently lose to the first (line 12).
  expectOneLine(runFile("dup.yaml", base + "duration: 5\n"),
                (dir / "dup.yaml").string() + ":18: key 'duration' is given twice (lines 12 and 18)");
  // Inside a nested mapping, and a planner instance defined twice.
  expectOneLine(runFile("dup2.yaml", base + "  instances:\n    a: {type: grid_astar}\n    a: {type: straight}\n"),
                (dir / "dup2.yaml").string() + ":20: key 'a' is given twice (lines 19 and 20)");
  // Flow mappings too.
  expectOneLine(runFile("dup3.yaml", replace(base, "{type: disc, radius: 3}", "{type: disc, radius: 3, radius: 4}")),
                (dir / "dup3.yaml").string() + ":10: key 'radius' is given twice (lines 10 and 10)");
}

TEST_F(InputDecisions, AliasesAreWalkedOnce) {
  // One anchored mapping repeated by 2000 aliases is one node: no duplicate, and checked at once.
  std::string text = base + "extra_shapes:\n  first: &p {a: 1, b: 2}\n";
  for (int k = 0; k < 2000; ++k) text += "  k" + std::to_string(k) + ": *p\n";
  const CliResult r = runFile("alias.yaml", text);
  expectOneLine(r, (dir / "alias.yaml").string() + ":18: unknown key 'extra_shapes'");
}

TEST_F(InputDecisions, PlacedAgentsMustBeInsideTheMapAndOutsideObstacles) {
  // (15, 12) is the fixture's point obstacle: an agent there is inside it (before: a "bodies
  // overlap" warning and a run).
  expectOneLine(runFile("in_obstacle.yaml", withPlacement("x,y\n6,6\n8,6\n15,12\n6,8\n")),
                (dir / "pos.csv").string() + ":4: agent 2 at (15, 12) is inside obstacle 'obstacles[0]'");
  // Outside the 30 x 30 map, and far away.
  expectOneLine(runFile("outside.yaml", withPlacement("x,y\n6,6\n8,6\n31,6\n6,8\n")),
                (dir / "pos.csv").string() + ":4: agent 2 at (31, 6) is outside the map");
  expectOneLine(runFile("far.yaml", withPlacement("x,y\n6,6\n1e308,6\n8,6\n6,8\n")),
                (dir / "pos.csv").string() + ":3: agent 1 at (1e+308, 6) is outside the map");
  // A body touching the edge from inside is still outside: body_radius counts (default 0.2 m).
  expectOneLine(runFile("edge.yaml", withPlacement("x,y\n6,6\n8,6\n0.1,6\n6,8\n")),
                (dir / "pos.csv").string() + ":4: agent 2 at (0.1, 6) is outside the map");
  EXPECT_EQ(runFile("fine.yaml", withPlacement("x,y\n6,6\n8,6\n0.3,6\n6,8\n") + "success: {entering: 0, coverage: 0}\n").code, 0);
}

TEST_F(InputDecisions, AByteOrderMarkIsIgnoredByEveryReader) {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string ok = "success: {entering: 0, coverage: 0}\n";
  // The scenario itself, a placement file, and a trajectory file (before: refused by the last two).
  EXPECT_EQ(runFile("bom.yaml", bom + base + ok).code, 0);
  CliResult r = runFile("bom_place.yaml", withPlacement(bom + "x,y\n6,6\n8,6\n10,6\n6,8\n") + ok);
  EXPECT_EQ(r.code, 0) << r.err;
  writeText(dir / "traj.csv", bom + "t,x,y,theta\n0,25,25,0\n1,25,26,0\n");
  r = runFile("bom_traj.yaml",
              replace(base, "obstacles:\n", "obstacles:\n  - {type: box, center: [25, 25], size: [1, 1], motion: {trajectory: traj.csv}}\n") +
                  ok);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(InputDecisions, ReplayPagesWithWrongTypesOrNegativeCountsAreRefused) {
  ASSERT_EQ(runFile("mini.yaml", base + "success: {entering: 0, coverage: 0}\n").code, 0);
  const std::string page = slurp(dir / "o" / "replay.html");
  ASSERT_NE(page.find("\"n\":12"), std::string::npos);
  const auto tryPage = [&](const std::string& from, const std::string& to) {
    const fs::path d = dir / "edited";
    fs::create_directories(d);
    writeText(d / "replay.html", replace(page, from, to));
    return run("replay " + shellQuote(d.string()) + " --force --out " + shellQuote((dir / "both.html").string()));
  };
  expectOneLine(tryPage("\"n\":12", "\"n\":-12"), (dir / "edited" / "replay.html").string() + ": run data \"n\" has a wrong type or value");
  expectOneLine(tryPage("\"n\":12", "\"n\":\"12\""), (dir / "edited" / "replay.html").string() + ": run data \"n\"");
  expectOneLine(tryPage("\"n\":12", "\"n\":13"), (dir / "edited" / "replay.html").string() + ": run data \"pos\"");
  expectOneLine(tryPage("\"bounds\":[", "\"bounds\":[\"a\","), (dir / "edited" / "replay.html").string() + ": run data \"bounds\"");
  expectOneLine(tryPage("\"decimation\":", "\"decimation\":-"), (dir / "edited" / "replay.html").string() + ": run data \"decimation\"");
  EXPECT_FALSE(fs::exists(dir / "both.html"));
  // The page as written plays.
  EXPECT_EQ(tryPage("\"n\":12", "\"n\":12").code, 0);
}

TEST_F(InputDecisions, NoHealthyAgentIsNoSuccess) {
  // Every agent vanishes at t = 0 and the success rule is met trivially (thresholds 0): before, the
  // run reported success with no agent left and a minimum separation of 0.
  const CliResult r = runFile("gone.yaml", base + "success: {entering: 0, coverage: 0}\nfaults: {fraction: 1, at: 0, kind: vanish}\n");
  EXPECT_EQ(r.code, 1) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(dir / "o" / "summary.json"));
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["uncertainty"]["healthy_agents"], 0);
  // metrics.csv: min_separation is the r_sense cap (the fixture's default 2.5 m) once no agent is healthy.
  std::istringstream csv(slurp(dir / "o" / "metrics.csv"));
  std::string line;
  std::getline(csv, line);
  const auto columns = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    return f;
  };
  const std::vector<std::string> header = columns(line);
  const auto col = std::find(header.begin(), header.end(), "min_separation") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(col), header.size());
  std::string last;
  while (std::getline(csv, line))
    if (!line.empty()) last = line;
  EXPECT_EQ(columns(last)[static_cast<std::size_t>(col)], "2.500000") << last;
}

}  // namespace
