// swarmform list planners|geometries|controllers|metrics|shapes: what the registries hold, with
// parameters, defaults, ranges and units, so a scenario can be written without reading the source, and
// where each type comes from ("built-in" or the plugin file). In --json every entry is named by "id"
// (the name a scenario uses), carries "origin", and every parameter says "required".
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "collision/geometry_registry.h"
#include "core/param_spec.h"
#include "formation/controller.h"
#include "formation/shape_source.h"
#include "planners/registry.h"
#include "sim/metric_registry.h"
#include "sim/plugin_loader.h"

namespace swarmform::apps {

namespace {

const char* kTopics = "planners, geometries, controllers, metrics, shapes";

using sim::PluginKind;
using sim::typeOrigin;

// "  origin: built-in" or "  origin: plugin path/lib.so".
std::string originLine(PluginKind kind, const std::string& name) {
  const std::string o = typeOrigin(kind, name);
  return "  origin: " + (o == "built-in" ? o : "plugin " + o) + "\n";
}

// "  name (kind, default D, [min, max], unit U): description"; "required" for a key without default.
std::string paramLine(const core::ParamSpec& p) {
  std::string s = "  " + p.name + " (" + core::kindName(p.kind) + ", ";
  s += p.default_value.empty() ? std::string("required") : "default " + p.default_value;
  const std::string range = core::rangeText(p);
  if (!range.empty()) s += ", " + range;
  if (!p.unit.empty()) s += ", unit " + p.unit;
  return s + "): " + p.description;
}

nlohmann::json paramsJson(const std::vector<core::ParamSpec>& specs) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : specs) {
    nlohmann::json pj = {{"name", p.name},
                         {"kind", core::kindName(p.kind)},
                         {"default", p.default_value},
                         {"required", p.default_value.empty()},  // an empty default marks a required key
                         {"description", p.description},
                         {"unit", p.unit}};
    if (core::hasRange(p)) {
      pj["min"] = p.min;
      pj["max"] = p.max;
      if (p.min_exclusive) pj["min_exclusive"] = true;
    }
    if (p.kind == core::ParamKind::kEnum) pj["choices"] = p.choices;
    params.push_back(pj);
  }
  return params;
}

std::string capabilities(const planners::Capabilities& c) {
  std::string s;
  auto add = [&s](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(c.optimizing, "optimizing");
  add(c.anytime, "anytime");
  add(c.deterministic, "deterministic");
  return s.empty() ? "none" : s;
}

void listPlanners(bool json) {
  const auto& all = planners::PlannerRegistry::instance().all();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& [id, t] : all) {
      j.push_back({{"id", id},
                   {"type", t.type},
                   {"description", t.description},
                   {"capabilities",
                    {{"optimizing", t.capabilities.optimizing},
                     {"anytime", t.capabilities.anytime},
                     {"deterministic", t.capabilities.deterministic}}},
                   {"dimensions", t.capabilities.plans_3d ? nlohmann::json::array({2, 3}) : nlohmann::json::array({2})},
                   {"params", paramsJson(t.params)},
                   {"origin", typeOrigin(PluginKind::kPlanner, id)}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Planner types (use the id as `planner:` in a scenario or with --planner; a scenario may declare\n"
               "instances `my_id: {type: ID, param: value}`):\n";
  for (const auto& [id, t] : all) {
    std::cout << "\n"
              << id << "  (type " << t.type << ")\n  " << t.description
              << "\n  capabilities: " << capabilities(t.capabilities)
              << "\n  dimensions: " << (t.capabilities.plans_3d ? "2D, 3D" : "2D") << "\n"
              << originLine(PluginKind::kPlanner, id);
    if (t.params.empty()) std::cout << "  parameters: none\n";
    for (const auto& p : t.params) std::cout << paramLine(p) << "\n";
  }
}

void listGeometries(bool json) {
  const auto& all = collision::GeometryRegistry::instance().all();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& [type, g] : all)
      j.push_back({{"id", type},
                   {"description", g.description},
                   {"dimensions", collision::dimensionsLabel(g.dimensions)},
                   {"params", paramsJson(g.params)},
                   {"origin", typeOrigin(PluginKind::kGeometry, type)}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Obstacle geometries (the `type:` of an obstacle entry; every entry may also carry `name:`; in a 3D\n"
               "scenario a 2D geometry also takes `heights: [z_min, z_max]`, default the map's):\n";
  for (const auto& [type, g] : all) {
    std::cout << "\n" << type << "\n  " << g.description << "\n" << originLine(PluginKind::kGeometry, type);
    for (const auto& p : g.params) std::cout << paramLine(p) << "\n";
    std::cout << "  dimensions: " << collision::dimensionsLabel(g.dimensions) << "\n";
  }
}

void listControllers(bool json) {
  const auto& all = formation::controllerTypes();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& c : all)
      j.push_back({{"id", c.name},
                   {"description", c.description},
                   {"default", c.name == formation::defaultControllerName()},
                   {"placement", c.placement},
                   {"params", paramsJson(c.params)},
                   {"origin", typeOrigin(PluginKind::kController, c.name)}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Formation controllers (`controller:` in a scenario or --controller):\n";
  for (const auto& c : all) {
    std::cout << "\n"
              << c.name << (c.name == formation::defaultControllerName() ? "  (default)" : "") << "\n  "
              << c.description << "\n  shape placement when `auto`: " << c.placement << "\n"
              << originLine(PluginKind::kController, c.name);
    for (const auto& p : c.params) std::cout << paramLine(p) << "\n";
  }
}

const char* betterName(sim::Better b) { return b == sim::Better::kHigher ? "higher" : "lower"; }

// The built-in step metrics (sim/metric_table.h) and the registered ones, in metrics.csv order.
void listMetrics(bool json) {
  const auto& plugins = sim::MetricRegistry::instance().all();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const sim::StepMetricInfo& m : sim::stepMetrics())
      j.push_back({{"id", m.column},
                   {"description", m.label},
                   {"unit", m.unit},
                   {"better", betterName(m.better)},
                   {"origin", "built-in"}});
    for (const sim::MetricType& m : plugins)
      j.push_back({{"id", m.name},
                   {"description", m.description},
                   {"unit", m.unit},
                   {"better", betterName(m.better)},
                   {"run_figure", sim::finalColumn(m)},
                   {"origin", typeOrigin(PluginKind::kMetric, m.name)}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Step metrics (metrics.csv columns; a plugin metric's final value is also the runs.csv column\n"
               "final_<id> and summary.json /final/<id>):\n";
  for (const sim::StepMetricInfo& m : sim::stepMetrics())
    std::cout << "\n" << m.column << "\n  " << m.label << (m.unit[0] ? std::string(", unit ") + m.unit : "")
              << ", " << betterName(m.better) << " is better\n  origin: built-in\n";
  for (const sim::MetricType& m : plugins)
    std::cout << "\n" << m.name << "\n  " << m.description << (m.unit.empty() ? "" : ", unit " + m.unit) << ", "
              << betterName(m.better) << " is better\n  run figure: " << sim::finalColumn(m) << "\n"
              << originLine(PluginKind::kMetric, m.name);
}

void listShapes(bool json) {
  const auto& all = formation::ShapeSourceRegistry::instance().all();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& t : all)
      j.push_back({{"id", t.name},
                   {"description", t.description},
                   {"params", paramsJson(t.params)},
                   {"origin", typeOrigin(PluginKind::kShape, t.name)}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Shape sources (`shape: {type: ID, ...}` in a scenario; besides them every scenario may give\n"
               "shape.file (PGM/PNG image or polygon YAML) or shape.polygon, built in):\n";
  if (all.empty()) std::cout << "\n(none registered; plugins add them)\n";
  for (const auto& t : all) {
    std::cout << "\n" << t.name << "\n  " << t.description << "\n" << originLine(PluginKind::kShape, t.name);
    for (const auto& p : t.params) std::cout << paramLine(p) << "\n";
  }
}

}  // namespace

Command addListCommand(CLI::App& app) {
  auto topic = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("list",
                                     "List what can be selected by name: planners (types, capabilities, "
                                     "parameters with defaults and ranges), geometries, controllers, metrics, shape sources");
  sub->add_option("topic", *topic, std::string("What to list: ") + kTopics)->required()->type_name("TOPIC");
  sub->add_flag("--json", *json, "print the registry as JSON");
  return Command{sub, [topic, json](const GlobalOptions&) -> int {
                   if (*topic == "planners") {
                     listPlanners(*json);
                   } else if (*topic == "geometries") {
                     listGeometries(*json);
                   } else if (*topic == "controllers") {
                     listControllers(*json);
                   } else if (*topic == "metrics") {
                     listMetrics(*json);
                   } else if (*topic == "shapes") {
                     listShapes(*json);
                   } else {
                     throw std::invalid_argument("list: unknown topic '" + *topic + "' (valid: " + kTopics + ")");
                   }
                   return 0;
                 }};
}

}  // namespace swarmform::apps
