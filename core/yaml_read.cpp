#include "core/yaml_read.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/yaml_errors.h"

namespace swarmform::core {

int yamlLine(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

InputError yamlSyntaxError(const std::string& file, const YAML::Exception& e) {
  return InputError(file, e.mark.line + 1, "YAML syntax error: " + yamlMessage(e));
}

YamlNumber readYamlNumber(const YAML::Node& node, double& out) {
  if (!node.IsScalar()) return YamlNumber::kNotScalar;
  try {
    out = node.as<double>();
  } catch (const YAML::Exception&) {
    return YamlNumber::kNotNumber;
  }
  return std::isfinite(out) ? YamlNumber::kOk : YamlNumber::kNotFinite;
}

}  // namespace swarmform::core
