// The library-exception wrappers of core/json_errors.h and core/yaml_errors.h.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "core/json_errors.h"
#include "core/yaml_errors.h"

namespace swarmform::core {
namespace {

template <class F>
std::string jsonMessage(const std::string& text, F&& parse) {
  try {
    parse(text);
  } catch (const nlohmann::json::exception& e) {
    return jsonInputError("in.json", text, e, " (suffix)").what();
  }
  ADD_FAILURE() << "parsed: " << text;
  return "";
}

TEST(JsonErrors, NumberOverflowNamesItsLineWithoutTheLibraryPrefix) {
  const auto parse = [](const std::string& t) { const auto j = nlohmann::json::parse(t); };
  EXPECT_EQ(jsonMessage("{\n\"a\": [1,\n 1e999999999]}", parse),
            "in.json:3: number overflow parsing '1e999999999' (suffix) (expected numbers within the range of a double, "
            "|x| < 1.8e308)");
}

TEST(JsonErrors, SyntaxErrorNamesTheLineOfItsByte) {
  const auto parse = [](const std::string& t) { const auto j = nlohmann::json::parse(t); };
  EXPECT_EQ(jsonMessage("{\n\n  \"a\": nope}", parse).rfind("in.json:3: not valid JSON at byte ", 0), 0u);
  EXPECT_EQ(jsonMessage("[\"\xff\"]", parse).rfind("in.json:1: not valid JSON at byte ", 0), 0u);
}

TEST(JsonErrors, OtherKindsKeepTheMessageWithoutPrefix) {
  const auto at = [](const std::string& t) { (void)nlohmann::json::parse(t).at("missing"); };
  EXPECT_EQ(jsonMessage("{}", at), "in.json: key 'missing' not found (suffix)");
  const auto get = [](const std::string& t) { (void)nlohmann::json::parse(t).get<std::string>(); };
  EXPECT_EQ(jsonMessage("5", get), "in.json: type must be string, but is number (suffix)");
}

TEST(JsonErrors, LineAtByte) {
  EXPECT_EQ(lineAtByte("a\nb\nc", 0), 1);
  EXPECT_EQ(lineAtByte("a\nb\nc", 2), 2);
  EXPECT_EQ(lineAtByte("a\nb\nc", 100), 3);
}

TEST(YamlErrors, LibraryExceptionsBecomeInputErrorsWithTheLine) {
  const YAML::Node doc = YAML::Load("a: 1\nb: text\n");
  try {
    guardYaml("in.yaml", [&] { return doc["b"].as<int>(); });
    FAIL() << "converted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "in.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(std::string(e.what()).rfind("in.yaml:2: bad YAML: bad conversion", 0), 0u) << e.what();
  }
  // A scalar subscripted like a map: BadSubscript.
  const YAML::Node scalar = YAML::Load("5");
  EXPECT_THROW(guardYaml("in.yaml", [&] { return scalar["k"].IsDefined(); }), InputError);
  // Nesting past yaml-cpp's depth limit: its own message says "bad file".
  try {
    guardYaml("in.yaml", [] { return YAML::Load(std::string(3000, '[')); });
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("in.yaml:1: bad YAML: nesting reaches 500 levels", 0), 0u) << e.what();
  }
  // Values and InputErrors pass through unchanged.
  EXPECT_EQ(guardYaml("in.yaml", [&] { return doc["a"].as<int>(); }), 1);
  try {
    guardYaml("in.yaml", []() -> int { throw InputError("other.yaml", 4, "mine"); });
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "other.yaml:4: mine");
  }
}

}  // namespace
}  // namespace swarmform::core
