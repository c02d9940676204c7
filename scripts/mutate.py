#!/usr/bin/env python3
"""Fault injection: does the test suite notice a small deliberate bug?

For every fault in scripts/mutations.yaml (a file, an exact snippet of it and its replacement) this
applies the fault, rebuilds only the test binaries that depend on the changed file (and the CLI,
which the apps tests run), runs the tests, reverts the file and records which tests failed. A
fault is "caught" when at least one test fails (or a test binary crashes or times out), "survived"
when all pass, "stale" when its snippet is no longer in the file (or is there more than once), and
"build-error" when the faulty code does not compile. Faults marked `equivalent:` cannot change
behaviour; they are listed with the reason and not run.

Run on demand, not in CI (a full run rebuilds and tests once per fault):

    python3 scripts/mutate.py                      # every fault, every test binary
    python3 scripts/mutate.py --affected           # only the suites that depend on the changed file
    python3 scripts/mutate.py --only stats-median-is-mean,sim-integration-half-step
    python3 scripts/mutate.py --hole statistics    # the faults tagged with one hole of issue 18
    python3 scripts/mutate.py --list               # the faults and whether their snippets are found

The build folder (default build-mutate) is configured on first use (Release, no micro-benchmarks).
The source tree is restored after every fault, also on Ctrl-C. Results: a table on stdout, and with
--markdown FILE the same table as Markdown (docs/testing.md shows the latest one).
"""

import argparse
import concurrent.futures
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent

# Which test suites (test/<suite>, binary test_<suite>) link each source folder: the layering
# apps -> benchmark -> report -> sim -> {formation, planners} -> collision -> core, plus the planner
# start-up object (OMPL adapters) that the planners, sim, report, benchmark and apps suites link.
_ABOVE_PLANNERS = ["planners", "planners_ompl", "sim", "report", "benchmark", "apps"]
SUITES_OF_FOLDER = {
    "core": ["core", "collision", "formation"] + _ABOVE_PLANNERS,
    "collision": ["collision"] + _ABOVE_PLANNERS,
    "planners": _ABOVE_PLANNERS,
    "planners/ompl": _ABOVE_PLANNERS,
    "formation": ["formation", "sim", "report", "benchmark", "apps"],
    "sim": ["sim", "report", "benchmark", "apps"],
    "report": ["report", "benchmark", "apps"],
    "benchmark": ["benchmark", "apps"],
    "apps": ["apps"],
}
OWN_SUITE = {"core": "core", "collision": "collision", "planners": "planners", "planners/ompl": "planners_ompl",
             "formation": "formation", "sim": "sim", "report": "report", "benchmark": "benchmark", "apps": "apps"}
ALL_SUITES = ["core", "collision", "planners", "planners_ompl", "formation", "sim", "report", "benchmark", "apps"]


def folder_of(path):
    parts = Path(path).parts
    if len(parts) >= 2 and parts[0] == "planners" and parts[1] == "ompl":
        return "planners/ompl"
    return parts[0]


def load_faults(list_path):
    with open(list_path) as f:
        data = yaml.safe_load(f)
    faults = data["faults"]
    seen = set()
    for fault in faults:
        for key in ("id", "file", "find", "replace"):
            if key not in fault:
                sys.exit(f"{list_path}: fault {fault.get('id', '?')} has no '{key}'")
        if fault["id"] in seen:
            sys.exit(f"{list_path}: duplicate fault id {fault['id']}")
        seen.add(fault["id"])
    return faults


def snippet_state(fault):
    """'ok', 'stale' (snippet missing / file missing) or 'ambiguous' (more than once)."""
    path = ROOT / fault["file"]
    if not path.exists():
        return "stale", None
    text = path.read_text()
    count = text.count(fault["find"])
    if count == 0:
        return "stale", text
    if count > 1:
        return "ambiguous", text
    return "ok", text


def run(cmd, log, timeout=None, cwd=ROOT):
    with open(log, "ab") as out:
        out.write(("\n$ " + " ".join(cmd) + "\n").encode())
        out.flush()
        try:
            return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            return "timeout"


def configure(build, log):
    if (build / "CMakeCache.txt").exists():
        return
    # One file per unit: a fault then recompiles its own file, not its folder's whole unity batch.
    rc = run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", "-DSWARMFORM_BUILD_BENCH=OFF",
              "-DSWARMFORM_UNITY_BUILD=OFF"], log)
    if rc != 0:
        sys.exit(f"cmake configure failed (see {log})")


def build_targets(build, suites, jobs, log):
    targets = [f"test_{s}" for s in suites] + (["swarmform"] if "apps" in suites else [])
    cmd = ["cmake", "--build", str(build), "-j", str(jobs), "--target"] + targets
    rc = run(cmd, log)
    if rc != 0:  # once more: on a loaded machine a link is now and then killed; a real error repeats
        rc = run(cmd, log)
    return rc


def run_suite(build, suite, timeout, out_dir, fail_fast=False):
    """Runs one GoogleTest binary; returns (suite, failed test names, note)."""
    binary = build / "test" / f"test_{suite}"
    if not binary.exists():
        return suite, [], "missing"
    report = out_dir / f"{suite}.json"
    if report.exists():
        report.unlink()
    try:
        cmd = [str(binary), f"--gtest_output=json:{report}", "--gtest_brief=1"]
        if fail_fast:
            cmd.append("--gtest_fail_fast")
        proc = subprocess.run(cmd, cwd=build / "test",
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=timeout)
    except subprocess.TimeoutExpired:
        return suite, [f"test_{suite} (timeout after {timeout} s)"], "timeout"
    failed = []
    if report.exists():
        try:
            data = json.loads(report.read_text())
            for ts in data.get("testsuites", []):
                for t in ts.get("testsuite", []):
                    if t.get("failures") or t.get("result") not in (None, "COMPLETED", "SKIPPED", "SUPPRESSED"):
                        failed.append(f"{ts['name']}.{t['name']}")
        except (ValueError, KeyError):
            pass
    if proc.returncode != 0 and not failed:
        failed.append(f"test_{suite} (exit {proc.returncode})")
    return suite, failed, ""


# Slowest first, so two binaries at once finish close together.
RUN_ORDER = ["apps", "sim", "benchmark", "planners", "report", "planners_ompl", "collision", "formation", "core"]


def run_suites(build, suites, jobs, timeout, out_dir, fail_fast=False):
    failed = {}
    suites = sorted(suites, key=RUN_ORDER.index)
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for suite, names, _ in pool.map(lambda s: run_suite(build, s, timeout, out_dir, fail_fast), suites):
            if names:
                failed[suite] = names
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--faults", default=str(ROOT / "scripts" / "mutations.yaml"), help="the fault list")
    ap.add_argument("--build", default=str(ROOT / "build-mutate"), help="build folder (configured if new)")
    ap.add_argument("--jobs", type=int, default=2, help="build jobs and test binaries run at once")
    ap.add_argument("--affected", action="store_true", help="run only the suites that link the changed file")
    ap.add_argument("--quick", action="store_true",
                    help="build and run the suite of the fault's own folder first, the other affected suites only "
                         "when it passes (implies --affected; lists the catchers of the first suite that fails)")
    ap.add_argument("--fail-fast", action="store_true",
                    help="stop each test binary at its first failing test (faster; lists one catcher per suite)")
    ap.add_argument("--no-baseline", action="store_true", help="skip the clean-tree test run (trust it is green)")
    ap.add_argument("--holes-first", action="store_true", help="run the faults tagged with a hole first")
    ap.add_argument("--only", default="", help="comma-separated fault ids")
    ap.add_argument("--hole", default="", help="only the faults tagged with this hole")
    ap.add_argument("--timeout", type=int, default=300, help="seconds per test binary before it counts as caught")
    ap.add_argument("--list", action="store_true", help="list the faults and their snippet state, run nothing")
    ap.add_argument("--markdown", default="", help="also write the result table as Markdown to this file")
    ap.add_argument("--json", default="", help="also write the results as JSON to this file (after every fault)")
    ap.add_argument("--table-from", default="", help="print (and --markdown) the table of a --json file; run nothing")
    args = ap.parse_args()

    if args.table_from:  # the table of an earlier (possibly interrupted) run's --json file
        print_table(json.loads(Path(args.table_from).read_text()), args.markdown)
        return 0
    faults = load_faults(args.faults)
    if args.only:
        wanted = set(args.only.split(","))
        unknown = wanted - {f["id"] for f in faults}
        if unknown:
            sys.exit("unknown fault ids: " + ", ".join(sorted(unknown)))
        faults = [f for f in faults if f["id"] in wanted]
    if args.hole:
        faults = [f for f in faults if f.get("hole") == args.hole]
    if args.holes_first:  # a stable sort: the tagged faults first, each group in list order
        faults.sort(key=lambda f: 0 if f.get("hole") else 1)

    if args.list:
        for f in faults:
            state = snippet_state(f)[0]
            if f.get("equivalent") and state == "ok":
                state = "equivalent"
            print(f"{f['id']:40s} {f['file']:40s} {state}")
        return 0

    build = Path(args.build).resolve()
    build.mkdir(parents=True, exist_ok=True)
    log = build / "mutate.log"
    out_dir = build / "mutate_reports"
    out_dir.mkdir(exist_ok=True)
    configure(build, log)

    # Baseline: everything built from the clean tree, and the tests that already fail (excluded).
    print("baseline build and run ...", flush=True)
    if build_targets(build, ALL_SUITES, args.jobs, log) != 0:
        sys.exit(f"the clean tree does not build (see {log})")
    baseline_failures = set()
    if not args.no_baseline:
        baseline = run_suites(build, ALL_SUITES, args.jobs, args.timeout, out_dir)
        baseline_failures = {name for names in baseline.values() for name in names}
    if baseline_failures:
        print("already failing on the clean tree (ignored below): " + ", ".join(sorted(baseline_failures)))

    current = {"path": None, "text": None}

    def restore():
        if current["path"] is not None:
            current["path"].write_text(current["text"])
            current["path"] = None

    def on_signal(signum, frame):
        restore()
        sys.exit(130)

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    results = []
    stop_file = build / "mutate.stop"  # touch it to stop after the current fault (the table is still printed)
    if stop_file.exists():
        stop_file.unlink()
    for k, f in enumerate(faults, 1):
        if stop_file.exists():
            print(f"stopped by {stop_file} before fault {k} of {len(faults)}", flush=True)
            break
        row = {"id": f["id"], "file": f["file"], "folder": folder_of(f["file"]), "hole": f.get("hole", ""),
               "caught_by": [], "seconds": 0.0}
        state, text = snippet_state(f)
        if f.get("equivalent") and state == "ok":
            row["result"] = "equivalent"
            row["note"] = f["equivalent"]
            results.append(row)
            continue
        if state != "ok":
            row["result"] = state
            results.append(row)
            print(f"[{k}/{len(faults)}] {f['id']}: {state}", flush=True)
            continue
        t0 = time.time()
        path = ROOT / f["file"]
        suites = SUITES_OF_FOLDER[folder_of(f["file"])]
        if not (build / "test" / "test_planners_ompl").exists():
            suites = [s for s in suites if s != "planners_ompl"]
        current["path"], current["text"] = path, text
        try:
            path.write_text(text.replace(f["find"], f["replace"], 1))
            if args.quick:
                # The suite of the fault's own folder first; the others only when it does not fail.
                own = OWN_SUITE[folder_of(f["file"])]
                groups = [[own], [s for s in suites if s != own]]
            else:
                groups = [suites]
            row["result"] = "survived"
            for group in groups:
                if not group:
                    continue
                if build_targets(build, group, args.jobs, log) != 0:
                    row["result"] = "build-error"
                    break
                to_run = group if (args.affected or args.quick) else ALL_SUITES
                failed = run_suites(build, to_run, args.jobs, args.timeout, out_dir, args.fail_fast)
                names = [n for ns in failed.values() for n in ns if n not in baseline_failures]
                if names:
                    row["caught_by"] = names
                    row["result"] = "caught"
                    break
        finally:
            restore()
        if not (args.affected or args.quick):
            # Unaffected binaries are run too, so bring the faulty ones back to the clean tree now.
            build_targets(build, suites, args.jobs, log)
        row["seconds"] = round(time.time() - t0, 1)
        results.append(row)
        shown = ", ".join(row["caught_by"][:3]) + (" ..." if len(row["caught_by"]) > 3 else "")
        print(f"[{k}/{len(faults)}] {f['id']}: {row['result']} ({row['seconds']} s) {shown}", flush=True)
        if args.json:  # after every fault, so an interrupted run keeps what it found
            Path(args.json).write_text(json.dumps(results, indent=1) + "\n")

    # Leave the build folder matching the clean tree.
    build_targets(build, ALL_SUITES, args.jobs, log)
    print_table(results, args.markdown)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1) + "\n")
    return 0


def summary_line(results):
    ran = [r for r in results if r["result"] in ("caught", "survived")]
    caught = sum(r["result"] == "caught" for r in ran)
    other = {}
    for r in results:
        if r["result"] not in ("caught", "survived"):
            other[r["result"]] = other.get(r["result"], 0) + 1
    rate = f"{100.0 * caught / len(ran):.0f}%" if ran else "-"
    extra = "".join(f", {v} {k}" for k, v in sorted(other.items()))
    return f"{caught} of {len(ran)} faults caught ({rate}){extra}"


def print_table(results, markdown_path):
    print()
    for r in results:
        who = ", ".join(r["caught_by"][:4]) + (f" (+{len(r['caught_by']) - 4})" if len(r["caught_by"]) > 4 else "")
        if r["result"] == "equivalent":
            who = r.get("note", "")
        print(f"{r['result']:11s} {r['id']:40s} {r['folder']:14s} {who}")
    print()
    print(summary_line(results))
    if markdown_path:
        lines = ["| fault | folder | hole | result | caught by (first tests) |", "|---|---|---|---|---|"]
        for r in results:
            who = ", ".join(f"`{n}`" for n in r["caught_by"][:3])
            if len(r["caught_by"]) > 3:
                who += f" (+{len(r['caught_by']) - 3} more)"
            if r["result"] == "equivalent":
                who = r.get("note", "")
            lines.append(f"| `{r['id']}` | {r['folder']} | {r['hole']} | {r['result']} | {who} |")
        lines += ["", summary_line(results) + ".", ""]
        Path(markdown_path).write_text("\n".join(lines))


if __name__ == "__main__":
    sys.exit(main())
