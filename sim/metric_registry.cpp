#include "sim/metric_registry.h"

#include <stdexcept>

namespace swarmform::sim {

namespace {

bool validName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

// Every name a built-in column already uses (metrics.csv, runs.csv, the leading runs.csv fields).
bool takenByBuiltin(const std::string& column) {
  if (column == "t" || column == "run" || column == "seed" || column == "success" || column == "error" ||
      column == "status" || column == "planner" || column == "scenario" || column == "version")
    return true;
  for (const StepMetricInfo& m : stepMetrics())
    if (column == m.column) return true;
  for (const RunFigureInfo& f : runFigures())
    if (f.column != nullptr && column == f.column) return true;
  return false;
}

}  // namespace

MetricRegistry& MetricRegistry::instance() {
  // Never destroyed: plugin functions live in libraries that may be unloaded at exit.
  static MetricRegistry* registry = new MetricRegistry;
  return *registry;
}

void MetricRegistry::add(MetricType type) {
  const std::string where = "metric registry: '" + type.name + "': ";
  if (!validName(type.name)) throw std::logic_error(where + "the name is not [a-z0-9_]+ (1 to 64 characters)");
  if (find(type.name) != nullptr) throw std::logic_error(where + "registered twice");
  if (takenByBuiltin(type.name) || takenByBuiltin(finalColumn(type)))
    throw std::logic_error(where + "the name or final_" + type.name + " is a built-in column");
  if (!type.compute) throw std::logic_error(where + "has no function");
  types_.push_back(std::move(type));
}

const MetricType* MetricRegistry::find(const std::string& name) const {
  for (const MetricType& t : types_)
    if (t.name == name) return &t;
  return nullptr;
}

std::string finalColumn(const MetricType& type) { return "final_" + type.name; }

}  // namespace swarmform::sim
