"""Synthesis against edge count (issue 20): seconds, arc nodes, boxes and peak memory of
grasp2d.synthesize on regular polygons, stars and blobs of 16 … 4096 edges and on outlines that
packages ship (DejaVu Sans glyphs through matplotlib's TextPath, scikit-image's horse mask
through grasp2d's image import), beside the sampling + Nelder–Mead peer of bench/synthesize.py.

Each synthesize runs in a fresh process (its peak RSS, `ru_maxrss`, is the search's plus the
interpreter's: the first line gives that floor). The peer samples 20 000 placements (4 000 with
friction), then Nelder–Mead from the best 20 (5); its Q is beside synthesize's, and the ratio is
its time over synthesize's, whose Q is certified at 10⁻³ unless marked. Margin 0, λ 1.

    .venv/bin/python bench/synthesize_scale.py [--quick] [--time-limit S]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from typing import Any

import numpy as np

import grasp2d
from machine import describe
from synthesize import Boundary, friction_search, sampling_nelder_mead

CHILD = r"""
import json, resource, sys, time
import grasp2d
doc = json.load(sys.stdin)
polygon = doc.pop("polygon")
t = time.perf_counter()
a = grasp2d.synthesize(polygon, **doc)
s = time.perf_counter() - t
rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"seconds": s, "quality": a.quality, "upper_bound": a.upper_bound,
    "certified": a.certified, "timed_out": a.timed_out, "box_limit": a.box_limit_reached,
    "stats": a.stats.to_dict(), "rss_mb": rss}))
"""


def regular(n: int) -> np.ndarray:
    a = 2 * np.pi * np.arange(n) / n
    return np.column_stack([np.cos(a), np.sin(a)])


def star(n: int, inner: float = 0.55) -> np.ndarray:
    a = 2 * np.pi * np.arange(n) / n
    r = np.where(np.arange(n) % 2 == 0, 1.0, inner)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def blob(n: int) -> np.ndarray:
    a = 2 * np.pi * np.arange(n) / n
    r = 1 + 0.25 * np.sin(3 * a) + 0.15 * np.cos(5 * a + 1)
    return np.column_stack([r * np.cos(a), r * np.sin(a)])


def glyph(ch: str, per_curve: int = 8):
    """A DejaVu Sans glyph as a polygon with holes (Bézier pieces sampled at `per_curve`)."""
    import shapely.geometry as sg
    from matplotlib.font_manager import FontProperties
    from matplotlib.path import Path
    from matplotlib.textpath import TextPath

    tp = TextPath((0, 0), ch, size=10, prop=FontProperties(family="DejaVu Sans"))
    rings: list[np.ndarray] = []
    cur: list = []
    segments: Any = tp.iter_bezier()
    for seg, code in segments:
        if code in (Path.MOVETO, Path.CLOSEPOLY):
            if len(cur) > 2:
                rings.append(np.array(cur))
            cur = [seg.control_points[0]] if code == Path.MOVETO else []
            continue
        steps = 1 if seg.degree == 1 else per_curve
        cur.extend(seg(np.linspace(0, 1, steps + 1)[1:]))
    if len(cur) > 2:
        rings.append(np.array(cur))
    polys = sorted((sg.Polygon(r).buffer(0) for r in rings), key=lambda p: -p.area)
    outer = polys[0]
    holes = [list(p.exterior.coords) for p in polys[1:] if outer.contains(p)]
    return grasp2d.load_polygon(sg.Polygon(outer.exterior.coords, holes))


def horse(folder: str):
    """scikit-image's horse mask, imported as a user would (an image file)."""
    from PIL import Image
    from skimage import data

    path = os.path.join(folder, "horse.png")
    Image.fromarray((data.horse() * 255).astype(np.uint8)).save(path)
    return grasp2d.load_polygon({"file": path, "invert": True})


def synthesize_in_child(polygon, rules: dict) -> dict:
    if hasattr(polygon, "vertices"):
        doc_polygon = {
            "exterior": polygon.vertices.tolist(),
            "holes": [h.tolist() for h in polygon.holes],
        }
    else:
        doc_polygon = np.asarray(polygon).tolist()
    r = subprocess.run(
        [sys.executable, "-c", CHILD],
        input=json.dumps({"polygon": doc_polygon, **rules}),
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(r.stdout)


def floor_rss() -> float:
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import resource, grasp2d; print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(r.stdout) / 1024


def peer(polygon, fingers: int, mu: float, rng) -> tuple[float, float]:
    v = polygon.vertices if hasattr(polygon, "vertices") else np.asarray(polygon)
    if hasattr(polygon, "holes") and len(polygon.holes):
        return float("nan"), 0.0  # the peer's Boundary walks one ring
    b = Boundary(np.asarray(v, dtype=float), 0.0)
    t = time.perf_counter()
    if mu == 0:
        q = sampling_nelder_mead(b, 20000, 20, rng)
    else:
        q = friction_search(b, fingers, mu, 4000, 5, rng)
    return q, time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="sizes 16-1024, no peer beyond 256")
    ap.add_argument("--time-limit", type=float, default=20.0)
    ap.add_argument("--no-peer", action="store_true")
    args = ap.parse_args()
    print(f"machine: {describe()}; load average {os.getloadavg()[0]:.2f}")
    print(f"grasp2d {grasp2d.__version__}; margin 0, λ 1, tolerance 1e-3, time limit "
          f"{args.time_limit:g} s; interpreter + grasp2d alone: {floor_rss():.0f} MB\n")
    sizes = [16, 64, 256, 1024] if args.quick else [16, 64, 256, 1024, 4096]
    cases: list[tuple[str, Any]] = []
    for n in sizes:
        cases += [(f"regular {n}", regular(n)), (f"star {n}", star(n)), (f"blob {n}", blob(n))]
    with tempfile.TemporaryDirectory() as folder:
        real = [("horse (skimage)", horse(folder))] + [
            (f"DejaVu '{c}'", glyph(c)) for c in "G&S"
        ]
    cases += real
    rng = np.random.default_rng(1)
    print("| outline | edges | fingers, μ | seconds | nodes | boxes | peak MB | Q | bound "
          "| certified | peer Q | peer s | peer time / ours |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, polygon in cases:
        if hasattr(polygon, "vertices"):
            edges = len(polygon.vertices) + sum(len(h) for h in polygon.holes)
        else:
            edges = len(polygon)
        for fingers, mu in ((4, 0.0), (3, 0.4)):
            a = synthesize_in_child(
                polygon,
                {"fingers": fingers, "mu": mu, "lambda_": 1.0, "time_limit": args.time_limit},
            )
            s = a["stats"]
            mark = "yes" if a["certified"] else ("time" if a["timed_out"] else "box limit")
            pq, pt = float("nan"), 0.0
            if not args.no_peer and not (args.quick and edges > 256):
                pq, pt = peer(polygon, fingers, mu, rng)
            # The ratio at an equal or better Q only (else the peer's Q is marked higher).
            if pt <= 0:
                ratio = "-"
            elif a["quality"] >= pq:
                ratio = f"{pt / a['seconds']:.1f}"
            else:
                ratio = "peer's Q higher"
            print(
                f"| {name} | {edges} | {fingers}, {mu:g} | {a['seconds']:.3f} | {s['nodes']} "
                f"| {s['boxes']} | {a['rss_mb']:.0f} | {a['quality']:.6f} "
                f"| {a['upper_bound']:.6f} | {mark} | {pq:.6f} | {pt:.2f} | {ratio} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
