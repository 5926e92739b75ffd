"""Benchmark: how long the ``grasp2d`` command line takes to start, against a bare Python.

A small command is mostly start-up: the interpreter, the package's imports and the Rust
module, then microseconds of work. The peer is what any Python tool pays at least,
``python -c pass`` with the same interpreter; the goal (issue 25) is a small ``grasp2d
check`` within 5x of it. Also timed: ``import grasp2d``, ``grasp2d --version``, a small
``fourth-finger`` and ``import numpy`` (what the command line used to import for every
command).

Each command runs as a whole process (``subprocess``, output to /dev/null), the commands in
turn, round after round, so that a drift of the machine's speed touches them alike; the
figure is the median wall time over the rounds and its ratio to the bare start. Prints the
machine first. Not a test: run it by hand, after ``make install``,

    .venv/bin/python bench/startup.py [--rounds 30]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from machine import describe

GOAL = 5.0

# Example 3 of paper 000 at its optimum (four frictionless contacts), and its fourth finger.
CHECK = {
    "contacts": [
        {"theta": 0.0, "tau": 0.2},
        {"theta": 2.774, "tau": 1.0},
        {"theta": 1.5708, "tau": 0.4},
        {"theta": 4.112, "tau": -0.9384},
    ]
}
FOURTH = {
    "fingers": [
        {"alpha": 0.0, "tau": 0.2},
        {"alpha": 2.774, "tau": 1.0},
        {"alpha": 1.5708, "tau": 0.4},
    ],
    "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160},
}


def wall(argv: list[str]) -> float:
    """Seconds of one run of ``argv``, which must succeed."""
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=True)
    return time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=30, help="runs of each command (default 30)")
    args = ap.parse_args()
    python = sys.executable
    cli = str(Path(python).with_name("grasp2d"))
    if not os.path.exists(cli):
        sys.exit(f"no console script at {cli}: run `make install` first")
    with tempfile.TemporaryDirectory() as tmp:
        check_doc = os.path.join(tmp, "check.json")
        fourth_doc = os.path.join(tmp, "fourth.json")
        Path(check_doc).write_text(json.dumps(CHECK), encoding="utf-8")
        Path(fourth_doc).write_text(json.dumps(FOURTH), encoding="utf-8")
        commands = {
            "python -c pass": [python, "-c", "pass"],
            "grasp2d check (4 contacts)": [cli, "check", check_doc],
            "grasp2d fourth-finger (example 3)": [cli, "fourth-finger", fourth_doc],
            "grasp2d --version": [cli, "--version"],
            "python -c 'import grasp2d'": [python, "-c", "import grasp2d"],
            "python -c 'import numpy'": [python, "-c", "import numpy"],
        }
        times: dict[str, list[float]] = {name: [] for name in commands}
        for argv in commands.values():  # one warm-up each (the page cache, .pyc files)
            wall(argv)
        for _ in range(args.rounds):
            for name, argv in commands.items():
                times[name].append(wall(argv))
    print(f"machine: {describe()}")
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"{args.rounds} rounds, the commands in turn; the median wall time, its ratio to bare")
    bare = statistics.median(times["python -c pass"])
    width = max(map(len, commands))
    for name, ts in times.items():
        median = statistics.median(ts)
        print(
            f"  {name:<{width}}  {median * 1e3:7.1f} ms  (min {min(ts) * 1e3:6.1f}, "
            f"max {max(ts) * 1e3:6.1f})  {median / bare:5.2f}x"
        )
    ratio = statistics.median(times["grasp2d check (4 contacts)"]) / bare
    verdict = "within" if ratio <= GOAL else "above"
    print(f"grasp2d check / python -c pass = {ratio:.2f}x ({verdict} the goal of {GOAL:g}x)")


if __name__ == "__main__":
    main()
