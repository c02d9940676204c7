"""docs/controllers.md: what the controllers achieve on the paper scenario, other shapes, N = 100 and 300."""
import statistics

from _fmt import num, span, table

PAPER = "data/scenarios/paper.yaml"
LETTER = "data/scenarios/letter.yaml"
S300 = "data/scenarios/scale_300_formation.yaml"
TEN = list(range(1, 11))
# N = 100 and the other shapes at N = 300 are many runs: fewer seeds keep the CI check short.
FIVE = list(range(1, 6))
SHAPES30 = [("the star", "star.yaml"), ("the ring", "ring.yaml"), ("the thin-armed cross", "cross.yaml"),
            ("the non-convex hook", "hook.yaml")]
N100 = ["--set", "swarm.n=100", "--set", "swarm.placement.radius=7"]


def shape_args(f):
    return ["--set", f"shape.file=../shapes/{f}"]


class Stats:
    """What docs/controllers.md reports of a set of runs (seeds) up to `by` seconds."""

    def __init__(self, runs, by):
        self.n = len(runs)
        s = [r.summary for r in runs]
        self.te = [x["t_enter95_s"] for x in s]
        self.tc = [x["t_cover95_s"] for x in s]
        self.reached = sum(1 for a, b in zip(self.te, self.tc)
                           if a is not None and b is not None and a <= by + 1e-9 and b <= by + 1e-9)
        self.ent1 = sum(1 for x in s if x["final"]["entering"] >= 1.0)
        self.fe = [x["final"]["entering"] for x in s]
        self.uni = [x["final"]["uniformity"] for x in s]
        self.conv = sum(1 for r in runs if r.summary["final"]["uniformity"] <= r.at_time("uniformity", 12.0))
        self.col = sum(x["collisions"] for x in s)
        self.sep = min(x["min_separation_m"] for x in s)
        self.cell = s[0]["cell_size_m"]

    def of(self, k):
        return f"{k}/{self.n}"

    def key(self):
        return (self.te, self.tc, self.fe, self.uni, self.col, self.sep)


def stats(ctx, scenario, seeds, args, by):
    return Stats(ctx.runs(scenario, seeds, args), by)


def guided_paper(ctx):
    """The default controller on the paper scenario, seeds 1-10, safety filter off and on."""
    a = stats(ctx, PAPER, TEN, [], 20)
    b = stats(ctx, PAPER, TEN, ["--set", "controller.guided.safety=1"], 20)
    text = (f"entering and coverage >= 0.95 by 20 s on {a.of(a.reached)} (t_enter95 {span(a.te)} s, t_cover95 "
            f"{span(a.tc)} s), final entering 1.0 on {a.of(a.ent1)}, {a.col} collisions, final uniformity median "
            f"{num(statistics.median(a.uni), 3)}, max {num(max(a.uni), 3)}, uniformity at 20 s no higher than at "
            f"12 s on {a.of(a.conv)}, minimum separation {a.sep:.3f} m; ")
    if a.key() == b.key():
        return text + "the same numbers with `safety = 1`."
    return text + (f"with `safety = 1`: t_enter95 {span(b.te)} s, final entering 1.0 on {b.of(b.ent1)}, {b.col} "
                   f"collisions, minimum separation {b.sep:.3f} m.")


def shapes30(ctx):
    """The other shapes at N = 30 (the paper scenario with another shape file, by 20 s)."""
    st = ctx.parallel(lambda s: stats(ctx, PAPER, TEN, shape_args(s[1]), 20), SHAPES30)
    names = ", ".join(n for n, _ in SHAPES30[:-1]) + " and " + SHAPES30[-1][0]
    reached = ", ".join(str(s.reached) for s in st)
    ent1 = ", ".join(str(s.ent1) for s in st)
    uni = ", ".join(num(statistics.median(s.uni), 3) for s in st)
    col = sum(s.col for s in st)
    letter = stats(ctx, LETTER, TEN, [], 15)
    return (f"{names} reach entering and coverage >= 0.95 on {reached} of 10 seeds, with final entering 1.0 on "
            f"{ent1} of 10 (uniformity medians {uni}), {col} collisions in all. The letter A "
            f"(data/scenarios/letter.yaml, by 15 s): {letter.of(letter.reached)}, final entering 1.0 on "
            f"{letter.of(letter.ent1)}, uniformity median {num(statistics.median(letter.uni), 3)}, max "
            f"{num(max(letter.uni), 3)}, minimum separation {letter.sep:.3f} m.")


N100_SHAPES = [("the snowflake", PAPER, []), ("the letter", LETTER, []),
               ("the hook", PAPER, shape_args("hook.yaml")), ("the star", PAPER, shape_args("star.yaml")),
               ("the ring", PAPER, shape_args("ring.yaml")), ("the cross", PAPER, shape_args("cross.yaml"))]


def n100(ctx):
    """N = 100 on the paper map, seeds 1-5, by 20 s."""
    st = ctx.parallel(lambda s: stats(ctx, s[1], FIVE, s[2] + N100, 20), N100_SHAPES)
    parts = [f"{name} {s.of(s.reached)} (final entering 1.0 on {s.of(s.ent1)})" for (name, _, _), s in
             zip(N100_SHAPES, st)]
    return (f"seeds 1-5: {', '.join(parts)}; {sum(s.col for s in st)} collisions in all, minimum separation "
            f"{min(s.sep for s in st):.3f} m")


def n300(ctx):
    """The 300-agent scenario, seeds 1-10, by 40 s, safety filter off and on."""
    a = stats(ctx, S300, TEN, [], 40)
    b = stats(ctx, S300, TEN, ["--set", "controller.guided.safety=1"], 40)

    def col(s):
        return [f"{span(s.te)} s, {s.of(s.reached)} by 40 s", f"{span(s.tc)} s", s.of(s.ent1), f"{s.col}",
                f"{s.sep:.3f} m", f"median {num(statistics.median(s.uni))}, max {num(max(s.uni))}"]
    ca = col(a)
    cb = ["the same"] * len(ca) if a.key() == b.key() else col(b)
    labels = ["entering >= 0.95 at", "coverage >= 0.95 at", "final entering 1.0", "collisions (all seeds)",
              "minimum separation", "final uniformity (a sum over 300 agents)"]
    return table(["N = 300, seeds 1-10", "defaults (safety 0)", "`safety=1`"],
                 [[lab, x, y] for lab, x, y in zip(labels, ca, cb)])


S300_SHAPES = [("the star", "star.yaml"), ("the letter A", "letter_a.yaml"), ("the ring", "ring.yaml"),
               ("the cross", "cross.yaml"), ("the hook", "hook.yaml")]


def n300_shapes(ctx):
    st = ctx.parallel(lambda s: stats(ctx, S300, FIVE, shape_args(s[1]), 40), S300_SHAPES)
    parts = [f"{name} {s.of(s.reached)} (final entering 1.0 on {s.of(s.ent1)})" for (name, _), s in
             zip(S300_SHAPES, st)]
    return (f"seeds 1-5, entering and coverage >= 0.95 by 40 s: {', '.join(parts)}; {sum(s.col for s in st)} "
            f"collisions in all, minimum separation {span([s.sep for s in st], 3)} m")


RASTERS = ["snowflake.pgm", "snowflake_x4.pgm", "snowflake_x8.pgm"]


def strict(s):
    """--strict-paper of scripts/check_formation.py, on one set of runs."""
    ok = (s.reached == s.n and s.ent1 >= 0.9 * s.n and s.conv >= 0.9 * s.n and statistics.median(s.uni) <= 0.30
          and max(s.uni) <= 0.60 and s.col == 0 and s.sep >= 0.6)
    return "pass" if ok else "fail"


def fine_rasters(ctx):
    st = ctx.parallel(lambda f: stats(ctx, PAPER, TEN, [] if f == "snowflake.pgm" else shape_args(f), 20), RASTERS)
    rows = [[f"{f} (l = {s.cell:.3f} m)", s.of(s.reached), s.of(s.ent1),
             f"{num(statistics.median(s.uni), 3)} / {num(max(s.uni), 3)}", s.of(s.conv), f"{s.sep:.3f} m", s.col,
             strict(s)] for f, s in zip(RASTERS, st)]
    return table(["raster", ">= 0.95 by 20 s", "final entering 1.0", "uniformity median / max", "end <= 12 s",
                  "min sep", "collisions", "strict"], rows)


def paper_law(ctx):
    """The literal law (tuned gains) on the paper scenario, seeds 1-10, with and without its safety filter."""
    a = stats(ctx, PAPER, TEN, ["--controller", "paper"], 15)
    b = stats(ctx, PAPER, TEN, ["--controller", "paper", "--set", "controller.paper.safety=0"], 15)
    return (f"entering and coverage >= 0.95 by 15 s on {a.of(a.reached)} (t_enter95 {span(a.te)} s, t_cover95 "
            f"{span(a.tc)} s), final entering 1.0 on {a.of(a.ent1)}, {a.col} collisions, final uniformity median "
            f"{num(statistics.median(a.uni))} ({span(a.uni)}), lower at 20 s than at 12 s on {a.of(a.conv)}, and "
            f"minimum separation {a.sep:.3f} m. With `safety = 0` (eq. 17 as its only avoidance): {b.col} "
            f"collisions over the {b.n} runs, minimum separation {b.sep:.3f} m, uniformity median "
            f"{num(statistics.median(b.uni))} ({span(b.uni)})")


BLOCKS = {
    "controllers.guided_paper": guided_paper,
    "controllers.shapes30": shapes30,
    "controllers.n100": n100,
    "controllers.n300": n300,
    "controllers.n300_shapes": n300_shapes,
    "controllers.fine_rasters": fine_rasters,
    "controllers.paper_law": paper_law,
}
