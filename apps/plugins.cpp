// Planner plugins: --plugin PATH and the `plugins:` list of a scenario. Each library registers its
// planners into the process-wide registry. The scenario loader only records the paths it resolves; it
// hands each to the loader installed here (before it reads the planner section).
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <system_error>

#include "apps/commands.h"
#include "planners/registry.h"
#include "sim/scenario.h"

namespace swarmform::apps {

void loadScenarioPlugin(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (loaded.count(key)) return;
  planners::loadPlannerPlugin(path, planners::PlannerRegistry::instance());
  loaded.insert(key);
}

void loadPlugins(const std::vector<std::string>& paths) {
  sim::setPluginLoader(&loadScenarioPlugin);
  for (const std::string& path : paths) planners::loadPlannerPlugin(path, planners::PlannerRegistry::instance());
}

}  // namespace swarmform::apps
