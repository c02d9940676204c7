// Run-time planner plugins (issue 3): dlopen a shared library and call its entry point
//   extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry* registry);
// The plugin calls registry->add(...) (and may use any other swarmform symbol the host executable
// exports: swarmform and test_planners are linked with ENABLE_EXPORTS). See docs/plugins.md.
//
// Registration is transactional: the entry point fills a scratch registry, and its types are copied
// into the real one only when the entry point succeeded and no type id collides. A failed plugin thus
// leaves the registry untouched and is unloaded again. A loaded plugin is never unloaded: its
// factories live in its code.
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>

#include "core/plugin_library.h"
#include "planners/registry.h"

namespace swarmform::planners {

namespace {

using EntryPoint = int (*)(PlannerRegistry*);

// Libraries already loaded into each registry, by canonical path: naming one plugin twice (say with
// --plugin and in a scenario's plugins: list) loads it once instead of failing on its own types.
class LoadedPlugins {
 public:
  static bool contains(const std::string& path, const PlannerRegistry& registry) {
    const std::lock_guard<std::mutex> lock(mutex());
    const auto& set = paths()[&registry];
    return set.count(key(path)) != 0;
  }
  static void add(const std::string& path, const PlannerRegistry& registry) {
    const std::lock_guard<std::mutex> lock(mutex());
    paths()[&registry].insert(key(path));
  }

 private:
  static std::string key(const std::string& path) { return core::pluginKey(path); }
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::map<const PlannerRegistry*, std::set<std::string>>& paths() {
    static std::map<const PlannerRegistry*, std::set<std::string>> p;
    return p;
  }
};

}  // namespace

void loadPlannerPlugin(const std::string& path, PlannerRegistry& registry) {
  if (path.empty()) core::failPlugin(path, "empty plugin path (expected PATH.so)");
  if (LoadedPlugins::contains(path, registry)) return;
  core::PluginLibrary library(path);  // closed again when loading fails
  void* symbol = library.symbol(SWARMFORM_PLUGIN_ENTRY_POINT);
  if (symbol == nullptr)
    core::failPlugin(path, std::string("no entry point ") + SWARMFORM_PLUGIN_ENTRY_POINT +
                               " (expected extern \"C\" int " SWARMFORM_PLUGIN_ENTRY_POINT
                               "(swarmform::planners::PlannerRegistry*)): " +
                               library.symbolError());
  const auto entry = reinterpret_cast<EntryPoint>(symbol);

  std::string error;
  {
    PlannerRegistry scratch;
    int rc = 0;
    try {
      rc = entry(&scratch);
    } catch (const std::exception& e) {
      error = std::string("entry point ") + SWARMFORM_PLUGIN_ENTRY_POINT + " threw: " + e.what();
    } catch (...) {
      error = std::string("entry point ") + SWARMFORM_PLUGIN_ENTRY_POINT + " threw a non-standard exception";
    }
    if (error.empty() && rc != 0)
      error = std::string("entry point ") + SWARMFORM_PLUGIN_ENTRY_POINT + " returned " + std::to_string(rc) +
              " (expected 0)";
    if (error.empty() && scratch.all().empty()) error = "registered no planner type";
    if (error.empty()) {
      for (const auto& [id, type] : scratch.all())
        if (registry.find(id) != nullptr) {
          error = "planner type '" + id + "' is already registered";
          break;
        }
    }
    if (error.empty()) {
      for (const auto& [id, type] : scratch.all()) {
        if (!type.factory) {
          error = "planner type '" + id + "' has no factory";
          break;
        }
      }
    }
    if (error.empty()) {
      for (const auto& [id, type] : scratch.all()) registry.add(type);
      LoadedPlugins::add(path, registry);
      library.keep();  // loaded for the registry's lifetime (the process)
      return;
    }
  }  // the scratch registry (and any plugin-made std::function in it) is gone before the library closes
  core::failPlugin(path, error);
}

}  // namespace swarmform::planners
