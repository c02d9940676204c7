#!/usr/bin/env python3
"""replay.html in a real browser (headless Chromium, no npm/pip packages).

Runs the paper scenario, opens its replay.html with the viewer's self-test fragment
(#t=0&selftest&at=20: the page draws t = 0 and t = 20, reads back where agents are drawn, presses play,
and writes the results as JSON into #selftest-result), dumps the DOM and checks:
  - no console error and no uncaught exception;
  - the page at t = 0 and t = 20 differs where the agents are;
  - the drawn positions of agents 0..4 at t = 20 map back to trajectories.csv's rows at t = 20
    (within one pixel plus the int16 quantisation step), and the pixel there has the agent colour;
  - play advances time;
  - the page is self-contained (no http(s) reference, no external script) and under 1 MB.
Also a two-run page (`swarmform replay DIR1 DIR2`) loads without errors; on traffic.yaml (10 s) each
moving disc is drawn at different places at t = 0 and t = 10 (cart_a where its loop puts it), and on
door.yaml (6 s) the door is absent at t = 0 and there at t = 5 and the replan is the plan shown; and,
when --big-page is
given, the load time of a 10,000-agent page is logged (not asserted).
Exit 77 (CTest: skipped) when Chromium is not installed.
"""
import argparse
import csv
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def open_page(browser, page, fragment, budget_ms=8000):
    """Loads page#fragment headless; returns (self-test JSON, stderr lines, seconds)."""
    with tempfile.TemporaryDirectory() as profile:
        cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
               "--window-size=1280,1000", "--virtual-time-budget=%d" % budget_ms, "--dump-dom",
               "file://" + os.path.abspath(page) + "#" + fragment]
        t = time.monotonic()
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        seconds = time.monotonic() - t
    m = re.search(r'<pre id="selftest-result">(.*?)</pre>', proc.stdout, re.S)
    if not m:
        sys.exit("FAIL: no self-test result in the DOM of %s#%s (exit %d)\nstderr:\n%s" %
                 (page, fragment, proc.returncode, proc.stderr[-3000:]))
    return json.loads(html.unescape(m.group(1))), proc.stderr.splitlines(), seconds


def console_errors(stderr_lines):
    # Chromium logs page console messages as "...:INFO:CONSOLE(line)] "message", source: ..."
    bad = []
    for line in stderr_lines:
        if "CONSOLE" in line and ("Uncaught" in line or "Error" in line or ":ERROR:" in line):
            bad.append(line)
    return bad


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)
    print("ok:", what)


def cart_a_anchor(t):
    """traffic.yaml's cart_a: the loop (12, 22) -> (22, 12) -> back at 1.5 m/s (leg 10 sqrt 2 m)."""
    leg = 10.0 * math.sqrt(2.0)
    s = (1.5 * t) % (2.0 * leg)
    if s > leg:
        s = 2.0 * leg - s
    return 12.0 + s / math.sqrt(2.0), 22.0 - s / math.sqrt(2.0)


def check_dynamic(args, browser, work):
    """A dynamic run's page: traffic.yaml's moving discs move, door.yaml shows its plans in turn."""
    traffic = os.path.join(work, "traffic")
    subprocess.run([args.swarmform, "run", os.path.join(args.source, "data", "scenarios", "traffic.yaml"),
                    "--out", traffic, "--no-figures", "--quiet", "--set", "duration=10"],
                   check=False)  # exit 1: the shape is not formed yet at 10 s
    check(os.path.exists(os.path.join(traffic, "replay.html")), "the 10 s traffic run wrote replay.html")
    result, stderr, _ = open_page(browser, os.path.join(traffic, "replay.html"), "t=0&selftest&at=10")
    check(result["errors"] == [] and console_errors(stderr) == [], "the traffic page loads without errors")
    obstacles = result.get("obstacles") or []
    check(len(obstacles) == 3 and all(o["moves"] for o in obstacles), "the traffic page has 3 moving obstacles")
    v = result["view"]
    moving = (232, 131, 15)  # the viewer's '#e8830f'
    for o in obstacles:
        (x0, y0), (x1, y1) = o["at0"], o["at1"]
        check(math.hypot(x1 - x0, y1 - y0) > 20.0,
              "%s is drawn at different places at t = 0 and t = 10 ((%.0f, %.0f) -> (%.0f, %.0f) px)" %
              (o["name"], x0, y0, x1, y1))
        for key in ("rgb0", "rgb1"):
            check(max(abs(p - q) for p, q in zip(o[key], moving)) <= 24,
                  "%s's pixel is the moving-obstacle orange (%s: %s)" % (o["name"], key, o[key]))
        check(max(abs(p - q) for p, q in zip(o["rgb1_at0"], moving)) > 24,
              "at t = 10 %s is no longer drawn where it was at t = 0 (%s)" % (o["name"], o["rgb1_at0"]))
    # cart_a's drawn anchor at t = 10 maps back to its loop: 15 m along, 0.858 m back from (22, 12)
    a = [o for o in obstacles if o["name"] == "cart_a"][0]
    x = (a["at1"][0] - v["ox"]) / v["s"]
    y = (v["oy"] - a["at1"][1]) / v["s"]
    ex, ey = cart_a_anchor(10.0)
    tol = 1.0 / v["s"] + 50.0 / 65000.0 + 1e-6
    check(abs(x - ex) <= tol and abs(y - ey) <= tol,
          "cart_a drawn at (%.3f, %.3f) at t = 10, its loop puts it at (%.3f, %.3f), tolerance %.3f m" %
          (x, y, ex, ey, tol))

    door = os.path.join(work, "door")
    subprocess.run([args.swarmform, "run", os.path.join(args.source, "data", "scenarios", "door.yaml"),
                    "--out", door, "--no-figures", "--quiet", "--set", "duration=6"], check=False)
    check(os.path.exists(os.path.join(door, "replay.html")), "the 6 s door run wrote replay.html")
    with open(os.path.join(door, "summary.json")) as f:
        plans = [p for p in json.load(f)["dynamic"]["plans"] if p["adopted"]]
    result, stderr, _ = open_page(browser, os.path.join(door, "replay.html"), "t=0&selftest&at=5")
    check(result["errors"] == [] and console_errors(stderr) == [], "the door page loads without errors")
    check(len(plans) >= 2 and plans[1]["t_s"] < 5.0, "door.yaml replans before t = 5 (%s)" %
          [p["t_s"] for p in plans])
    check(result.get("plan_shown") == [0, len([p for p in plans if p["t_s"] <= 5.0]) - 1],
          "the door page shows the initial plan at t = 0 and the replan at t = 5 (%s)" % result.get("plan_shown"))
    door_obstacle = (result.get("obstacles") or [None])[0]
    check(door_obstacle is not None and door_obstacle["at0"] is None and door_obstacle["at1"] is not None,
          "the door is not drawn at t = 0 and drawn at t = 5 (%s)" % door_obstacle)


def check_entered_per_frame(args, browser, work):
    """At t = 8 s of a shape_assembly run, mid-way into the shape, the agents drawn "entered" are
    metrics.csv's entering x N at that frame: the page colours an agent entered at that frame's
    formation pose, as the metric counts it (not at the final pose, which counts nearly all)."""
    out = os.path.join(work, "assembly")
    subprocess.run([args.swarmform, "run", os.path.join(args.source, "data", "scenarios", "paper.yaml"), "--out", out,
                    "--no-figures", "--quiet", "--controller", "shape_assembly", "--set", "duration=12"], check=False)
    with open(os.path.join(out, "metrics.csv")) as f:
        rows = [r for r in csv.DictReader(f) if abs(float(r["t"]) - 8.0) < 1e-9]
    check(len(rows) == 1, "metrics.csv has a row at t = 8")
    result, stderr, _ = open_page(browser, os.path.join(out, "replay.html"), "t=0&selftest&at=8")
    n = result["n"]
    expected = float(rows[0]["entering"]) * n
    check(result["errors"] == [] and console_errors(stderr) == [], "the shape_assembly page loads without errors")
    check(abs(result["frame_t"] - 8.0) < 1e-9, "the page draws the frame recorded at t = 8 (%s)" % result["frame_t"])
    check(0 < expected < n, "at t = 8 the swarm is part-way in (entering %s of %d)" % (rows[0]["entering"], n))
    check(result["entered_drawn"] == round(expected),
          "agents drawn entered at t = 8: %d, metrics.csv entering x N = %s x %d = %.2f" %
          (result["entered_drawn"], rows[0]["entering"], n, expected))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--swarmform", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--big-page", help="a 10,000-agent replay.html whose load time is logged")
    args = ap.parse_args()
    browser = chromium()
    if not browser:
        print("SKIPPED: chromium is not installed (scripts/install_deps.sh installs it)")
        return 77
    work = tempfile.mkdtemp(prefix="replay_browser_")
    try:
        paper = os.path.join(work, "paper")
        scenario = os.path.join(args.source, "data", "scenarios", "paper.yaml")
        subprocess.run([args.swarmform, "run", scenario, "--out", paper, "--no-figures", "--quiet"], check=True)
        page = os.path.join(paper, "replay.html")
        text = open(page, encoding="utf-8").read()
        size = os.path.getsize(page)
        print("paper replay.html: %d bytes" % size)
        check(size < 1_000_000, "the paper run's replay.html is under 1 MB (%d bytes)" % size)
        check(not re.search(r"https?://", text), "no http(s) reference in the page")
        check(not re.search(r"<script[^>]*\bsrc=", text) and not re.search(r"<link[^>]*\bhref=", text),
              "no external script or stylesheet")

        result, stderr, seconds = open_page(browser, page, "t=0&selftest&at=20")
        print("self-test:", json.dumps({k: v for k, v in result.items() if k != "agents"}))
        check(result["errors"] == [], "no uncaught exception in the page: %s" % result["errors"])
        check(console_errors(stderr) == [], "no console error: %s" % console_errors(stderr))
        check(abs(result["at"] - 20.0) < 1e-9, "the self-test drew t = 20 (%s)" % result["at"])
        check(result["diff_pixels"] > 100,
              "t = 0 and t = 20 differ where the agents are (%d pixels)" % result["diff_pixels"])

        rows = {}
        with open(os.path.join(paper, "trajectories.csv")) as f:
            for row in csv.DictReader(f):
                if abs(float(row["t"]) - 20.0) < 1e-9:
                    rows[int(row["agent"])] = (float(row["x"]), float(row["y"]))
        check(len(rows) == 30, "trajectories.csv has the 30 agents at t = 20")
        v = result["view"]
        tol = 1.0 / v["s"] + 50.0 / 65000.0 + 1e-6  # one pixel + one quantisation step (50 m map / 65,000)
        for a in result["agents"]:
            x = (a["px"] - v["ox"]) / v["s"]
            y = (v["oy"] - a["py"]) / v["s"]
            ex, ey = rows[a["i"]]
            check(abs(x - ex) <= tol and abs(y - ey) <= tol,
                  "agent %d drawn at (%.3f, %.3f), trajectories.csv (%.3f, %.3f), tolerance %.3f m" %
                  (a["i"], x, y, ex, ey, tol))
            # Within a few levels of the plain or the entered colour: an informed agent's orange ring
            # antialiases into the centre pixel (seen: (52, 155, 54) for the entered green).
            # The shared palette's agent sky blue and entered bluish green (report/plot.h roles).
            check(any(max(abs(p - q) for p, q in zip(a["rgb"], c)) <= 24 for c in ((86, 180, 233), (0, 158, 115))),
                  "agent %d's pixel has an agent colour (%s)" % (a["i"], a["rgb"]))
        check(result["play_to"] > result["play_from"] + 0.1,
              "play advances time (%.3f -> %.3f)" % (result["play_from"], result["play_to"]))

        # Two runs in sync: the paper run and a 5 s run of the same scenario with the published baseline.
        other = os.path.join(work, "baseline")
        subprocess.run([args.swarmform, "run", scenario, "--out", other, "--no-figures", "--quiet",
                        "--controller", "shape_assembly", "--set", "duration=5",
                        # a fifth of its agents fail at 1 s: the page then carries and draws failed agents
                        "--set", "faults.fraction=0.2", "--set", "faults.at=1"], check=False)
        both = os.path.join(work, "both.html")
        subprocess.run([args.swarmform, "replay", paper, other, "--out", both], check=True)
        result2, stderr2, _ = open_page(browser, both, "t=0&selftest&at=4")
        check(result2["errors"] == [] and console_errors(stderr2) == [], "the two-run page loads without errors")
        check(result2["runs"] == 2, "the two-run page plays 2 runs")
        check(abs(result2["t_range"][1] - 20.0) < 1e-9, "its time range is the longer run's (%s)" % result2["t_range"])

        check_entered_per_frame(args, browser, work)
        check_dynamic(args, browser, work)

        if args.big_page:
            result3, stderr3, seconds3 = open_page(browser, args.big_page, "t=0&selftest&loadonly", budget_ms=20000)
            check(result3["errors"] == [] and console_errors(stderr3) == [], "the 10,000-agent page loads without errors")
            print("LOG: 10,000-agent page (%d bytes, %d frames, decimation %d): script done %.0f ms after "
                  "navigation; chromium start to DOM dump %.1f s" %
                  (os.path.getsize(args.big_page), result3["frames"], result3["decimation"], result3["load_ms"], seconds3))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
