// The emitted Slurm scripts with hostile paths (issue 32): `bench --emit-slurm 2 --out "$(printf
// 'out/a\nid #')"` wrote the path unquoted into #SBATCH and merge lines, so `id` ran as a command of
// array.sbatch. Every path is now quoted (bash single quotes in commands; sbatch's double quotes with
// backslash escapes, '%' doubled, on #SBATCH lines) and control characters are refused. The scripts
// are run here by bash with a stub in place of swarmform, which records the arguments it got.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/slurm_script.h"
#include "core/error.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
void write(const fs::path& p, const std::string& text, bool exec = false) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  if (exec) fs::permissions(p, fs::perms::owner_all);
}
int shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// How sbatch reads the value of an #SBATCH option (src/sbatch/opt.c, _get_argument): quotes group
// and are removed, a backslash takes the next byte literally, an unquoted blank or '#' ends it.
std::string sbatchValue(const std::string& line, const std::string& option) {
  const std::string prefix = "#SBATCH " + option + "=";
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << line;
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
std::string lineWith(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(start, 0) == 0) return l;
  ADD_FAILURE() << start << " not in\n" << text;
  return "";
}

class SlurmQuoting : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("swarmform_slurm_quoting_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "bin");
    // The stub swarmform: one argument per line into args.txt (appended).
    stub = (dir / "bin" / "swarmform").string();
    write(stub, "#!/bin/bash\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> \"$(dirname \"$0\")/args.txt\"\n", true);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  std::string stub;
};

// Paths with every shell and sbatch metacharacter, each a command if it were read unquoted: the
// scripts are valid bash, run only the stub with the path as one argument, and write nothing else.
TEST_F(SlurmQuoting, HostilePathsAreOneArgumentAndRunNothing) {
  const std::vector<std::string> outs = {
      "out dir/it's $(touch PWNED1) `touch PWNED2`; touch PWNED3 # %a",
      "o\"q\\b'\"'$HOME${IFS}|&<>*?[!]~",
      "-rf %j %% \\\\ \" ' ;)",
  };
  for (const std::string& name : outs) {
    SlurmRequest req;
    req.executable = stub;
    req.config = (dir / ("conf $(touch PWNED4) '\".yaml")).string();
    req.out_dir = (dir / name).string();
    req.job_name = "swarmform-x \" y";
    req.tasks = 2;
    req.extra_args = {"--seeds", "1-3; touch PWNED5"};
    const SlurmScripts s = slurmScripts(req);
    const fs::path sdir = dir / "scripts";
    fs::create_directories(sdir);
    write(sdir / "array.sbatch", s.array);
    write(sdir / "merge.sbatch", s.merge);
    write(sdir / "submit.sh", s.submit);
    write(sdir / "mpi.sbatch", s.mpi);
    for (const char* f : {"array.sbatch", "merge.sbatch", "submit.sh", "mpi.sbatch"})
      EXPECT_EQ(shell("bash -n '" + (sdir / f).string() + "'"), 0) << f << "\n" << s.array;
    // #SBATCH values read back the way sbatch reads them: the log path exactly, '%' doubled.
    std::string logs = req.out_dir + "/slurm/logs";
    std::string doubled;
    for (char c : logs) doubled += c == '%' ? std::string("%%") : std::string(1, c);
    EXPECT_EQ(sbatchValue(lineWith(s.array, "#SBATCH --output="), "--output"), doubled + "/shard_%a.out");
    EXPECT_EQ(sbatchValue(lineWith(s.merge, "#SBATCH --output="), "--output"), doubled + "/merge.out");
    EXPECT_EQ(sbatchValue(lineWith(s.array, "#SBATCH --job-name="), "--job-name"), "swarmform-x \" y");
    // Task 1 of the array, the merge, and the MPI job (MPIRUN: the stub) run in `dir`.
    fs::remove(dir / "bin" / "args.txt");
    const std::string cd = "cd '" + dir.string() + "' && ";
    EXPECT_EQ(shell(cd + "SLURM_ARRAY_TASK_ID=1 bash scripts/array.sbatch"), 0);
    EXPECT_EQ(shell(cd + "bash scripts/merge.sbatch"), 0);
    EXPECT_EQ(shell(cd + "MPIRUN=true bash scripts/mpi.sbatch"), 0);
    const std::string expected = "bench\n" + req.config + "\n--shard\n1/2\n--resume\n--out\n" + req.out_dir +
                                 "/shards/1\n--jobs\n1\n--no-plots\n--seeds\n1-3; touch PWNED5\n"
                                 "bench\nmerge\n--out\n" + req.out_dir + "\n";
    EXPECT_EQ(slurp(dir / "bin" / "args.txt"), expected) << name;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find("PWNED"), std::string::npos) << e.path();
    fs::remove_all(sdir);
  }
}

// The issue's case: a line break in --out would end the #SBATCH line and start a command.
TEST_F(SlurmQuoting, ControlCharactersInPathsAreRefused) {
  SlurmRequest req;
  req.executable = stub;
  req.config = "/c.yaml";
  req.job_name = "j";
  req.tasks = 2;
  for (const std::string bad : {std::string("out/a\nid #"), std::string("a\tb"), std::string("a\rb"), std::string("a\x7f")}) {
    req.out_dir = bad;
    try {
      slurmScripts(req);
      ADD_FAILURE() << "accepted";
    } catch (const core::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--out: the path holds a control character (byte 0x", 0), 0u) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos);
    }
  }
  req.out_dir = "/ok";
  req.config = "/c\n.yaml";
  EXPECT_THROW(slurmScripts(req), core::InputError);
  req.config = "/c.yaml";
  req.extra_args = {"--seeds", "1\n2"};
  EXPECT_THROW(slurmScripts(req), core::InputError);
  // Bytes above 0x7f (UTF-8, or not) are not control characters: they are quoted like the rest.
  req.extra_args.clear();
  req.out_dir = "/tmp/\xc3\xa9t\xe9";
  EXPECT_NO_THROW(slurmScripts(req));
}

TEST(SlurmQuote, SbatchQuoteAndPatternLiteral) {
  EXPECT_EQ(sbatchQuote("a b"), "\"a b\"");
  EXPECT_EQ(sbatchQuote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(slurmPatternLiteral("50%_%a"), "50%%_%%a");
}

}  // namespace
}  // namespace swarmform::benchmark
