// Run-time plugins of every kind (sim/plugin.h). Registration is transactional, as for the version-1
// planner plugins (planners/plugin_loader.cpp, which still loads those): the entry function fills
// scratch registries, and their types are copied into the real ones only when it succeeded and no
// name collides. A loaded plugin is never unloaded: its builders and functions live in its code.
#include "sim/plugin_loader.h"

#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "collision/geometry_registry.h"
#include "core/plugin_library.h"
#include "formation/controller.h"
#include "formation/shape_source.h"
#include "planners/registry.h"
#include "sim/metric_registry.h"

namespace swarmform::sim {

namespace {

namespace fs = std::filesystem;

using AbiFunction = int (*)();
using EntryFunction = int (*)(const PluginRegistries&);
constexpr const char* kLegacyEntry = "swarmform_register_planners";

std::mutex& loaderMutex() {
  static std::mutex m;
  return m;
}

// Libraries loaded into each set of registries (by its planner registry), by canonical path.
std::map<const planners::PlannerRegistry*, std::set<std::string>>& loadedLibraries() {
  static auto* loaded = new std::map<const planners::PlannerRegistry*, std::set<std::string>>;
  return *loaded;
}

std::map<std::pair<PluginKind, std::string>, std::string>& origins() {
  static auto* o = new std::map<std::pair<PluginKind, std::string>, std::string>;
  return *o;
}

// The registries an entry function fills before anything is committed.
struct Scratch {
  planners::PlannerRegistry planners;
  collision::GeometryRegistry geometries;
  formation::ControllerRegistry controllers;
  MetricRegistry metrics;
  formation::ShapeSourceRegistry shapes;
  PluginRegistries view() { return {planners, geometries, controllers, metrics, shapes}; }
  bool empty() const {
    return planners.all().empty() && geometries.all().empty() && controllers.all().empty() && metrics.all().empty() &&
           shapes.all().empty();
  }
};

// The first name the scratch registries share with `into`, as "<kind> '<name>'"; empty when none.
std::string firstCollision(const Scratch& s, const PluginRegistries& into) {
  for (const auto& [id, t] : s.planners.all())
    if (into.planners.find(id) != nullptr) return "planner type '" + id + "'";
  for (const auto& [id, g] : s.geometries.all())
    if (into.geometries.find(id) != nullptr) return "geometry '" + id + "'";
  for (const auto& c : s.controllers.all())
    if (into.controllers.find(c.name) != nullptr) return "controller '" + c.name + "'";
  for (const auto& m : s.metrics.all())
    if (into.metrics.find(m.name) != nullptr) return "metric '" + m.name + "'";
  for (const auto& sh : s.shapes.all())
    if (into.shapes.find(sh.name) != nullptr) return "shape source '" + sh.name + "'";
  return {};
}

void commit(const Scratch& s, const PluginRegistries& into, const std::string& path) {
  auto& o = origins();
  for (const auto& [id, t] : s.planners.all()) into.planners.add(t), o[{PluginKind::kPlanner, id}] = path;
  for (const auto& [id, g] : s.geometries.all()) into.geometries.add(g), o[{PluginKind::kGeometry, id}] = path;
  for (const auto& c : s.controllers.all()) into.controllers.add(c), o[{PluginKind::kController, c.name}] = path;
  for (const auto& m : s.metrics.all()) into.metrics.add(m), o[{PluginKind::kMetric, m.name}] = path;
  for (const auto& sh : s.shapes.all()) into.shapes.add(sh), o[{PluginKind::kShape, sh.name}] = path;
}

// The version-1 planner plugin: loaded by the planner loader, its new types recorded as its own.
void loadLegacyPlannerPlugin(const std::string& path, const PluginRegistries& into) {
  const std::vector<std::string> before = into.planners.typeIds();
  planners::loadPlannerPlugin(path, into.planners);
  const std::set<std::string> old(before.begin(), before.end());
  for (const std::string& id : into.planners.typeIds())
    if (old.count(id) == 0) origins()[{PluginKind::kPlanner, id}] = path;
}

}  // namespace

PluginRegistries processRegistries() {
  return {planners::PlannerRegistry::instance(), collision::GeometryRegistry::instance(),
          formation::ControllerRegistry::instance(), MetricRegistry::instance(),
          formation::ShapeSourceRegistry::instance()};
}

void loadPlugin(const std::string& path, const PluginRegistries& into) {
  if (path.empty()) core::failPlugin(path, "empty plugin path (expected PATH.so)");
  const std::lock_guard<std::mutex> lock(loaderMutex());
  std::set<std::string>& loaded = loadedLibraries()[&into.planners];
  const std::string key = core::pluginKey(path);
  if (loaded.count(key) != 0) return;

  core::PluginLibrary library(path);  // closed again when loading fails
  void* entry_symbol = library.symbol(SWARMFORM_PLUGIN_ENTRY_SYMBOL);
  if (entry_symbol == nullptr) {
    if (library.symbol(kLegacyEntry) == nullptr)
      core::failPlugin(path, std::string("no entry point ") + SWARMFORM_PLUGIN_ENTRY_SYMBOL +
                                 " (expected a plugin written with SWARMFORM_PLUGIN from sim/plugin.h, or a "
                                 "version-1 planner plugin's " + kLegacyEntry + ")");
    loadLegacyPlannerPlugin(path, into);  // the planner loader holds its own handle to the library
    loaded.insert(key);
    return;
  }
  void* abi_symbol = library.symbol(SWARMFORM_PLUGIN_ABI_SYMBOL);
  if (abi_symbol == nullptr)
    core::failPlugin(path, std::string("defines ") + SWARMFORM_PLUGIN_ENTRY_SYMBOL + " but not " +
                               SWARMFORM_PLUGIN_ABI_SYMBOL + " (expected the SWARMFORM_PLUGIN macro of sim/plugin.h)");
  const int version = reinterpret_cast<AbiFunction>(abi_symbol)();
  if (version != kPluginAbiVersion)
    core::failPlugin(path, "built for plugin ABI version " + std::to_string(version) + ", this swarmform has version " +
                               std::to_string(kPluginAbiVersion) +
                               " (rebuild the plugin against this swarmform's headers)");
  const auto entry = reinterpret_cast<EntryFunction>(entry_symbol);
  std::string error;
  {
    Scratch scratch;
    int rc = 0;
    const std::string name = std::string("entry point ") + SWARMFORM_PLUGIN_ENTRY_SYMBOL;
    try {
      rc = entry(scratch.view());
    } catch (const std::exception& e) {
      error = name + " threw: " + e.what();
    } catch (...) {
      error = name + " threw a non-standard exception";
    }
    if (error.empty() && rc != 0) error = name + " returned " + std::to_string(rc) + " (expected 0)";
    if (error.empty() && scratch.empty()) error = "registered no type";
    for (const auto& [id, t] : scratch.planners.all())
      if (error.empty() && !t.factory) error = "planner type '" + id + "' has no factory";
    if (error.empty()) {
      const std::string taken = firstCollision(scratch, into);
      if (!taken.empty()) error = taken + " is already registered";
    }
    if (error.empty()) {
      commit(scratch, into, path);
      loaded.insert(key);
      library.keep();  // loaded for the life of the process
      return;
    }
  }  // the scratch registries (and any plugin-made std::function in them) are gone before the library closes
  core::failPlugin(path, error);
}

std::string typeOrigin(PluginKind kind, const std::string& name) {
  const std::lock_guard<std::mutex> lock(loaderMutex());
  const auto it = origins().find({kind, name});
  return it == origins().end() ? std::string("built-in") : it->second;
}

std::string resolvePluginPath(const std::string& name, const std::string& search_path) {
  std::error_code ec;
  if (name.empty() || name.find('/') != std::string::npos || fs::exists(name, ec)) return name;
  std::size_t begin = 0;
  while (begin <= search_path.size()) {
    std::size_t end = search_path.find(':', begin);
    if (end == std::string::npos) end = search_path.size();
    const std::string dir = search_path.substr(begin, end - begin);
    if (!dir.empty()) {
      for (const std::string& file : {name, "lib" + name + ".so", name + ".so"}) {
        const fs::path candidate = fs::path(dir) / file;
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
      }
    }
    begin = end + 1;
  }
  return name;
}

}  // namespace swarmform::sim
