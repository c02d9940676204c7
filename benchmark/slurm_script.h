#pragma once
// `swarmform bench CONFIG --emit-slurm N --out DIR` (docs/bench.md): batch scripts that run a sweep
// on a Slurm cluster, written into DIR/slurm/:
//   array.sbatch  an array of N tasks; task K runs `--shard K/N --resume` into DIR/shards/K
//   merge.sbatch  `bench merge` of the shard folders into DIR
//   submit.sh     submits the array, then the merge with a dependency on the whole array (afterany:
//                 the merge also runs when a task failed, and reports the missing runs)
//   mpi.sbatch    the alternative: one job of N MPI ranks (`mpirun ... --mpi --resume --out DIR`)
// Every task resumes, so resubmitting after a preempted or killed task runs only what is missing.
#include <string>
#include <vector>

namespace swarmform::benchmark {

struct SlurmRequest {
  std::string executable;  // absolute path of swarmform
  std::string config;      // absolute path of the bench config
  std::string out_dir;     // absolute
  std::string job_name;    // e.g. swarmform-<config name>
  int tasks = 1;           // N: array tasks, or MPI ranks
  std::vector<std::string> extra_args;  // passed to every `bench` (e.g. --seeds 1-5), each quoted
};

struct SlurmScripts {
  std::string array, merge, submit, mpi;
};

// Throws core::InputError("--emit-slurm", ...) when tasks < 1, and InputError naming the path (--out,
// CONFIG, ...) when a path, the job name or an extra argument holds a control character (a line
// break would end an #SBATCH line or a command). Every path is quoted: bashQuote in commands,
// sbatchQuote (with '%' doubled in log names) on #SBATCH lines.
SlurmScripts slurmScripts(const SlurmRequest& request);

// `s` single-quoted for bash ('it'\''s').
std::string bashQuote(const std::string& s);
// `s` double-quoted the way sbatch reads an #SBATCH value: backslash before '\\' and '"'.
std::string sbatchQuote(const std::string& s);
// `s` with every '%' doubled, so Slurm's file name patterns (%a, %j) leave it as written.
std::string slurmPatternLiteral(const std::string& s);
// Throws InputError(what, 0, ...) when `s` holds a byte below 0x20 or 0x7f.
void refuseControlCharacters(const std::string& s, const std::string& what);

}  // namespace swarmform::benchmark
