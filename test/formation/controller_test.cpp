// The controllers: eqs. 14, 15-16, 17 (with its guard), 18, the shape-assembly terms, the registry,
// and a small closed-loop run that must form a shape without any body overlap.
#include "formation/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "collision/obstacle.h"
#include "collision/world.h"
#include "formation/controller_internal.h"
#include "formation/shape_raster.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

sf::ShapeRaster raster(int w, int h, std::vector<std::uint8_t> black) {
  sf::ShapeRaster r;
  r.width = w;
  r.height = h;
  r.black = std::move(black);
  return r;
}

sf::Neighbours bruteForce(const std::vector<Vec2>& p, double r) {
  sf::Neighbours g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && (p[i] - p[j]).squaredNorm() < r * r) g.index.push_back(static_cast<std::uint32_t>(j));
    g.offset.push_back(static_cast<std::uint32_t>(g.index.size()));
  }
  return g;
}

// A snapshot with every agent's layer at `pose`, target `target`, reference velocity `ref`.
struct Snap {
  std::vector<Vec2> pos, vel, target, refv;
  std::vector<sf::Pose> pose;
  sf::Neighbours nb;
  sf::SwarmView view(double r_sense, const swarmform::collision::ObstacleWorld* world = nullptr) {
    nb = bruteForce(pos, r_sense);
    sf::SwarmView v;
    v.position = pos, v.velocity = vel, v.target = target, v.layer_pose = pose, v.reference_velocity = refv;
    v.sensed = &nb;
    v.world = world;
    return v;
  }
};

Snap snap(std::vector<Vec2> pos, Vec2 target = {}, Vec2 refv = {}, sf::Pose pose = {}) {
  Snap s;
  s.pos = pos;
  s.vel.assign(pos.size(), {});
  s.target.assign(pos.size(), target);
  s.refv.assign(pos.size(), refv);
  s.pose.assign(pos.size(), pose);
  return s;
}

std::vector<Vec2> run(const sf::Controller& c, Snap& s, const sf::AgentParams& a,
                      const swarmform::collision::ObstacleWorld* world = nullptr) {
  std::vector<Vec2> out(s.pos.size());
  c.computeCommands(s.view(a.r_sense, world), 0, s.pos.size(), out);
  return out;
}

// Paper controller with only the named gains switched on.
std::unique_ptr<sf::Controller> paper(const sf::ShapeLayers& L, const sf::AgentParams& a, sf::Gains g) {
  return sf::makeController("paper", g, L, a);
}

// One black cell, K = 3, l = 1: 7 x 7 layer, black at local (0, 0), rings of delta 1/3, 2/3, 1.
const sf::ShapeLayers& dotLayers() {
  static const sf::ShapeLayers L = sf::ShapeLayers::withCellSide(raster(1, 1, {1}), 3, 1.0);
  return L;
}

}  // namespace

TEST(Registry, NamesGainsAndErrors) {
  const auto& types = sf::controllerTypes();
  // issue 12: the default is the path-guided controller; the literal law is "paper"
  ASSERT_EQ(types.size(), 3u);
  EXPECT_EQ(types[0].name, "guided");
  EXPECT_EQ(types[1].name, "paper");
  EXPECT_EQ(types[2].name, "shape_assembly");
  for (const auto& t : types) {
    EXPECT_FALSE(t.description.empty());
    for (const auto& g : t.params) EXPECT_FALSE(g.description.empty()) << g.name;
  }
  const sf::AgentParams a;
  auto c = sf::makeController("paper", {}, dotLayers(), a);
  EXPECT_EQ(c->name(), "paper");
  EXPECT_EQ(sf::makeController("shape_assembly", {{"c_e", 3}}, dotLayers(), a)->name(), "shape_assembly");
  try {
    sf::makeController("nope", {}, dotLayers(), a);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper, shape_assembly"), std::string::npos) << e.what();
  }
  try {
    sf::makeController("paper", {{"c9", 1}}, dotLayers(), a);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("c1, c2, c3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sf::makeController("paper", {{"c1", -1}}, dotLayers(), a), std::invalid_argument);
}

TEST(Eq14, EnteringMagnitudeAndDirection) {
  sf::AgentParams a;
  auto c = paper(dotLayers(), a, {{"c1", 4}, {"c2", 0}, {"c3", 0}});
  // Far outside the layer: delta = 1 -> |v| = c1 = 4 toward the target (100, 10) from (100, 0): +y.
  Snap s = snap({{100, 0}}, {100, 10});
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 0.0, 1e-12);
  EXPECT_NEAR(v[0].y, 4.0, 1e-12);
  // In the first gray ring (local (1, 0), delta 1/3): magnitude 4/3 toward the target (1, 3): +y.
  s = snap({{1, 0}}, {1, 3});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 0.0, 1e-12);
  EXPECT_NEAR(v[0].y, 4.0 / 3, 1e-6);
  // Second ring (local (-2, 1), delta 2/3) toward (1, 5): direction (3, 4)/5, magnitude 8/3.
  s = snap({{-2, 1}}, {1, 5});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 8.0 / 3 * 0.6, 1e-6);
  EXPECT_NEAR(v[0].y, 8.0 / 3 * 0.8, 1e-6);
  // On the black cell: switched off.
  s = snap({{0.2, -0.1}}, {10, 10});
  v = run(*c, s, a);
  EXPECT_EQ(v[0], Vec2(0, 0));
  // At the target: no direction, no NaN.
  s = snap({{50, 50}}, {50, 50});
  EXPECT_EQ(run(*c, s, a)[0], Vec2(0, 0));
}

TEST(Eq15And16, PheromoneTurnsExplorationAwayFromANeighbour) {
  // A 9 x 1 black strip, K = 1, l = 1 (everything off the strip is white). Agent at the strip's
  // centre (local (0, 0)), one neighbour at (-1, 0); r_avoid 1.5, lambda 1, window 3 m.
  // Pheromone at strip cell x: max(0, 1 - |x + 1| / 1.5): x=-2: 1/3, x=-1: 1, x=0: 1/3, others 0.
  // Weights w = 1 - delta' for x = -3..3: 1, 2/3, 0, 2/3, 1, 1, 1 (white cells weigh 0).
  // S = sum w x = -3 - 4/3 + 0 + 0 + 1 + 2 + 3 = 5/3 (points away from the neighbour, +x);
  // sum w |x| = 3 + 4/3 + 6 = 31/3, so the imbalance is 5/31 = 0.161.
  const auto L = sf::ShapeLayers::withCellSide(raster(9, 1, std::vector<std::uint8_t>(9, 1)), 1, 1.0);
  sf::AgentParams a;  // r_avoid 1.5, r_sense 2.5
  const sf::Gains base = {{"c1", 0}, {"c2", 2}, {"c3", 0}, {"lambda", 1}, {"window", 3}};
  {  // printed unit vector (exp_soft 0): |v| = c2 (1 - delta_i) = 2, along +x
    auto g = base;
    g["exp_soft"] = 0;
    Snap s = snap({{0, 0}, {-1, 0}});
    const auto v = run(*paper(L, a, g), s, a);
    EXPECT_NEAR(v[0].x, 2.0, 1e-9);
    EXPECT_NEAR(v[0].y, 0.0, 1e-9);
  }
  {  // exp_soft 1: the vector is c2 S / sum w |q - p| = 2 * 5/31, which checks every weight
    auto g = base;
    g["exp_soft"] = 1;
    Snap s = snap({{0, 0}, {-1, 0}});
    const auto v = run(*paper(L, a, g), s, a);
    EXPECT_NEAR(v[0].x, 2.0 * 5.0 / 31.0, 1e-6);
    EXPECT_NEAR(v[0].y, 0.0, 1e-9);
  }
  {  // without pheromone (lambda 0) the strip is symmetric: no exploration
    auto g = base;
    g["lambda"] = 0;
    Snap s = snap({{0, 0}, {-1, 0}});
    const auto v = run(*paper(L, a, g), s, a);
    EXPECT_NEAR(v[0].x, 0.0, 1e-9);
  }
  {  // alone: symmetric, the soft normalisation (default 0.05) keeps it still instead of a random unit
    Snap s = snap({{0, 0}});
    const auto v = run(*paper(L, a, base), s, a);
    EXPECT_NEAR(v[0].norm(), 0.0, 1e-9);
  }
  {  // rotated layer (heading pi/2, centred at (5, 5)): the same result, rotated to +y
    auto g = base;
    g["exp_soft"] = 0;
    const sf::Pose pose{{5, 5}, std::numbers::pi / 2};
    Snap s = snap({{5, 5}, {5, 4}}, {}, {}, pose);
    const auto v = run(*paper(L, a, g), s, a);
    EXPECT_NEAR(v[0].x, 0.0, 1e-9);
    EXPECT_NEAR(v[0].y, 2.0, 1e-9);
  }
}

TEST(Eq16, ExplorationScaledByOneMinusDelta) {
  // Dot layer: agent at local (2, 0) is in ring 2 (delta 2/3). Weighted cells in view: the centre
  // (w 1, at x - 2 = -2), ring 1 (w 2/3, x - 2 in [-2, -1]) and ring 2 (w 1/3, x - 2 in [-1, 0]); the
  // window is symmetric in y, so the sum points exactly along -x; magnitude c2 (1 - 2/3) = 2/3.
  sf::AgentParams a;
  auto c = paper(dotLayers(), a, {{"c1", 0}, {"c2", 2}, {"c3", 0}, {"exp_soft", 0}});
  Snap s = snap({{2, 0}});
  const auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -2.0 / 3, 1e-6);
  EXPECT_NEAR(v[0].y, 0.0, 1e-6);
}

TEST(Eq17, OneNeighbourMagnitudeAndGuard) {
  sf::AgentParams a;  // r_avoid 1.5
  auto c = paper(dotLayers(), a, {{"c1", 0}, {"c2", 0}, {"c3", 8}});
  // One neighbour at distance 1 on the -x side, far from the layer: c3 (r_avoid - d) = 8 * 0.5 = 4, +x.
  Snap s = snap({{100, 0}, {99, 0}});
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 4.0, 1e-12);
  EXPECT_NEAR(v[0].y, 0.0, 1e-12);
  EXPECT_NEAR(v[1].x, -4.0, 1e-12);
  // d = 0.6 at 45 degrees: c3 * 0.9 = 7.2 -> saturated at v_max = 5.
  s = snap({{100, 0}, {100 - 0.6 / std::sqrt(2.0), -0.6 / std::sqrt(2.0)}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].norm(), 5.0, 1e-12);
  EXPECT_NEAR(v[0].x, v[0].y, 1e-12);
  // Neighbour just outside r_avoid: nothing.
  s = snap({{100, 0}, {98.49, 0}});
  EXPECT_NEAR(run(*c, s, a)[0].norm(), 0.0, 1e-12);
  // Two neighbours at 90 degrees, distance 1 each: printed form sum (p-P)(r-d) / |sum (p-P)| =
  // 0.5 (1, 1) / sqrt(2): magnitude 8 * 0.5 = 4 along (1, 1)/sqrt(2) (|sum| >= max d: no guard).
  s = snap({{100, 0}, {99, 0}, {100, -1}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 4.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(v[0].y, 4.0 / std::sqrt(2.0), 1e-12);
  // Guard: symmetric neighbours at +-1: printed form 0/0; here 0.
  s = snap({{100, 0}, {99, 0}, {101, 0}});
  EXPECT_NEAR(run(*c, s, a)[0].norm(), 0.0, 1e-12);
  // Nearly symmetric (-1 and +1.001): printed = 8 (0.5 - 1.001 * 0.499) / 0.001 = 4.008 (explodes
  // as the gap closes); guarded denominator max(0.001, 1.001): 8 * 0.000501 / 1.001 = 0.004.
  s = snap({{100, 0}, {99, 0}, {101.001, 0}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 8 * (0.5 - 1.001 * 0.499) / 1.001, 1e-9);
  // Coincident agents are pushed apart deterministically (lower index to -x).
  s = snap({{100, 0}, {100, 0}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -5.0, 1e-9);  // 8 * 1.5 = 12, saturated
  EXPECT_NEAR(v[1].x, 5.0, 1e-9);
}

TEST(Eq17, ObstacleNearestPoint) {
  sf::AgentParams a;
  swarmform::collision::ObstacleWorld world;
  swarmform::collision::Obstacle o;
  o.type = "point";
  o.circles.push_back({{101, 0}, 0.0});  // point obstacle 1 m to the right
  world.add(o);
  auto c = paper(dotLayers(), a, {{"c1", 0}, {"c2", 0}, {"c3", 8}});
  Snap s = snap({{100, 0}});
  auto v = run(*c, s, a, &world);
  EXPECT_NEAR(v[0].x, -4.0, 1e-9);  // 8 * (1.5 - 1)
  EXPECT_NEAR(v[0].y, 0.0, 1e-9);
  // A disc obstacle of radius 0.5 centred 1.3 m below: boundary 0.8 m away -> 8 * 0.7 = 5.6 -> 5, +y.
  swarmform::collision::ObstacleWorld w2;
  swarmform::collision::Obstacle d;
  d.type = "circle";
  d.circles.push_back({{100, -1.3}, 0.5});
  w2.add(d);
  s = snap({{100, 0}});
  v = run(*paper(dotLayers(), a, {{"c1", 0}, {"c2", 0}, {"c3", 4}}), s, a, &w2);
  EXPECT_NEAR(v[0].x, 0.0, 1e-6);
  EXPECT_NEAR(v[0].y, 4 * 0.7, 1e-6);
}

TEST(Eq18, SumAndSaturation) {
  sf::AgentParams a;  // v_max 5
  // Entering (0, 4) far outside + avoidance 8 * 0.5 = 4 along +x: (4, 4), |.| = 5.657 -> 5 (1, 1)/sqrt 2.
  auto c = paper(dotLayers(), a, {{"c1", 4}, {"c2", 0}, {"c3", 8}});
  Snap s = snap({{100, 0}, {99, 0}}, {100, 10});
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(v[0].y, 5.0 / std::sqrt(2.0), 1e-12);
  // Below v_max: the plain sum. c1 = 2, c3 = 2: (1, 2), |.| = 2.236.
  c = paper(dotLayers(), a, {{"c1", 2}, {"c2", 0}, {"c3", 2}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 1.0, 1e-12);
  EXPECT_NEAR(v[0].y, 2.0, 1e-12);
  EXPECT_EQ(sf::saturate({3, 4}, 5), Vec2(3, 4));
  EXPECT_EQ(sf::saturate({6, 8}, 5), Vec2(3, 4));
}

TEST(ShapeAssembly, EnteringTowardTheNearestDarkerCell) {
  sf::AgentParams a;
  a.dt = 0.1;  // lag weight 0.1 * 0.1 / 0.01 = 1: v = u
  a.v_max = 100;
  auto c = sf::makeController("shape_assembly", {{"c_e", 3}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), a);
  // Local (2, 0): ring 2, xi = 2/3; the darker neighbour (orthogonal first) is (1, 0):
  // u = 3 * 2/3 * (-1, 0) + cdot = (-2, 0) + (0.5, 0.25).
  Snap s = snap({{2, 0}}, {}, {0.5, 0.25});
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -1.5, 1e-6);
  EXPECT_NEAR(v[0].y, 0.25, 1e-6);
  // Local (2, 2): ring 2; the only darker neighbour is the diagonal (1, 1): direction (-1, -1)/sqrt 2.
  s = snap({{2, 2}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -2.0 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(v[0].y, -2.0 / std::sqrt(2.0), 1e-6);
  // Outside the raster at (10, 0.2): heads for the nearest gray cell (2, 0): xi = 1 -> 3 unit((-8, -0.2)).
  s = snap({{10, 0.2}});
  v = run(*c, s, a);
  const Vec2 dir = Vec2{-8, -0.2}.normalized();
  EXPECT_NEAR(v[0].x, 3 * dir.x, 1e-6);
  EXPECT_NEAR(v[0].y, 3 * dir.y, 1e-6);
  // On the white border cell (3, 0) (delta 1): the nearest cell with delta < 1 is (2, 0).
  s = snap({{3, 0}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -3.0, 1e-6);
  // On black: only cdot.
  s = snap({{0, 0}}, {}, {1, 1});
  EXPECT_EQ(run(*c, s, a)[0], Vec2(1, 1));
}

TEST(ShapeAssembly, ExplorationWeightsAndOccupancy) {
  // A 3 x 1 black strip (x = -1, 0, 1), K = 1, l = 1, r_w = 2.5: phi(d) = (1 + cos(pi d / 2.5)) / 2.
  const auto L = sf::ShapeLayers::withCellSide(raster(3, 1, {1, 1, 1}), 1, 1.0);
  sf::AgentParams a;
  a.dt = 0.1;
  a.v_max = 100;
  auto c = sf::makeController("shape_assembly", {{"c_rep", 0}, {"c_align", 0}, {"c_e", 0}}, L, a);
  // Agent alone at (0.3, 0): q - p = -1.3, -0.3, 0.7; phi = 0.468605, 0.964888, 0.818712 (sum
  // 2.252205); rho - p = sum phi (q - p) / sum phi = -0.144549; rho_free = rho_all (no neighbour):
  // exploration = (5 + 15) * -0.144549 = -2.89098.
  Snap s = snap({{0.3, 0}});
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 20 * -0.1445491, 1e-4);
  EXPECT_NEAR(v[0].y, 0.0, 1e-9);
  // Agent at (0, 0), neighbour at (-1, 0): the neighbour occupies +-max(1, floor(0.75 / 1)) = 1 cell
  // around its cell: x = -2..0. rho_all - p = 0 by symmetry; the only free black cell is x = 1:
  // exploration = 15 * (1, 0).
  s = snap({{0, 0}, {-1, 0}});
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, 15.0, 1e-9);
  EXPECT_NEAR(v[0].y, 0.0, 1e-9);
}

TEST(ShapeAssembly, InteractionAndLag) {
  sf::AgentParams a;
  a.dt = 0.1;
  a.v_max = 100;
  auto c = sf::makeController("shape_assembly", {{"c_e", 0}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), a);
  // Neighbour at distance 1 (+x) moving at (1, 0): repulsion 25 (1.5 / 1 - 1) (-1, 0) = (-12.5, 0),
  // alignment mean(v_j - v_i) = (1, 0): u = (-11.5, 0).
  Snap s = snap({{100, 0}, {101, 0}});
  s.vel[1] = {1, 0};
  auto v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -11.5, 1e-9);
  EXPECT_NEAR(v[0].y, 0.0, 1e-9);
  // Lag at dt = 0.01: v = 0.1 u + 0.9 v_i with v_i = (0, 2).
  a.dt = 0.01;
  c = sf::makeController("shape_assembly", {{"c_e", 0}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), a);
  s.vel[0] = {0, 2};
  v = run(*c, s, a);
  // u = (-12.5, 0) + mean((1, 0) - (0, 2)) = (-11.5, -2); v = 0.1 u + 0.9 (0, 2) = (-1.15, 1.6)
  EXPECT_NEAR(v[0].x, -1.15, 1e-9);
  EXPECT_NEAR(v[0].y, 1.6, 1e-9);
  // Saturation before the lag: u of magnitude > v_max is cut to v_max.
  a.v_max = 5;
  c = sf::makeController("shape_assembly", {{"c_e", 0}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), a);
  s.vel[0] = {0, 0};
  s.vel[1] = {0, 0};
  v = run(*c, s, a);
  EXPECT_NEAR(v[0].x, -0.5, 1e-9);  // 0.1 * 5
  // Obstacle point 1 m to the right: the same repulsion as an agent.
  swarmform::collision::ObstacleWorld world;
  swarmform::collision::Obstacle o;
  o.circles.push_back({{101, 0}, 0.0});
  world.add(o);
  a.dt = 0.1;
  a.v_max = 100;
  c = sf::makeController("shape_assembly", {{"c_e", 0}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), a);
  Snap one = snap({{100, 0}});
  v = run(*c, one, a, &world);
  EXPECT_NEAR(v[0].x, -12.5, 1e-9);
}

TEST(Controllers, ViewErrorsAndRanges) {
  sf::AgentParams a;
  auto c = sf::makeController("paper", {}, dotLayers(), a);
  Snap s = snap({{0, 0}, {5, 5}});
  std::vector<Vec2> out(2);
  auto view = s.view(a.r_sense);
  EXPECT_THROW(c->computeCommands(view, 0, 3, out), std::invalid_argument);
  std::vector<Vec2> small(1);
  EXPECT_THROW(c->computeCommands(view, 0, 2, small), std::invalid_argument);
  // Disjoint ranges give the same as one call.
  std::vector<Vec2> all(2), part(2);
  c->computeCommands(view, 0, 2, all);
  c->computeCommands(view, 1, 2, part);
  c->computeCommands(view, 0, 1, part);
  EXPECT_EQ(all, part);
}

namespace {

// Closed loop without obstacles: agents start in a 6 x 5 block 12 m from a disc-like shape, the
// layer sits at the origin, the target is the origin. Returns the minimum distance seen and the
// final fraction of agents on black-or-first-ring cells.
struct LoopResult {
  double min_sep = 1e9;
  double entering = 0;
};

LoopResult closedLoop(const std::string& name, const sf::Gains& g, int steps) {
  // A disc of radius 3.2 m in cells of 0.25 m... let eq. 3 set l: 30 agents, r_avoid 1.5.
  std::vector<Vec2> ring;
  for (int k = 0; k < 48; ++k)
    ring.push_back({std::cos(2 * std::numbers::pi * k / 48), std::sin(2 * std::numbers::pi * k / 48)});
  const sf::ShapeRaster r = sf::rasterizePolygon({ring}, 2.0 / 16);
  sf::AgentParams a;
  const int n = 30;
  const sf::ShapeLayers L(r, 30, n, a.r_avoid);
  auto c = sf::makeController(name, g, L, a);
  Snap s = snap({});
  for (int i = 0; i < n; ++i) s.pos.push_back({-12.0 + (i % 6) * 1.0, -12.0 + (i / 6) * 1.0});
  s.vel.assign(n, {});
  s.target.assign(n, {});
  s.refv.assign(n, {});
  s.pose.assign(n, {});
  std::vector<Vec2> out(n);
  LoopResult res;
  for (int k = 0; k < steps; ++k) {
    c->computeCommands(s.view(a.r_sense), 0, n, out);
    for (int i = 0; i < n; ++i) s.pos[i] += out[i] * a.dt, s.vel[i] = out[i];
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) res.min_sep = std::min(res.min_sep, distance(s.pos[i], s.pos[j]));
  }
  int in = 0;
  for (int i = 0; i < n; ++i) in += L.deltaAt({}, s.pos[i]) <= 1.0f / L.levels() + 1e-6f;
  res.entering = static_cast<double>(in) / n;
  return res;
}

}  // namespace

TEST(ClosedLoop, PaperDefaultsFormWithoutOverlap) {
  const LoopResult r = closedLoop("paper", {}, 1500);
  EXPECT_GT(r.min_sep, 2 * sf::AgentParams{}.body_radius);
  EXPECT_GE(r.entering, 0.9);
}

TEST(ClosedLoop, ShapeAssemblyDefaultsFormWithoutOverlap) {
  const LoopResult r = closedLoop("shape_assembly", {}, 1500);
  EXPECT_GT(r.min_sep, 2 * sf::AgentParams{}.body_radius);
  EXPECT_GE(r.entering, 0.9);
}

namespace {

struct Clearances {
  double agents = 1e9;     // minimum centre distance
  double obstacles = 1e9;  // minimum signed distance centre -> obstacle
};

// Runs `steps` steps of a controller on free agents (layer far away at (1000, 1000)), each agent
// heading to its own target; brute-force neighbours; returns the minimum clearances seen.
Clearances crowdLoop(const std::string& name, const sf::Gains& g, std::vector<Vec2> pos, std::vector<Vec2> targets,
                     const swarmform::collision::ObstacleWorld* world, int steps) {
  sf::AgentParams a;
  auto c = sf::makeController(name, g, dotLayers(), a);
  Snap s = snap(pos, {}, {}, sf::Pose{{1000, 1000}, 0});
  s.target = targets;
  std::vector<Vec2> out(pos.size());
  Clearances cl;
  for (int k = 0; k < steps; ++k) {
    c->computeCommands(s.view(a.r_sense, world), 0, pos.size(), out);
    for (std::size_t i = 0; i < pos.size(); ++i) {
      s.pos[i] += out[i] * a.dt, s.vel[i] = out[i];
      // the shape-assembly law moves toward its eta and reference velocity: give it the target as cdot
      s.refv[i] = (targets[i] - s.pos[i]).normalized() * 3.0;
    }
    for (std::size_t i = 0; i < pos.size(); ++i) {
      for (std::size_t j = i + 1; j < pos.size(); ++j) cl.agents = std::min(cl.agents, distance(s.pos[i], s.pos[j]));
      if (world) cl.obstacles = std::min(cl.obstacles, world->nearest(s.pos[i]).distance);
    }
  }
  return cl;
}

}  // namespace

TEST(Safety, FilterProjectsAndGuarantees) {
  // One constraint v . (1, 0) <= 1: (3, 2) -> (1, 2) (sideways motion kept).
  std::vector<sf::detail::SafetyConstraint> cs = {{{1, 0}, 1.0}};
  EXPECT_EQ(sf::detail::safetyFilter({3, 2}, cs), Vec2(1, 2));
  EXPECT_EQ(sf::detail::safetyFilter({0.5, 2}, cs), Vec2(0.5, 2));
  // A corner: v . (1, 0) <= 0 and v . (0, 1) <= 0 from (2, 3) -> (0, 0).
  cs = {{{1, 0}, 0.0}, {{0, 1}, 0.0}};
  const Vec2 v = sf::detail::safetyFilter({2, 3}, cs);
  EXPECT_LE(v.x, 1e-12);
  EXPECT_LE(v.y, 1e-12);
  // A narrow wedge that cyclic projection alone would not settle in 3 passes: the result still
  // satisfies every constraint.
  const double t = 0.05;
  cs = {{{std::cos(t), std::sin(t)}, 0.0}, {{std::cos(t), -std::sin(t)}, 0.0}};
  const Vec2 w = sf::detail::safetyFilter({5, 0.3}, cs);
  for (const auto& c : cs) EXPECT_LE(w.dot(c.n), c.b + 1e-12);
}

TEST(Safety, AgentBetweenObstacleAndNeighbour) {
  // Agent 0 sits between a point obstacle (x = 0) and agent 1; both are pulled toward a target
  // beyond the obstacle. The printed eq. 17 weighs each point by d (r_avoid - d), which vanishes
  // as d -> 0, so the agent behind pushes agent 0 into the obstacle; the safety filter prevents it.
  swarmform::collision::ObstacleWorld world;
  swarmform::collision::Obstacle o;
  o.circles.push_back({{0, 0}, 0.0});
  world.add(o);
  const std::vector<Vec2> pos = {{-1.0, 0.0}, {-1.6, 0.0}}, tgt = {{5, 0}, {5, 0}};
  const Clearances bare = crowdLoop("paper", {{"safety", 0}}, pos, tgt, &world, 300);
  EXPECT_LT(bare.obstacles, sf::AgentParams{}.body_radius) << "the bare law is expected to fail here";
  for (const char* name : {"paper", "shape_assembly"}) {
    const Clearances cl = crowdLoop(name, {}, pos, tgt, &world, 300);
    EXPECT_GT(cl.obstacles, sf::AgentParams{}.body_radius) << name;
    EXPECT_GT(cl.agents, 2 * sf::AgentParams{}.body_radius) << name;
  }
}

TEST(Safety, HeadOnCrossingAndDenseStart) {
  // Two groups of 12 swap sides head-on; then 40 agents packed at 0.45 m spacing converge on one
  // point. No two bodies (r = 0.2) may overlap at any step.
  std::vector<Vec2> pos, tgt;
  for (int i = 0; i < 12; ++i) {
    pos.push_back({-6.0, -5.5 + i * 1.0});
    tgt.push_back({6.0, -5.5 + i * 1.0});
    pos.push_back({6.0, -5.5 + i * 1.0 + 0.3});
    tgt.push_back({-6.0, -5.5 + i * 1.0 + 0.3});
  }
  std::vector<Vec2> dense, centre;
  for (int i = 0; i < 40; ++i) dense.push_back({(i % 8) * 0.45, (i / 8) * 0.45}), centre.push_back({20, 1});
  for (const char* name : {"paper", "shape_assembly"}) {
    EXPECT_GT(crowdLoop(name, {}, pos, tgt, nullptr, 600).agents, 0.4) << name;
    EXPECT_GT(crowdLoop(name, {}, dense, centre, nullptr, 600).agents, 0.4) << name;
  }
}

// Moving obstacles (issue 14): the avoidance shared by the laws escapes an obstacle that closes in,
// and the safety filter bounds the closing speed relative to the obstacle.
TEST(MovingObstacleAvoidance, EscapeVelocityAndRelativeSafetyBound) {
  namespace col = swarmform::collision;
  auto cart = [](Vec2 centre, Vec2 velocity) {
    col::Obstacle o;
    o.circles.push_back({centre, 0.5});
    if (velocity != Vec2{}) {
      o.motion.kind = col::Motion::Kind::kVelocity;
      o.motion.velocity = velocity;
    }
    return o;
  };
  sf::AgentParams a;
  a.body_radius = 0.2, a.r_avoid = 1.5, a.v_max = 5.0, a.dt = 0.01;
  const sf::detail::ContactRanges r = sf::detail::contactRanges(a, true, 0.02);
  const std::vector<Vec2> pos{{0, 0}}, vel{{0, 0}};
  sf::Neighbours nb;
  nb.offset = {0, 0};
  auto visit = [&](const col::ObstacleWorld& w, std::vector<sf::detail::SafetyConstraint>& cs) {
    sf::SwarmView view;
    view.position = pos;
    view.velocity = vel;
    view.sensed = &nb;
    view.world = &w;
    std::vector<col::NearestPoint> scratch;
    return sf::detail::visitContacts(
        view, 0, nb.of(0), r, scratch, cs, [](Vec2, double, double) {}, [](Vec2, double) {});
  };
  std::vector<sf::detail::SafetyConstraint> cs;
  // A disc whose surface is 0.5 m to the right (centre (1, 0)), driving left at 1 m/s: the escape
  // is dir * closing = (-1, 0) * ((-1, 0) . (-1, 0)) = (-1, 0). Static, it is exactly zero.
  col::ObstacleWorld moving, still;
  moving.add(cart({1, 0}, {-1, 0}));
  still.add(cart({1, 0}, {}));
  EXPECT_EQ(visit(moving, cs), Vec2(-1, 0));
  EXPECT_EQ(visit(still, cs), Vec2(0, 0));
  // Driving away (+x) it does not push the agent.
  col::ObstacleWorld leaving;
  leaving.add(cart({1, 0}, {1, 0}));
  EXPECT_EQ(visit(leaving, cs), Vec2(0, 0));
  // Surface 0.23 m away, closing at 2 m/s: b = (0.23 - 0.22) / 0.01 - 2 = -1, so the filter turns a
  // standing agent into one that backs off at 1 m/s; static, b = 1 and standing still is allowed.
  col::ObstacleWorld close_moving, close_still;
  close_moving.add(cart({0.73, 0}, {-2, 0}));
  close_still.add(cart({0.73, 0}, {}));
  visit(close_moving, cs);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].b, -1.0, 1e-9);
  const Vec2 v = sf::detail::safetyFilter({0, 0}, cs);
  EXPECT_NEAR(v.x, -1.0, 1e-9);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
  visit(close_still, cs);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].b, 1.0, 1e-9);
  EXPECT_EQ(sf::detail::safetyFilter({0, 0}, cs), Vec2(0, 0));
}
