// summary.json from a hand-made run: every count and time is the summary's own field (collisions is
// the total of agent and obstacle contacts, not one kind), with the documented rounding.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/outputs.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::report {
namespace {

TEST(SummaryJson, CountsAndTimesComeFromTheSummary) {
  sim::Scenario s;
  s.name = "hand";
  sim::RunResult r;
  r.n = 7;
  r.summary.collisions = 5;
  r.summary.agent_collisions = 3;
  r.summary.obstacle_collisions = 2;
  r.summary.max_simultaneous_contacts = 2;
  r.summary.t_enter95_s = 11.450000000000001;  // k dt: printed to the microsecond
  r.summary.success = true;
  r.summary.informed = 2;
  const nlohmann::json j = nlohmann::json::parse(summaryJson(s, r));
  EXPECT_EQ(j.at("collisions").get<int>(), 5);
  EXPECT_EQ(j.at("agent_collisions").get<int>(), 3);
  EXPECT_EQ(j.at("obstacle_collisions").get<int>(), 2);
  EXPECT_EQ(j.at("max_simultaneous_contacts").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("t_enter95_s").get<double>(), 11.45);
  EXPECT_TRUE(j.at("t_cover95_s").is_null());
  EXPECT_TRUE(j.at("success").get<bool>());
  EXPECT_EQ(j.at("agents").get<int>(), 7);
  EXPECT_EQ(j.at("informed_agents").get<int>(), 2);
  EXPECT_EQ(j.at("scenario").get<std::string>(), "hand");
}

}  // namespace
}  // namespace swarmform::report
