#!/usr/bin/env python3
"""Fails on an #include that points up or across the layering (docs/architecture.md).

    python -> apps' libraries; apps -> benchmark -> report -> sim -> {formation, planners} -> collision -> core
    planners/ompl -> planners (a planner library; only executables link it)

A folder may include its own headers and those of the folders below it, nothing else. formation/
and planners/ are siblings: neither includes the other (the controller consumes a polyline, whoever
made it). sim/ never includes planners/ompl/ (OMPL is optional). Tests mirror the folders and follow
the same rule (test/common and another suite's fixtures are allowed); perf/ and fuzz/ sit on top.
Third-party rule: only collision/*.cpp include FCL and only planners/ompl/*.cpp include OMPL, so
public headers stay free of both; only benchmark/sweep_mpi.cpp includes MPI.

Usage: check_layers.py [--root DIR]. Prints one line per violation, `file:line: ...`; exit 1 if any.
"""
import argparse
import os
import re
import subprocess
import sys

# Module -> the modules it may include (besides itself).
BELOW = {
    "core": [],
    "collision": ["core"],
    "planners": ["collision", "core"],
    "formation": ["collision", "core"],
    "planners/ompl": ["planners", "collision", "core"],
    "sim": ["formation", "planners", "collision", "core"],
    "report": ["sim", "formation", "planners", "collision", "core"],
    "benchmark": ["report", "sim", "formation", "planners", "collision", "core"],
    "apps": ["benchmark", "report", "sim", "formation", "planners", "planners/ompl", "collision", "core"],
    # The Python module sits beside the CLI, over the same libraries (never the CLI's own files).
    "python": ["benchmark", "report", "sim", "formation", "planners", "planners/ompl", "collision", "core"],
}
# Folders on top of everything: they may include any library (fuzz also reaches the CLI's parsers).
TOP = {
    "perf": [m for m in BELOW if m not in ("apps", "python")],
    "fuzz": list(BELOW),
    "examples": ["sim", "formation", "planners", "collision", "core"],  # plugins see the registries
}
# The MPI sweep's transport is the one file that sees MPI (the rest uses benchmark/sweep_transport.h).
MPI_FILE = "benchmark/sweep_mpi.cpp"
MPI_HEADERS = ("mpi.h", "mpi", "mpi++.h", "openmpi")
SKIP_DIRS = ("test/fixtures/", "build", ".git/")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def module_of(path):
    """The layering module of a source path (or include path), or None."""
    if path.startswith("planners/ompl/"):
        return "planners/ompl"
    head = path.split("/", 1)[0]
    if head in BELOW or head in TOP:
        return head
    return None


def allowed_for(path):
    """(module name, allowed modules) for the file at `path`, or None when unchecked."""
    if path.startswith("test/"):
        rest = path[len("test/"):]
        suite = rest.split("/", 1)[0]
        mod = "planners/ompl" if suite == "planners_ompl" else module_of(rest)
        if mod is None:
            return None
        # Tests use their own folder's library and everything below it, plus test helpers.
        return "test/" + suite, set(BELOW.get(mod, TOP.get(mod, []))) | {mod, "test"}
    mod = module_of(path)
    if mod is None:
        return None
    return mod, set(BELOW.get(mod, TOP.get(mod, []))) | {mod}


def tracked_sources(root):
    try:
        out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=root,
                             capture_output=True, text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        out = [os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs]
    return sorted(p for p in out if p.endswith((".h", ".cpp")) and not p.startswith(SKIP_DIRS)
                  and os.path.isfile(os.path.join(root, p)))


def check(root):
    problems = []
    for rel in tracked_sources(root):
        rule = allowed_for(rel)
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            lines = f.readlines()
        for n, line in enumerate(lines, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, target = m.groups()
            if kind == "<":
                third = target.split("/", 1)[0]
                if third == "fcl" and not (rel.startswith("collision/") and rel.endswith(".cpp")):
                    problems.append(f"{rel}:{n}: includes FCL (<{target}>); only collision/*.cpp may")
                if third == "ompl" and not (rel.startswith("planners/ompl/") and rel.endswith(".cpp")):
                    problems.append(f"{rel}:{n}: includes OMPL (<{target}>); only planners/ompl/*.cpp may")
                if third in MPI_HEADERS and rel != MPI_FILE:
                    problems.append(f"{rel}:{n}: includes MPI (<{target}>); only {MPI_FILE} may")
                continue
            if rule is None:
                continue
            name, allowed = rule
            if target.startswith("test/"):
                dep = "test"
            else:
                dep = module_of(target)
                if dep is None:
                    continue  # a file next to this one ("sim_fixtures.h")
                if name.startswith("test/") and dep not in allowed and os.path.isfile(os.path.join(root, "test", target)):
                    dep = "test"  # another suite's fixture header, e.g. "sim/sim_fixtures.h"
            if dep not in allowed:
                problems.append(f'{rel}:{n}: {name}/ may not include "{target}" ({dep}/ is above or beside it; '
                                f"{name}/ may use: {', '.join(sorted(a for a in allowed if a != name)) or 'nothing'})")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = ap.parse_args()
    problems = check(os.path.abspath(args.root))
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layering", file=sys.stderr)
        return 1
    print("check_layers: every include points down the layering")
    return 0


if __name__ == "__main__":
    sys.exit(main())
