// libFuzzer target: the emitted Slurm scripts (benchmark::slurmScripts) for paths with any bytes
// (issue 32). Input: the --out folder, the config path and the --seeds text, separated by NUL bytes.
// A path with a control character must be refused with core::InputError (and only such a path);
// otherwise every script must be valid bash (`bash -n`), every #SBATCH value must read back (the way
// sbatch reads it) as the path written, and the array task and the merge, run by bash with a stub in
// place of swarmform, must call the stub with exactly the intended arguments, print nothing and
// create nothing: no command from a path may run.
#include <sys/wait.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/slurm_script.h"
#include "fuzz/fuzz_util.h"

namespace {

namespace fs = std::filesystem;
using swarmform::fuzz::scratchDir;
using swarmform::fuzz::writeFile;

[[noreturn]] void finding(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_slurm_script: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool hasControl(const std::string& s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  return false;
}

// How sbatch reads an #SBATCH value: quotes group and are removed, a backslash takes the next byte,
// an unquoted blank or '#' ends it.
std::string sbatchValue(const std::string& script, const std::string& option) {
  const std::string prefix = "#SBATCH " + option + "=";
  const std::size_t at = script.find("\n" + prefix);
  if (at == std::string::npos) finding("no " + prefix, script);
  const std::string line = script.substr(at + 1, script.find('\n', at + 1) - at - 1);
  std::string out;
  char quote = 0;
  for (std::size_t i = prefix.size(); i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\\' && i + 1 < line.size()) {
      out += line[++i];
    } else if (quote) {
      if (c == quote) quote = 0; else out += c;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == ' ' || c == '\t' || c == '#') {
      break;
    } else {
      out += c;
    }
  }
  return out;
}

std::string patternLiteral(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out;
}

int run(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

const fs::path& stub() {
  static const fs::path p = [] {
    fs::create_directories(scratchDir() / "bin");
    const fs::path s = scratchDir() / "bin" / "swarmform";
    writeFile("bin/swarmform", "#!/bin/bash\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> \"$(dirname \"$0\")/args.txt\"\n");
    fs::permissions(s, fs::perms::owner_all);
    return s;
  }();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // long enough for every quoting case; keeps each input's processes cheap
  std::vector<std::string> parts(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0 && parts.size() < 3) parts.emplace_back();
    else if (data[i] != 0) parts.back() += static_cast<char>(data[i]);  // a path cannot hold NUL
  }
  parts.resize(3);
  swarmform::benchmark::SlurmRequest req;
  req.executable = stub().string();
  req.out_dir = (scratchDir() / "o" / parts[0]).string();
  req.config = (scratchDir() / "c" / parts[1]).string();
  req.job_name = "swarmform-fuzz";
  req.tasks = 2;
  if (!parts[2].empty()) req.extra_args = {"--seeds", parts[2]};
  const bool control = hasControl(parts[0]) || hasControl(parts[1]) || hasControl(parts[2]);
  swarmform::benchmark::SlurmScripts s;
  try {
    s = swarmform::benchmark::slurmScripts(req);
  } catch (const swarmform::core::InputError& e) {
    if (!control) finding("refused a path without control characters", e.what());
    return 0;
  }
  if (control) finding("accepted a control character", parts[0] + "|" + parts[1] + "|" + parts[2]);

  const fs::path dir = scratchDir() / "run";
  fs::remove_all(dir);
  fs::create_directories(dir / "cwd");
  const std::string d = dir.string();  // mkdtemp's name: no quote in it
  writeFile("run/array.sbatch", s.array);
  writeFile("run/merge.sbatch", s.merge);
  writeFile("run/submit.sh", s.submit);
  writeFile("run/mpi.sbatch", s.mpi);
  const std::string logs = patternLiteral(req.out_dir + "/slurm/logs");
  if (sbatchValue(s.array, "--output") != logs + "/shard_%a.out" || sbatchValue(s.merge, "--output") != logs + "/merge.out" ||
      sbatchValue(s.mpi, "--output") != logs + "/mpi.out")
    finding("an #SBATCH --output does not read back as the log path", s.array + s.merge + s.mpi);
  // One shell for everything (process starts are what this target spends its time on): every
  // script through `bash -n`, then array task 1 and the merge, in an empty working folder.
  fs::remove(stub().parent_path() / "args.txt");
  const int code = run("cd '" + d + "/cwd' && { for f in array.sbatch merge.sbatch submit.sh mpi.sbatch; do bash -n ../\"$f\" || exit 9; "
                       "done && SLURM_ARRAY_TASK_ID=1 bash ../array.sbatch && bash ../merge.sbatch; } >'" + d + "/out.txt' 2>&1");
  if (code == 9) finding("a script is not valid bash", slurp(dir / "out.txt") + "\n" + s.array + s.merge + s.submit + s.mpi);
  if (code != 0 || !slurp(dir / "out.txt").empty())
    finding("the array task or the merge did not run cleanly", slurp(dir / "out.txt") + "\n" + s.array + s.merge);
  std::string expected = "bench\n" + req.config + "\n--shard\n1/2\n--resume\n--out\n" + req.out_dir + "/shards/1\n--jobs\n1\n--no-plots\n";
  if (!req.extra_args.empty()) expected += "--seeds\n" + parts[2] + "\n";
  expected += "bench\nmerge\n--out\n" + req.out_dir + "\n";
  if (slurp(stub().parent_path() / "args.txt") != expected)
    finding("the stub got other arguments", slurp(stub().parent_path() / "args.txt") + "\nexpected:\n" + expected);
  if (!fs::is_empty(dir / "cwd")) finding("a script created a file in its working folder", s.array + s.merge);
  return 0;
}
