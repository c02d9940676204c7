#!/usr/bin/env python3
"""What the Python API costs next to the CLI, side by side on the paper scenario (issue 26).

Not a test (timings depend on the machine): prints medians over --reps runs of
  - the CLI's `run` (its summary.json wall_time_s: plan + steps; sim_time_s: the steps alone) and
    swarmform.run() (the call's wall time: load + plan + steps; and the same sim_time_s);
  - the Python controller examples/python/assignment_controller.py against the paper law (steps);
  - the Python planner examples/python/grid_planner.py against grid A* (plan time).
Usage: PYTHONPATH=build/python /usr/bin/python3 perf/python_overhead.py [--build build] [--reps 15]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
ap = argparse.ArgumentParser()
ap.add_argument("--build", default=os.path.join(ROOT, "build"))
ap.add_argument("--reps", type=int, default=15)
args = ap.parse_args()
sys.path.insert(0, os.path.join(os.path.abspath(args.build), "python"))
import swarmform  # noqa: E402
import assignment_controller  # noqa: E402,F401
import grid_planner  # noqa: E402,F401

os.chdir(ROOT)
paper = "data/scenarios/paper.yaml"
cli = os.path.join(os.path.abspath(args.build), "apps", "swarmform")
med = statistics.median


def cli_run():
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([cli, "run", paper, "--seed", "1", "--out", os.path.join(d, "o"), "--quiet", "--no-figures",
                        "--no-replay"], check=True)
        with open(os.path.join(d, "o", "summary.json")) as f:
            s = json.load(f)
    return s["wall_time_s"], s["sim_time_s"]


sc = swarmform.Scenario.load(paper)
cli_wall, cli_sim, py_wall, py_sim = [], [], [], []
for _ in range(args.reps):  # interleaved, so a burst of load hits both alike
    w, s = cli_run()
    cli_wall.append(w)
    cli_sim.append(s)
    t0 = time.perf_counter()
    r = swarmform.run(sc, seed=1)
    py_wall.append(time.perf_counter() - t0)
    py_sim.append(r.sim_time_s)
print(f"paper.yaml, median of {args.reps}:")
print(f"  CLI run: plan + steps {1e3 * med(cli_wall):.1f} ms, steps {1e3 * med(cli_sim):.1f} ms")
print(f"  swarmform.run(): whole call (load + plan + steps) {1e3 * med(py_wall):.1f} ms, steps {1e3 * med(py_sim):.1f} ms")
print(f"  steps: Python / CLI = {med(py_sim) / med(cli_sim):.3f}; whole call / CLI plan + steps = "
      f"{med(py_wall) / med(cli_wall):.3f}")

law, pylaw = [], []
for _ in range(max(3, args.reps // 3)):
    law.append(swarmform.run(sc, seed=1).sim_time_s)
    pylaw.append(swarmform.run(sc, seed=1, controller="py_assign").sim_time_s)
print(f"  controller: paper law {1e3 * med(law):.1f} ms of steps, Python py_assign {1e3 * med(pylaw):.1f} ms "
      f"({med(pylaw) / med(law):.1f}x)")

cpp, cpp1, py = [], [], []
for _ in range(args.reps):
    cpp.append(swarmform.plan(sc)["time_s"])
    cpp1.append(swarmform.plan(sc, planner="grid_astar", resolution=1.0)["time_s"])
    py.append(swarmform.plan(sc, planner="py_grid_astar")["time_s"])
print(f"  planner: grid_astar {1e3 * med(cpp):.2f} ms (0.5 m cells), {1e3 * med(cpp1):.2f} ms (1 m cells); "
      f"Python py_grid_astar (1 m cells) {1e3 * med(py):.2f} ms ({med(py) / med(cpp1):.0f}x the 1 m C++ one)")
