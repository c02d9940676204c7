"""Timings: written only with --timings (they depend on the machine) and never compared by --check."""
import datetime
import os
import platform
import subprocess


def machine():
    """'CPU model, N cores' of this machine, for the 'measured on' line."""
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores"


def perf_table(ctx):
    exe = os.path.join(ctx.build, "perf", "perf_table_bench")
    out = subprocess.run([exe, "--reps", "3", "--paper-reps", "5"], capture_output=True, text=True, check=True).stdout
    table = "\n".join(line for line in out.splitlines() if line.startswith("|"))
    return f"{table}\n\nmeasured on {machine()}, {datetime.date.today().isoformat()} (`{os.path.relpath(exe, ctx.build)} --reps 3 --paper-reps 5`)."


BLOCKS = {"perf.table": perf_table}
TIMINGS = {"perf.table"}
