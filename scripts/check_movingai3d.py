#!/usr/bin/env python3
"""Solves a MovingAI 3D benchmark scenario with `swarmform plan --scen` and checks every length
against the published optimum (|length - optimal| <= 1e-4). Exit 0 when all match, 1 otherwise.

  python3 scripts/check_movingai3d.py --build build MAP.3dmap.3dscen [--first K]
"""
import argparse
import csv
import io
import subprocess
import sys
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scen", help="a .3dscen file (its map is looked up beside it)")
    ap.add_argument("--build", default="build", help="build folder holding apps/swarmform")
    ap.add_argument("--first", type=int, default=0, help="only the first K problems")
    ap.add_argument("--tolerance", type=float, default=1e-4)
    args = ap.parse_args()
    cmd = [f"{args.build}/apps/swarmform", "plan", "--scen", args.scen, "--budget", "600"]
    if args.first > 0:
        cmd += ["--first", str(args.first)]
    t0 = time.monotonic()
    run = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if run.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)}: exit {run.returncode}: {run.stderr.strip()}")
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    bad = [r for r in rows if r["status"] != "exact" or abs(float(r["length"]) - float(r["optimal"])) > args.tolerance]
    worst = max((abs(float(r["length"]) - float(r["optimal"])) for r in rows), default=0.0)
    plan_s = sum(float(r["time_s"]) for r in rows)
    print(f"{args.scen}: {len(rows) - len(bad)}/{len(rows)} at the published optimum (tolerance {args.tolerance:g}); "
          f"worst difference {worst:.2e}; plan time {plan_s:.2f} s; wall {wall:.2f} s")
    print(run.stderr.strip())
    for r in bad[:10]:
        print("  mismatch:", dict(r))
    return 0 if rows and not bad else 1


if __name__ == "__main__":
    sys.exit(main())
