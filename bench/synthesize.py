"""Benchmark: grasp2d.synthesize (certified to 1e-3) against the numerical search a user writes.

On a 30-edge star (outer radius 1, inner 0.55, λ = 1, margin 0.02, issue 9) and two more
outlines (a 20-edge cross-like gear and a 32-edge blob), in one run:

* grasp2d.synthesize(tolerance=1e-3): seconds, Q, the certified upper bound; and at
  tolerance 1e-4, so that its Q can be compared with a search that lands inside the 1e-3 gap
  (the summary lines: each search's time over synthesize's at the first of the two
  tolerances whose certified Q is at least the search's: "at an equal or better Q");
* "sampling + Nelder-Mead": uniform random 4-tuples of boundary points (arc length, the
  margin kept), Q of each by numpy (face distances of the tetrahedron), then scipy's
  Nelder-Mead on the best starts;
* "annealing": scipy.optimize.dual_annealing over the four arc-length positions.

Both numerical searches use the same vectorised Q; neither knows how far it is from the
optimum. synthesize's time is the median of 5 runs (the searches run once: they take
seconds). Then friction on the star (3 and 4 fingers, μ 0.3) against sampling + Nelder-Mead
with Q from scipy's ConvexHull of the primitive wrenches, and a scaling table of synthesize on
stars of 8, 16, 32 and 64 edges. Not a test:

    .venv/bin/python bench/synthesize.py [--samples 20000] [--starts 20] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import dual_annealing, minimize
from scipy.spatial import ConvexHull, QhullError

import grasp2d
from machine import describe


def star(edges: int, inner: float = 0.55) -> np.ndarray:
    k = np.arange(edges)
    r = np.where(k % 2 == 0, 1.0, inner)
    a = np.pi * k / (edges // 2)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def gear(teeth: int = 5) -> np.ndarray:
    """A cross-like outline of 4·teeth edges: square teeth on a disc, counter-clockwise."""
    pts = []
    for i in range(teeth):
        a0 = 2 * np.pi * i / teeth
        w = np.pi / teeth / 2
        for a, r in ((a0 - w, 0.6), (a0 - w * 0.6, 1.0), (a0 + w * 0.6, 1.0), (a0 + w, 0.6)):
            pts.append((r * np.cos(a), r * np.sin(a)))
    return np.array(pts)


def blob(edges: int = 32, seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    a = np.linspace(0, 2 * np.pi, edges, endpoint=False)
    c = rng.normal(0, 0.12, 4)
    r = 1 + c[0] * np.cos(2 * a) + c[1] * np.sin(3 * a) + c[2] * np.cos(5 * a) + c[3] * np.sin(a)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


class Boundary:
    """Arc-length parametrisation of the boundary with the margin cut off each edge end."""

    def __init__(self, v: np.ndarray, margin: float, lam: float = 1.0):
        n = len(v)
        a, b = v, np.roll(v, -1, axis=0)
        d = b - a
        length = np.hypot(d[:, 0], d[:, 1])
        area = np.sum(a[:, 0] * b[:, 1] - b[:, 0] * a[:, 1]) / 2
        cross = a[:, 0] * b[:, 1] - b[:, 0] * a[:, 1]
        c = np.array([np.sum((a[:, 0] + b[:, 0]) * cross), np.sum((a[:, 1] + b[:, 1]) * cross)])
        c /= 6 * area
        u = d / length[:, None]
        self.normal = np.column_stack([-u[:, 1], u[:, 0]]) * (1 if area > 0 else -1)
        usable = np.maximum(length - 2 * margin, 0)
        self.cum = np.concatenate([[0], np.cumsum(usable)])
        self.total = self.cum[-1]
        self.a, self.u, self.c, self.margin, self.lam, self.n = a, u, c, margin, lam, n

    def friction_wrenches(self, s: np.ndarray, mu: float) -> np.ndarray:
        """s (k,) arc positions → the 2k primitive wrenches (the cone's edges at ∓atan μ)."""
        s = np.mod(s, self.total)
        e = np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, self.n - 1)
        p = self.a[e] + self.u[e] * (self.margin + s - self.cum[e])[..., None]
        n = self.normal[e]
        out = []
        for phi in (-np.arctan(mu), np.arctan(mu)):
            c, sn = np.cos(phi), np.sin(phi)
            f = np.column_stack([n[:, 0] * c - n[:, 1] * sn, n[:, 0] * sn + n[:, 1] * c])
            r = p - self.c
            tau = r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]
            out.append(np.column_stack([f, self.lam * tau]))
        return np.concatenate(out)

    def wrenches(self, s: np.ndarray) -> np.ndarray:
        """s (..., 4) arc positions in [0, total) → wrenches (..., 4, 3)."""
        s = np.mod(s, self.total)
        e = np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, self.n - 1)
        p = self.a[e] + self.u[e] * (self.margin + s - self.cum[e])[..., None]
        f = self.normal[e]
        r = p - self.c
        tau = r[..., 0] * f[..., 1] - r[..., 1] * f[..., 0]
        return np.concatenate([f, (self.lam * tau)[..., None]], axis=-1)


FACES = [(1, 2, 3, 0), (0, 2, 3, 1), (0, 1, 3, 2), (0, 1, 2, 3)]


def quality(w: np.ndarray) -> np.ndarray:
    """Q of tetrahedra w (..., 4, 3): origin strictly inside, min face distance; else 0."""
    q = np.full(w.shape[:-2], np.inf)
    inside = np.ones(w.shape[:-2], bool)
    for i, j, k, o in FACES:
        n = np.cross(w[..., j, :] - w[..., i, :], w[..., k, :] - w[..., i, :])
        nn = np.linalg.norm(n, axis=-1)
        side_o = -np.einsum("...k,...k", n, w[..., i, :])
        side_v = np.einsum("...k,...k", n, w[..., o, :] - w[..., i, :])
        inside &= (side_o * side_v > 0) & (nn > 1e-14)
        q = np.minimum(q, np.abs(side_o) / np.where(nn > 0, nn, 1))
    return np.where(inside, q, 0.0)


def hull_quality(w: np.ndarray) -> float:
    """Q of any number of wrenches by scipy's ConvexHull: −max facet offset, 0 if not inside."""
    try:
        h = ConvexHull(w)
    except QhullError:
        return 0.0
    off = h.equations[:, 3]
    return float(-off.max()) if off.max() < 0 else 0.0


def friction_search(b: Boundary, fingers: int, mu: float, samples: int, starts: int, rng):
    s = rng.uniform(0, b.total, (samples, fingers))
    q = np.array([hull_quality(b.friction_wrenches(x, mu)) for x in s])
    best = float(q.max())
    for x0 in s[np.argsort(q)[-starts:]]:
        r = minimize(
            lambda x: -hull_quality(b.friction_wrenches(x, mu)),
            x0,
            method="Nelder-Mead",
            options={"xatol": 1e-7, "fatol": 1e-10, "maxiter": 2000},
        )
        best = max(best, -float(r.fun))
    return best


def sampling_nelder_mead(b: Boundary, samples: int, starts: int, rng) -> float:
    s = rng.uniform(0, b.total, (samples, 4))
    q = quality(b.wrenches(s))
    best = float(q.max())
    for x0 in s[np.argsort(q)[-starts:]]:
        r = minimize(
            lambda x: -float(quality(b.wrenches(x[None, :]))[0]),
            x0,
            method="Nelder-Mead",
            options={"xatol": 1e-7, "fatol": 1e-10, "maxiter": 4000},
        )
        best = max(best, -float(r.fun))
    return best


def annealing(b: Boundary, seed: int) -> float:
    r = dual_annealing(
        lambda x: -float(quality(b.wrenches(x[None, :]))[0]),
        [(0, b.total)] * 4,
        seed=seed,
        maxfun=40000,
    )
    return -float(r.fun)


def timed(f):
    t = time.perf_counter()
    v = f()
    return v, time.perf_counter() - t


def timed_median(f, runs: int = 5):
    results = [timed(f) for _ in range(runs)]
    return results[0][0], float(np.median([t for _, t in results]))



def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--samples", type=int, default=20000)
    ap.add_argument("--starts", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    margin = 0.02
    print(f"machine: {describe()}")
    print(f"grasp2d {grasp2d.__version__}; margin {margin}, λ 1, tolerance 1e-3\n")
    head = "| outline | edges | method | seconds | Q | Q / synthesize | time / synthesize |"
    print(head)
    print("|---|---|---|---|---|---|---|")
    summary: list[str] = []
    for name, v in (("star", star(30)), ("gear", gear(5)), ("blob", blob(32))):
        a, t_syn = timed_median(
            lambda v=v: grasp2d.synthesize(v.tolist(), margin=margin, lambda_=1.0)
        )
        q_syn = a.quality
        print(
            f"| {name} | {len(v)} | synthesize (certified {a.certified}, bound "
            f"{a.upper_bound:.6f}) | {t_syn:.3f} | {q_syn:.6f} | 1 | 1 |"
        )
        # The certificate allows a search to land inside the gap (Q up to 10⁻³ above); at
        # 10⁻⁴ synthesize's Q is compared again, so "an equal or better Q" is checked too.
        a4, t4 = timed_median(
            lambda v=v: grasp2d.synthesize(v.tolist(), margin=margin, lambda_=1.0, tolerance=1e-4)
        )
        print(
            f"| {name} | {len(v)} | synthesize, tolerance 1e-4 (certified {a4.certified}, bound "
            f"{a4.upper_bound:.6f}) | {t4:.3f} | {a4.quality:.6f} | {a4.quality / q_syn:.4f} | "
            f"{t4 / t_syn:.1f} |"
        )
        b = Boundary(v, margin)
        rng = np.random.default_rng(args.seed)
        for label, f in (
            (f"sampling {args.samples} + Nelder-Mead x{args.starts}",
             lambda b=b, rng=rng: sampling_nelder_mead(b, args.samples, args.starts, rng)),
            ("dual annealing (40000 evaluations)", lambda b=b: annealing(b, args.seed)),
        ):
            q, t = timed(f)
            print(f"| {name} | {len(v)} | {label} | {t:.3f} | {q:.6f} | "
                  f"{q / q_syn:.4f} | {t / t_syn:.1f} |")
            # Against the first tolerance whose certified Q is at least the search's.
            for tol, q_ours, t_ours in ((1e-3, q_syn, t_syn), (1e-4, a4.quality, t4)):
                if q_ours >= q:
                    summary.append(f"{name}: {label}: {t / t_ours:.0f}x the time of synthesize at "
                                   f"tolerance {tol:g}, whose Q {q_ours:.6f} >= {q:.6f}")
                    break
            else:
                summary.append(f"{name}: {label}: found Q {q:.6f}, above synthesize's at 1e-4")
    print()
    for line in summary:
        print(line)
    print("\nfriction on the star (μ 0.3): Q by scipy ConvexHull of the primitive wrenches\n")
    print(head)
    print("|---|---|---|---|---|---|---|")
    v = star(30)
    b = Boundary(v, margin)
    for fingers in (3, 4):
        a, t_syn = timed_median(
            lambda f=fingers: grasp2d.synthesize(v.tolist(), margin=margin, fingers=f, mu=0.3)
        )
        print(
            f"| star, {fingers} fingers | 30 | synthesize (certified {a.certified}, bound "
            f"{a.upper_bound:.6f}) | {t_syn:.3f} | {a.quality:.6f} | 1 | 1 |"
        )
        rng = np.random.default_rng(args.seed)
        q, t = timed(lambda f=fingers, rng=rng: friction_search(b, f, 0.3, 4000, 5, rng))
        print(
            f"| star, {fingers} fingers | 30 | sampling 4000 + Nelder-Mead x5 | {t:.3f} | "
            f"{q:.6f} | {q / a.quality:.4f} | {t / t_syn:.1f} |"
        )
    print("\nscaling (stars, inner radius 0.55):\n")
    print("| edges | edge sets | solved | boxes | seconds | Q | upper bound |")
    print("|---|---|---|---|---|---|---|")
    for n in (8, 16, 32, 64):
        a, t = timed(lambda n=n: grasp2d.synthesize(star(n).tolist(), margin=margin, lambda_=1.0))
        s = a.stats
        print(f"| {n} | {s['edge_sets']} | {s['solved']} | {s['boxes']} | {t:.3f} | "
              f"{a.quality:.6f} | {a.upper_bound:.6f} |")


if __name__ == "__main__":
    main()
