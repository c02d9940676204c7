#include "core/plugin_library.h"

#include <dlfcn.h>

#include <filesystem>

#include "core/error.h"

namespace swarmform::core {

namespace {

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string dlErrorText() {
  const char* e = dlerror();
  return e != nullptr ? e : "unknown dlopen error";
}

}  // namespace

void failPlugin(const std::string& path, const std::string& what) {
  // "plugin <path>" as the error's file keeps the message "plugin <path>: what".
  throw InputError(oneLine("plugin " + path), 0, oneLine(what));
}

std::string pluginKey(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : canonical.string();
}

PluginLibrary::PluginLibrary(const std::string& path) {
  dlerror();  // clear any stale error
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) failPlugin(path, "cannot load: " + dlErrorText());
}

PluginLibrary::~PluginLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* PluginLibrary::symbol(const char* name) {
  dlerror();
  void* s = dlsym(handle_, name);
  symbol_error_ = s == nullptr ? dlErrorText() : std::string();
  return s;
}

}  // namespace swarmform::core
