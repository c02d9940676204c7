// Plugins: --plugin PATH (repeatable; a bare name is looked up in SWARMFORM_PLUGIN_PATH) and the
// `plugins:` list of a scenario. Each library registers its types into the process-wide registries
// (sim/plugin_loader.h). The scenario loader only records the paths it resolves; it hands each to the
// loader installed here (before it reads the sections that name plugin types).
#include <cstdlib>
#include <string>

#include "apps/commands.h"
#include "sim/plugin_loader.h"
#include "sim/scenario.h"

namespace swarmform::apps {

void loadScenarioPlugin(const std::string& path) { sim::loadPlugin(path, sim::processRegistries()); }

void loadPlugins(const std::vector<std::string>& paths) {
  sim::setPluginLoader(&loadScenarioPlugin);
  const char* search = std::getenv("SWARMFORM_PLUGIN_PATH");
  for (const std::string& path : paths)
    sim::loadPlugin(sim::resolvePluginPath(path, search != nullptr ? search : ""), sim::processRegistries());
}

}  // namespace swarmform::apps
