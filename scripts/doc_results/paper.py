"""The paper scenario (data/scenarios/paper.yaml): one run, seeds 1-10, and the three controllers."""
import statistics

from _fmt import median_range, num, span, table

PAPER = "data/scenarios/paper.yaml"
SEEDS = list(range(1, 11))


def first_reach_and_stay(run, key, level=1.0):
    """(first time key >= level, time from which it stays >= level to the end or None)."""
    first = run.first_time(key, level)
    stay = None
    for r in run.metrics:
        if r[key] >= level:
            stay = r["t"] if stay is None else stay
        else:
            stay = None
    return first, stay


def experiment(ctx):
    runs = ctx.runs(PAPER, SEEDS)
    one = runs[0]
    first_in = [r.first_time("entering", 1e-9) for r in runs]
    te = [r.summary["t_enter95_s"] for r in runs]
    tc = [r.summary["t_cover95_s"] for r in runs]
    cov1, _ = first_reach_and_stay(one, "coverage")
    ent1, ent_stay = first_reach_and_stay(one, "entering")
    never_cov1 = sum(1 for r in runs if r.first_time("coverage", 1.0) is None)
    final_cov = [r.summary["final"]["coverage"] for r in runs]
    s = (f"Entering and coverage stay at 0 during the transit (the first agents enter at "
         f"{span(first_in, 1)} s), then rise steeply: entering crosses 0.95 at {span(te)} s and coverage at "
         f"{span(tc)} s (seeds 1-10, `t_enter95_s` and `t_cover95_s` of summary.json). On seed 1 (the default) "
         f"t_enter95 = {num(one.summary['t_enter95_s'])} s and t_cover95 = {num(one.summary['t_cover95_s'])} s; ")
    s += f"coverage first reaches 1 at {num(cov1, 1)} s" if cov1 is not None else "coverage never reaches 1"
    if ent1 is not None:
        s += f", and entering reaches 1 at {num(ent1, 1)} s"
        s += f" and stays there from {num(ent_stay, 1)} s." if ent_stay is not None else " (it does not stay there)."
    else:
        s += ", and entering never reaches 1."
    if never_cov1:
        s += (f" Coverage never reaches exactly 1 on {never_cov1} of {len(runs)} seeds (final coverage "
              f"{span(final_cov)}).")
    else:
        s += f" Coverage reaches exactly 1 on all {len(runs)} seeds."
    return s


# Rows of the controller table: label, safety filter label, extra run arguments.
CONTROLLER_ROWS = [
    ("`guided` (default)", "off", []),
    ("`guided`", "on", ["--set", "controller.guided.safety=1"]),
    ("`paper` (eqs. 14-18 as printed, tuned gains)", "on", ["--controller", "paper"]),
    ("`paper`", "off", ["--controller", "paper", "--set", "controller.paper.safety=0"]),
    ("`shape_assembly` (Sun et al. 2023)", "off", ["--controller", "shape_assembly", "--set", "shape.placement=goal"]),
]


def controller_row(ctx, label, safety, args):
    runs = ctx.runs(PAPER, SEEDS, args)
    te = [r.first_time("entering", 0.95) for r in runs]
    tc = [r.first_time("coverage", 0.95) for r in runs]
    fe = [r.summary["final"]["entering"] for r in runs]
    ent1 = sum(1 for x in fe if x >= 1.0)
    ent1_text = f"{ent1} / {len(runs)}" + (f" (final {span(fe)})" if ent1 == 0 else "")
    ue = [r.summary["final"]["uniformity"] for r in runs]
    conv = sum(1 for r in runs if r.summary["final"]["uniformity"] <= r.at_time("uniformity", 12.0))
    col = sum(r.summary["collisions"] for r in runs)
    sep = min(r.summary["min_separation_m"] for r in runs)
    return [label, safety, median_range(te), median_range(tc, 1), ent1_text, median_range(ue, 3),
            f"{conv} / {len(runs)}", col, f"{sep:.3f}"]


def controllers(ctx):
    rows = ctx.parallel(lambda row: controller_row(ctx, *row), CONTROLLER_ROWS)
    return table(["controller (layer at the goal)", "safety filter", "t_enter95 (s)", "t_cover95 (s)",
                  "final entering = 1", "final uniformity", "uniformity at 20 s <= at 12 s",
                  "collisions (all seeds)", "min separation (m)"], rows)


def seed1_line(ctx):
    """What `swarmform run data/scenarios/paper.yaml` prints for seed 1, the numbers only."""
    s = ctx.run(PAPER, 1).summary
    return (f"t_enter95 {num(s['t_enter95_s'])} s, t_cover95 {num(s['t_cover95_s'])} s, final entering "
            f"{s['final']['entering']:.3f}, coverage {s['final']['coverage']:.3f}, uniformity "
            f"{s['final']['uniformity']:.3f}, {s['collisions']} collisions, minimum separation "
            f"{s['min_separation_m']:.3f} m")


BLOCKS = {
    "paper.experiment": experiment,
    "paper.controllers": controllers,
    "paper.seed1": seed1_line,
}


def t_enter95(ctx):
    """Seed 1's t_enter95 as `swarmform run` prints it."""
    return f"{num(ctx.run(PAPER, 1).summary['t_enter95_s'])} s"


# docs/scenario.md's --set example (the same overrides as its command).
OVERRIDES = ["--set", "swarm.n=50", "--set", "controller.gains.c1=3", "--set", "start=[5,5]",
             "--set", "obstacles.0.position=[20,30]", "--set", "planner.id=ompl_rrtstar"]


def overrides(ctx):
    s = ctx.run(PAPER, 1, OVERRIDES).summary
    return (f"entering {s['final']['entering']:.3f} and coverage {s['final']['coverage']:.3f} at "
            f"{s['duration_s']:g} s")


BLOCKS["paper.t_enter95"] = t_enter95
BLOCKS["scenario.overrides"] = overrides


def contrast(ctx):
    """The sentences under the controller table: how far apart the laws are, and the travelling layer."""
    guided = ctx.runs(PAPER, SEEDS, CONTROLLER_ROWS[0][2])
    literal = ctx.runs(PAPER, SEEDS, CONTROLLER_ROWS[2][2])
    ug = statistics.median(r.summary["final"]["uniformity"] for r in guided)
    up = statistics.median(r.summary["final"]["uniformity"] for r in literal)
    sep = min(r.summary["min_separation_m"] for r in literal)
    travel = ctx.runs(PAPER, SEEDS, ["--controller", "shape_assembly", "--set", "shape.placement=travel"])
    ent0 = [r.metrics[0]["entering"] for r in travel]
    ue = [r.summary["final"]["uniformity"] for r in travel]
    te = [r.summary["t_enter95_s"] for r in travel]
    return (f"The literal `paper` law's final uniformity is {up / ug:.0f} times the guided law's (medians "
            f"{up:.3f} and {ug:.3f}), and it keeps bodies apart only through the safety filter (minimum "
            f"separation {sep:.3f} m; contact is at 0.40 m and the filter keeps a 0.02 m gap). `shape_assembly` "
            f"has no path term: with its layer at the goal it heads straight for it and stalls at the obstacle "
            f"band. With its layer travelling on the negotiated reference (`shape.placement: travel`, its "
            f"`auto`), it is a different task: the layer is centred on the swarm at t = 0, so entering is "
            f"already {span(ent0)} before anything moves (t_enter95 {span(te)} s) and final uniformity is "
            f"{span(ue)}.")


BLOCKS["paper.contrast"] = contrast


def first_enter(ctx):
    """When the first agents enter on seeds 1-10 (the same runs as paper.experiment)."""
    return span([r.first_time("entering", 1e-9) for r in ctx.runs(PAPER, SEEDS)], 1)


BLOCKS["paper.first_enter"] = first_enter
