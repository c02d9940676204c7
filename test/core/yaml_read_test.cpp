// The shared YAML reading pieces: node lines (1-based, 0 for nodes without one), the syntax-error
// message, and how a scalar reads as a number.
#include "core/yaml_read.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

namespace swarmform::core {
namespace {

TEST(YamlRead, LineIsOneBasedAndZeroWithoutOne) {
  YAML::Node root = YAML::Load("a: 1\nb:\n  - 2\n  - 3\n");
  EXPECT_EQ(yamlLine(root), 1);
  EXPECT_EQ(yamlLine(root["a"]), 1);
  EXPECT_EQ(yamlLine(root["b"][1]), 4);
  EXPECT_EQ(yamlLine(YAML::Node(5)), 0);    // made in code
  EXPECT_EQ(yamlLine(root["missing"]), 0);  // non-const lookup: an undefined node, no mark
  const YAML::Node& croot = root;
  EXPECT_THROW(yamlLine(croot["nothing"]), YAML::InvalidNode);  // as YAML::Node::Mark()
}

TEST(YamlRead, SyntaxErrorNamesFileAndLine) {
  try {
    YAML::Load("a: 1\nb: [2, 3\n");
    FAIL() << "expected a parse error";
  } catch (const YAML::ParserException& e) {
    const InputError err = yamlSyntaxError("x.yaml", e);
    EXPECT_EQ(err.file(), "x.yaml");
    EXPECT_EQ(err.line(), e.mark.line + 1);
    EXPECT_GT(err.line(), 0);
    EXPECT_EQ(std::string(err.what()), "x.yaml:" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

TEST(YamlRead, NumbersAsYamlReadsThem) {
  double v = -1.0;
  EXPECT_EQ(readYamlNumber(YAML::Load("2.5"), v), YamlNumber::kOk);
  EXPECT_EQ(v, 2.5);
  EXPECT_EQ(readYamlNumber(YAML::Load("1e3"), v), YamlNumber::kOk);
  EXPECT_EQ(v, 1000.0);
  EXPECT_EQ(readYamlNumber(YAML::Load("abc"), v), YamlNumber::kNotNumber);
  EXPECT_EQ(readYamlNumber(YAML::Load("[1, 2]"), v), YamlNumber::kNotScalar);
  EXPECT_EQ(readYamlNumber(YAML::Load("{a: 1}"), v), YamlNumber::kNotScalar);
  EXPECT_EQ(readYamlNumber(YAML::Load("a: ~")["a"], v), YamlNumber::kNotScalar);
  EXPECT_EQ(readYamlNumber(YAML::Load(".inf"), v), YamlNumber::kNotFinite);
  EXPECT_TRUE(std::isinf(v));
  EXPECT_EQ(readYamlNumber(YAML::Load(".nan"), v), YamlNumber::kNotFinite);
}

}  // namespace
}  // namespace swarmform::core

namespace swarmform::core {
namespace {

// Issue 32: yaml-cpp keeps both pairs of a repeated key and a lookup sees only one of them.
TEST(YamlDuplicateKeys, RefusedNamingBothLines) {
  const YAML::Node nested = YAML::Load("a: 1\nb:\n  c: 2\n  d: 3\n  c: 4\n");
  try {
    refuseDuplicateKeys(nested, "f.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.yaml:5: key 'c' is given twice (lines 3 and 5) (expected each key once per mapping)");
  }
  // The same key in two different mappings is fine; so is a list of mappings with the same keys.
  EXPECT_NO_THROW(refuseDuplicateKeys(YAML::Load("a: {x: 1}\nb: {x: 2}\nl: [{x: 1}, {x: 2}]\n"), "f.yaml"));
  // Inside a list, and in flow style.
  EXPECT_THROW(refuseDuplicateKeys(YAML::Load("l:\n  - {x: 1, x: 2}\n"), "f.yaml"), InputError);
}

TEST(YamlDuplicateKeys, AnAliasIsWalkedOnce) {
  // 3 levels of 40 aliases each would be 64000 visits if every alias were walked again.
  std::string text = "a: &a {k: 1, l: 2}\nb: &b [";
  for (int i = 0; i < 40; ++i) text += std::string(i ? ", " : "") + "*a";
  text += "]\nc: &c [";
  for (int i = 0; i < 40; ++i) text += std::string(i ? ", " : "") + "*b";
  text += "]\nd: [";
  for (int i = 0; i < 40; ++i) text += std::string(i ? ", " : "") + "*c";
  text += "]\n";
  EXPECT_NO_THROW(refuseDuplicateKeys(YAML::Load(text), "f.yaml"));
}

}  // namespace
}  // namespace swarmform::core
