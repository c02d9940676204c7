#include "sim/metric_table.h"

#include <limits>

#include "collision/world.h"
#include "sim/simulation.h"

namespace swarmform::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double orNaN(const std::optional<double>& t) { return t ? *t : kNaN; }
double count(std::size_t n) { return static_cast<double>(n); }

double planTime(RunFigureInputs& in) { return in.result().plan.time_s; }
double pathLength(RunFigureInputs& in) { return in.planned() ? in.path().length : kNaN; }
// +inf without obstacles (runs.csv writes "inf").
double pathClearance(RunFigureInputs& in) { return in.planned() ? in.path().clearance : kNaN; }
double waypoints(RunFigureInputs& in) { return in.planned() ? count(in.path().waypoints) : kNaN; }
double smoothness(RunFigureInputs& in) { return in.planned() ? in.path().smoothness : kNaN; }
double tEnter95(RunFigureInputs& in) { return orNaN(in.result().summary.t_enter95_s); }
double tCover95(RunFigureInputs& in) { return orNaN(in.result().summary.t_cover95_s); }
double finalCoverage(RunFigureInputs& in) { return in.result().summary.final_coverage; }
double finalEntering(RunFigureInputs& in) { return in.result().summary.final_entering; }
double finalUniformity(RunFigureInputs& in) { return in.result().summary.final_uniformity; }
double finalPolarisation(RunFigureInputs& in) { return in.result().summary.final_polarisation; }
double collisions(RunFigureInputs& in) { return count(in.result().summary.collisions); }
double agentCollisions(RunFigureInputs& in) { return count(in.result().summary.agent_collisions); }
double obstacleCollisions(RunFigureInputs& in) { return count(in.result().summary.obstacle_collisions); }
double maxSimultaneous(RunFigureInputs& in) { return count(in.result().summary.max_simultaneous_contacts); }
double initialOverlaps(RunFigureInputs& in) { return count(in.result().summary.initial_overlaps); }
double minSeparation(RunFigureInputs& in) { return in.result().summary.min_separation_m; }
double minObstacleClearance(RunFigureInputs& in) { return in.result().summary.min_obstacle_clearance_m; }
double trackingError(RunFigureInputs& in) { return in.result().summary.path_tracking_error_m; }
double trackingMax(RunFigureInputs& in) { return in.result().summary.path_tracking_max_m; }
double wallTime(RunFigureInputs& in) { return in.result().summary.wall_time_s; }
double simTime(RunFigureInputs& in) { return in.result().summary.sim_time_s; }

// First recorded time the swarm's centroid is within r_sense of the goal (NaN: never, or no path).
double transit(RunFigureInputs& in) {
  const RunResult& rr = in.result();
  const Scenario& s = in.scenario();
  if (!in.planned() || rr.n == 0) return kNaN;
  for (std::size_t k = 0; k < rr.record_t.size(); ++k) {
    Vec2 c{};
    for (std::size_t i = 0; i < rr.n; ++i) c += rr.record_pos[k * rr.n + i];
    c = c / static_cast<double>(rr.n);
    if (distance(c, s.goal) <= s.agents.r_sense) return rr.record_t[k];
  }
  return kNaN;
}

}  // namespace

const std::array<StepMetricInfo, kStepMetricCount>& stepMetrics() {
  static const std::array<StepMetricInfo, kStepMetricCount> table = {{
      {"coverage", "coverage", "", Better::kHigher, Panel::kRates, &StateMetrics::coverage},
      {"entering", "entering", "", Better::kHigher, Panel::kRates, &StateMetrics::entering},
      {"uniformity", "uniformity", "m\xc2\xb2", Better::kLower, Panel::kOwnScale, &StateMetrics::uniformity},
      {"polarisation", "polarisation", "", Better::kHigher, Panel::kNone, &StateMetrics::polarisation},
      {"min_separation", "min separation", "m", Better::kHigher, Panel::kNone, &StateMetrics::min_separation},
  }};
  return table;
}

const std::array<RunFigureInfo, kRunFigureCount>& runFigures() {
  using B = Better;
  using K = FigureKind;
  static const std::array<RunFigureInfo, kRunFigureCount> table = {{
      // column, label, unit, better, kind, wall clock, box plot, summary.json key, OMPL property, compute
      {"plan_time_s", "plan time (s)", "s", B::kLower, K::kReal, true, true, nullptr, "time", planTime},
      {"path_length_m", "path length (m)", "m", B::kLower, K::kReal, false, true, nullptr, "solution_length",
       pathLength},
      {"path_clearance_m", "clearance (m)", "m", B::kHigher, K::kReal, false, false, nullptr, "solution_clearance",
       pathClearance},
      {"waypoints", "waypoints", "", B::kLower, K::kInteger, false, false, nullptr, "solution_waypoints", waypoints},
      {"smoothness_rad", "turning (rad)", "rad", B::kLower, K::kReal, false, false, nullptr, "solution_smoothness",
       smoothness},
      {"t_enter95_s", "t enter95 (s)", "s", B::kLower, K::kTime, false, true, "/t_enter95_s", "t_enter95", tEnter95},
      {"t_cover95_s", "t cover95 (s)", "s", B::kLower, K::kTime, false, false, "/t_cover95_s", "t_cover95", tCover95},
      {"final_coverage", "coverage", "", B::kHigher, K::kReal, false, false, "/final/coverage", "final_coverage",
       finalCoverage},
      {"final_entering", "entering", "", B::kHigher, K::kReal, false, false, "/final/entering", "final_entering",
       finalEntering},
      {"final_uniformity", "uniformity", "m\xc2\xb2", B::kLower, K::kReal, false, false, "/final/uniformity",
       "final_uniformity", finalUniformity},
      {"collisions", "collisions", "", B::kLower, K::kInteger, false, false, "/collisions", "collisions", collisions},
      {"min_separation_m", "min sep (m)", "m", B::kHigher, K::kReal, false, false, "/min_separation_m",
       "min_separation", minSeparation},
      {"transit_s", "transit (s)", "s", B::kLower, K::kTime, false, false, nullptr, "transit_time", transit},
      {"sim_wall_s", "wall (s)", "s", B::kLower, K::kReal, true, false, "/wall_time_s", "sim_wall_time", wallTime},
      {nullptr, "polarisation", "", B::kHigher, K::kReal, false, false, "/final/polarisation", nullptr,
       finalPolarisation},
      {nullptr, "agent collisions", "", B::kLower, K::kInteger, false, false, "/agent_collisions", nullptr,
       agentCollisions},
      {nullptr, "obstacle collisions", "", B::kLower, K::kInteger, false, false, "/obstacle_collisions", nullptr,
       obstacleCollisions},
      {nullptr, "max simultaneous contacts", "", B::kLower, K::kInteger, false, false, "/max_simultaneous_contacts",
       nullptr, maxSimultaneous},
      {nullptr, "initial overlaps", "", B::kLower, K::kInteger, false, false, "/initial_overlaps", nullptr,
       initialOverlaps},
      {nullptr, "min obstacle clearance (m)", "m", B::kHigher, K::kReal, false, false, "/min_obstacle_clearance_m",
       nullptr, minObstacleClearance},
      {nullptr, "path tracking error (m)", "m", B::kLower, K::kReal, false, false, "/path_tracking_error_m", nullptr,
       trackingError},
      {nullptr, "path tracking max (m)", "m", B::kLower, K::kReal, false, false, "/path_tracking_max_m", nullptr,
       trackingMax},
      {nullptr, "sim time (s)", "s", B::kLower, K::kReal, true, false, "/sim_time_s", nullptr, simTime},
  }};
  return table;
}

RunFigureInputs::RunFigureInputs(const Scenario& scenario, const RunResult& result,
                                 const collision::ObstacleWorld* world)
    : scenario_(&scenario), result_(&result), world_(world) {}

bool RunFigureInputs::planned() const { return planners::solved(result_->plan.status) && !result_->plan.path.empty(); }

const PathMetrics& RunFigureInputs::path() {
  if (!path_) {
    if (world_ != nullptr) {
      path_ = computePathMetrics(result_->plan.path, world_);
    } else {
      collision::ObstacleWorld world;
      for (const collision::Obstacle& o : scenario_->obstacles) world.add(o);
      path_ = computePathMetrics(result_->plan.path, &world);
    }
  }
  return *path_;
}

}  // namespace swarmform::sim
