// `swarmform list` shows every parameter of every extension point in one shape (kind, default,
// range, unit, meaning), and the docs tables agree with the registries.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "collision/geometry_registry.h"
#include "core/param_spec.h"
#include "formation/controller.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::runSwarmform;
using swarmform::test::slurp;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_list_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string listed(const std::string& topic) {
  const auto r = runSwarmform("list " + topic, scratch());
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out;
}

TEST(ListParams, TextShowsKindDefaultRangeAndUnit) {
  const std::string c = listed("controllers");
  EXPECT_NE(c.find("guided  (default)\n"), std::string::npos) << c;  // issue 12: the default controller
  EXPECT_NE(c.find("  c1 (real, default 50, [0, 1000], unit m/s): entering gain"), std::string::npos) << c;
  EXPECT_NE(c.find("  lag (real, default 0.1, (0, 1]): first-order lag"), std::string::npos) << c;
  EXPECT_NE(c.find("  shape placement when `auto`: travel\n"), std::string::npos) << c;
  const std::string g = listed("geometries");
  EXPECT_NE(g.find("circle\n  a disc\n  origin: built-in\n  center (point, required, unit m): centre of the disc\n"
                   "  radius (real, required, [0, inf], unit m): radius of the disc\n"),
            std::string::npos)
      << g;
  EXPECT_NE(g.find("  free_thresh (real, default 0.196, [0, 1]): "), std::string::npos) << g;
  // Planner lines keep their earlier form; a unit, where declared, is a new last field.
  const std::string p = listed("planners");
  EXPECT_NE(p.find("  connectivity (enum, default 8, 4|8): neighbours per cell"), std::string::npos) << p;
  EXPECT_NE(p.find("  resolution (real, default 0.5, [0.0001, 1e+06], unit m): cell side"), std::string::npos) << p;
}

TEST(ListParams, JsonForEveryTopic) {
  const auto c = nlohmann::json::parse(listed("controllers --json"));
  ASSERT_TRUE(c.is_array());
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c[0]["id"], "guided");  // issue 12: the default controller
  EXPECT_EQ(c[0]["default"], true);
  EXPECT_EQ(c[2]["placement"], "travel");
  EXPECT_EQ(c[0]["params"][0]["name"], "c1");
  EXPECT_EQ(c[0]["params"][0]["unit"], "m/s");
  EXPECT_EQ(c[0]["params"][0]["max"], 1000.0);
  const auto g = nlohmann::json::parse(listed("geometries --json"));
  bool saw_circle = false;
  for (const auto& t : g) {
    if (t["id"] != "circle") continue;
    saw_circle = true;
    ASSERT_EQ(t["params"].size(), 2u);
    EXPECT_EQ(t["params"][0]["kind"], "point");
    EXPECT_EQ(t["params"][1]["name"], "radius");
    EXPECT_EQ(t["params"][1]["default"], "");
    EXPECT_EQ(t["params"][1]["required"], true);
  }
  EXPECT_TRUE(saw_circle);
  const auto p = nlohmann::json::parse(listed("planners --json"));
  ASSERT_TRUE(p.is_array());
  EXPECT_TRUE(p[0]["params"].is_array());
  // Issue 31: one key names every entry, and every parameter says whether it is required.
  for (const auto& topic : {c, g, p})
    for (const auto& entry : topic) {
      EXPECT_TRUE(entry.contains("id") && entry["id"].is_string()) << entry.dump();
      for (const auto& param : entry["params"]) EXPECT_TRUE(param["required"].is_boolean()) << param.dump();
    }
}

// Issue 31: keys a builder treats as optional are not listed as required (holes, mode).
TEST(ListParams, OptionalKeysAreNotRequired) {
  const std::string text = listed("geometries");
  EXPECT_EQ(text.find("holes (list, required"), std::string::npos) << text;
  EXPECT_EQ(text.find("mode (text, required"), std::string::npos) << text;
  EXPECT_NE(text.find("  vertices (points, required"), std::string::npos) << text;
  const auto g = nlohmann::json::parse(listed("geometries --json"));
  for (const auto& t : g)
    for (const auto& param : t["params"]) {
      if (param["name"] == "holes" || param["name"] == "mode") {
        EXPECT_EQ(param["required"], false) << t["id"];
      }
    }
}

std::string doc(const std::string& name) { return slurp(fs::path(SWARMFORM_SOURCE_DIR) / "docs" / name); }

// The row of the table in `text` whose first cell is `name` in backquotes.
std::string row(const std::string& text, const std::string& name) {
  const std::size_t at = text.find("\n| `" + name + "` |");
  if (at == std::string::npos) return "";
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

TEST(ListParams, ControllerDocsTablesMatchTheRegistry) {
  const std::string text = doc("controllers.md");
  for (const auto& t : swarmform::formation::controllerTypes()) {
    const std::size_t begin = text.find("## `" + t.name + "`");
    ASSERT_NE(begin, std::string::npos) << t.name;
    const std::string section = text.substr(begin, text.find("\n## ", begin + 1) - begin);
    for (const auto& g : t.params) {
      const std::string r = row(section, g.name);
      EXPECT_EQ(r.rfind("| `" + g.name + "` | " + g.default_value, 0), 0u) << t.name << "." << g.name << ": " << r;
      EXPECT_NE(r.find(" | " + swarmform::core::rangeText(g) + " | " + g.unit + (g.unit.empty() ? "| " : " | ")),
                std::string::npos)
          << t.name << "." << g.name << ": " << r;
    }
  }
}

TEST(ListParams, GeometryDocsTableNamesEveryDeclaredKey) {
  const std::string text = doc("geometries.md");
  for (const auto& [type, info] : swarmform::collision::GeometryRegistry::instance().all()) {
    const std::string r = row(text, type);
    ASSERT_FALSE(r.empty()) << type;
    for (const auto& k : info.params) EXPECT_NE(r.find("`" + k.name), std::string::npos) << type << "." << k.name;
  }
}

}  // namespace
