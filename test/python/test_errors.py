"""Errors: input errors are swarmform.InputError (a ValueError) with file, line and message; no
C++ exception escapes as a bare RuntimeError."""
import os

import pytest

import swarmform


def test_input_error_names_the_file_and_the_line(root, tmp_path, cli):
    lines = open("data/scenarios/paper.yaml").read().splitlines()
    at = next(i for i, l in enumerate(lines) if l.strip().startswith("v_max:"))
    lines[at] = lines[at].split("v_max:")[0] + "v_max: -1"
    f = tmp_path / "bad.yaml"
    f.write_text("\n".join(lines) + "\n")
    with pytest.raises(swarmform.InputError) as e:
        swarmform.Scenario.load(str(f))
    err = e.value
    assert isinstance(err, ValueError)
    assert err.file == str(f)
    assert err.line == at + 1
    assert err.message.startswith(f"{f}:{at + 1}: ")
    assert cli("run", str(f), check=False).stderr.strip() == "error: " + err.message
    assert "v_max" in err.message


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(swarmform.InputError) as e:
        swarmform.Scenario.load(str(tmp_path / "none.yaml"))
    assert e.value.file == str(tmp_path / "none.yaml")


def test_unknown_planner_lists_the_valid_ones(root):
    with pytest.raises(swarmform.InputError) as e:
        swarmform.run(swarmform.Scenario.load("data/scenarios/paper.yaml"), planner="frobnicate")
    assert "grid_astar" in e.value.message


def test_bad_planner_parameter(root):
    with pytest.raises(swarmform.InputError) as e:
        swarmform.plan(swarmform.Scenario.load("data/scenarios/paper.yaml"), planner="grid_astar", resolution=-1)
    assert "resolution" in e.value.message


def test_output_folder_rules_are_input_errors(root, tmp_path):
    r = swarmform.run(swarmform.Scenario.load("data/scenarios/paper.yaml").set("duration", 0.1), seed=1)
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("my own file")
    with pytest.raises(swarmform.InputError):
        r.write(str(mine))
    assert (mine / "notes.txt").read_text() == "my own file"  # nothing a user owns is touched
    r.write(str(tmp_path / "run"), figures=False)
    with pytest.raises(swarmform.InputError):
        r.write(str(tmp_path / "run"), figures=False)  # an earlier run: only with force
    r.write(str(tmp_path / "run"), figures=False, force=True)


def test_no_bare_runtime_error(root, tmp_path):
    """Every failure below is a swarmform exception type, never RuntimeError itself."""
    sc = swarmform.Scenario.load("data/scenarios/paper.yaml")
    attempts = [
        lambda: swarmform.bench(str(tmp_path / "missing.yaml"), out=str(tmp_path / "b")),
        lambda: swarmform.plan("data/maps/none.map", start=(0, 0), goal=(1, 1)),
        lambda: swarmform.plan("data/maps/rooms64.map", start=(0, 0), goal=(9999, 1)),
        lambda: swarmform.Simulation(sc).fail_agent(0, "explode"),
        lambda: swarmform.Scenario.from_yaml("a: [1, 2"),
        lambda: swarmform.run(sc.copy().set("shape.file", "/nonexistent.png")),
    ]
    for f in attempts:
        with pytest.raises(Exception) as e:
            f()
        assert type(e.value) is not RuntimeError, e.value
        assert isinstance(e.value, (swarmform.SwarmformError, ValueError, IndexError)), type(e.value)


def test_translation_of_each_project_exception_type(root):
    # std::out_of_range from the libraries -> swarmform.OutOfRangeError (an IndexError)
    sim = swarmform.Simulation(swarmform.Scenario.load("data/scenarios/paper.yaml"))
    with pytest.raises(IndexError):
        sim.move_obstacle(99, 1.0, 1.0)
    with pytest.raises(IndexError):
        sim.fail_agent(1000)
    assert issubclass(swarmform.InputError, ValueError)
    assert issubclass(swarmform.OutOfRangeError, IndexError)
    assert issubclass(swarmform.InternalError, swarmform.SwarmformError)


@pytest.mark.parametrize("seed", [2**64, 1.5, "3", float("nan"), True])
def test_a_bad_seed_is_a_type_or_input_error(root, seed):
    sc = swarmform.Scenario.load("data/scenarios/paper.yaml").set("duration", 0.1)
    for f in (lambda: swarmform.run(sc, seed=seed), lambda: swarmform.Simulation(sc, seed=seed),
              lambda: swarmform.plan(sc, seed=seed)):
        with pytest.raises((TypeError, swarmform.InputError)) as e:
            f()
        assert "seed" in str(e.value)


def test_a_bad_figure_format_writes_nothing(root, tmp_path):
    r = swarmform.run(swarmform.Scenario.load("data/scenarios/paper.yaml").set("duration", 0.1), seed=1)
    with pytest.raises(swarmform.InputError) as e:
        r.write(str(tmp_path / "out"), formats=["exe"])
    assert "exe" in e.value.message
    assert not (tmp_path / "out").exists()
    r.write(str(tmp_path / "svg"), formats="png,svg", replay=False)  # a string is the CLI's --format list
    assert sorted(p.suffix for p in (tmp_path / "svg").glob("fig_trajectories.*")) == [".png", ".svg"]
