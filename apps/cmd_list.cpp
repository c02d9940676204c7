// swarmform list planners|geometries|controllers: what the registries hold, with parameters,
// defaults and ranges, so a scenario can be written without reading the source.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "apps/commands.h"
#include "collision/geometry_registry.h"
#include "formation/controller.h"
#include "planners/registry.h"

namespace swarmform::apps {

namespace {

const char* kTopics = "planners, geometries, controllers";

std::string kindName(planners::ParamKind k) {
  switch (k) {
    case planners::ParamKind::kReal:
      return "real";
    case planners::ParamKind::kInt:
      return "int";
    case planners::ParamKind::kBool:
      return "bool";
    case planners::ParamKind::kEnum:
      return "enum";
  }
  return "?";
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string range(const planners::ParamSpec& p) {
  switch (p.kind) {
    case planners::ParamKind::kReal:
    case planners::ParamKind::kInt:
      return "[" + num(p.min) + ", " + num(p.max) + "]";
    case planners::ParamKind::kBool:
      return "true|false";
    case planners::ParamKind::kEnum: {
      std::string s;
      for (const auto& c : p.choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
  }
  return "";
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
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : t.params) {
        nlohmann::json pj = {
            {"name", p.name}, {"kind", kindName(p.kind)}, {"default", p.default_value}, {"description", p.description}};
        if (p.kind == planners::ParamKind::kReal || p.kind == planners::ParamKind::kInt) {
          pj["min"] = p.min;
          pj["max"] = p.max;
        }
        if (p.kind == planners::ParamKind::kEnum) pj["choices"] = p.choices;
        params.push_back(pj);
      }
      j.push_back({{"id", id},
                   {"type", t.type},
                   {"description", t.description},
                   {"capabilities",
                    {{"optimizing", t.capabilities.optimizing},
                     {"anytime", t.capabilities.anytime},
                     {"deterministic", t.capabilities.deterministic}}},
                   {"params", params}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "Planner types (use the id as `planner:` in a scenario or with --planner; a scenario may declare\n"
               "instances `my_id: {type: ID, param: value}`):\n";
  for (const auto& [id, t] : all) {
    std::cout << "\n"
              << id << "  (type " << t.type << ")\n  " << t.description
              << "\n  capabilities: " << capabilities(t.capabilities) << "\n";
    if (t.params.empty()) std::cout << "  parameters: none\n";
    for (const auto& p : t.params)
      std::cout << "  " << p.name << " (" << kindName(p.kind) << ", default " << p.default_value << ", " << range(p)
                << "): " << p.description << "\n";
  }
}

void listGeometries() {
  std::cout << "Obstacle geometries (the `type:` of an obstacle entry):\n";
  for (const auto& [type, g] : collision::GeometryRegistry::instance().all())
    std::cout << "\n" << type << "\n  " << g.description << "\n  keys: " << g.keys << "\n";
}

void listControllers() {
  std::cout << "Formation controllers (`controller:` in a scenario or --controller):\n";
  for (const auto& c : formation::controllerTypes()) {
    std::cout << "\n" << c.name << "\n  " << c.description << "\n";
    for (const auto& g : c.gains)
      std::cout << "  " << g.name << " (default " << num(g.default_value) << "): " << g.description << "\n";
  }
}

}  // namespace

Command addListCommand(CLI::App& app) {
  auto topic = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("list",
                                     "List what can be selected by name: planners (types, capabilities, "
                                     "parameters with defaults and ranges), geometries, controllers");
  sub->add_option("topic", *topic, std::string("What to list: ") + kTopics)->required()->type_name("TOPIC");
  sub->add_flag("--json", *json, "planners: print the registry as JSON");
  return Command{sub, [topic, json](const GlobalOptions&) -> int {
                   if (*topic == "planners") {
                     listPlanners(*json);
                   } else if (*topic == "geometries") {
                     listGeometries();
                   } else if (*topic == "controllers") {
                     listControllers();
                   } else {
                     throw std::invalid_argument("list: unknown topic '" + *topic + "' (valid: " + kTopics + ")");
                   }
                   return 0;
                 }};
}

}  // namespace swarmform::apps
