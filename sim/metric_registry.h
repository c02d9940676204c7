#pragma once
// The extension point for metrics: a name -> a function of one recorded state of the swarm. A
// registered metric is a column of metrics.csv (its value at every recorded state), and its value at
// the final state is the run figure `final_<name>` of runs.csv and the sweep tables and
// `/final/<name>` of summary.json. The built-in metrics are the tables of sim/metric_table.h; the
// registry holds the metrics plugins add, after those, in registration order.
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "formation/controller.h"
#include "formation/shape_layers.h"
#include "sim/metric_table.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::sim {

// One state, read-only: what a metric may look at. Over the healthy agents when faults are on.
struct MetricSnapshot {
  double t = 0.0;  // s
  std::span<const core::Vec2> position;
  std::span<const core::Vec2> velocity;
  formation::Pose pose;  // the formation pose the built-in shape metrics use
  const formation::ShapeLayers* layers = nullptr;
  const formation::AgentParams* agents = nullptr;
  const collision::ObstacleWorld* world = nullptr;  // the run's world (never null in a run)
};

// Must be a pure function of the snapshot (called from the run's thread; several runs of a sweep call
// it at once from their own threads). NaN: no value for this state.
using MetricFunction = std::function<double(const MetricSnapshot& snapshot)>;

struct MetricType {
  std::string name;         // [a-z0-9_]+: the metrics.csv column; the run figure is final_<name>
  std::string description;  // one line
  std::string unit;         // SI unit, "" for a rate or a count
  Better better = Better::kHigher;
  MetricFunction compute;
};

class MetricRegistry {
 public:
  // The process-wide registry (empty until a plugin adds a metric).
  static MetricRegistry& instance();
  // Throws std::logic_error on a bad or duplicate name (also against the built-in columns), or a
  // missing function.
  void add(MetricType type);
  const MetricType* find(const std::string& name) const;  // nullptr when unknown
  const std::vector<MetricType>& all() const { return types_; }
  bool empty() const { return types_.empty(); }

 private:
  std::vector<MetricType> types_;
};

// The runs.csv / sweep-table column of a registered metric's final value: "final_<name>".
std::string finalColumn(const MetricType& type);

}  // namespace swarmform::sim
