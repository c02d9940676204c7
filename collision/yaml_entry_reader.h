#pragma once
// The EntryReader over a yaml-cpp node: how the scenario loader (and the tests and fuzzers) hand an
// obstacle entry to the geometry registry. Only this header's users see YAML; the builders do not.
#include <memory>
#include <vector>

#include "collision/entry_reader.h"
#include "collision/obstacle.h"

namespace YAML {
class Node;
}

namespace swarmform::collision {

// A reader over one entry (a mapping with `type:`) of a YAML file named by source.file.
std::unique_ptr<EntryReader> yamlEntryReader(const YAML::Node& entry, const GeometrySource& source);

// buildObstacles(*yamlEntryReader(entry, source), out).
void buildObstacles(const YAML::Node& entry, const GeometrySource& source, std::vector<Obstacle>& out);

}  // namespace swarmform::collision
