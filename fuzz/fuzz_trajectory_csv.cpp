// libFuzzer target: obstacle trajectory files (collision/motion.h, `t,x,y,theta` CSV), parsed and
// then sampled through poseAt(), and the same bytes as a trajectory referenced from a motion entry.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/motion.h"
#include "collision/yaml_entry_reader.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputErrors([&] {
    std::istringstream in(text);
    collision::Motion m;
    m.kind = collision::Motion::Kind::kTrajectory;
    m.samples = collision::parseTrajectoryCsv(in, "fuzz.csv");
    for (std::size_t i = 1; i < m.samples.size(); ++i)
      if (!(m.samples[i].t > m.samples[i - 1].t)) __builtin_trap();  // the parser's promise
    const double t0 = m.samples.front().t, t1 = m.samples.back().t;
    for (double f : {-0.5, 0.0, 0.3, 0.5, 0.99, 1.0, 2.0}) (void)collision::poseAt(m, t0 + f * (t1 - t0));
  });
  fuzz::expectOnlyInputErrors([&] {
    fuzz::writeFile("fuzz_traj.csv", data, size);
    YAML::Node node = YAML::Load("{type: circle, center: [1, 1], radius: 0.5, motion: {trajectory: fuzz_traj.csv}}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]"}, out);
  });
  return 0;
}
