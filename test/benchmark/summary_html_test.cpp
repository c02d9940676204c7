// summary.html: summary.md's headings, pipe tables, `code` and **bold** as HTML, text escaped, and the
// plots linked in order (benchmark/summary_html.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "benchmark/summary_html.h"
#include "sim/sim_fixtures.h"

namespace swarmform::benchmark {
namespace {

TEST(SummaryHtml, ConvertsTheMarkdownOfSummaryMd) {
  const std::string md =
      "# Benchmark `b` (swarmform 1)\n\n"
      "2 of 2 runs: a < b & c.\nsecond line.\n\n"
      "## Success rate\n\n"
      "| planner | s1 |\n|---|---|\n| astar | **100%** |\n| rrt | 50% |\n\n"
      "tail\n";
  EXPECT_EQ(markdownToHtml(md),
            "<h1>Benchmark <code>b</code> (swarmform 1)</h1>\n"
            "<p>2 of 2 runs: a &lt; b &amp; c. second line.</p>\n"
            "<h2>Success rate</h2>\n"
            "<table>\n<tr><th>planner</th><th>s1</th></tr>\n"
            "<tr><td>astar</td><td><b>100%</b></td></tr>\n"
            "<tr><td>rrt</td><td>50%</td></tr>\n</table>\n"
            "<p>tail</p>\n");
  // An unmatched marker stays literal.
  EXPECT_EQ(markdownToHtml("a ** b ` c\n"), "<p>a ** b ` c</p>\n");
}

TEST(SummaryHtml, PageLinksThePlotsAndIsWrittenFromTheFolder) {
  const std::filesystem::path dir = test::tempDir("summary_html");
  std::filesystem::create_directories(dir / "plots");
  test::writeText(dir / "summary.md", "# T\n");
  test::writeText(dir / "plots" / "b_success_rate.png", "x");
  test::writeText(dir / "plots" / "a_plan_time.png", "x");
  test::writeText(dir / "plots" / "notes.txt", "x");
  writeSummaryHtml(dir.string());
  std::ifstream in(dir / "summary.html", std::ios::binary);
  const std::string page((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(page, summaryHtml("# T\n", {"plots/a_plan_time.png", "plots/b_success_rate.png"}));
  const std::size_t a = page.find("<img src=\"plots/a_plan_time.png\""), b = page.find("<img src=\"plots/b_success_rate.png\"");
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  EXPECT_LT(a, b);
  EXPECT_EQ(page.find("notes.txt"), std::string::npos);
  EXPECT_EQ(page.find("<h1>T</h1>"), page.find("<h1>"));
}

// bench --keep-runs: a table of the kept runs' replays, seeds in numeric order (2 before 10).
TEST(SummaryHtml, KeptRunsAreLinkedByScenarioPlannerAndSeed) {
  const std::filesystem::path dir = test::tempDir("summary_html_runs");
  test::writeText(dir / "summary.md", "# T\n");
  for (const char* run : {"runs/door/astar/seed_10", "runs/door/astar/seed_2", "runs/door/a_replan/seed_1"}) {
    std::filesystem::create_directories(dir / run);
    test::writeText(dir / run / "replay.html", "x");
  }
  std::filesystem::create_directories(dir / "runs/door/astar/seed_3");  // no page: not listed
  writeSummaryHtml(dir.string());
  std::ifstream in(dir / "summary.html", std::ios::binary);
  const std::string page((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(page, summaryHtml("# T\n", {},
                              {"runs/door/a_replan/seed_1/replay.html", "runs/door/astar/seed_2/replay.html",
                               "runs/door/astar/seed_10/replay.html"}));
  EXPECT_NE(page.find("<tr><td>door</td><td>astar</td><td>10</td><td><a href=\"runs/door/astar/seed_10/replay.html\">"),
            std::string::npos)
      << page;
  EXPECT_EQ(page.find("seed_3"), std::string::npos);
}

}  // namespace
}  // namespace swarmform::benchmark
