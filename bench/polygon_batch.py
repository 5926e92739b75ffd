"""Benchmark: the polygon-level batches against the loops a user would otherwise write.

* ``check_polygon_batch`` (k frictionless contacts or k friction contacts given as (edge, t) on
  the papers' octagon) against a Python loop of ``grasp2d.check(polygon=…)`` and against the
  scipy peer: the contact wrenches built with numpy from the edges, then
  ``scipy.spatial.ConvexHull`` per grasp (as bench/check_batch.py);
* ``fourth_finger_polygon_batch`` against a Python loop of ``grasp2d.fourth_finger(polygon=…)``.

Same rows, same run; the answers are asserted equal (decisions exactly, Q to 1e-9). Prints the
times per row, the ratios and the machine. Not a test: run it by hand,

    .venv/bin/python bench/polygon_batch.py [--n 20000] [--loop-n 500]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
from scipy.spatial import ConvexHull

import grasp2d
from machine import cpu_name

OBJECT = grasp2d.paper_object()



def contacts(edge: np.ndarray, t: np.ndarray) -> list[tuple[int, float]]:
    return list(zip(edge.tolist(), t.tolist(), strict=True))


def scipy_peer(edge: np.ndarray, t: np.ndarray) -> list[tuple[bool, float]]:
    """Frictionless wrenches (cos α, sin α, τ) from the edges with numpy, qhull per grasp."""
    geo = grasp2d._core.polygon_edges(OBJECT)
    alpha = geo["alpha"][edge]
    tau = geo["tau_start"][edge] + t * (geo["tau_end"][edge] - geo["tau_start"][edge])
    w = np.stack([np.cos(alpha), np.sin(alpha), tau], axis=-1)
    out = []
    for g in w:
        try:
            offsets = -ConvexHull(g).equations[:, 3]
        except Exception:  # flat sets: qhull refuses them (never force closure)
            out.append((False, 0.0))
            continue
        inside = bool((offsets > 0).all())
        out.append((inside, float(offsets.min()) if inside else 0.0))
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=20000, help="rows for the batches")
    parser.add_argument("--loop-n", type=int, default=500, help="rows for the Python loops")
    args = parser.parse_args()
    n, m = args.n, min(args.loop_n, args.n)
    rng = np.random.default_rng(11)
    print(f"machine: {cpu_name()}, {os.cpu_count()} logical cores, Python {sys.version.split()[0]}")
    head = ("problem", "batch µs", "loop µs", "ratio", "scipy µs", "ratio")
    print(f"{head[0]:<28} " + " ".join(f"{h:>9}" if "µs" in h else f"{h:>7}" for h in head[1:]))
    for k, mu in ((4, 0.0), (8, 0.0), (4, 0.5)):
        edge = rng.integers(0, 8, size=(n, k))
        t = rng.uniform(0, 1, size=(n, k))
        grasp2d.check_polygon_batch(OBJECT, edge[:100], t[:100], mu=mu)
        t0 = time.perf_counter()
        out = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=mu)
        ours = (time.perf_counter() - t0) / n
        t0 = time.perf_counter()
        loop = [
            grasp2d.check(polygon=OBJECT, contacts=contacts(edge[i], t[i]), mu=mu)
            for i in range(m)
        ]
        theirs = (time.perf_counter() - t0) / m
        for i, a in enumerate(loop):
            assert out["force_closure"][i] == a.force_closure, i
            assert abs(out["quality"][i] - a.quality) <= 1e-9 * max(a.quality, 1e-300), i
        scipy_text = ""
        if mu == 0.0:
            t0 = time.perf_counter()
            peer = scipy_peer(edge[:m], t[:m])
            sp = (time.perf_counter() - t0) / m
            for i, (fc, q) in enumerate(peer):
                assert out["force_closure"][i] == fc, i
                assert abs(out["quality"][i] - q) <= 1e-9 * max(q, 1e-300), i
            scipy_text = f"{sp * 1e6:>9.2f} {sp / ours:>6.0f}x"
        name = f"check k={k} mu={mu}"
        times = f"{ours * 1e6:>9.2f} {theirs * 1e6:>9.1f} {theirs / ours:>6.0f}x"
        print(f"{name:<28} {times} {scipy_text}")
    edge = np.array([rng.choice(8, size=3, replace=False) for _ in range(n)])
    t = rng.uniform(0.05, 0.95, size=(n, 3))
    fourth = rng.integers(0, 8, size=n)
    t0 = time.perf_counter()
    b = grasp2d.fourth_finger_polygon_batch(OBJECT, edge, t, fourth_edge=fourth)
    ours = (time.perf_counter() - t0) / n
    t0 = time.perf_counter()
    answers: list[grasp2d.Answer | None] = []
    for i in range(m):
        try:
            answers.append(
                grasp2d.fourth_finger(
                    polygon=OBJECT,
                    fingers=list(zip(edge[i].tolist(), t[i], strict=True)),
                    fourth_edge=int(fourth[i]),
                )
            )
        except grasp2d.Grasp2dError:
            answers.append(None)
    theirs = (time.perf_counter() - t0) / m
    for i, ans in enumerate(answers):
        if ans is None:
            assert b.status[i] == 2, i
        else:
            assert b.feasible[i] == ans.feasible, i
            assert abs(b.quality[i] - ans.quality) <= 1e-9 * max(ans.quality, 1e-300), i
    name = "fourth finger"
    print(f"{name:<28} {ours * 1e6:>9.2f} {theirs * 1e6:>9.1f} {theirs / ours:>6.0f}x")
    print("same answers on every compared row")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
