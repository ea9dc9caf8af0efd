"""Bad input raises the command line's errors as Python exceptions: the same message, the same
exit-code class, and where (file, line, column, key)."""

import json

import pytest

import relayfleet as rf
from conftest import TINY_WORLD, cli


def cli_error(*args):
    out = cli(*args)
    assert out.returncode == 2, (out.returncode, out.stderr)
    assert out.stderr.startswith("error: ")
    return out.stderr[len("error: "):].rstrip("\n")


def test_the_classes_are_the_exit_code_classes():
    assert issubclass(rf.InputError, rf.Error) and issubclass(rf.InputError, ValueError)
    assert issubclass(rf.OutputError, OSError) and issubclass(rf.FolderBusyError, rf.OutputError)
    assert issubclass(rf.InternalError, RuntimeError) and issubclass(rf.RenderError, rf.Error)
    assert rf.InputError.exit_code == 2
    assert rf.OutputError.exit_code == rf.InternalError.exit_code == rf.RenderError.exit_code == 1
    assert "line" in rf.InputError.__doc__


def test_a_bad_world_file_gives_the_command_lines_message_and_place(tmp_path):
    bad = dict(TINY_WORLD)
    bad["cpacity"] = bad.pop("capacity")
    path = tmp_path / "bad.yaml"
    path.write_text(json.dumps(bad, indent=1))
    message = cli_error("sample", path, "--seed", 1)
    with pytest.raises(rf.InputError) as e:
        rf.load_world(str(path))
    assert str(e.value) == message
    assert e.value.file == str(path) and e.value.key == "cpacity"
    assert e.value.line > 1 and e.value.column > 0
    assert "did you mean 'capacity'" in e.value.detail
    assert e.value.exit_code == 2


def test_a_bad_dict_names_the_key_path():
    bad = dict(TINY_WORLD, goals={"placement": "uniform", "count": -3})
    with pytest.raises(rf.InputError) as e:
        rf.world_from_dict(bad, name="my world")
    assert e.value.key == "goals.count" and e.value.file == "my world"
    assert e.value.line == 0 and str(e.value).startswith("my world: 'goals.count': ")
    with pytest.raises(rf.InputError, match="got a object") as e:
        rf.world_from_dict(dict(TINY_WORLD, speed=object()))
    assert e.value.key == "speed"
    with pytest.raises(rf.InputError, match="string keys"):
        rf.world_from_dict({1: "x"})


def test_a_bad_json_text_is_located(tiny):
    text = tiny.to_json().replace('"capacity": 2', '"capacity": two', 1)
    with pytest.raises(rf.InputError) as e:
        rf.Scenario.from_json(text, name="edited.json")
    assert e.value.file == "edited.json" and e.value.line > 1 and e.value.column > 0


def test_method_and_parameter_errors_read_as_on_the_command_line(tiny, sparse_world_file,
                                                                 tmp_path):
    out = tmp_path / "p.json"
    cli_method = cli_error("plan", sparse_world_file, "--seed", 1, "-m", "cvpr", "-o", out)
    with pytest.raises(rf.InputError) as e:
        rf.plan(tiny, "cvpr")
    assert e.value.key == "method" and cli_method.endswith(e.value.detail)
    assert "did you mean 'cvrp'" in e.value.detail

    cli_value = cli_error("plan", sparse_world_file, "--seed", 1, "-m", "cvrp", "--set",
                          "iterations=1.5", "-o", out)
    with pytest.raises(rf.InputError) as e:
        rf.plan(tiny, "cvrp", iterations=1.5)
    assert e.value.key == "iterations" and cli_value.endswith(e.value.detail)
    assert str(e.value).startswith("plan(): 'iterations': ")

    cli_key = cli_error("plan", sparse_world_file, "--seed", 1, "-m", "cvrp", "--set",
                        "itrations=5", "-o", out)
    with pytest.raises(rf.InputError) as e:
        rf.plan(tiny, "cvrp", itrations=5)
    assert cli_key.endswith(e.value.detail) and "did you mean 'iterations'" in e.value.detail
    assert not out.exists(), "nothing is written by a command that fails"

    with pytest.raises(rf.InputError) as e:
        rf.plan(tiny, "cvrp", time_limit="soon")
    assert e.value.key == "time_limit"


def test_settings_of_simulate_check_and_render_are_checked(tiny, tmp_path):
    plan = rf.plan(tiny, "hungarian")
    with pytest.raises(rf.InputError) as e:
        rf.simulate(tiny, plan, dt=-1)
    assert e.value.key == "dt" and e.value.file == "simulate()"
    with pytest.raises(rf.InputError, match="did you mean 'collisions'"):
        rf.simulate(tiny, plan, colisions=True)
    log = rf.simulate(tiny, plan)
    with pytest.raises(rf.InputError) as e:
        rf.check(plan, log, tol_distance="tight")
    assert e.value.key == "tol_distance"
    for bad in ({"width": 321}, {"enabled": False}, {"fps": 0}):
        with pytest.raises(rf.InputError) as e:
            rf.render(tiny, plan, log, str(tmp_path / "r.mp4"), **bad)
        assert e.value.key == next(iter(bad))
    assert not (tmp_path / "r.mp4").exists()


def test_inputs_that_do_not_belong_together_are_refused(tiny, tiny_world):
    other = tiny_world.sample(8)
    plan = rf.plan(tiny, "hungarian")
    other_plan = rf.plan(other, "hungarian")
    with pytest.raises(rf.InputError, match="scenario") as e:
        rf.validate(other, plan)
    assert "tiny world" in str(e.value)
    with pytest.raises(rf.InputError):
        rf.simulate(other, plan)
    with pytest.raises(rf.InputError):
        rf.check(other_plan, rf.simulate(tiny, plan))
    with pytest.raises(rf.InputError):
        rf.render_still(other, plan, rf.simulate(tiny, plan), "never.png")
    with pytest.raises(TypeError, match="SimLog or a Summary, got a str"):
        rf.check(plan, "summary.json")


def test_files_that_cannot_be_read_or_written(tmp_path, tiny):
    with pytest.raises(rf.InputError) as e:
        rf.load_scenario(str(tmp_path / "missing.json"))
    assert e.value.file == str(tmp_path / "missing.json")
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(rf.InputError) as e:
        tiny.write(str(blocker / "scenario.json"))
    assert e.value.file == str(blocker / "scenario.json")
