"""run(): summary, metrics, trajectories without copies, path, plans, write() = the CLI's folder."""
import os
import threading
import time
import tracemalloc

import numpy as np
import pandas as pd

import swarmform
from conftest import PAPER, masked_summary


def test_write_is_byte_identical_to_the_cli(root, cli, tmp_path):
    cli("run", PAPER, "--seed", "3", "--out", str(tmp_path / "cli"), "--quiet")
    r = swarmform.run(swarmform.Scenario.load(PAPER), seed=3)
    r.write(str(tmp_path / "py"))
    names = sorted(os.listdir(tmp_path / "cli"))
    assert names == sorted(os.listdir(tmp_path / "py"))
    assert {"summary.json", "metrics.csv", "trajectories.csv", "path.csv", "fig_path.png", "replay.html",
            "swarmform-files.txt"} <= set(names)
    for name in names:
        a, b = (tmp_path / "cli" / name).read_bytes(), (tmp_path / "py" / name).read_bytes()
        if name == "summary.json":  # wall-clock fields aside, the same document
            assert masked_summary(a) == masked_summary(b)
        else:
            assert a == b, name


def test_dynamic_run_writes_plans_like_the_cli(root, cli, tmp_path):
    sc = "data/scenarios/door.yaml"
    cli("run", sc, "--seed", "1", "--out", str(tmp_path / "cli"), "--quiet", "--no-figures", "--no-replay")
    r = swarmform.run(swarmform.Scenario.load(sc), seed=1)
    r.write(str(tmp_path / "py"), figures=False, replay=False)
    assert (tmp_path / "cli" / "plans.csv").read_bytes() == (tmp_path / "py" / "plans.csv").read_bytes()
    assert len(r.plans) >= 2 and r.plans[0]["trigger"] == "initial"


def test_summary_and_metrics_are_the_files(root, tmp_path):
    r = swarmform.run(swarmform.Scenario.load(PAPER), seed=1)
    r.write(str(tmp_path / "o"), figures=False, replay=False)
    assert masked_summary((tmp_path / "o" / "summary.json").read_text()) == masked_summary(r._r.summary_json)
    csv = pd.read_csv(tmp_path / "o" / "metrics.csv")
    assert list(r.metrics.columns) == list(csv.columns)
    assert np.allclose(r.metrics.values, csv.values, atol=1e-6)
    assert set(r.summary["final"]) >= {"coverage", "entering", "uniformity"}
    assert r.path.shape[1] == 2 and np.allclose(r.path[0], [10, 10]) and np.allclose(r.path[-1], [40, 40])
    traj = pd.read_csv(tmp_path / "o" / "trajectories.csv")
    t = r.trajectories
    assert t.shape == (len(r.times), 30, 2)
    assert np.allclose(t[-1, :, 0], traj[traj.t == traj.t.max()].x.values, atol=1e-6)


def test_trajectories_are_a_view_not_a_copy(root):
    r = swarmform.run(swarmform.Scenario.load(PAPER).set("duration", 1.0), seed=1)
    a, b = r.trajectories, r.trajectories
    assert not a.flags.owndata and not a.flags.writeable
    # Two reads are views of one buffer: the run's own memory.
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert np.shares_memory(a, b)


def test_trajectories_of_100000_agents_cost_no_per_element_objects(root):
    sc = swarmform.Scenario.load("data/scenarios/scale_100000.yaml")
    sc.set("duration", 0.02).set("record_every", 1)
    r = swarmform.run(sc, seed=1)
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    t = r.trajectories
    total = float(t[:, :, 0].sum())  # reads every x
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert t.shape == (3, 100000, 2)
    assert np.isfinite(total)
    # 600,000 numbers; a Python float each would be ~14 MB, a copy of the array 4.8 MB.
    assert grown < 64 * 1024, grown


def test_gil_is_released_while_a_run_runs(root):
    """Robust on a loaded machine: while a run computes in another thread, this thread keeps
    executing Python bytecode; with the GIL held it could not advance at all during the run."""
    sc = swarmform.Scenario.load("data/scenarios/scale_3000.yaml").set("duration", 0.3)
    done = threading.Event()
    ticks_during = []

    def work():
        swarmform.run(sc, seed=1)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    ticks = 0
    time.sleep(0.05)  # let the run start
    while not done.is_set():
        ticks += 1
    ticks_during.append(ticks)
    t.join()
    assert ticks_during[0] > 1000


def test_two_runs_in_two_threads_beat_one_after_the_other(root):
    """Two runs in two threads take less wall time than one after the other.

    Made robust for a shared 2-core machine in two ways: up to five attempts (each pair timed back
    to back), and where another process holds a core so no wall time can be won, the process's CPU
    time over the threaded pair is compared with its wall time instead: above 1.2x, both runs
    computed at the same time, which a held GIL would forbid."""
    sc = swarmform.Scenario.load("data/scenarios/scale_3000.yaml").set("duration", 0.4)
    swarmform.run(sc, seed=1)  # warm: files in the page cache
    seen = []
    for _ in range(5):
        t0 = time.perf_counter()
        swarmform.run(sc, seed=1)
        swarmform.run(sc, seed=2)
        seq = time.perf_counter() - t0
        threads = [threading.Thread(target=swarmform.run, args=(sc,), kwargs={"seed": s}) for s in (1, 2)]
        c0, t0 = time.process_time(), time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        par, cpu = time.perf_counter() - t0, time.process_time() - c0
        seen.append((round(par / seq, 3), round(cpu / par, 3)))
        if par < seq or cpu > 1.2 * par:
            return
    raise AssertionError(f"threaded / sequential wall, CPU / wall while threaded: {seen}")
