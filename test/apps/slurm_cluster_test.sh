#!/usr/bin/env bash
# The emitted Slurm scripts under a real Slurm (issue 32): munged, slurmctld and slurmd on localhost,
# configured and started here in a scratch folder (random free ports, nothing of the system's touched)
# and stopped at the end. `bench --emit-slurm 2` into a folder whose name holds quotes, `$(...)`, a
# '%' and spaces; submit.sh submits the array and the dependent merge; the merged outputs must equal a
# one-process run (scripts/compare_outputs.py), the logs land where the scripts say, and no command from
# the path runs. Skips (exit 77) only when the Slurm or MUNGE binaries are absent.
# Usage: slurm_cluster_test.sh SWARMFORM_BINARY SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIP: $tool not found (install slurm-wlm and munge: scripts/install_deps.sh)"
    exit 77
  fi
done
export PATH="$PATH:/usr/sbin"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/swarmform_slurm_XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for f in slurmd slurmctld munged; do
    [ -f "$scratch/$f.pid" ] && kill "$(cat "$scratch/$f.pid")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for log in "$scratch"/log/*.log; do echo "--- $log"; tail -20 "$log"; done
  exit 1
}
# Bounded waits: every step has a deadline (the whole test is well under the CTest timeout).
wait_for() {  # SECONDS DESCRIPTION COMMAND...
  local limit=$1 what=$2
  shift 2
  for _ in $(seq 1 "$((limit * 2))"); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    sleep 0.5
  done
  fail "timed out after ${limit} s waiting for $what"
}

mkdir -p "$scratch"/{state,spool,log}
dd if=/dev/urandom of="$scratch/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$scratch/munge.key"
munged --key-file="$scratch/munge.key" --socket="$scratch/munge.sock" --pid-file="$scratch/munged.pid" \
  --log-file="$scratch/log/munged.log" --seed-file="$scratch/munge.seed" --force ||
  fail "munged did not start"
wait_for 10 "munged's socket" test -S "$scratch/munge.sock"

read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cat >"$scratch/slurm.conf" <<CONF
ClusterName=swarmformci
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$scratch/munge.sock
CredType=cred/munge
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -f "$SLURM_CONF" -i || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
wait_for 60 "the node to be idle" bash -c 'sinfo -h -o %T | grep -qx idle'

# The sweep: the bench tests' tiny config (6 runs), into a folder name that would run commands if
# any script read it unquoted.
tiny="$src/test/fixtures/bench/tiny_bench.yaml"
out="$scratch/out dir/it's \$(touch PWNED) \`touch PWNED\` \"q\" 50%a"
"$bin" bench "$tiny" --jobs 1 --quiet --out "$scratch/ref" >/dev/null || fail "the one-process sweep failed"
submit=$("$bin" bench "$tiny" --emit-slurm 2 --quiet --out "$out") || fail "--emit-slurm failed"
[ "$submit" = "$out/slurm/submit.sh" ] || fail "emit printed '$submit'"
(cd "$scratch" && bash "$submit") >"$scratch/log/submit.log" 2>&1 || fail "submit.sh failed: $(cat "$scratch/log/submit.log")"
wait_for 240 "the array and the merge job to finish" bash -c '[ -z "$(squeue -h)" ]'

[ -f "$out/slurm/logs/shard_1.out" ] && [ -f "$out/slurm/logs/shard_2.out" ] && [ -f "$out/slurm/logs/merge.out" ] ||
  fail "the logs are not in '$out/slurm/logs' (there: $(ls "$out/slurm/logs" 2>&1))"
grep -q "merged 6 runs from 2 folders" "$out/slurm/logs/merge.out" || fail "merge log: $(cat "$out/slurm/logs/merge.out")"
python3 "$src/scripts/compare_outputs.py" "$scratch/ref" "$out" || fail "the Slurm outputs differ from the one-process run"
if find "$scratch" -name 'PWNED*' | grep -q .; then fail "a command from the path ran"; fi
echo "slurm_cluster_test: array of 2 tasks + merge under slurmctld/slurmd $(slurmctld -V): outputs equal the one-process run"
