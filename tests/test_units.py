"""Issue 10, units: with the default ``lambda="auto"`` (λ = 1/r_max) the answers of the Python
API do not depend on the unit of length, nor on rotating and moving the object with its
contacts. Random star-shaped polygons (fixed seed), scaled by 10^k (k = −3..3), rotated and
translated; Q, the optimal t and the contact points compared with the unmoved object's, and Q
checked against scipy's hull with λ computed here (tests/baseline.py)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

import baseline
import grasp2d


def star(rng: np.random.Generator) -> np.ndarray:
    n = int(rng.integers(4, 14))
    a = 2 * np.pi * (np.arange(n) + rng.uniform(-0.3, 0.3, n)) / n
    r = rng.uniform(0.4, 1.0, n)
    return np.column_stack([r * np.cos(a), r * np.sin(a)]) + rng.uniform(-1, 1, 2)


def moved(p: np.ndarray, s: float, theta: float, d: np.ndarray) -> np.ndarray:
    rot = np.array([[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]])
    return s * (np.asarray(p, dtype=float) @ rot.T) + d


def on_edge(v: np.ndarray, e: int, t: float) -> np.ndarray:
    return v[e] + t * (v[(e + 1) % len(v)] - v[e])


def r_max(v: np.ndarray) -> float:
    x, y = v[:, 0], v[:, 1]
    w = x * np.roll(y, -1) - np.roll(x, -1) * y
    c = np.array([((x + np.roll(x, -1)) * w).sum(), ((y + np.roll(y, -1)) * w).sum()])
    c /= 3 * w.sum()
    return float(np.max(np.hypot(*(v - c).T)))


def contact_wrenches(v: np.ndarray, contacts) -> tuple[list[float], list[float]]:
    """Direction α of the inward normal and torque τ about the centroid of each (edge, t)."""
    x, y = v[:, 0], v[:, 1]
    w = x * np.roll(y, -1) - np.roll(x, -1) * y
    c = np.array([((x + np.roll(x, -1)) * w).sum(), ((y + np.roll(y, -1)) * w).sum()])
    c /= 3 * w.sum()
    ccw = w.sum() > 0
    alpha, tau = [], []
    for e, t in contacts:
        d = v[(e + 1) % len(v)] - v[e]
        n = np.array([-d[1], d[0]] if ccw else [d[1], -d[0]]) / np.hypot(*d)
        r = on_edge(v, e, t) - c
        alpha.append(math.atan2(n[1], n[0]))
        tau.append(float(r[0] * n[1] - r[1] * n[0]))
    return alpha, tau


def test_fourth_finger_and_check_do_not_depend_on_the_unit():
    rng = np.random.default_rng(10)
    feasible = 0
    for _ in range(60):
        v = star(rng)
        n = len(v)
        fingers = [(int(rng.integers(n)), float(rng.uniform(0.05, 0.95))) for _ in range(3)]
        fourth = int(rng.integers(n))
        try:
            base = grasp2d.fourth_finger(polygon=v, fingers=fingers, fourth_edge=fourth)
        except grasp2d.Grasp2dError:
            continue
        assert base["lambda"] == pytest.approx(1 / r_max(v), rel=1e-12)
        if not base.feasible:
            continue
        feasible += 1
        four = [*fingers, (fourth, base.t)]
        c0 = grasp2d.check(polygon=v, contacts=four)
        # Q of the same four contacts from scipy's hull with λ = 1/r_max computed here.
        alpha, tau = contact_wrenches(v, four)
        expected = baseline.quality(alpha, tau, 1 / r_max(v))
        assert c0.quality == pytest.approx(expected, rel=1e-9, abs=1e-12)
        for k in range(-3, 4):
            s = 10.0**k
            theta = float(rng.uniform(0, 2 * np.pi))
            d = s * rng.uniform(-5, 5, 2)
            mv = moved(v, s, theta, d)
            points = [moved(on_edge(v, e, t), s, theta, d).tolist() for e, t in fingers]
            a = grasp2d.fourth_finger(
                polygon=mv, fingers=[{"point": p} for p in points], fourth_edge=fourth
            )
            assert a.feasible
            assert a.quality == pytest.approx(base.quality, rel=1e-9)
            assert a.t == pytest.approx(base.t, abs=1e-9)
            assert np.allclose(a.point, moved(base.point, s, theta, d), rtol=0, atol=1e-9 * s)
            assert [(f.edge, f.t) for f in a.fingers] == [
                (e, pytest.approx(t, abs=1e-9)) for e, t in fingers
            ]
            c = grasp2d.check(polygon=mv, contacts=four)
            assert c.quality == pytest.approx(c0.quality, rel=1e-9, abs=1e-15)
            assert c["lambda"] * r_max(mv) == pytest.approx(1.0, rel=1e-12)
    assert feasible >= 10


def test_lambda_one_still_follows_the_unit():
    # The papers' metric, explicitly: Q changes with the unit (the property above is not empty).
    v = grasp2d.paper_object()
    kw: dict[str, Any] = {
        "fingers": [(0, 0.5), (4, 0.5), (6, 0.4)],
        "fourth_edge": 5,
        "center_of_mass": (0, 0),
    }
    a = grasp2d.fourth_finger(polygon=v, lambda_=1, **kw)
    b = grasp2d.fourth_finger(polygon=v * 1000, lambda_=1, **kw)
    assert a.quality == pytest.approx(0.06356240120467184, rel=1e-12)
    assert a["lambda"] == 1.0 and b.quality != pytest.approx(a.quality, rel=1e-3)
    auto = grasp2d.fourth_finger(polygon=v, **kw)
    auto_mm = grasp2d.fourth_finger(polygon=v * 1000, **kw)
    assert auto.quality == pytest.approx(auto_mm.quality, rel=1e-12)
    assert auto["lambda"] == pytest.approx(1000 * auto_mm["lambda"], rel=1e-12)
    assert auto == grasp2d.fourth_finger(polygon=v, lambda_="auto", **kw)


def test_wrench_level_keeps_lambda_one_and_refuses_auto():
    r = grasp2d.fourth_finger(fingers=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)],
                              fourth=(4.112, -2.463, -0.160))
    assert r["lambda"] == 1.0 and round(r.quality, 4) == 0.1673
    with pytest.raises(grasp2d.Grasp2dError, match=r'^lambda: "auto" needs a polygon'):
        grasp2d.fourth_finger(fingers=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)],
                              fourth=(4.112, -2.463, -0.160), lambda_="auto")
    with pytest.raises(grasp2d.Grasp2dError, match=r'^lambda: must be a number or "auto"'):
        grasp2d.check(polygon=[[0, 0], [1, 0], [0, 1]], contacts=[(0, 0.5)], lambda_="mm")
    # regions: reported, and the regions are the same for every λ.
    sq = [[0, 0], [2, 0], [2, 1], [0, 1]]
    a = grasp2d.regions(polygon=sq, edges=[0, 2], mu=0.5)
    b = grasp2d.regions(polygon=sq, edges=[0, 2], mu=0.5, lambda_=1)
    assert a["lambda"] == pytest.approx(1 / math.hypot(1, 0.5)) and b["lambda"] == 1.0
    assert a.to_dict()["grasps"] == b.to_dict()["grasps"]


def test_regions_scale_with_the_unit():
    v = grasp2d.paper_object()
    a = grasp2d.regions(polygon=v, edges=[6, 5, 1], mu=0.3)
    for s in (1e-3, 1e3):
        b = grasp2d.regions(polygon=v * s, edges=[6, 5, 1], mu=0.3)
        assert b.best.min_length == pytest.approx(s * a.best.min_length, rel=1e-9)
        assert b["lambda"] == pytest.approx(a["lambda"] / s, rel=1e-12)
