"""The module and the command line give the same results for the same inputs: the same plan
bytes (but for planner_seconds, a wall-clock figure), the same log and summary bytes, the same
check table."""

import pytest

import relayfleet as rf
from conftest import cli, without_wall_clock

# (method, --set assignments as keywords): searches bounded by iterations, so deterministic.
CASES = [
    ("hungarian", {}),
    ("hungarian-batched", {}),
    ("vcst-rcp", {"seed": 3}),
    ("cvrp", {"seed": 3, "iterations": 400}),
    ("pdp", {"seed": 4, "iterations": 300}),
]


@pytest.mark.parametrize("method,params", CASES, ids=[c[0] for c in CASES])
def test_plan_sim_and_check_match_the_command_line(method, params, sparse_world_file, tmp_path):
    seed = 11
    sets = [a for k, v in params.items() for a in ("--set", f"{k}={v}")]
    plan_file, log_file, summary_file = (tmp_path / n for n in ("plan.json", "log.jsonl",
                                                                 "summary.json"))
    out = cli("plan", sparse_world_file, "--seed", seed, "-m", method, *sets, "-o", plan_file)
    assert out.returncode == 0, out.stderr
    out = cli("sim", sparse_world_file, "--seed", seed, plan_file, "-o", log_file,
              "--summary", summary_file, "--dt", 0.1)
    assert out.returncode == 0, out.stderr
    checked = cli("check", plan_file, summary_file)
    assert checked.returncode == 0, checked.stdout

    scenario = rf.load_world(sparse_world_file).sample(seed)
    plan = rf.plan(scenario, method, **params)
    assert without_wall_clock(plan.to_json()) == without_wall_clock(plan_file.read_text())
    assert plan.hash == rf.load_plan(str(plan_file)).hash
    log = rf.simulate(scenario, plan, dt=0.1)
    assert log.to_jsonl() == log_file.read_text()
    assert log.summary.to_json() == summary_file.read_text()
    assert rf.check(plan, log).text == checked.stdout


def test_a_scenario_file_plans_as_its_world_and_seed_do(sparse_world_file, tmp_path):
    scenario_file = tmp_path / "scenario.json"
    assert cli("sample", sparse_world_file, "--seed", 2, "-o", scenario_file).returncode == 0
    plan_file = tmp_path / "plan.json"
    assert cli("plan", scenario_file, "-m", "hungarian", "-o", plan_file).returncode == 0
    plan = rf.plan(rf.load_scenario(str(scenario_file)), "hungarian")
    assert without_wall_clock(plan.to_json()) == without_wall_clock(plan_file.read_text())
    # A plan made here runs on the command line, and the other way round.
    mine = tmp_path / "mine.json"
    plan.write(str(mine))
    out = cli("validate", scenario_file, mine)
    assert out.returncode == 0 and "valid" in out.stdout
