#include "core/yaml_read.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/yaml_errors.h"

namespace swarmform::core {

int yamlLine(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

InputError yamlSyntaxError(const std::string& file, const YAML::Exception& e) {
  return InputError(file, e.mark.line + 1, "YAML syntax error: " + yamlMessage(e));
}

void refuseDuplicateKeys(const YAML::Node& root, const std::string& file) {
  // Nodes by their place in the text: an alias is the anchored node itself, so it is walked once.
  std::set<std::pair<int, int>> visited;
  std::vector<YAML::Node> todo{root};
  while (!todo.empty()) {
    const YAML::Node node = todo.back();
    todo.pop_back();
    if (!node.IsDefined() || !(node.IsMap() || node.IsSequence())) continue;
    const YAML::Mark m = node.Mark();
    if (!visited.insert({m.pos, m.line}).second) continue;
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) todo.push_back(item);
      continue;
    }
    std::vector<std::pair<std::string, int>> keys;  // scalar keys and their lines
    for (auto it = node.begin(); it != node.end(); ++it) {
      todo.push_back(it->second);
      if (!it->first.IsScalar()) continue;
      const std::string& key = it->first.Scalar();
      const int line = yamlLine(it->first);
      for (const auto& [seen, seen_line] : keys)
        if (seen == key)
          throw InputError(file, line,
                           "key '" + (key.size() <= 80 ? key : key.substr(0, 80) + "...") + "' is given twice (lines " +
                               std::to_string(seen_line) + " and " + std::to_string(line) + ")",
                           "each key once per mapping");
      keys.emplace_back(key, line);
    }
  }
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
