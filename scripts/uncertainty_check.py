#!/usr/bin/env python3
"""The uncertainty "done when" check (docs/uncertainty.md): the paper scenario with both controllers on
seeds 1-10 under position noise 0.05 m, neighbour noise 0.1 m, 10% packet loss, a 2-step delay,
velocity noise 0.1 m/s and 10% of the agents stopping at t = 8 s. Per controller: the seeds whose
healthy agents reach entering >= 0.95 by 20 s, and the collisions (healthy agents among themselves,
with the stopped bodies and with obstacles).

usage: scripts/uncertainty_check.py [--exe build/apps/swarmform] [--seeds 1-10] [--set key=value ...]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

MODELS = [
    "sensing.position_noise=0.05",
    "sensing.neighbour_noise=0.1",
    "communication.loss=0.1",
    "communication.delay_steps=2",
    "actuation.velocity_noise=0.1",
    "faults.fraction=0.1",
    "faults.at=8",
    "faults.kind=stop",
]


def seeds(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=os.path.join(root, "build", "apps", "swarmform"))
    ap.add_argument("--scenario", default=os.path.join(root, "data", "scenarios", "paper.yaml"))
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--controllers", default="paper,shape_assembly")
    ap.add_argument("--set", action="append", default=[], help="extra overrides (after the models)")
    a = ap.parse_args()
    ok_all = True
    with tempfile.TemporaryDirectory() as tmp:
        for controller in a.controllers.split(","):
            passed = kept = 0
            rows = []
            for seed in seeds(a.seeds):
                out = os.path.join(tmp, f"{controller}_{seed}")
                cmd = [a.exe, "run", a.scenario, "--controller", controller, "--seed", str(seed), "--out", out,
                       "--no-figures", "--quiet", "--force"]
                for kv in MODELS + a.set:
                    cmd += ["--set", kv]
                # Exit 1 is a run that missed its success criterion: still a result to read.
                rc = subprocess.run(cmd).returncode
                if rc not in (0, 1):
                    sys.exit(f"{' '.join(cmd)}: exit {rc}")
                with open(os.path.join(out, "summary.json")) as f:
                    s = json.load(f)
                t95 = s.get("t_enter95_s")
                agent_c = s["agent_collisions"]
                obst_c = s["obstacle_collisions"]
                good = t95 is not None and t95 <= 20.0 + 1e-9
                safe = agent_c == 0 and obst_c == 0
                passed += good and safe
                kept += good and safe and s["final"]["entering"] >= 0.95
                rows.append((seed, t95, s["final"]["entering"], agent_c, obst_c,
                             s["uncertainty"]["healthy_agents"], s["uncertainty"]["max_estimate_spread_m"]))
            print(f"{controller}: {passed}/{len(rows)} seeds reach entering >= 0.95 by 20 s with 0 collisions; "
                  f"{kept}/{len(rows)} also keep it at the end")
            print("  seed  t_enter95_s  final_entering  agent_coll  obstacle_coll  healthy  max_spread_m")
            for r in rows:
                t = "-" if r[1] is None else f"{r[1]:.2f}"
                fe = r[2] if r[2] is None else f"{r[2]:.3f}"
                print(f"  {r[0]:4d}  {t:>11}  {fe:>14}  {r[3]:10d}  {r[4]:13d}  {r[5]:7d}  {r[6]:12.3f}")
            ok_all = ok_all and passed >= 9
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main())
