#include "report/video.h"
#include "report/plot.h"

#include <cairo.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "formation/shape_layers.h"
#include "report/dynamic_obstacles.h"
#include "report/output_folder.h"
#include "report/replay.h"
#include "sim/metric_table.h"

namespace swarmform::report {

using core::Vec2;

namespace {

constexpr double kTrailSeconds = 2.0;
constexpr int kTrailBuckets = 6;
constexpr std::size_t kMaxTrails = 400;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct View {
  double s = 1.0, ox = 0.0, oy = 0.0;
  double x(double wx) const { return ox + wx * s; }
  double y(double wy) const { return oy - wy * s; }
};

}  // namespace

void checkVideoTarget(const std::string& file, bool force) {
  const std::string who = "--video '" + file + "'";
  if (!endsWith(file, ".gif") && !endsWith(file, ".mp4"))
    throw core::InputError(who, 0, "not a video file name", "a name ending in .mp4 or .gif");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw core::InputError(who, 0, "is a folder", "a file name");
  if (std::filesystem::exists(file, ec)) {
    if (!listedInManifest(file))
      throw core::InputError(
          who, 0, "the file exists and was not written by swarmform; refusing to overwrite it (choose another --video)");
    if (!force)
      throw core::InputError(who, 0, "holds an earlier video; pass --force to replace it or choose another --video");
  }
  if (findOnPath("ffmpeg").empty())
    throw core::InputError(who, 0, "ffmpeg was not found on PATH", "Debian's ffmpeg package installed");
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string all(path);
  std::size_t begin = 0;
  while (begin <= all.size()) {
    std::size_t end = all.find(':', begin);
    if (end == std::string::npos) end = all.size();
    const std::string dir = all.substr(begin, end - begin);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return "";
}

namespace {

void setRgb(cairo_t* cr, Color c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

// The strip under the map: a legend row, then entering and coverage (fig_metrics' colours: the rate
// series take the palette in order) from t = 0 up to t_now on [0, 1], the whole run's time on x.
void drawStrip(cairo_t* cr, int w, int top, int height, const sim::RunResult& r, double t_now, bool failed) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, top, w, height);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, 0, top + 0.5);
  cairo_line_to(cr, w, top + 0.5);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  struct Key {
    const char* label;
    Color color;
    int kind;  // 0 disc, 1 ring, 2 cross, 3 line
  };
  std::vector<Key> keys{{"agent", roles::kAgent, 0},    {"entered", roles::kEntered, 0},
                        {"informed", roles::kInformed, 1}, {"path", Color{0.188, 0.439, 1.0, 1}, 3}};
  if (failed) keys.push_back({"failed", colors::kBlack, 2});
  double x = 10.0;
  const double y = top + 16.0;
  for (const Key& k : keys) {
    cairo_new_path(cr);  // no stray segment from the previous label's current point
    setRgb(cr, k.color);
    if (k.kind == 0) {
      cairo_arc(cr, x + 5, y - 4, 5, 0, 2 * M_PI);
      cairo_fill(cr);
    } else if (k.kind == 1) {
      cairo_set_line_width(cr, 2.0);
      cairo_arc(cr, x + 5, y - 4, 5, 0, 2 * M_PI);
      cairo_stroke(cr);
    } else if (k.kind == 2) {
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, x, y - 9), cairo_line_to(cr, x + 10, y + 1);
      cairo_move_to(cr, x, y + 1), cairo_line_to(cr, x + 10, y - 9);
      cairo_stroke(cr);
    } else {
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, x - 2, y - 4), cairo_line_to(cr, x + 14, y - 4);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    cairo_move_to(cr, x + 18, y);
    cairo_show_text(cr, k.label);
    cairo_text_extents_t e;
    cairo_text_extents(cr, k.label, &e);
    x += 18 + e.x_advance + 18;
  }
  // The metric plot.
  const double L = 130, R = 10, T = top + 30, H = height - 44;
  const double pw = w - L - R;
  const double t_end = r.metrics.empty() ? 1.0 : std::max(r.metrics.back().t, 1e-9);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, L, T, pw, H);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, L - 14, T + 8), cairo_show_text(cr, "1");
  cairo_move_to(cr, L - 14, T + H), cairo_show_text(cr, "0");
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.0f s", t_end);
  cairo_move_to(cr, L + pw - 24, T + H + 12), cairo_show_text(cr, buf);
  cairo_move_to(cr, L, T + H + 12), cairo_show_text(cr, "0 s");
  std::size_t series = 0;
  double legend_y = T + 10;
  for (const sim::StepMetricInfo& m : sim::stepMetrics()) {
    if (m.panel != sim::Panel::kRates) continue;
    setRgb(cr, paletteColor(series++));
    cairo_set_line_width(cr, 2.0);
    bool started = false;
    double last = 0.0;
    for (const sim::MetricsRow& row : r.metrics) {
      if (row.t > t_now + 1e-9) break;
      last = row.*m.value;
      const double px = L + row.t / t_end * pw, py = T + H - std::clamp(last, 0.0, 1.0) * H;
      if (!started) cairo_move_to(cr, px, py), started = true;
      else cairo_line_to(cr, px, py);
    }
    cairo_stroke(cr);
    std::snprintf(buf, sizeof buf, "%s %.2f", m.label, last);
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, 4, legend_y);
    cairo_show_text(cr, buf);
    legend_y += 16;
  }
  // the 0.95 line of the success rule
  cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.7);
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, L, T + H - 0.95 * H), cairo_line_to(cr, L + pw, T + H - 0.95 * H);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

}  // namespace

void writeVideo(const std::string& file, const sim::Scenario& s, const sim::RunResult& r, int width) {
  const bool gif = endsWith(file, ".gif");
  if (!gif && !endsWith(file, ".mp4"))
    throw std::runtime_error("--video '" + file + "': expected a file name ending in .mp4 or .gif");
  const std::string ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty())
    throw std::runtime_error("--video '" + file + "': ffmpeg not found on PATH (install Debian's ffmpeg package)");

  const core::Bounds& b = s.bounds;
  const double bw = std::max(b.width(), 1e-3), bh = std::max(b.height(), 1e-3);
  const int w = std::max(64, width / 2 * 2);
  const int map_h = std::max(64, static_cast<int>(std::lround(w * bh / bw)) / 2 * 2);  // even sides for yuv420p
  // Under the map: a legend row and a strip of the rate metrics up to the frame's time.
  const int strip_h = 120;
  const int h = map_h + strip_h;
  View v;
  v.s = std::min((w - 20) / bw, (map_h - 20) / bh);
  v.ox = w / 2.0 - (b.min_x + bw / 2) * v.s;
  v.oy = map_h / 2.0 + (b.min_y + bh / 2) * v.s;

  const std::size_t n = r.n;
  const std::size_t recorded = n == 0 ? 0 : std::min(r.record_t.size(), r.record_pos.size() / n);
  const std::vector<std::size_t> kept = replayFrames(recorded, n, ReplayOptions{}.max_samples);
  if (kept.empty()) throw std::runtime_error("--video '" + file + "': the run recorded no state");
  const double frame_dt = kept.size() >= 2 ? r.record_t[kept[1]] - r.record_t[kept[0]] : 1.0;
  const int fps = std::clamp(static_cast<int>(std::lround(1.0 / std::max(frame_dt, 1e-6))), 1, 60);

  const formation::ShapeLayers layers(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
  const double enter_limit = 1.0 / layers.levels() + 1e-6;
  const double half = layers.cellSide() / 2.0;

  std::string cmd = shellQuote(ffmpeg) + " -y -loglevel error -f rawvideo -pix_fmt bgra -s " + std::to_string(w) + "x" +
                    std::to_string(h) + " -r " + std::to_string(fps) + " -i - ";
  cmd += gif ? "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse' "
             : "-c:v libx264 -preset veryfast -pix_fmt yuv420p -movflags +faststart ";
  cmd += shellQuote(file);
  FILE* pipe = ::popen(cmd.c_str(), "w");
  if (!pipe) throw std::runtime_error("--video '" + file + "': cannot start ffmpeg");

  // Dynamic runs: the moving, timed and unknown obstacles at each kept frame, and the adopted plans.
  std::vector<double> kept_t;
  for (std::size_t k : kept) kept_t.push_back(r.record_t[k]);
  const std::vector<ObstacleTimeline> timelines = obstacleTimelines(s, r, kept_t);
  std::vector<const collision::Obstacle*> drawn_static;
  {
    std::vector<std::uint8_t> special(s.obstacles.size(), 0);
    for (const ObstacleTimeline& tl : timelines) special[tl.obstacle] = 1;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (!special[i]) drawn_static.push_back(&s.obstacles[i]);
  }
  std::vector<const sim::PlanRecord*> plans;
  if (r.dynamic) plans = adoptedPlans(r);
  std::vector<double> plan_times;
  for (const sim::PlanRecord* p : plans) plan_times.push_back(p->t_s);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  const std::size_t trail_every = std::max<std::size_t>(1, (n + kMaxTrails - 1) / kMaxTrails);
  bool write_ok = true;
  for (std::size_t f = 0; f < kept.size() && write_ok; ++f) {
    const std::size_t k = kept[f];
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_width(cr, 1.0);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_rectangle(cr, v.x(b.min_x), v.y(b.max_y), bw * v.s, bh * v.s);
    cairo_stroke(cr);
    // shape cells at the frame's formation pose (the one the metrics and the entered colours use)
    const formation::Pose& frame_pose = k < r.record_pose.size() ? r.record_pose[k] : r.final_pose;
    const Vec2 ax = core::rotate({half, 0.0}, frame_pose.heading), ay = core::rotate({0.0, half}, frame_pose.heading);
    cairo_set_source_rgb(cr, 0.847, 0.847, 0.847);
    for (int row = 0; row < layers.height(); ++row)
      for (int col = 0; col < layers.width(); ++col) {
        if (!layers.isBlack(col, row)) continue;
        const Vec2 c = layers.cellCenter(frame_pose, col, row);
        const Vec2 q[4] = {c - ax - ay, c + ax - ay, c + ax + ay, c - ax + ay};
        cairo_move_to(cr, v.x(q[0].x), v.y(q[0].y));
        for (int j = 1; j < 4; ++j) cairo_line_to(cr, v.x(q[j].x), v.y(q[j].y));
        cairo_close_path(cr);
      }
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);  // obstacles
    const double point_half = std::max(2.0, 0.012 * std::max(bw, bh) * v.s) / 2;
    std::vector<collision::Obstacle> posed;  // dynamic runs: the special obstacles present at this frame
    std::vector<int> styles;                 // 0 as the others, 1 moving (orange), 2 unknown, not yet discovered
    for (const ObstacleTimeline& tl : timelines) {
      if (!tl.poses[f].present) continue;
      posed.push_back(posedObstacle(s.obstacles[tl.obstacle], tl.anchor, tl.poses[f]));
      const bool hidden = !tl.known && !(tl.discovered_s && r.record_t[k] >= *tl.discovered_s);
      styles.push_back(hidden ? 2 : tl.moves ? 1 : 0);
    }
    std::vector<const collision::Obstacle*> frame_obstacles = drawn_static;
    for (const collision::Obstacle& o : posed) frame_obstacles.push_back(&o);
    for (std::size_t oi = 0; oi < frame_obstacles.size(); ++oi) {
      const collision::Obstacle& o = *frame_obstacles[oi];
      const int style = oi < drawn_static.size() ? 0 : styles[oi - drawn_static.size()];
      if (style == 1) cairo_set_source_rgb(cr, 0.910, 0.514, 0.059);
      else if (style == 2) cairo_set_source_rgba(cr, 0.47, 0.47, 0.47, 0.3);
      else cairo_set_source_rgb(cr, 0, 0, 0);
      for (const auto& piece : o.convex_pieces) {
        for (std::size_t j = 0; j < piece.vertices.size(); ++j) {
          const Vec2 p = piece.vertices[j];
          if (j == 0) cairo_move_to(cr, v.x(p.x), v.y(p.y));
          else cairo_line_to(cr, v.x(p.x), v.y(p.y));
        }
        cairo_close_path(cr);
        cairo_fill(cr);
      }
      for (const auto& c : o.circles) {
        if (c.radius > 0) {
          cairo_new_sub_path(cr);
          cairo_arc(cr, v.x(c.center.x), v.y(c.center.y), c.radius * v.s, 0, 2 * M_PI);
        } else {
          cairo_rectangle(cr, v.x(c.center.x) - point_half, v.y(c.center.y) - point_half, 2 * point_half, 2 * point_half);
        }
        cairo_fill(cr);
      }
    }
    if (!plans.empty()) {  // dynamic runs: the plan followed at this frame bold, the earlier ones faded
      const std::optional<std::size_t> current = planAt(plan_times, r.record_t[k]);
      for (std::size_t pi = 0; current && pi <= *current; ++pi) {
        if (pi == *current) cairo_set_source_rgb(cr, 0.188, 0.439, 1.0);
        else cairo_set_source_rgba(cr, 0.188, 0.439, 1.0, 0.3);
        cairo_set_line_width(cr, pi == *current ? 2.5 : 1.2);
        const std::vector<Vec2>& path = plans[pi]->result.path;
        for (std::size_t j = 0; j < path.size(); ++j) {
          if (j == 0) cairo_move_to(cr, v.x(path[j].x), v.y(path[j].y));
          else cairo_line_to(cr, v.x(path[j].x), v.y(path[j].y));
        }
        cairo_stroke(cr);
      }
    } else if (!r.plan.path.empty()) {  // planned path
      cairo_set_source_rgb(cr, 0.188, 0.439, 1.0);
      cairo_set_line_width(cr, 2.0);
      for (std::size_t j = 0; j < r.plan.path.size(); ++j) {
        const Vec2 p = r.plan.path[j];
        if (j == 0) cairo_move_to(cr, v.x(p.x), v.y(p.y));
        else cairo_line_to(cr, v.x(p.x), v.y(p.y));
      }
      cairo_stroke(cr);
    }
    // fading trails over the last kTrailSeconds
    std::size_t first = f;
    while (first > 0 && r.record_t[kept[first - 1]] >= r.record_t[k] - kTrailSeconds) --first;
    cairo_set_line_width(cr, 1.0);
    for (int bucket = 0; bucket < kTrailBuckets && f > first; ++bucket) {
      const std::size_t f0 = first + (f - first) * bucket / kTrailBuckets;
      const std::size_t f1 = first + (f - first) * (bucket + 1) / kTrailBuckets;
      if (f1 <= f0) continue;
      cairo_set_source_rgba(cr, 0.122, 0.373, 0.749, 0.08 + 0.5 * (bucket + 1) / kTrailBuckets);
      for (std::size_t i = 0; i < n; i += trail_every) {
        for (std::size_t g = f0; g <= f1; ++g) {
          const Vec2 p = r.record_pos[kept[g] * n + i];
          if (g == f0) cairo_move_to(cr, v.x(p.x), v.y(p.y));
          else cairo_line_to(cr, v.x(p.x), v.y(p.y));
        }
      }
      cairo_stroke(cr);
    }
    // agents to scale in the shared colours: entered at this frame's formation pose (the metrics'
    // rule, as in replay.html), before that sky blue; informed ones ringed orange; failed ones crossed
    const double rad = std::max(2.0, s.agents.body_radius * v.s);
    const formation::LayerFrame pose(frame_pose);
    const double t_now = r.record_t[k];
    for (int entered = 0; entered < 2; ++entered) {
      setRgb(cr, entered ? roles::kEntered : roles::kAgent);
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = r.record_pos[k * n + i];
        const formation::CellIndex c = layers.cellOf(pose, p);
        const bool in = c.inside && layers.delta(c.col, c.row) <= enter_limit;
        if (in != (entered == 1)) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, v.x(p.x), v.y(p.y), rad, 0, 2 * M_PI);
      }
      cairo_fill(cr);
    }
    setRgb(cr, roles::kInformed);
    cairo_set_line_width(cr, std::max(1.5, rad / 2.5));
    const double ring = rad + std::max(1.5, rad / 3);
    for (std::size_t i = 0; i < n && i < r.informed.size(); ++i) {
      if (!r.informed[i]) continue;
      const Vec2 p = r.record_pos[k * n + i];
      cairo_new_sub_path(cr);
      cairo_arc(cr, v.x(p.x), v.y(p.y), ring, 0, 2 * M_PI);
    }
    cairo_stroke(cr);
    bool any_failed = false;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    for (const sim::FaultEvent& fe : r.faults) {
      if (fe.agent >= n || t_now < fe.at_s) continue;
      any_failed = true;
      const Vec2 p = r.record_pos[k * n + fe.agent];
      const double c = std::max(4.0, rad * 1.3);
      cairo_move_to(cr, v.x(p.x) - c, v.y(p.y) - c);
      cairo_line_to(cr, v.x(p.x) + c, v.y(p.y) + c);
      cairo_move_to(cr, v.x(p.x) - c, v.y(p.y) + c);
      cairo_line_to(cr, v.x(p.x) + c, v.y(p.y) - c);
    }
    cairo_stroke(cr);
    // start and goal, labelled
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 13);
    for (int g = 0; g < 2; ++g) {
      const Vec2 p = g == 0 ? s.start : s.goal;
      setRgb(cr, g == 0 ? colors::kGreen : colors::kRed);
      cairo_new_sub_path(cr);
      cairo_arc(cr, v.x(p.x), v.y(p.y), 6, 0, 2 * M_PI);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      cairo_move_to(cr, v.x(p.x) + 9, v.y(p.y) - 7);
      cairo_show_text(cr, g == 0 ? "start" : "goal");
    }
    drawStrip(cr, w, map_h, strip_h, r, t_now, any_failed || !r.faults.empty());
    char label[64];
    std::snprintf(label, sizeof label, "%s   t = %.2f s", s.name.c_str(), r.record_t[k]);
    cairo_set_source_rgb(cr, 0.13, 0.13, 0.13);
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, 10, 22);
    cairo_show_text(cr, label);
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int row = 0; row < h && write_ok; ++row)
      write_ok = std::fwrite(data + static_cast<std::size_t>(row) * stride, 4, static_cast<std::size_t>(w), pipe) ==
                 static_cast<std::size_t>(w);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  const int status = ::pclose(pipe);
  if (!write_ok || status != 0)
    throw std::runtime_error("--video '" + file + "': ffmpeg failed (exit status " + std::to_string(status) + ")");
}

}  // namespace swarmform::report
