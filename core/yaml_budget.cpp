#include "core/yaml_budget.h"

#include <yaml-cpp/yaml.h>

#include <vector>

#include "core/error.h"

namespace swarmform::core {

void checkYamlExpansion(const YAML::Node& root, const std::string& file, std::size_t max_nodes) {
  // Iterative, counting a node when it is reached: an alias is walked (and counted) each time it is
  // used, and the stack never holds more than the budget.
  std::vector<YAML::Node> stack;
  std::size_t count = 0;
  auto reach = [&](const YAML::Node& n) {
    if (++count > max_nodes)
      throw InputError(file, 0,
                       "the YAML document expands to more than " + std::to_string(max_nodes) +
                           " nodes after its aliases are expanded (the budget of one YAML input)",
                       "at most " + std::to_string(max_nodes) + " nodes; write fewer `*alias` copies");
    if (n.IsSequence() || n.IsMap()) stack.push_back(n);
  };
  if (!root.IsDefined()) return;
  reach(root);
  while (!stack.empty()) {
    const YAML::Node n = stack.back();
    stack.pop_back();
    if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it) reach(*it);
    } else {
      for (auto it = n.begin(); it != n.end(); ++it) {
        reach(it->first);
        reach(it->second);
      }
    }
  }
}

}  // namespace swarmform::core
