"""Benchmark: the certified worst case (``check`` with ``"uncertainty"``) against Dex-Net-style
Monte Carlo at 25 and 1000 samples.

The peer a user writes: draw perturbed grasps uniformly from the same set (each contact moved
along its ring by a uniform arc length in [-δ, δ], μ uniform in [lo, hi]), build the primitive
wrenches with numpy (exact convention, λ = 1/r_max as grasp2d's default), and take Q from
scipy's ConvexHull (the least facet distance when the origin is inside). Its estimate of the
worst case is the least sampled Q; Dex-Net's robust Ferrari-Canny metric is the mean. The
error of the sampled worst case is reported against the certified value (quality_upper, with
quality_lower proved within the tolerance): it is never negative (a sample is a grasp of the
set), and it shows how far 25 or 1000 samples stay above the true worst. grasp2d's own seeded
sampler (``"probability"``) is timed beside it.

Pose (``"pose": [dx, dy, dθ]``, Dex-Net's object pose): the proved bound of the pose search
against the Monte Carlo a user writes: uniform poses of the box, each finger's approach line
(the nominal contact's inward normal, starting as grasp2d's model starts it) moved by the
inverse pose and cast against the polygon's edges with numpy, the first entry's normal, Q from
scipy. The error of its least sampled Q is against the search's quality_upper (a pose of the
box; the proved quality_lower is shown beside it). Times: median of --rounds runs. Not a test:

    .venv/bin/python bench/robust.py [--rounds 5]
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

import numpy as np
from scipy.spatial import ConvexHull, QhullError

import grasp2d
from grasp2d import _core
from machine import describe

PLATE = {
    "exterior": [[0, 0], [3, -0.4], [4.2, 1], [3.6, 3], [1, 3.4], [-0.6, 1.5]],
    "holes": [[[1.2, 1.0], [2.2, 1.0], [2.2, 2.0], [1.2, 2.0]]],
}
RECT = {"exterior": [[0, 0], [2, 0], [2, 1], [0, 1]], "holes": []}
STAR = {
    "exterior": [
        [
            np.cos(2 * np.pi * i / 12) * (1.0 if i % 2 == 0 else 0.6),
            np.sin(2 * np.pi * i / 12) * (1.0 if i % 2 == 0 else 0.6),
        ]
        for i in range(12)
    ],
    "holes": [],
}

CASES: list[tuple[str, dict[str, Any], float, list[tuple[int, float]], float, Any]] = [
    ("rectangle, 3 friction fingers", RECT, 0.5, [(0, 0.3), (2, 0.6), (1, 0.5)], 0.05, [0.4, 0.6]),
    ("plate with hole, 3 fingers", PLATE, 0.5, [(0, 0.5), (3, 0.5), (7, 0.5)], 0.3, [0.4, 0.6]),
    ("star, 4 frictionless", STAR, 0.0, [(0, 0.5), (3, 0.4), (6, 0.5), (9, 0.6)], 0.05, None),
    ("rectangle, 2 friction fingers (pinch)", RECT, 0.4, [(0, 0.5), (2, 0.5)], 0.05, [0.3, 0.5]),
]


def edges_of(poly: dict[str, Any]) -> dict[str, Any]:
    holes = [np.asarray(h, float) for h in poly["holes"]]
    return _core.polygon_edges(np.asarray(poly["exterior"], float), None, holes or None)


def walk(ed: dict, edge: int, t: float, s: float) -> tuple[int, float]:
    idx = np.flatnonzero(ed["ring"] == ed["ring"][edge])
    lengths = ed["length"][idx]
    k = int(np.flatnonzero(idx == edge)[0])
    pos = (lengths[:k].sum() + t * lengths[k] + s) % lengths.sum()
    for j, length in enumerate(lengths):
        if pos <= length or j == len(lengths) - 1:
            return int(idx[j]), float(min(max(pos / length, 0.0), 1.0))
        pos -= length
    raise AssertionError


def q_scipy(w: np.ndarray) -> float:
    try:
        h = ConvexHull(w)
    except QhullError:
        return 0.0
    off = h.equations[:, 3]  # n·x + off <= 0 inside, |n| = 1
    return float(-off.max()) if np.all(off < 0) else 0.0


def monte_carlo(
    ed: dict[str, Any],
    lam: float,
    contacts: list[tuple[int, float]],
    mu: float,
    delta: float,
    mu_iv: Any,
    n: int,
    seed: int,
) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    com = ed["center_of_mass"]
    qs = []
    for _ in range(n):
        m = rng.uniform(*mu_iv) if mu_iv else mu
        phi = np.arctan(m)
        w = []
        for e, t in contacts:
            e2, t2 = walk(ed, e, t, rng.uniform(-delta, delta))
            p = ed["starts"][e2] + t2 * (ed["ends"][e2] - ed["starts"][e2])
            a = ed["alpha"][e2]
            for d in [a] if m == 0 else [a - phi, a + phi]:
                f = np.array([np.cos(d), np.sin(d)])
                tau = (p[0] - com[0]) * f[1] - (p[1] - com[1]) * f[0]
                w.append([f[0], f[1], lam * tau])
        qs.append(q_scipy(np.asarray(w)))
    return min(qs), float(np.mean(qs))


def timed(rounds: int, fn: Any, *args: Any, **kw: Any) -> tuple[float, Any]:
    times, out = [], None
    for _ in range(rounds):
        t0 = time.perf_counter()
        out = fn(*args, **kw)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def error(least: float, cert: float) -> str:
    """The sampled worst case's error relative to the certified one (never negative)."""
    if cert > 0:
        return f"{(least - cert) / cert:+.2%}"
    return "0" if least == 0 else "inf"


def row(name: str, method: str, seconds: float, q: float, err: str, mean: str) -> None:
    print(f"| {name} | {method} | {seconds:.4f} | {q:.6f} | {err} | {mean} |")


SMALL = [0.02, 0.02, 0.02]
POSE_CASES: list[tuple[str, dict[str, Any], float, list[tuple[int, float]], list[float]]] = [
    ("rectangle, 3 friction fingers", RECT, 0.5, [(0, 0.3), (2, 0.6), (1, 0.5)], SMALL),
    ("plate with hole, 3 fingers", PLATE, 0.5, [(0, 0.5), (3, 0.5), (7, 0.5)], [0.05, 0.05, 0.02]),
    ("star, 4 frictionless", STAR, 0.0, [(0, 0.5), (3, 0.4), (6, 0.5), (9, 0.6)], SMALL),
]


def first_entry(ed: dict[str, Any], o: np.ndarray, d: np.ndarray, s_min: float) -> Any:
    """(s, edge) of the first entry of o + s·d (s > s_min) into the material, or None."""
    a, b = ed["starts"], ed["ends"]
    n = np.stack([np.cos(ed["alpha"]), np.sin(ed["alpha"])], axis=1)
    ab = b - a
    den = d[0] * ab[:, 1] - d[1] * ab[:, 0]
    ao = a - o
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (ao[:, 0] * ab[:, 1] - ao[:, 1] * ab[:, 0]) / den
        u = (ao[:, 0] * d[1] - ao[:, 1] * d[0]) / den
    ok = (n @ d > 0) & (den != 0) & (s > s_min) & (u >= 0) & (u <= 1)
    if not ok.any():
        return None
    k = int(np.flatnonzero(ok)[np.argmin(s[ok])])
    return float(s[k]), k


def pose_monte_carlo(
    ed: dict[str, Any],
    extent: float,
    lam: float,
    contacts: list[tuple[int, float]],
    mu: float,
    half: list[float],
    n: int,
    seed: int,
) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    com = np.asarray(ed["center_of_mass"])
    far = 2 * extent
    lines = []
    for e, t in contacts:
        p = ed["starts"][e] + t * (ed["ends"][e] - ed["starts"][e])
        nrm = np.array([np.cos(ed["alpha"][e]), np.sin(ed["alpha"][e])])
        hit = first_entry(ed, p, -nrm, 1e-12 * far)
        free = hit[0] if hit else np.inf
        dd = far if free > far else 0.5 * free
        lines.append((p - dd * nrm, nrm))
    phi = np.arctan(mu)
    qs = []
    for _ in range(n):
        dx, dy, th = (rng.uniform(-h, h) for h in half)
        rot = np.array([[np.cos(-th), -np.sin(-th)], [np.sin(-th), np.cos(-th)]])
        w: list[list[float]] = []
        for o, d in lines:
            hit = first_entry(ed, rot @ (o - com - [dx, dy]) + com, rot @ d, 0.0)
            if hit is None:
                w = []
                break
            s, k = hit
            pt = rot @ (o - com - [dx, dy]) + com + s * (rot @ d)
            a = ed["alpha"][k]
            for ang in [a] if mu == 0 else [a - phi, a + phi]:
                f = np.array([np.cos(ang), np.sin(ang)])
                tau = (pt[0] - com[0]) * f[1] - (pt[1] - com[1]) * f[0]
                w.append([f[0], f[1], lam * tau])
        qs.append(q_scipy(np.asarray(w)) if w else 0.0)
    return min(qs), float(np.mean(qs))


def pose_rows(rounds: int) -> None:
    print(
        "\n| grasp, pose box | method | seconds | worst Q (or least sampled) "
        "| error vs found worst | mean Q |"
    )
    print("|---|---|---|---|---|---|")
    for name, poly, mu, contacts, half in POSE_CASES:
        polygon: Any = poly if poly["holes"] else poly["exterior"]
        kw = {"polygon": polygon, "mu": mu, "contacts": contacts}
        label = f"{name}, ±{half}"
        for tol in (1e-2, 1e-3):
            unc = {"pose": half, "pose_samples": 25, "tolerance": tol}
            t, a = timed(rounds, grasp2d.check, uncertainty=unc, **kw)
            r = a.robust["pose"]
            up = r["quality_upper"]
            gap = (up - r["quality_lower"]) / up if up > 0 else 0.0
            method = (
                f"proved (tol {tol:g}): lower {r['quality_lower']:.6f}, gap {gap:.2%}, "
                f"{r['boxes']} boxes, {r['stop']}"
            )
            row(label, method, t, up, "0", "")
        ed = edges_of(poly)
        ext = np.asarray(poly["exterior"], float)
        extent = float((ext.max(axis=0) - ext.min(axis=0)).max())
        lam = float(a["lambda"])
        for n in (25, 1000):
            tm, (least, mean) = timed(
                rounds, pose_monte_carlo, ed, extent, lam, contacts, mu, half, n, 0
            )
            method = f"Monte Carlo {n} poses (numpy rays + scipy ConvexHull)"
            row(label, method, tm, least, error(least, up), f"{mean:.6f}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    print(f"machine: {describe()}")
    print(f"grasp2d {grasp2d.__version__}; tolerance 1e-3; uniform samples of the same set\n")
    print("| grasp | method | seconds | worst Q (or least sampled) | error vs certified | mean Q |")
    print("|---|---|---|---|---|---|")
    for name, poly, mu, contacts, delta, mu_iv in CASES:
        unc: dict[str, Any] = {"contact": delta}
        if mu_iv:
            unc["mu"] = mu_iv
        polygon: Any = poly if poly["holes"] else poly["exterior"]
        kw = {"polygon": polygon, "mu": mu, "contacts": contacts}
        t, a = timed(args.rounds, grasp2d.check, uncertainty=unc, **kw)
        r = a.robust
        cert = r["quality_upper"]
        method = f"certified (lower {r['quality_lower']:.6f}, {r['boxes']} boxes)"
        row(name, method, t, cert, "0", "")
        ed = edges_of(poly)
        lam = float(a["lambda"])
        for n in (25, 1000):
            tm, (least, mean) = timed(
                args.rounds, monte_carlo, ed, lam, contacts, mu, delta, mu_iv, n, 0
            )
            method = f"Monte Carlo {n} (numpy + scipy ConvexHull)"
            row(name, method, tm, least, error(least, cert), f"{mean:.6f}")
            up = dict(unc, probability={"samples": n, "seed": 0})
            tg, b = timed(args.rounds, grasp2d.check, uncertainty=up, **kw)
            p = b.robust["probability"]
            m = p["mean_quality"]
            half = m["interval"][1] - m["value"]
            method = f"grasp2d sampler {n} (+ the certified search)"
            row(
                name,
                method,
                tg,
                p["min_quality"],
                error(p["min_quality"], cert),
                f"{m['value']:.6f} ±{half:.3f}",
            )
    pose_rows(args.rounds)


if __name__ == "__main__":
    main()
