#pragma once
// The extension point for obstacle geometries: a scenario `type:` name -> builder.
// A new geometry is one .cpp file that defines a builder and registers it with
// one line in builtin_geometries.cpp (see docs/geometries.md "Adding an obstacle geometry").
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "collision/entry_reader.h"
#include "collision/obstacle.h"
#include "core/param_spec.h"

namespace swarmform::collision {

// A builder reads one obstacle entry (its keys already checked against the declared ones) and
// appends one or more obstacles. Errors go through entry.fail() (or InputError naming another file).
using GeometryBuilder = std::function<void(const EntryReader& entry, std::vector<Obstacle>& out)>;

// Which scenarios a geometry builds in. kPlanar: 2D pieces, in a 3D scenario extruded between the
// entry's `heights`; kSolid: 3D pieces (Obstacle::solids), in 3D scenarios only.
enum class GeometryDimensions { kPlanar, kSolid };
// "2D, 3D extruded" / "3D", as `swarmform list geometries` shows it.
const char* dimensionsLabel(GeometryDimensions d);

struct GeometryInfo {
  std::string type;
  std::string description;  // one line
  // The keys it reads, in the order error messages list them (besides type, name and label, which
  // every entry may carry). An empty default_value means the key is required. The registry checks
  // every given key against its spec (kind, range, enum choices) and that required keys are there
  // before the builder runs (validateEntry); the builder checks only what a spec cannot say (a
  // point's components > 0, a polygon being simple).
  std::vector<core::ParamSpec> params;
  GeometryBuilder build;
  GeometryDimensions dimensions = GeometryDimensions::kPlanar;
};

class GeometryRegistry {
 public:
  // The process-wide registry, filled with the built-in geometries on first use.
  static GeometryRegistry& instance();
  // Throws std::logic_error on an empty or duplicate type or a missing builder.
  void add(GeometryInfo info);
  // nullptr when unknown.
  const GeometryInfo* find(const std::string& type) const;
  const std::map<std::string, GeometryInfo>& all() const { return entries_; }
  // "box, circle, ..." for error messages: the types a scenario of `dimensions` takes (2: the 2D
  // geometries, so a 2D scenario's messages list what it can use; 3: every type).
  std::string typeList(int dimensions = 2) const;

 private:
  std::map<std::string, GeometryInfo> entries_;
};

// Checks an entry against the type's declared keys: a required key missing, a value of the wrong
// kind, a number out of its range or not an integer, an enum value not among the choices. Throws the
// entry's one-line InputError (file:line of the key).
void validateEntry(const EntryReader& entry, const GeometryInfo& info);

// Builds the obstacles of one entry through the registry: unknown `type` -> InputError listing the
// valid types; keys other than the type's declared ones -> InputError listing those; then
// validateEntry, then the builder.
void buildObstacles(EntryReader& entry, std::vector<Obstacle>& out);

// Registers every built-in geometry. A new geometry adds one line here (in builtin_geometries.cpp):
// `X(Ellipse)` calls `registerEllipseGeometry(registry)`, defined in its own .cpp file. Explicit
// calls, not static registrars, because a static library drops object files nobody references.
void registerBuiltinGeometries(GeometryRegistry& registry);

}  // namespace swarmform::collision
