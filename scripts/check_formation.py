#!/usr/bin/env python3
"""Runs a scenario on several seeds and checks the formation criteria of the default controller.

  scripts/check_formation.py [--bin build/apps/swarmform] [--seeds 1-10] [--by 15] [--set k=v ...]
                             [--out /tmp/check] [--strict-paper] scenario.yaml

Per seed it reads summary.json and metrics.csv of `swarmform run` and prints one row: time entering and
coverage first reach 0.95, final entering / coverage / uniformity, uniformity at 12 s and 20 s (the last
row at or before each time), collisions, minimum separation. With --strict-paper it exits 1 unless the
criteria of the paper scenario all hold (entering and coverage >= 0.95 by --by on every seed, final
entering 1.0 on >= 90 % of seeds, zero collisions, final uniformity median <= 0.30 and max <= 0.60,
uniformity at the end <= at 12 s on >= 90 %, minimum separation >= 0.6 m); without it the entering-by
and collision criteria alone decide (>= 90 % of seeds).
"""
import argparse
import csv
import json
import os
import statistics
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


def first_time(rows, key, level):
    for r in rows:
        if float(r[key]) >= level:
            return float(r["t"])
    return None


def at_time(rows, key, t):
    best = None
    for r in rows:
        if float(r["t"]) <= t + 1e-9:
            best = float(r[key])
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenario")
    ap.add_argument("--bin", default="build/apps/swarmform")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--by", type=float, default=15.0, help="entering/coverage >= 0.95 by this time (s)")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--controller")
    ap.add_argument("--out", default="/tmp/check_formation")
    ap.add_argument("--strict-paper", action="store_true")
    a = ap.parse_args()
    rows = []
    print("seed t_ent95 t_cov95 ent_end cov_end unif12 unif_end collisions min_sep wall_s")
    for seed in seeds_of(a.seeds):
        out = os.path.join(a.out, "s%d" % seed)
        cmd = ["nice", "-n", "10", a.bin, "run", a.scenario, "--seed", str(seed), "--out", out, "--no-figures",
               "--quiet", "--force"]
        if a.controller:
            cmd += ["--controller", a.controller]
        for s in a.set:
            cmd += ["--set", s]
        # Exit 1 is a run that missed its success criterion: still a result to read.
        rc = subprocess.run(cmd).returncode
        if rc not in (0, 1):
            sys.exit(f"{' '.join(cmd)}: exit {rc}")
        with open(os.path.join(out, "summary.json")) as f:
            summ = json.load(f)
        with open(os.path.join(out, "metrics.csv")) as f:
            m = list(csv.DictReader(f))
        end_t = float(m[-1]["t"])
        te = first_time(m, "entering", 0.95)
        tc = first_time(m, "coverage", 0.95)
        r = dict(seed=seed, te=te, tc=tc, ent=float(m[-1]["entering"]), cov=float(m[-1]["coverage"]),
                 u12=at_time(m, "uniformity", 12.0), uend=float(m[-1]["uniformity"]), col=summ["collisions"],
                 sep=summ["min_separation_m"], wall=summ["wall_time_s"], end_t=end_t)
        rows.append(r)
        fmt = lambda x: "  -  " if x is None else "%.2f" % x
        print("%4d %7s %7s %7.3f %7.3f %6.3f %8.3f %10d %7.3f %6.2f" % (seed, fmt(te), fmt(tc), r["ent"], r["cov"],
              r["u12"], r["uend"], r["col"], r["sep"], r["wall"]))
        sys.stdout.flush()
    n = len(rows)
    need = -(-9 * n // 10)  # ceil(0.9 n)
    by = sum(1 for r in rows if r["te"] is not None and r["tc"] is not None and max(r["te"], r["tc"]) <= a.by)
    ent1 = sum(1 for r in rows if r["ent"] >= 1.0)
    nocol = sum(1 for r in rows if r["col"] == 0)
    ue = [r["uend"] for r in rows]
    conv = sum(1 for r in rows if r["uend"] <= r["u12"])
    sep = min(r["sep"] for r in rows)
    print("entering and coverage >= 0.95 by %.0f s: %d/%d" % (a.by, by, n))
    print("final entering 1.0: %d/%d" % (ent1, n))
    print("runs without collisions: %d/%d (total %d)" % (nocol, n, sum(r["col"] for r in rows)))
    print("final uniformity: median %.3f max %.3f" % (statistics.median(ue), max(ue)))
    print("uniformity at end <= at 12 s: %d/%d" % (conv, n))
    print("min separation over all runs: %.3f m" % sep)
    print("wall time per run: mean %.2f s" % (sum(r["wall"] for r in rows) / n))
    if a.strict_paper:
        ok = (by == n and ent1 >= need and nocol == n and statistics.median(ue) <= 0.30 and max(ue) <= 0.60
              and conv >= need and sep >= 0.6)
    else:
        ok = by >= need and nocol == n
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
