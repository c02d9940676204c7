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
