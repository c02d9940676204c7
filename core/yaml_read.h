#pragma once
// The YAML reading pieces shared by every reader of a YAML input (scenarios, bench configs, obstacle
// entries, shape files, ROS map files): where a node is, for "file:line: ..." errors, and how a
// scalar reads as a number. Each reader words its own messages. No yaml-cpp include here: callers
// that hold YAML::Node include yaml-cpp themselves.
#include <string>

#include "core/error.h"

namespace YAML {
class Exception;
class Node;
}  // namespace YAML

namespace swarmform::core {

// 1-based line of `node` in its document; 0 when it has none (a node made in code, or a missing key
// read through a non-const node). A missing key read through a const node is not a node at all:
// like YAML::Node::Mark(), this throws YAML::InvalidNode for it.
int yamlLine(const YAML::Node& node);

// The error for a YAML document that does not parse: InputError(file, line of the error,
// "YAML syntax error: <yaml-cpp's message>").
InputError yamlSyntaxError(const std::string& file, const YAML::Exception& e);

// A scalar read as a number the way YAML reads it (yaml-cpp's as<double>: "1e3", "0x10", ".inf").
// Refuses a mapping that gives one key twice anywhere in the document under `root` (yaml-cpp keeps
// the first and silently drops the second): InputError(file, line of the second, "key 'k' is given
// twice (lines A and B)"). Each node is visited once, however often an alias repeats it.
void refuseDuplicateKeys(const YAML::Node& root, const std::string& file);

enum class YamlNumber {
  kOk,
  kNotScalar,  // a list, a mapping, or nothing
  kNotNumber,  // a scalar that is not a number
  kNotFinite,  // .inf, -.inf or .nan (`out` holds it)
};
YamlNumber readYamlNumber(const YAML::Node& node, double& out);

}  // namespace swarmform::core
