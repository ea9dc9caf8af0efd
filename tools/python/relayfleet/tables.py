"""Results tables and the files shipped with relayfleet: what needs no C++."""

import os
from pathlib import Path

from . import _relayfleet


def result_columns():
    """The columns of a batch's results table, in the order of results.csv (docs/batch.md)."""
    return list(_relayfleet._result_columns())


def _table(rows, as_frame):
    if not as_frame:
        return rows
    try:
        import pandas
    except ImportError as e:
        raise ImportError(
            "as_frame=True needs pandas (Debian: apt-get install python3-pandas); "
            "without it the table is a list of records (dicts)") from e
    return pandas.DataFrame.from_records(rows, columns=result_columns())


def run_batch(path, out, *, threads=None, shard="1/1", progress=None, as_frame=False):
    """Runs the batch file `path` (docs/batch.md) into the folder `out`, as `relayfleet batch`.

    The study is resumable: runs already in out/results.jsonl are skipped, so calling again
    after an interruption (a KeyboardInterrupt stops it after the runs in progress) finishes
    it. Another batch on the same folder raises FolderBusyError.

    threads: worker threads (default: every core). shard: "K/N" runs the K-th of N shards.
    progress: called with a BatchProgress after every run.
    as_frame: return a pandas DataFrame (pandas must be installed) instead of a list of
    records (dicts with the columns of results.csv: distances in m, times in s).

    Returns the shard's whole table as results.csv holds it, in canonical order (world, trial,
    method as listed in the file), the runs of earlier calls included.
    """
    rows = _relayfleet._run_batch(os.fspath(path), os.fspath(out), threads or 0, shard, progress)
    return _table(rows, as_frame)


def read_results(*folders, as_frame=False):
    """The results table of one or more batch folders (shards of one study are merged; a run
    in two must agree but for planner time), from each folder's results.jsonl."""
    if not folders:
        raise TypeError("read_results() needs at least one batch folder")
    rows = _relayfleet._read_results([os.fspath(f) for f in folders])
    return _table(rows, as_frame)


def share_dir():
    """The folder of the files relayfleet ships (worlds/, configs/, cvrplib/, pdpt/):
    $RELAYFLEET_SHARE_DIR when set, else share/relayfleet beside the package, in the build
    tree (build/share/relayfleet) as where it is installed (PREFIX/share/relayfleet)."""
    env = os.environ.get("RELAYFLEET_SHARE_DIR")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parent
    for parent in here.parents:
        candidate = parent / "share" / "relayfleet"
        if (candidate / "worlds").is_dir():
            return candidate
    raise FileNotFoundError(
        f"cannot find relayfleet's shared files above {here} (expected share/relayfleet); "
        "set RELAYFLEET_SHARE_DIR to their folder")


def world_path(name):
    """The path of a shipped world by name ("small-dense" or "small-dense.yaml"); see
    share_dir()/"worlds" for them all."""
    worlds = share_dir() / "worlds"
    path = worlds / (name if name.endswith((".yaml", ".yml")) else name + ".yaml")
    if not path.is_file():
        known = sorted(p.stem for p in worlds.glob("*.yaml"))
        raise FileNotFoundError(f"no shipped world '{name}'; the shipped worlds are: "
                                + ", ".join(known))
    return str(path)
