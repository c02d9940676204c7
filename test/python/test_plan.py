"""plan() and planners(): a scenario's problem as `swarmform plan`, MovingAI as in the CLI."""
import io
import json

import numpy as np
import pandas as pd

import swarmform
from conftest import PAPER


def test_plan_a_scenario_like_the_cli(root, cli):
    r = swarmform.plan(swarmform.Scenario.load(PAPER))
    j = json.loads(cli("plan", PAPER, "--json").stdout)
    assert r["status"] == j["status"] == "exact"
    assert r["length"] == j["length"]
    assert np.array_equal(r["path"], np.array(j["path"]))


def test_plan_with_a_planner_and_params(root, cli):
    r = swarmform.plan(swarmform.Scenario.load(PAPER), planner="grid_astar", resolution=1.0)
    assert r["type"] == "grid_astar" and r["status"] == "exact"
    fine = swarmform.plan(swarmform.Scenario.load(PAPER), planner="grid_astar", resolution=0.25)
    assert r["expansions"] < fine["expansions"]


def test_movingai_scen_like_the_cli(root, cli):
    df = swarmform.plan("data/maps/rooms64.map.scen")
    csv = pd.read_csv(io.StringIO(cli("plan", "--scen", "data/maps/rooms64.map.scen").stdout))
    assert list(df.columns) == list(csv.columns)
    assert len(df) == len(csv) == 16
    assert (df.status == csv.status).all()
    assert np.allclose(df.length, csv.length, atol=1e-6)
    assert np.allclose(df.length[df.optimal > 0], df.optimal[df.optimal > 0], atol=1e-3)


def test_movingai_one_problem(root, cli):
    r = swarmform.plan("data/maps/rooms64.map", start=(2, 2), goal=(60, 60))
    j = json.loads(cli("plan", "--map", "data/maps/rooms64.map", "--start", "2,2", "--goal", "60,60", "--json").stdout)
    assert r["status"] == j["status"] and r["length"] == j["length"]
    assert np.array_equal(r["path"], np.array(j["path"]))


def test_planners_carry_the_registry_descriptions(cli):
    listed = {p["id"]: p for p in json.loads(cli("list", "planners", "--json").stdout)}
    mine = {p["id"]: p for p in swarmform.planners()}
    assert set(listed) <= set(mine)
    astar = mine["grid_astar"]
    assert astar["description"] == listed["grid_astar"]["description"]
    names = [p["name"] for p in astar["params"]]
    assert names == [p["name"] for p in listed["grid_astar"]["params"]]
    res = next(p for p in astar["params"] if p["name"] == "resolution")
    assert res["unit"] == "m" and res["description"] and res["default"]
    assert {c["id"] for c in swarmform.controllers()} >= {"paper", "shape_assembly", "guided"}


def test_movingai_scen_with_seed_zero_plans_with_seed_zero(root):
    seen = []

    class Recorder(swarmform.Planner):
        id = "py_seed_recorder"

        def plan(self, request):
            seen.append(request.seed)
            return None
    swarmform.register_planner(Recorder)
    swarmform.plan("data/maps/rooms64.map.scen", planner="py_seed_recorder", seed=0)
    assert seen and set(seen) == {0}  # `seed or 1` once turned 0 into 1
