"""The numerical baseline a user would write without grasp2d (scipy), a helper of the tests
(loaded by bench/fourth_finger_batch.py too).

Q of four frictionless wrenches ω_i = (cos α_i, sin α_i, λτ_i) is the distance from the origin
to the nearest face of their convex hull (0 unless the origin is strictly inside); the best
τ4 on an edge is found by a grid over the edge refined with a bounded scalar minimisation.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.spatial import ConvexHull, QhullError


def wrenches(alpha, tau, lam: float = 1.0) -> np.ndarray:
    alpha = np.asarray(alpha, dtype=float)
    return np.column_stack([np.cos(alpha), np.sin(alpha), lam * np.asarray(tau, dtype=float)])


def quality(alpha, tau, lam: float = 1.0) -> float:
    """Ferrari-Canny Q of the wrenches, via scipy.spatial.ConvexHull."""
    try:
        hull = ConvexHull(wrenches(alpha, tau, lam))
    except QhullError:  # flat: the origin cannot be strictly inside
        return 0.0
    # equations: n·x + d <= 0 inside, |n| = 1, so the origin's distance to a face is -d.
    dist = -hull.equations[:, -1]
    return float(dist.min()) if dist.min() > 0 else 0.0


def best_fourth(
    alpha4: np.ndarray, tau: np.ndarray, lo: float, hi: float, lam: float = 1.0, grid: int = 201
) -> tuple:
    """(τ4, Q) maximising Q over [lo, hi]: a grid, then minimize_scalar around the best point."""
    alpha = np.asarray(alpha4, dtype=float)
    ts = np.linspace(lo, hi, grid)

    def q(t: float) -> float:
        return quality(alpha, [*tau, t], lam)

    values = np.array([q(t) for t in ts])
    k = int(values.argmax())
    best_t, best_q = float(ts[k]), float(values[k])
    if best_q > 0:
        a, b = ts[max(k - 1, 0)], ts[min(k + 1, grid - 1)]
        res = minimize_scalar(
            lambda t: -q(t), bounds=(a, b), method="bounded", options={"xatol": 1e-10}
        )
        if -res.fun > best_q:
            best_t, best_q = float(res.x), float(-res.fun)
    return best_t, best_q
