"""Benchmark: what the Python API adds to the core, for a small call of every command.

For each command a small document (paper 001's regions example, paper 000's example 3, a
four-contact check, small polygons, a square's synthesis) is timed three ways, side by side
in one run:

* **core**: the JSON front end and the core on the parsed document, in Rust
  (``grasp2d._core._time_solve``: ``grasp2d_json::solve_problem``, no text, no Python);
* **Python API**: the public function (``grasp2d.regions(**doc)``, …), arguments in, an
  :class:`grasp2d.Answer` out: the document as Python values straight into the front end
  and the answer straight back (``_core.solve``);
* **JSON path**: what the API did before issue 25, item 3, ``wrap(json.loads(_core.run(
  command, dumps(doc))))``: the document written as JSON text, parsed in Rust, the answer
  written as text and parsed back by ``json.loads``.

The ratios are each path's time over the core's; the goal (issue 25) is the Python API
within 3x of the core for every command. Times are the fastest of ``--rounds`` interleaved
rounds; each time is the fastest batch of about 1 ms of calls within 0.1 s, for the core
(timed in Rust) as for the Python paths, so that other jobs on a shared machine slow all the
columns of a row alike. Prints the machine and the load. Not a test: run it by hand after
``make install``,

    .venv/bin/python bench/python_boundary.py [--rounds 5]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import grasp2d
from grasp2d import _core
from grasp2d._answer import wrap
from grasp2d._document import dumps
from machine import describe

GOAL = 3.0

PAPER_REGIONS: dict[str, Any] = {
    "mu": 0.3,
    "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278},
    ],
}
EXAMPLE3: dict[str, Any] = {
    "fingers": [
        {"alpha": 0.0, "tau": 0.2},
        {"alpha": 2.774, "tau": 1.0},
        {"alpha": 1.5708, "tau": 0.4},
    ],
    "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160},
}
CHECK: dict[str, Any] = {
    "contacts": [
        {"theta": 0.0, "tau": 0.2},
        {"theta": 2.774, "tau": 1.0},
        {"theta": 1.5708, "tau": 0.4},
        {"theta": 4.112, "tau": -0.9384},
    ]
}
SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
CHECK_POLYGON: dict[str, Any] = {
    "polygon": SQUARE,
    "mu": 0.5,
    "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}],
}
ANGLES = np.linspace(0.0, 2.0 * math.pi, 200, endpoint=False)
BLOB = np.column_stack(
    [
        (1 + 0.3 * np.cos(5 * ANGLES)) * np.cos(ANGLES),
        (1 + 0.3 * np.cos(5 * ANGLES)) * np.sin(ANGLES),
    ]
)


def cases() -> list[tuple[str, str, dict[str, Any], Callable[[], Any]]]:
    """(name, command, the document the API builds, the API call) of each small call."""
    synth = {
        "polygon": SQUARE,
        "fingers": 4,
        "mu": 0.0,
        "margin": 0.0,
        "top": 1,
        "objective": "quality",
        "tolerance": 1e-3,
    }
    return [
        (
            "regions, paper 001's example",
            "regions",
            PAPER_REGIONS,
            lambda: grasp2d.regions(**PAPER_REGIONS),
        ),
        (
            "fourth-finger, paper 000's example 3",
            "fourth-finger",
            {**EXAMPLE3, "margin": 0.0},
            lambda: grasp2d.fourth_finger(**EXAMPLE3),
        ),
        ("check, 4 contacts", "check", CHECK, lambda: grasp2d.check(**CHECK)),
        (
            "check, square, 2 contacts, μ 0.5",
            "check",
            CHECK_POLYGON,
            lambda: grasp2d.check(**CHECK_POLYGON),
        ),
        ("polygon, square", "polygon", {"polygon": SQUARE}, lambda: grasp2d.polygon(SQUARE)),
        (
            "polygon, 200 vertices (numpy)",
            "polygon",
            {"polygon": BLOB},
            lambda: grasp2d.polygon(BLOB),
        ),
        ("synthesize, square, 4 fingers", "synthesize", synth, lambda: grasp2d.synthesize(SQUARE)),
    ]


def timeless(answer: dict[str, Any]) -> dict[str, Any]:
    """The answer without a synthesis's clock readings (``trace`` and ``stats.seconds``)."""
    answer.pop("trace", None)
    if isinstance(answer.get("stats"), dict):
        answer["stats"].pop("seconds", None)
    return answer


def json_path(command: str, doc: dict[str, Any]) -> Callable[[], Any]:
    """The API's call before issue 25: the document's JSON text in, the answer's text out."""
    return lambda: wrap(json.loads(_core.run(command, dumps(doc))))


def per_call(f: Callable[[], Any], batch: float = 1e-3, budget: float = 0.1) -> float:
    """Seconds per call of ``f``: the fastest batch of about ``batch`` seconds of calls within
    ``budget`` seconds (as the core's time is taken, so that a busy machine's preemptions
    touch both alike)."""
    start = time.perf_counter()
    f()
    once = max(time.perf_counter() - start, 1e-7)
    k = max(1, int(batch / once))
    best = math.inf
    spent = time.perf_counter()
    while best == math.inf or time.perf_counter() - spent < budget:
        t0 = time.perf_counter()
        for _ in range(k):
            f()
        best = min(best, (time.perf_counter() - t0) / k)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=5, help="interleaved rounds (default 5)")
    args = ap.parse_args()
    rows = cases()
    best: dict[str, list[float]] = {name: [math.inf] * 3 for name, *_ in rows}
    for _ in range(args.rounds):
        for name, command, doc, api in rows:
            text = dumps(doc)
            # The same answer on both paths, bit for bit (json.dumps tells -0.0, 1 and 1.0 apart).
            new = timeless(api().to_dict())
            old = timeless(wrap(json.loads(_core.run(command, text))).to_dict())
            assert json.dumps(new) == json.dumps(old), name
            once = per_call(api, batch=0.0, budget=0.0)
            repeat = max(1, int(1e-3 / once))
            core = _core._time_solve(
                command, text, repeat=repeat, rounds=max(3, int(0.1 / (repeat * once)))
            )
            times = [
                core,
                per_call(api),
                per_call(json_path(command, doc)),
            ]
            best[name] = [min(a, b) for a, b in zip(best[name], times, strict=True)]
    print(f"machine: {describe()}")
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"grasp2d {grasp2d.__version__}; fastest of {args.rounds} interleaved rounds")
    print()
    print("| call | core | Python API | API / core | JSON path (before) | JSON / core |")
    print("|---|---|---|---|---|---|")
    worst = 0.0
    for name, *_ in rows:
        t_core, t_api, t_old = best[name]
        worst = max(worst, t_api / t_core)
        print(
            f"| {name} | {t_core * 1e6:.1f} µs | {t_api * 1e6:.1f} µs | {t_api / t_core:.2f}× | "
            f"{t_old * 1e6:.1f} µs | {t_old / t_core:.2f}× |"
        )
    verdict = "within" if worst <= GOAL else "above"
    print()
    print(f"largest Python API / core: {worst:.2f}× ({verdict} the goal of {GOAL:g}×)")


if __name__ == "__main__":
    main()
