"""Benchmark: grasp2d.check_batch against scipy's ConvexHull per grasp, the peer a user writes.

The peer: for each grasp, ``scipy.spatial.ConvexHull(w)`` (qhull), the facet offsets of its
``equations`` and "origin strictly inside" as every offset positive; Q is the smallest offset.
Both run on the same random grasps (k = 4, 8, 16 wrenches, about half force-closure) in one run;
the answers are asserted equal (the decision exactly, except on grasps where qhull's own
tolerance decides — none on these grasps — and Q to 1e-9 relative), then the script prints
both times per grasp, their ratio and the machine. Not a test: run it by hand,

    .venv/bin/python bench/check_batch.py [--n 100000] [--peer-n 2000] [--repeat 3]

(the peer runs on the first --peer-n grasps and its time is per grasp). Each side is timed
--repeat times, alternating, and its median is reported: one call of 20 000 grasps lasts about
10 ms, and a single timing of it on a shared machine moved by up to 2×.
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


def grasps(n: int, k: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    w = rng.uniform(-1.0, 1.0, size=(n, k, 3))
    w[:, :, :2] += rng.uniform(-0.5, 0.5, size=(n, 1, 2))
    return w


def peer(w: np.ndarray) -> tuple[bool, float]:
    """scipy: hull, facet distances, origin-inside test."""
    offsets = -ConvexHull(w).equations[:, 3]
    inside = bool((offsets > 0).all())
    return inside, float(offsets.min()) if inside else 0.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100000, help="grasps for check_batch")
    parser.add_argument("--peer-n", type=int, default=2000, help="grasps for the scipy peer")
    parser.add_argument("--repeat", type=int, default=3, help="timings of each side (median)")
    args = parser.parse_args()
    print(f"machine: {cpu_name()}, {os.cpu_count()} logical cores, Python {sys.version.split()[0]}")
    print(f"{'k':>3} {'grasp2d µs/grasp':>17} {'scipy µs/grasp':>15} {'ratio':>7} {'fc':>6}")
    worst = float("inf")
    for k in (4, 8, 16):
        w = grasps(args.n, k, seed=k)
        grasp2d.check_batch(w[:100])  # warm up the thread pool
        m = min(args.peer_n, args.n)
        ours_t, theirs_t = [], []
        for _ in range(max(args.repeat, 1)):
            t0 = time.perf_counter()
            out = grasp2d.check_batch(w)
            ours_t.append((time.perf_counter() - t0) / args.n)
            t0 = time.perf_counter()
            answers = [peer(g) for g in w[:m]]
            theirs_t.append((time.perf_counter() - t0) / m)
        ours, theirs = float(np.median(ours_t)), float(np.median(theirs_t))
        for i, (fc, q) in enumerate(answers):
            assert out["force_closure"][i] == fc, (k, i)
            assert abs(out["quality"][i] - q) <= 1e-9 * max(q, 1e-300), (k, i, q)
        ratio = theirs / ours
        worst = min(worst, ratio)
        share = float(np.mean(out["force_closure"]))
        print(f"{k:>3} {ours * 1e6:>17.2f} {theirs * 1e6:>15.2f} {ratio:>6.0f}x {share:>6.2f}")
    print(f"same answers on every compared grasp; smallest ratio {worst:.0f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
