"""Simulation step by step: step(k), time, read-only positions / velocities, metrics(), moving an
obstacle and failing an agent between steps."""
import numpy as np
import pytest

import swarmform
from conftest import PAPER


def test_stepping_the_whole_run_is_the_run(root):
    sc = swarmform.Scenario.load(PAPER).set("duration", 3.0)
    r = swarmform.run(sc, seed=4)
    sim = swarmform.Simulation(sc, seed=4)
    assert sim.time == 0.0 and sim.n == 30
    assert np.array_equal(sim.positions, r.trajectories[0])
    sim.step(150)
    assert sim.step_index == 150 and sim.time == pytest.approx(1.5)
    sim.step(150)
    assert np.array_equal(sim.positions, r.trajectories[-1])
    assert np.array_equal(sim.velocities, r.velocities[-1])
    m = sim.metrics()
    assert m["entering"] == pytest.approx(r.metrics.entering.iloc[-1], abs=1e-6)
    assert set(m) == set(r.metrics.columns)


def test_views_are_read_only_and_live(root):
    sim = swarmform.Simulation(swarmform.Scenario.load(PAPER), seed=1)
    p = sim.positions
    with pytest.raises(ValueError):
        p[0, 0] = 1.0
    before = p.copy()
    sim.step(10)
    assert not np.array_equal(p, before)  # the same memory, now the state after 10 steps
    assert np.array_equal(p, sim.positions)


def test_failing_an_agent_stops_it(root):
    sim = swarmform.Simulation(swarmform.Scenario.load(PAPER), seed=1)
    sim.step(100)
    sim.fail_agent(3, "stop")
    sim.step(1)
    assert sim.health[3] == "stop" and sim.health.count("healthy") == 29
    at = sim.positions[3].copy()
    sim.step(50)
    assert np.array_equal(sim.positions[3], at)
    assert np.all(sim.velocities[3] == 0.0)


def test_moving_an_obstacle_between_steps(root):
    sim = swarmform.Simulation(swarmform.Scenario.load(PAPER), seed=1)
    d0 = sim.obstacle_distance(45.0, 45.0)
    x0 = swarmform.Scenario.load(PAPER).to_dict()["obstacles"][0]["position"]
    # Obstacle 0 moved onto (45, 45): its distance from there becomes ~0 (a point obstacle).
    sim.move_obstacle(0, 45.0 - x0[0], 45.0 - x0[1])
    assert sim.obstacle_distance(45.0, 45.0) == pytest.approx(0.0, abs=1e-9)
    assert d0 > 1.0
    sim.step(5)
    sim.move_obstacle(0, 0.0, 0.0)
    assert sim.obstacle_distance(45.0, 45.0) == pytest.approx(d0)


def test_an_obstacle_moved_into_the_swarm_is_avoided(root):
    """The agents see the moved obstacle: one put among them pushes them away from it."""
    sc = swarmform.Scenario.load(PAPER)
    free = swarmform.Simulation(sc, seed=1)
    moved = swarmform.Simulation(sc, seed=1)
    c = moved.positions.mean(axis=0)
    x0 = sc.to_dict()["obstacles"][0]["position"]
    moved.move_obstacle(0, c[0] - x0[0], c[1] - x0[1])
    free.step(20)
    moved.step(20)
    d_free = np.linalg.norm(free.positions - c, axis=1).min()
    d_moved = np.linalg.norm(moved.positions - c, axis=1).min()
    assert d_moved > d_free


@pytest.mark.parametrize("offset", [(float("nan"), 0.0), (0.0, float("inf")), (1e308, 1e308)])
def test_an_obstacle_cannot_be_moved_to_nan_or_far_away(root, offset):
    sim = swarmform.Simulation(swarmform.Scenario.load(PAPER), seed=1)
    d0 = sim.obstacle_distance(45.0, 45.0)
    with pytest.raises(ValueError) as e:
        sim.move_obstacle(0, *offset)
    assert "move_obstacle" in str(e.value)
    assert sim.obstacle_distance(45.0, 45.0) == d0  # left where it was


@pytest.mark.parametrize("call", ["swarmform.Simulation(sc, seed=1).step(10**9)",
                                  "swarmform.run(sc.set('duration', 1e5), seed=1)"])
def test_ctrl_c_interrupts_a_long_step_or_run(root, call):
    """The GIL is released while C++ steps, so Python's Ctrl-C handler only runs if the binding asks."""
    import signal
    import subprocess
    import sys
    import time
    code = ("import sys, swarmform\n"
            f"sc = swarmform.Scenario.load({PAPER!r})\n"
            "print('started', flush=True)\n"
            "try:\n"
            f"    {call}\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n"
            "    sys.exit(0)\n"
            "sys.exit(3)\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "started"
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=20)
    finally:
        p.kill()
    assert p.returncode == 0 and "interrupted" in out


def test_an_agent_fails_once(root):
    sim = swarmform.Simulation(swarmform.Scenario.load(PAPER), seed=1)
    sim.fail_agent(3, "stop")
    with pytest.raises(ValueError, match="already failed"):
        sim.fail_agent(3, "vanish")  # the simulator keeps the first failure: it would be ignored
    sim.step(1)
    with pytest.raises(ValueError, match="already failed"):
        sim.fail_agent(3, "drift")
    assert sim.health[3] == "stop"


def test_a_replanning_scenario_warns_that_the_simulation_does_not_replan(root):
    sc = swarmform.Scenario.load("data/scenarios/unknown_wall.yaml")
    with pytest.warns(UserWarning, match="never replans"):
        sim = swarmform.Simulation(sc, seed=1)
    r = swarmform.run(sc, seed=1)
    assert len(r.plans) > 1
    # The first plan is run()'s (made on the swarm's map, without the unknown wall), so up to the
    # first replan the states are run()'s.
    assert sim.plan_status == r.plan["status"]
    k = int(np.searchsorted(r.times, r.plans[1]["t_s"])) - 1
    assert k > 0
    sim.step(int(round(r.times[k] / sc.to_dict()["dt"])))
    assert np.array_equal(sim.positions, r.trajectories[k])


@pytest.mark.skipif(not any(p["id"].startswith("ompl_") for p in swarmform.planners()),
                    reason="the 3D planners are OMPL's and this build has no OMPL")
def test_a_3d_scenario_is_refused_by_the_simulation_and_planned_by_plan(root):
    sc = swarmform.Scenario.load("data/scenarios/city3d.yaml")
    with pytest.raises(swarmform.InputError, match="3D"):
        swarmform.Simulation(sc)
    p = swarmform.plan(sc)
    assert p["path"].shape[1] == 3
