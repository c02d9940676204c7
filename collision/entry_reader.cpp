#include "collision/entry_reader.h"

#include <filesystem>

#include "core/error.h"

namespace swarmform::collision {

std::string EntryReader::prefixed(const std::string& problem) const {
  std::string prefix = source_.name;
  // append() rather than operator+ chains: GCC 12 reports a false -Wrestrict on those.
  if (!type_.empty()) prefix.append(prefix.empty() ? "" : " ").append("(").append(type_).append(")");
  return prefix.empty() ? problem : prefix + ": " + problem;
}

void EntryReader::fail(const std::string& key, const std::string& problem, const std::string& expected) const {
  throw core::InputError(source_.file, line(key), prefixed(problem), expected);
}

core::Vec3 EntryReader::point3(const std::string& key) const {
  fail(key, "3D points cannot be read from this input", "a 2D geometry");
}

std::vector<core::Vec3> EntryReader::points3(const std::string& key) const {
  fail(key, "3D points cannot be read from this input", "a 2D geometry");
}

std::string EntryReader::resolve(const std::string& path) const {
  std::filesystem::path p(path);
  if (p.is_absolute() || source_.base_dir.empty()) return p.string();
  return (std::filesystem::path(source_.base_dir) / p).lexically_normal().string();
}

}  // namespace swarmform::collision
