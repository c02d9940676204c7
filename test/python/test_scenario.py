"""Scenario: load, from_dict / to_dict with the YAML's keys, set = the CLI's --set, one validation."""
import pytest

import swarmform
from conftest import PAPER


def test_load_to_dict_has_the_yaml_keys(root):
    d = swarmform.Scenario.load(PAPER).to_dict()
    assert d["name"] == "paper"
    assert d["start"] == [10, 10] and d["goal"] == [40, 40]
    assert d["swarm"]["n"] == 30
    assert len(d["obstacles"]) == 10


def test_from_dict_round_trip_gives_the_same_run(root):
    sc = swarmform.Scenario.load(PAPER)
    again = swarmform.Scenario.from_dict(sc.to_dict(), base_dir="data/scenarios")
    a, b = swarmform.run(sc, seed=2), swarmform.run(again, seed=2)
    assert (a.trajectories == b.trajectories).all()
    assert a.summary["final"] == b.summary["final"]


def test_set_is_the_clis_set(root, cli, tmp_path):
    sc = swarmform.Scenario.load(PAPER)
    sc.set("swarm.n", 12).set("duration", 2.0)
    assert sc.overrides == ["swarm.n=12", "duration=2.0"]
    assert sc.to_dict()["swarm"]["n"] == 12
    r = swarmform.run(sc, seed=1)
    assert r.trajectories.shape[1] == 12
    out = tmp_path / "cli"
    cli("run", PAPER, "--seed", "1", "--set", "swarm.n=12", "--set", "duration=2.0", "--out", str(out),
        "--no-figures", "--no-replay", "--quiet")
    r.write(str(tmp_path / "py"), figures=False, replay=False)
    assert (out / "trajectories.csv").read_bytes() == (tmp_path / "py" / "trajectories.csv").read_bytes()


def test_set_refuses_what_the_cli_refuses(root, cli):
    sc = swarmform.Scenario.load(PAPER)
    with pytest.raises(swarmform.InputError) as e:
        sc.set("swarm.n", -3)
    cli_err = cli("run", PAPER, "--set", "swarm.n=-3", check=False)
    assert cli_err.returncode == 2
    assert cli_err.stderr.strip() == "error: " + e.value.message
    assert sc.overrides == []  # a refused set leaves the scenario as it was


def test_from_dict_validates_like_the_loader(root):
    d = swarmform.Scenario.load(PAPER).to_dict()
    d["swarm"]["bogus"] = 1
    with pytest.raises(swarmform.InputError) as e:
        swarmform.Scenario.from_dict(d, base_dir="data/scenarios")
    assert "bogus" in e.value.message
    assert isinstance(e.value, ValueError)
    assert e.value.file == "<dict>" and e.value.line > 0


def test_a_dict_that_holds_itself_is_an_input_error_not_a_crash(root):
    d = swarmform.Scenario.load(PAPER).to_dict()
    d["swarm"]["loop"] = d  # a cycle: writing it as YAML would never end
    with pytest.raises(swarmform.InputError) as e:
        swarmform.Scenario.from_dict(d, base_dir="data/scenarios")
    assert e.value.file == "<dict>" and "nests deeper" in e.value.message
    deep = [1.0]
    for _ in range(10000):
        deep = [deep]
    with pytest.raises(swarmform.InputError) as e:
        swarmform.Scenario.load(PAPER).set("start", deep)
    assert e.value.file == "--set start"


def test_a_quoted_string_stays_a_string_through_to_dict(root):
    d = swarmform.Scenario.load(PAPER).to_dict()
    d["name"] = "007"
    sc = swarmform.Scenario.from_dict(d, base_dir="data/scenarios")
    assert sc.to_dict()["name"] == "007"
    assert swarmform.Scenario.from_dict(sc.to_dict(), base_dir="data/scenarios").to_dict()["name"] == "007"


def test_load_takes_a_pathlib_path(root):
    import pathlib
    sc = swarmform.Scenario.load(pathlib.Path(PAPER))
    assert sc.file == PAPER
    again = swarmform.Scenario.from_dict(sc.to_dict(), base_dir=pathlib.Path("data/scenarios"))
    assert again.base_dir == "data/scenarios"
