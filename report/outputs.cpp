#include "report/outputs.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "formation/shape_layers.h"
#include "report/figures.h"

namespace swarmform::report {

using sim::MetricsRow;
using sim::RunResult;
using sim::RunSummary;
using sim::Scenario;
using core::Vec2;

namespace {

// printf("%.*f") in the C locale (std::to_chars is specified to give exactly its characters), without
// stdio's per-call overhead: the CSV writers format millions of numbers.
void appendFixed(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char small[64];
  std::string large;  // |v| >= 1e40 or so (never in practice: the map is bounded)
  char* first = small;
  auto res = std::to_chars(small, small + sizeof small, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) {
    large.resize(400 + static_cast<std::size_t>(std::max(decimals, 0)));
    first = large.data();
    res = std::to_chars(first, first + large.size(), v, std::chars_format::fixed, decimals);
  }
  const auto len = static_cast<std::size_t>(res.ptr - first);
  if (len > 0 && first[0] == '-') {  // "-0.000000" -> "0.000000"
    bool zero = true;
    for (std::size_t i = 1; i < len; ++i) zero = zero && (first[i] == '0' || first[i] == '.');
    if (zero) {
      out.append(first + 1, len - 1);
      return;
    }
  }
  out.append(first, len);
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "' (disk full?)");
}

nlohmann::json number(double v) {
  if (!std::isfinite(v)) return nullptr;  // JSON has no inf/nan (e.g. clearance without obstacles)
  return v;
}

}  // namespace

std::string fixed6(double v) {
  std::string s;
  appendFixed(s, v, 6);
  return s;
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
  j["final"] = {{"coverage", sum.final_coverage},
                {"entering", sum.final_entering},
                {"uniformity", sum.final_uniformity},
                {"polarisation", sum.final_polarisation}};
  // Times are k dt: rounded to the microsecond so 11.45 does not print as 11.450000000000001.
  auto time = [](const std::optional<double>& t) { return t ? json(std::round(*t * 1e6) / 1e6) : json(nullptr); };
  j["t_enter95_s"] = time(sum.t_enter95_s);
  j["t_cover95_s"] = time(sum.t_cover95_s);
  j["collisions"] = sum.collisions;
  j["agent_collisions"] = sum.agent_collisions;
  j["obstacle_collisions"] = sum.obstacle_collisions;
  j["max_simultaneous_contacts"] = sum.max_simultaneous_contacts;
  j["initial_overlaps"] = sum.initial_overlaps;
  j["min_separation_m"] = number(sum.min_separation_m);
  j["min_obstacle_clearance_m"] = number(sum.min_obstacle_clearance_m);
  j["path_tracking_error_m"] = sum.path_tracking_error_m;
  j["path_tracking_max_m"] = sum.path_tracking_max_m;
  j["success"] = sum.success;
  j["cancelled"] = sum.cancelled;
  j["placement_resamples"] = sum.placement_resamples;
  j["wall_time_s"] = sum.wall_time_s;
  j["sim_time_s"] = sum.sim_time_s;
  return j.dump(2) + "\n";
}

void writeRunOutputs(const std::string& dir, const Scenario& s, const RunResult& r, const OutputOptions& options) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + dir + "': " + ec.message());

  writeFile(root / "summary.json", summaryJson(s, r));

  std::string csv = "t,coverage,entering,uniformity,polarisation,min_separation\n";
  for (const MetricsRow& m : r.metrics) {
    appendFixed(csv, m.t, 6);
    for (double v : {m.coverage, m.entering, m.uniformity, m.polarisation, m.min_separation}) {
      csv += ',';
      appendFixed(csv, v, 6);
    }
    csv += '\n';
  }
  writeFile(root / "metrics.csv", csv);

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

  if (!options.figures) return;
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
  for (const MetricsRow& m : r.metrics) {
    fig.t.push_back(m.t);
    fig.coverage.push_back(m.coverage);
    fig.entering.push_back(m.entering);
    fig.uniformity.push_back(m.uniformity);
  }
  fig.title = s.name + ": " + std::to_string(r.n) + " agents";
  fig.subtitle = "seed " + std::to_string(r.seed) + " | planner " + r.planner_id + " | controller " + r.controller +
                 " | plan " + std::string(planners::toString(r.plan.status));
  drawRunFigures(fig, dir);
}

}  // namespace swarmform::report
