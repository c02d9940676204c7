"""Shared fixtures: the checkout, the CLI of the same build, the bundled paper scenario.

CTest runs this suite with PYTHONPATH holding the build's package (build/python) and
SWARMFORM_CLI naming that build's swarmform executable (python/CMakeLists.txt).
"""
import json
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))  # test/python/ -> the checkout
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))  # the example planner and controller


def cli_path():
    return os.path.abspath(os.environ.get("SWARMFORM_CLI", os.path.join(ROOT, "build", "apps", "swarmform")))


@pytest.fixture
def root(monkeypatch):
    """Runs the test from the checkout, so relative scenario paths read as the CLI's do."""
    monkeypatch.chdir(ROOT)
    return ROOT


@pytest.fixture
def cli():
    def run(*args, check=True, cwd=ROOT):
        p = subprocess.run([cli_path(), *args], cwd=cwd, capture_output=True, text=True)
        if check and p.returncode not in (0, 1):
            raise AssertionError(f"swarmform {' '.join(args)} exited {p.returncode}: {p.stderr}")
        return p
    return run


PAPER = "data/scenarios/paper.yaml"

_TIMEKEY = re.compile(r"time|wall", re.I)


def masked_summary(text):
    """summary.json without its wall-clock fields (the only bytes that differ between two runs)."""
    def mask(v):
        if isinstance(v, dict):
            return {k: ("<t>" if _TIMEKEY.search(k) else mask(x)) for k, x in v.items()}
        if isinstance(v, list):
            return [mask(x) for x in v]
        return v
    return mask(json.loads(text))
