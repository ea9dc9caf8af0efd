"""Simulation, logs, the check and replays from Python."""

import json
import pickle

import numpy as np
import pytest

import relayfleet as rf
from conftest import without_wall_clock


@pytest.fixture
def planned(tiny):
    return tiny, rf.plan(tiny, "vcst-rcp")


def test_a_simulation_gives_events_as_records_poses_as_arrays_and_the_summary(planned):
    scenario, plan = planned
    log = rf.simulate(scenario, plan)
    s = log.summary
    assert s.delivered == s.packages == scenario.packages
    assert s.violations == 0 and s.violation_kinds == {}
    assert s.fleet_distance == pytest.approx(plan.fleet_distance, rel=0.01)
    assert s.robot_distance.shape == (3,)
    assert repr(s).startswith("<Summary vcst-rcp: ")
    kinds = {e["kind"] for e in log.events}
    assert {"pickup", "deliver", "finish"} <= kinds
    delivered = sorted(k for e in log.events if e["kind"] == "deliver" for k in e["packages"])
    assert delivered == list(range(scenario.packages))
    n = log.times.shape[0]
    assert n > 2 and np.all(np.diff(log.times) >= 0)
    assert log.positions.shape == (n, 3, 2) and log.loads.shape == (n, 3)
    np.testing.assert_allclose(log.positions[0], scenario.robots)
    assert log.loads.max() <= scenario.capacity
    assert log.config["dt"] == 0.05 and log.config["collisions"] is False
    poses = log.poses
    np.testing.assert_array_equal(poses["t"], log.times)
    np.testing.assert_array_equal(poses["pos"], log.positions)
    np.testing.assert_array_equal(poses["load"], log.loads)
    # The arrays hold what the log's pose lines hold.
    lines = [json.loads(line) for line in log.to_jsonl().splitlines()]
    pose_lines = [line for line in lines if line.get("type") == "poses"]
    assert len(pose_lines) == n
    np.testing.assert_array_equal(log.positions[5], np.array(pose_lines[5]["pos"]))
    assert log.loads[5].tolist() == pose_lines[5]["load"]


def test_the_check_passes_on_a_log_and_on_its_summary(planned):
    scenario, plan = planned
    log = rf.simulate(scenario, plan)
    for run in (log, log.summary):
        report = rf.check(plan, run)
        assert report.passed and repr(report) == "<CheckReport: passed>"
        assert report.rows[0]["quantity"] == "fleet distance [m]"
        assert "check passed" in report.text
        assert json.loads(report.to_json()) == {"passed": True, "rows": report.rows}
    # A tolerance of zero fails the rows that differ at all: the report says so, no exception.
    strict = rf.check(plan, log, tol_distance=0.0, tol_makespan=0.0)
    assert strict.passed == all(r["ok"] for r in strict.rows)


def test_simulator_settings_are_keywords(planned):
    scenario, plan = planned
    stepped = rf.simulate(scenario, plan, fixed_steps=True, dt=0.1, trajectory_rate=1.0)
    assert stepped.summary.steps > 0
    assert stepped.config["dt"] == 0.1 and stepped.config["fixed_steps"] is True
    assert rf.check(plan, stepped).passed


def test_a_log_streamed_to_a_file_is_the_log_in_memory(planned, tmp_path):
    scenario, plan = planned
    in_memory = rf.simulate(scenario, plan)
    path = tmp_path / "log.jsonl"
    streamed = rf.simulate(scenario, plan, log_file=str(path))
    assert path.read_text() == in_memory.to_jsonl()
    assert streamed.times.shape == (0,), "the poses went to the file"
    assert streamed.summary.to_json() == in_memory.summary.to_json()
    loaded = rf.load_log(str(path))
    assert loaded.to_jsonl() == in_memory.to_jsonl()
    np.testing.assert_array_equal(loaded.positions, in_memory.positions)
    dropped = rf.simulate(scenario, plan, keep_poses=False)
    assert dropped.times.shape == (0,) and len(dropped.events) == len(in_memory.events)
    copy = tmp_path / "copy.jsonl"
    in_memory.write(str(copy))
    assert copy.read_text() == path.read_text()
    summary_path = tmp_path / "summary.json"
    in_memory.summary.write(str(summary_path))
    assert rf.load_summary(str(summary_path)).to_json() == summary_path.read_text()


def test_a_replay_and_a_still_are_written(planned, tmp_path):
    scenario, plan = planned
    log = rf.simulate(scenario, plan)
    frames = []
    mp4, png = tmp_path / "replay.mp4", tmp_path / "still.png"
    rf.render(scenario, plan, log, str(mp4), still=str(png), width=320, height=240, fps=10,
              playback_speed=20, progress=frames.append)
    assert mp4.read_bytes()[4:8] == b"ftyp"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert frames and frames[-1].frame == frames[-1].total
    assert [f.frame for f in frames] == list(range(1, frames[-1].total + 1))
    only = tmp_path / "only.png"
    rf.render_still(scenario, plan, log, str(only), width=200, height=100)
    assert only.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_log_without_poses_cannot_be_drawn_but_its_file_can(planned, tmp_path):
    scenario, plan = planned
    path = tmp_path / "log.jsonl"
    streamed = rf.simulate(scenario, plan, log_file=str(path))
    with pytest.raises(rf.InputError, match="no pose samples") as e:
        rf.render_still(scenario, plan, streamed, str(tmp_path / "x.png"))
    assert e.value.key == "poses" and e.value.file == str(path)
    rf.render_still(scenario, plan, rf.load_log(str(path)), str(tmp_path / "y.png"),
                    width=64, height=64)
    assert not (tmp_path / "x.png").exists()


def test_logs_summaries_plans_and_scenarios_pickle(planned):
    scenario, plan = planned
    log = rf.simulate(scenario, plan)
    for value, text in ((scenario, scenario.to_json), (plan, plan.to_json),
                        (log, log.to_jsonl), (log.summary, log.summary.to_json)):
        copy = pickle.loads(pickle.dumps(value))
        assert type(copy) is type(value)
        assert getattr(copy, text.__name__)() == text()
    # A plan of an unpickled scenario is the plan of the scenario itself, source and all.
    again = rf.plan(pickle.loads(pickle.dumps(scenario)), "vcst-rcp")
    assert without_wall_clock(again.to_json()) == without_wall_clock(plan.to_json())
