#!/usr/bin/env python3
"""Checks the dynamic-environment criteria on several seeds (docs/dynamic.md "Checking the scenarios").

  scripts/check_dynamic.py [--bin build/apps/swarmform] [--seeds 1-10] [--out /tmp/check_dynamic]

For the door and the unknown wall it runs every seed with replanning on and off
(`--set replan.enabled=...`); for the crossing traffic, with the scenario as it is. Per run it reads
summary.json and prints the final entering rate, the collisions with static and with moving
obstacles, agent collisions and replans. It exits 1 unless, on >= 90 % of the seeds: without
replanning the door and the wall leave entering < 0.95 at the end; with replanning entering >= 0.95
at the end with zero collisions with static obstacles; under traffic zero collisions with moving
obstacles (on every seed) and entering >= 0.95 at the end.
"""
import argparse
import json
import os
import subprocess
import sys


def seeds_of(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def run(binary, scenario, seed, out, sets):
    cmd = [binary, "run", scenario, "--seed", str(seed), "--out", out, "--force", "--no-replay", "--no-figures"]
    for s in sets:
        cmd += ["--set", s]
    # Exit 1 is a run that missed its success criterion: a result here, not an error.
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"check_dynamic: {' '.join(cmd)} failed: {p.stderr.strip()}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="build/apps/swarmform")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--data", default="data/scenarios")
    ap.add_argument("--out", default="/tmp/check_dynamic")
    a = ap.parse_args()
    seeds = seeds_of(a.seeds)
    need = -(-9 * len(seeds) // 10)  # ceil(0.9 n)
    ok = True
    print("scenario      replan  seed  entering  static_coll  moving_coll  agent_coll  replans")
    for name, modes in (("door", (True, False)), ("unknown_wall", (True, False)), ("traffic", (None,))):
        for mode in modes:
            good = 0
            moving_total = 0
            for seed in seeds:
                sets = [] if mode is None else [f"replan.enabled={'true' if mode else 'false'}"]
                j = run(a.bin, os.path.join(a.data, name + ".yaml"), seed, os.path.join(a.out, name), sets)
                d = j.get("dynamic", {})
                entering = j["final"]["entering"]
                static_coll = d.get("static_obstacle_collisions", j["obstacle_collisions"])
                moving = d.get("moving_obstacle_collisions", 0)
                moving_total += moving
                print(f"{name:13s} {str(mode):6s} {seed:5d}  {entering:8.3f}  {static_coll:11d}  {moving:11d}  "
                      f"{j['agent_collisions']:10d}  {d.get('replans', 0):7d}")
                if mode is False:
                    good += entering < 0.95
                elif mode is True:
                    good += entering >= 0.95 and static_coll == 0
                else:
                    good += entering >= 0.95
            passed = good >= need and (mode is not None or moving_total == 0)
            what = {True: "with replanning: entering >= 0.95, no static collision",
                    False: "without replanning: entering < 0.95",
                    None: "traffic: entering >= 0.95 (and no moving-obstacle collision on any seed)"}[mode]
            print(f"  {name}: {what}: {good}/{len(seeds)} -> {'ok' if passed else 'NOT MET'}")
            ok = ok and passed
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
