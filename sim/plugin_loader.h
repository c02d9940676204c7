#pragma once
// Loads plugins (sim/plugin.h) into registries, and remembers which library each type came from.
#include <string>
#include <vector>

#include "sim/plugin.h"

namespace swarmform::sim {

// The process-wide registries (each filled with its built-in types).
PluginRegistries processRegistries();

// dlopens `path` and runs its entry function against scratch registries; only when it returned 0,
// registered at least one type and no name collides are the types copied into `into` (so a failed
// plugin changes nothing and is unloaded again). A library built for another ABI version is refused.
// A library with only the version-1 entry point swarmform_register_planners is loaded as a planner
// plugin. Loading the same file again (any spelling of its path) is a no-op. Throws core::InputError
// with one line "plugin <path>: what".
void loadPlugin(const std::string& path, const PluginRegistries& into);

// The kinds of registered types, as `swarmform list` names them.
enum class PluginKind { kPlanner, kGeometry, kController, kMetric, kShape };
// The plugin file a type of the process-wide registries came from, "built-in" when none.
std::string typeOrigin(PluginKind kind, const std::string& name);

// Where `--plugin NAME` finds its library: NAME itself when it contains a '/' or exists; otherwise
// the first of DIR/NAME, DIR/libNAME.so, DIR/NAME.so over the directories of `search_path`
// (colon-separated, as SWARMFORM_PLUGIN_PATH); NAME unchanged when none exists (loading then fails
// naming it).
std::string resolvePluginPath(const std::string& name, const std::string& search_path);

}  // namespace swarmform::sim
