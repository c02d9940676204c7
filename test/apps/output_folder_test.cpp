// Issue 31: a run or bench folder is swarmform's whole. Every overwrite case through the built
// executable: what the user owns is byte-identical afterwards, the refusal is exit 2 and one line, and
// --force replaces exactly the files the folder's manifest (swarmform-files.txt) lists.
#include <gtest/gtest.h>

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

std::size_t lineCount(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

class OutputFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = swarmform::test::tempDir("output_folder");
    writeText(dir / "mini.yaml", swarmform::test::minimalScenario(dir) + "success: {entering: 0, coverage: 0}\n");
    scenario = shellQuote((dir / "mini.yaml").string());
  }
  CliResult run(const std::string& args) { return swarmform::test::runSwarmform(args, dir); }
  // The refusal every case expects: exit 2, one line naming `needle`.
  void expectRefused(const CliResult& r, const std::string& needle) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
  fs::path dir;
  std::string scenario;
};

TEST_F(OutputFolder, RunForceRemovesTheEarlierRunsFilesAndKeepsTheUsers) {
  const fs::path out = dir / "run";
  ASSERT_EQ(run("run " + scenario + " --quiet --out " + shellQuote(out.string())).code, 0);
  ASSERT_TRUE(fs::exists(out / "fig_path.png"));
  ASSERT_TRUE(fs::exists(out / "replay.html"));
  const std::string manifest = slurp(out / "swarmform-files.txt");
  EXPECT_EQ(manifest.rfind("swarmform-files 1 run\n", 0), 0u) << manifest;
  EXPECT_NE(manifest.find("\nreplay.html\n"), std::string::npos) << manifest;
  writeText(out / "notes.txt", "my notes\n");
  // Without --force: refused, nothing touched.
  expectRefused(run("run " + scenario + " --quiet --seed 5 --out " + shellQuote(out.string())),
                "holds an earlier run (swarmform-files.txt); pass --force");
  EXPECT_TRUE(fs::exists(out / "fig_path.png"));
  // With --force and without figures or replay: the earlier figures and page go (they would show
  // seed 3 beside seed 5's CSVs), the user's notes stay.
  ASSERT_EQ(run("run " + scenario + " --quiet --seed 5 --no-figures --no-replay --force --out " +
                shellQuote(out.string()))
                .code,
            0);
  EXPECT_FALSE(fs::exists(out / "fig_path.png"));
  EXPECT_FALSE(fs::exists(out / "fig_metrics.png"));
  EXPECT_FALSE(fs::exists(out / "replay.html"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_EQ(slurp(out / "notes.txt"), "my notes\n");
  EXPECT_EQ(slurp(out / "swarmform-files.txt").find("replay.html"), std::string::npos);
  EXPECT_EQ(slurp(out / "swarmform-files.txt").find("notes.txt"), std::string::npos);
}

TEST_F(OutputFolder, RunNeverOverwritesAFileTheManifestDoesNotList) {
  const fs::path out = dir / "run_no_replay";
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --no-replay --out " + shellQuote(out.string())).code, 0);
  // The user saves a page of their own under the name a run would use.
  writeText(out / "replay.html", "<p>mine</p>\n");
  for (const std::string force : {"", " --force"})
    expectRefused(run("run " + scenario + " --quiet --no-figures" + force + " --out " + shellQuote(out.string())),
                  "'replay.html' was not written by swarmform");
  EXPECT_EQ(slurp(out / "replay.html"), "<p>mine</p>\n");
}

TEST_F(OutputFolder, AnEarlierVersionsRunFolderIsStillReplacedWithForce) {
  // Before manifests: a swarmform summary.json marks the folder; --force replaces the known names only.
  const fs::path out = dir / "legacy";
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --out " + shellQuote(out.string())).code, 0);
  fs::remove(out / "swarmform-files.txt");
  writeText(out / "notes.txt", "kept\n");
  expectRefused(run("run " + scenario + " --quiet --no-figures --out " + shellQuote(out.string())),
                "holds an earlier run (summary.json)");
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --no-replay --force --out " + shellQuote(out.string())).code,
            0);
  EXPECT_FALSE(fs::exists(out / "replay.html"));
  EXPECT_EQ(slurp(out / "notes.txt"), "kept\n");
}

TEST_F(OutputFolder, BenchOutIsGuardedLikeRun) {
  const std::string bench = "bench " + shellQuote(kTinyBench) + " --seeds 1 --quiet --no-plots --out ";
  // A folder the user owns: never, with or without --force.
  const fs::path mine = dir / "mine";
  fs::create_directories(mine);
  writeText(mine / "data.csv", "a,b\n1,2\n");
  for (const std::string force : {"", " --force"})
    expectRefused(run(bench + shellQuote(mine.string()) + force), "is not empty and was not written by swarmform");
  EXPECT_EQ(slurp(mine / "data.csv"), "a,b\n1,2\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
  // An earlier sweep: only with --force (or continued with --resume); a rerun does not discard it silently.
  const fs::path sweep = dir / "sweep";
  ASSERT_EQ(run(bench + shellQuote(sweep.string())).code, 0);
  const std::string runs = slurp(sweep / "runs.csv");
  expectRefused(run(bench + shellQuote(sweep.string())), "holds an earlier sweep (swarmform-files.txt); pass --force");
  EXPECT_EQ(slurp(sweep / "runs.csv"), runs);
  writeText(sweep / "notes.txt", "mine\n");
  EXPECT_EQ(run(bench + shellQuote(sweep.string()) + " --resume").code, 0);
  EXPECT_EQ(run(bench + shellQuote(sweep.string()) + " --force").code, 0);
  EXPECT_EQ(slurp(sweep / "notes.txt"), "mine\n");
  // A run's folder is not a sweep's (and the other way round).
  const fs::path run_dir = dir / "a_run";
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --out " + shellQuote(run_dir.string())).code, 0);
  const std::string summary = slurp(run_dir / "summary.json");
  expectRefused(run(bench + shellQuote(run_dir.string()) + " --force"), "holds swarmform run outputs, not a sweep's");
  EXPECT_EQ(slurp(run_dir / "summary.json"), summary);
  expectRefused(run("run " + scenario + " --quiet --force --out " + shellQuote(sweep.string())),
                "holds swarmform bench outputs, not a run's");
  // A file where the folder should be.
  writeText(dir / "plain", "x\n");
  expectRefused(run(bench + shellQuote((dir / "plain").string())), "is a file, not a folder");
  EXPECT_EQ(slurp(dir / "plain"), "x\n");
}

TEST_F(OutputFolder, ReplayOutNeverReplacesAFileItDidNotWrite) {
  const fs::path out = dir / "r";
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --out " + shellQuote(out.string())).code, 0);
  const std::string page = slurp(out / "replay.html");
  // The README.md case: any file of the user's, with or without --force.
  writeText(dir / "README.md", "# my project\n");
  for (const std::string force : {"", " --force"})
    expectRefused(run("replay " + shellQuote(out.string()) + " --out " + shellQuote((dir / "README.md").string()) + force),
                  "was not written by `swarmform replay`");
  EXPECT_EQ(slurp(dir / "README.md"), "# my project\n");
  // The run's own page belongs to its folder.
  for (const std::string force : {"", " --force"})
    expectRefused(run("replay " + shellQuote(out.string()) + " --out " + shellQuote((out / "replay.html").string()) + force),
                  "is a file of the swarmform run folder");
  EXPECT_EQ(slurp(out / "replay.html"), page);
  // A page of `swarmform replay`: replaced only with --force.
  const std::string combined = shellQuote((dir / "both.html").string());
  ASSERT_EQ(run("replay " + shellQuote(out.string()) + " --out " + combined).code, 0);
  const std::string first = slurp(dir / "both.html");
  expectRefused(run("replay " + shellQuote(out.string()) + " --title again --out " + combined),
                "holds an earlier replay page; pass --force");
  EXPECT_EQ(slurp(dir / "both.html"), first);
  EXPECT_EQ(run("replay " + shellQuote(out.string()) + " --title again --force --out " + combined).code, 0);
  EXPECT_NE(slurp(dir / "both.html").find("again"), std::string::npos);
}

TEST_F(OutputFolder, VideoNameIsCheckedBeforeTheRun) {
  const fs::path out = dir / "v";
  // The case: a name ffmpeg cannot write is refused before the simulation writes anything.
  expectRefused(run("run " + scenario + " --quiet --out " + shellQuote(out.string()) + " --video " +
                    shellQuote((out / "run.avi").string())),
                "--video '" + (out / "run.avi").string() + "': not a video file name");
  EXPECT_FALSE(fs::exists(out));
  // An existing file that no swarmform folder lists as its own is never replaced.
  writeText(dir / "holiday.mp4", "not really a video\n");
  for (const std::string force : {"", " --force"})
    expectRefused(run("run " + scenario + " --quiet --out " + shellQuote(out.string()) + force + " --video " +
                      shellQuote((dir / "holiday.mp4").string())),
                  "the file exists and was not written by swarmform");
  EXPECT_EQ(slurp(dir / "holiday.mp4"), "not really a video\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
