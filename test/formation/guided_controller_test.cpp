// The guided controller (the default): each term with a hand-checked value, and the sliding rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "collision/world.h"
#include "formation/controller.h"
#include "formation/controller_internal.h"
#include "formation/shape_raster.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

// One black cell, K = 3, l = 1: a 7 x 7 layer centred at the origin, black at local (0, 0), rings of
// delta 1/3, 2/3, 1 at chessboard distance 1, 2, 3 cells; band K l = 3 m.
const sf::ShapeLayers& dotLayers() {
  static const sf::ShapeLayers L = [] {
    sf::ShapeRaster r;
    r.width = 1, r.height = 1, r.black = {1};
    return sf::ShapeLayers::withCellSide(r, 3, 1.0);
  }();
  return L;
}

struct Snap {
  std::vector<Vec2> pos, vel, target, path_target, refv;
  std::vector<sf::Pose> pose;
  sf::Neighbours nb;
};

// Agents at `pos` (layer at the origin), each agent's path target `pt` (own position when empty),
// velocities `vel` and reference-velocity estimates `refv` (zero when empty).
std::vector<Vec2> runWith(const sf::Controller& c, std::vector<Vec2> pos, std::vector<Vec2> pt, std::vector<Vec2> vel,
                          std::vector<Vec2> refv, double r_sense = 2.5,
                          const swarmform::collision::ObstacleWorld* world = nullptr) {
  Snap s;
  s.pos = pos;
  s.vel = vel.empty() ? std::vector<Vec2>(pos.size()) : vel;
  s.target = pos;
  s.path_target = pt.empty() ? pos : pt;
  s.refv = refv.empty() ? std::vector<Vec2>(pos.size()) : refv;
  s.pose.assign(pos.size(), sf::Pose{});
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (std::size_t j = 0; j < pos.size(); ++j)
      if (j != i && (pos[i] - pos[j]).squaredNorm() < r_sense * r_sense) s.nb.index.push_back(static_cast<std::uint32_t>(j));
    s.nb.offset.push_back(static_cast<std::uint32_t>(s.nb.index.size()));
  }
  sf::SwarmView v;
  v.position = s.pos, v.velocity = s.vel, v.target = s.target, v.path_target = s.path_target;
  v.layer_pose = s.pose, v.reference_velocity = s.refv, v.sensed = &s.nb;
  v.world = world;
  std::vector<Vec2> out(pos.size());
  c.computeCommands(v, 0, pos.size(), out);
  return out;
}

std::vector<Vec2> run(const sf::Controller& c, std::vector<Vec2> pos, std::vector<Vec2> pt, double r_sense = 2.5,
                      const swarmform::collision::ObstacleWorld* world = nullptr) {
  return runWith(c, std::move(pos), std::move(pt), {}, {}, r_sense, world);
}

sf::AgentParams fast() {
  sf::AgentParams a;
  a.v_max = 100.0;  // no saturation in the hand-checked sums
  return a;
}

// Only the named terms: everything else switched off, lag 1 (the command is the law itself).
sf::Gains only(sf::Gains g) {
  // c_obst 0 = c_rep; rep_band 1.5 = r_avoid (the shorter default range in the band is tested on its own).
  sf::Gains base{{"c1", 0},     {"k_enter", 0}, {"c_all", 0},      {"c_free", 0},   {"c_rep", 0},
                 {"c_obst", 0}, {"c_align", 0}, {"rep_band", 1.5}, {"lag", 1}};
  for (const auto& [k, v] : g) base[k] = v;
  return base;
}

TEST(GuidedController, IsTheDefaultAndReadsThePathTarget) {
  EXPECT_EQ(sf::defaultControllerName(), "guided");
  const auto c = sf::makeController("guided", {}, dotLayers(), sf::AgentParams{});
  EXPECT_TRUE(c->usesPathTarget());
  EXPECT_FALSE(sf::makeController("paper", {}, dotLayers(), sf::AgentParams{})->usesPathTarget());
}

TEST(GuidedController, EnteringOutsideTheBandHeadsForThePathTargetAtC1) {
  // Agent at (100, 0), far outside the 7 x 7 layer (xi = 1); path target (110, 0): c1 (1, 0) = (5, 0).
  const auto c = sf::makeController("guided", only({{"c1", 5}}), dotLayers(), fast());
  const auto out = run(*c, {{100, 0}}, {{110, 0}});
  EXPECT_NEAR(out[0].x, 5.0, 1e-12);
  EXPECT_NEAR(out[0].y, 0.0, 1e-12);
  // With the default lag 0.1 from rest: v = 0.1 u = (0.5, 0).
  const auto lagged = sf::makeController("guided", {{"k_enter", 0}, {"c_all", 0}, {"c_free", 0}}, dotLayers(), fast());
  EXPECT_NEAR(run(*lagged, {{100, 0}}, {{110, 0}})[0].x, 0.5, 1e-12);
}

TEST(GuidedController, EnteringInTheBandScalesWithTheChessboardDistanceInMetres) {
  // Agent at local (2, 0): delta 2/3; band K l = 3 m, so speed min(c1, k_enter 3 (2/3)) = 2 k_enter.
  // eta is the darker orthogonal neighbour at (1, 0): direction (-1, 0). k_enter 1 -> (-2, 0).
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  const auto out = run(*c, {{2, 0}}, {{50, 50}});  // the path target is ignored inside the band
  EXPECT_NEAR(out[0].x, -2.0, 1e-6);  // delta is stored as float: 2/3 to ~6e-8
  EXPECT_NEAR(out[0].y, 0.0, 1e-12);
  // c1 caps it: k_enter 10 -> min(5, 20) = 5.
  const auto capped = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 10}}), dotLayers(), fast());
  EXPECT_NEAR(run(*capped, {{2, 0}}, {})[0].x, -5.0, 1e-12);
}

TEST(GuidedController, InTheBandThePathLeadsWhileItsTargetIsDarker) {
  // Agent at (2, 0) (delta 2/3), path target (1, 1) (delta 1/3 < 2/3): toward it, not toward eta, at
  // the band speed 2: 2 (-1, 1) / sqrt 2 = (-1.414..., 1.414...).
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  const auto out = run(*c, {{2, 0}}, {{1, 1}});
  EXPECT_NEAR(out[0].x, -std::sqrt(2.0), 1e-6);  // float delta
  EXPECT_NEAR(out[0].y, std::sqrt(2.0), 1e-6);
  // c1 caps that speed too: k_enter 10 -> min(5, 10 x 3 x 2/3 = 20) = 5, 5 (-1, 1) / sqrt 2.
  const auto capped = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 10}}), dotLayers(), fast());
  const Vec2 v = run(*capped, {{2, 0}}, {{1, 1}})[0];
  EXPECT_NEAR(v.x, -5.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(v.y, 5.0 / std::sqrt(2.0), 1e-9);
}

TEST(GuidedController, InTheBandABlockedWayToTheGoalFollowsTheFieldWithoutAnObstacleInRange) {
  // Issue 29, trap_concave: an agent at (2, 0) (delta 2/3, band speed 2, eta at (1, 0)) with no obstacle
  // in range. Guide (0, 1) and the way to the goal blocked on the map: it follows the guide at the band
  // speed, (0, 2), not its own pull (-2, 0) -- the rows of a group behind the row in contact would
  // otherwise press that row into the trap. Not blocked: its own pull, as without a field.
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  auto guided = [&](std::uint8_t blocked, Vec2 at) {
    const std::vector<Vec2> pos{at}, pt{at}, vel(1), refv(1), guide{{0, 1}};
    const std::vector<std::uint8_t> flag{blocked};
    const std::vector<sf::Pose> pose(1);
    sf::Neighbours nb;
    nb.offset = {0, 0};
    sf::SwarmView v;
    v.position = pos, v.velocity = vel, v.target = pos, v.path_target = pt;
    v.layer_pose = pose, v.reference_velocity = refv, v.sensed = &nb;
    v.guide = guide, v.guide_blocked = flag;
    std::vector<Vec2> out(1);
    c->computeCommands(v, 0, 1, out);
    return out[0];
  };
  const Vec2 b = guided(1, {2, 0});
  EXPECT_NEAR(b.x, 0.0, 1e-12);
  EXPECT_NEAR(b.y, 2.0, 1e-6);  // float delta
  const Vec2 free = guided(0, {2, 0});
  EXPECT_NEAR(free.x, -2.0, 1e-6);
  EXPECT_NEAR(free.y, 0.0, 1e-12);
  // Outside the band (xi = 1, at (100, 0), path target itself: no pull) the flag alone changes nothing.
  const Vec2 out = guided(1, {100, 0});
  EXPECT_NEAR(out.x, 0.0, 1e-12);
  EXPECT_NEAR(out.y, 0.0, 1e-12);
}

TEST(GuidedController, ExplorationPullsTowardTheWeightedMeanOfFreeBlackCells) {
  // Agent at local (2, 0); the only black cell is at (0, 0), 2 m away (< r_w = 2.5): rho - p = (-2, 0)
  // whatever its weight. c_all 5 -> (-10, 0); c_free 15 adds (-30, 0) while the cell is free.
  const auto all = sf::makeController("guided", only({{"c_all", 5}}), dotLayers(), fast());
  EXPECT_NEAR(run(*all, {{2, 0}}, {})[0].x, -10.0, 1e-9);
  const auto both = sf::makeController("guided", only({{"c_all", 5}, {"c_free", 15}}), dotLayers(), fast());
  EXPECT_NEAR(run(*both, {{2, 0}}, {})[0].x, -40.0, 1e-9);
  // A neighbour on the black cell occupies it (1 cell each side at l = 1: max(1, round(0.6 - 0.5))):
  // the free mean is empty, only c_all remains: (-10, 0). The neighbour itself sits on its cell: 0.
  const auto out = run(*both, {{2, 0}, {0, 0}}, {});
  EXPECT_NEAR(out[0].x, -10.0, 1e-9);
  EXPECT_NEAR(out[0].y, 0.0, 1e-9);
  EXPECT_NEAR(out[1].norm(), 0.0, 1e-9);
}

TEST(GuidedController, InTheBandThePathLeadsWhenTheGradientPointsIntoObstacles) {
  // Agent at local (2, 0): delta 2/3, band speed min(5, 1 x 3 m x 2/3) = 2. Its darker neighbour is
  // cell (1, 0), straight toward -x; the path target (2, 3) lies in a white cell (delta 1, not
  // darker), so without obstacles the law takes the gradient: (-2, 0).
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  EXPECT_NEAR(run(*c, {{2, 0}}, {{2, 3}})[0].x, -2.0, 1e-6);
  // A point obstacle at (1, 0), 1 m away (< r_avoid 1.5), between the agent and its darker
  // neighbour: the repulsion points +x, the gradient against it (sliding would leave nothing of
  // it), so the agent follows the path target instead: unit((2, 3) - (2, 0)) x 2 = (0, 2) (sliding
  // keeps it: it does not point into the obstacle).
  swarmform::collision::ObstacleWorld world;
  swarmform::collision::Obstacle o;
  o.type = "point";
  o.circles.push_back({{1, 0}, 0.0});
  world.add(o);
  const Vec2 v = run(*c, {{2, 0}}, {{2, 3}}, 2.5, &world)[0];
  EXPECT_NEAR(v.x, 0.0, 1e-6);
  EXPECT_NEAR(v.y, 2.0, 1e-6);
  // The obstacle behind the agent (at (3, 0)): the gradient points away from it, unchanged (-2, 0).
  swarmform::collision::ObstacleWorld behind;
  o.circles = {{{3, 0}, 0.0}};
  behind.add(o);
  const Vec2 b = run(*c, {{2, 0}}, {{2, 3}}, 2.5, &behind)[0];
  EXPECT_NEAR(b.x, -2.0, 1e-6);
  EXPECT_NEAR(b.y, 0.0, 1e-6);
}

TEST(GuidedController, EnteringTheOutermostRingCountsAsOutsideTheBand) {
  // Agent at local (3, 0): chessboard distance 3 = K cells, delta 1 although inside the 7 x 7 layer.
  // delta = 1 is outside the band: eq. 14 toward the path target at c1, (10, 0) - (3, 0) -> (5, 0).
  // (The band's gradient has no darker target to give there.)
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  Vec2 v = run(*c, {{3, 0}}, {{10, 0}})[0];
  EXPECT_NEAR(v.x, 5.0, 1e-12);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
  // One cell in, (2, 0), delta 2/3: the band's speed k_enter K l delta = 2 toward eta (1, 0).
  v = run(*c, {{2, 0}}, {{10, 0}})[0];
  EXPECT_NEAR(v.x, -2.0, 1e-6);
  // On the black cell (delta 0): no entering term at all, whatever the path target.
  v = run(*c, {{0, 0}}, {{10, 0}})[0];
  EXPECT_NEAR(v.norm(), 0.0, 1e-12);
}

TEST(GuidedController, InTheBandAPathTargetOfTheSameGrayDoesNotLead) {
  // Agent at (2, 0) (delta 2/3); the path target (2, 2) is in a cell of the same delta 2/3: not
  // darker, so the gradient leads: (-2, 0), not 2 (0, 1).
  const auto c = sf::makeController("guided", only({{"c1", 5}, {"k_enter", 1}}), dotLayers(), fast());
  const Vec2 v = run(*c, {{2, 0}}, {{2, 2}})[0];
  EXPECT_NEAR(v.x, -2.0, 1e-6);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
}

TEST(GuidedController, AlignmentIsTheMeanVelocityDifference) {
  // Outside the layer, no other term. Agent 0 at (100, 0) at rest, agent 1 at (101, 0) moving (2, 0),
  // agent 2 at (100, 1) moving (0, 4); all within r_sense of each other. c_align 1:
  //   agent 0: ((2, 0) + (0, 4)) / 2 = (1, 2);
  //   agent 1: ((0, 0) - (2, 0) + (0, 4) - (2, 0)) / 2 = (-2, 2).
  const auto c = sf::makeController("guided", only({{"c_align", 1}}), dotLayers(), fast());
  const auto out = runWith(*c, {{100, 0}, {101, 0}, {100, 1}}, {}, {{0, 0}, {2, 0}, {0, 4}}, {});
  EXPECT_NEAR(out[0].x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].y, 2.0, 1e-12);
  EXPECT_NEAR(out[1].x, -2.0, 1e-12);
  EXPECT_NEAR(out[1].y, 2.0, 1e-12);
  // A lone agent has no alignment term (and no division by zero).
  EXPECT_NEAR(runWith(*c, {{100, 0}}, {}, {{3, 0}}, {})[0].x, 0.0, 1e-12);
}

TEST(GuidedController, ReferenceVelocityFeedForwardIsCRefTimesTheEstimate) {
  // Outside the layer, only c_ref: reference-velocity estimate (0.3, -0.2), c_ref 2 -> (0.6, -0.4).
  const auto c = sf::makeController("guided", only({{"c_ref", 2}}), dotLayers(), fast());
  const Vec2 v = runWith(*c, {{100, 0}}, {}, {}, {{0.3, -0.2}})[0];
  EXPECT_NEAR(v.x, 0.6, 1e-12);
  EXPECT_NEAR(v.y, -0.4, 1e-12);
  // c_ref 0: nothing.
  const auto off = sf::makeController("guided", only({{"c_ref", 0}}), dotLayers(), fast());
  EXPECT_NEAR(runWith(*off, {{100, 0}}, {}, {}, {{0.3, -0.2}})[0].norm(), 0.0, 1e-12);
}

TEST(GuidedController, LagWeightScalesWithTheTimeStep) {
  // lag 0.1 per 0.01 s: a = lag dt / 0.01. From rest toward u = (5, 0) (c1 outside the band):
  // dt 0.01 -> a 0.1 -> 0.5; dt 0.02 -> a 0.2 -> 1.0; dt 0.2 -> a = min(1, 2) = 1 -> 5.
  for (const auto& [dt, want] : {std::pair{0.01, 0.5}, {0.02, 1.0}, {0.2, 5.0}}) {
    sf::AgentParams a = fast();
    a.dt = dt;
    const auto c = sf::makeController("guided", only({{"c1", 5}, {"lag", 0.1}}), dotLayers(), a);
    EXPECT_NEAR(run(*c, {{100, 0}}, {{110, 0}})[0].x, want, 1e-12) << "dt " << dt;
  }
}

// Seven black cells in a row, K = 3, l = 1: black at local x = -3 ... 3, y = 0.
const sf::ShapeLayers& rowLayers() {
  static const sf::ShapeLayers L = [] {
    sf::ShapeRaster r;
    r.width = 7, r.height = 1, r.black.assign(7, 1);
    return sf::ShapeLayers::withCellSide(r, 3, 1.0);
  }();
  return L;
}

TEST(GuidedController, ANeighbourOccupiesTheCellsWithinOccupyOfItsOwn) {
  // Agent A on the black cell x = 2, neighbour B on x = 0 (2 m away, sensed). A's window (r_w = 2.5)
  // holds the black cells x = 0, 1, 2, 3 (d = 2, 1, 0, 1). B occupies max(1, round(occupy / l - 1/2))
  // cells each side of its own:
  //   occupy 1.7 m -> round(1.2) = 1 cell: x in [-1, 1] taken, free x = 2 (w 1) and 3 (w phi(1) =
  //     (1 + cos(0.4 pi)) / 2 = 0.6545085): rho_free - p = 0.6545085 / 1.6545085 = 0.395592;
  //   occupy 2.6 m -> round(2.1) = 2 cells: x in [-2, 2] taken, free x = 3 only: rho_free - p = 1.
  // c_free 1 alone, so A's command is that x offset.
  for (const auto& [occupy, want] : {std::pair{1.7, 0.6545085 / 1.6545085}, {2.6, 1.0}}) {
    const auto c = sf::makeController("guided", only({{"c_free", 1}, {"occupy", occupy}}), rowLayers(), fast());
    const Vec2 v = run(*c, {{2, 0}, {0, 0}}, {})[0];
    EXPECT_NEAR(v.x, want, 1e-5) << "occupy " << occupy;
    EXPECT_NEAR(v.y, 0.0, 1e-6) << "occupy " << occupy;
  }
}

TEST(GuidedController, AMovingObstacleClosingInAddsItsEscapeVelocity) {
  // A disc of radius 0.5 centred at (101, 0), its surface 0.5 m from the agent at (100, 0) (outside
  // the layer, within r_avoid), driving left at 1 m/s. Repulsion gains 0, so only the escape term
  // is left: dir * closing speed = (-1, 0) * ((-1, 0) . (-1, 0)) = (-1, 0). Standing still, or
  // driving away, the disc adds nothing.
  const auto c = sf::makeController("guided", only({}), dotLayers(), fast());
  for (const auto& [velocity, want] : {std::pair{Vec2{-1, 0}, Vec2{-1, 0}}, {Vec2{}, Vec2{}}, {Vec2{1, 0}, Vec2{}}}) {
    swarmform::collision::ObstacleWorld world;
    swarmform::collision::Obstacle o;
    o.circles.push_back({{101, 0}, 0.5});
    if (velocity != Vec2{}) {
      o.motion.kind = swarmform::collision::Motion::Kind::kVelocity;
      o.motion.velocity = velocity;
    }
    world.add(o);
    const Vec2 v = run(*c, {{100, 0}}, {}, 2.5, &world)[0];
    EXPECT_NEAR(v.x, want.x, 1e-12) << "disc velocity " << velocity.x;
    EXPECT_NEAR(v.y, want.y, 1e-12) << "disc velocity " << velocity.x;
  }
}

TEST(GuidedController, RepulsionGrowsAsRAvoidOverDMinusOne) {
  // Two agents 1 m apart outside the layer, no pull: c_rep (1.5 / 1 - 1) = 25 * 0.5 = 12.5 apart.
  const auto c = sf::makeController("guided", only({{"c_rep", 25}}), dotLayers(), fast());
  auto out = run(*c, {{100, 0}, {101, 0}}, {});
  EXPECT_NEAR(out[0].x, -12.5, 1e-9);
  EXPECT_NEAR(out[1].x, 12.5, 1e-9);
  // 0.5 m apart: 25 (3 - 1) = 50 -- it grows without bound toward contact.
  out = run(*c, {{100, 0}, {100.5, 0}}, {});
  EXPECT_NEAR(out[1].x, 50.0, 1e-9);
}

TEST(GuidedController, RepulsionRangeFromAgentsIsRepRangeAndRepBandInTheBand) {
  // Outside the layer, 1 m apart: rep_range 1.2 -> 25 (1.2 / 1 - 1) = 5 apart; rep_range 2 is clipped
  // to r_avoid = 1.5 -> 25 (1.5 - 1) = 12.5.
  auto c = sf::makeController("guided", only({{"c_rep", 25}, {"rep_range", 1.2}}), dotLayers(), fast());
  auto out = run(*c, {{100, 0}, {101, 0}}, {});
  EXPECT_NEAR(out[0].x, -5.0, 1e-9);
  c = sf::makeController("guided", only({{"c_rep", 25}, {"rep_range", 2.0}}), dotLayers(), fast());
  EXPECT_NEAR(run(*c, {{100, 0}, {101, 0}}, {})[0].x, -12.5, 1e-9);
  // Agent 0 on the black cell (delta 0), agent 1 at (1.4, 0) in the band (cell (1, 0), delta 1/3),
  // 1.4 m apart. Default ranges: each gets 25 (1.5 / 1.4 - 1) = 25 * 0.0714286 = 1.785714.
  c = sf::makeController("guided", only({{"c_rep", 25}}), dotLayers(), fast());
  out = run(*c, {{0, 0}, {1.4, 0}}, {});
  EXPECT_NEAR(out[0].x, -1.785714, 1e-6);
  EXPECT_NEAR(out[1].x, 1.785714, 1e-6);
  // rep_band 1.3 < 1.4: the band agent no longer feels it, the black one still does. 1.3 is the
  // default (the only() helper sets 1.5; gains given as {} take the registry's defaults).
  c = sf::makeController("guided", only({{"c_rep", 25}, {"rep_band", 1.3}}), dotLayers(), fast());
  out = run(*c, {{0, 0}, {1.4, 0}}, {});
  EXPECT_NEAR(out[0].x, -1.785714, 1e-6);
  EXPECT_NEAR(out[1].x, 0.0, 1e-12);
  sf::Gains defaults = only({{"c_rep", 25}});
  defaults.erase("rep_band");
  c = sf::makeController("guided", defaults, dotLayers(), fast());
  out = run(*c, {{0, 0}, {1.4, 0}}, {});
  EXPECT_NEAR(out[0].x, -1.785714, 1e-6);
  EXPECT_NEAR(out[1].x, 0.0, 1e-12);
  // rep_band 1.45: 25 (1.45 / 1.4 - 1) = 25 * 0.0357143 = 0.892857 on the band agent.
  c = sf::makeController("guided", only({{"c_rep", 25}, {"rep_band", 1.45}}), dotLayers(), fast());
  EXPECT_NEAR(run(*c, {{0, 0}, {1.4, 0}}, {})[1].x, 0.892857, 1e-6);
}

TEST(GuidedController, ObstacleRepulsionHasItsOwnGain) {
  // A point obstacle at (101, 0), 1 m from the agent at (100, 0) (outside the layer), a neighbour at
  // (100, 1.2), 1.2 m away. Defaults c_rep 80, c_obst 25: obstacle 25 (1.5 / 1 - 1) = 12.5 toward -x,
  // neighbour 80 (1.5 / 1.2 - 1) = 80 * 0.25 = 20 toward -y.
  swarmform::collision::ObstacleWorld world;
  swarmform::collision::Obstacle o;
  o.type = "point";
  o.circles.push_back({{101, 0}, 0.0});
  world.add(o);
  sf::Gains g = only({});
  g.erase("c_rep"), g.erase("c_obst");
  auto c = sf::makeController("guided", g, dotLayers(), fast());
  Vec2 v = run(*c, {{100, 0}, {100, 1.2}}, {}, 2.5, &world)[0];
  EXPECT_NEAR(v.x, -12.5, 1e-9);
  EXPECT_NEAR(v.y, -20.0, 1e-9);
  // c_obst 0 = c_rep: 80 * 0.5 = 40 toward -x.
  g["c_obst"] = 0;
  c = sf::makeController("guided", g, dotLayers(), fast());
  v = run(*c, {{100, 0}, {100, 1.2}}, {}, 2.5, &world)[0];
  EXPECT_NEAR(v.x, -40.0, 1e-9);
  EXPECT_NEAR(v.y, -20.0, 1e-9);
}

TEST(GuidedController, SlideAlongRemovesOnlyThePartIntoTheObstacle) {
  using sf::detail::slideAlong;
  // dir (1, 0) against away (-1, 1): n = (-1, 1)/sqrt2, dir.n = -1/sqrt2, t = (1, 0) + (-1/2, 1/2) =
  // (1/2, 1/2) -> unit (1/sqrt2, 1/sqrt2).
  const Vec2 t = slideAlong({1, 0}, {-1, 1});
  EXPECT_NEAR(t.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(t.y, std::sqrt(0.5), 1e-12);
  // Not against the obstacle, or no obstacle: unchanged.
  EXPECT_EQ(slideAlong({1, 0}, {1, 1}).x, 1.0);
  EXPECT_EQ(slideAlong({0, 1}, {}).y, 1.0);
  // Straight into it: nothing left to slide on, the direction stays (the repulsion decides).
  EXPECT_EQ(slideAlong({1, 0}, {-2, 0}).x, 1.0);
}

}  // namespace

// The window weight phi(s) = (1 + cos(pi sqrt s)) / 2 (s = d^2 / r_w^2) as the guided law computes it:
// phiHalfCos4, a float polynomial. Hand-checked points: s = 0 -> 1; s = 1/9 -> (1 + cos(pi/3)) / 2 =
// 0.75; s = 1/4 -> (1 + cos(pi/2)) / 2 = 0.5; s = 1 -> (1 + cos pi) / 2 = 0. Everywhere on [0, 1]
// within 1e-6 of the double cosine.
TEST(GuidedController, PhiHalfCos4MatchesTheCosineWeight) {
  using namespace sf::detail;
  const F4 v = phiHalfCos4(F4{0.0f, 1.0f / 9.0f, 0.25f, 1.0f});
  EXPECT_NEAR(v[0], 1.0, 1e-6);
  EXPECT_NEAR(v[1], 0.75, 1e-6);
  EXPECT_NEAR(v[2], 0.5, 1e-6);
  EXPECT_NEAR(v[3], 0.0, 1e-6);
  double worst = 0.0;
  for (int k = 0; k <= 4000; k += 4) {
    F4 s;
    for (int u = 0; u < 4; ++u) s[u] = static_cast<float>((k + u) / 4003.0);
    const F4 w = phiHalfCos4(s);
    for (int u = 0; u < 4; ++u)
      worst = std::max(worst, std::abs(w[u] - 0.5 * (1.0 + std::cos(std::numbers::pi * std::sqrt(double(s[u]))))));
  }
  EXPECT_LT(worst, 1e-6);
}

// A 23 x 17 raster with a scattered black pattern (no structure the sweep could rely on), l = 0.4 m.
const sf::ShapeLayers& patternLayers() {
  static const sf::ShapeLayers L = [] {
    sf::ShapeRaster r;
    r.width = 23, r.height = 17;
    r.black.resize(static_cast<std::size_t>(r.width) * r.height);
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) r.black[static_cast<std::size_t>(y) * r.width + x] = (x * 7 + y * 3) % 5 < 2;
    return sf::ShapeLayers::withCellSide(r, 2, 0.4);
  }();
  return L;
}

// The window sums the direct way (the guided law before the vector sweep): every window cell, a
// double cosine weight, black cells only; the free sums skip the cells `occ` marks.
sf::detail::WindowSums directSums(const sf::detail::Window& w, const sf::ShapeLayers& L, sf::CellIndex cell, Vec2 e,
                                  const std::vector<std::uint8_t>& occ) {
  sf::detail::WindowSums s;
  const double rw = w.radius;
  for (const auto& c : w.cells) {
    if (L.delta(cell.col + c.dc, cell.row + c.dr) != 0.0f) continue;
    const double qx = c.dx - e.x, qy = c.dy - e.y, d2 = qx * qx + qy * qy;
    if (d2 > rw * rw) continue;
    const double wt = 0.5 * (1.0 + std::cos(std::numbers::pi * std::sqrt(d2) / rw));
    s.ax += wt * qx, s.ay += wt * qy, s.aw += wt;
    if (!occ[static_cast<std::size_t>(c.box)]) s.fx += wt * qx, s.fy += wt * qy, s.fw += wt;
  }
  return s;
}

// sweepRowBlocks (blocks of 4 consecutive columns, flags loaded straight from the raster) gives the
// direct sums within float rounding, for a window inside the raster and for windows that cross each
// edge (the flags are looked up one by one there), with neighbours occupying cells.
TEST(GuidedController, RowBlockSweepMatchesTheDirectSums) {
  using namespace sf::detail;
  const sf::ShapeLayers& L = patternLayers();
  const Window w(1.0, L.cellSide(), 400, L.width());  // reach 1.0 + 0.28 m: 3 cells each side
  const RowBlocks rb(w, L.width());
  std::size_t real = 0;
  for (float x : rb.dx) real += x < 1e17f;
  EXPECT_EQ(real, w.size());  // every window cell in exactly one block lane
  const std::vector<float> black = blackFlags(L);
  const sf::LayerFrame frame(sf::Pose{});
  std::vector<std::uint8_t> occ(w.boxSize());
  std::vector<float> freew(w.boxSize() + 4), gather;
  int fast_cases = 0, edge_cases = 0;
  for (int row = 0; row < L.height(); ++row)
    for (int col = 0; col < L.width(); ++col) {
      const sf::CellIndex cell{col, row, true};
      const Vec2 centre = L.cellCenterLocal(col, row);
      const Vec2 e{0.13, -0.07};
      // Two neighbours: one a cell to the right, one two rows up (each occupies 1 cell each side).
      const std::vector<Vec2> pos{centre + e, centre + Vec2{0.4, 0.0}, centre + Vec2{0.0, 0.8}};
      const std::vector<std::uint32_t> nb{1, 2};
      markOccupied(occ, w, L, frame, cell, nb, pos, 1);
      markOccupied(freew, w, L, frame, cell, nb, pos, 1);
      const WindowSums want = directSums(w, L, cell, e, occ);
      const WindowSums got = sweepRowBlocks(w, rb, L, black, cell, e, freew, gather);
      for (auto [a, b] : {std::pair{got.ax, want.ax}, {got.ay, want.ay}, {got.aw, want.aw}, {got.fx, want.fx},
                          {got.fy, want.fy}, {got.fw, want.fw}})
        ASSERT_NEAR(a, b, 2e-5) << "cell " << col << ", " << row;
      (w.interior(col, row, L.width(), L.height()) && col + w.half + rb.margin < L.width() ? fast_cases : edge_cases)++;
    }
  EXPECT_GT(fast_cases, 20);
  EXPECT_GT(edge_cases, 20);
}
