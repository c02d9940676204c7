#include "benchmark/slurm_script.h"

#include "core/error.h"

namespace swarmform::benchmark {

std::string bashQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

SlurmScripts slurmScripts(const SlurmRequest& r) {
  if (r.tasks < 1) throw core::InputError("--emit-slurm", 0, "needs at least 1 task", "N >= 1");
  const std::string n = std::to_string(r.tasks);
  const std::string out = bashQuote(r.out_dir);
  const std::string logs = r.out_dir + "/slurm/logs";
  std::string extra;
  for (const std::string& a : r.extra_args) extra += " " + bashQuote(a);
  const std::string bench = bashQuote(r.executable) + " bench " + bashQuote(r.config);
  const std::string header = "#!/bin/bash\n# Written by `swarmform bench --emit-slurm " + n + "` (docs/bench.md).\n";
  // Slurm reads #SBATCH lines literally (no shell quoting), so the log path is written as it is.
  SlurmScripts s;
  s.array = header +
            "# One array task per shard: task K runs the runs with index % " + n + " == K-1 into shards/K.\n"
            "#SBATCH --job-name=" + r.job_name + "\n"
            "#SBATCH --array=1-" + n + "\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --cpus-per-task=1\n"
            "#SBATCH --output=" + logs + "/shard_%a.out\n"
            "set -euo pipefail\n"
            "K=${SLURM_ARRAY_TASK_ID:?not set: submit with sbatch (or set it to 1.." + n + ")}\n"
            "exec " + bench + " --shard \"$K/" + n + "\" --resume --out " + out + "/shards/\"$K\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --no-plots" + extra + "\n";
  s.merge = header +
            "# The shard folders merged into the sweep's outputs; missing runs: a warning and exit code 1.\n"
            "#SBATCH --job-name=" + r.job_name + "-merge\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --output=" + logs + "/merge.out\n"
            "set -euo pipefail\n"
            "shards=()\n"
            "for k in $(seq 1 " + n + "); do\n"
            "  [ -f " + out + "/shards/\"$k\"/bench.json ] && shards+=(" + out + "/shards/\"$k\")\n"
            "done\n"
            "exec " + bashQuote(r.executable) + " bench merge \"${shards[@]}\" --out " + out + "\n";
  s.submit = header +
             "# Submits the array, then the merge once every task has ended (afterany: a failed task still\n"
             "# lets the merge report what is missing; resubmit the array to run only that).\n"
             "set -euo pipefail\n"
             "cd " + bashQuote(r.out_dir + "/slurm") + "\n"
             "array=$(sbatch --parsable array.sbatch)\n"
             "sbatch --dependency=afterany:\"${array%%;*}\" merge.sbatch\n";
  s.mpi = header +
          "# One job of " + n + " MPI ranks: rank 0 hands runs out one at a time and writes the outputs.\n"
          "# MPIRUN: the launcher (default mpirun, which takes the ranks from the allocation).\n"
          "#SBATCH --job-name=" + r.job_name + "-mpi\n"
          "#SBATCH --ntasks=" + n + "\n"
          "#SBATCH --cpus-per-task=1\n"
          "#SBATCH --output=" + logs + "/mpi.out\n"
          "set -euo pipefail\n"
          "exec ${MPIRUN:-mpirun} " + bench + " --mpi --resume --out " + out + " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"" + extra + "\n";
  return s;
}

}  // namespace swarmform::benchmark
