"""Batch studies from Python: the results table as records or a DataFrame, resumable, stoppable."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import relayfleet as rf
from conftest import SOURCE, cli


def batch_file(tmp_path, trials=2, methods=("hungarian", "vcst-rcp")):
    path = tmp_path / "study.yaml"
    path.write_text(textwrap.dedent(f"""\
        name: py-study
        worlds:
          - {SOURCE / 'worlds' / 'small-sparse.yaml'}
        methods: [{', '.join(methods)}]
        trials: {trials}
        seed: 40
        simulate: true
        sim: {{dt: 0.1}}
        """))
    return path


def by_key(rows):
    return sorted(rows, key=lambda r: (r["world"], r["trial"], r["method"]))


def rows_without_wall_clock(rows):
    return [{k: v for k, v in r.items() if k != "planner_seconds"} for r in by_key(rows)]


def test_a_batch_gives_the_command_lines_table_as_records(tmp_path):
    path = batch_file(tmp_path)
    reports = []
    rows = rf.run_batch(path, tmp_path / "py", threads=2, progress=reports.append)
    assert len(rows) == 4
    assert list(rows[0]) == rf.result_columns()
    assert all(r["check"] == "pass" and r["status"] == "ok" for r in rows)
    assert reports and reports[-1].done == reports[-1].todo == 4
    assert isinstance(reports[-1], rf.BatchProgress)
    out = cli("batch", path, "-o", tmp_path / "cli", "--threads", 2)
    assert out.returncode == 0, out.stderr
    assert rows_without_wall_clock(rf.read_results(tmp_path / "cli")) == rows_without_wall_clock(rows)
    assert rows_without_wall_clock(rf.read_results(tmp_path / "py")) == rows_without_wall_clock(rows)


def test_a_batch_that_asks_for_replays_writes_them(tmp_path):
    path = batch_file(tmp_path, trials=1, methods=("hungarian",))
    path.write_text(path.read_text() + "replays: first\nrender: {width: 160, height: 120, fps: 5}\n")
    rows = rf.run_batch(path, tmp_path / "out")
    folder = tmp_path / "out" / "replays" / rows[0]["world"] / "hungarian"
    assert (folder / "replay.mp4").read_bytes()[4:8] == b"ftyp"
    assert (folder / "still.png").stat().st_size > 0
    assert rf.load_plan(folder / "plan.json").hash == rf.plan(
        rf.load_scenario(folder / "scenario.json"), "hungarian").hash


def test_a_finished_batch_resumes_to_the_same_table(tmp_path):
    path = batch_file(tmp_path, trials=1)
    first = rf.run_batch(path, tmp_path / "out")
    reports = []
    again = rf.run_batch(path, tmp_path / "out", progress=reports.append)
    assert again == first
    assert all(r.todo == 0 for r in reports)


def test_the_table_is_a_dataframe_where_pandas_is_installed(tmp_path):
    pandas = pytest.importorskip("pandas")
    path = batch_file(tmp_path, trials=1)
    frame = rf.run_batch(path, tmp_path / "out", as_frame=True)
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == rf.result_columns() and len(frame) == 2
    assert set(frame["method"]) == {"hungarian", "vcst-rcp"}
    assert frame.equals(rf.read_results(tmp_path / "out", as_frame=True).loc[frame.index])


def test_without_pandas_the_records_still_work_and_a_frame_says_what_is_missing(tmp_path):
    # A fresh interpreter in which `import pandas` fails, as where it is not installed.
    path = batch_file(tmp_path, trials=1, methods=("hungarian",))
    script = textwrap.dedent(f"""\
        import sys
        sys.modules["pandas"] = None
        import relayfleet as rf
        rows = rf.run_batch({str(path)!r}, {str(tmp_path / 'out')!r})
        assert len(rows) == 1 and rows[0]["check"] == "pass"
        try:
            rf.read_results({str(tmp_path / 'out')!r}, as_frame=True)
        except ImportError as e:
            print(e)
        """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "as_frame=True needs pandas" in out.stdout


def test_a_keyboard_interrupt_stops_after_the_runs_in_progress_and_a_rerun_finishes(tmp_path):
    path = batch_file(tmp_path, trials=6)
    out = tmp_path / "out"
    interrupted = threading.Event()

    def interrupt_once(report):
        if not interrupted.is_set():
            interrupted.set()
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C would
            # The batch's own thread waits here (without the GIL) long enough for the caller's
            # thread, which looks for signals every 0.1 s, to see it and ask the batch to stop.
            time.sleep(0.5)

    with pytest.raises(KeyboardInterrupt):
        rf.run_batch(path, out, threads=1, progress=interrupt_once)
    done = rf.read_results(out)
    assert 1 <= len(done) < 12, "stopped early, with every finished run journalled"
    rows = rf.run_batch(path, out, threads=1)
    assert len(rows) == 12 and all(r["check"] == "pass" for r in rows)


def test_bad_batch_input_is_an_input_error(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\nworlds: []\nmethods: [hungarian]\ntrials: 1\n")
    with pytest.raises(rf.InputError) as e:
        rf.run_batch(path, tmp_path / "out")
    assert e.value.file == str(path)
    with pytest.raises(rf.InputError) as e:
        rf.run_batch(batch_file(tmp_path), tmp_path / "out", shard="3/2")
    assert e.value.key == "shard" or "shard" in str(e.value)
    with pytest.raises(TypeError):
        rf.read_results()


def test_shipped_files_are_found_beside_the_package():
    share = rf.share_dir()
    assert (share / "worlds" / "small-sparse.yaml").is_file()
    assert rf.world_path("small-sparse") == str(share / "worlds" / "small-sparse.yaml")
    with pytest.raises(FileNotFoundError, match="small-sparse"):
        rf.world_path("small-spares")
