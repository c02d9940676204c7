#pragma once
// The plugin interface (docs/plugins.md): a shared library defines one entry function that receives
// every registry and adds any mix of planners, obstacle geometries, controllers, metrics and shape
// sources. Written with the macro, which also stamps the library with the ABI version it was built
// against:
//
//   #include "sim/plugin.h"
//   SWARMFORM_PLUGIN(registries) {
//     registries.geometries.add({...});
//     return 0;  // non-zero: the plugin failed, nothing it registered is kept
//   }
//
// The loader refuses a library whose version differs from kPluginAbiVersion. This header declares
// the registries only; include the headers of the kinds a plugin registers (planners/registry.h,
// collision/geometry_registry.h, formation/controller.h, formation/shape_source.h,
// sim/metric_registry.h).
namespace swarmform {

namespace planners {
class PlannerRegistry;
}
namespace collision {
class GeometryRegistry;
}
namespace formation {
class ControllerRegistry;
class ShapeSourceRegistry;
}  // namespace formation
namespace sim {
class MetricRegistry;
}

// Raised whenever a type a plugin sees (the registries, the type structs, the snapshots) changes
// layout or meaning. Version 1 was the planner-only entry point swarmform_register_planners.
inline constexpr int kPluginAbiVersion = 2;

struct PluginRegistries {
  planners::PlannerRegistry& planners;
  collision::GeometryRegistry& geometries;
  formation::ControllerRegistry& controllers;
  sim::MetricRegistry& metrics;
  formation::ShapeSourceRegistry& shapes;
};

}  // namespace swarmform

// The two symbols the loader looks up.
#define SWARMFORM_PLUGIN_ABI_SYMBOL "swarmform_plugin_abi_version"
#define SWARMFORM_PLUGIN_ENTRY_SYMBOL "swarmform_plugin_register"

// Defines swarmform_plugin_abi_version() (returning the version this header has) and opens the
// definition of the entry function, whose body follows the macro.
#define SWARMFORM_PLUGIN(registries)                                                           \
  extern "C" __attribute__((visibility("default"))) int swarmform_plugin_abi_version() {       \
    return ::swarmform::kPluginAbiVersion;                                                     \
  }                                                                                            \
  extern "C" __attribute__((visibility("default"))) int swarmform_plugin_register(             \
      const ::swarmform::PluginRegistries& registries)
