#!/usr/bin/env python3
"""Issue 13: facts the docs state agree with the code, and the docs stand on their own.
- max_iterations: the default docs/plugins.md tables is what `swarmform list planners --json` declares
  for every OMPL type, and no doc or bundled config claims another default;
- no file of the repository cites the internal design notes (by their section sign or file name) or a
  folder outside the repository.
Usage: doc_facts_test.py --build BUILD"""
import argparse
import json
import os
import re
import subprocess
import sys

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    args = ap.parse_args()
    problems = []
    exe = os.path.join(args.build, "apps", "swarmform")
    planners = json.loads(subprocess.run([exe, "list", "planners", "--json"], capture_output=True, text=True,
                                         check=True).stdout)
    with open(os.path.join(SOURCE, "docs", "plugins.md")) as f:
        plugins = f.read()
    m = re.search(r"^\| `max_iterations` \| (\S+) \|", plugins, re.M)
    if not m:
        problems.append("docs/plugins.md: no max_iterations row in the common parameters table")
    for p in planners:
        if not p["type"].startswith("ompl_"):
            continue
        spec = {s["name"]: s for s in p["params"]}
        if "max_iterations" not in spec:
            problems.append(f"{p['type']} declares no max_iterations")
        elif m and spec["max_iterations"]["default"] != m.group(1):
            problems.append(f"{p['type']}: max_iterations default {spec['max_iterations']['default']}, "
                            f"docs/plugins.md says {m.group(1)}")
    claim = re.compile(r"max_iterations[^\n]{0,40}default(?: is)?:? (\d+)|(\d+)-iteration limit")
    for rel in ["README.md", "data/bench/default.yaml", "data/bench/paper_planners.yaml"] + \
            ["docs/" + f for f in sorted(os.listdir(os.path.join(SOURCE, "docs"))) if f.endswith(".md")]:
        with open(os.path.join(SOURCE, rel)) as f:
            for n, line in enumerate(f, 1):
                for c in claim.finditer(line):
                    value = c.group(1) or c.group(2)
                    if m and value != m.group(1):
                        problems.append(f"{rel}:{n}: claims a max_iterations default of {value}")
    # Nothing cites the design notes or a path outside the repository.
    # Spelled in pieces so that this checker does not match itself.
    notes, outside = "DES" + "IGN", "sha" + "red"
    cite = re.compile(notes + r" §|" + notes + r"\.md|\.\./" + outside + r"|/work/" + outside)
    skip_dirs = {".git", "build", "out"}
    for root, dirs, files in os.walk(SOURCE):
        dirs[:] = [d for d in dirs if d not in skip_dirs and not d.startswith("build")]
        for name in files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, SOURCE)
            if rel == os.path.join("test", "docs", "doc_facts_test.py"):
                continue
            try:
                with open(path, encoding="utf-8") as f:
                    for n, line in enumerate(f, 1):
                        if cite.search(line):
                            problems.append(f"{rel}:{n}: cites something outside the repository: {line.strip()}")
            except (UnicodeDecodeError, OSError):
                continue
    if problems:
        print("\n".join(problems))
        return 1
    print("doc facts: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
