"""Benchmark: robust synthesis (``synthesize`` with ``"uncertainty"``) against a sampling peer.

The peer a user writes after Dex-Net: draw random nominal grasps (edges chosen in proportion
to their length, a uniform position on each), score each by the Monte Carlo worst case of
its uncertainty set (the least Q over ``--samples`` uniform perturbations, numpy wrenches and
scipy's ConvexHull, as bench/robust.py), and keep the best-scoring grasp. Its sampled score
overstates the true worst case, so the grasp it keeps is then given its **certified** worst
case by ``grasp2d check`` with the same uncertainty (not timed), the number compared with
grasp2d's certified answer. One seeded peer run per outline, read at 100, 200, 400, … grasps
(up to ``--max-grasps``): the worst-case Q it reaches and the time it took. Not a test:

    .venv/bin/python bench/robust_synthesis.py [--max-grasps 3200 --samples 25]
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

import grasp2d
from grasp2d import _core
from machine import describe
from robust import monte_carlo

RECT = [[0, 0], [2, 0], [2, 1], [0, 1]]
TRI = [[0, 0], [2, 0], [0.6, 1.4]]
PLATE = {
    "exterior": [[0, 0], [3, 0], [3, 2], [0, 2]],
    "holes": [[[1, 0.6], [1, 1.4], [2, 1.4], [2, 0.6]]],
}
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]

CASES: list[tuple[str, Any, int, float, float]] = [
    ("rectangle, 2 friction fingers", RECT, 2, 0.5, 0.2),
    ("plate with a hole, 2 fingers", PLATE, 2, 0.4, 0.25),
    ("triangle, 3 friction fingers", TRI, 3, 0.3, 0.15),
    ("square, 4 frictionless fingers", SQUARE, 4, 0.0, 0.1),
]


def edges_of(poly: Any) -> dict[str, Any]:
    if isinstance(poly, dict):
        holes = [np.asarray(h, float) for h in poly["holes"]]
        return _core.polygon_edges(np.asarray(poly["exterior"], float), None, holes or None)
    return _core.polygon_edges(np.asarray(poly, float), None, None)


def peer(
    ed: dict, lam: float, k: int, mu: float, delta: float, checkpoints: list[int], samples: int
) -> list[tuple[int, float, list[tuple[int, float]]]]:
    """(grasps drawn, seconds, best-scoring grasp) at each checkpoint of one seeded run."""
    rng = np.random.default_rng(0)
    p = ed["length"] / ed["length"].sum()
    best: tuple[float, list[tuple[int, float]]] = (-1.0, [])
    out = []
    t0 = time.perf_counter()
    for n in range(1, checkpoints[-1] + 1):
        contacts = [(int(rng.choice(len(p), p=p)), float(rng.uniform())) for _ in range(k)]
        score, _ = monte_carlo(ed, lam, contacts, mu, delta, None, samples, n)
        if score > best[0]:
            best = (score, contacts)
        if n in checkpoints:
            out.append((n, time.perf_counter() - t0, best[1]))
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-grasps", type=int, default=3200)
    ap.add_argument("--samples", type=int, default=25)
    args = ap.parse_args()
    checkpoints = [100]
    while checkpoints[-1] * 2 <= args.max_grasps:
        checkpoints.append(checkpoints[-1] * 2)
    print(f"machine: {describe()}")
    print(
        f"grasp2d {grasp2d.__version__}; tolerance 1e-3; peer: random grasps, "
        f"{args.samples} Monte Carlo samples each, its best grasp's worst case certified\n"
    )
    print(
        "| outline | δ | grasp2d: certified worst Q (bound), s | peer grasps | peer s "
        "| peer's grasp: certified worst Q | grasp2d / peer worst Q | peer s / grasp2d s |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name, poly, k, mu, delta in CASES:
        t0 = time.perf_counter()
        a = grasp2d.synthesize(poly, fingers=k, mu=mu, uncertainty={"contact": delta})
        ours = time.perf_counter() - t0
        lam = a["lambda"]
        ed = edges_of(poly)
        for n, theirs, contacts in peer(ed, lam, k, mu, delta, checkpoints, args.samples):
            c = grasp2d.check(
                polygon=poly, mu=mu, contacts=contacts, lambda_=lam, uncertainty={"contact": delta}
            )
            pw = c.robust["quality_lower"]
            ratio = f"{a.quality / pw:.3f}" if pw > 0 else "inf"
            print(
                f"| {name} | {delta} | {a.quality:.6f} ({a.upper_bound:.6f}), {ours:.3f} "
                f"| {n} | {theirs:.2f} | {pw:.6f} | {ratio} | {theirs / ours:.0f} |"
            )


if __name__ == "__main__":
    main()
