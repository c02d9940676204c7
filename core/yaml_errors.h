#pragma once
// yaml-cpp's own exceptions (syntax errors, BadSubscript, InvalidNode, BadConversion, DeepRecursion)
// turned into the project's input error at a loader's boundary, so a program using the library only
// ever sees core::InputError for bad input. Loaders keep their own precise messages for what they
// check; this is the last line for what yaml-cpp throws past them.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/exceptions.h>

#include <string>
#include <utility>

#include "core/error.h"

namespace swarmform::core {

// 1-based line of a yaml-cpp mark, 0 when it has none.
inline int yamlLine(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

// yaml-cpp's message for `e`, except where it misleads: nesting past its depth limit reports "bad file".
inline std::string yamlMessage(const YAML::Exception& e) {
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
    return "nesting reaches " + std::to_string(deep->depth()) + " levels (the parser's limit)";
  return e.msg;
}

// "file:line: bad YAML: <yaml-cpp's message>".
inline InputError yamlInputError(const std::string& file, const YAML::Exception& e) {
  return InputError(file, yamlLine(e.mark), "bad YAML: " + yamlMessage(e),
                    "a well-formed YAML document of the documented keys");
}

// Runs `body` (the reading of `file`) and returns its result; a yaml-cpp exception leaving it becomes
// yamlInputError(file, e). InputError and everything else pass unchanged.
template <class F>
decltype(auto) guardYaml(const std::string& file, F&& body) {
  try {
    return std::forward<F>(body)();
  } catch (const YAML::Exception& e) {
    throw yamlInputError(file, e);
  }
}

}  // namespace swarmform::core
