#include "sim/simulation.h"

#include "sim/placement_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "collision/world.h"
#include "formation/channel.h"
#include "formation/negotiation.h"
#include "planners/registry.h"
#include "sim/metric_registry.h"
#include "sim/navigation_field.h"
#include "sim/plan_request.h"
#include "sim/run_setup.h"
#include "core/rng.h"
#include "core/thread_pool.h"

namespace swarmform::sim {

using core::InputError;

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Rejection sampler with a dense grid of cells of side d / sqrt(2): two points in one cell would be
// closer than d, so each cell holds at most one point and a check looks at 5 x 5 cells.
class PoissonGrid {
 public:
  PoissonGrid(core::Bounds region, double d) : region_(region), d_(d) {
    cell_ = d / std::numbers::sqrt2;
    w_ = static_cast<std::size_t>(std::floor(region.width() / cell_)) + 1;
    h_ = static_cast<std::size_t>(std::floor(region.height() / cell_)) + 1;
    cells_.assign(w_ * h_, -1);
  }
  bool fits(Vec2 p, const std::vector<Vec2>& pts) const {
    const long cx = cellX(p), cy = cellY(p);
    for (long y = cy - 2; y <= cy + 2; ++y) {
      if (y < 0 || y >= static_cast<long>(h_)) continue;
      for (long x = cx - 2; x <= cx + 2; ++x) {
        if (x < 0 || x >= static_cast<long>(w_)) continue;
        const int k = cells_[static_cast<std::size_t>(y) * w_ + x];
        if (k >= 0 && (pts[static_cast<std::size_t>(k)] - p).squaredNorm() < d_ * d_) return false;
      }
    }
    return true;
  }
  void insert(Vec2 p, int k) { cells_[static_cast<std::size_t>(cellY(p)) * w_ + cellX(p)] = k; }

 private:
  long cellX(Vec2 p) const {
    return std::clamp(static_cast<long>((p.x - region_.min_x) / cell_), 0L, static_cast<long>(w_) - 1);
  }
  long cellY(Vec2 p) const {
    return std::clamp(static_cast<long>((p.y - region_.min_y) / cell_), 0L, static_cast<long>(h_) - 1);
  }
  core::Bounds region_;
  double d_, cell_;
  std::size_t w_, h_;
  std::vector<int> cells_;
};

int placementLine(const Scenario& s) { return s.placement.line; }

// The heading estimates of a travelling layer at t = 0 (SwarmOptions::heading_estimates): zero (as
// `head` comes in), random (agent i's draw uniform in [-pi, pi) from the heading stream, keyed by i) or
// negotiated (the reference heading, as if the negotiation had converged before the start).
void initialHeadings(const SwarmOptions& o, std::vector<double>& head) {
  if (o.heading_estimates == "zero") return;
  if (o.heading_estimates == "negotiated") {
    std::fill(head.begin(), head.end(), o.heading);
  } else if (o.heading_estimates == "random") {
    const std::uint64_t seed = core::streamSeed(o.seed, core::Stream::kHeading);
    for (std::size_t i = 0; i < head.size(); ++i)
      head[i] = std::numbers::pi * (2.0 * core::KeyedDraws(seed, i).uniform01() - 1.0);
  } else {
    throw std::invalid_argument("Simulation: heading_estimates must be zero, random or negotiated, not '" +
                                o.heading_estimates + "'");
  }
}

}  // namespace

std::vector<Vec2> placeAgents(const Scenario& s, const collision::ObstacleWorld& world, std::size_t* resamples) {
  const PlacementSpec& pl = s.placement;
  const std::size_t n = s.n;
  const double d = pl.min_distance;
  const double body = s.agents.body_radius;
  const double obstacle_gap = std::max(body, d / 2.0);
  const std::string where = "swarm.placement (" + pl.type + ")";
  auto inMap = [&](Vec2 p) {
    return p.x - body >= s.bounds.min_x && p.x + body <= s.bounds.max_x && p.y - body >= s.bounds.min_y &&
           p.y + body <= s.bounds.max_y;
  };
  auto clearOfObstacles = [&](Vec2 p) { return world.empty() || world.nearest(p).distance >= obstacle_gap; };
  std::vector<Vec2> pts;
  pts.reserve(n);
  std::size_t rejected = 0;

  if (pl.type == "file") {
    // Exactly the file's positions, in agent order (sim/placement_file.h checks rows, count, overlaps).
    std::vector<int> lines;
    pts = readPlacementFile(pl.path, n, body, &s.bounds, &lines);
    // The file's positions are taken as given, so each must be a place an agent can be: inside the
    // map (a far-away 1e308 included) and not inside an obstacle.
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2 p = pts[k];
      const std::string agent = "agent " + std::to_string(k) + " at (" + fmt(p.x) + ", " + fmt(p.y) + ")";
      if (!inMap(p))
        throw InputError(pl.path, lines[k], agent + " is outside the map (its body of radius " + fmt(body) + " m included)",
                         "positions inside map.bounds");
      if (world.empty()) continue;
      const collision::NearestPoint np = world.nearest(p);
      if (np.distance < body) {
        const std::string name = np.obstacle < s.obstacles.size() ? "'" + s.obstacles[np.obstacle].name + "'" : "an obstacle";
        throw InputError(pl.path, lines[k],
                         agent + " is inside obstacle " + name + " (centre " + fmt(np.distance) +
                             " m from it, closer than body_radius " + fmt(body) + " m)",
                         "positions at least body_radius from every obstacle");
      }
    }
    if (resamples) *resamples = 0;
    return pts;
  }

  if (pl.type == "grid") {
    const auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
    const std::size_t rows = (n + cols - 1) / cols;
    const Vec2 origin = pl.center - Vec2{(static_cast<double>(cols) - 1.0) * pl.spacing / 2.0,
                                         (static_cast<double>(rows) - 1.0) * pl.spacing / 2.0};
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 p =
          origin + Vec2{static_cast<double>(k % cols) * pl.spacing, static_cast<double>(k / cols) * pl.spacing};
      if (!inMap(p)) {
        throw InputError(
            s.file, placementLine(s),
            where + ": agent " + std::to_string(k) + " at (" + fmt(p.x) + ", " + fmt(p.y) + ") is outside the map",
            "a grid that fits inside map.bounds");
      }
      if (!clearOfObstacles(p)) {
        throw InputError(s.file, placementLine(s),
                         where + ": agent " + std::to_string(k) + " at (" + fmt(p.x) + ", " + fmt(p.y) +
                             ") is closer than " + fmt(obstacle_gap) + " m to an obstacle",
                         "a grid clear of obstacles (move swarm.placement.center or use a random placement)");
      }
      pts.push_back(p);
    }
    if (resamples) *resamples = 0;
    return pts;
  }

  // disc / random_box: uniform draws from the placement stream, rejected and redrawn until they fit.
  const double sq = std::sqrt(static_cast<double>(n));
  const double radius = pl.radius > 0.0 ? pl.radius : std::max(d, 0.9 * d * sq);
  Vec2 size = pl.size;
  if (!(size.x > 0.0 && size.y > 0.0)) size = Vec2{1.6 * d * sq, 1.6 * d * sq};
  const bool disc = pl.type == "disc";
  const core::Bounds region =
      disc ? core::Bounds{pl.center.x - radius, pl.center.y - radius, pl.center.x + radius, pl.center.y + radius}
           : core::Bounds{pl.center.x - size.x / 2, pl.center.y - size.y / 2, pl.center.x + size.x / 2,
                               pl.center.y + size.y / 2};
  // Refuse regions absurdly larger than needed before allocating the grid.
  if (region.width() / d * region.height() / d > 64.0 * static_cast<double>(n) + 1e6) {
    throw InputError(s.file, placementLine(s),
                     where + ": the placement region is too large for min_distance " + fmt(d) + " m",
                     "a region at most a few times the area the agents need");
  }
  PoissonGrid grid(region, d);
  std::mt19937_64 rng(core::streamSeed(s.seed, core::Stream::kPlacement));
  const std::size_t max_draws = 1000 + 200 * n;
  std::size_t draws = 0;
  while (pts.size() < n) {
    if (++draws > max_draws) {
      throw InputError(s.file, placementLine(s),
                       where + ": cannot place " + std::to_string(n) + " agents " + fmt(d) + " m apart (placed " +
                           std::to_string(pts.size()) + " in " + std::to_string(max_draws) + " draws)",
                       disc ? "a larger swarm.placement.radius or a smaller min_distance"
                            : "a larger swarm.placement.size or a smaller min_distance");
    }
    Vec2 p;
    if (disc) {
      const double r = radius * std::sqrt(core::uniform01(rng));
      const double a = 2.0 * std::numbers::pi * core::uniform01(rng);
      p = pl.center + Vec2{r * std::cos(a), r * std::sin(a)};
    } else {
      p = Vec2{core::uniform(rng, region.min_x, region.max_x), core::uniform(rng, region.min_y, region.max_y)};
    }
    if (!inMap(p) || !grid.fits(p, pts) || !clearOfObstacles(p)) {
      ++rejected;
      continue;
    }
    grid.insert(p, static_cast<int>(pts.size()));
    pts.push_back(p);
  }
  if (resamples) *resamples = rejected;
  return pts;
}

std::string resolvedPlacement(const Scenario& s) {
  if (s.shape.placement != "auto") return s.shape.placement;
  // Each controller says where its layer belongs (formation::ControllerType::placement).
  const formation::ControllerType* type = formation::ControllerRegistry::instance().find(s.controller);
  return type ? type->placement : "goal";
}

SwarmOptions swarmOptions(const Scenario& s, int threads) {
  SwarmOptions o;
  o.reference_speed = s.reference.speed;
  o.lookahead_steps = s.reference.lookahead_steps;
  o.informed_gain = s.reference.informed_gain;
  o.consensus_fraction = s.reference.consensus_fraction;
  o.travel = resolvedPlacement(s) == "travel";
  o.goal = s.goal;
  o.heading = s.shape.heading;
  o.heading_estimates = s.reference.heading_estimates;
  std::vector<std::uint32_t> order(s.n);
  for (std::size_t i = 0; i < s.n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::mt19937_64 rng(core::streamSeed(s.seed, core::Stream::kInformed));
  core::shuffle(std::span<std::uint32_t>(order), rng);
  o.informed = formation::chooseInformed(s.n, s.informed_fraction, order);
  o.threads = threads;
  o.uncertainty = s.uncertainty;
  o.seed = s.seed;
  return o;
}

struct Simulation::FromScenario {
  formation::AgentParams agents;
  std::shared_ptr<const formation::ShapeLayers> layers;
  std::shared_ptr<const formation::Controller> controller;
  std::vector<Vec2> positions;
  std::size_t resamples = 0;
  SwarmOptions options;
};

Simulation::FromScenario Simulation::fromScenario(const Scenario& s, const collision::ObstacleWorld& world,
                                                  int threads) {
  FromScenario p;
  p.layers = std::make_shared<const formation::ShapeLayers>(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
  p.agents = s.agents;
  p.agents.dt = s.dt;
  try {
    p.controller = formation::makeController(s.controller, s.gains, *p.layers, p.agents);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, std::string("controller: ") + e.what());
  }
  p.positions = placeAgents(s, world, &p.resamples);
  p.options = swarmOptions(s, threads);
  return p;
}

Simulation::Simulation(const Scenario& s, const collision::ObstacleWorld& world, const std::vector<Vec2>& path,
                       int threads)
    : Simulation(fromScenario(s, world, threads), world, path) {}

Simulation::Simulation(FromScenario p, const collision::ObstacleWorld& world, const std::vector<Vec2>& path)
    : Simulation(p.agents, std::move(p.positions), world, path, std::move(p.layers), std::move(p.controller),
                 std::move(p.options)) {
  resamples_ = p.resamples;
}

Simulation::Simulation(const formation::AgentParams& agents, std::vector<Vec2> positions,
                       const collision::ObstacleWorld& world, const std::vector<Vec2>& path,
                       std::shared_ptr<const formation::ShapeLayers> layers,
                       std::shared_ptr<const formation::Controller> controller, SwarmOptions options)
    : agents_(agents),
      options_(std::move(options)),
      world_(&world),
      path_(path),
      dt_(agents.dt),
      layers_(std::move(layers)),
      controller_(std::move(controller)),
      safety_(&world, agents.body_radius) {
  if (!layers_ || !controller_) throw std::invalid_argument("Simulation: layers and controller are required");
  if (!(dt_ > 0.0)) throw std::invalid_argument("Simulation: agents.dt must be positive");
  motion_.speed = options_.reference_speed;
  lookahead_ = options_.reference_speed * dt_ * options_.lookahead_steps;
  travel_ = options_.travel;
  mode_ = travel_ ? "travel" : "goal";
  scorer_ = std::make_unique<ShapeScorer>(*layers_, agents_.r_avoid);

  pos_ = std::move(positions);
  const std::size_t n = pos_.size();
  vel_.assign(n, Vec2{});
  cmd_.assign(n, Vec2{});
  est_ = pos_;  // each agent starts from its own position as its estimate of the reference
  est_next_.assign(n, Vec2{});
  west_.assign(n, Vec2{});
  west_next_.assign(n, Vec2{});
  head_.assign(n, travel_ ? 0.0 : options_.heading);
  if (travel_) initialHeadings(options_, head_);
  head_next_.assign(n, 0.0);
  target_.assign(n, Vec2{});
  uses_path_target_ = controller_->usesPathTarget();
  if (uses_path_target_) path_target_.assign(n, Vec2{});
  ref_vel_.assign(n, Vec2{});
  pose_.assign(n, formation::Pose{});

  informed_ = options_.informed.empty() ? std::vector<std::uint8_t>(n, 1) : options_.informed;
  if (informed_.size() != n) throw std::invalid_argument("Simulation: one informed flag per agent is required");

  pool_ = std::make_unique<core::ThreadPool>(options_.threads);
  uncertain_ = options_.uncertainty.on();
  health_.assign(n, FaultKind::kHealthy);
  if (uncertain_) startUncertainState();
  refreshLayerPoses();
  for (std::size_t i = 0; i < n; ++i) target_[i] = carrot(path_, est_[i], lookahead_);
  rebuildNeighbours();
}

Simulation::~Simulation() = default;

void Simulation::startUncertainState() {
  const std::size_t n = pos_.size();
  const UncertaintySpec& u = options_.uncertainty;
  uncertain_ = true;
  planned_faults_ = plannedFaults(u.faults, n, options_.seed);
  drift_vel_.assign(n, Vec2{});
  silent_.assign(n, 0);
  speed_limit_ = speedLimits(n, agents_.v_max, u.actuation.speed_spread, options_.seed);
  lagged_.assign(n, Vec2{});
  view_head_.assign(n, options_.heading);
  informed_now_ = informed_;
  ignore_obstacles_.assign(n, 0);
  channel_ = std::make_unique<formation::MessageChannel>(n, u.comm.delay_steps, u.comm.period_steps);
}

void Simulation::failAgent(std::size_t agent, FaultKind kind) {
  if (agent >= pos_.size()) throw std::out_of_range("failAgent: agent index out of range");
  if (kind == FaultKind::kHealthy) throw std::invalid_argument("failAgent: a failure kind, not healthy");
  // A perfect simulation starts its uncertain state now: every model off, only the failure differs.
  if (!uncertain_) {
    startUncertainState();
    next_fault_ = 0;
  }
  // Due now: it lands before every later planned failure, so the list stays in time order.
  planned_faults_.insert(planned_faults_.begin() + static_cast<std::ptrdiff_t>(next_fault_),
                         FaultEvent{agent, time(), kind});
}

double Simulation::referenceArc() const { return motion_.arcAt(time() - path_t0_, path_.length()); }
Vec2 Simulation::referencePosition() const { return path_.pointAt(referenceArc()); }
Vec2 Simulation::referenceVelocity() const {
  const double s = referenceArc();
  return s < path_.length() ? path_.tangentAt(s) * motion_.speed : Vec2{};
}
bool Simulation::referenceArrived() const { return referenceArc() >= path_.length(); }

void Simulation::switchPath(const std::vector<Vec2>& path) {
  path_ = PathReference(path);
  path_t0_ = time();
}

void Simulation::setNavigationField(const NavigationField* field) {
  field_ = field;
  if (!field_) guide_.clear(), guide_blocked_.clear();
}

void Simulation::refreshGuide() {
  if (!field_) return;
  guide_.resize(pos_.size());
  // Only where the straight way to the goal crosses what the map knows: there the agent's own pull
  // (toward the goal's shape) leads into the obstacle, wherever it stands. Guiding only the agents in
  // contact left a packed group jammed in a concave trap: the contact row was guided out, the rows
  // behind it, out of the obstacle's range, kept pressing it in (issue 29, trap_concave).
  const Vec2 goal = field_->goal();
  guide_blocked_.resize(pos_.size());
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    guide_[i] = field_->direction(pos_[i]);
    guide_blocked_[i] = field_->lineClear(pos_[i], goal) ? 0 : 1;
  }
}

std::size_t Simulation::pushOutOf(const collision::ObstacleWorld& world, const std::vector<std::size_t>& appeared) {
  const double r = agents_.body_radius, margin = 0.1, gap = 2.0 * r + margin;
  std::size_t contacts = 0;
  bool moved = false;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (health_[i] != FaultKind::kHealthy) continue;
    for (const std::size_t o : appeared) {
      const collision::NearestPoint np = world.nearestTo(o, pos_[i]);
      if (!(np.distance < r)) continue;
      ++contacts;
      // Out of the obstacle: from inside toward the nearest boundary point, from a touching body away.
      Vec2 out = np.distance < 0.0 ? np.point - pos_[i] : pos_[i] - np.point;
      out = out.squaredNorm() > 1e-24 ? out.normalized() : Vec2{1, 0};
      Vec2 q = np.point + out * (r + margin);
      // Past the agents already there (bounded: a crowd is left as it is after 50 tries).
      for (int tries = 0; tries < 50; ++tries) {
        bool clash = false;
        for (std::size_t j = 0; j < pos_.size() && !clash; ++j) clash = j != i && distance(pos_[j], q) < gap;
        if (!clash) break;
        q += out * gap;
      }
      pos_[i] = q;
      // At rest where it was put: its old velocity would carry it back into the obstacle.
      vel_[i] = Vec2{};
      if (!lagged_.empty()) lagged_[i] = Vec2{};
      moved = true;
    }
  }
  if (moved) rebuildNeighbours();
  return contacts;
}

Vec2 Simulation::negotiatedReference() const {
  return healthyCount() ? healthyCentroid(est_, health_) : referencePosition();
}

Vec2 Simulation::centroid() const {
  Vec2 c;
  for (const Vec2& p : pos_) c += p;
  return pos_.empty() ? c : c / static_cast<double>(pos_.size());
}

void Simulation::refreshLayerPoses() {
  const std::size_t n = pos_.size();
  if (travel_) {
    for (std::size_t i = 0; i < n; ++i) pose_[i] = {est_[i], head_[i]};
    ref_vel_ = west_;
  } else {
    for (std::size_t i = 0; i < n; ++i) pose_[i] = {options_.goal, options_.heading};
    // The layer is still: its velocity is zero for every agent.
  }
}

void Simulation::rebuildNeighbours() {
  index_.build(pos_, agents_.r_sense, nb_);
  if (!any_fault_) {
    safety_.update(pos_, nb_, agents_.r_sense);
    return;
  }
  filterGraphs();
  safety_.update(pos_, safety_nb_, agents_.r_sense, ignore_obstacles_);
}

// With failed agents: vanished agents leave the sensing graph (nobody senses them); the safety graph
// keeps the pairs with at least one healthy agent (contacts between two failed agents are not the
// healthy swarm's collisions).
void Simulation::filterGraphs() {
  auto filter = [&](formation::Neighbours& g, bool safety, formation::Neighbours& out) {
    const std::size_t n = g.agents();
    formation::Neighbours f;
    f.offset.assign(1, 0);
    f.index.reserve(g.index.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (health_[i] != FaultKind::kVanish) {
        for (std::uint32_t j : g.of(i)) {
          if (health_[j] == FaultKind::kVanish) continue;
          if (safety && health_[i] != FaultKind::kHealthy && health_[j] != FaultKind::kHealthy) continue;
          f.index.push_back(j);
        }
      }
      f.offset.push_back(static_cast<std::uint32_t>(f.index.size()));
    }
    out = std::move(f);
  };
  if (any_vanished_) {
    formation::Neighbours full = nb_;
    filter(full, false, nb_);
  }
  filter(nb_, true, safety_nb_);
}

std::size_t Simulation::healthyCount() const {
  std::size_t c = 0;
  for (FaultKind k : health_) c += k == FaultKind::kHealthy;
  return c;
}

double Simulation::estimateSpread() const {
  const Vec2 ref = referencePosition();
  double m = 0.0;
  for (std::size_t i = 0; i < est_.size(); ++i)
    if (health_[i] == FaultKind::kHealthy) m = std::max(m, distance(est_[i], ref));
  return m;
}

void Simulation::applyFaults() {
  const FaultSpec& f = options_.uncertainty.faults;
  const std::size_t n = pos_.size();
  const double t = time();
  bool changed = false;
  const std::uint64_t seed = core::streamSeed(options_.seed, core::Stream::kFaults);
  auto fail = [&](std::size_t i, FaultKind kind) {
    if (health_[i] != FaultKind::kHealthy) return;
    health_[i] = kind;
    occurred_.push_back({i, t, kind});
    ignore_obstacles_[i] = 1;
    informed_now_[i] = 0;
    if (kind == FaultKind::kDrift) {
      core::KeyedDraws d(seed, ~std::uint64_t{1}, i);
      const double a = 2.0 * std::numbers::pi * d.uniform01();
      drift_vel_[i] = Vec2{std::cos(a), std::sin(a)} * f.drift_speed;
    }
    if (kind == FaultKind::kVanish) any_vanished_ = true;
    changed = true;
  };
  while (next_fault_ < planned_faults_.size() && planned_faults_[next_fault_].at_s <= t + 1e-9) {
    fail(planned_faults_[next_fault_].agent, planned_faults_[next_fault_].kind);
    ++next_fault_;
  }
  if (f.rate > 0.0) {
    const double p = f.rate * dt_;
    for (std::size_t i = 0; i < n; ++i) {
      core::KeyedDraws d(seed, step_, i);
      if (health_[i] == FaultKind::kHealthy && d.uniform01() < p) fail(i, f.kind);
    }
  }
  if (!changed) return;
  any_fault_ = true;
  healthy_scorer_.reset();  // the healthy set changed: a fresh scorer for it
  bool informed_left = false;
  for (std::size_t i = 0; i < n; ++i) informed_left = informed_left || informed_now_[i];
  if (!informed_left && !informed_lost_at_) {
    bool had = false;
    for (std::uint8_t v : informed_) had = had || v;
    if (had) informed_lost_at_ = t;
  }
  // The graphs of the current state without the vanished agents.
  rebuildNeighbours();
}

void Simulation::computeAll() {
  formation::SwarmView view;
  view.position = pos_;
  view.velocity = vel_;
  view.target = target_;
  view.path_target = path_target_;
  view.layer_pose = pose_;
  view.reference_velocity = ref_vel_;
  view.sensed = &nb_;
  view.world = world_->empty() ? nullptr : world_;
  refreshGuide();
  view.guide = guide_;
  view.guide_blocked = guide_blocked_;
  const std::function<void(std::size_t, std::size_t)> job = [&](std::size_t b, std::size_t e) {
    controller_->computeCommands(view, b, e, cmd_);
  };
  pool_->run(pos_.size(), job);
}

void Simulation::advance() {
  if (uncertain_) {
    advanceUncertain();
    return;
  }
  const std::size_t n = pos_.size();
  const SwarmOptions& o = options_;
  // Negotiation (eqs. 10-13 with informed agents): everyone runs consensus on the reference
  // position and velocity estimates; informed agents also pull toward the true reference. Each
  // position estimate then advances by its velocity estimate (dynamic consensus: without this, an
  // uninformed agent that loses its neighbours would keep a frozen estimate).
  const double eps = formation::consensusStepSize(nb_, o.consensus_fraction);
  const double gain = o.informed_gain;
  // Per agent (its estimates, then its carrot from the new position estimate), on the pool: each
  // agent reads only the old estimates, so the ranges are independent.
  const Vec2 ref_pos = referencePosition(), ref_vel = referenceVelocity();
  const std::function<void(std::size_t, std::size_t)> negotiate = [&](std::size_t b, std::size_t e) {
    formation::negotiationStepPair(est_, west_, nb_, eps, informed_, ref_pos, ref_vel, gain, est_next_, west_next_, b,
                                   e);
    for (std::size_t i = b; i < e; ++i) {
      est_next_[i] += west_[i] * dt_;
      target_[i] = carrot(path_, est_next_[i], lookahead_);
      if (uses_path_target_) path_target_[i] = carrot(path_, pos_[i], lookahead_);
    }
  };
  pool_->run(n, negotiate);
  est_.swap(est_next_);
  west_.swap(west_next_);
  if (travel_) {
    formation::negotiationStepAngle(head_, nb_, eps, informed_, o.heading, gain, head_next_);
    head_.swap(head_next_);
  }
  refreshLayerPoses();

  // Phase 1: every command from this snapshot. Phase 2: integrate.
  computeAll();
  for (std::size_t i = 0; i < n; ++i) {
    vel_[i] = cmd_[i];
    pos_[i] += vel_[i] * dt_;
  }
  ++step_;
  rebuildNeighbours();
}

// Per agent, from the truth plus the sensing noise: a local snapshot (the agent is entry 0, its detected
// neighbours 1..k with measured positions) handed to the unchanged controller.
void Simulation::computeMeasured() {
  const SensingSpec& sn = options_.uncertainty.sensing;
  const std::uint64_t seed = core::streamSeed(options_.seed, core::Stream::kSensing);
  const std::size_t step = step_;
  refreshGuide();
  const std::function<void(std::size_t, std::size_t)> job = [&](std::size_t b, std::size_t e) {
    std::vector<Vec2> lp, lv, lt, lpt, lr, ls(1), lg;
    std::vector<std::uint8_t> lb;
    std::vector<formation::Pose> lpose;
    formation::Neighbours lnb;
    Vec2 out1[1];
    for (std::size_t i = b; i < e; ++i) {
      if (health_[i] != FaultKind::kHealthy) {
        cmd_[i] = Vec2{};
        continue;
      }
      core::KeyedDraws d(seed, step, i);
      // Fixed draw order and count (own position, obstacle offset, then per neighbour: detection,
      // offset), whatever is switched on.
      const double g0 = d.gaussian(), g1 = d.gaussian(), g2 = d.gaussian(), g3 = d.gaussian();
      const Vec2 p = pos_[i];
      const Vec2 own = p + Vec2{g0, g1} * sn.position_noise;
      const Vec2 vi = vel_[i];
      // The view follows the motion, and sweeps while the agent is still (sim/uncertainty.h); each
      // agent writes only its own entry.
      const double heading = view_head_[i] = viewHeading(view_head_[i], vi, dt_, sn.scan_rate_deg_s);
      // Neighbour velocities have their own draws (a key of their own), so switching this noise on
      // leaves every other draw as it was.
      core::KeyedDraws dv(seed, step, (std::uint64_t{1} << 63) | i);
      lp.assign(1, own);
      lv.assign(1, vi);
      for (std::uint32_t j : nb_.of(i)) {
        const double u = d.uniform01(), h0 = d.gaussian(), h1 = d.gaussian();
        Vec2 vnoise;
        if (sn.velocity_noise > 0.0) vnoise = Vec2{dv.gaussian(), dv.gaussian()} * sn.velocity_noise;
        if (u >= sn.detection) continue;
        const Vec2 offset = pos_[j] - p;
        if (!inFieldOfView(offset, heading, sn.fov_deg)) continue;
        lp.push_back(own + offset + Vec2{h0, h1} * sn.neighbour_noise);
        lv.push_back(vel_[j] + vnoise);
      }
      const std::size_t k = lp.size();
      lt.assign(k, target_[i]);
      // The path point ahead of where the agent believes it is (a path-guided controller's aim).
      if (uses_path_target_) lpt.assign(k, carrot(path_, own, lookahead_));
      lr.assign(k, ref_vel_[i]);
      lpose.assign(k, pose_[i]);
      lnb.offset.assign(k + 1, static_cast<std::uint32_t>(k - 1));
      lnb.offset[0] = 0;
      lnb.index.resize(k - 1);
      for (std::size_t m = 1; m < k; ++m) lnb.index[m - 1] = static_cast<std::uint32_t>(m);
      // The obstacles as sensed from the true position, with their own error.
      ls[0] = (p - own) + Vec2{g2, g3} * sn.obstacle_noise;
      formation::SwarmView view;
      view.position = lp;
      view.velocity = lv;
      view.target = lt;
      view.path_target = lpt;
      view.layer_pose = lpose;
      view.reference_velocity = lr;
      view.sensed = &lnb;
      view.world = world_->empty() ? nullptr : world_;
      view.obstacle_shift = ls;
      if (field_) {
        lg.assign(k, guide_[i]);
        lb.assign(k, guide_blocked_[i]);
        view.guide = lg;
        view.guide_blocked = lb;
      }
      controller_->computeCommands(view, 0, 1, std::span<Vec2>(out1, 1));
      cmd_[i] = out1[0];
    }
  };
  pool_->run(pos_.size(), job);
}

void Simulation::advanceUncertain() {
  const std::size_t n = pos_.size();
  const SwarmOptions& o = options_;
  const UncertaintySpec& u = o.uncertainty;
  applyFaults();
  // Negotiation over the channel: the communication graph (r_comm), packets only between healthy
  // agents, each link lost with probability `loss` (the comm stream, one draw per link per step).
  const formation::Neighbours* graph = &nb_;
  const double r_comm = u.comm.r_comm >= 0.0 ? u.comm.r_comm : agents_.r_sense;
  if (r_comm != agents_.r_sense) {
    comm_index_.build(pos_, r_comm, comm_nb_);
    if (any_vanished_) {
      formation::Neighbours f;
      f.offset.assign(1, 0);
      for (std::size_t i = 0; i < n; ++i) {
        if (health_[i] != FaultKind::kVanish)
          for (std::uint32_t j : comm_nb_.of(i))
            if (health_[j] != FaultKind::kVanish) f.index.push_back(j);
        f.offset.push_back(static_cast<std::uint32_t>(f.index.size()));
      }
      comm_nb_ = std::move(f);
    }
    graph = &comm_nb_;
  }
  const double eps = formation::consensusStepSize(*graph, o.consensus_fraction);
  const std::uint64_t comm_seed = core::streamSeed(o.seed, core::Stream::kComm);
  const double loss = u.comm.loss;
  const std::size_t step = step_;
  const formation::Inbox& inbox = channel_->exchange(
      step, *graph, est_, west_, head_, [&](std::size_t i, std::size_t j) {
        if (health_[i] != FaultKind::kHealthy || health_[j] != FaultKind::kHealthy) return false;
        if (!(loss > 0.0)) return true;
        core::KeyedDraws d(comm_seed, step, (static_cast<std::uint64_t>(i) << 32) | j);
        return d.uniform01() >= loss;
      });
  const double gain = o.informed_gain;
  const Vec2 ref_pos = referencePosition(), ref_vel = referenceVelocity();
  const std::function<void(std::size_t, std::size_t)> negotiate = [&](std::size_t b, std::size_t e) {
    formation::negotiationStepInbox(est_, west_, inbox, eps, informed_now_, ref_pos, ref_vel, gain, est_next_,
                                    west_next_, b, e);
    for (std::size_t i = b; i < e; ++i) {
      est_next_[i] += west_[i] * dt_;
      target_[i] = carrot(path_, est_next_[i], lookahead_);
      if (uses_path_target_) path_target_[i] = carrot(path_, pos_[i], lookahead_);
    }
  };
  pool_->run(n, negotiate);
  est_.swap(est_next_);
  west_.swap(west_next_);
  if (u.comm.stale_steps > 0) {
    // No news for stale_steps: stop extrapolating the reference (docs/uncertainty.md).
    for (std::size_t i = 0; i < n; ++i) {
      silent_[i] = inbox.of(i).empty() ? silent_[i] + 1 : 0;
      west_[i] = staleVelocity(west_[i], silent_[i], u.comm.stale_steps, informed_now_[i] != 0, gain);
    }
  }
  if (travel_) {
    formation::negotiationStepAngleInbox(head_, inbox, eps, informed_now_, o.heading, gain, head_next_);
    head_.swap(head_next_);
  }
  refreshLayerPoses();

  // Commands: from the measured snapshots when sensing is uncertain, else from the truth.
  if (u.sensing.on()) {
    computeMeasured();
  } else {
    computeAll();
  }
  const ActuationSpec& a = u.actuation;
  const bool act = a.on();
  const std::uint64_t act_seed = core::streamSeed(o.seed, core::Stream::kActuation);
  for (std::size_t i = 0; i < n; ++i) {
    switch (health_[i]) {
      case FaultKind::kHealthy:
        if (act) {
          core::KeyedDraws d(act_seed, step, i);
          const double g0 = d.gaussian(), g1 = d.gaussian();
          const Actuated out = actuate(lagged_[i], cmd_[i], dt_, a.response_time, a.velocity_noise, g0, g1,
                                       speed_limit_[i]);
          lagged_[i] = out.lagged;
          vel_[i] = out.executed;
        } else {
          vel_[i] = cmd_[i];
        }
        break;
      case FaultKind::kDrift: vel_[i] = drift_vel_[i]; break;
      default: vel_[i] = Vec2{}; break;
    }
    pos_[i] += vel_[i] * dt_;
  }
  ++step_;
  rebuildNeighbours();
}

formation::Pose Simulation::metricPose() const {
  if (!any_fault_) return formationPose();
  std::vector<formation::Pose> healthy;
  for (std::size_t i = 0; i < pose_.size(); ++i)
    if (health_[i] == FaultKind::kHealthy) healthy.push_back(pose_[i]);
  return healthy.empty() ? formationPose() : meanPose(healthy);
}

StateMetrics Simulation::evaluate() {
  if (any_fault_) {
    // Over the healthy agents only (docs/uncertainty.md).
    healthy_pos_.clear(), healthy_vel_.clear(), healthy_pose_.clear(), healthy_nearest_.clear();
    const std::vector<double>& nearest = safety_.nearestSquared();
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      if (health_[i] != FaultKind::kHealthy) continue;
      healthy_pos_.push_back(pos_[i]);
      healthy_vel_.push_back(vel_[i]);
      healthy_pose_.push_back(pose_[i]);
      healthy_nearest_.push_back(nearest[i]);
    }
    StateMetrics m;
    // No healthy agent left: nothing is covered or entered, and no two agents are close (the cap
    // r_sense, as for an agent without a neighbour), not a separation of 0.
    m.min_separation = agents_.r_sense;
    if (healthy_pos_.empty()) return m;
    if (!healthy_scorer_) healthy_scorer_ = std::make_unique<ShapeScorer>(*layers_, agents_.r_avoid);
    healthy_scorer_->score(meanPose(healthy_pose_), healthy_pos_, m.coverage, m.entering);
    m.uniformity = uniformityFromNearest(healthy_nearest_, agents_.r_sense, uniformity_scratch_);
    m.polarisation = polarisation(healthy_vel_);
    m.min_separation = safety_.lastMinSeparation();
    evaluatePlugins(healthy_pos_, healthy_vel_, meanPose(healthy_pose_), m);
    return m;
  }
  StateMetrics m;
  const formation::Pose pose = formationPose();
  scorer_->score(pose, pos_, m.coverage, m.entering);
  // The safety monitor already has each agent's nearest sensed neighbour for this state (nb_ is
  // symmetric), so this equals uniformity(pos_, nb_, r_sense) without a second pass over the lists.
  m.uniformity = uniformityFromNearest(safety_.nearestSquared(), agents_.r_sense, uniformity_scratch_);
  m.polarisation = polarisation(vel_);
  m.min_separation = safety_.lastMinSeparation();
  evaluatePlugins(pos_, vel_, pose, m);
  return m;
}

void Simulation::evaluatePlugins(std::span<const Vec2> pos, std::span<const Vec2> vel, const formation::Pose& pose,
                                 StateMetrics& m) const {
  const std::vector<MetricType>& metrics = MetricRegistry::instance().all();
  if (metrics.empty()) return;
  MetricSnapshot snap;
  snap.t = static_cast<double>(step_) * agents_.dt;
  snap.position = pos;
  snap.velocity = vel;
  snap.pose = pose;
  snap.layers = layers_.get();
  snap.agents = &agents_;
  snap.world = world_;
  m.plugin.reserve(metrics.size());
  for (const MetricType& metric : metrics) m.plugin.push_back(metric.compute(snap));
}

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  return runScenario(makeRunSetup(scenario), options);
}

RunResult runScenario(const RunSetup& setup, const RunOptions& options) {
  const Scenario& s = setup.scenario;
  requirePlanarRun(s);
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  result.seed = s.seed;
  result.scenario = s.name;
  result.planner_id = s.planner.id;
  result.planner_type = s.planner.type;
  result.controller = s.controller;
  result.n = s.n;

  // Moving obstacles (issue 14): the run moves its own copy of the world; static scenarios use the
  // setup's world untouched.
  std::optional<collision::ObstacleWorld> moving_world;
  if (setup.world->hasMotions()) {
    moving_world.emplace();
    for (const collision::Obstacle& o : s.obstacles) moving_world->add(o);
  }
  const collision::ObstacleWorld& world = moving_world ? *moving_world : *setup.world;

  // Plan. With unknown obstacles or replanning the planner plans on the swarm's map, a world of its
  // own (sim/replanner.h); otherwise on the run's world, once.
  const bool replanning = hasUnknownObstacles(s) || s.replan.enabled;
  std::optional<collision::ObstacleWorld> map_world;
  if (replanning) buildSwarmMap(s, map_world.emplace());
  result.dynamic = replanning || moving_world.has_value();
  planners::PlanningSpace space;
  space.world = map_world ? &*map_world : &world;
  space.bounds = s.bounds;
  std::unique_ptr<planners::Planner> planner = makePlanner(setup, space);
  std::optional<Replanner> replanner;
  {
    planners::PlanRequest req = planRequest(s, s.seed);
    req.cancel = options.cancel;
    if (replanning) {
      replanner.emplace(s, *map_world, world, *planner, req);
      result.plan = replanner->planInitial().result;
    } else {
      result.plan = planner->plan(req);
    }
  }
  const bool planned = planners::solved(result.plan.status) && !result.plan.path.empty();
  // Without a path the swarm has no reference: the initial state is recorded and nothing moves.
  const std::vector<Vec2> path = planned ? result.plan.path : std::vector<Vec2>{s.start};

  // The scenario layer: the parts of the Simulation from the setup and the placement.
  std::size_t resamples = 0;
  std::vector<Vec2> positions = placeAgents(s, world, &resamples);
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  Simulation sim(agents, std::move(positions), world, path, setup.layers, setup.controller,
                 swarmOptions(s, options.threads));
  const std::size_t n = sim.size();
  const std::size_t steps = planned ? s.steps() : 0;
  RunSummary& sum = result.summary;
  sum.initial_overlaps = sim.safety().currentContacts();
  sum.placement_resamples = resamples;
  sum.placement_mode = sim.placementMode();
  sum.cell_side_m = sim.layers().cellSide();
  std::size_t informed = 0;
  for (std::uint8_t f : sim.informed()) informed += f;
  sum.informed = informed;
  result.informed = sim.informed();

  const std::size_t records = steps / static_cast<std::size_t>(s.record_every) + 2;
  if (options.record_metrics) result.metrics.reserve(records);
  if (options.record_trajectories) {
    result.record_t.reserve(records);
    result.record_pos.reserve(records * n);
    result.record_vel.reserve(records * n);
  }
  double track_sum = 0.0;
  std::size_t track_count = 0;
  StateMetrics last;
  auto observe = [&](std::size_t k, bool force_record) {
    const bool record = force_record || k % static_cast<std::size_t>(s.record_every) == 0;
    if (options.metrics_every_step || record) {
      last = sim.evaluate();
      const double t = static_cast<double>(k) * s.dt;
      if (!sum.t_enter95_s && last.entering >= 0.95) sum.t_enter95_s = t;
      if (!sum.t_cover95_s && last.coverage >= 0.95) sum.t_cover95_s = t;
    }
    if (planned && !sim.referenceArrived()) {
      const double e = sim.path().distanceTo(sim.centroid());
      track_sum += e;
      ++track_count;
      sum.path_tracking_max_m = std::max(sum.path_tracking_max_m, e);
    }
    if (result.uncertain) {
      const double spread = sim.estimateSpread();
      result.max_estimate_spread_m = std::max(result.max_estimate_spread_m, spread);
      if (record) result.uncertainty.push_back({static_cast<double>(k) * s.dt, spread, sim.healthyCount()});
    }
    if (!record) return;
    const double t = static_cast<double>(k) * s.dt;
    if (options.record_metrics) {
      result.metrics.push_back({last, t});
    }
    if (options.record_trajectories) {
      result.record_t.push_back(t);
      result.record_pos.insert(result.record_pos.end(), sim.positions().begin(), sim.positions().end());
      result.record_vel.insert(result.record_vel.end(), sim.velocities().begin(), sim.velocities().end());
      result.record_pose.push_back(sim.metricPose());
    }
  };

  // Per-agent guidance around what the swarm's map knows (issue 29): one navigation field to the goal,
  // rebuilt whenever the map changes (a discovery, an obstacle appearing or leaving).
  std::optional<NavigationField> field;
  std::vector<std::uint8_t> field_presence;
  std::size_t field_discoveries = 0;
  auto mapPresence = [&] {
    std::vector<std::uint8_t> p;
    for (std::size_t o = 0; o < map_world->size(); ++o)
      p.push_back(map_world->present(o) && !map_world->hidden(o) ? 1 : 0);
    return p;
  };
  if (s.replan.enabled && s.replan.navigation_field && planned && !s.obstacles.empty()) {
    const double res = std::clamp(std::max(s.bounds.width(), s.bounds.height()) / 250.0, 0.2, 1.0);
    field.emplace(s.bounds, res);
    field_presence = mapPresence();
    field->build(*map_world, s.goal, 0.5 * s.agents.r_avoid);
    sim.setNavigationField(&*field);
    result.navigation_field = true;
  }
  result.uncertain = s.uncertainty.on();
  Vec2 last_centroid = healthyCentroid(sim.positions(), sim.health());
  // Obstacles present at the last step (to see the ones that appear: they push agents out of them).
  std::vector<std::uint8_t> was_present;
  if (moving_world)
    for (std::size_t o = 0; o < moving_world->size(); ++o) was_present.push_back(moving_world->present(o) ? 1 : 0);
  std::vector<std::size_t> appeared;
  const auto sim0 = std::chrono::steady_clock::now();
  observe(0, steps == 0);
  for (std::size_t k = 1; k <= steps; ++k) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      sum.cancelled = true;
      observe(sim.stepIndex(), true);
      break;
    }
    // Step k moves the agents from t = (k - 1) dt; they (and the collision count) see the world then.
    if (moving_world) {
      moving_world->setTime(static_cast<double>(k - 1) * s.dt);
      appeared.clear();
      for (std::size_t o = 0; o < was_present.size(); ++o) {
        const bool now = moving_world->present(o);
        if (now && !was_present[o]) appeared.push_back(o);
        was_present[o] = now ? 1 : 0;
      }
      if (!appeared.empty()) sum.appeared_over_agents += sim.pushOutOf(*moving_world, appeared);
    }
    sim.advance();
    observe(k, k == steps);
    if (result.dynamic) {
      const Vec2 c = healthyCentroid(sim.positions(), sim.health());
      sum.flown_path_m += distance(c, last_centroid);
      last_centroid = c;
    }
    if (replanner && k < steps) {
      SwarmSnapshot snap;
      snap.t = static_cast<double>(k) * s.dt;
      snap.positions = sim.positions();
      snap.health = sim.health();
      snap.reference = sim.negotiatedReference();
      snap.reference_arc = sim.referenceArc();
      snap.path = &sim.path();
      snap.formed = sim.referenceArrived() && last.entering >= s.success.entering;
      if (std::optional<std::vector<Vec2>> next = replanner->update(snap)) sim.switchPath(*next);
      if (field) {
        std::vector<std::uint8_t> now = mapPresence();
        if (now != field_presence || replanner->discoveries().size() != field_discoveries) {
          field_presence = std::move(now);
          field_discoveries = replanner->discoveries().size();
          field->build(*map_world, s.goal, 0.5 * s.agents.r_avoid);
        }
      }
    }
  }
  const auto sim1 = std::chrono::steady_clock::now();

  sum.steps = sim.stepIndex();
  sum.final_coverage = last.coverage;
  sum.final_entering = last.entering;
  sum.final_uniformity = last.uniformity;
  sum.final_polarisation = last.polarisation;
  sum.final_plugin = last.plugin;
  const SafetyMonitor& safety = sim.safety();
  sum.collisions = safety.collisions();
  sum.agent_collisions = safety.agentCollisions();
  sum.obstacle_collisions = safety.obstacleCollisions();
  sum.moving_obstacle_collisions = safety.movingObstacleCollisions();
  if (replanner) {
    result.plans = replanner->plans();
    result.discoveries = replanner->discoveries();
    sum.replans = replanner->replans();
    sum.planning_time_s = replanner->planningTime();
  } else if (result.dynamic) {
    result.plans.push_back({0.0, "initial", s.start, result.plan, planned});
    sum.planning_time_s = result.plan.time_s;
  }
  sum.max_simultaneous_contacts = safety.maxSimultaneous();
  sum.min_separation_m = safety.minSeparation();
  sum.min_obstacle_clearance_m = safety.minObstacleClearance();
  sum.path_tracking_error_m = track_count ? track_sum / static_cast<double>(track_count) : 0.0;
  const double within = s.success.within_s >= 0.0 ? s.success.within_s : s.duration;
  // success uses the scenario's thresholds (t_*95 use 0.95 by definition), so re-derive from rows
  // only when they differ; with the defaults the t_*95 times decide.
  if (s.success.entering == 0.95 && s.success.coverage == 0.95) {
    sum.success = planned && sum.t_enter95_s && sum.t_cover95_s && *sum.t_enter95_s <= within + 1e-9 &&
                  *sum.t_cover95_s <= within + 1e-9;
  } else {
    bool e = false, c = false;
    for (const MetricsRow& row : result.metrics) {
      if (row.t > within + 1e-9) break;
      e = e || row.entering >= s.success.entering;
      c = c || row.coverage >= s.success.coverage;
    }
    sum.success = planned && e && c;
  }
  // No collision either, unless the scenario relaxes it (success.allow_collisions).
  if (!s.success.allow_collisions && sum.collisions > sum.initial_overlaps) sum.success = false;
  // A swarm with no healthy agent left has formed nothing, whatever the thresholds say.
  if (result.uncertain && sim.healthyCount() == 0) sum.success = false;
  if (result.uncertain) {
    result.healthy_agents = sim.healthyCount();
    result.informed_lost_at_s = sim.informedLostAt();
    result.faults = sim.faultsSoFar();
  }
  result.final_positions = sim.positions();
  result.final_pose = sim.formationPose();
  const auto wall1 = std::chrono::steady_clock::now();
  sum.sim_time_s = std::chrono::duration<double>(sim1 - sim0).count();
  sum.wall_time_s = std::chrono::duration<double>(wall1 - wall0).count();
  return result;
}

}  // namespace swarmform::sim
