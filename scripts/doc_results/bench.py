"""Bench tables quoted in README.md and docs/: computed from runs.csv of real sweeps."""
import os
import statistics

from _fmt import g3, table

PAPER_PLANNERS = "data/bench/paper_planners.yaml"
DYNAMIC = "data/bench/dynamic.yaml"
ROBUSTNESS = "data/bench/robustness.yaml"


def fnum(x):
    return None if x in ("", None) else float(x)


def order(rows, key):
    """Distinct values of `key` in first-seen order (runs.csv is in config order)."""
    out = []
    for r in rows:
        if r[key] not in out:
            out.append(r[key])
    return out


def med(values):
    v = [x for x in values if x is not None]
    return statistics.median(v) if v else None


def paper_planners(ctx):
    """Every planner on the paper scenario, seeds 1-10: medians and the success count."""
    rows = ctx.bench_rows(PAPER_PLANNERS)
    out = []
    for p in order(rows, "planner"):
        mine = [r for r in rows if r["planner"] == p]
        ok = sum(1 for r in mine if r["success"] == "1")
        label = f"{p} ({mine[0]['planner_type']})" if p != mine[0]["planner_type"] else p
        out.append([label, g3(med(fnum(r["path_length_m"]) for r in mine)),
                    g3(med(fnum(r["path_clearance_m"]) for r in mine)),
                    g3(med(fnum(r["t_enter95_s"]) for r in mine)), g3(med(fnum(r["t_cover95_s"]) for r in mine)),
                    sum(int(r["collisions"]) for r in mine), f"{ok} / {len(mine)}"])
    return table(["planner", "path length (m)", "path clearance (m)", "t_enter95 (s)", "t_cover95 (s)",
                  "collisions (all seeds)", "success (entering >= 0.95 by 15 s)"], out)


def valid_run(r):
    """The bench's ranking rule (docs/bench.md, "Statistics and valid results"): the run met its success
    rule and its path does not cross an obstacle."""
    clearance = fnum(r["path_clearance_m"])
    return r["success"] == "1" and not (clearance is not None and clearance < 0)


def crosses(r):
    clearance = fnum(r["path_clearance_m"])
    return clearance is not None and clearance < 0


def success_grid(rows, path_rule=True):
    """planner x scenario success rates, the best valid one of each column in bold; a planner with no
    valid run there (its path crosses an obstacle, or it never succeeds) is marked and never bold.
    path_rule=False: validity is success alone (dynamic scenarios, whose first plan may cross an
    obstacle that was unknown when it was planned and that the replan avoids)."""
    scenarios = order(rows, "scenario")
    planners = order(rows, "planner")
    rate, valid, ranks = {}, {}, {}
    for s in scenarios:
        for p in planners:
            mine = [r for r in rows if r["scenario"] == s and r["planner"] == p]
            rate[s, p] = 100.0 * sum(1 for r in mine if r["success"] == "1") / len(mine) if mine else None
            valid[s, p] = any(valid_run(r) if path_rule else r["success"] == "1" for r in mine)
            # A planner whose path crosses an obstacle on any seed does not rank (its rate counts those runs).
            ranks[s, p] = valid[s, p] and not (path_rule and any(crosses(r) for r in mine))
    best = {s: max((rate[s, p] for p in planners if rate[s, p] is not None and ranks[s, p]), default=None)
            for s in scenarios}
    out = []
    for p in planners:
        cells = []
        for s in scenarios:
            v = rate[s, p]
            text = "-" if v is None else f"{v:.0f}%"
            if v is not None and ranks[s, p] and v == best[s] and v > 0:
                text = f"**{text}**"
            elif v is not None and not valid[s, p]:
                text += " \u2717"
            cells.append(text)
        out.append([p] + cells)
    return table(["planner"] + scenarios, out)


def default_success(ctx):
    return success_grid(ctx.bench_rows(None))


def dynamic_success(ctx):
    return success_grid(ctx.bench_rows(DYNAMIC), path_rule=False)


def default_size(ctx):
    rows = ctx.bench_rows(None)
    n_s, n_p = len(order(rows, "scenario")), len(order(rows, "planner"))
    n_seed = len(order(rows, "seed"))
    return f"{n_s} scenarios x {n_p} planners x {n_seed} seeds = {len(rows)} runs"


def u_trap_excerpt(ctx):
    """A few planners on the U-trap: medians over the seeds of the bundled suite."""
    rows = [r for r in ctx.bench_rows(None) if r["scenario"] == "u_trap"]
    out = []
    for p in ["straight", "astar", "ompl_rrtstar", "ompl_bitstar"]:
        mine = [r for r in rows if r["planner"] == p]
        ok = sum(1 for r in mine if r["success"] == "1")
        out.append([p, g3(med(fnum(r["path_length_m"]) for r in mine)),
                    g3(med(fnum(r["path_clearance_m"]) for r in mine)),
                    g3(med(fnum(r["t_enter95_s"]) for r in mine)), g3(med(fnum(r["t_cover95_s"]) for r in mine)),
                    g3(med(fnum(r["final_entering"]) for r in mine)), sum(int(r["collisions"]) for r in mine),
                    f"{ok} / {len(mine)}"])
    return table(["planner", "path length (m)", "clearance (m)", "t enter95 (s)", "t cover95 (s)",
                  "final entering", "collisions", "success"], out)


def robustness_axis(ctx):
    """The sweep's own robustness_axis.md, as the bench writes it (its first heading dropped)."""
    with open(os.path.join(ctx.bench(ROBUSTNESS), "axis.md")) as f:
        text = f.read()
    lines = text.splitlines()
    if lines and lines[0].startswith("# "):
        lines = lines[1:]
    return "\n".join(lines).strip("\n")


BLOCKS = {
    "bench.paper_planners": paper_planners,
    "bench.default_success": default_success,
    "bench.default_size": default_size,
    "bench.u_trap": u_trap_excerpt,
    "bench.dynamic_success": dynamic_success,
    "bench.robustness_axis": robustness_axis,
}


def paper_straight(ctx):
    """One sentence on the straight baseline of the paper-planners sweep."""
    mine = [r for r in ctx.bench_rows(PAPER_PLANNERS) if r["planner"] == "straight"]
    ok = sum(1 for r in mine if r["success"] == "1")
    fe = med(fnum(r["final_entering"]) for r in mine)
    if ok == len(mine):
        return (f"On the paper's map the straight baseline also succeeds ({ok} / {len(mine)}): the band of ten "
                f"points is thin enough for the agents' local avoidance to slide around it.")
    return (f"On the paper's map the straight baseline succeeds on {ok} of {len(mine)} seeds (final entering "
            f"median {g3(fe)}): the straight line runs into the band of points, and the default controller "
            f"follows its path rather than sliding around what blocks it.")


BLOCKS["bench.paper_straight"] = paper_straight


# (name, file, the entry's `set` as CLI options): the suite's scenario entries (data/bench/default.yaml).
DEFAULT_SCENARIOS = [("paper", "data/scenarios/paper.yaml", []),
                     ("paper_literal", "data/scenarios/paper.yaml", ["--controller", "paper"])] + [
    (n, f"data/bench/scenarios/{n}.yaml", []) for n in ["u_trap", "corridor", "maze", "clutter", "office"]]


def default_controllers(ctx):
    """Which controller each scenario of the bundled suite runs (its file's `controller.name` or its entry's `set`)."""
    runs = ctx.parallel(lambda sc: ctx.run(sc[1], 1, ["--planner", "astar"] + sc[2]), DEFAULT_SCENARIOS)
    by = {}
    for (name, _, _), run in zip(DEFAULT_SCENARIOS, runs):
        by.setdefault(run.summary["controller"], []).append(name)
    parts = [f"`{c}` on {', '.join(names)}" for c, names in sorted(by.items(), key=lambda kv: -len(kv[1]))]
    return "; ".join(parts)


BLOCKS["bench.default_controllers"] = default_controllers


def straight_where(ctx):
    """Where the straight baseline reaches the shape in the bundled suite, and where the planners do."""
    rows = ctx.bench_rows(None)
    scenarios = order(rows, "scenario")

    def ok(p, s):
        mine = [r for r in rows if r["planner"] == p and r["scenario"] == s]
        return sum(1 for r in mine if r["success"] == "1"), len(mine)
    fails = [s for s in scenarios if ok("straight", s)[0] == 0]
    some = [s for s in scenarios if ok("straight", s)[0] > 0]
    text = "the straight baseline "
    text += f"never succeeds on {', '.join(fails)}" if fails else "succeeds somewhere on every scenario"
    if some:
        text += " and succeeds on " + ", ".join(f"{s} ({ok('straight', s)[0]} / {ok('straight', s)[1]})"
                                                 for s in some)
    planners = [p for p in order(rows, "planner") if p != "straight"]
    full = [p for p in planners if all(ok(p, s)[0] == ok(p, s)[1] for s in scenarios)]
    short = [p for p in planners if p not in full]
    text += f"; {len(full)} of the {len(planners)} planners succeed on every run of every scenario"
    if short:
        text += " (not: " + ", ".join(short) + ")"
    return text + "."


BLOCKS["bench.straight_where"] = straight_where
