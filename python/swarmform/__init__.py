"""swarmform: global path planning + distributed shape formation for robot swarms, from Python.

The same runs as the ``swarmform`` command-line tool (same seed, same bytes), with the results as
NumPy arrays and pandas tables::

    import swarmform
    sc = swarmform.Scenario.load("data/scenarios/paper.yaml")
    sc.set("swarm.n", 40)                  # the CLI's --set swarm.n=40
    run = swarmform.run(sc, seed=1)
    run.summary["final"]["entering"], run.metrics.tail(), run.trajectories.shape

See docs/python.md.
"""
import json
import os
import shutil
import tempfile
import warnings as _warnings
from typing import Any, Dict, List, Optional, Union

from . import _core
from .errors import InputError, InternalError, OutOfRangeError, SwarmformError
from .extensions import Planner, PlanRequest, SwarmSnapshot, register_controller, register_planner

__version__ = _core.version
Scenario = _core.Scenario
Simulation = _core.Simulation

__all__ = [
    "Scenario", "Simulation", "Run", "BenchResult", "run", "plan", "bench", "planners", "controllers",
    "Planner", "PlanRequest", "SwarmSnapshot", "register_planner", "register_controller",
    "InputError", "SwarmformError", "OutOfRangeError", "InternalError",
]


def _scenario(sc) -> "Scenario":
    if isinstance(sc, Scenario):
        return sc
    if isinstance(sc, (str, os.PathLike)):
        return Scenario.load(os.fspath(sc))
    if isinstance(sc, dict):
        return Scenario.from_dict(sc)
    raise TypeError(f"expected a swarmform.Scenario, a scenario file or a dict, not {type(sc).__name__}")


class Run:
    """One finished run (what ``swarmform run`` computes), read without copies where it can be."""

    def __init__(self, result: "_core.RunResult"):
        self._r = result
        self._summary = None
        self._metrics = None

    @property
    def summary(self) -> Dict[str, Any]:
        """summary.json as a dict (the same keys, the same values)."""
        if self._summary is None:
            self._summary = json.loads(self._r.summary_json)
        return self._summary

    @property
    def metrics(self):
        """metrics.csv as a pandas DataFrame (its columns: t, coverage, entering, ...)."""
        if self._metrics is None:
            import pandas as pd
            self._metrics = pd.DataFrame(self._r.metric_columns)
        return self._metrics

    @property
    def trajectories(self):
        """Recorded positions, time x agent x (x, y): a read-only view of the run's memory."""
        return self._r.trajectories

    @property
    def velocities(self):
        """Recorded velocities, time x agent x (vx, vy), read-only like trajectories."""
        return self._r.velocities

    @property
    def times(self):
        """The recorded times (s), one per row of trajectories."""
        return self._r.times

    @property
    def path(self):
        """The planned path (N x 2; empty when planning failed)."""
        return self._r.path

    @property
    def plan(self) -> Dict[str, Any]:
        """The first plan: status, path, length, time_s, expansions, message."""
        return self._r.plan

    @property
    def plans(self) -> List[Dict[str, Any]]:
        """Every plan of a dynamic run (plans.csv), the first at t = 0; empty for a static run."""
        return self._r.plans

    @property
    def warnings(self) -> List[str]:
        return list(self._r.warnings)

    @property
    def sim_time_s(self) -> float:
        """Wall time of the step loop alone (s)."""
        return self._r.sim_time_s

    def write(self, out_dir: Union[str, os.PathLike], force: bool = False, figures: bool = True,
              replay: bool = True, formats=("png",)) -> str:
        """Writes the CLI's run folder (byte for byte for the same seed; wall times aside).

        Follows the CLI's folder rules: an earlier run's folder only with force=True, a folder
        swarmform did not write never.
        """
        out = os.fspath(out_dir)
        if isinstance(formats, str):  # "png,svg" as the CLI's --format
            formats = formats.split(",")
        self._r.write(out, force, figures, replay, list(formats))
        return out

    def __repr__(self):
        s = self.summary
        return f"<swarmform.Run {s.get('scenario')} seed {s.get('seed')}: {s.get('plan', {}).get('status')}>"


def run(scenario, seed: Optional[int] = None, planner: Optional[str] = None, controller: Optional[str] = None,
        threads: int = 1) -> Run:
    """Plans, flies and forms as ``swarmform run`` does; the GIL is released while it runs.

    ``seed``, ``planner``, ``controller`` are the CLI's --seed, --planner, --controller.
    Warnings the CLI prints go to Python's warnings module.
    """
    r = Run(_core.run(_scenario(scenario), seed, planner, controller, threads))
    for w in r.warnings:
        _warnings.warn(w, stacklevel=2)
    return r


def plan(scenario_or_map, planner: Optional[str] = None, seed: Optional[int] = None, start=None, goal=None,
         clearance: float = 0.0, time_budget_s: float = 1.0, **params):
    """Plans alone, as ``swarmform plan``.

    - a Scenario (or scenario file / dict): its start -> goal with its planner (or ``planner``),
      ``params`` overriding the planner's parameters; returns a dict (status, path, length, ...);
    - a MovingAI ``.map`` file with ``start`` and ``goal`` cells (column, row from the top): one
      problem, the path in MovingAI coordinates;
    - a MovingAI ``.scen`` file: every problem, as a DataFrame with the CLI's CSV columns.
    """
    if isinstance(scenario_or_map, (str, os.PathLike)):
        path = os.fspath(scenario_or_map)
        if path.endswith(".scen"):
            return _plan_scen(path, planner or "grid_astar", clearance, time_budget_s, 1 if seed is None else seed, params)
        if path.endswith(".map"):
            if start is None or goal is None:
                raise InputError(f"{path}: a map needs start and goal (expected start=(X, Y), goal=(X, Y))",
                                 path, 0, "a map needs start and goal", "start=(X, Y), goal=(X, Y)")
            return _core.plan_map(path, tuple(start), tuple(goal), planner or "grid_astar", clearance,
                                  time_budget_s, 1 if seed is None else seed, params)
    return _core.plan_scenario(_scenario(scenario_or_map), planner, seed, params)


def _scen_map(scen: str, field: str) -> str:
    # Beside the .scen file first (MovingAI paths carry a benchmark folder prefix), then relative to it,
    # then as written: the CLI's rule.
    d = os.path.dirname(scen)
    for p in (os.path.join(d, os.path.basename(field)), os.path.join(d, field), field):
        if os.path.exists(p):
            return p
    raise InputError(f"{scen}: cannot find the map '{field}' the scenario names (expected map=FILE.map)", scen, 0,
                     f"cannot find the map '{field}' the scenario names", "map=FILE.map")


def _plan_scen(scen, planner, clearance, time_budget_s, seed, params):
    import pandas as pd
    problems = _core.movingai_problems(scen)
    if not problems:
        raise InputError(f"{scen}: the scenario holds no problem", scen, 0, "the scenario holds no problem")
    map_path = params.pop("map", None) or _scen_map(scen, problems[0]["map"])
    # The MovingAI optimum is the unsmoothed octile length: compare like with like (as the CLI).
    info = {p["id"]: p for p in planners()}.get(planner)
    if info and "smooth" not in params and any(q["name"] == "smooth" for q in info["params"]):
        params["smooth"] = False
    rows = []
    for i, p in enumerate(problems):
        r = _core.plan_map(map_path, (p["start_x"], p["start_y"]), (p["goal_x"], p["goal_y"]), planner, clearance,
                           time_budget_s, seed, params)
        rows.append({"index": i, "start_x": p["start_x"], "start_y": p["start_y"], "goal_x": p["goal_x"],
                     "goal_y": p["goal_y"], "optimal": p["optimal"], "length": r["length"], "status": r["status"],
                     "time_s": r["time_s"]})
    return pd.DataFrame(rows)


def planners() -> List[Dict[str, Any]]:
    """The planner registry (``swarmform list planners``): id, description, capabilities, params."""
    return _core.planners()


def controllers() -> List[Dict[str, Any]]:
    """The controller registry (``swarmform list controllers``): id, description, placement, params."""
    return _core.controllers()


class BenchResult:
    """A finished sweep: ``runs`` (runs.csv), ``summary`` (summary.csv), the folder ``out``."""

    def __init__(self, out: str, counts: Dict[str, Any]):
        import pandas as pd
        self.out = out
        self.counts = counts
        self.runs = pd.read_csv(os.path.join(out, "runs.csv"))
        self.summary = pd.read_csv(os.path.join(out, "summary.csv"))
        self.tables = {"summary": self.summary}
        axis = os.path.join(out, "axis.csv")
        if os.path.exists(axis):
            self.tables["axis"] = pd.read_csv(axis)
        with open(os.path.join(out, "summary.md"), encoding="utf-8") as f:
            self.summary_md = f.read()

    def __repr__(self):
        return f"<swarmform.BenchResult {len(self.runs)} runs in {self.out}>"


def _absolute_files(config: dict, base_dir: str) -> dict:
    config = json.loads(json.dumps(config))  # a deep copy of plain data
    for s in config.get("scenarios", []) or []:
        if isinstance(s, dict) and isinstance(s.get("file"), str) and not os.path.isabs(s["file"]):
            s["file"] = os.path.abspath(os.path.join(base_dir, s["file"]))
    return config


def bench(config, jobs: int = 0, out: Optional[Union[str, os.PathLike]] = None, force: bool = False,
          plots: bool = False, quiet: bool = True, base_dir: Optional[str] = None,
          seeds: Optional[str] = None) -> BenchResult:
    """Runs a sweep as ``swarmform bench`` does and returns its tables as DataFrames.

    ``config``: a bench YAML file or a dict with its keys (relative scenario files resolve against
    ``base_dir``, default the working folder). ``out``: the folder (the CLI's rules); None: a new
    temporary folder (its path is ``.out``; the caller removes it). ``jobs``: worker threads (0: all
    cores); ``seeds``: the CLI's --seeds ("1-5,9"); ``plots``: also the plots (off by default).
    """
    if out is None:
        out = tempfile.mkdtemp(prefix="swarmform_bench_")
        os.rmdir(out)  # the sweep creates it (an empty folder would do too)
    out = os.fspath(out)
    if not isinstance(config, dict):
        counts = _core.bench(os.fspath(config), out, jobs, force, plots, quiet, None if seeds is None else str(seeds))
        return BenchResult(out, counts)
    # A dict is written to a scratch file of a fixed name (the config's `name` is data, never a
    # path: "../x" must not write outside the scratch folder), removed after the sweep.
    text = _core.to_yaml(_absolute_files(config, base_dir or os.getcwd()))
    d = tempfile.mkdtemp(prefix="swarmform_config_")
    try:
        path = os.path.join(d, "bench.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        counts = _core.bench(path, out, jobs, force, plots, quiet, None if seeds is None else str(seeds))
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return BenchResult(out, counts)
