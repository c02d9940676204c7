#include "benchmark/runs_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/input_file.h"
#include "sim/metric_registry.h"

namespace swarmform::benchmark {

namespace {

using core::csvField;
using core::formatNumber;
using core::InputError;
using core::splitCsvLine;
namespace fs = std::filesystem;

// The identification columns before the figures, in file order.
const std::vector<std::string> kLeading = {"run",      "seed",    "planner", "planner_type", "planner_params",
                                           "scenario", "version", "status",  "plan_status"};
// runs.csv has kept the success column right after the path figures since its first version.
constexpr RunFigure kSuccessAfter = kSmoothness;

double parseNumberField(const std::string& s, const std::string& path, int line, const std::string& column) {
  if (s.empty()) return kNaN;
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size())
    throw InputError(path, line, "column '" + column + "' = '" + s + "' is not a number");
  return v;
}

// A run index or seed column: a whole number that fits exactly in a double (converting anything else,
// "inf" or an empty field's NaN included, to an integer would be undefined).
bool wholeNumber(double v) { return v >= 0.0 && v <= 9007199254740992.0 && v == std::floor(v); }

std::size_t runIndexField(const std::string& s, const std::string& path, int line) {
  const double v = parseNumberField(s, path, line, "run");
  if (!wholeNumber(v)) throw InputError(path, line, "column 'run' = '" + s + "' is not a run index", "an integer >= 0");
  return static_cast<std::size_t>(v);
}

// Writes `text` to path + ".tmp", then renames it over `path` (readers never see half a file).
template <typename Write>
void replaceFile(const std::string& path, const char* what, Write write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, std::string("cannot write ") + what);
    write(out);
    if (!out) throw InputError(path, 0, std::string("cannot write ") + what);
  }
  fs::rename(tmp, path);
}

}  // namespace

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return s;
}

const std::vector<RunFigure>& runsCsvFigures() {
  static const std::vector<RunFigure> figures = [] {
    std::vector<RunFigure> out;
    const auto& info = sim::runFigures();
    for (std::size_t f = 0; f < kFigureCount; ++f)
      if (info[f].column) out.push_back(static_cast<RunFigure>(f));
    return out;
  }();
  return figures;
}

std::vector<std::string> runColumns() {
  std::vector<std::string> cols = kLeading;
  for (RunFigure f : runsCsvFigures()) {
    cols.push_back(sim::runFigures()[f].column);
    if (f == kSuccessAfter) cols.push_back("success");
  }
  for (const sim::MetricType& m : sim::MetricRegistry::instance().all()) cols.push_back(sim::finalColumn(m));
  cols.push_back("error");
  return cols;
}

std::string runCsvHeader() { return core::joined(runColumns(), ","); }

std::string toCsvLine(const RunRow& r) {
  std::string s = std::to_string(r.run) + "," + std::to_string(r.seed) + "," + csvField(r.planner) + "," +
                  csvField(r.planner_type) + "," + csvField(r.planner_params) + "," + csvField(r.scenario) + "," +
                  csvField(r.version) + "," + csvField(r.status) + "," + csvField(r.plan_status);
  for (RunFigure f : runsCsvFigures()) {
    s += ',';
    s += formatNumber(r.fig[f]);
    if (f == kSuccessAfter) s += r.success ? ",1" : ",0";
  }
  const std::size_t plugins = sim::MetricRegistry::instance().all().size();
  for (std::size_t k = 0; k < plugins; ++k) {
    s += ',';
    s += formatNumber(k < r.plugin.size() ? r.plugin[k] : kNaN);
  }
  s += ',';
  s += csvField(oneLine(r.error));
  return s;
}

std::vector<RunRow> readRunsCsv(const std::string& path) {
  core::checkInputFile(path, "runs.csv", core::kMaxDataFileBytes);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read runs.csv");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRunsCsv(text.str(), path);
}

std::vector<RunRow> parseRunsCsv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, "empty file", "the runs.csv header");
  std::vector<std::string> header;
  splitCsvLine(line, header);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index[header[i]] = i;
  for (const auto& c : runColumns())
    if (index.count(c) == 0) throw InputError(path, 1, "missing column '" + c + "'", runCsvHeader());
  // A final_<name> column this process does not know is a plugin metric's whose plugin is not loaded:
  // reading on would drop its values from the merged or resumed tables without a word.
  {
    const std::vector<std::string> known = runColumns();
    for (const auto& c : header)
      if (c.rfind("final_", 0) == 0 && std::find(known.begin(), known.end(), c) == known.end())
        throw InputError(path, 1, "column '" + c + "' is a metric this swarmform does not have",
                         "the plugin that registers metric '" + c.substr(6) + "' loaded with --plugin");
  }
  std::vector<RunRow> rows;
  std::vector<std::string> f;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    if (!splitCsvLine(line, f) || f.size() != header.size())
      throw InputError(path, lineno, "malformed row (" + std::to_string(f.size()) + " fields)",
                       std::to_string(header.size()) + " fields");
    auto get = [&](const std::string& c) -> const std::string& { return f[index[c]]; };
    RunRow r;
    const double run = parseNumberField(get("run"), path, lineno, "run");
    const double seed = parseNumberField(get("seed"), path, lineno, "seed");
    if (!(run >= 0) || !(seed >= 0)) throw InputError(path, lineno, "missing run or seed");
    if (!wholeNumber(run) || !wholeNumber(seed))
      throw InputError(path, lineno, "run '" + get("run") + "' or seed '" + get("seed") + "' is not a whole number",
                       "integers >= 0");
    r.run = static_cast<std::size_t>(run);
    r.seed = std::strtoull(get("seed").c_str(), nullptr, 10);
    r.planner = get("planner");
    r.planner_type = get("planner_type");
    r.planner_params = get("planner_params");
    r.scenario = get("scenario");
    r.version = get("version");
    r.status = get("status");
    r.plan_status = get("plan_status");
    r.success = get("success") == "1" || get("success") == "true";
    for (RunFigure k : runsCsvFigures()) {
      const char* column = sim::runFigures()[k].column;
      r.fig[k] = parseNumberField(get(column), path, lineno, column);
    }
    for (const sim::MetricType& m : sim::MetricRegistry::instance().all()) {
      const std::string column = sim::finalColumn(m);
      r.plugin.push_back(parseNumberField(get(column), path, lineno, column.c_str()));
    }
    r.error = get("error");
    rows.push_back(std::move(r));
  }
  return rows;
}

void writeRunsCsv(const std::string& path, const std::vector<RunRow>& rows) {
  replaceFile(path, "runs.csv", [&](std::ofstream& out) {
    out << runCsvHeader() << "\n";
    for (const auto& r : rows) out << toCsvLine(r) << "\n";
  });
}

std::string progressCsvHeader() {
  std::string s = "run,t";
  for (sim::StepMetric m : sim::kProgressMetrics) s += std::string(",") + sim::stepMetrics()[m].column;
  return s;
}

std::string progressCsvLines(const RunRow& row) {
  std::string s;
  for (const ProgressSample& p : row.progress) {
    s += std::to_string(row.run);
    for (double v : p) {
      s += ',';
      s += formatNumber(v);
    }
    s += "\n";
  }
  return s;
}

void writeProgressCsv(const std::string& path, const std::vector<RunRow>& rows) {
  replaceFile(path, "progress.csv", [&](std::ofstream& out) {
    out << progressCsvHeader() << "\n";
    for (const auto& r : rows) out << progressCsvLines(r);
  });
}

void readProgressCsv(const std::string& path, std::vector<RunRow>& rows) {
  core::checkInputFile(path, "progress.csv", core::kMaxDataFileBytes);
  std::ifstream in(path);
  if (!in) return;  // optional
  std::ostringstream text;
  text << in.rdbuf();
  parseProgressCsv(text.str(), path, rows);
}

void parseProgressCsv(const std::string& text, const std::string& path, std::vector<RunRow>& rows) {
  std::istringstream in(text);
  std::map<std::size_t, std::size_t> by_run;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    by_run[rows[i].run] = i;
    rows[i].progress.clear();
  }
  std::vector<std::string> columns;
  core::splitCsvLine(progressCsvHeader(), columns);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> f;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (!splitCsvLine(line, f) || f.size() != columns.size())
      throw InputError(path, lineno, "malformed row", progressCsvHeader());
    const std::size_t run = runIndexField(f[0], path, lineno);
    const auto it = by_run.find(run);
    if (it == by_run.end()) continue;
    ProgressSample p;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = parseNumberField(f[1 + k], path, lineno, columns[1 + k]);
    rows[it->second].progress.push_back(p);
  }
}

}  // namespace swarmform::benchmark
