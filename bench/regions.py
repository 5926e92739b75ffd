"""Benchmark: grasp2d.regions against scipy's HiGHS MILP on paper 001's big-M formulation.

The peer a user writes: paper 001's own formulation (eq. 24-29) of one non-redundant grasp's
maximal independent regions, max L over the box [lo_q, hi_q] of the contacts it involves with
the If-Then constraints on all 2^m vertices encoded with big-M and two binaries (z_A: δ ≥ 0 and
ε ≤ 0 everywhere, z_B: the other branch), solved by ``scipy.optimize.milp`` (HiGHS), one MILP per
grasp; the grasps and their δ, ε are grasp2d's own (the answer lists them). This is the same
formulation as the Rust bench's microlp MILP (crates/grasp2d/benches/regions.rs, also
``grasp2d::regions::milp``), with the same problems: the paper's example and N = 8, 12, 20
frictionless contacts from the same xorshift generator.

grasp2d's side is the whole ``grasp2d.regions`` call from Python (the document in, the
decomposition, every grasp's box and growth, the answer parsed back), and the same document
through ``grasp2d._core.run`` (the answer's JSON text, not parsed: at N = 20 the answer lists
2805 grasps, megabytes of JSON, and its writing and parsing cost more than the solve; the Rust
bench times the solve alone). HiGHS's side only the
MILPs of the grasps grasp2d answers (those with a box, all of them on these problems), without
the decomposition or the growth: a comparison that favours the peer. Both report the best L,
asserted equal to 1e-6. Times are the fastest of --rounds interleaved rounds. Not a test: run

    .venv/bin/python bench/regions.py [--rounds 3]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy
from scipy.optimize import Bounds, LinearConstraint, milp

import grasp2d
from grasp2d import _core
from machine import cpu_name

MASK = (1 << 64) - 1

PAPER = {
    "mu": 0.3,
    "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278},
    ],
}



def frictionless(n: int) -> dict[str, Any]:
    """The Rust bench's `frictionless(n)`: the same xorshift, the same contacts."""
    s = 0x9E3779B97F4A7C15 ^ n

    def nxt() -> float:
        nonlocal s
        s ^= (s << 13) & MASK
        s ^= s >> 7
        s ^= (s << 17) & MASK
        return (s >> 11) / float(1 << 53)

    contacts = []
    for k in range(n):
        theta = 2.0 * math.pi * (k + 0.8 * nxt()) / n
        lo = -1.0 + nxt()
        contacts.append({"theta": theta, "tau_min": lo, "tau_max": lo + 0.5 + nxt()})
    return {"contacts": contacts}


def big_m_milp(ranges: list[list[float]], delta: dict[str, Any], epsilon: dict[str, Any]) -> float:
    """Paper 001's eq. 24-29 for one grasp, by HiGHS: max L, or 0 when infeasible."""
    coef_d, coef_e = np.array(delta["coef"]), np.array(epsilon["coef"])
    involved = [q for q in range(len(ranges)) if coef_d[q] != 0.0 or coef_e[q] != 0.0]
    m = len(involved)
    r = np.array([ranges[q] for q in involved])
    # Rows scaled to unit largest coefficient, as the Rust MILP's.
    rows = []
    for f, coef in ((delta, coef_d), (epsilon, coef_e)):
        c = coef[involved]
        big = np.abs(c).max()
        rows.append((c / big, f["constant"] / big))
    bound = max(abs(k) + float(np.sum(np.abs(c) * np.abs(r).max(axis=1))) for c, k in rows)
    big_m = 1.0 + 2.0 * bound
    # Variables: L, lo[0..m], hi[0..m], zA, zB.
    nv = 1 + 2 * m + 2
    za, zb = nv - 2, nv - 1
    a_rows: list[np.ndarray] = []
    lb: list[float] = []
    ub: list[float] = []

    def add(row: np.ndarray, low: float, high: float) -> None:
        a_rows.append(row)
        lb.append(low)
        ub.append(high)

    positive = [r[q, 1] > r[q, 0] for q in range(m)]
    for q in range(m):
        row = np.zeros(nv)
        row[1 + m + q], row[1 + q] = 1.0, -1.0
        add(row, 0.0, np.inf)  # hi ≥ lo
        if positive[q]:
            row = row.copy()
            row[0] = -1.0
            add(row, 0.0, np.inf)  # hi − lo ≥ L
    for v in range(1 << m):
        for (c, k), s_v in ((rows[0], (1.0, -1.0)), (rows[1], (-1.0, 1.0))):
            # value at vertex v: k + Σ c_q·(bit q ? hi_q : lo_q)
            base = np.zeros(nv)
            for q in range(m):
                base[(1 + m + q) if v >> q & 1 else (1 + q)] = c[q]
            for z, sign_ok in ((za, s_v[0]), (zb, s_v[1])):
                # If-Then (eq. 24-27): the antecedent forbidden when z = 1 ...
                row = sign_ok * base.copy()
                row[z] = big_m
                add(row, -np.inf, big_m - sign_ok * k)
                # ... and the consequent (eq. 29) enforced when z = 0.
                row = -sign_ok * base.copy()
                row[z] = -big_m
                add(row, -np.inf, sign_ok * k)
    t_max = min((r[q, 1] - r[q, 0] for q in range(m) if positive[q]), default=0.0)
    low = np.concatenate(([0.0], r[:, 0], r[:, 0], [0.0, 0.0]))
    high = np.concatenate(([t_max], r[:, 1], r[:, 1], [1.0, 1.0]))
    cost = np.zeros(nv)
    cost[0] = -1.0
    integrality = np.zeros(nv)
    integrality[za] = integrality[zb] = 1
    res = milp(
        cost,
        constraints=LinearConstraint(np.array(a_rows), lb, ub),
        bounds=Bounds(low, high),
        integrality=integrality,
    )
    return float(res.x[0]) if res.success else 0.0


def fastest(rounds: int, fns: list[Callable[[], float]]) -> list[tuple[float, float]]:
    best: list[tuple[float, float]] = [(math.inf, 0.0)] * len(fns)
    for _ in range(rounds):
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            reps, value = 0, 0.0
            while reps < 1 or time.perf_counter() - t0 < 0.2:
                value = f()
                reps += 1
            t = (time.perf_counter() - t0) / reps
            if t < best[i][0]:
                best[i] = (t, value)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    print(
        f"machine: {cpu_name()}, {os.cpu_count()} logical cores, {platform.system()} "
        f"{platform.machine()}; grasp2d {grasp2d.__version__}, scipy {scipy.__version__} "
        f"(HiGHS); fastest of {args.rounds} interleaved rounds"
    )
    print()
    print(
        "| case | grasps | grasp2d.regions | _core.run (JSON text) | HiGHS big-M MILP, all grasps "
        "| HiGHS / grasp2d.regions | HiGHS / _core.run | best L (grasp2d) | best L (HiGHS) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for name, doc in [("paper", PAPER), *((f"N = {n}", frictionless(n)) for n in (8, 12, 20))]:
        answer = grasp2d.regions(**doc)
        ranges = [[c["tau_min"], c["tau_max"]] for c in doc["contacts"]]
        grasps = answer["grasps"]

        def ours(doc: dict[str, Any] = doc) -> float:
            return float(grasp2d.regions(**doc)["best"]["min_length"])

        def text(doc: dict[str, Any] = doc) -> float:
            return float(len(_core.run("regions", json.dumps(doc))))

        def peer(ranges: list[list[float]] = ranges, grasps: list[Any] = grasps) -> float:
            return max(big_m_milp(ranges, g["delta"], g["epsilon"]) for g in grasps)

        (t_ours, l_ours), (t_text, _), (t_peer, l_peer) = fastest(args.rounds, [ours, text, peer])
        assert abs(l_ours - l_peer) <= 1e-6, (name, l_ours, l_peer)
        print(
            f"| {name} | {len(grasps)} | {t_ours * 1e3:.3f} ms | {t_text * 1e3:.3f} ms | "
            f"{t_peer * 1e3:.1f} ms | {t_peer / t_ours:.0f}× | {t_peer / t_text:.0f}× | "
            f"{l_ours:.9f} | {l_peer:.9f} |"
        )


if __name__ == "__main__":
    main()
