#pragma once
// Runs the swarmform binary of this build as a child process (the CLI tests): exit code, stdout and
// stderr, captured through files in a scratch folder.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmform::test {

inline const std::string kSwarmformBinary = SWARMFORM_BINARY_DIR "/apps/swarmform";

struct CliResult {
  int code = -1;  // exit code, -1 when the process did not exit normally
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Single-quoted for the shell (built by appending: GCC 12 warns falsely on "literal" + std::string).
inline std::string shellQuote(const std::string& s) {
  std::string out(1, '\'');
  out += s;
  out += '\'';
  return out;
}

// `swarmform ARGS` (ARGS as the shell reads them), stdin from /dev/null.
inline CliResult runSwarmform(const std::string& args, const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string cmd = shellQuote(kSwarmformBinary);
  cmd += ' ';
  cmd += args;
  cmd += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace swarmform::test
