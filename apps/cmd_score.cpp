// swarmform score: the shape metrics of docs/metrics.md for positions from any source (a recorded run,
// another simulator), as one JSON object.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/param_spec.h"
#include "core/parse_number.h"
#include "formation/shape_layers.h"
#include "formation/shape_raster.h"
#include "sim/metrics.h"
#include "sim/spatial_index.h"

namespace swarmform::apps {

namespace {

using core::InputError;
using core::Vec2;

struct ScoreArgs {
  std::string shape, positions, center;
  double heading = 0.0;
  long long agents = 0;
  double r_avoid = 1.5, r_sense = 2.5;
  int K = 30;
  double time = std::nan("");
  bool time_given = false;
};

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The fields of one CSV line, each trimmed.
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  core::splitCsvLine(line, out);
  for (std::string& f : out) f = trim(f);
  return out;
}

// Positions from a CSV with a header naming x and y (other columns ignored). With a `t` column,
// only the rows at `time` (default: the last time in the file) are used, so trajectories.csv works.
std::vector<Vec2> readPositions(const std::string& path, std::optional<double> time) {
  core::checkInputFile(path, "the positions file", core::kMaxDataFileBytes);
  errno = 0;
  std::ifstream in(path);
  if (!in) {
    const std::string reason = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    throw InputError(path, 0, "cannot open the positions file" + reason, "a CSV file with a header row containing x,y");
  }
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (!trim(line).empty()) {
      header = splitCsv(line);
      break;
    }
  }
  if (header.empty()) throw InputError(path, 0, "the positions file is empty", "a header row containing x,y");
  int cx = -1, cy = -1, ct = -1;
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "x") cx = static_cast<int>(k);
    if (header[k] == "y") cy = static_cast<int>(k);
    if (header[k] == "t") ct = static_cast<int>(k);
  }
  if (cx < 0 || cy < 0) throw InputError(path, line_no, "the header has no 'x' and 'y' columns", "a header like x,y");
  struct Row {
    Vec2 p;
    double t;
  };
  std::vector<Row> rows;
  const int header_line = line_no;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = splitCsv(line);
    const std::size_t need = static_cast<std::size_t>(std::max({cx, cy, ct})) + 1;
    if (f.size() < need) {
      throw InputError(path, line_no, "the row has " + std::to_string(f.size()) + " fields",
                       "at least " + std::to_string(need) + " like the header");
    }
    Row r{};
    if (!core::parseFiniteNumber(f[static_cast<std::size_t>(cx)], r.p.x)) {
      throw InputError(path, line_no, "x = '" + f[static_cast<std::size_t>(cx)] + "' is not a number",
                       "a finite real number");
    }
    if (!core::parseFiniteNumber(f[static_cast<std::size_t>(cy)], r.p.y)) {
      throw InputError(path, line_no, "y = '" + f[static_cast<std::size_t>(cy)] + "' is not a number",
                       "a finite real number");
    }
    r.t = 0.0;
    if (ct >= 0 && !core::parseFiniteNumber(f[static_cast<std::size_t>(ct)], r.t)) {
      throw InputError(path, line_no, "t = '" + f[static_cast<std::size_t>(ct)] + "' is not a number",
                       "a finite real number");
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(path, header_line, "the file has no data rows", "one row per agent");
  double pick = 0.0;
  if (ct >= 0) {
    if (time) {
      pick = *time;
      double first = rows.front().t, last = rows.front().t;
      for (const Row& r : rows) {
        first = std::min(first, r.t);
        last = std::max(last, r.t);
      }
      // Past either end there is no recorded state to score (the nearest one would be a silent guess).
      const double slack = 1e-9 * std::max(1.0, std::abs(pick));
      if (pick < first - slack || pick > last + slack)
        throw InputError("--time " + core::messageNumber(pick), 0,
                         "is outside the times in " + path + " (t = " + core::messageNumber(first) + " to " +
                             core::messageNumber(last) + " s)",
                         "a time from " + core::messageNumber(first) + " to " + core::messageNumber(last) + " s");
    } else {
      pick = rows.front().t;
      for (const Row& r : rows) pick = std::max(pick, r.t);
    }
  } else if (time) {
    throw InputError(path, header_line, "--time given but the header has no 't' column", "a t column");
  }
  const auto at = [&](double t) { return std::abs(t - pick) <= 1e-9 * std::max(1.0, std::abs(pick)); };
  if (ct >= 0 && time && std::none_of(rows.begin(), rows.end(), [&](const Row& r) { return at(r.t); })) {
    // A time printed by `run` (t_enter95 is an exact per-step crossing) is usually between recorded
    // rows: score the nearest recorded time and say so, rather than refuse.
    double nearest = rows.front().t;
    for (const Row& r : rows)
      if (std::abs(r.t - pick) < std::abs(nearest - pick)) nearest = r.t;
    std::fprintf(stderr, "note: %s has no rows at t = %g; scoring the nearest recorded time t = %g\n", path.c_str(),
                 pick, nearest);
    pick = nearest;
  }
  std::vector<Vec2> out;
  for (const Row& r : rows) {
    if (ct < 0 || at(r.t)) out.push_back(r.p);
  }
  return out;
}

int scoreCommand(const ScoreArgs& a) {
  const std::vector<std::string> c = splitCsv(a.center);
  Vec2 center;
  if (c.size() != 2 || !core::parseFiniteNumber(c[0], center.x) || !core::parseFiniteNumber(c[1], center.y)) {
    throw InputError("--center", 0, "'" + a.center + "' is not a point", "X,Y in metres, e.g. --center 40,40");
  }
  if (!std::isfinite(a.heading))
    throw InputError("--heading " + core::messageNumber(a.heading), 0, "the heading is not a finite number",
                     "radians, e.g. --heading 0.5");
  if (a.time_given && !std::isfinite(a.time))
    throw InputError("--time " + core::messageNumber(a.time), 0, "the time is not a finite number",
                     "seconds within the positions file's t column");
  if (!(a.r_avoid > 0.0) || !(a.r_sense > 0.0) || !std::isfinite(a.r_avoid) || !std::isfinite(a.r_sense)) {
    throw InputError("--r-avoid/--r-sense", 0, "radii must be positive", "r_avoid > 0 and r_sense > 0");
  }
  const std::vector<Vec2> pos = readPositions(a.positions, a.time_given ? std::optional<double>(a.time) : std::nullopt);
  const std::size_t n = a.agents > 0 ? static_cast<std::size_t>(a.agents) : pos.size();
  const formation::ShapeRaster raster = formation::loadShapeFile(a.shape);
  const formation::ShapeLayers layers(raster, a.K, n, a.r_avoid);
  const formation::Pose pose{center, a.heading};
  sim::ShapeScorer scorer(layers, a.r_avoid);
  formation::Neighbours nb;
  sim::SpatialIndex index;
  index.build(pos, a.r_sense, nb);
  nlohmann::json j;
  j["coverage"] = scorer.coverage(pose, pos);
  j["entering"] = scorer.entering(pose, pos);
  j["uniformity"] = sim::uniformity(pos, nb, a.r_sense);
  j["cell_size_m"] = layers.cellSide();
  j["agents"] = pos.size();
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

}  // namespace

Command addScoreCommand(CLI::App& app) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* cmd = app.add_subcommand(
      "score",
      "Score agent positions against a shape (metrics: docs/metrics.md): prints one JSON object with coverage, entering,\n"
      "uniformity and cell_size_m. The layer's cell side follows eq. 3 from --agents and --r-avoid.");
  cmd->add_option("--shape", args->shape,
                  "Shape file: P2/P5 PGM or PNG (dark pixels are the shape) or a polygon .yaml (data/shapes/)")
      ->required();
  cmd->add_option("--positions", args->positions,
                  "CSV with a header row containing x and y (other columns ignored); with a t column (e.g. a\n"
                  "run's trajectories.csv) only the rows at --time are scored (default: the last time)")
      ->required();
  cmd->add_option("--center", args->center, "Layer centre X,Y in metres (e.g. the scenario's goal)")->required();
  cmd->add_option("--heading", args->heading, "Layer heading in radians (default 0)");
  cmd->add_option("--agents", args->agents,
                  "N used for the cell side of eq. 3 (default: the number of positions scored)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--r-avoid", args->r_avoid,
                  "Avoidance radius r_avoid in metres (default 1.5): eq. 3 and coverage marks");
  cmd->add_option("--r-sense", args->r_sense,
                  "Sensing radius r_sense in metres (default 2.5): uniformity's neighbours");
  cmd->add_option("--K", args->K, "Gray levels K of eq. 1 (default 30)")->check(CLI::Range(1, 1000));
  cmd->add_option("--time", args->time,
                  "With a t column: score the rows at this time (s); a time between recorded rows scores the "
                  "nearest recorded time (with a note on stderr)");
  return {cmd, [args, cmd](const GlobalOptions&) {
            args->time_given = cmd->count("--time") > 0;
            return scoreCommand(*args);
          }};
}

}  // namespace swarmform::apps
