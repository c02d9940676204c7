#!/usr/bin/env python3
"""The plugin SDK end to end (issue 28): installs this build into a prefix inside the build folder,
builds the four example plugins of examples/plugins/ out of tree against the installed package
(find_package(swarmform)), and checks with the *installed* swarmform that each one shows in `list`
with its file as origin, runs in a scenario and in a bench, and that the metric's column is in
metrics.csv, summary.json, runs.csv and the bench tables.

Usage: plugin_sdk_test.py --source DIR --build DIR. Exit 0 when every check passes."""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

PLUGINS = {  # library -> (list topic, type id)
    "arc_wall_geometry": ("geometries", "arc_wall"),
    "pursuit_controller": ("controllers", "pursuit"),
    "spread_metric": ("metrics", "spread"),
    "regular_polygon_shape": ("shapes", "regular_polygon"),
}


def sh(cmd, cwd=None, env=None, expect=0):
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if r.returncode != expect:
        sys.exit(f"FAIL: {' '.join(cmd)} -> exit {r.returncode} (expected {expect})\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    return r.stdout


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    a = ap.parse_args()
    work = os.path.join(os.path.abspath(a.build), "sdk_test")
    shutil.rmtree(work, ignore_errors=True)
    prefix, plugin_build, out = (os.path.join(work, d) for d in ("prefix", "plugins", "out"))

    sh(["cmake", "--install", a.build, "--prefix", prefix])
    exe = os.path.join(prefix, "bin", "swarmform")
    check(os.path.isfile(exe), "the install has bin/swarmform")
    check(os.path.isfile(os.path.join(prefix, "lib", "cmake", "swarmform", "swarmformConfig.cmake")), "package config")
    check(os.path.isfile(os.path.join(prefix, "include", "swarmform", "sim", "plugin.h")), "sim/plugin.h installed")

    # Out of tree, against the installed package only (no path into the source or build tree).
    sh(["cmake", "-S", os.path.join(a.source, "examples", "plugins"), "-B", plugin_build,
        "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_PREFIX_PATH=" + prefix])
    sh(["cmake", "--build", plugin_build, "-j2"])
    libs = {name: os.path.join(plugin_build, f"lib{name}.so") for name in PLUGINS}
    for path in libs.values():
        check(os.path.isfile(path), path + " built")

    # SWARMFORM_PLUGIN_PATH: bare names resolve in the plugin folder.
    env = dict(os.environ, SWARMFORM_PLUGIN_PATH=plugin_build)
    flags = []
    for name in PLUGINS:
        flags += ["--plugin", name]
    for name, (topic, type_id) in PLUGINS.items():
        listed = json.loads(sh([exe, *flags, "list", topic, "--json"], env=env))
        entry = [e for e in listed if e["id"] == type_id]
        check(len(entry) == 1, f"list {topic} shows {type_id}")
        check(entry[0]["origin"] == libs[name], f"{type_id}'s origin is {libs[name]}, not {entry[0]['origin']}")
        text = sh([exe, *flags, "list", topic], env=env)
        check(f"origin: plugin {libs[name]}" in text, f"list {topic} (text) names the origin of {type_id}")

    # A run of the scenario that uses all four.
    scenario = os.path.join(a.source, "examples", "plugins", "scenario.yaml")
    sh([exe, *flags, "run", scenario, "--out", os.path.join(out, "run"), "--quiet", "--no-figures"], env=env)
    with open(os.path.join(out, "run", "metrics.csv")) as f:
        header = f.readline().strip().split(",")
        first = f.readline().strip().split(",")
    check(header[-1] == "spread", "metrics.csv ends with the spread column: " + ",".join(header))
    check(float(first[-1]) > 0.0, "spread has a value at t = 0")
    with open(os.path.join(out, "run", "summary.json")) as f:
        summary = json.load(f)
    check(isinstance(summary["final"].get("spread"), float), "summary.json has /final/spread")
    check(summary["controller"] == "pursuit", "the run used the pursuit controller")

    # A bench over the same scenario (2 seeds): runs.csv, summary.csv and summary.md carry the metric.
    bench = os.path.join(a.source, "examples", "plugins", "bench.yaml")
    sh([exe, *flags, "bench", bench, "--out", os.path.join(out, "bench"), "--quiet"], env=env)
    with open(os.path.join(out, "bench", "runs.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 2 and all(r["status"] == "ok" for r in rows), "both bench runs ran")
    check(all(float(r["final_spread"]) > 0.0 for r in rows), "runs.csv has final_spread")
    with open(os.path.join(out, "bench", "summary.csv")) as f:
        check("final_spread_median" in f.readline(), "summary.csv has final_spread_median")
    with open(os.path.join(out, "bench", "summary.md")) as f:
        check("spread (m)" in f.read(), "summary.md has the spread column")
    print("plugin SDK: 4 plugins built out of tree, listed, run and benched")


if __name__ == "__main__":
    main()
