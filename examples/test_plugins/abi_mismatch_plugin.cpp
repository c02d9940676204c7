// A plugin built against another plugin ABI: what SWARMFORM_PLUGIN (sim/plugin.h) would define with
// kPluginAbiVersion = 1. The loader must refuse it with one line naming both versions, before its
// entry function runs (which would register a geometry).
#include "collision/geometry_registry.h"
#include "sim/plugin.h"

extern "C" __attribute__((visibility("default"))) int swarmform_plugin_abi_version() { return 1; }

extern "C" __attribute__((visibility("default"))) int swarmform_plugin_register(
    const swarmform::PluginRegistries& registries) {
  registries.geometries.add({"abi_mismatch_never", "must never be registered", {},
                             [](const swarmform::collision::EntryReader&, std::vector<swarmform::collision::Obstacle>&) {}});
  return 0;
}
