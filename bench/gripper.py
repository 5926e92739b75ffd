"""Benchmark: the certified parallel-jaw synthesis against a Dex-Net-style antipodal sampler.

Outlines that packages ship: glyphs of matplotlib's DejaVu Sans (TextPath, 1 unit tall,
holes kept: "e", "a", "R" have one), cleaned by grasp2d (Douglas–Peucker to at most 100
edges). The gripper opens to 0.8 of the glyph's larger side, friction μ 0.5, λ = 1/r_max.

* grasp2d.synthesize(gripper=…, tolerance=1e-3): the certified best jaw grasp; seconds
  (median of 3), Q, the upper bound; and at tolerance 1e-4, whose Q compares with a sampler
  that lands inside the 1e-3 gap.
* "antipodal sampler" (Dex-Net's way, written here with numpy, vectorised): a contact drawn
  uniformly by arc length on the exterior, a closing direction drawn uniformly in its
  friction cone, the line cast through the object: the jaws touch its extreme crossings
  (holes do not stop them); kept when the opening fits and both contacts are inside each
  other's cones (μ* < μ), Q of the four primitive wrenches (physical convention) in numpy.
  It runs until its best Q reaches grasp2d's certified Q at tolerance 1e-3 (or a budget of
  samples), and reports the samples and seconds it took: "at an equal or better Q".

Not a test:

    .venv/bin/python bench/gripper.py [--budget 2000000] [--seed 1]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from matplotlib.font_manager import FontProperties
from matplotlib.textpath import TextPath

import grasp2d
from machine import describe

GLYPHS = "GSe3aR&"
MU = 0.5
FACES = [(1, 2, 3, 0), (0, 2, 3, 1), (0, 1, 3, 2), (0, 1, 2, 3)]


def glyph(ch: str) -> grasp2d.CleanPolygon:
    """The glyph's outline, its largest ring the exterior and the rings inside it holes."""
    path = TextPath((0, 0), ch, size=1, prop=FontProperties(family="DejaVu Sans"))
    rings = [np.asarray(r, dtype=float)[:-1] for r in path.to_polygons()]
    rings = [r for r in rings if len(r) >= 3]

    def area(r: np.ndarray) -> float:
        x, y = r[:, 0], r[:, 1]
        return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))

    rings.sort(key=area, reverse=True)
    doc = {"exterior": rings[0].tolist(), "holes": [r.tolist() for r in rings[1:]]}
    tol = 0.0
    while True:
        p = grasp2d.load_polygon(doc, simplify=tol if tol > 0 else None)
        if len(p.vertices) + sum(len(h) for h in p.holes) <= 100:
            return p
        tol = 1e-3 if tol == 0 else 2 * tol


class Sampler:
    """The antipodal sampler's geometry: exterior edges, normals, torques, λ."""

    def __init__(self, p: grasp2d.CleanPolygon, lam: float, max_opening: float):
        v = np.asarray(p.vertices)
        self.a, self.b = v, np.roll(v, -1, axis=0)
        d = self.b - self.a
        self.length = np.linalg.norm(d, axis=1)
        self.cum = np.concatenate([[0.0], np.cumsum(self.length)])
        n = np.array([e.normal for e in p.edges[: len(v)]], dtype=float)
        self.normal = n / np.linalg.norm(n, axis=1)[:, None]
        self.c = np.asarray(p.center_of_mass)
        self.lam, self.max_opening = lam, max_opening
        self.phi = np.arctan(MU)

    def crossings(self, p: np.ndarray, u: np.ndarray):
        """The extreme crossings (s, edge) of the lines p + s·u with the exterior."""
        w = np.stack([-u[:, 1], u[:, 0]], axis=1)
        off = np.einsum("nk,nk->n", p, w)
        ha = self.a @ w.T - off  # (E, N)
        hb = self.b @ w.T - off
        cross = (ha <= 0) != (hb <= 0)
        t = np.where(cross, ha / np.where(cross, ha - hb, 1.0), 0.0)
        x = self.a[:, None, :] + t[..., None] * (self.b - self.a)[:, None, :]
        s = np.einsum("enk,nk->en", x, u)
        lo = np.where(cross, s, np.inf)
        hi = np.where(cross, s, -np.inf)
        e1, e2 = lo.argmin(axis=0), hi.argmax(axis=0)
        cols = np.arange(len(p))
        return x[e1, cols], e1, x[e2, cols], e2, hi[e2, cols] - lo[e1, cols]

    def wrenches(self, p1, e1, p2, e2):
        out = []
        for p, e in ((p1, e1), (p2, e2)):
            alpha = np.arctan2(self.normal[e, 1], self.normal[e, 0])
            for s in (-1.0, 1.0):
                a = alpha + s * self.phi
                f = np.stack([np.cos(a), np.sin(a)], axis=1)
                r = p - self.c
                tau = r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]
                out.append(np.concatenate([f, (self.lam * tau)[:, None]], axis=1))
        return np.stack(out, axis=1)

    def batch(self, n: int, rng) -> np.ndarray:
        """Q of n sampled jaw grasps (0 for the rejected)."""
        s = rng.uniform(0, self.cum[-1], n)
        e = np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, len(self.a) - 1)
        p = self.a[e] + (self.b[e] - self.a[e]) * ((s - self.cum[e]) / self.length[e])[:, None]
        ang = np.arctan2(self.normal[e, 1], self.normal[e, 0]) + rng.uniform(
            -self.phi, self.phi, n
        )
        u = np.stack([np.cos(ang), np.sin(ang)], axis=1)
        p1, e1, p2, e2, opening = self.crossings(p, u)
        d = p2 - p1
        dn = np.linalg.norm(d, axis=1)
        dn = np.where(dn > 0, dn, 1.0)
        d = d / dn[:, None]
        cos1 = np.einsum("nk,nk->n", self.normal[e1], d)
        cos2 = -np.einsum("nk,nk->n", self.normal[e2], d)
        ok = (opening <= self.max_opening) & (np.minimum(cos1, cos2) > np.cos(self.phi))
        q = np.zeros(n)
        if ok.any():
            q[ok] = quality(self.wrenches(p1[ok], e1[ok], p2[ok], e2[ok]))
        return q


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--budget", type=int, default=2_000_000, help="sampler's most samples")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    print(describe())
    print(f"jaw synthesis (mu {MU}, opening 0.8 x size) vs antipodal sampler, DejaVu Sans glyphs")
    print(
        f"{'glyph':>5} {'edges':>5} {'synth s':>8} {'Q (1e-3)':>9} {'bound':>9} {'Q (1e-4)':>9} "
        f"{'s (1e-4)':>8} | {'samples':>9} {'sampler s':>9} {'its Q':>9} {'ratio':>7}"
    )
    for ch in GLYPHS:
        p = glyph(ch)
        size = float(np.max(np.ptp(p.vertices, axis=0)))
        gripper = {"type": "parallel-jaw", "max_opening": 0.8 * size}
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            a = grasp2d.synthesize(p, mu=MU, gripper=gripper)
            times.append(time.perf_counter() - t0)
        t_synth = float(np.median(times))
        t0 = time.perf_counter()
        a4 = grasp2d.synthesize(p, mu=MU, gripper=gripper, tolerance=1e-4)
        t4 = time.perf_counter() - t0
        target = a.quality
        sampler = Sampler(p, a["lambda"], 0.8 * size)
        rng = np.random.default_rng(args.seed)
        best, n, t0 = 0.0, 0, time.perf_counter()
        while best < target and n < args.budget:
            best = max(best, float(sampler.batch(5000, rng).max()))
            n += 5000
        t_sample = time.perf_counter() - t0
        reached = best >= target
        ratio = f"{t_sample / t_synth:7.1f}" if reached else "  never"
        edges = len(p.vertices) + sum(len(h) for h in p.holes)
        print(
            f"{ch:>5} {edges:>5} {t_synth:8.3f} {a.quality:9.5f} {a.upper_bound:9.5f} "
            f"{a4.quality:9.5f} {t4:8.3f} | {n:>9} {t_sample:9.2f} {best:9.5f} {ratio}"
            + ("" if a.certified else "  (synthesize not certified)")
        )


if __name__ == "__main__":
    main()
