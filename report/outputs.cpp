#include "report/outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "core/csv.h"
#include "core/input_file.h"
#include "formation/shape_layers.h"
#include "report/dynamic_obstacles.h"
#include "report/figures.h"
#include "report/replay.h"
#include "sim/metric_registry.h"
#include "sim/metric_table.h"

namespace swarmform::report {

using core::appendFixed;
using core::Vec2;
using sim::MetricsRow;
using sim::RunResult;
using sim::RunSummary;
using sim::Scenario;

namespace {

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "' (disk full?)");
}

// A run figure as summary.json has always written it: counts as integers, times k dt rounded to the
// microsecond (so 11.45 does not print as 11.450000000000001), null for a missing or infinite value
// (JSON has no inf/nan, e.g. the obstacle clearance without obstacles).
nlohmann::json summaryValue(const sim::RunFigureInfo& info, double v) {
  if (!std::isfinite(v)) return nullptr;
  switch (info.kind) {
    case sim::FigureKind::kInteger:
      return static_cast<std::uint64_t>(v);
    case sim::FigureKind::kTime:
      return std::round(v * 1e6) / 1e6;
    case sim::FigureKind::kReal:
      break;
  }
  return v;
}

// A dynamic run's figures (docs/dynamic.md): every adopted plan (the last one as `path`), and the
// obstacles that move, appear or are unknown where they were at the end of the recording.
void addDynamicFigureData(const Scenario& s, const RunResult& r, FigureData& fig) {
  const std::vector<const sim::PlanRecord*> adopted = adoptedPlans(r);
  if (!adopted.empty()) {
    fig.path = adopted.back()->result.path;
    for (std::size_t k = 0; k + 1 < adopted.size(); ++k) fig.earlier_paths.push_back(adopted[k]->result.path);
    if (adopted.size() >= 2) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "plan at %.2f s, %s", adopted.back()->t_s, adopted.back()->trigger.c_str());
      fig.path_label = buf;
    }
  }
  const std::vector<ObstacleTimeline> timelines = obstacleTimelines(s, r, r.record_t);
  if (timelines.empty()) return;
  std::vector<std::uint8_t> special(s.obstacles.size(), 0);
  for (const ObstacleTimeline& tl : timelines) special[tl.obstacle] = 1;
  fig.obstacles.clear();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (!special[i]) fig.obstacles.push_back(s.obstacles[i]);
  for (const ObstacleTimeline& tl : timelines) {
    const std::optional<std::size_t> last = lastPresent(tl.poses);
    if (!last) continue;  // never there while the run was recorded
    FigureData::DynamicObstacle o;
    o.shape = posedObstacle(s.obstacles[tl.obstacle], tl.anchor, tl.poses[*last]);
    o.moves = tl.moves;
    o.present_at_end = *last + 1 == tl.poses.size();
    o.known = tl.known;
    if (tl.moves)
      for (const collision::Pose& p : tl.poses)
        if (p.present) o.track.push_back(posedAnchor(tl.anchor, p));
    if (tl.discovered_s) {
      o.discovered_s = tl.discovered_s;
      o.discovered_at = agentPositionAt(r, tl.discovered_by, *tl.discovered_s);
    }
    fig.dynamic_obstacles.push_back(std::move(o));
  }
}

}  // namespace

std::string fixed6(double v) {
  std::string s;
  appendFixed(s, v, 6);
  return s;
}

FigureData runFigureData(const Scenario& s, const RunResult& r) {
  const auto& steps = sim::stepMetrics();
  FigureData fig;
  fig.bounds = s.bounds;
  fig.obstacles = s.obstacles;
  fig.path = r.plan.path;
  fig.start = s.start;
  fig.goal = s.goal;
  fig.body_radius = s.agents.body_radius;
  fig.final_positions = r.final_positions;
  fig.trajectories.assign(r.n, {});
  for (std::size_t i = 0; i < r.n; ++i) {
    fig.trajectories[i].reserve(r.record_t.size());
    for (std::size_t k = 0; k < r.record_t.size(); ++k) fig.trajectories[i].push_back(r.record_pos[k * r.n + i]);
  }
  const formation::ShapeLayers layers(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
  const double h = layers.cellSide() / 2.0;
  for (int row = 0; row < layers.height(); ++row) {
    for (int col = 0; col < layers.width(); ++col) {
      if (!layers.isBlack(col, row)) continue;
      const Vec2 c = layers.cellCenter(r.final_pose, col, row);
      const Vec2 ax = core::rotate({h, 0.0}, r.final_pose.heading);
      const Vec2 ay = core::rotate({0.0, h}, r.final_pose.heading);
      fig.shape_cells.push_back({c - ax - ay, c + ax - ay, c + ax + ay, c - ax + ay});
    }
  }
  for (const MetricsRow& row : r.metrics) {
    fig.t.push_back(row.t);
    for (std::size_t k = 0; k < sim::kStepMetricCount; ++k) fig.series[k].push_back(row.*steps[k].value);
  }
  fig.title = s.name + ": " + std::to_string(r.n) + " agents";
  fig.crossings_given = true;
  fig.crossing95[sim::kStepEntering] = r.summary.t_enter95_s;
  fig.crossing95[sim::kStepCoverage] = r.summary.t_cover95_s;
  fig.subtitle = "seed " + std::to_string(r.seed) + " | planner " + r.planner_id + " | controller " + r.controller +
                 " | plan " + std::string(planners::toString(r.plan.status));
  if (r.dynamic) addDynamicFigureData(s, r, fig);
  return fig;
}

std::string summaryJson(const Scenario& s, const RunResult& r) {
  using nlohmann::json;
  const RunSummary& sum = r.summary;
  json j;
  j["version"] = SWARMFORM_VERSION;
  j["seed"] = r.seed;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  j["planner"] = r.planner_id;
  j["planner_type"] = r.planner_type;
  j["controller"] = r.controller;
  json gains = json::object();
  for (const auto& [k, v] : s.gains) gains[k] = v;
  j["controller_gains"] = gains;
  j["agents"] = r.n;
  j["informed_agents"] = sum.informed;
  j["shape_placement"] = sum.placement_mode;
  j["cell_size_m"] = sum.cell_side_m;
  j["dt_s"] = s.dt;
  j["duration_s"] = s.duration;
  j["steps"] = sum.steps;
  j["plan"] = {{"status", std::string(planners::toString(r.plan.status))},
               {"length", r.plan.length},
               {"time_s", r.plan.time_s},
               {"expansions", r.plan.expansions},
               {"waypoints", r.plan.path.size()},
               {"message", r.plan.message}};
  j["success"] = sum.success;
  j["cancelled"] = sum.cancelled;
  j["placement_resamples"] = sum.placement_resamples;
  // The run figures with a summary key (sim/metric_table.h).
  sim::RunFigureInputs inputs(s, r);
  for (const sim::RunFigureInfo& info : sim::runFigures())
    if (info.summary_key) j[json::json_pointer(info.summary_key)] = summaryValue(info, info.compute(inputs));
  // The registered metrics' final values (sim/metric_registry.h): /final/<name>, null when not a number.
  const auto& plugin_metrics = sim::MetricRegistry::instance().all();
  for (std::size_t k = 0; k < plugin_metrics.size(); ++k) {
    const double v = k < sum.final_plugin.size() ? sum.final_plugin[k] : std::nan("");
    j["final"][plugin_metrics[k].name] = std::isfinite(v) ? json(v) : json(nullptr);
  }
  if (r.uncertain) {
    // Only with an uncertainty model on (docs/uncertainty.md): the figures above are over the healthy agents.
    json faults = json::array();
    for (const sim::FaultEvent& f : r.faults)
      faults.push_back({{"agent", f.agent}, {"t_s", f.at_s}, {"kind", std::string(sim::toString(f.kind))}});
    j["uncertainty"] = {{"healthy_agents", r.healthy_agents},
                        {"failed_agents", faults},
                        {"max_estimate_spread_m", r.max_estimate_spread_m},
                        {"informed_lost_at_s", r.informed_lost_at_s ? json(*r.informed_lost_at_s) : json(nullptr)}};
  }
  if (r.dynamic) {
    // Only for dynamic runs (docs/dynamic.md): moving, timed or unknown obstacles, or replanning.
    json plans = json::array();
    for (const sim::PlanRecord& p : r.plans)
      plans.push_back({{"t_s", p.t_s},
                       {"trigger", p.trigger},
                       {"status", std::string(planners::toString(p.result.status))},
                       {"adopted", p.adopted},
                       {"start", {p.start.x, p.start.y}},
                       {"length", p.result.length},
                       {"time_s", p.result.time_s}});
    json found = json::array();
    for (const sim::Discovery& d : r.discoveries)
      found.push_back({{"obstacle", d.obstacle < s.obstacles.size() ? s.obstacles[d.obstacle].name : std::string()},
                       {"t_s", d.t_s},
                       {"agent", d.agent}});
    j["dynamic"] = {{"replans", sum.replans},
                    {"planning_time_s", sum.planning_time_s},
                    {"flown_path_m", sum.flown_path_m},
                    {"moving_obstacle_collisions", sum.moving_obstacle_collisions},
                    {"static_obstacle_collisions", sum.obstacle_collisions - sum.moving_obstacle_collisions},
                    {"appeared_over_agents", sum.appeared_over_agents},
                    {"plans", plans},
                    {"discovered", found}};
  }
  return j.dump(2) + "\n";
}

void writeRunOutputs(const std::string& dir, const Scenario& s, const RunResult& r, const OutputOptions& options) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + dir + "': " + ec.message());

  writeFile(root / "summary.json", summaryJson(s, r));

  const auto& steps = sim::stepMetrics();
  std::string csv = "t";
  for (const sim::StepMetricInfo& m : steps) csv += std::string(",") + m.column;
  const auto& plugin_metrics = sim::MetricRegistry::instance().all();  // after the built-in columns
  for (const sim::MetricType& m : plugin_metrics) csv += "," + m.name;
  csv += '\n';
  for (const MetricsRow& row : r.metrics) {
    appendFixed(csv, row.t, 6);
    for (const sim::StepMetricInfo& m : steps) {
      csv += ',';
      appendFixed(csv, row.*m.value, 6);
    }
    for (std::size_t k = 0; k < plugin_metrics.size(); ++k) {
      csv += ',';
      if (k < row.plugin.size() && std::isfinite(row.plugin[k])) appendFixed(csv, row.plugin[k], 6);
    }
    csv += '\n';
  }
  writeFile(root / "metrics.csv", csv);
  if (r.uncertain) {
    csv = "t,healthy,estimate_spread_m\n";
    for (const sim::RunResult::UncertaintyRow& row : r.uncertainty) {
      appendFixed(csv, row.t, 6);
      csv += ',' + std::to_string(row.healthy) + ',';
      appendFixed(csv, row.estimate_spread_m, 6);
      csv += '\n';
    }
    writeFile(root / "uncertainty.csv", csv);
  }

  csv = "t,agent,x,y,vx,vy\n";
  csv.reserve(csv.size() + r.record_pos.size() * 48);
  for (std::size_t k = 0; k < r.record_t.size(); ++k) {
    for (std::size_t i = 0; i < r.n; ++i) {
      const Vec2 p = r.record_pos[k * r.n + i], v = r.record_vel[k * r.n + i];
      appendFixed(csv, r.record_t[k], 6);
      csv += ',';
      csv += std::to_string(i);
      for (double x : {p.x, p.y, v.x, v.y}) {
        csv += ',';
        appendFixed(csv, x, 6);
      }
      csv += '\n';
    }
  }
  writeFile(root / "trajectories.csv", csv);

  csv = "index,x,y\n";
  for (std::size_t k = 0; k < r.plan.path.size(); ++k) {
    csv += std::to_string(k);
    csv += ',';
    appendFixed(csv, r.plan.path[k].x, 6);
    csv += ',';
    appendFixed(csv, r.plan.path[k].y, 6);
    csv += '\n';
  }
  writeFile(root / "path.csv", csv);
  if (r.dynamic) {
    // Every plan of the run, one row per waypoint (a failed plan: one row without a waypoint).
    // Deterministic: no wall time here (it is in summary.json).
    csv = "plan,t_s,trigger,status,adopted,index,x,y\n";
    for (std::size_t p = 0; p < r.plans.size(); ++p) {
      const sim::PlanRecord& rec = r.plans[p];
      std::string head = std::to_string(p) + ',';
      appendFixed(head, rec.t_s, 6);
      head += ',' + rec.trigger + ',' + std::string(planners::toString(rec.result.status)) + ',' +
              (rec.adopted ? "1" : "0") + ',';
      if (rec.result.path.empty()) csv += head + ",,\n";
      for (std::size_t k = 0; k < rec.result.path.size(); ++k) {
        csv += head + std::to_string(k) + ',';
        appendFixed(csv, rec.result.path[k].x, 6);
        csv += ',';
        appendFixed(csv, rec.result.path[k].y, 6);
        csv += '\n';
      }
    }
    writeFile(root / "plans.csv", csv);
  }

  if (options.replay) writeReplay(dir, s, r);
  if (!options.figures) return;
  drawRunFigures(runFigureData(s, r), dir, options.figure_formats, options.threads);
}

}  // namespace swarmform::report
