#pragma once
// The extension point for obstacle geometries: a scenario `type:` name -> builder.
// A new geometry is one .cpp file that defines a builder and registers it with
// one line in builtin_geometries.cpp (see README "Adding an obstacle geometry").
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "collision/obstacle.h"

namespace YAML {
class Node;
}

namespace swarmform::collision {

// Where a builder's input came from, for error messages and relative paths.
struct GeometrySource {
  std::string file;      // scenario file path (for "file:line: ..." errors)
  std::string base_dir;  // directory relative file references resolve against
  std::string name;      // obstacle label, e.g. "obstacles[3]"
};

// A builder reads one YAML mapping (the obstacle entry, including `type`) and appends one or more
// obstacles. It throws InputError naming source.file, the node's line and the offending key.
using GeometryBuilder =
    std::function<void(const YAML::Node& node, const GeometrySource& source, std::vector<Obstacle>& out)>;

struct GeometryInfo {
  std::string type;
  std::string description;  // one line
  std::string keys;         // the keys it reads, e.g. "center: [x, y], radius: m"
  GeometryBuilder build;
};

class GeometryRegistry {
 public:
  // The process-wide registry, filled with the built-in geometries on first use.
  static GeometryRegistry& instance();
  // Throws std::logic_error on a duplicate type.
  void add(GeometryInfo info);
  // nullptr when unknown.
  const GeometryInfo* find(const std::string& type) const;
  const std::map<std::string, GeometryInfo>& all() const { return entries_; }
  // "box, circle, ..." for error messages.
  std::string typeList() const;

 private:
  std::map<std::string, GeometryInfo> entries_;
};

// Builds the obstacles of one YAML entry through the registry; unknown `type` -> InputError listing
// the valid types.
void buildObstacles(const YAML::Node& node, const GeometrySource& source, std::vector<Obstacle>& out);

// Registers every built-in geometry. A new geometry adds one line here (in builtin_geometries.cpp):
// `registerEllipseGeometry(registry);`, its function defined in its own .cpp file. Explicit calls,
// not static registrars, because a static library drops object files nobody references.
void registerBuiltinGeometries(GeometryRegistry& registry);

}  // namespace swarmform::collision
