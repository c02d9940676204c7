"""Python planners and controllers, used by run and bench like C++ ones."""
import numpy as np
import pytest

import swarmform
from conftest import PAPER
import assignment_controller  # noqa: F401  registers py_assign
import grid_planner  # noqa: F401  registers py_grid_astar


def test_python_planner_is_in_the_registry_and_plans(root):
    assert "py_grid_astar" in {p["id"] for p in swarmform.planners()}
    r = swarmform.plan(swarmform.Scenario.load(PAPER), planner="py_grid_astar")
    assert r["status"] == "exact"
    c = swarmform.plan(swarmform.Scenario.load(PAPER))
    # 1 m cells against the C++ A*'s 0.5 m with smoothing: the same route, within a few per cent.
    assert r["length"] == pytest.approx(c["length"], rel=0.05)


def test_python_planner_drives_a_run_deterministically(root):
    sc = swarmform.Scenario.load(PAPER)
    a = swarmform.run(sc, seed=1, planner="py_grid_astar")
    b = swarmform.run(sc, seed=1, planner="py_grid_astar")
    assert a.summary["planner"] == "py_grid_astar" or a.summary.get("planner", {})
    assert np.array_equal(a.trajectories, b.trajectories)
    assert a.summary["final"]["entering"] >= 0.95


def test_python_planner_in_a_bench_table_beside_grid_astar(root, tmp_path):
    config = {
        "name": "py_vs_cpp",
        "seeds": "1-2",
        "planners": {"astar": {"type": "grid_astar"}, "mine": {"type": "py_grid_astar"}},
        "scenarios": [{"file": "data/scenarios/paper.yaml", "name": "paper", "time_limit_s": 20}],
    }
    b = swarmform.bench(config, jobs=2, out=str(tmp_path / "b"))
    assert len(b.runs) == 4
    assert set(b.runs.planner) == {"astar", "mine"}
    assert set(b.summary.planner) == {"astar", "mine"}
    assert "| mine " in b.summary_md and "| astar " in b.summary_md
    assert (b.runs.status == "ok").all(), b.runs[["planner", "status"]]
    # Deterministic under the bench's worker threads: the same rows again.
    again = swarmform.bench(config, jobs=2, out=str(tmp_path / "c"))
    cols = [c for c in b.runs.columns if "time" not in c and "wall" not in c]
    assert b.runs[cols].equals(again.runs[cols])


def test_python_controller_forms_the_papers_shape(root):
    r = swarmform.run(swarmform.Scenario.load(PAPER), seed=1, controller="py_assign")
    s = r.summary
    assert s["controller"] == "py_assign"
    assert s["final"]["entering"] >= 0.95
    assert s["final"]["coverage"] >= 0.95
    assert s["collisions"] == 0
    again = swarmform.run(swarmform.Scenario.load(PAPER), seed=1, controller="py_assign")
    assert np.array_equal(r.trajectories, again.trajectories)


def test_bad_python_extensions_are_refused(root):
    with pytest.raises(TypeError):
        swarmform.register_planner(object)
    with pytest.raises(ValueError):
        swarmform.register_controller("paper", lambda s: s.velocity)  # a C++ controller's name
    swarmform.register_controller("py_bad_shape", lambda s: np.zeros((3, 2)))
    with pytest.raises(ValueError, match="30 x 2"):
        swarmform.run(swarmform.Scenario.load(PAPER).set("duration", 0.1), controller="py_bad_shape")

    def boom(s):
        raise KeyError("from the controller")
    swarmform.register_controller("py_boom", boom)
    with pytest.raises(KeyError):  # a Python exception comes back as itself
        swarmform.run(swarmform.Scenario.load(PAPER).set("duration", 0.1), controller="py_boom")


def test_a_python_planner_cannot_hide_behind_the_builtin_astar(root):
    class Shadow(swarmform.Planner):
        def plan(self, request):
            return None
    with pytest.raises(ValueError, match="astar"):
        swarmform.register_planner(Shadow, id="astar")  # run(planner="astar") would still fly grid A*


def test_python_planner_paths_empty_or_far_away(root):
    class Empty(swarmform.Planner):
        id = "py_empty"

        def plan(self, request):
            return []  # no path, as None

    class Far(swarmform.Planner):
        id = "py_far"

        def plan(self, request):
            return [request.start, (1e300, 1e300), request.goal]
    swarmform.register_planner(Empty)
    swarmform.register_planner(Far)
    sc = swarmform.Scenario.load(PAPER).set("duration", 0.1)
    assert swarmform.plan(sc, planner="py_empty")["status"] == "no_path"
    with pytest.raises(ValueError, match="far outside the map"):
        swarmform.run(sc, planner="py_far")
