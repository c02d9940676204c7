// replay.html's data writer (report/replay.h): int16 quantisation, decimation in time, base64, the
// entered flags, determinism, the self-contained page and reading the data back (swarmform replay).
// The browser side is tested by replay_browser_test.py (headless Chromium).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "formation/shape_layers.h"
#include "report/replay.h"
#include "sim/scenario.h"
#include "sim/sim_fixtures.h"
#include "sim/simulation.h"
#include "report/replay_decode.h"

namespace swarmform::report {
namespace {

using core::Vec2;
using test::unbase64;

TEST(ReplayData, QuantisationStepIsTheMapSideOver65000) {
  const ReplayQuant q = replayQuant(core::Bounds{0, 0, 50, 50});
  EXPECT_DOUBLE_EQ(q.cx, 25.0);
  EXPECT_DOUBLE_EQ(q.cy, 25.0);
  EXPECT_DOUBLE_EQ(q.step, 50.0 / 65000.0);  // 0.77 mm
  // 39.5 m: (39.5 - 25) / (50 / 65000) = 14.5 * 1300 = 18850 steps.
  EXPECT_EQ(quantise(39.5, q.cx, q.step), 18850);
  EXPECT_EQ(quantise(25.0, q.cx, q.step), 0);
  // 0 m: -25 * 1300 = -32500 (the map's edge, inside int16).
  EXPECT_EQ(quantise(0.0, q.cx, q.step), -32500);
  // Far outside the map: clamped to +-32767; NaN: 0.
  EXPECT_EQ(quantise(1e9, q.cx, q.step), 32767);
  EXPECT_EQ(quantise(-1e9, q.cx, q.step), -32767);
  EXPECT_EQ(quantise(std::nan(""), q.cx, q.step), 0);
  // A wide map uses its larger side: 200 x 50 -> step 200 / 65000.
  EXPECT_DOUBLE_EQ(replayQuant(core::Bounds{0, 0, 200, 50}).step, 200.0 / 65000.0);
}

TEST(ReplayData, DecimatesInTimeKeepingTheLastFrame) {
  // 201 frames x 30 agents = 6,030 samples <= 4e6: every frame.
  const auto all = replayFrames(201, 30, 4'000'000);
  ASSERT_EQ(all.size(), 201u);
  EXPECT_EQ(all.back(), 200u);
  // 801 frames x 10,000 agents = 8.01e6 samples: d = ceil(8.01e6 / 4e6) = 3 -> 0, 3, ..., 798 (267
  // frames) and the last one, 800.
  const auto big = replayFrames(801, 10000, 4'000'000);
  ASSERT_EQ(big.size(), 268u);
  EXPECT_EQ(big[1], 3u);
  EXPECT_EQ(big[266], 798u);
  EXPECT_EQ(big[267], 800u);
  // 10 frames x 1 agent, budget 3: d = ceil(10 / 3) = 4 -> 0, 4, 8, 9.
  EXPECT_EQ(replayFrames(10, 1, 3), (std::vector<std::size_t>{0, 4, 8, 9}));
  // 9 frames, budget 3: d = ceil(9 / 3) = 3 -> 0, 3, 6 and the last, 8.
  EXPECT_EQ(replayFrames(9, 1, 3), (std::vector<std::size_t>{0, 3, 6, 8}));
  // 9 frames, budget 5: d = ceil(9 / 5) = 2 -> 0, 2, 4, 6, 8 (8 is the last: not repeated).
  EXPECT_EQ(replayFrames(9, 1, 5), (std::vector<std::size_t>{0, 2, 4, 6, 8}));
  EXPECT_TRUE(replayFrames(0, 5, 10).empty());
}

TEST(ReplayData, Base64IsRfc4648) {
  auto b64 = [](const std::string& s) { return base64(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
  const std::uint8_t high[] = {0xff, 0xfe, 0x00};
  EXPECT_EQ(base64(high, 3), "//4A");
}

class ReplayRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("replay");
    scenario = sim::loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {});
    result = sim::runScenario(scenario);
  }
  std::filesystem::path dir;
  sim::Scenario scenario;
  sim::RunResult result;
};

TEST_F(ReplayRunTest, PositionsDecodeToTheRecordedOnesWithinHalfAStep) {
  const nlohmann::json j = nlohmann::json::parse(replayData(scenario, result));
  EXPECT_EQ(j["format"], "swarmform-replay-1");
  const std::size_t n = result.n, frames = result.record_t.size();
  ASSERT_EQ(j["n"].get<std::size_t>(), n);
  ASSERT_EQ(j["t"].size(), frames);  // 1 s at record_every 10, dt 0.01: 11 frames, none dropped
  ASSERT_EQ(frames, 11u);
  EXPECT_EQ(j["decimation"], 1);
  const std::vector<std::uint8_t> pos = unbase64(j["pos"].get<std::string>());
  ASSERT_EQ(pos.size(), frames * n * 4);
  const double step = j["quant"]["step"].get<double>(), cx = j["quant"]["cx"], cy = j["quant"]["cy"];
  EXPECT_DOUBLE_EQ(step, 30.0 / 65000.0);
  for (std::size_t k = 0; k < frames; ++k) {
    EXPECT_NEAR(j["t"][k].get<double>(), result.record_t[k], 1e-9);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = 4 * (k * n + i);
      const auto qx = static_cast<std::int16_t>(pos[at] | (pos[at + 1] << 8));
      const auto qy = static_cast<std::int16_t>(pos[at + 2] | (pos[at + 3] << 8));
      const Vec2 p = result.record_pos[k * n + i];
      EXPECT_LE(std::abs(cx + qx * step - p.x), step / 2 + 1e-12) << "frame " << k << " agent " << i;
      EXPECT_LE(std::abs(cy + qy * step - p.y), step / 2 + 1e-12) << "frame " << k << " agent " << i;
    }
  }
}

TEST_F(ReplayRunTest, EnteredFlagsCountWhatTheEnteringMetricCounts) {
  // Longer, so the swarm reaches the shape: the last frame's entered agents are entering * n (the
  // metric of the last state uses the final formation pose, as the flags do).
  scenario.duration = 12.0;
  result = sim::runScenario(scenario);
  const nlohmann::json j = nlohmann::json::parse(replayData(scenario, result));
  const std::vector<std::uint8_t> entered = unbase64(j["entered"].get<std::string>());
  const std::size_t n = result.n, stride = (n + 7) / 8, frames = j["t"].size();
  ASSERT_EQ(entered.size(), frames * stride);
  // The layer waits at the goal (placement goal), so the final pose is every state's pose: each frame's
  // flags count what that state's entering rate counts, also while the swarm is still arriving.
  ASSERT_EQ(result.summary.placement_mode, "goal");
  ASSERT_EQ(result.metrics.size(), frames);
  std::size_t partial = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    std::size_t count = 0;
    for (std::size_t b = k * stride; b < (k + 1) * stride; ++b) count += std::popcount(entered[b]);
    const double expected = result.metrics[k].entering * static_cast<double>(n);
    EXPECT_EQ(static_cast<double>(count), std::round(expected)) << "frame " << k;
    if (count > 0 && count < n) ++partial;
  }
  EXPECT_GT(partial, 3u) << "the test needs frames with some agents in the shape and some not";
  // Informed bits: ceil(12 * 0.2) = 3 informed agents.
  const std::vector<std::uint8_t> informed = unbase64(j["informed"].get<std::string>());
  std::size_t in = 0;
  for (std::uint8_t b : informed) in += std::popcount(b);
  EXPECT_EQ(in, 3u);
  // The metric series follow the recorded rows.
  ASSERT_FALSE(j["metrics"]["series"].empty());
  EXPECT_EQ(j["metrics"]["t"].size(), result.metrics.size());
  EXPECT_EQ(j["metrics"]["series"][0]["values"].size(), result.metrics.size());
}

TEST_F(ReplayRunTest, EnteredBitsAreLeastSignificantFirstPerAgent) {
  // The page's entered flags are one bit per agent, agent i in byte i / 8 at bit i % 8 (the least
  // significant first), as the viewer reads them. The last frame rewritten by hand: agents 0 and 9
  // on a black cell of the final pose, the other ten at the map's corners far outside the layer.
  // 12 agents: 2 bytes per frame, agent 0 -> byte 0 bit 0 (0x01), agent 9 -> byte 1 bit 1 (0x02).
  const formation::ShapeLayers layers(scenario.shape.raster, scenario.shape.K, scenario.n, scenario.agents.r_avoid);
  Vec2 black;
  bool found = false;
  for (int row = 0; row < layers.height() && !found; ++row)
    for (int col = 0; col < layers.width() && !found; ++col)
      if (layers.isBlack(col, row)) black = layers.cellCenter(result.final_pose, col, row), found = true;
  ASSERT_TRUE(found);
  const std::size_t n = result.n, last = result.record_t.size() - 1;
  ASSERT_EQ(n, 12u);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = i == 0 || i == 9 ? black : Vec2{i % 2 ? 0.5 : 29.5, i % 4 < 2 ? 0.5 : 29.5};
    result.record_pos[last * n + i] = p;
    const formation::CellIndex c = layers.cellOf(result.final_pose, p);
    ASSERT_EQ(c.inside && layers.delta(c.col, c.row) <= 1.0 / layers.levels(), i == 0 || i == 9) << "agent " << i;
  }
  const nlohmann::json j = nlohmann::json::parse(replayData(scenario, result));
  const std::vector<std::uint8_t> entered = unbase64(j["entered"].get<std::string>());
  ASSERT_EQ(entered.size(), (last + 1) * 2);
  EXPECT_EQ(entered[2 * last], 0x01);
  EXPECT_EQ(entered[2 * last + 1], 0x02);
}

TEST_F(ReplayRunTest, SameRunSamePageSelfContained) {
  const std::string a = replayPage({replayData(scenario, result)}, "mini");
  const sim::RunResult again = sim::runScenario(scenario);
  EXPECT_EQ(a, replayPage({replayData(scenario, again)}, "mini"));
  writeReplay(dir.string(), scenario, result);
  std::ifstream in(dir / "replay.html", std::ios::binary);
  const std::string page((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(page, replayPage({replayData(scenario, result)}, "mini replay"));
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_NE(page.find(replayViewerJs()), std::string::npos);
  EXPECT_NE(page.find(replayViewerCss()), std::string::npos);
  EXPECT_EQ(page.find("@SCRIPT@"), std::string::npos);
  EXPECT_EQ(page.find("@TITLE@"), std::string::npos);
  EXPECT_EQ(extractReplayData(page, "replay.html"), replayData(scenario, result));
}

TEST_F(ReplayRunTest, ScenarioNameCannotCloseTheScriptElement) {
  scenario.name = "a</script><b>";
  const std::string page = replayPage({replayData(scenario, result)}, scenario.name);
  EXPECT_EQ(page.find("a</script>"), std::string::npos);
  EXPECT_NE(page.find("a\\u003c/script>\\u003cb>"), std::string::npos);  // the data
  EXPECT_NE(page.find("a&lt;/script&gt;"), std::string::npos);  // the title, escaped
  const nlohmann::json j = nlohmann::json::parse(extractReplayData(page, "p.html"));
  EXPECT_EQ(j["name"], "a</script><b>");
}

TEST_F(ReplayRunTest, FailedAgentsAreListedWithTheirTimeAndKindOnlyWhenThereAreAny) {
  // No fault in the run: no "failed" key, so pages of runs without faults are what they were.
  EXPECT_FALSE(nlohmann::json::parse(replayData(scenario, result)).contains("failed"));
  // Two faults, in the order they happened; the viewer colours agent 2 from t = 1.25 and stops
  // drawing agent 0 from t = 3.5 (it vanished).
  result.faults = {{2, 1.25, sim::FaultKind::kStop}, {0, 3.5, sim::FaultKind::kVanish}};
  const nlohmann::json j = nlohmann::json::parse(replayData(scenario, result));
  ASSERT_TRUE(j.contains("failed"));
  ASSERT_EQ(j["failed"].size(), 2u);
  EXPECT_EQ(j["failed"][0]["agent"], 2);
  EXPECT_DOUBLE_EQ(j["failed"][0]["t"].get<double>(), 1.25);
  EXPECT_EQ(j["failed"][0]["kind"], "stop");
  EXPECT_EQ(j["failed"][1]["agent"], 0);
  EXPECT_EQ(j["failed"][1]["kind"], "vanish");
}

// Issue 27: the published controller on the paper map moves its formation pose while the swarm
// arrives (the negotiated estimates settle), so judging "entered" at the final pose colours nearly
// every agent entered at t = 8 s while metrics.csv says 0.87. Each frame's flags use that frame's
// pose: at every frame they count entering x N.
TEST(ReplayData, EnteredIsJudgedAtEachFramesPose) {
  const sim::Scenario s = sim::loadScenario(std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios/paper.yaml",
                                            {"controller.name=shape_assembly", "duration=10"});
  const sim::RunResult r = sim::runScenario(s);
  const nlohmann::json j = nlohmann::json::parse(replayData(s, r));
  const std::vector<std::uint8_t> entered = test::unbase64(j["entered"].get<std::string>());
  const std::size_t n = r.n, stride = (n + 7) / 8, frames = j["t"].size();
  ASSERT_EQ(r.metrics.size(), frames);
  ASSERT_EQ(r.record_pose.size(), frames);
  std::size_t partial = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    std::size_t count = 0;
    for (std::size_t b = k * stride; b < (k + 1) * stride; ++b) count += std::popcount(entered[b]);
    EXPECT_EQ(static_cast<double>(count), std::round(r.metrics[k].entering * static_cast<double>(n)))
        << "frame " << k << " t " << r.record_t[k];
    if (count > 0 && count < n) ++partial;
  }
  EXPECT_GT(partial, 3u);
}

TEST(ReplayExtract, RejectsWhatIsNotAReplayPageWithTheFileNamed) {
  const std::string open = "<script type=\"application/json\" class=\"swarmform-run\">";
  const std::string good = R"({"format":"swarmform-replay-1","n":1,"t":[0],"pos":"AAAAAA==","bounds":[0,0,1,1]})";
  EXPECT_EQ(extractReplayData(open + good + "</script>", "ok.html"), good);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"<html>nothing</html>", "x.html: no run data found"},
      {open + good, "x.html: run data not closed by </script>"},
      {open + "{not json</script>", "x.html: run data is not a JSON object"},
      {open + "[1,2]</script>", "x.html: run data is not a JSON object"},
      {open + R"({"format":"other"})" + "</script>", "x.html: run data has no \"format\""},
      {open + R"({"format":"swarmform-replay-1","n":1})" + "</script>", "x.html: run data lacks \"t\""},
      {open + good + "</script>" + open + good + "</script>", "x.html: holds several runs"},
  };
  for (const auto& [text, message] : bad) {
    try {
      (void)extractReplayData(text, "x.html");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

// 10,000 agents x 801 recorded frames (8.01e6 samples): decimated by 3 to 268 frames, the page says so
// through "decimation" and "recorded_frames". With SWARMFORM_REPLAY_BIG_PAGE=FILE the page is kept
// there (the browser test logs its load time).
TEST(ReplayData, TenThousandAgentsAreDecimatedInTime) {
  const std::filesystem::path dir = test::tempDir("replay_big");
  sim::Scenario s = sim::loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {});
  s.n = 10000;
  s.bounds = core::Bounds{0, 0, 300, 300};
  sim::RunResult r;
  r.n = s.n;
  r.seed = 1;
  const std::size_t frames = 801;
  r.record_t.resize(frames);
  r.record_pos.resize(frames * r.n);
  for (std::size_t k = 0; k < frames; ++k) {
    r.record_t[k] = 0.1 * static_cast<double>(k);
    for (std::size_t i = 0; i < r.n; ++i)  // a 100 x 100 grid drifting to the right
      r.record_pos[k * r.n + i] = {100.0 + 1.0 * static_cast<double>(i % 100) + 0.1 * static_cast<double>(k),
                                   100.0 + 1.0 * static_cast<double>(i / 100)};
  }
  r.informed.assign(r.n, 0);
  r.final_pose.center = {150, 150};
  const std::string data = replayData(s, r);
  const nlohmann::json j = nlohmann::json::parse(data);
  EXPECT_EQ(j["decimation"], 3);
  EXPECT_EQ(j["recorded_frames"], 801);
  ASSERT_EQ(j["t"].size(), 268u);
  EXPECT_NEAR(j["t"].back().get<double>(), 80.0, 1e-9);
  // 268 frames x 10,000 agents x 4 bytes = 10,720,000 bytes -> 4 * ceil(10,720,000 / 3) base64 characters.
  EXPECT_EQ(j["pos"].get<std::string>().size(), 14'293'336u);
  if (const char* keep = std::getenv("SWARMFORM_REPLAY_BIG_PAGE")) {
    std::ofstream out(keep, std::ios::binary);
    out << replayPage({data}, "10,000 agents (synthetic)");
  }
}

}  // namespace
}  // namespace swarmform::report
