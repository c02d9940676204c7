// The distributed bench through the built executable, on a slice of the bundled suite
// (fixtures/bench/suite_subset.yaml, 12 runs): `mpirun -np 3` writes the outputs of a one-process
// run (scripts/compare_outputs.py: identical apart from the wall-clock fields); a job killed half way
// (SWARMFORM_BENCH_FAULT=exit:K: the process that starts run K exits at once, as a killed rank would)
// and then resumed gets there too; so do the emitted Slurm scripts, run the way Slurm would run them
// (each array task with SLURM_ARRAY_TASK_ID set, then the merge). mpirun gets --allow-run-as-root
// (CI runs as root; harmless otherwise) and --oversubscribe (3 ranks on 2 cores).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::runSwarmform;
using swarmform::test::shellQuote;
using swarmform::test::slurp;

const std::string kSubset = std::string(SWARMFORM_TEST_DATA) + "/bench/suite_subset.yaml";
const std::string kCompare = std::string(SWARMFORM_SOURCE_DIR) + "/scripts/compare_outputs.py";

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_benchmpi_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a shell command line; exit code (-1 when it did not exit normally), stdout+stderr in `log`.
int shell(const std::string& cmd, const fs::path& scratch, std::string* log = nullptr) {
  const fs::path out = scratch / "shell.txt";
  const int status = std::system((cmd + " >" + shellQuote(out.string()) + " 2>&1 </dev/null").c_str());
  if (log) *log = slurp(out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// scripts/compare_outputs.py REF DIR: every file of REF equal in DIR apart from wall-clock fields.
void expectSameOutputs(const fs::path& ref, const fs::path& dir, const fs::path& scratch) {
  std::string log;
  EXPECT_EQ(shell("python3 " + shellQuote(kCompare) + " " + shellQuote(ref.string()) + " " + shellQuote(dir.string()),
                  scratch, &log),
            0)
      << log;
}

std::size_t lines(const fs::path& p) {
  std::size_t n = 0;
  for (char c : slurp(p)) n += c == '\n';
  return n;
}

// The one-process reference (one thread).
fs::path reference(const fs::path& dir, const std::string& extra = "") {
  const fs::path ref = dir / "ref";
  const CliResult r = runSwarmform("bench " + shellQuote(kSubset) + " --jobs 1 --quiet " + extra + " --out " +
                                       shellQuote(ref.string()),
                                   dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return ref;
}

// A job killed after some runs, in one process, then resumed: the outputs of the uninterrupted run.
TEST(BenchResume, AKilledSweepResumedGivesTheSameOutputs) {
  const fs::path dir = tempDir("killed");
  const fs::path ref = reference(dir, "--no-plots");
  const fs::path out = dir / "out";
  const std::string cmd = "bench " + shellQuote(kSubset) + " --jobs 1 --quiet --no-plots --out " + shellQuote(out.string());
  std::string log;
  const int code = shell("SWARMFORM_BENCH_FAULT=exit:7 " + shellQuote(swarmform::test::kSwarmformBinary) + " " + cmd,
                         dir, &log);
  EXPECT_EQ(code, 3) << log;
  EXPECT_EQ(lines(out / "runs.csv"), 1u + 7u);  // header + runs 0..6, one thread in run order
  const CliResult r = runSwarmform(cmd + " --resume", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  expectSameOutputs(ref, out, dir);
  fs::remove_all(dir);
}

// The emitted Slurm scripts: valid bash; run as Slurm would (every array task with its
// SLURM_ARRAY_TASK_ID, then the merge) they give the one-process outputs.
TEST(BenchSlurm, EmittedArrayAndMergeGiveTheOneProcessOutputs) {
  const fs::path dir = tempDir("slurm");
  const fs::path ref = reference(dir);
  const fs::path out = dir / "cluster";
  const CliResult r = runSwarmform("bench " + shellQuote(kSubset) + " --emit-slurm 3 --out " + shellQuote(out.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, (out / "slurm/submit.sh").string() + "\n");
  EXPECT_FALSE(fs::exists(out / "runs.csv"));  // nothing ran
  std::string log;
  for (const char* s : {"array.sbatch", "merge.sbatch", "submit.sh", "mpi.sbatch"})
    EXPECT_EQ(shell("bash -n " + shellQuote((out / "slurm" / s).string()), dir, &log), 0) << s << "\n" << log;
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " SLURM_ARRAY_TASK_COUNT=3 bash " +
                        shellQuote((out / "slurm/array.sbatch").string()),
                    dir, &log),
              0)
        << log;
    EXPECT_EQ(lines(out / "shards" / std::to_string(k) / "runs.csv"), 1u + 4u);  // 12 runs / 3 tasks
  }
  ASSERT_EQ(shell("bash " + shellQuote((out / "slurm/merge.sbatch").string()), dir, &log), 0) << log;
  expectSameOutputs(ref, out, dir);
  // A task run without the scheduler's variable stops at once, saying so.
  EXPECT_NE(shell("bash " + shellQuote((out / "slurm/array.sbatch").string()), dir, &log), 0);
  EXPECT_NE(log.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << log;
  fs::remove_all(dir);
}

#if SWARMFORM_WITH_MPI

const std::string kMpirun = std::string(SWARMFORM_MPIEXEC) + " --allow-run-as-root --oversubscribe";

// `mpirun -np RANKS [MPIRUN_ARGS] swarmform bench SUBSET ARGS`; `-x VAR` in MPIRUN_ARGS passes VAR to
// every rank (on any node).
std::string mpiBench(int ranks, const std::string& args, const std::string& mpirun_args = "") {
  return kMpirun + " -np " + std::to_string(ranks) + " " + mpirun_args + " " + shellQuote(swarmform::test::kSwarmformBinary) + " bench " +
         shellQuote(kSubset) + " " + args;
}

TEST(BenchMpi, ThreeRanksWriteTheOneProcessOutputs) {
  const fs::path dir = tempDir("three");
  const fs::path ref = reference(dir);
  const fs::path out = dir / "mpi";
  std::string log;
  ASSERT_EQ(shell(mpiBench(3, "--out " + shellQuote(out.string())), dir, &log), 0) << log;
  // Rank 0's progress counts the runs of every rank; its last line reports the coordinator.
  EXPECT_NE(log.find("bench: 12 runs to do"), std::string::npos) << log;
  EXPECT_NE(log.find("bench: [12/12] "), std::string::npos) << log;
  EXPECT_NE(log.find("bench: 3 MPI ranks"), std::string::npos) << log;
  EXPECT_EQ(log.find("error"), std::string::npos) << log;
  expectSameOutputs(ref, out, dir);
  fs::remove_all(dir);
}

TEST(BenchMpi, AThrowingRunIsRecordedAsInOneProcess) {
  const fs::path dir = tempDir("throw");
  const fs::path ref = dir / "ref";
  std::string log;
  EXPECT_EQ(shell("SWARMFORM_BENCH_FAULT=throw:4 " + shellQuote(swarmform::test::kSwarmformBinary) + " bench " +
                      shellQuote(kSubset) + " --jobs 1 --quiet --no-plots --out " + shellQuote(ref.string()),
                  dir, &log),
            1)
      << log;
  const fs::path out = dir / "mpi";
  EXPECT_EQ(shell("SWARMFORM_BENCH_FAULT=throw:4 " + mpiBench(3, "--quiet --no-plots --out " + shellQuote(out.string()),
                                                            "-x SWARMFORM_BENCH_FAULT"),
                  dir, &log),
            1)
      << log;
  EXPECT_NE(slurp(out / "runs.csv").find("injected fault in run 4"), std::string::npos);
  expectSameOutputs(ref, out, dir);
  fs::remove_all(dir);
}

// A rank dies half way (the process that starts run 5 exits; mpirun then ends the job), and the
// sweep resumed under MPI completes exactly the missing runs.
TEST(BenchMpi, AJobKilledHalfWayAndResumedGivesTheSameOutputs) {
  const fs::path dir = tempDir("killed");
  const fs::path ref = reference(dir, "--no-plots");
  const fs::path out = dir / "mpi";
  std::string log;
  EXPECT_NE(shell("SWARMFORM_BENCH_FAULT=exit:5 " +
                      mpiBench(3, "--quiet --no-plots --out " + shellQuote(out.string()), "-x SWARMFORM_BENCH_FAULT"),
                  dir, &log),
            0)
      << log;
  EXPECT_LT(lines(out / "runs.csv"), 1u + 12u) << "the job was not killed before the end";
  ASSERT_EQ(shell(mpiBench(2, "--resume --no-plots --out " + shellQuote(out.string())), dir, &log), 0) << log;
  EXPECT_NE(log.find("resumed, 0 failed)"), std::string::npos) << log;
  expectSameOutputs(ref, out, dir);
  fs::remove_all(dir);
}

// The emitted MPI job script, run with the launcher given by MPIRUN, as sbatch would run it.
TEST(BenchSlurm, EmittedMpiScriptGivesTheOneProcessOutputs) {
  const fs::path dir = tempDir("slurm_mpi");
  const fs::path ref = reference(dir);
  const fs::path out = dir / "cluster";
  const CliResult r = runSwarmform("bench " + shellQuote(kSubset) + " --emit-slurm 2 --out " + shellQuote(out.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::string log;
  ASSERT_EQ(shell("MPIRUN=" + shellQuote(kMpirun + " -np 2") + " bash " + shellQuote((out / "slurm/mpi.sbatch").string()),
                  dir, &log),
            0)
      << log;
  expectSameOutputs(ref, out, dir);
  fs::remove_all(dir);
}

#else

TEST(BenchMpi, WithoutMpiTheOptionSaysSo) {
  const fs::path dir = tempDir("nompi");
  const CliResult r = runSwarmform("bench " + shellQuote(kSubset) + " --mpi --out " + shellQuote((dir / "o").string()), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: --mpi: this swarmform was built without MPI"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

#endif

}  // namespace
