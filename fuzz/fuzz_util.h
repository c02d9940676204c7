#pragma once
// Shared by the libFuzzer targets: a per-process scratch folder, writing the input to a file there,
// and the one rule every target applies: bad input may throw core::InputError (the project's one error
// type for bad input; the CLI prints it and exits 2) and nothing else. Any other exception (a
// third-party library's own, std::invalid_argument, std::runtime_error), a crash, a sanitizer report,
// a leak or a hang is a finding. Every finding is kept in fuzz/regressions/<target>/ and replayed by
// the unit tests of the loader's folder.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace swarmform::fuzz {
using namespace swarmform::core;

// A fresh folder under $TMPDIR (or /tmp), one per fuzzing process, removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/swarmform_fuzz_XXXXXX";
    if (::mkdtemp(templ.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return std::filesystem::path(templ);
  }();
  return dir;
}

// Writes `data` to scratchDir()/name and returns the path.
inline std::string writeFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratchDir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p.string();
}

inline std::string writeFile(const std::string& name, const std::string& text) {
  return writeFile(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// Copies a file of the repository (seed data a target's input refers to) into the scratch folder.
inline void copyIntoScratch(const std::string& repo_relative, const std::string& name) {
  std::error_code ec;
  std::filesystem::copy_file(std::string(SWARMFORM_SOURCE_DIR) + "/" + repo_relative, scratchDir() / name,
                             std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) {
    std::fprintf(stderr, "fuzz: cannot copy %s: %s\n", repo_relative.c_str(), ec.message().c_str());
    std::abort();
  }
}

// Runs `body`; a core::InputError is swallowed, anything else escapes to libFuzzer (an uncaught
// exception aborts, which libFuzzer reports as a crash with the input saved).
template <class F>
void expectOnlyInputErrors(F&& body) {
  try {
    body();
  } catch (const core::InputError&) {
  }
}

}  // namespace swarmform::fuzz
