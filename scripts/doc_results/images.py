"""Figures and screenshots the README and docs/ show, drawn from real runs (`--images`).

Each function draws one file into `dest` and returns the share of pixels allowed to differ: 0 for the
Cairo figures (the same run gives the same pixels), a small share for Chromium screenshots (text
antialiasing may move a few pixels between versions of the browser).
"""
import glob
import os
import shutil
import subprocess

SCREENSHOT_TOLERANCE = 0.002
# The flags of scripts/replay_screenshots.sh: a fixed window, no GPU, a virtual time budget so the page
# has drawn before the capture.
CHROMIUM = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--hide-scrollbars",
            "--window-size=940,860", "--virtual-time-budget=3000"]


def run_folder(ctx, scenario, figures):
    """One seed-1 run with its replay page (and figures if asked), cached in the context."""
    key = ("images-run", scenario, figures, tuple(ctx.extra_sets))

    def make():
        out = ctx._folder(key)
        cmd = [ctx.exe, "run", scenario, "--out", out, "--quiet"] + ([] if figures else ["--no-figures"])
        for kv in ctx.extra_sets:  # --set acts on the images' runs too (a changed default)
            cmd += ["--set", kv]
        with ctx._slots:
            p = subprocess.run(cmd, cwd=ctx_source(), capture_output=True, text=True)
        if p.returncode not in (0, 1):
            raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
        return out
    return ctx._once(key, make)


def ctx_source():
    return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def screenshot(ctx, page, t, dest):
    profile = dest + ".profile"
    cmd = CHROMIUM + [f"--user-data-dir={profile}", f"--screenshot={dest}", f"file://{os.path.realpath(page)}#t={t}"]
    with ctx._slots:
        subprocess.run(cmd, capture_output=True, check=True)
    shutil.rmtree(profile, ignore_errors=True)
    return SCREENSHOT_TOLERANCE


def paper_replay(t):
    def draw(ctx, dest):
        return screenshot(ctx, os.path.join(run_folder(ctx, "data/scenarios/paper.yaml", False), "replay.html"), t,
                          dest)
    return draw


def door_replay(ctx, dest):
    return screenshot(ctx, os.path.join(run_folder(ctx, "data/scenarios/door.yaml", True), "replay.html"), 5, dest)


def door_trajectories(ctx, dest):
    shutil.copyfile(os.path.join(run_folder(ctx, "data/scenarios/door.yaml", True), "fig_trajectories.png"), dest)
    return 0.0


def robustness_plot(axis):
    """The robustness sweep's success-rate plot against one axis, every controller overlaid (bench merge draws it)."""
    def draw(ctx, dest):
        def make():
            out = ctx._folder(("images-robustness",))
            cmd = [ctx.exe, "bench", "merge", ctx.bench("data/bench/robustness.yaml"), "--out", out]
            with ctx._slots:
                p = subprocess.run(cmd, cwd=ctx_source(), capture_output=True, text=True)
            if p.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()[:300]}")
            return out
        out = ctx._once(("images-robustness",), make)
        found = glob.glob(os.path.join(out, "plots", f"axis_{axis}_success.png"))
        if len(found) != 1:
            raise RuntimeError(f"bench merge wrote no plot for {axis} (looked for {found})")
        shutil.copyfile(found[0], dest)
        return 0.0
    return draw


IMAGES = {
    "docs/img/replay_t0.png": paper_replay(0),
    "docs/img/replay_t8.png": paper_replay(8),
    "docs/img/replay_t20.png": paper_replay(20),
    "docs/img/replay_door_t5.png": door_replay,
    "docs/img/door_trajectories.png": door_trajectories,
    "docs/figures/robustness_neighbour_noise_success.png": robustness_plot("sensing.neighbour_noise"),
    "docs/figures/robustness_faults_success.png": robustness_plot("faults.fraction"),
}
