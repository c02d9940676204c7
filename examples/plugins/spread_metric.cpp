// A metric plugin: `spread`, the mean distance of the agents from their centroid (m). It becomes a
// metrics.csv column, and its final value the runs.csv column final_spread, summary.json
// /final/spread and a column of the bench tables. A pure function of one snapshot.
#include <cmath>

#include "sim/metric_registry.h"
#include "sim/plugin.h"

namespace {

double spread(const swarmform::sim::MetricSnapshot& s) {
  if (s.position.empty()) return std::nan("");
  swarmform::core::Vec2 c{};
  for (const swarmform::core::Vec2& p : s.position) c += p;
  c = c / static_cast<double>(s.position.size());
  double sum = 0.0;
  for (const swarmform::core::Vec2& p : s.position) sum += std::sqrt((p - c).squaredNorm());
  return sum / static_cast<double>(s.position.size());
}

}  // namespace

SWARMFORM_PLUGIN(registries) {
  registries.metrics.add({"spread", "example plugin: mean distance of the agents from their centroid", "m",
                          swarmform::sim::Better::kLower, &spread});
  return 0;
}
