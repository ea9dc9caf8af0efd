"""Shared fixtures of the Python module's tests (docs/python.md). ctest runs each test file with
the build tree's package first on PYTHONPATH and these variables set:
RELAYFLEET_CLI (build/relayfleet), RELAYFLEET_SOURCE_DIR and RELAYFLEET_BUILD_DIR."""

import json
import os
import subprocess
from pathlib import Path

import pytest

import relayfleet as rf

SOURCE = Path(os.environ["RELAYFLEET_SOURCE_DIR"])
BUILD = Path(os.environ["RELAYFLEET_BUILD_DIR"])
CLI = os.environ["RELAYFLEET_CLI"]

# A world small enough to plan, simulate and render in a moment, written inline.
TINY_WORLD = {
    "name": "tiny",
    "workspace": {"rectangle": {"width": 60, "height": 40}},
    "depot": {"position": [5, 5]},
    "robots": {"placement": "explicit", "positions": [[20, 20], [40, 20], [50, 35]]},
    "goals": {"placement": "uniform", "count": 9},
    "capacity": 2,
    "speed": 1.5,
    "service_time": 1.0,
}


def cli(*args, cwd=None):
    """Runs the command line; returns the finished process (text output)."""
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def without_wall_clock(plan_json):
    """A plan JSON as Python values without planner_seconds, the one wall-clock figure."""
    data = json.loads(plan_json)
    data.pop("planner_seconds")
    return data


@pytest.fixture
def tiny_world():
    return rf.world_from_dict(TINY_WORLD, name="tiny world")


@pytest.fixture
def tiny(tiny_world):
    return tiny_world.sample(7)


@pytest.fixture
def sparse_world_file():
    return str(SOURCE / "worlds" / "small-sparse.yaml")
