"""Worlds, sampling and scenarios from Python: the same bytes as the command line, arrays in m."""

import json
from pathlib import Path

import numpy as np
import pytest

import relayfleet as rf
from conftest import SOURCE, TINY_WORLD, cli


def test_a_sampled_world_is_the_command_lines_scenario_byte_for_byte(sparse_world_file):
    world = rf.load_world(sparse_world_file)
    assert world.name == "small-sparse"
    assert world.source == sparse_world_file
    for seed in (0, 1, 12345678901234567890):
        out = cli("sample", sparse_world_file, "--seed", seed)
        assert out.returncode == 0, out.stderr
        assert world.sample(seed).to_json() == out.stdout
        assert rf.sample(world, seed).to_json() == out.stdout


def test_a_world_from_a_dict_is_the_same_world_as_its_file(tmp_path, tiny_world):
    # JSON is YAML: the same mapping written as a file reads as the same world.
    path = tmp_path / "tiny.yaml"
    path.write_text(json.dumps(TINY_WORLD))
    from_file = rf.load_world(str(path))
    assert from_file.sample(3).to_json() == tiny_world.sample(3).to_json()
    assert cli("sample", path, "--seed", 3).stdout == tiny_world.sample(3).to_json()
    assert tiny_world.source == "tiny world"
    assert repr(tiny_world) == "<World 'tiny' from tiny world>"


def test_scenario_arrays_hold_the_scenarios_values(tiny):
    d = tiny.to_dict()
    assert tiny.packages == 9 and tiny.fleet_size == 3
    assert tiny.goals.shape == (9, 2) and tiny.goals.dtype == np.float64
    np.testing.assert_array_equal(tiny.goals, np.array(d["goals"]))
    np.testing.assert_array_equal(tiny.robots, np.array(d["robots"]))
    np.testing.assert_array_equal(tiny.workspace, np.array(d["workspace"]))
    assert tiny.depot == (5.0, 5.0)
    # Without origins every package waits at the depot; the fleet is of one kind.
    np.testing.assert_array_equal(tiny.origins, np.tile([5.0, 5.0], (9, 1)))
    assert tiny.sizes.tolist() == [1] * 9
    assert tiny.capacities.tolist() == [2, 2, 2]
    assert tiny.speeds.tolist() == [1.5, 1.5, 1.5]
    assert tiny.ends == [None, None, None]
    assert tiny.transfer_points.shape == (0, 2)
    assert tiny.obstacles == [] and tiny.robot_radius == 0.0
    assert tiny.capacity == 2 and tiny.speed == 1.5 and tiny.service_time == 1.0
    assert tiny.seed == 7 and tiny.world == "tiny" and tiny.features == []
    assert not tiny.has_limits
    assert repr(tiny) == "<Scenario 'tiny' seed 7: 9 packages, 3 robots, capacity 2>"


def test_a_scenario_round_trips_through_json_dict_and_file(tiny, tmp_path):
    text = tiny.to_json()
    assert rf.Scenario.from_json(text).to_json() == text
    assert rf.Scenario.from_dict(tiny.to_dict()).to_json() == text
    path = tmp_path / "deep" / "scenario.json"
    tiny.write(str(path))
    assert path.read_text() == text
    loaded = rf.load_scenario(str(path))
    assert loaded.to_json() == text and loaded.source == str(path)
    assert loaded.hash == tiny.hash


def test_the_general_form_and_walls_are_visible():
    office = rf.load_world(str(SOURCE / "worlds" / "office-floor.yaml")).sample(1)
    assert len(office.obstacles) > 0
    assert all(o.ndim == 2 and o.shape[1] == 2 for o in office.obstacles)
    assert office.robot_radius > 0
    assert office.transfer_points.shape[0] == 2
    general = rf.load_world(str(SOURCE / "worlds" / "campus-couriers.yaml")).sample(1)
    assert general.features, "campus-couriers uses the general form"
    if "origins" in general.features:
        assert not np.all(general.origins == general.origins[0])


def test_a_scenario_hash_is_the_one_plans_record(tiny):
    plan = rf.plan(tiny, "hungarian")
    assert plan.scenario_hash == tiny.hash
    assert plan.to_dict()["scenario_hash"] == tiny.hash


def test_help_explains_the_functions():
    assert "seed" in rf.sample.__doc__
    assert "InputError" in rf.load_world.__doc__
    assert "m" in rf.Scenario.goals.__doc__
    with pytest.raises(AttributeError):
        rf.load_world(str(SOURCE / "worlds" / "small-sparse.yaml")).sample(1).goals = None


def test_paths_may_be_strings_or_path_objects(sparse_world_file, tmp_path):
    from_path = rf.load_world(Path(sparse_world_file))
    assert from_path.source == sparse_world_file
    expected = rf.load_world(sparse_world_file).sample(2).to_json()
    assert from_path.sample(2).to_json() == expected
    assert rf.sample(sparse_world_file, 2).to_json() == expected
    assert rf.sample(Path(sparse_world_file), 2).to_json() == expected
    scenario = from_path.sample(2)
    scenario.write(tmp_path / "s.json")
    assert rf.load_scenario(tmp_path / "s.json").to_json() == expected
    plan = rf.plan(scenario, "hungarian")
    plan.write(tmp_path / "p.json")
    log = rf.simulate(scenario, rf.load_plan(tmp_path / "p.json"), log_file=tmp_path / "l.jsonl")
    assert log.source == str(tmp_path / "l.jsonl")
    assert rf.load_log(tmp_path / "l.jsonl").summary.to_json() == log.summary.to_json()
    with pytest.raises(TypeError):
        rf.load_world(42)
