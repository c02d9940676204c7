#pragma once
// What an obstacle-geometry builder reads its scenario entry through. The getters throw the one-line
// `file:line: <name> (<type>): problem (expected ...)` InputErrors, so a builder never sees the file
// format. The scenario loader's implementation reads YAML (collision/yaml_entry_reader.h).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"

namespace swarmform::collision {

// Where a builder's input came from, for error messages and relative paths.
struct GeometrySource {
  std::string file;      // scenario file path (for "file:line: ..." errors)
  std::string base_dir;  // directory relative file references resolve against
  std::string name;      // obstacle label, e.g. "obstacles[3]"
  // The scenario's dimensions (docs/3d.md): in a 3D one, a 2D geometry is extruded between the
  // entry's `heights` (default [min_z, max_z], the map's), and a 3D geometry is allowed.
  int dimensions = 2;
  double min_z = 0.0, max_z = 0.0;
};

class EntryReader {
 public:
  explicit EntryReader(GeometrySource source, std::string type = {})
      : source_(std::move(source)), type_(std::move(type)) {}
  virtual ~EntryReader() = default;
  EntryReader(const EntryReader&) = delete;
  EntryReader& operator=(const EntryReader&) = delete;

  const GeometrySource& source() const { return source_; }
  // The obstacle type later errors name ("obstacles[3] (circle): ..."); buildObstacles sets it.
  void setType(std::string type) { type_ = std::move(type); }
  const std::string& type() const { return type_; }

  // 1-based line of the entry (empty key) or of the key's value; 0 when unknown.
  virtual int line(const std::string& key = {}) const = 0;
  virtual bool isMapping() const = 0;
  virtual bool has(const std::string& key) const = 0;
  // The value as written when it is one scalar (for messages like "radius -1 is negative").
  virtual std::optional<std::string> scalar(const std::string& key) const = 0;
  // Rejects keys other than `allowed` (and type, name, label): "unknown key 'k'" (expected one of: ...).
  virtual void checkKeys(const std::vector<std::string>& allowed) const = 0;

  // Typed getters. Without a fallback the key is required ("missing key 'k'", expected "k: <what>").
  virtual double number(const std::string& key) const = 0;
  virtual double number(const std::string& key, double fallback) const = 0;
  virtual bool boolean(const std::string& key, bool fallback) const = 0;
  virtual std::string text(const std::string& key) const = 0;                                 // a non-empty string
  virtual core::Vec2 point(const std::string& key) const = 0;                                 // [x, y]
  virtual std::vector<core::Vec2> points(const std::string& key) const = 0;                   // [[x, y], ...]
  virtual std::vector<std::vector<core::Vec2>> pointLists(const std::string& key) const = 0;  // [[[x, y], ...], ...]
  // 3D points (3D geometries). Not pure, so a reader written before 3D still builds; the defaults
  // refuse the key.
  virtual core::Vec3 point3(const std::string& key) const;                // [x, y, z]
  virtual std::vector<core::Vec3> points3(const std::string& key) const;  // [[x, y, z], ...]
  // Elements of the list at `key`, -1 when the value is not a list.
  virtual long listSize(const std::string& key) const = 0;
  // Element `index` of the list at `key` as a number; `what` names it in the error ("origin[2]").
  virtual double numberAt(const std::string& key, std::size_t index, const std::string& what) const = 0;

  // The top level of another file in the same format (a ROS map's YAML), as an entry with the same
  // name and type; relative paths in it resolve against its directory. Throws InputError naming
  // `path`: "cannot open the <what> (referenced from <file>:<line>)", or its syntax error.
  virtual std::unique_ptr<EntryReader> openFile(const std::string& path, const std::string& what) const = 0;
  // The mapping (or whatever is written) at `key` as an entry named "<name>.<key>" of the same type
  // and file; nullptr when the key is absent.
  virtual std::unique_ptr<EntryReader> child(const std::string& key) const = 0;

  // Throws InputError(source().file, line(key), "<name> (<type>): problem", expected).
  [[noreturn]] void fail(const std::string& key, const std::string& problem, const std::string& expected = "") const;
  // "<name> (<type>): problem" (just problem when both are empty).
  std::string prefixed(const std::string& problem) const;
  // Relative paths resolve against source().base_dir.
  std::string resolve(const std::string& path) const;

 private:
  GeometrySource source_;
  std::string type_;
};

}  // namespace swarmform::collision
