"""Benchmark: grasp2d.fourth_finger_batch against the numerical baseline a user would write.

The baseline (tests/baseline.py, the tests' helper) computes Q of the four wrenches with
scipy.spatial.ConvexHull and finds the best τ4 by a grid over the edge refined with
scipy.optimize.minimize_scalar (bounded). Both run on the same random problems in one run;
the script prints both times, their ratio, the machine, and whether grasp2d's Q is ever
worse than the baseline's by more than 1e-9. Not a test: run it by hand,

    .venv/bin/python bench/fourth_finger_batch.py [--n 20000] [--baseline-n 200] [--grid 101]

(the baseline is slow, so it runs on the first --baseline-n problems and its time is
scaled per problem).
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

import grasp2d
from machine import cpu_name

# The scipy baseline is the tests' helper (tests/baseline.py); loaded from its file, so that
# neither directory has to be on sys.path.
_spec = importlib.util.spec_from_file_location(
    "baseline", Path(__file__).resolve().parents[1] / "tests" / "baseline.py"
)
assert _spec is not None and _spec.loader is not None
baseline = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(baseline)
best_fourth = baseline.best_fourth


def random_problems(n: int, seed: int) -> tuple:
    rng = np.random.default_rng(seed)
    alpha = rng.uniform(0.0, 2 * np.pi, size=(n, 4))
    tau = rng.uniform(-2.0, 2.0, size=(n, 3))
    lo = rng.uniform(-3.0, 2.5, size=n)
    tau4_range = np.column_stack([lo, lo + rng.uniform(0.05, 3.0, size=n)])
    return alpha, tau, tau4_range



def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=20000, help="problems for grasp2d")
    parser.add_argument("--baseline-n", type=int, default=200, help="problems for the baseline")
    parser.add_argument("--grid", type=int, default=101, help="grid points of the baseline")
    parser.add_argument("--seed", type=int, default=2003)
    args = parser.parse_args()

    alpha, tau, tau4_range = random_problems(args.n, args.seed)
    grasp2d.fourth_finger_batch(alpha[:10], tau[:10], tau4_range[:10])  # warm-up
    runs = []
    for _ in range(3):
        start = time.perf_counter()
        batch = grasp2d.fourth_finger_batch(alpha, tau, tau4_range)
        runs.append(time.perf_counter() - start)
    t_grasp2d = min(runs) / args.n

    m = min(args.baseline_n, args.n)
    start = time.perf_counter()
    base_q = np.array(
        [best_fourth(alpha[i], tau[i], *tau4_range[i], grid=args.grid)[1] for i in range(m)]
    )
    t_base = (time.perf_counter() - start) / m

    worse = batch.quality[:m] < base_q - 1e-9
    print(
        f"machine: {platform.platform()}, {platform.python_implementation()} "
        f"{platform.python_version()}, {os.cpu_count()} CPUs ({cpu_name()})"
    )
    print(
        f"grasp2d {grasp2d.__version__} fourth_finger_batch: {args.n} problems, "
        f"best of 3: {t_grasp2d * 1e6:.2f} µs/problem "
        f"({t_grasp2d * args.n * 1e3:.1f} ms total); "
        f"{int(batch.feasible.sum())} feasible"
    )
    print(
        f"baseline (ConvexHull Q, {args.grid}-point grid + minimize_scalar): {m} problems, "
        f"{t_base * 1e6:.0f} µs/problem"
    )
    print(f"ratio: grasp2d is {t_base / t_grasp2d:,.0f}x faster per problem")
    print(
        f"Q worse than the baseline by > 1e-9: {int(worse.sum())} of {m} problems"
        + (f" (rows {np.flatnonzero(worse)[:10].tolist()})" if worse.any() else "")
    )
    gain = batch.quality[:m] - base_q
    print(f"Q(grasp2d) - Q(baseline): min {gain.min():.3g}, max {gain.max():.3g}")
    return 1 if worse.any() else 0


if __name__ == "__main__":
    sys.exit(main())
