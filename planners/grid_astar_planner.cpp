#include "planners/grid_astar_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "collision/world.h"
#include "core/param_spec.h"
#include "planners/los_smoothing.h"

namespace swarmform::planners {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string formatPoint(Vec2 p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

// The cell containing p; a point on the grid's far edge belongs to the last cell.
GridCell cellContaining(const OccupancyGrid& grid, Vec2 p) {
  GridCell c{static_cast<int>(std::floor((p.x - grid.origin.x) / grid.resolution)),
             static_cast<int>(std::floor((p.y - grid.origin.y) / grid.resolution))};
  if (c.x == grid.width && p.x <= grid.origin.x + grid.width * grid.resolution) c.x = grid.width - 1;
  if (c.y == grid.height && p.y <= grid.origin.y + grid.height * grid.resolution) c.y = grid.height - 1;
  return c;
}

void finish(PlanResult& r, PlanStatus status, std::string message, Clock::time_point t0) {
  r.status = status;
  r.message = std::move(message);
  if (!solved(status)) {
    r.path.clear();
    r.length = 0.0;
  }
  r.time_s = secondsSince(t0);
}

}  // namespace

GridAStarPlanner::GridAStarPlanner(const PlanningSpace& space, GridAStarPlannerOptions options)
    : space_(space), options_(options), astar_(GridCostRule{options.connectivity, options.corner_cutting}) {
  if ((space_.world == nullptr) == (space_.grid == nullptr))
    throw std::invalid_argument("grid_astar: the planning space needs exactly one of a world or a grid");
  if (options_.connectivity != 4 && options_.connectivity != 8)
    throw std::invalid_argument("grid_astar: connectivity " + std::to_string(options_.connectivity) +
                                " (expected 4 or 8)");
  if (space_.grid != nullptr) {
    const OccupancyGrid& g = *space_.grid;
    if (g.width <= 0 || g.height <= 0 || g.blocked.size() != static_cast<std::size_t>(g.width) * g.height ||
        !(g.resolution > 0.0))
      throw std::invalid_argument("grid_astar: the given occupancy grid is empty or inconsistent");
    if (static_cast<double>(g.width) * g.height > static_cast<double>(options_.max_cells))
      throw std::invalid_argument("grid_astar: grid of " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                                  " cells exceeds max_cells " + std::to_string(options_.max_cells));
    return;
  }
  const core::Bounds& b = space_.bounds;
  if (!(b.width() > 0.0) || !(b.height() > 0.0)) throw std::invalid_argument("grid_astar: empty map bounds");
  if (!(options_.resolution > 0.0)) throw std::invalid_argument("grid_astar: resolution must be > 0");
  const double cells = std::ceil(b.width() / options_.resolution) * std::ceil(b.height() / options_.resolution);
  if (cells > static_cast<double>(options_.max_cells)) {
    std::ostringstream os;
    os << "grid_astar: a " << b.width() << " x " << b.height() << " m map at resolution " << options_.resolution
       << " m needs " << cells << " cells, more than max_cells " << options_.max_cells
       << " (expected a coarser resolution or a larger max_cells)";
    throw std::invalid_argument(os.str());
  }
}

void GridAStarPlanner::clear() {
  rasters_.clear();
  last_cells_.clear();
  astar_.release();
}

void GridAStarPlanner::mapChanged() { rasters_.clear(); }

OccupancyGrid inflateGrid(const OccupancyGrid& grid, double clearance) {
  OccupancyGrid out = grid;
  if (!(clearance > 0.0)) return out;
  // Cells whose square comes closer than `clearance` to a blocked square: offsets (dx, dy) with
  // the gap between the squares, (max(0, |d| - 1) cells per axis), below the clearance.
  const double r = clearance / grid.resolution;
  const int reach = static_cast<int>(std::ceil(r)) + 1;
  std::vector<std::pair<int, int>> offsets;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const double gx = std::max(0, std::abs(dx) - 1), gy = std::max(0, std::abs(dy) - 1);
      if (gx * gx + gy * gy < r * r && (dx != 0 || dy != 0)) offsets.emplace_back(dx, dy);
    }
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      if (grid.blocked[static_cast<std::size_t>(y) * grid.width + x] == 0) continue;
      for (const auto& [dx, dy] : offsets)
        if (grid.inBounds(x + dx, y + dy)) out.blocked[static_cast<std::size_t>(y + dy) * grid.width + x + dx] = 1;
    }
  return out;
}

const OccupancyGrid& GridAStarPlanner::gridFor(double clearance) {
  if (space_.grid != nullptr && !(clearance > 0.0)) return *space_.grid;
  auto it = rasters_.find(clearance);
  if (refresh_rasters_ && it != rasters_.end()) {
    rasters_.erase(it);
    it = rasters_.end();
  }
  if (it == rasters_.end()) {
    OccupancyGrid g = space_.grid != nullptr
                          ? inflateGrid(*space_.grid, clearance)
                          : collision::rasterize(*space_.world, space_.bounds, options_.resolution, clearance);
    it = rasters_.emplace(clearance, std::move(g)).first;
  }
  return it->second;
}

GridSearchResult GridAStarPlanner::searchGrid(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                              const GridSearchLimits& limits) {
  return astar_.search(grid, start, goal, limits);
}

PlanResult GridAStarPlanner::plan(const PlanRequest& req) {
  const auto t0 = Clock::now();
  PlanResult r;
  last_cells_.clear();
  const core::Bounds& b = space_.bounds;
  const bool world_mode = space_.world != nullptr;
  const double clearance = std::max(0.0, req.clearance);

  if (!b.contains(req.start)) {
    finish(r, PlanStatus::kInvalidStart, "start " + formatPoint(req.start) + " is outside the map bounds", t0);
    return r;
  }
  if (!b.contains(req.goal)) {
    finish(r, PlanStatus::kInvalidGoal, "goal " + formatPoint(req.goal) + " is outside the map bounds", t0);
    return r;
  }
  if (world_mode && !space_.world->discFree(req.start, clearance)) {
    finish(r, PlanStatus::kInvalidStart, "start " + formatPoint(req.start) + " is within the clearance " + core::messageNumber(clearance) +
               " m of an obstacle (planner.clearance)",
           t0);
    return r;
  }
  if (world_mode && !space_.world->discFree(req.goal, clearance)) {
    finish(r, PlanStatus::kInvalidGoal, "goal " + formatPoint(req.goal) + " is within the clearance " + core::messageNumber(clearance) +
               " m of an obstacle (planner.clearance)",
           t0);
    return r;
  }

  const OccupancyGrid& grid = gridFor(clearance);
  const GridCell sc = cellContaining(grid, req.start);
  const GridCell gc = cellContaining(grid, req.goal);
  if (grid.isBlocked(sc.x, sc.y)) {
    finish(r, PlanStatus::kInvalidStart,
           "start " + formatPoint(req.start) + " lies in a blocked grid cell" +
               (world_mode ? " (an obstacle is within the clearance of its cell; try a finer resolution)" : ""),
           t0);
    return r;
  }
  if (grid.isBlocked(gc.x, gc.y)) {
    finish(r, PlanStatus::kInvalidGoal,
           "goal " + formatPoint(req.goal) + " lies in a blocked grid cell" +
               (world_mode ? " (an obstacle is within the clearance of its cell; try a finer resolution)" : ""),
           t0);
    return r;
  }

  GridSearchLimits limits;
  limits.cancel = req.cancel;
  // The raster build counts against the budget; keep a sliver so the search can start at all.
  limits.time_budget_s = req.time_budget_s > 0.0 ? std::max(1e-6, req.time_budget_s - secondsSince(t0)) : 0.0;
  if (req.cancel != nullptr && req.cancel->load()) {
    finish(r, PlanStatus::kCancelled, "cancelled", t0);
    return r;
  }
  GridSearchResult s = searchGrid(grid, sc, gc, limits);
  r.expansions = s.expansions;
  switch (s.status) {
    case GridSearchStatus::kFound:
      break;
    case GridSearchStatus::kNoPath:
      finish(r, PlanStatus::kNoPath, "no path on the grid", t0);
      return r;
    case GridSearchStatus::kTimeout:
      finish(r, PlanStatus::kTimeout, "time budget exhausted", t0);
      return r;
    case GridSearchStatus::kCancelled:
      finish(r, PlanStatus::kCancelled, "cancelled", t0);
      return r;
    case GridSearchStatus::kStartBlocked:
      finish(r, PlanStatus::kInvalidStart, "start cell blocked", t0);
      return r;
    case GridSearchStatus::kGoalBlocked:
      finish(r, PlanStatus::kInvalidGoal, "goal cell blocked", t0);
      return r;
  }
  last_cells_ = s.cells;

  // Waypoints: start, the centres where the cell path turns, goal.
  std::vector<GridCell> cells = (!world_mode && options_.smooth) ? smoothCells(grid, s.cells, options_.corner_cutting)
                                                                 : collapseCollinear(s.cells);
  std::vector<Vec2> path;
  path.reserve(cells.size() + 2);
  auto append = [&path](Vec2 p) {
    if (path.empty() || !(path.back() == p)) path.push_back(p);
  };
  append(req.start);
  for (const GridCell& c : cells) {
    Vec2 q = grid.cellCenter(c);
    // The last raster column/row may stick out of the bounds; its centre is pulled back inside
    // (still inside the cell, so the moves keep the clearance; the exact check below confirms).
    q.x = std::clamp(q.x, b.min_x, b.max_x);
    q.y = std::clamp(q.y, b.min_y, b.max_y);
    append(q);
  }
  append(req.goal);
  if (path.size() == 1) path.push_back(req.goal);  // start == goal: a zero-length segment

  if (world_mode) {
    const collision::ObstacleWorld& world = *space_.world;
    auto free = [&world, clearance](Vec2 a, Vec2 c) { return world.segmentFree(a, c, clearance); };
    if (options_.smooth) path = smoothPath(path, free);
    // The raster is conservative, so this holds unless the raster and the exact test disagree at a
    // tie; never hand out a path that the world rejects.
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (!free(path[i - 1], path[i])) {
        finish(r, PlanStatus::kNoPath,
               "grid path segment " + formatPoint(path[i - 1]) + " -> " + formatPoint(path[i]) +
                   " fails the exact clearance test",
               t0);
        return r;
      }
    }
  }
  r.path = std::move(path);
  r.length = pathLength(r.path);
  finish(r, PlanStatus::kExact, "", t0);
  return r;
}

// --- straight ------------------------------------------------------------------------------------

namespace {

class StraightPlanner : public Planner {
 public:
  explicit StraightPlanner(const PlanningSpace& space) : bounds_(space.bounds) {}
  PlanResult plan(const PlanRequest& req) override {
    const auto t0 = Clock::now();
    PlanResult r;
    if (!bounds_.contains(req.start)) {
      finish(r, PlanStatus::kInvalidStart, "start " + formatPoint(req.start) + " is outside the map bounds", t0);
      return r;
    }
    if (!bounds_.contains(req.goal)) {
      finish(r, PlanStatus::kInvalidGoal, "goal " + formatPoint(req.goal) + " is outside the map bounds", t0);
      return r;
    }
    r.path = {req.start, req.goal};
    r.length = pathLength(r.path);
    finish(r, PlanStatus::kExact, "", t0);
    return r;
  }
  void clear() override {}

 private:
  core::Bounds bounds_;
};

}  // namespace

std::vector<ParamSpec> gridPlannerParams() {
  return {
      {"resolution",
       ParamKind::kReal,
       "0.5",
       1e-4,
       1e6,
       {},
       "cell side in metres (world maps only): finer finds narrower gaps and shorter paths, costs more cells",
       "m"},
      {"connectivity",
       ParamKind::kEnum,
       "8",
       0,
       0,
       {"4", "8"},
       "neighbours per cell: 8 gives shorter, straighter paths; 4 only axis moves",
       ""},
      {"corner_cutting",
       ParamKind::kBool,
       "false",
       0,
       0,
       {},
       "allow a diagonal move past a blocked orthogonal neighbour (false = MovingAI rule, safer paths)",
       ""},
      {"smooth",
       ParamKind::kBool,
       "true",
       0,
       0,
       {},
       "line-of-sight shortcutting after the search: shorter, fewer waypoints; false keeps the exact grid optimum",
       ""},
      {"max_cells",
       ParamKind::kInt,
       "16777216",
       1,
       1e9,
       {},
       "refuse grids with more cells than this (memory ~14 bytes per cell: raster + search arrays)",
       "cells"},
  };
}

GridAStarPlannerOptions gridPlannerOptions(const Params& p) {
  GridAStarPlannerOptions o;
  o.resolution = p.real("resolution");
  o.connectivity = static_cast<int>(p.integer("connectivity"));
  o.corner_cutting = p.boolean("corner_cutting");
  o.smooth = p.boolean("smooth");
  o.max_cells = p.integer("max_cells");
  return o;
}

void registerGridAStarPlanner(PlannerRegistry& registry) {
  PlannerType t;
  t.type = "grid_astar";
  t.description = "A* on an occupancy grid (paper eqs. 19-21), Euclidean g and h, then line-of-sight smoothing";
  t.capabilities.deterministic = true;
  t.params = gridPlannerParams();
  t.factory = [](const PlanningSpace& space, const Params& p) -> std::unique_ptr<Planner> {
    return std::make_unique<GridAStarPlanner>(space, gridPlannerOptions(p));
  };
  registry.add(std::move(t));
}

void registerStraightPlanner(PlannerRegistry& registry) {
  PlannerType t;
  t.type = "straight";
  t.description = "the straight segment start -> goal, ignoring obstacles (the no-global-planner baseline)";
  t.capabilities.deterministic = true;
  t.factory = [](const PlanningSpace& space, const Params&) -> std::unique_ptr<Planner> {
    return std::make_unique<StraightPlanner>(space);
  };
  registry.add(std::move(t));
}

}  // namespace swarmform::planners
