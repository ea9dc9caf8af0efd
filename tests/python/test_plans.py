"""Planning from Python: every method, parameters as keywords, outcomes as values."""

import json

import pytest

import relayfleet as rf
from conftest import SOURCE, TINY_WORLD, cli

# Short searches: every method that searches gets a budget it meets in well under a second.
QUICK = {"cvrp": {"iterations": 200}, "pdp": {"iterations": 200},
         "relay": {"time_limit": 0.5}}


def test_every_method_plans_a_small_scenario_and_the_plan_is_valid(tiny):
    names = rf.methods()
    assert {"hungarian", "hungarian-batched", "cvrp", "vcst-geo", "vcst-rcp", "gmm-lloyd",
            "relay", "pdp"} <= set(names)
    bound = rf.bound(tiny).lower_bound
    for name in names:
        plan = rf.plan(tiny, name, seed=2, **QUICK.get(name, {}))
        assert plan.method == name
        assert plan.status == "ok" and plan.ok, (name, plan.reason)
        assert plan.reason == "" and plan.unserved == []
        assert rf.validate(tiny, plan).valid, (name, rf.validate(tiny, plan).text)
        assert plan.fleet_distance >= bound - 1e-9
        assert plan.robot_distance.shape == (3,)
        assert plan.robot_distance.sum() == pytest.approx(plan.fleet_distance)
        assert plan.makespan == pytest.approx(plan.robot_finish.max())
        assert repr(plan).startswith(f"<Plan {name} ok: ")


def test_the_parameters_are_the_methods_own_resolved(tiny):
    plan = rf.plan(tiny, "cvrp", seed=5, iterations=300, fleet="all")
    assert plan.params["seed"] == 5
    assert plan.params["iterations"] == 300
    assert plan.params["fleet"] == "all"
    # An iterations budget without a time limit turns the limit off: the run is deterministic.
    assert plan.time_limit == 0 and plan.params["time_limit"] == 0
    again = rf.plan(tiny, "cvrp", seed=5, iterations=300, fleet="all")
    assert again.hash == plan.hash
    info = rf.method_info("cvrp")
    assert {p["name"] for p in info["params"]} >= {"seed", "iterations", "time_limit"}
    assert info["page"] == "docs/cvrp.md" and "time_limit" in info["text"]
    # seed and time_limit apply to the methods that take them and leave the others alone.
    hungarian = rf.plan(tiny, "hungarian", seed=99, time_limit=3)
    assert "seed" not in hungarian.params and hungarian.status == "ok"


def test_a_time_limit_is_kept_and_auto_resolved(tiny):
    plan = rf.plan(tiny, "pdp", time_limit=0.3)
    assert plan.time_limit == pytest.approx(0.3)
    auto = rf.plan(tiny, "pdp", time_limit="auto", iterations=50)
    assert auto.time_limit == pytest.approx(5.0 + 9 / 400)


def test_an_infeasible_plan_is_a_value_with_its_status_and_reason():
    world = dict(TINY_WORLD, deadline=5.0)
    scenario = rf.world_from_dict(world).sample(1)
    plan = rf.plan(scenario, "hungarian")
    assert plan.status == "infeasible" and not plan.ok
    assert plan.reason_kind == "deadline" and "deadline" in plan.reason
    assert plan.unserved, "a plan that is not ok lists what it leaves out"
    assert rf.validate(scenario, plan).valid


def test_a_method_that_does_not_plan_a_feature_says_so():
    general = rf.load_world(str(SOURCE / "worlds" / "campus-couriers.yaml")).sample(1)
    plan = rf.plan(general, "vcst-rcp")
    assert plan.status == "unsupported"
    assert plan.reason.startswith("vcst-rcp needs")
    assert len(plan.unserved) == general.packages


def test_actions_are_records_of_every_timeline(tiny):
    plan = rf.plan(tiny, "hungarian-batched")
    actions = plan.actions()
    timelines = plan.to_dict()["timelines"]
    assert len(actions) == sum(len(t["actions"]) for t in timelines)
    first = timelines[0]["actions"][0]
    assert actions[0]["robot"] == 0 and actions[0]["index"] == 0
    assert actions[0]["kind"] == first["kind"]
    assert [actions[0]["x"], actions[0]["y"]] == first["to"]
    delivered = sorted(k for a in actions if a["kind"] == "deliver" for k in a["packages"])
    assert delivered == list(range(tiny.packages))


def test_a_plan_round_trips_through_json_and_files(tiny, tmp_path):
    plan = rf.plan(tiny, "vcst-rcp")
    text = plan.to_json()
    assert rf.Plan.from_json(text).to_json() == text
    path = tmp_path / "plan.json"
    plan.write(str(path))
    assert path.read_text() == text
    assert rf.load_plan(str(path)).hash == plan.hash
    assert plan.relays.ndim == 2 and plan.relays.shape[1] == 2


def test_progress_hears_the_search_and_its_exception_is_raised_after(tiny):
    reports = []
    rf.plan(tiny, "cvrp", iterations=300, progress=reports.append)
    assert reports and all(isinstance(r, rf.PlanProgress) for r in reports)
    assert all(r.best_cost >= 0 and r.elapsed >= 0 for r in reports)
    assert "PlanProgress" in repr(reports[-1])

    calls = []

    def fails(report):
        calls.append(report)
        raise ValueError("stop listening")

    with pytest.raises(ValueError, match="stop listening"):
        rf.plan(tiny, "cvrp", iterations=300, progress=fails)
    assert len(calls) == 1, "after the first exception no report is passed on"
    with pytest.raises(TypeError):
        rf.plan(tiny, "cvrp", progress=42)


def test_bound_is_the_command_lines_bound(sparse_world_file):
    scenario = rf.load_world(sparse_world_file).sample(4)
    out = cli("bound", sparse_world_file, "--seed", 4)
    assert out.returncode == 0, out.stderr
    b = rf.bound(scenario)
    assert b.to_json() == out.stdout
    assert b.to_dict()["lower_bound"] == b.lower_bound
    assert b.lower_bound == max(b.steiner, b.capacity, b.radial)
    limited = rf.load_world(str(SOURCE / "worlds" / "tight-battery.yaml")).sample(1)
    assert "direct_reach" in rf.bound(limited).to_dict()


def test_validate_reports_a_broken_plan_as_data(tiny):
    data = rf.plan(tiny, "hungarian").to_dict()
    data["predicted"]["fleet_distance"] += 10.0  # a prediction that does not add up
    broken = rf.Plan.from_json(json.dumps(data))
    report = rf.validate(tiny, broken)
    assert not report.valid
    kinds = {v["kind"] for v in report.violations}
    assert "prediction" in kinds
    assert "prediction" in report.text and "violation" in repr(report)
    assert json.loads(report.to_json()) == report.to_dict()
    assert report.to_dict()["valid"] is False and report.to_dict()["violations"] == report.violations
