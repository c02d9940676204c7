// A metric and a shape source with hand-checkable results, for the CLI tests of issue 28:
// `agents_seen` is the number of agents in the snapshot (n for a run without faults), `test_block` a
// raster of cells x cells black cells.
#include "formation/shape_source.h"
#include "sim/metric_registry.h"
#include "sim/plugin.h"

SWARMFORM_PLUGIN(registries) {
  registries.metrics.add({"agents_seen", "test only: the number of agents in the snapshot", "",
                          swarmform::sim::Better::kHigher,
                          [](const swarmform::sim::MetricSnapshot& s) { return static_cast<double>(s.position.size()); }});
  registries.shapes.add({"test_block",
                         "test only: a full square of cells x cells",
                         {{"cells", swarmform::core::ParamKind::kInt, "10", 2, 100, {}, "side in cells", ""}},
                         [](const swarmform::formation::ShapeParams& p) {
                           swarmform::formation::ShapeRaster r;
                           r.width = r.height = static_cast<int>(p.at("cells"));
                           r.black.assign(static_cast<std::size_t>(r.width) * r.height, 1);
                           return r;
                         }});
  return 0;
}
