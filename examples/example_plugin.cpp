// Example run-time planner plugin (docs/plugins.md): registers "example_visibility", a visibility-graph
// planner over the corners of the obstacles' bounding boxes, inflated by the clearance, searched with
// A* and exact edge checks (ObstacleWorld::segmentFree). Deterministic (no randomness), not optimal in
// general (the true shortest path bends around obstacle boundaries, not box corners), and only for
// obstacle worlds (PlanningSpace::world), not for grids.
//
// Built as a MODULE library that does NOT link the swarmform libraries: the symbols it uses
// (PlannerRegistry::add, Params getters, ObstacleWorld queries, pathLength) resolve against the host
// executable, which exports them. Load it with `swarmform ... --plugin build/examples/libexample_plugin.so`.
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "collision/world.h"
#include "planners/planner.h"
#include "planners/registry.h"

namespace {

using swarmform::core::Bounds;
using swarmform::collision::ObstacleWorld;
using swarmform::planners::Params;
using swarmform::planners::PlannerRegistry;
using swarmform::planners::PlannerType;
using swarmform::planners::PlanningSpace;
using swarmform::planners::PlanRequest;
using swarmform::planners::PlanResult;
using swarmform::planners::PlanStatus;
using swarmform::planners::Vec2;

class VisibilityPlanner : public swarmform::planners::Planner {
 public:
  VisibilityPlanner(const PlanningSpace& space, double margin, long max_nodes)
      : world_(space.world), bounds_(space.bounds), margin_(margin), max_nodes_(max_nodes) {}

  PlanResult plan(const PlanRequest& req) override {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    PlanResult result;
    auto done = [&](PlanStatus s, std::string msg) {
      result.status = s;
      result.message = std::move(msg);
      result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
      return result;
    };
    auto free_point = [&](Vec2 p) { return bounds_.contains(p) && world_->discFree(p, req.clearance); };
    if (!free_point(req.start))
      return done(PlanStatus::kInvalidStart, "start outside the map or too close to an obstacle");
    if (!free_point(req.goal))
      return done(PlanStatus::kInvalidGoal, "goal outside the map or too close to an obstacle");

    // Nodes: start, goal, then the free corners of every obstacle's box grown by clearance + margin.
    std::vector<Vec2> nodes{req.start, req.goal};
    const double grow = req.clearance + margin_;
    for (const auto& o : world_->obstacles()) {
      Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
      auto extend = [&](Vec2 p, double r) {
        b.min_x = std::min(b.min_x, p.x - r);
        b.min_y = std::min(b.min_y, p.y - r);
        b.max_x = std::max(b.max_x, p.x + r);
        b.max_y = std::max(b.max_y, p.y + r);
      };
      for (const auto& c : o.circles) extend(c.center, c.radius);
      for (const auto& piece : o.convex_pieces)
        for (const Vec2& v : piece.vertices) extend(v, 0.0);
      if (!(b.max_x >= b.min_x)) continue;
      for (Vec2 corner : {Vec2{b.min_x - grow, b.min_y - grow}, Vec2{b.max_x + grow, b.min_y - grow},
                          Vec2{b.max_x + grow, b.max_y + grow}, Vec2{b.min_x - grow, b.max_y + grow}})
        if (free_point(corner)) nodes.push_back(corner);
      if (static_cast<long>(nodes.size()) > max_nodes_)
        return done(PlanStatus::kNoPath, "more than max_nodes visibility nodes");
    }

    // A* from node 0 to node 1; edges are checked lazily when their tail is expanded.
    const std::size_t n = nodes.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> g(n, inf);
    std::vector<std::size_t> parent(n, n);
    std::vector<bool> closed(n, false);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[0] = 0.0;
    open.push({distance(nodes[0], nodes[1]), 0});
    while (!open.empty()) {
      if (req.cancel != nullptr && req.cancel->load()) return done(PlanStatus::kCancelled, "cancelled");
      if (std::chrono::duration<double>(Clock::now() - t0).count() > req.time_budget_s)
        return done(PlanStatus::kTimeout, "time budget spent");
      const std::size_t u = open.top().second;
      open.pop();
      if (closed[u]) continue;
      closed[u] = true;
      ++result.expansions;
      if (u == 1) break;
      for (std::size_t v = 0; v < n; ++v) {
        if (closed[v] || v == u) continue;
        const double cand = g[u] + distance(nodes[u], nodes[v]);
        if (cand >= g[v] || !world_->segmentFree(nodes[u], nodes[v], req.clearance)) continue;
        g[v] = cand;
        parent[v] = u;
        open.push({cand + distance(nodes[v], nodes[1]), v});
      }
    }
    if (!closed[1]) return done(PlanStatus::kNoPath, "the goal is not reachable through the visibility graph");
    for (std::size_t v = 1; v != n; v = parent[v]) result.path.insert(result.path.begin(), nodes[v]);
    result.length = swarmform::planners::pathLength(result.path);
    return done(PlanStatus::kExact, "");
  }

  void clear() override {}  // nothing is cached between plans

 private:
  const ObstacleWorld* world_;
  Bounds bounds_;
  double margin_;
  long max_nodes_;
};

}  // namespace

extern "C" int swarmform_register_planners(PlannerRegistry* registry) {
  PlannerType t;
  t.type = "example_visibility";
  t.description = "example plugin: A* over the visibility graph of the obstacles' grown bounding-box corners";
  t.capabilities.optimizing = false;
  t.capabilities.anytime = false;
  t.capabilities.deterministic = true;
  swarmform::planners::ParamSpec margin;
  margin.name = "margin";
  margin.kind = swarmform::planners::ParamKind::kReal;
  margin.default_value = "0.05";
  margin.min = 0.0;
  margin.max = 100.0;
  margin.description = "extra distance (m) beyond the clearance at which corners are placed: larger is safer, longer";
  swarmform::planners::ParamSpec max_nodes;
  max_nodes.name = "max_nodes";
  max_nodes.kind = swarmform::planners::ParamKind::kInt;
  max_nodes.default_value = "2000";
  max_nodes.min = 2;
  max_nodes.max = 100000;
  max_nodes.description = "graph size limit (the search is O(nodes^2) segment checks)";
  t.params = {margin, max_nodes};
  t.factory = [](const PlanningSpace& space, const Params& p) -> std::unique_ptr<swarmform::planners::Planner> {
    if (space.world == nullptr)
      throw std::invalid_argument("example_visibility needs an obstacle world (grids are not supported)");
    return std::make_unique<VisibilityPlanner>(space, p.real("margin"), p.integer("max_nodes"));
  };
  registry->add(std::move(t));
  return 0;
}
