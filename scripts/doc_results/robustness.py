"""The robustness figures: the combined uncertainty check and the one-model-at-a-time sweep."""
import importlib.util
import os
import statistics

from _fmt import span, table

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = "data/scenarios/paper.yaml"
ROBUSTNESS = "data/bench/robustness.yaml"


def uncertainty_models():
    """The MODELS list of scripts/uncertainty_check.py: one definition of the combined check."""
    path = os.path.join(HERE, "..", "uncertainty_check.py")
    spec = importlib.util.spec_from_file_location("uncertainty_check", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.MODELS


# controller, the extra settings of its row (as the README's commands give them)
COMBINED_ROWS = [
    ("guided (default)", "guided", []),
    ("paper (safety gap 0.3 m)", "paper", ["controller.paper.safety_gap=0.3", "communication.stale_steps=50"]),
    ("shape_assembly", "shape_assembly", ["communication.stale_steps=50"]),
]


def combined_row(ctx, label, controller, extra):
    args = ["--controller", controller]
    for kv in uncertainty_models() + extra:
        args += ["--set", kv]
    runs = ctx.runs(PAPER, list(range(1, 11)), args)
    good = kept = 0
    t95, contacts = [], []
    for r in runs:
        s = r.summary
        t = s.get("t_enter95_s")
        safe = s["agent_collisions"] == 0 and s["obstacle_collisions"] == 0
        ok = t is not None and t <= 20.0 + 1e-9 and safe
        good += ok
        kept += ok and s["final"]["entering"] >= 0.95
        t95.append(t)
        contacts.append(s["agent_collisions"] + s["obstacle_collisions"])
    n = len(runs)
    return [label, f"{good}/{n}", f"{kept}/{n}", span(t95), span(contacts, 0)]


def combined(ctx):
    rows = ctx.parallel(lambda r: combined_row(ctx, *r), COMBINED_ROWS)
    return table(["controller", "entering >= 0.95 by 20 s, 0 collisions", "still >= 0.95 at 20 s",
                  "t_enter95 (s)", "contacts per run"], rows)


def sweep(ctx):
    """Success rate (final entering median) per axis value and controller, from the sweep's runs.csv."""
    rows = ctx.bench_rows(ROBUSTNESS)
    axes, controllers = [], []
    cell = {}
    for r in rows:
        name, _, rest = r["scenario"].partition("[")
        key, _, value = rest.rstrip("]").partition("=")
        if key not in axes:
            axes.append(key)
        if name not in controllers:
            controllers.append(name)
        cell.setdefault((key, name, value), []).append(r)
    values = {k: [] for k in axes}
    for (k, _, v) in cell:
        if v not in values[k]:
            values[k].append(v)
    out = []
    width = max(len(v) for v in values.values())
    for k in axes:
        for i, c in enumerate(controllers):
            cells = []
            for v in values[k]:
                mine = cell.get((k, c, v), [])
                ok = sum(1 for r in mine if r["success"] == "1")
                fe = [float(r["final_entering"]) for r in mine if r["final_entering"]]
                fe_text = f" ({statistics.median(fe):.2f})" if fe else ""
                cells.append(f"{100.0 * ok / len(mine):.0f}%{fe_text}" if mine else "-")
            cells += [""] * (width - len(cells))
            head = f"`{k}`: {' / '.join(values[k])}" if i == 0 else ""
            out.append([head, c] + cells)
    return table(["axis: values", "controller"] + [f"value {j + 1}" for j in range(width)], out)


BLOCKS = {
    "robustness.combined": combined,
    "robustness.sweep": sweep,
}


def model_runs(ctx, controller, extra):
    """The combined check's runs (seeds 1-10), with the same arguments as combined_row (shared cache)."""
    args = ["--controller", controller]
    for kv in uncertainty_models() + extra:
        args += ["--set", kv]
    return ctx.runs(PAPER, list(range(1, 11)), args)


def contacts(s):
    return s["agent_collisions"] + s["obstacle_collisions"]


def paper_gap(ctx):
    """The literal law under the combined models with the scenario's own safety gap (0.02 m)."""
    runs = model_runs(ctx, "paper", [])
    return f"{span([contacts(r.summary) for r in runs], 0)} contact events per run (seeds 1-10)"


def assembly_stale(ctx):
    """shape_assembly under the combined models without and with communication.stale_steps."""
    def lost(runs):
        return [r.summary for r in runs if r.summary["final"]["entering"] < 0.95]
    n = 10
    before = lost(model_runs(ctx, "shape_assembly", []))
    after_runs = model_runs(ctx, "shape_assembly", ["communication.stale_steps=50"])
    after = lost(after_runs)
    spread_after = max(r.summary["uncertainty"]["max_estimate_spread_m"] for r in after_runs)
    text = f"on {len(before)} of {n} seeds the final entering stays below 0.95"
    if before:
        text += (f" (estimate spread {span([s['uncertainty']['max_estimate_spread_m'] for s in before], 0)} m, "
                 f"final entering {span([s['final']['entering'] for s in before])})")
    text += (f"; `communication.stale_steps: 50` (an uninformed agent that heard nothing for 0.5 s lets its "
             f"velocity estimate decay instead of extrapolating) brings that to {len(after)} of {n} seeds")
    if after:
        text += " (final entering " + ", ".join(f"{s['final']['entering']:.2f} on seed {s['seed']}" for s in after) + ")"
    return text + f" and the spread to at most {spread_after:.0f} m"


BLOCKS["robustness.paper_gap"] = paper_gap
BLOCKS["robustness.assembly_stale"] = assembly_stale
