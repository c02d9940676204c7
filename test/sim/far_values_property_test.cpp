// Far-away and huge values in every numeric key of a scenario (issue 32): FCL crashed (SIGSEGV in its
// bounding-volume tree) on an obstacle near |x| = 1e154, so every key is fed random finite doubles up
// to 1e308 and the whole load -> plan -> a few steps runs in this process: a signal fails the suite.
// An InputError is a correct answer, and so is a run; nothing else may escape.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/world_limits.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

// Every number of the scenario below, by name, with its sane value.
struct Slot {
  const char* name;
  double value;
};
const std::vector<Slot> kSlots = {
    {"b0", 0},        {"b1", 0},       {"b2", 50},      {"b3", 50},        {"sx", 10},       {"sy", 10},
    {"gx", 40},       {"gy", 40},      {"body", 0.2},   {"avoid", 1.5},    {"sense", 2.5},   {"vmax", 5},
    {"pcx", 10},      {"pcy", 10},     {"prad", 2},     {"pmin", 0.8},     {"dt", 0.05},     {"dur", 0.15},
    {"head", 0},      {"res", 0.05},   {"pv", 1},       {"cx", 25},        {"cy", 34},       {"cr", 1},
    {"bx", 32},       {"by", 15},      {"bw", 2},       {"bh", 3},         {"ba", 0.3},      {"qx", 15},
    {"qy", 35},       {"ex", 40},      {"ey", 20},      {"ea", 1},         {"eb", 2},        {"vx", 0.5},
    {"vy", 0},        {"wx", 20},      {"wy", 44},      {"ws", 1},         {"app", 0},       {"dis", 100},
    {"t0", 0},        {"x0", 35},      {"y0", 30},      {"th0", 0},        {"t1", 1},        {"x1", 36},
    {"y1", 31},       {"th1", 0.1},    {"lx", 5},       {"ly", 45},        {"lw", 0.5},      {"rs", 5},
    {"clr", 0.5},     {"rl", 3},       {"sr", 6},       {"pn", 0},         {"ifr", 0.2},     {"fx0", 9},
    {"fy0", 9},       {"fx1", 11},     {"fy1", 11},     {"wsuc", 5},       {"dsp", 0.1},     {"rsp", 0.1},
};

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The scenario with the slots' values; a trajectory file and a placement file are written beside it.
std::string scenarioText(const std::vector<double>& v, const std::filesystem::path& dir, bool file_placement) {
  auto at = [&](const char* name) {
    for (std::size_t i = 0; i < kSlots.size(); ++i)
      if (std::string(kSlots[i].name) == name) return num(v[i]);
    ADD_FAILURE() << name;
    return std::string("0");
  };
  test::writeText(dir / "traj.csv", "t,x,y,theta\n" + at("t0") + "," + at("x0") + "," + at("y0") + "," + at("th0") +
                                        "\n" + at("t1") + "," + at("x1") + "," + at("y1") + "," + at("th1") + "\n");
  test::writeText(dir / "place.csv", "x,y\n" + at("fx0") + "," + at("fy0") + "\n" + at("fx1") + "," + at("fy1") + "\n");
  const std::string placement =
      file_placement ? "{type: file, path: place.csv}"
                     : "{type: disc, center: [" + at("pcx") + ", " + at("pcy") + "], radius: " + at("prad") +
                           ", min_distance: " + at("pmin") + "}";
  const std::string p = at("pv");
  return "name: far\nseed: 1\n"
         "map: {bounds: [" + at("b0") + ", " + at("b1") + ", " + at("b2") + ", " + at("b3") + "]}\n"
         "start: [" + at("sx") + ", " + at("sy") + "]\ngoal: [" + at("gx") + ", " + at("gy") + "]\n"
         "swarm: {n: " + std::string(file_placement ? "2" : "4") + ", body_radius: " + at("body") + ", r_avoid: " +
         at("avoid") + ", r_sense: " + at("sense") + ", v_max: " + at("vmax") + ", informed_fraction: " + at("ifr") +
         ", placement: " + placement + "}\n"
         "dt: " + at("dt") + "\nduration: " + at("dur") + "\n"
         "shape: {polygon: [[0, 0], [" + p + ", 0], [" + p + ", " + p + "], [0, " + p + "]], resolution: " + at("res") +
         ", heading: " + at("head") + "}\n"
         "reference: {speed: " + at("rs") + "}\n"
         "planner: {id: coarse, clearance: " + at("clr") + ", instances: {coarse: {type: grid_astar, resolution: 1}}}\n"
         "sensing: {position_noise: " + at("pn") + "}\n"
         "actuation: {velocity_noise: " + at("pn") + "}\n"
         "faults: {drift_speed: " + at("dsp") + "}\n"
         "replan: {enabled: true, lookahead_m: " + at("rl") + ", sense_range: " + at("sr") + "}\n"
         "success: {within_s: " + at("wsuc") + "}\n"
         "obstacles:\n"
         "  - {type: circle, center: [" + at("cx") + ", " + at("cy") + "], radius: " + at("cr") + "}\n"
         "  - {type: box, center: [" + at("bx") + ", " + at("by") + "], size: [" + at("bw") + ", " + at("bh") +
         "], angle: " + at("ba") + "}\n"
         "  - {type: polygon, vertices: [[" + at("qx") + ", " + at("qy") + "], [17, 35], [16, 37]]}\n"
         "  - {type: ellipse, center: [" + at("ex") + ", " + at("ey") + "], radii: [" + at("ea") + ", " + at("eb") + "]}\n"
         "  - {type: polyline, points: [[" + at("lx") + ", " + at("ly") + "], [8, 45]], width: " + at("lw") + "}\n"
         "  - {type: circle, center: [30, 40], radius: 0.5, motion: {velocity: [" + at("vx") + ", " + at("vy") + "]}}\n"
         "  - {type: circle, center: [20, 42], radius: 0.5, motion: {waypoints: [[" + at("wx") + ", " + at("wy") +
         "]], speed: " + at("ws") + ", appear: " + at("app") + ", disappear: " + at("dis") + "}}\n"
         "  - {type: box, center: [35, 30], size: [1, 1], motion: {trajectory: traj.csv}, known: false}\n"
         "  - {type: point, position: [45, 5]}\n";
}

// A random finite double: sign, and magnitude 10^u with u uniform in [-5, 308] (|x| <= 1e308).
double hostileValue(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> exponent(-5.0, 308.0);
  const double mag = std::pow(10.0, exponent(rng));
  return (rng() & 1) ? -mag : mag;
}

TEST(FarValuesProperty, RandomHugeFiniteNumbersInEveryKeyNeverCrash) {
  const std::filesystem::path dir = test::tempDir("far_values");
  // The unchanged scenario loads and runs (so the cases below start from a valid one).
  std::vector<double> sane;
  for (const Slot& s : kSlots) sane.push_back(s.value);
  for (bool file : {false, true}) {
    const std::string text = scenarioText(sane, dir, file);
    ASSERT_NO_THROW(runScenario(loadScenarioFromString(text, "far.yaml", dir.string()))) << text;
  }
  std::mt19937_64 rng(32);
  const int cases = std::getenv("SWARMFORM_SANITIZER_BUILD") ? 150 : 600;
  int refused = 0, ran = 0;
  for (int c = 0; c < cases; ++c) {
    std::vector<double> v = sane;
    // Most cases change one key (each key's own check), some several at once.
    const int changes = c % 4 == 0 ? 1 + static_cast<int>(rng() % 6) : 1;
    for (int k = 0; k < changes; ++k) v[rng() % v.size()] = hostileValue(rng);
    // Every key once on its own as well, at +-1e308.
    if (c < 2 * static_cast<int>(kSlots.size())) {
      v = sane;
      v[static_cast<std::size_t>(c / 2)] = c % 2 ? -1e308 : 1e308;
    }
    const std::string text = scenarioText(v, dir, c % 3 == 2);
    try {
      Scenario s = loadScenarioFromString(text, "far.yaml", dir.string());
      if (s.steps() > 3) s.duration = 3.0 * s.dt;  // a few steps: the far values are in the world by then
      runScenario(s);
      ++ran;
    } catch (const core::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
    }
  }
  EXPECT_EQ(refused + ran, cases);
  EXPECT_GT(refused, cases / 2);  // most far values are refused at load
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::sim
