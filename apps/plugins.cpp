// --plugin PATH: each library registers its planners into the process-wide registry.
#include "apps/commands.h"
#include "planners/registry.h"

namespace swarmform::apps {

void loadPlugins(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) planners::loadPlannerPlugin(path, planners::PlannerRegistry::instance());
}

}  // namespace swarmform::apps
