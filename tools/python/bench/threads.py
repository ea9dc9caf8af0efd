#!/usr/bin/python3
"""How much two Python threads gain by planning (and simulating) at once: the module releases
the GIL while the libraries work (docs/python.md, "Threads").

Each task is timed done twice in turn on one thread, then once on each of two threads at once;
the speed-up is the first time over the second (2.0: the two threads never wait for each
other; 1.0: they take turns). Both threads do the same work on the same scenario, so that the
figure measures waiting, not a difference between two tasks. The planning tasks are searches bounded by iterations, not by a
time limit, so that each does the same work whatever the machine. Every figure is the median
of --repeats rounds.

    PYTHONPATH=build/python /usr/bin/python3 tools/python/bench/threads.py \\
        --markdown docs/figures/bench/python-threads.md
"""

import argparse
import datetime
import os
import statistics
import subprocess
import sys
import threading
import time

import relayfleet as rf


def timed(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def one_then_two(task, repeats):
    """(s for the task twice on one thread, s for it once on each of two threads), medians."""
    serial, parallel = [], []
    for _ in range(repeats):
        serial.append(timed(lambda: (task(0), task(1))))

        def both():
            threads = [threading.Thread(target=task, args=(i,)) for i in (0, 1)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()

        parallel.append(timed(both))
    return statistics.median(serial), statistics.median(parallel)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--world", default="medium-balanced", help="a shipped world")
    parser.add_argument("--seed", type=int, default=1, help="the scenario's sampling seed")
    parser.add_argument("--iterations", type=int, default=3000,
                        help="iterations of each cvrp and pdp search")
    parser.add_argument("--repeats", type=int, default=3, help="rounds per figure (median)")
    parser.add_argument("--markdown", help="also write the figures as a record to this file")
    args = parser.parse_args()

    started = datetime.datetime.now(datetime.timezone.utc)
    world = rf.load_world(rf.world_path(args.world))
    scenario = world.sample(args.seed)
    hungarian = rf.plan(scenario, "hungarian")
    tasks = [
        (f"plan cvrp, {args.iterations} iterations",
         lambda i: rf.plan(scenario, "cvrp", seed=1, iterations=args.iterations)),
        (f"plan pdp, {args.iterations} iterations",
         lambda i: rf.plan(scenario, "pdp", seed=1, iterations=args.iterations)),
        ("simulate hungarian, fixed steps of 0.01 s",
         lambda i: rf.simulate(scenario, hungarian, fixed_steps=True, dt=0.01)),
    ]
    rows = []
    for name, task in tasks:
        serial, parallel = one_then_two(task, args.repeats)
        rows.append((name, serial, parallel, serial / parallel))
        print(f"{name}: twice on one thread {serial:.3f} s, on two threads at once "
              f"{parallel:.3f} s, speed-up {serial / parallel:.2f}", flush=True)
    finished = datetime.datetime.now(datetime.timezone.utc)
    if not args.markdown:
        return

    relayfleet_cli = os.environ.get("RELAYFLEET", "build/relayfleet")
    machine = subprocess.run([relayfleet_cli, "bench", "machine"], capture_output=True,
                             text=True, check=True).stdout.rstrip("\n")
    command = ("PYTHONPATH=build/python /usr/bin/python3 tools/python/bench/threads.py "
               + " ".join(sys.argv[1:]))
    stamp = "%Y-%m-%d %H:%M:%S UTC"
    lines = [
        "# Two Python threads at once",
        "",
        "Written by this command (rerun it to refresh this file; do not edit it by hand):",
        "",
        "```sh",
        command,
        "```",
        "",
        f"Started {started.strftime(stamp)}, finished {finished.strftime(stamp)} "
        f"({(finished - started).total_seconds():.0f} s). World `{args.world}`, seed "
        f"{args.seed}, the same scenario on both threads, median of {args.repeats} rounds.",
        "",
        "Machine:",
        "",
        machine,
        "",
        "| task | twice on one thread (s) | once on each of two threads (s) | speed-up |",
        "| --- | ---: | ---: | ---: |",
    ]
    lines += [f"| {n} | {s:.3f} | {p:.3f} | {r:.2f} |" for n, s, p, r in rows]
    tmp = args.markdown + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.markdown)
    print(f"wrote {args.markdown}")


if __name__ == "__main__":
    main()
