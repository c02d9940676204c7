#include "report/replay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.h"
#include "formation/shape_layers.h"
#include "report/dynamic_obstacles.h"
#include "report/plot.h"
#include "sim/metric_table.h"

namespace swarmform::report {

using core::Vec2;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "swarmform-replay-1";
// The run data sits between these two markers of the page (its JSON never contains '<').
constexpr const char* kDataOpen = "<script type=\"application/json\" class=\"swarmform-run\">";
constexpr const char* kDataClose = "</script>";

// Rounded to 1e-4 (0.1 mm, 0.1 ms): shorter text, and the bytes never depend on the last bits.
double r4(double v) {
  if (!std::isfinite(v)) return 0.0;
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

json point(Vec2 p) { return json::array({r4(p.x), r4(p.y)}); }

void putInt16(std::vector<std::uint8_t>& out, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  out.push_back(static_cast<std::uint8_t>(u & 0xffu));
  out.push_back(static_cast<std::uint8_t>(u >> 8));
}

void appendGeometry(const collision::Obstacle& o, json& circles, json& polys) {
  for (const auto& c : o.circles) circles.push_back(json::array({r4(c.center.x), r4(c.center.y), r4(c.radius)}));
  for (const auto& piece : o.convex_pieces) {
    json poly = json::array();
    for (Vec2 p : piece.vertices) poly.push_back(point(p));
    polys.push_back(poly);
  }
}

std::string bitsBase64(const std::vector<bool>& flags) {
  std::vector<std::uint8_t> bits((flags.size() + 7) / 8, 0);
  for (std::size_t k = 0; k < flags.size(); ++k)
    if (flags[k]) bits[k / 8] |= static_cast<std::uint8_t>(1u << (k % 8));
  return base64(bits.data(), bits.size());
}

// Only for dynamic runs (docs/replay.md), so a static run's page keeps its bytes: "plans", the adopted
// plans with their times and triggers, and "obstacles", each moving, timed or unknown obstacle with
// its geometry as written, its anchor, per kept frame its pose (moving ones: the anchor quantised like
// the agents, theta on int16 steps of "theta_step") and whether it is there (timed ones), and the time
// an unknown one was discovered.
void addDynamicReplayData(const sim::Scenario& s, const sim::RunResult& r, const std::vector<ObstacleTimeline>& timelines,
                          const ReplayQuant& quant, json& j) {
  json plans = json::array();
  for (const sim::PlanRecord* p : adoptedPlans(r)) {
    json path = json::array();
    for (Vec2 v : p->result.path) path.push_back(point(v));
    plans.push_back({{"t", r4(p->t_s)}, {"trigger", p->trigger}, {"path", path}});
  }
  j["plans"] = plans;
  json obstacles = json::array();
  for (const ObstacleTimeline& tl : timelines) {
    const collision::Obstacle& o = s.obstacles[tl.obstacle];
    json circles = json::array(), polys = json::array();
    appendGeometry(o, circles, polys);
    json e = {{"name", o.name}, {"circles", circles}, {"polygons", polys}, {"anchor", point(tl.anchor)},
              {"known", tl.known}};
    if (tl.moves) {
      std::vector<std::uint8_t> pose;
      pose.reserve(tl.poses.size() * 6);
      for (const collision::Pose& p : tl.poses) {
        const Vec2 a = posedAnchor(tl.anchor, p);
        putInt16(pose, quantise(a.x, quant.cx, quant.step));
        putInt16(pose, quantise(a.y, quant.cy, quant.step));
        putInt16(pose, quantise(std::remainder(p.theta, 2.0 * M_PI), 0.0, kReplayThetaStep));
      }
      e["pose"] = base64(pose.data(), pose.size());
    }
    if (tl.timed) {
      std::vector<bool> present;
      for (const collision::Pose& p : tl.poses) present.push_back(p.present);
      e["present"] = bitsBase64(present);
    }
    if (tl.discovered_s) e["discovered"] = r4(*tl.discovered_s);
    obstacles.push_back(e);
  }
  j["obstacles"] = obstacles;
  j["theta_step"] = kReplayThetaStep;
}

std::string replace(std::string text, const std::string& marker, const std::string& with) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) throw std::logic_error("replay viewer template lacks " + marker);
  return text.replace(at, marker.size(), with);
}

}  // namespace

ReplayQuant replayQuant(const core::Bounds& b) {
  ReplayQuant q;
  q.cx = 0.5 * (b.min_x + b.max_x);
  q.cy = 0.5 * (b.min_y + b.max_y);
  const double side = std::max({b.width(), b.height(), 1e-3});
  q.step = side / 65000.0;  // the map spans +-32,500 steps; agents a little outside still fit
  return q;
}

std::int16_t quantise(double v, double centre, double step) {
  if (!std::isfinite(v)) return 0;
  const double q = std::round((v - centre) / step);
  return static_cast<std::int16_t>(std::clamp(q, -32767.0, 32767.0));
}

std::vector<std::size_t> replayFrames(std::size_t frames, std::size_t n, std::size_t max_samples) {
  std::vector<std::size_t> kept;
  if (frames == 0) return kept;
  const std::size_t per_frame = std::max<std::size_t>(n, 1);
  const std::size_t budget = std::max<std::size_t>(max_samples, per_frame);
  const std::size_t total = per_frame * frames;
  const std::size_t d = (total + budget - 1) / budget;  // ceil(n * frames / max_samples) >= 1
  for (std::size_t k = 0; k < frames; k += d) kept.push_back(k);
  if (kept.back() != frames - 1) kept.push_back(frames - 1);
  return kept;
}

std::string base64(const std::uint8_t* data, std::size_t size) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (std::uint32_t{data[i]} << 16) | (std::uint32_t{data[i + 1]} << 8) | data[i + 2];
    for (int s : {18, 12, 6, 0}) out += kAlphabet[(v >> s) & 63u];
  }
  if (i < size) {
    std::uint32_t v = std::uint32_t{data[i]} << 16;
    if (i + 1 < size) v |= std::uint32_t{data[i + 1]} << 8;
    out += kAlphabet[(v >> 18) & 63u];
    out += kAlphabet[(v >> 12) & 63u];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63u] : '=';
    out += '=';
  }
  return out;
}

std::string replayData(const sim::Scenario& s, const sim::RunResult& r, const ReplayOptions& options) {
  json j;
  j["format"] = kFormat;
  j["name"] = s.name;
  j["title"] = s.name + ": " + std::to_string(r.n) + " agents";
  j["subtitle"] = "seed " + std::to_string(r.seed) + " | planner " + r.planner_id + " | controller " + r.controller +
                  " | plan " + std::string(planners::toString(r.plan.status));
  j["seed"] = r.seed;
  j["n"] = r.n;
  // The figures' palette and agent colours (report/plot.h), so the page draws what fig_metrics does.
  json palette = json::array();
  for (std::size_t i = 0; i < 8; ++i) palette.push_back(paletteHex(i));
  j["palette"] = palette;
  j["colors"] = {{"agent", colorHex(roles::kAgent)},
                 {"entered", colorHex(roles::kEntered)},
                 {"informed", colorHex(roles::kInformed)},
                 {"failed", colorHex(roles::kFailed)}};
  j["bounds"] = json::array({r4(s.bounds.min_x), r4(s.bounds.min_y), r4(s.bounds.max_x), r4(s.bounds.max_y)});
  j["body_radius"] = r4(s.agents.body_radius);
  j["start"] = point(s.start);
  j["goal"] = point(s.goal);
  json path = json::array();
  for (Vec2 p : r.plan.path) path.push_back(point(p));
  j["path"] = path;

  // A dynamic run's moving, timed and unknown obstacles go into "obstacles" (below), the others here.
  const std::size_t n = r.n;
  const std::size_t recorded = n == 0 ? 0 : std::min(r.record_t.size(), r.record_pos.size() / n);
  const std::vector<std::size_t> kept = replayFrames(recorded, n, options.max_samples);
  std::vector<double> kept_t;
  for (std::size_t k : kept) kept_t.push_back(r.record_t[k]);
  const std::vector<ObstacleTimeline> timelines = obstacleTimelines(s, r, kept_t);
  std::vector<std::uint8_t> special(s.obstacles.size(), 0);
  for (const ObstacleTimeline& tl : timelines) special[tl.obstacle] = 1;
  json circles = json::array(), polys = json::array();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (special[i]) continue;
    appendGeometry(s.obstacles[i], circles, polys);
  }
  j["circles"] = circles;
  j["polygons"] = polys;
  j["point_size"] = r4(0.012 * std::max(s.bounds.width(), s.bounds.height()));

  // The shape's black cells at the final formation pose, and per frame which agents have entered:
  // their cell has delta <= 1/K at that frame's formation pose (the one the metrics used), so the
  // agents drawn entered are metrics.csv's entering x N at every frame.
  const formation::ShapeLayers layers(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
  const double h = layers.cellSide() / 2.0;
  const Vec2 ax = core::rotate({h, 0.0}, r.final_pose.heading);
  const Vec2 ay = core::rotate({0.0, h}, r.final_pose.heading);
  json cells = json::array();
  for (int row = 0; row < layers.height(); ++row) {
    for (int col = 0; col < layers.width(); ++col) {
      if (!layers.isBlack(col, row)) continue;
      const Vec2 c = layers.cellCenter(r.final_pose, col, row);
      json q = json::array();
      for (Vec2 p : {c - ax - ay, c + ax - ay, c + ax + ay, c - ax + ay}) {
        q.push_back(r4(p.x));
        q.push_back(r4(p.y));
      }
      cells.push_back(q);
    }
  }
  j["cells"] = cells;
  j["pose"] = {r4(r.final_pose.center.x), r4(r.final_pose.center.y), r4(r.final_pose.heading)};
  const double enter_limit = 1.0 / layers.levels() + 1e-6;

  const ReplayQuant quant = replayQuant(s.bounds);
  j["quant"] = {{"cx", quant.cx}, {"cy", quant.cy}, {"step", quant.step}};
  j["recorded_frames"] = recorded;
  j["decimation"] = kept.size() >= 2 ? kept[1] - kept[0] : 1;
  json times = json::array();
  std::vector<std::uint8_t> pos, entered;
  pos.reserve(kept.size() * n * 4);
  const std::size_t bytes_per_frame = (n + 7) / 8;
  entered.assign(kept.size() * bytes_per_frame, 0);
  for (std::size_t f = 0; f < kept.size(); ++f) {
    const std::size_t k = kept[f];
    times.push_back(r4(r.record_t[k]));
    const formation::LayerFrame frame(k < r.record_pose.size() ? r.record_pose[k] : r.final_pose);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = r.record_pos[k * n + i];
      putInt16(pos, quantise(p.x, quant.cx, quant.step));
      putInt16(pos, quantise(p.y, quant.cy, quant.step));
      const formation::CellIndex c = layers.cellOf(frame, p);
      if (c.inside && layers.delta(c.col, c.row) <= enter_limit)
        entered[f * bytes_per_frame + i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));
    }
  }
  j["t"] = times;
  // Each kept frame's formation pose (centre x, y, heading): the shape cells are drawn there, so the
  // cells and the entered colours agree at every frame.
  if (!r.record_pose.empty()) {
    json poses = json::array();
    for (std::size_t k : kept) {
      const formation::Pose& p = k < r.record_pose.size() ? r.record_pose[k] : r.final_pose;
      poses.push_back(r4(p.center.x));
      poses.push_back(r4(p.center.y));
      poses.push_back(r4(p.heading));
    }
    j["frame_pose"] = poses;
  }
  j["pos"] = base64(pos.data(), pos.size());
  j["entered"] = base64(entered.data(), entered.size());
  std::vector<std::uint8_t> informed(bytes_per_frame, 0);
  for (std::size_t i = 0; i < n && i < r.informed.size(); ++i)
    if (r.informed[i]) informed[i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));
  if (r.informed.empty()) std::fill(informed.begin(), informed.end(), 0xff);  // empty: every agent knows
  j["informed"] = base64(informed.data(), informed.size());
  // Failed agents (uncertainty models): when and how each failed; absent when none did, so a run
  // without faults writes the same page as before.
  if (!r.faults.empty()) {
    json failed = json::array();
    for (const sim::FaultEvent& f : r.faults)
      failed.push_back({{"agent", f.agent}, {"t", r4(f.at_s)}, {"kind", sim::toString(f.kind)}});
    j["failed"] = failed;
  }

  if (r.dynamic) addDynamicReplayData(s, r, timelines, quant, j);

  // The step metrics of the metrics figure, per recorded row (kept rows only when decimated).
  json mt = json::array(), series = json::array();
  const auto& steps = sim::stepMetrics();
  const std::size_t d = j["decimation"].get<std::size_t>();
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < r.metrics.size(); k += d) rows.push_back(k);
  if (!r.metrics.empty() && rows.back() != r.metrics.size() - 1) rows.push_back(r.metrics.size() - 1);
  for (std::size_t k : rows) mt.push_back(r4(r.metrics[k].t));
  for (const sim::StepMetricInfo& m : steps) {
    if (m.panel == sim::Panel::kNone) continue;
    json v = json::array();
    for (std::size_t k : rows) v.push_back(r4(r.metrics[k].*m.value));
    series.push_back({{"column", m.column},
                      {"label", m.label},
                      {"unit", m.unit},
                      {"panel", m.panel == sim::Panel::kRates ? "rates" : "own"},
                      {"values", v}});
  }
  j["metrics"] = {{"t", mt}, {"series", series}};
  // '<' only occurs inside JSON strings: written as \u003c it can never close the script element or
  // open a comment in it ("</script>", "<!--"), and the string is the same.
  std::string text;
  for (char c : j.dump()) {
    if (c == '<') text += "\\u003c";
    else text += c;
  }
  return text;
}

std::string replayPage(const std::vector<std::string>& runs_json, const std::string& title) {
  std::string data;
  for (const std::string& run : runs_json) data += std::string(kDataOpen) + run + kDataClose + "\n";
  std::string escaped;
  for (char c : title) {
    if (c == '<') escaped += "&lt;";
    else if (c == '>') escaped += "&gt;";
    else if (c == '&') escaped += "&amp;";
    else escaped += c;
  }
  std::string page = replace(replayViewerHtml(), "@TITLE@", escaped);
  page = replace(page, "@TITLE@", escaped);  // <title> and <h1>
  page = replace(page, "@STYLE@", replayViewerCss());
  page = replace(page, "@DATA@", data);
  page = replace(page, "@SCRIPT@", replayViewerJs());
  return page;
}

void writeReplay(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, const ReplayOptions& options) {
  const std::filesystem::path path = std::filesystem::path(dir) / "replay.html";
  const std::string page = replayPage({replayData(s, r, options)}, s.name + " replay");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << page;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "' (disk full?)");
}

namespace {

// The viewer trusts these (counts size its buffers, bounds its view): a page edited into wrong types
// or negative counts is refused here, not played as a broken page.
void checkReplayData(const json& j, const std::string& file) {
  const auto bad = [&](const std::string& key, const std::string& expected) {
    throw core::InputError(file, 0, "run data \"" + key + "\" has a wrong type or value", expected);
  };
  const auto count = [&](const char* key, bool required) {
    const auto it = j.find(key);
    if (it == j.end()) {
      if (required) bad(key, "a whole number >= 0");
      return std::uint64_t{0};
    }
    if (!it->is_number_unsigned()) bad(key, "a whole number >= 0");
    return it->get<std::uint64_t>();
  };
  const std::uint64_t n = count("n", true);
  if (n > 100'000'000) bad("n", "an agent count up to 1e8");
  count("recorded_frames", false);
  count("decimation", false);
  const json& t = j["t"];
  if (!t.is_array()) bad("t", "a list of times");
  double last = -std::numeric_limits<double>::infinity();
  for (const json& v : t) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < last) bad("t", "a list of increasing times");
    last = v.get<double>();
  }
  const json& bounds = j["bounds"];
  if (!bounds.is_array() || bounds.size() != 4) bad("bounds", "[min_x, min_y, max_x, max_y]");
  for (const json& v : bounds)
    if (!v.is_number() || !std::isfinite(v.get<double>())) bad("bounds", "[min_x, min_y, max_x, max_y]");
  if (!(bounds[0].get<double>() < bounds[2].get<double>() && bounds[1].get<double>() < bounds[3].get<double>()))
    bad("bounds", "[min_x, min_y, max_x, max_y] with min < max");
  // 2 int16 per agent and frame, base64: 4 characters per 3 bytes.
  if (!j["pos"].is_string()) bad("pos", "a base64 string");
  const std::uint64_t bytes = 4 * n * static_cast<std::uint64_t>(t.size());
  if (j["pos"].get_ref<const std::string&>().size() != (bytes + 2) / 3 * 4)
    bad("pos", "the positions of n agents in every frame of t");
}

}  // namespace

std::string extractReplayData(const std::string& text, const std::string& file) {
  const std::size_t open = text.find(kDataOpen);
  if (open == std::string::npos)
    throw core::InputError(file, 0, "no run data found", "a replay.html written by `swarmform run`");
  const std::size_t begin = open + std::char_traits<char>::length(kDataOpen);
  const std::size_t end = text.find(kDataClose, begin);
  if (end == std::string::npos) throw core::InputError(file, 0, "run data not closed by </script>");
  if (text.find(kDataOpen, end) != std::string::npos)
    throw core::InputError(file, 0, "holds several runs", "a replay.html of one run");
  std::string data = text.substr(begin, end - begin);
  json j = json::parse(data, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw core::InputError(file, 0, "run data is not a JSON object");
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormat)
    throw core::InputError(file, 0, "run data has no \"format\": \"" + std::string(kFormat) + "\"",
                           "a replay.html written by this version");
  for (const char* key : {"n", "t", "pos", "bounds"})
    if (!j.contains(key)) throw core::InputError(file, 0, std::string("run data lacks \"") + key + "\"");
  checkReplayData(j, file);
  return data;
}

}  // namespace swarmform::report
