#pragma once
// The extension point for shape sources: a scenario's `shape: {type: NAME, ...}` -> a builder that
// makes the binary shape raster from declared numeric parameters (a star with N points, a ring of a
// given width, ...). Shapes from files and inline polygons (`shape.file`, `shape.polygon`) are read
// by the scenario loader itself; a source is for shapes that are computed.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/param_spec.h"
#include "formation/shape_raster.h"

namespace swarmform::formation {

// Parameter values by name (kReal and kInt parameters, an integer given as its value).
using ShapeParams = std::map<std::string, double>;

// Builds the raster from the full parameter set (every declared parameter present and in range).
// Throws std::invalid_argument with one line when the parameters make no shape.
using ShapeBuilder = std::function<ShapeRaster(const ShapeParams& params)>;

struct ShapeSourceType {
  std::string name;         // the `shape: type:` of a scenario
  std::string description;  // one line
  std::vector<core::ParamSpec> params;
  ShapeBuilder build;
};

class ShapeSourceRegistry {
 public:
  // The process-wide registry (no built-in source: plugins add them).
  static ShapeSourceRegistry& instance();
  // Throws std::logic_error on an empty or duplicate name, a missing builder, a parameter that is
  // not kReal or kInt, or a default outside its range.
  void add(ShapeSourceType type);
  const ShapeSourceType* find(const std::string& name) const;  // nullptr when unknown
  const std::vector<ShapeSourceType>& all() const { return types_; }
  std::string nameList() const;  // "a, b" ("none" when empty)
  // The full set: defaults filled in, every value checked (declared, finite, an integer for kInt, in
  // range; a parameter without default is required). Throws std::invalid_argument with one line.
  ShapeParams validate(const std::string& name, const ShapeParams& values) const;
  // validate(), the builder, and a check that the raster has a black cell.
  ShapeRaster create(const std::string& name, const ShapeParams& values) const;

 private:
  std::vector<ShapeSourceType> types_;
};

}  // namespace swarmform::formation
