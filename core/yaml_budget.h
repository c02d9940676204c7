#pragma once
// A budget on what one YAML document may expand to (issue 32). yaml-cpp keeps an alias as a
// reference, so a 100 KB file of `*ring` aliases parses at once but stands for tens of millions of
// nodes that every reader after it walks (an alias bomb). Every YAML input is checked against the
// budget right after parsing (and after `--set`), before anything walks it.
#include <cstddef>
#include <string>

namespace YAML {
class Node;
}  // namespace YAML

namespace swarmform::core {

// Nodes (scalars, lists, mappings; a key and its value are two) after alias expansion. The
// bundled scenarios have under 2,000; a 100,000-vertex polygon has 300,001.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

// Throws InputError(file, 0, "... expands to more than N YAML nodes ...") when `root` does; the
// walk stops at the budget, so it costs at most max_nodes steps whatever the document.
void checkYamlExpansion(const YAML::Node& root, const std::string& file, std::size_t max_nodes = kMaxYamlNodes);

}  // namespace swarmform::core
