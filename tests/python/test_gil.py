"""Planning, simulation, rendering and batches release the GIL.

The proof does not time anything. With the interpreter's switch interval set to 1000 s, a
thread that holds the GIL keeps it until it blocks or finishes, so the main thread, waiting for
a worker to signal that it is about to call relayfleet, can only wake up before the call has
returned if the call released the GIL. Each call below takes far longer than the main thread
needs to wake up. (How much faster two threads plan than one in turn is a benchmark:
tools/python/bench/threads.py, figures in docs/python.md.)
"""

import random
import sys
import threading

import pytest

import relayfleet as rf


def runs_without_gil(call):
    """Whether the main thread ran Python while `call` ran on another thread, and its result."""
    about_to_call, returned, result = threading.Event(), threading.Event(), {}

    def worker():
        about_to_call.set()
        result["value"] = call()
        returned.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        thread = threading.Thread(target=worker)
        thread.start()
        about_to_call.wait()
        overlapped = not returned.is_set()
        thread.join()
    finally:
        sys.setswitchinterval(old)
    return overlapped, result["value"]


def test_the_proof_can_fail():
    # A call into C that keeps the GIL (sorting a list): the main thread wakes only once the
    # call is over. Pure Python would keep it too, at this switch interval.
    data = list(range(1_000_000))
    random.Random(1).shuffle(data)
    overlapped, result = runs_without_gil(lambda: sorted(data))
    assert not overlapped and result[:3] == [0, 1, 2]
    overlapped, _ = runs_without_gil(lambda: sum(i * i for i in range(1_000_000)))
    assert not overlapped


@pytest.fixture(scope="module")
def sparse():
    return rf.load_world(rf.world_path("small-sparse")).sample(5)


def test_plan_releases_the_gil(sparse):
    overlapped, plan = runs_without_gil(lambda: rf.plan(sparse, "cvrp", iterations=3000))
    assert overlapped and plan.ok


def test_plan_with_a_progress_callable_releases_the_gil(sparse):
    reports = []
    overlapped, plan = runs_without_gil(
        lambda: rf.plan(sparse, "cvrp", iterations=3000, progress=reports.append))
    assert overlapped and plan.ok and reports


def test_simulate_releases_the_gil(sparse):
    plan = rf.plan(sparse, "hungarian")
    overlapped, log = runs_without_gil(
        lambda: rf.simulate(sparse, plan, fixed_steps=True, dt=0.002))
    assert overlapped and log.summary.steps > 0


def test_render_releases_the_gil(sparse, tmp_path):
    plan = rf.plan(sparse, "hungarian")
    log = rf.simulate(sparse, plan)
    path = tmp_path / "replay.mp4"
    overlapped, _ = runs_without_gil(
        lambda: rf.render(sparse, plan, log, str(path), width=320, height=240, fps=10))
    assert overlapped and path.stat().st_size > 0


def test_two_threads_plan_at_once_and_get_the_plans_of_one(sparse):
    alone = [rf.plan(sparse, "cvrp", seed=s, iterations=1500).hash for s in (1, 2)]
    hashes = {}

    def plan(seed):
        hashes[seed] = rf.plan(sparse, "cvrp", seed=seed, iterations=1500).hash

    threads = [threading.Thread(target=plan, args=(s,)) for s in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [hashes[1], hashes[2]] == alone
