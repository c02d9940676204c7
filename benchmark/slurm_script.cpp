#include "benchmark/slurm_script.h"

#include <cstdio>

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

std::string sbatchQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string slurmPatternLiteral(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

void refuseControlCharacters(const std::string& s, const std::string& what) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw core::InputError(what, 0,
                             "the path holds a control character (byte " + std::string(hex) + " at offset " +
                                 std::to_string(i) + "), which a batch script cannot carry safely",
                             "a path without line breaks, tabs or other control characters");
    }
  }
}

SlurmScripts slurmScripts(const SlurmRequest& r) {
  if (r.tasks < 1) throw core::InputError("--emit-slurm", 0, "needs at least 1 task", "N >= 1");
  // A line break in a path would end an #SBATCH line or a command and start a new one.
  refuseControlCharacters(r.out_dir, "--out");
  refuseControlCharacters(r.config, "CONFIG");
  refuseControlCharacters(r.executable, "the swarmform executable's path");
  refuseControlCharacters(r.job_name, "the job name");
  for (const std::string& a : r.extra_args) refuseControlCharacters(a, "--seeds");
  const std::string n = std::to_string(r.tasks);
  const std::string out = bashQuote(r.out_dir);
  // #SBATCH lines are read by sbatch, not bash: its own quoting (double quotes, backslash escapes),
  // and '%' doubled where the value is a file name pattern.
  const std::string logs = slurmPatternLiteral(r.out_dir + "/slurm/logs");
  auto log = [&](const std::string& name) { return sbatchQuote(logs + "/" + name); };
  std::string extra;
  for (const std::string& a : r.extra_args) extra += " " + bashQuote(a);
  const std::string bench = bashQuote(r.executable) + " bench " + bashQuote(r.config);
  const std::string header = "#!/bin/bash\n# Written by `swarmform bench --emit-slurm " + n + "` (docs/bench.md).\n";
  SlurmScripts s;
  s.array = header +
            "# One array task per shard: task K runs the runs with index % " + n + " == K-1 into shards/K.\n"
            "#SBATCH --job-name=" + sbatchQuote(r.job_name) + "\n"
            "#SBATCH --array=1-" + n + "\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --cpus-per-task=1\n"
            "#SBATCH --output=" + log("shard_%a.out") + "\n"
            "set -euo pipefail\n"
            "K=${SLURM_ARRAY_TASK_ID:?not set: submit with sbatch (or set it to 1.." + n + ")}\n"
            "exec " + bench + " --shard \"$K/" + n + "\" --resume --out " + out + "/shards/\"$K\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --no-plots" + extra + "\n";
  s.merge = header +
            "# The shard folders merged into the sweep's outputs; missing runs: a warning and exit code 1.\n"
            "#SBATCH --job-name=" + sbatchQuote(r.job_name + "-merge") + "\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --output=" + log("merge.out") + "\n"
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
          "#SBATCH --job-name=" + sbatchQuote(r.job_name + "-mpi") + "\n"
          "#SBATCH --ntasks=" + n + "\n"
          "#SBATCH --cpus-per-task=1\n"
          "#SBATCH --output=" + log("mpi.out") + "\n"
          "set -euo pipefail\n"
          "exec ${MPIRUN:-mpirun} " + bench + " --mpi --resume --out " + out + " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"" + extra + "\n";
  return s;
}

}  // namespace swarmform::benchmark
