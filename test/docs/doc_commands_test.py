#!/usr/bin/env python3
"""Tests of scripts/doc_commands.py: a correct document passes, and each kind of broken command in
a fixture document fails with its file:line. With --build BUILD it also runs a deliberately broken
real command (the planner id of issue 13's first report) against the real swarmform and expects the
harness to fail on it."""
import argparse
import os
import re
import stat
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
HARNESS = os.path.join(SOURCE, "scripts", "doc_commands.py")

# A stand-in swarmform: `run` needs a scenario, knows --seed/--out/--planner (only ompl_rrtstar),
# `--no-write` skips writing; `list planners` prints; unknown subcommands exit 2.
FAKE = r"""#!/usr/bin/env bash
sub=$1; shift || true
case "$sub" in
  --help) echo "Options: --help --plugin"; exit 0;;
  run)
    if [ "${1:-}" = "--help" ]; then echo "Options: --seed --out --planner --help"; exit 0; fi
    out=""; write=1; scen=""
    while [ $# -gt 0 ]; do
      case "$1" in
        --out) out=$2; shift 2;;
        --seed) shift 2;;
        --planner) [ "$2" = ompl_rrtstar ] || { echo "error: unknown planner '$2'" >&2; exit 2; }; shift 2;;
        --no-write) write=0; shift;;
        -*) echo "error: unknown argument $1" >&2; exit 2;;
        *) scen=$1; shift;;
      esac
    done
    [ -n "$scen" ] || { echo "error: scenario is required" >&2; exit 2; }
    if [ $write = 1 ] && [ -n "$out" ]; then mkdir -p "$out"; echo '{}' > "$out/summary.json"; fi
    exit 0;;
  list) echo "grid_astar ompl_rrtstar"; exit 0;;
  bench) sleep 100; exit 0;;
  *) echo "error: unknown subcommand '$sub'" >&2; exit 2;;
esac
"""


def fake_build(root):
    apps = os.path.join(root, "apps")
    os.makedirs(apps)
    exe = os.path.join(apps, "swarmform")
    with open(exe, "w") as f:
        f.write(FAKE)
    os.chmod(exe, os.stat(exe).st_mode | stat.S_IEXEC | stat.S_IXGRP | stat.S_IXOTH)
    return root


def harness(build, *files, source=None):
    cmd = [sys.executable, HARNESS, "--build", build, "--timeout", "20"]
    if source:
        cmd += ["--source", source]
    p = subprocess.run(cmd + list(files), capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def source_tree(root):
    """A minimal source tree for the fixtures: data/x.yaml."""
    os.makedirs(os.path.join(root, "data"))
    with open(os.path.join(root, "data", "x.yaml"), "w") as f:
        f.write("name: x\n")
    return root


failures = []


def check(cond, what, output=""):
    if not cond:
        failures.append(what + ("\n" + output if output else ""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", help="a real build folder: also check a broken real command fails")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        build = fake_build(os.path.join(tmp, "build"))
        src = source_tree(os.path.join(tmp, "src"))
        good = os.path.join(HERE, "fixtures", "good.md")
        broken = os.path.join(HERE, "fixtures", "broken.md")

        rc, out = harness(build, good, source=src)
        check(rc == 0, f"good.md should pass, got exit {rc}", out)
        check("not run: takes too long for this fixture" in out, "good.md: the not-run reason is printed", out)
        check("not run: slow on purpose" in out, "good.md: the inline not-run reason is printed", out)
        check(re.search(r"ok +\S*good.md:\d+: swarmform frobnicate", out) is not None,
              "good.md: an annotated exit 2 passes", out)
        check("--seed 3" in out, "good.md: a continued line is joined", out)

        rc, out = harness(build, broken, source=src)
        check(rc == 1, f"broken.md should fail with exit 1, got {rc}", out)
        with open(broken) as f:
            expected = [i for i, line in enumerate(f.read().split("\n"), 1) if "BROKEN" in line and i > 1]
        for line in expected:
            check(re.search(rf"broken\.md:{line}:", out) is not None,
                  f"broken.md:{line} (marked BROKEN) is not reported", out)
        check("exit 127, expected 0" in out, "the pasted pipe is reported with its exit code", out)
        check("unknown planner 'rrtstar'" in out, "the stderr of a failing command is shown", out)
        check("--out out/b was not written" in out, "a missing output is reported", out)
        check("'not run:' needs a reason" in out, "a not-run without a reason is an error", out)
        check("stdout is not JSON" in out, "a text output where JSON is promised is reported", out)
        check("lists no --frob" in out, "a synopsis with an unknown option is reported", out)
        with open(broken) as f:
            text = f.read().split("\n")
        fence = next(i for i, line in enumerate(text, 1) if line == "```" and text[i].startswith("untagged"))
        check(re.search(rf"broken\.md:{fence}: untagged code block", out) is not None,
              "an untagged fence is reported on its opening line", out)
        check("missing.md, which does not exist" in out, "a broken link is reported", out)

        if args.build:
            # The deliberately broken real example: issue 13's first report, against the real binary.
            real = os.path.join(tmp, "real.md")
            with open(real, "w") as f:
                f.write("```sh\nswarmform run data/scenarios/paper.yaml --planner rrtstar --out out/x\n"
                        "swarmform run data/scenarios/paper.yaml --planner ompl_rrtstar --no-figures --out out/y\n```\n")
            rc, out = harness(args.build, real, source=SOURCE)
            check(rc == 1, f"the real broken example should fail, got exit {rc}", out)
            check(re.search(r"FAIL \S*real\.md:2: .*exit 2, expected 0", out) is not None,
                  "the real wrong planner id is reported on line 2", out)
            check(re.search(r"ok +\S*real\.md:3:", out) is not None, "the real correct id passes on line 3", out)
    if failures:
        print("FAILED:\n" + "\n\n".join(failures))
        return 1
    print("doc_commands harness: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
