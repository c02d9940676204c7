"""bench(): runs.csv and the summary tables as DataFrames, the same results as the CLI."""
import os

import pandas as pd

import swarmform

CONFIG = """name: small
seeds: "1-3"
planners:
  straight: {type: straight}
  astar: {type: grid_astar, resolution: 0.5}
scenarios:
  - file: %s/data/scenarios/paper.yaml
    name: paper
    time_limit_s: 20
"""


def _timeless(df):
    return df[[c for c in df.columns if "time" not in c and "wall" not in c and c != "best"]]


def test_bench_matches_the_cli(root, cli, tmp_path):
    cfg = tmp_path / "small.yaml"
    cfg.write_text(CONFIG % root)
    cli("bench", str(cfg), "--seeds", "1-2", "--out", str(tmp_path / "cli"), "--quiet", "--no-plots", "--jobs", "2")
    b = swarmform.bench(str(cfg), jobs=2, out=str(tmp_path / "py"), seeds="1-2")
    runs = pd.read_csv(tmp_path / "cli" / "runs.csv")
    assert list(b.runs.columns) == list(runs.columns)
    assert len(b.runs) == 4
    assert _timeless(b.runs).equals(_timeless(runs))
    summary = pd.read_csv(tmp_path / "cli" / "summary.csv")
    assert list(b.summary.columns) == list(summary.columns)
    assert _timeless(b.summary).equals(_timeless(summary))


def test_bench_from_a_dict_into_a_temporary_folder(root):
    config = {"name": "d", "seeds": "1", "planners": {"astar": {"type": "grid_astar"}},
              "scenarios": [{"file": "data/scenarios/paper.yaml", "name": "paper", "time_limit_s": 5}]}
    b = swarmform.bench(config, jobs=1)
    assert len(b.runs) == 1 and b.runs.planner[0] == "astar"
    assert b.out and (b.runs.seed == 1).all()


def test_a_dict_configs_name_is_never_a_path(root, tmp_path, monkeypatch):
    """The name "../../x" once named the scratch config file: it wrote x.yaml two folders up."""
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    monkeypatch.setattr("tempfile.tempdir", str(scratch))
    victim = tmp_path / "thesis.yaml"
    victim.write_text("my own file")
    config = {"name": os.path.join("..", "..", "thesis"), "seeds": "1", "planners": {"astar": {"type": "grid_astar"}},
              "scenarios": [{"file": "data/scenarios/paper.yaml", "name": "paper", "time_limit_s": 1}]}
    b = swarmform.bench(config, jobs=1, out=str(tmp_path / "b"))
    assert len(b.runs) == 1
    assert victim.read_text() == "my own file"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b", "scratch", "thesis.yaml"]
    assert list(scratch.iterdir()) == []  # the scratch config is removed after the sweep
