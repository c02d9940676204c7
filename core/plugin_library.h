#pragma once
// A plugin's shared library, opened with dlopen: shared by the version-1 planner loader
// (planners/plugin_loader.cpp) and the loader of every kind (sim/plugin_loader.cpp).
#include <string>

namespace swarmform::core {

// "plugin <path>: <what>" as one line (an InputError: a plugin named on the command line or in a
// scenario is input).
[[noreturn]] void failPlugin(const std::string& path, const std::string& what);

// The key under which a library counts as loaded already: its canonical path where that resolves, so
// one plugin named twice (say with --plugin and in a scenario's plugins: list) is loaded once.
std::string pluginKey(const std::string& path);

class PluginLibrary {
 public:
  // RTLD_NOW: an unresolved symbol fails here, naming it, instead of crashing later; RTLD_LOCAL: two
  // plugins may define the same internal names. A library that does not open is
  // failPlugin(path, "cannot load: <the loader's message>").
  explicit PluginLibrary(const std::string& path);
  // Closed again unless keep() was called (a loaded plugin's code holds its registered types).
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  // The symbol's address, or null with symbolError() saying why.
  void* symbol(const char* name);
  const std::string& symbolError() const { return symbol_error_; }
  // The library stays loaded for the life of the process.
  void keep() { handle_ = nullptr; }

 private:
  void* handle_ = nullptr;
  std::string symbol_error_;
};

}  // namespace swarmform::core
