"""docs/dynamic.md: the dynamic scenarios with and without replanning (runs and the dynamic bench)."""
import statistics

from _fmt import num, span, table

SEEDS = list(range(1, 11))
SCENARIOS = [("door", "data/scenarios/door.yaml"), ("unknown wall", "data/scenarios/unknown_wall.yaml"),
             ("traffic", "data/scenarios/traffic.yaml")]
DYNAMIC = "data/bench/dynamic.yaml"


def mode(replan):
    return ["--set", f"replan.enabled={'true' if replan else 'false'}"]


def cell(runs, replan):
    s = [r.summary for r in runs]
    n = len(s)
    fe = [x["final"]["entering"] for x in s]
    reached = sum(1 for x in fe if x >= 0.95)
    static = sum(x["dynamic"].get("static_obstacle_collisions", x["obstacle_collisions"]) for x in s)
    moving = sum(x["dynamic"].get("moving_obstacle_collisions", 0) for x in s)
    agents = sum(x["agent_collisions"] for x in s)
    text = f"final entering {span(fe)}, >= 0.95 on {reached}/{n}"
    if replan:
        replans = [x["dynamic"].get("replans", 0) for x in s]
        text += f", replans per run: {span(replans, 0)}"
        first = [p["t_s"] for x in s for p in x["dynamic"].get("plans", [])[1:2]]
        if first:
            text += f" (the first at {span(first)} s)"
    found = [d["t_s"] for x in s for d in x["dynamic"].get("discovered", [])[:1]]
    if found:
        text += f", sensed at {span(found)} s"
    return text + f"; collisions: {static} static, {moving} moving, {agents} between agents (all seeds)"


def replanning(ctx):
    rows = []
    for name, path in SCENARIOS:
        off, on = ctx.parallel(lambda m: ctx.runs(path, SEEDS, mode(m)), [False, True])
        rows.append([name, cell(off, False), cell(on, True)])
    return table(["scenario", "without replanning", "with replanning"], rows)


def first_replan(ctx):
    """The door run's (seed 1) replan time, as the legend prints it."""
    plans = ctx.run("data/scenarios/door.yaml", 1).summary["dynamic"]["plans"]
    return f"{plans[1]['t_s']:.2f}" if len(plans) > 1 else "-"


def discovered(ctx):
    d = ctx.run("data/scenarios/unknown_wall.yaml", 1).summary["dynamic"]["discovered"]
    return f"{d[0]['t_s']:.2f}" if d else "-"


def traffic_delay(ctx):
    """How much later the traffic runs form with replanning, from the dynamic bench."""
    rows = [r for r in ctx.bench_rows(DYNAMIC) if r["scenario"] == "traffic"]

    def med(p):
        v = [float(r["t_enter95_s"]) for r in rows if r["planner"] == p and r["t_enter95_s"]]
        return statistics.median(v) if v else None
    off, on = med("astar"), med("astar_replan")
    if off is None or on is None:
        return "On the traffic scenario one of the two never reaches entering 0.95."
    d = on - off
    if abs(d) < 0.05:
        return (f"With replanning the traffic runs form as fast as without (t_enter95 median {num(on, 1)} s "
                f"against {num(off, 1)} s).")
    word = "later" if d > 0 else "earlier"
    return (f"With replanning the traffic runs form about {num(abs(d), 1)} s {word} (t_enter95 median "
            f"{num(on, 1)} s against {num(off, 1)} s)" + (", because the swarm detours around a disc that "
                                                          "crossed its look-ahead." if d > 0 else "."))


BLOCKS = {
    "dynamic.replanning": replanning,
    "dynamic.first_replan": first_replan,
    "dynamic.discovered": discovered,
    "dynamic.traffic_delay": traffic_delay,
}
