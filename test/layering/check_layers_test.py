#!/usr/bin/env python3
"""The layering check fails on deliberately wrong includes and names each one (file:line)."""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "..", "..", "scripts", "check_layers.py")
bad = os.path.join(here, "..", "fixtures", "layering", "bad")
r = subprocess.run([sys.executable, script, "--root", bad], capture_output=True, text=True)
lines = sorted(r.stdout.strip().splitlines())
expected = [
    "benchmark/sweep_runner.cpp:3: includes MPI (<mpi.h>); only benchmark/sweep_mpi.cpp may",
    'collision/bad_include.cpp:3: collision/ may not include "sim/simulation.h"',
    'formation/across.h:3: formation/ may not include "planners/planner.h"',
    "planners/leaky.h:3: includes OMPL (<ompl/base/State.h>); only planners/ompl/*.cpp may",
    'sim/ok_and_bad.cpp:3: sim/ may not include "planners/ompl/ompl_planners.h"',
]
ok = r.returncode == 1 and len(lines) == len(expected) and all(l.startswith(e) for l, e in zip(lines, expected))
if not ok:
    print("exit", r.returncode, "\n" + r.stdout + r.stderr)
    print("expected (prefixes):\n" + "\n".join(expected))
    sys.exit(1)
print("1 passed, 0 failed")
