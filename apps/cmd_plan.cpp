// swarmform plan: global planning alone, without the swarm.
//   plan SCENARIO                          the scenario's planning problem (its planner, clearance, seed)
//   plan --map FILE.map --start X,Y --goal X,Y   one problem on a MovingAI map (cell coordinates)
//   plan --scen FILE.scen [--map FILE.map]       every problem of a MovingAI scenario, as CSV
//   plan --scen FILE.3dscen [--map FILE.3dmap]   the same for the MovingAI 3D voxel benchmark
//   (--first K: only the first K problems of a --scen file)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "collision/world.h"
#include "planners/grid_astar.h"
#include "planners/movingai.h"
#include "planners/movingai3d.h"
#include "planners/registry.h"
#include "sim/plan_request.h"
#include "sim/replanner.h"
#include "sim/run_setup.h"
#include "core/rng.h"
#include "sim/scenario.h"

namespace swarmform::apps {

namespace {

using core::InputError;
using core::Vec2;
using planners::PlanResult;
using planners::PlanStatus;

struct PlanArgs {
  std::string scenario;
  std::string map;
  std::string scen;
  std::string start;
  std::string goal;
  std::string planner;
  std::vector<std::string> sets;
  std::string out;
  bool json = false;
  double budget = 10.0;
  double clearance = 0.0;
  std::uint64_t seed = 1;
  bool seed_given = false;
  std::size_t first = 0;  // --first K: 0 = every problem
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "X,Y" with integer cell coordinates.
collision::GridCell parseCell(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  auto parseInt = [&](const std::string& s, long& v) {
    char* end = nullptr;
    errno = 0;
    v = std::strtol(s.c_str(), &end, 10);
    return !s.empty() && end == s.c_str() + s.size() && errno == 0;
  };
  long x = 0, y = 0;
  if (comma == std::string::npos || !parseInt(text.substr(0, comma), x) || !parseInt(text.substr(comma + 1), y) ||
      x < -1'000'000'000 || x > 1'000'000'000 || y < -1'000'000'000 || y > 1'000'000'000)
    throw InputError(option, 0, "'" + text + "' is not a cell", "X,Y with integer column X and row Y from the top");
  return {static_cast<int>(x), static_cast<int>(y)};
}

planners::ParamValues parseSets(const std::vector<std::string>& sets) {
  planners::ParamValues values;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", 0, "'" + s + "' is not a parameter assignment", "key=value");
    values[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return values;
}

std::string fmt(double v, int digits = 8) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// A grid path point (y up, cell centres at +0.5) back in MovingAI coordinates (row from the top).
Vec2 toMovingAiPoint(const collision::OccupancyGrid& g, Vec2 p) { return {p.x - 0.5, g.height - 0.5 - p.y}; }

// The path's points as JSON: [x, y] in 2D, [x, y, z] in 3D.
nlohmann::json pointJson(const Vec2& p) { return {p.x, p.y}; }
nlohmann::json pointJson(const core::Vec3& p) { return {p.x, p.y, p.z}; }

template <class Point>
void printResult(const planners::BasicPlanResult<Point>& r, const std::string& planner, const std::string& type,
                 const std::vector<Point>& path, bool json) {
  if (json) {
    nlohmann::json j;
    j["planner"] = planner;
    j["type"] = type;
    j["status"] = std::string(planners::toString(r.status));
    j["length"] = r.length;
    j["time_s"] = r.time_s;
    j["expansions"] = r.expansions;
    j["message"] = r.message;
    nlohmann::json pts = nlohmann::json::array();
    for (const Point& p : path) pts.push_back(pointJson(p));
    j["path"] = pts;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "planner:    " << planner << (planner == type ? "" : " (" + type + ")") << "\n"
            << "status:     " << planners::toString(r.status) << "\n"
            << "length:     " << fmt(r.length, 6) << "\n"
            << "time_s:     " << fmt(r.time_s, 6) << "\n"
            << "expansions: " << r.expansions << "\n"
            << "waypoints:  " << path.size() << "\n";
  if (!r.message.empty()) std::cout << "message:    " << r.message << "\n";
}

std::unique_ptr<planners::Planner> makePlanner(const std::string& type, const planners::ParamValues& values,
                                               const planners::PlanningSpace& space) {
  return planners::PlannerRegistry::instance().create(type, values, space);
}

int planScenario(const PlanArgs& a) {
  sim::ScenarioEdit edit;
  if (!a.planner.empty())
    edit = [&a](sim::Scenario& s) {
      try {
        sim::selectPlanner(s, a.planner);
      } catch (const core::InputError& e) {  // name the option as typed, not the scenario file
        throw core::InputError("--planner " + a.planner, 0, e.problem(), e.expected());
      }
    };
  const sim::RunSetup setup = sim::loadRunSetup(a.scenario, a.sets, edit);
  const sim::Scenario& s = setup.scenario;
  const std::uint64_t seed = a.seed_given ? a.seed : s.seed;
  if (s.dimensions == 3) {  // docs/3d.md: the planner on the solid world, start and goal with their heights
    const planners::PlanResult3 r = sim::planScenario3(setup, seed);
    printResult(r, s.planner.id, s.planner.type, r.path, a.json);
    return planners::solved(r.status) ? 0 : 1;
  }
  // The plan `swarmform run` makes first, so the path here is the path of the run.
  const PlanResult r = sim::planScenario(setup, seed);
  printResult(r, s.planner.id, s.planner.type, r.path, a.json);
  return planners::solved(r.status) ? 0 : 1;
}

planners::PlanningSpace gridSpace(const collision::OccupancyGrid& g) {
  return planners::PlanningSpace{nullptr, &g, {0.0, 0.0, static_cast<double>(g.width), static_cast<double>(g.height)}};
}

int planMap(const PlanArgs& a) {
  if (a.start.empty() || a.goal.empty())
    throw InputError("--map", 0, "a map needs --start and --goal", "--start X,Y --goal X,Y");
  const collision::OccupancyGrid g = planners::loadMovingAiMap(a.map);
  const std::string type = a.planner.empty() ? "grid_astar" : a.planner;
  auto planner = makePlanner(type, parseSets(a.sets), gridSpace(g));
  const collision::GridCell s = parseCell(a.start, "--start"), t = parseCell(a.goal, "--goal");
  // A cell off the map is a mistake in the input (exit 2, as a scenario's start or goal outside its
  // map is); a cell on the map that is blocked is the planner's invalid start / goal (exit 1).
  for (const auto& [cell, option, text] : {std::tuple{s, "--start", a.start}, std::tuple{t, "--goal", a.goal}})
    if (cell.x < 0 || cell.y < 0 || cell.x >= g.width || cell.y >= g.height)
      throw InputError(std::string(option) + " " + text, 0,
                       "cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ") is outside the " +
                           std::to_string(g.width) + " x " + std::to_string(g.height) + " map",
                       "a column from 0 to " + std::to_string(g.width - 1) + " and a row from 0 to " +
                           std::to_string(g.height - 1));
  planners::PlanRequest req;
  req.start = g.cellCenter(planners::fromMovingAi(g, s.x, s.y));
  req.goal = g.cellCenter(planners::fromMovingAi(g, t.x, t.y));
  req.clearance = a.clearance;
  req.time_budget_s = a.budget;
  req.seed = a.seed;
  PlanResult r = planner->plan(req);
  // The planner names points in its own frame (y up, cell centres); say them as the user typed them
  // (MovingAI cells: column X, row Y from the top).
  for (const auto& [point, cell] : {std::pair{req.start, s}, std::pair{req.goal, t}}) {
    std::ostringstream internal;
    internal << "(" << point.x << ", " << point.y << ")";
    const std::string typed = "(" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ")";
    for (std::size_t at = r.message.find(internal.str()); at != std::string::npos;
         at = r.message.find(internal.str(), at + typed.size()))
      r.message.replace(at, internal.str().size(), typed);
  }
  std::vector<Vec2> path;
  for (const Vec2& p : r.path) path.push_back(toMovingAiPoint(g, p));
  printResult(r, type, type, path, a.json);
  return planners::solved(r.status) ? 0 : 1;
}

// The map a .scen line names: beside the .scen file first (MovingAI paths carry a benchmark folder
// prefix such as maps/dao/), then relative to it, then as written.
std::string resolveScenMap(const std::string& scen, const std::string& map_field) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scen).parent_path();
  std::error_code ec;
  for (const fs::path& p : {dir / fs::path(map_field).filename(), dir / map_field, fs::path(map_field)})
    if (fs::exists(p, ec)) return p.string();
  throw InputError(scen, 0, "cannot find the map '" + map_field + "' the scenario names", "--map FILE.map");
}

int planScen(const PlanArgs& a) {
  const auto problems = planners::loadMovingAiScenario(a.scen);
  if (problems.empty()) throw InputError(a.scen, 0, "the scenario holds no problem");
  const std::string map_path = a.map.empty() ? resolveScenMap(a.scen, problems.front().map) : a.map;
  const collision::OccupancyGrid g = planners::loadMovingAiMap(map_path);
  for (const auto& p : problems)
    if (p.map_width != g.width || p.map_height != g.height)
      throw InputError(a.scen, p.line,
                       "problem for a " + std::to_string(p.map_width) + " x " + std::to_string(p.map_height) + " map",
                       "the size of " + map_path + ": " + std::to_string(g.width) + " x " + std::to_string(g.height));

  const std::string type = a.planner.empty() ? "grid_astar" : a.planner;
  planners::ParamValues values = parseSets(a.sets);
  // The MovingAI optimum is the unsmoothed 8-connected octile length: compare like with like.
  const planners::PlannerType* info = planners::PlannerRegistry::instance().find(type);
  if (info != nullptr && values.count("smooth") == 0)
    for (const auto& spec : info->params)
      if (spec.name == "smooth") values["smooth"] = "false";
  auto planner = makePlanner(type, values, gridSpace(g));

  std::ofstream file;
  if (!a.out.empty()) {
    file.open(a.out);
    if (!file) throw InputError(a.out, 0, "cannot write the output file");
  }
  std::ostream& out = a.out.empty() ? std::cout : file;
  out << "index,start_x,start_y,goal_x,goal_y,optimal,length,status,time_s\n";
  std::size_t matched = 0, unexpected = 0;
  double total_time = 0.0;
  const std::size_t count = a.first == 0 ? problems.size() : std::min(a.first, problems.size());
  for (std::size_t i = 0; i < count; ++i) {
    const auto& p = problems[i];
    planners::PlanRequest req;
    req.start = g.cellCenter(planners::fromMovingAi(g, p.start_x, p.start_y));
    req.goal = g.cellCenter(planners::fromMovingAi(g, p.goal_x, p.goal_y));
    req.clearance = a.clearance;
    req.time_budget_s = a.budget;
    req.seed = a.seed;
    const PlanResult r = planner->plan(req);
    total_time += r.time_s;
    const bool same_cell = p.start_x == p.goal_x && p.start_y == p.goal_y;
    const bool expect_path = p.optimal > 0.0 || same_cell;
    bool match = false;
    if (expect_path) {
      match = planners::solved(r.status) && std::fabs(r.length - p.optimal) <= 1e-4 + 1e-5 * p.optimal;
      if (!planners::solved(r.status)) ++unexpected;
    } else {
      match = !planners::solved(r.status);
      if (planners::solved(r.status)) ++unexpected;
    }
    matched += match ? 1 : 0;
    out << i << "," << p.start_x << "," << p.start_y << "," << p.goal_x << "," << p.goal_y << "," << fmt(p.optimal)
        << "," << fmt(r.length) << "," << planners::toString(r.status) << "," << fmt(r.time_s, 6) << "\n";
  }
  // The CSV holds only the header and one row per problem (csv.DictReader and pandas read every line
  // as a row); the summary is for the person watching, on stderr.
  std::ostringstream summary;
  summary << "matched " << matched << "/" << count
          << " optimal lengths (tolerance 1e-4 + 1e-5*optimal); unexpected failures " << unexpected << "; planner "
          << type << "; map " << map_path << "; total plan time " << fmt(total_time, 3) << " s";
  std::cerr << summary.str() << "\n";
  return unexpected == 0 ? 0 : 1;
}

planners::PlanStatus planStatusOf(planners::GridSearchStatus s) {
  switch (s) {
    case planners::GridSearchStatus::kFound:
      return PlanStatus::kExact;
    case planners::GridSearchStatus::kNoPath:
      return PlanStatus::kNoPath;
    case planners::GridSearchStatus::kTimeout:
      return PlanStatus::kTimeout;
    case planners::GridSearchStatus::kCancelled:
      return PlanStatus::kCancelled;
    case planners::GridSearchStatus::kStartBlocked:
      return PlanStatus::kInvalidStart;
    case planners::GridSearchStatus::kGoalBlocked:
      return PlanStatus::kInvalidGoal;
  }
  return PlanStatus::kNoPath;
}

// The MovingAI 3D voxel benchmark: every problem (or the first K) with 3D grid A* (26 neighbours,
// no corner cutting, the benchmark's own rule), as the 2D CSV with start_z and goal_z added.
int planScen3d(const PlanArgs& a, const CLI::App& sub) {
  const std::string type = a.planner.empty() ? "grid_astar" : a.planner;
  if (type != "grid_astar")
    throw InputError("--planner " + a.planner, 0, "does not plan on a voxel map", "grid_astar");
  if (!a.sets.empty()) throw InputError("--set", 0, "does not apply to a .3dscen file", "no planner parameters");
  if (sub.count("--clearance") > 0 && a.clearance > 0.0)
    throw InputError("--clearance", 0, "does not apply to a .3dscen file (the benchmark plans at voxel size)",
                     "--clearance 0");
  const planners::MovingAi3dScenario scen = planners::loadMovingAi3dScenario(a.scen);
  if (scen.problems.empty()) throw InputError(a.scen, 0, "the scenario holds no problem");
  const std::string map_path = a.map.empty() ? resolveScenMap(a.scen, scen.map) : a.map;
  const collision::VoxelGrid g = planners::loadMovingAi3dMap(map_path);
  planners::checkMovingAi3dProblems(scen, g, a.scen);

  std::ofstream file;
  if (!a.out.empty()) {
    file.open(a.out);
    if (!file) throw InputError(a.out, 0, "cannot write the output file");
  }
  std::ostream& out = a.out.empty() ? std::cout : file;
  out << "index,start_x,start_y,start_z,goal_x,goal_y,goal_z,optimal,length,status,time_s\n";
  planners::VoxelAStar astar;
  planners::GridSearchLimits limits;
  limits.time_budget_s = a.budget;
  std::size_t matched = 0, unexpected = 0, expansions = 0;
  double total_time = 0.0;
  const std::size_t count = a.first == 0 ? scen.problems.size() : std::min(a.first, scen.problems.size());
  for (std::size_t i = 0; i < count; ++i) {
    const planners::MovingAi3dProblem& p = scen.problems[i];
    const auto t0 = std::chrono::steady_clock::now();
    const planners::VoxelSearchResult r = astar.search(g, p.start, p.goal, limits);
    const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total_time += time_s;
    expansions += r.expansions;
    const bool found = r.status == planners::GridSearchStatus::kFound;
    const double length = found ? r.cost : 0.0;
    if (!found) ++unexpected;  // every benchmark problem has a path
    if (found && std::fabs(length - p.optimal) <= 1e-4) ++matched;
    out << i << "," << p.start.x << "," << p.start.y << "," << p.start.z << "," << p.goal.x << "," << p.goal.y << ","
        << p.goal.z << "," << fmt(p.optimal) << "," << fmt(length) << ","
        << planners::toString(planStatusOf(r.status)) << "," << fmt(time_s, 6) << "\n";
  }
  std::ostringstream summary;
  summary << "matched " << matched << "/" << count << " optimal lengths (tolerance 1e-4); unexpected failures "
          << unexpected << "; planner " << type << " (3D, 26 neighbours); map " << map_path << "; total plan time "
          << fmt(total_time, 3) << " s; " << expansions << " expansions";
  std::cerr << summary.str() << "\n";
  return unexpected == 0 ? 0 : 1;
}

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan a global path alone, without the swarm: a scenario's problem, one problem on a MovingAI map, or every "
      "problem of a MovingAI .scen file (CSV with the optimal lengths compared)");
  sub->add_option("scenario", args->scenario, "Scenario YAML: plans its start -> goal with its planner and clearance")
      ->type_name("SCENARIO");
  sub->add_option("--map", args->map, "MovingAI .map grid (type octile; . G S free, @ O T W blocked)")
      ->type_name("FILE.map");
  sub->add_option("--start", args->start, "Start cell on --map: column X, row Y counted from the top (MovingAI)")
      ->type_name("X,Y");
  sub->add_option("--goal", args->goal, "Goal cell on --map, like --start")->type_name("X,Y");
  sub->add_option("--scen", args->scen,
                  "MovingAI .scen problem list: solves each, writes CSV "
                  "index,start_x,start_y,goal_x,goal_y,optimal,length,status,time_s (one row per problem; the "
                  "'matched M/N optimal lengths' summary goes to stderr). "
                  "The map is --map or the one the file names (looked up beside it). smooth=false is forced "
                  "unless --set smooth=... is given, because the optimum is the raw octile length. A .3dscen file "
                  "(MovingAI 3D voxel benchmark, map FILE.3dmap) is solved with 3D grid A* and its CSV adds "
                  "start_z and goal_z")
      ->type_name("FILE.scen");
  sub->add_option("--planner", args->planner,
                  "Planner: with a scenario an instance or type id, with --map/--scen a type id (default "
                  "grid_astar); `swarmform list planners` shows them")
      ->type_name("ID");
  sub->add_option("--set", args->sets,
                  "With a scenario: scenario override dotted.key=value (as for run). With --map/--scen: a planner "
                  "parameter key=value (repeatable)")
      ->type_name("KEY=VALUE");
  sub->add_option("--out", args->out, "With --scen: write the CSV here instead of stdout")->type_name("CSV");
  sub->add_option("--first", args->first, "With --scen: solve only the first K problems")
      ->type_name("K")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", args->json,
                "Print the result as one JSON object (status, length, time_s, expansions, "
                "path; --map paths in MovingAI cell coordinates)");
  sub->add_option("--budget", args->budget, "With --map/--scen: time budget per problem, s (default 10)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--clearance", args->clearance, "With --map/--scen: clearance, cells (default 0)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", args->seed, "Planner seed (--map/--scen: used as is; scenario: replaces its seed)");
  return Command{
      sub, [args, sub](const GlobalOptions&) -> int {
        PlanArgs a = *args;
        // `plan FILE.map --start ... --goal ...` reads as --map FILE.map.
        if (a.map.empty() && a.scenario.size() > 4 && a.scenario.compare(a.scenario.size() - 4, 4, ".map") == 0) {
          a.map = a.scenario;
          a.scenario.clear();
        }
        a.seed_given = sub->count("--seed") > 0;
        const int forms = !a.scenario.empty() + !a.scen.empty() + (!a.map.empty() && a.scen.empty());
        if (forms != 1)
          throw InputError("plan", 0,
                           "give exactly one of SCENARIO, --map with --start/--goal, or --scen "
                           "(see swarmform plan --help)");
        // An option the chosen form does not read is a mistake, not silently dropped (plan SCENARIO
        // --goal 500,46 planned the scenario's own goal, exit 0).
        const auto refuse = [&](const char* option, bool given, const char* form) {
          if (given) throw InputError(option, 0, std::string("does not apply to ") + form, "see swarmform plan --help");
        };
        if (!a.scenario.empty())
          for (const char* o : {"--start", "--goal", "--budget", "--clearance"})
            refuse(o, sub->count(o) > 0, "a scenario (its start, goal, planner and clearance are the file's)");
        if (!a.scen.empty())
          for (const char* o : {"--start", "--goal"}) refuse(o, sub->count(o) > 0, "--scen (its problems are the file's)");
        refuse("--first", sub->count("--first") > 0 && a.scen.empty(), "this form (only --scen reads it)");
        if (!a.scenario.empty()) return planScenario(a);
        if (!a.scen.empty()) return endsWith(a.scen, ".3dscen") ? planScen3d(a, *sub) : planScen(a);
        return planMap(a);
      }};
}

}  // namespace swarmform::apps
