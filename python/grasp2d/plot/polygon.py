"""The figure of ``grasp2d polygon``: the cleaned polygon with its edge numbers, inward
normals and centre of mass, legible for large outlines."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from grasp2d import _core
from grasp2d.plot._common import _get

#: At most this many edges are numbered; beyond it every k-th edge is (k the smallest that
#: keeps the count below), and the numbered edges are marked with a tick.
MAX_LABELS = 60


def label_step(n: int, most: int = MAX_LABELS) -> int:
    """Number every k-th edge of ``n``: k = 1 up to ``most`` edges, then ⌈n / most⌉."""
    return 1 if n <= most else math.ceil(n / most)


def _ring(r: np.ndarray) -> dict[str, Any]:
    """The core's geometry of one ring (area, edge lengths, orientation): the figures do no
    geometry of their own."""
    return _core.polygon_edges(np.ascontiguousarray(r, dtype=float))


#: A hole whose inradius-like width 2·area/perimeter is below this fraction of the object's
#: size cannot hold its edge numbers apart (three numbers in a small triangle overlap): they
#: go beside their edges in the material instead.
SMALL_HOLE = 0.08


def label_offset(length: float, hole: np.ndarray | None, size: float, gap: float) -> float:
    """Where an edge's number goes: its signed distance from the edge's middle along the
    inward normal. Negative, outside the material (beyond the exterior, inside a hole), at
    ``gap`` × ``size`` or less on a short edge (0.35 × ``length``) and, in a hole, at most
    0.6 of its width 2A/P, so that the numbers of one hole stay between their edges and its
    middle; positive (into the material, past the normal's tick: ``max(gap, 0.055)`` ×
    ``size``) for a hole narrower than
    :data:`SMALL_HOLE` × ``size``. ``hole`` is the ring of a hole edge, None on the exterior."""
    out = min(gap * size, 0.35 * length)
    if hole is None:
        return -out
    geo = _ring(hole)
    width = 2.0 * float(geo["area"]) / float(np.sum(geo["length"]))
    if width < SMALL_HOLE * size:
        return max(gap, 0.055) * size
    return -min(out, 0.6 * width)


def region_path(exterior: np.ndarray, holes: list[np.ndarray]) -> Path:
    """The region as one compound path, each hole run against the exterior's orientation so
    that it is left unfilled."""
    rings = [exterior]
    ccw = bool(_ring(exterior)["counter_clockwise"]) if holes else False
    for h in holes:
        same = bool(_ring(h)["counter_clockwise"]) == ccw
        rings.append(h[::-1] if same else h)
    return Path.make_compound_path(*(Path(np.vstack([r, r[:1]]), closed=True) for r in rings))


def polygon_figure(document: Mapping, answer: Any, title: str | None = None) -> Figure:
    """The polygon of a ``polygon`` answer: its edges, each numbered (every k-th one beyond
    :data:`MAX_LABELS` edges, see :func:`label_step`) beside its middle, outside, with a
    short inward normal; its vertices and centre of mass; holes left blank, their edges
    numbered inside the hole. An SVG file of it zooms."""
    v = np.asarray(_get(answer, "polygon"), dtype=float)
    holes = [np.asarray(h, dtype=float) for h in (_get(answer, "holes") or [])]
    edges = _get(answer, "edges")
    com = np.asarray(_get(answer, "center_of_mass"), dtype=float)
    n = len(edges)
    size = float(np.max(np.ptp(v, axis=0)))
    big = n > MAX_LABELS
    fig = Figure(figsize=(9, 8) if big else (7, 6))
    ax = fig.add_subplot()
    ax.add_patch(
        PathPatch(region_path(v, holes), facecolor="0.93", edgecolor="0.2", lw=0.8 if big else 1.2)
    )
    for r in [v, *holes]:
        ax.plot(r[:, 0], r[:, 1], "o", ms=1.5 if big else 3, color="0.25")
    ax.plot(*com, marker="+", color="k", ms=10, mew=1.5, ls="none")
    ax.annotate("CM", com, xytext=(5, -11), textcoords="offset points", fontsize=8)
    step = label_step(n)
    font = 8 if n <= MAX_LABELS // 2 else 6
    for e in edges[::step]:
        a, b = np.asarray(e["from"]), np.asarray(e["to"])
        normal = np.asarray(e["normal"])
        mid = (a + b) / 2
        ax.plot(*np.c_[mid, mid + 0.03 * size * normal], color="tab:blue", lw=0.8)
        # Outside the material, closer to a short edge; a small hole's beside it (label_offset).
        ring = int(e.get("ring", 0))
        offset = label_offset(
            float(e["length"]), holes[ring - 1] if ring else None, size, 0.035
        )
        ax.text(
            *(mid + offset * normal),
            str(e["index"]),
            ha="center",
            va="center",
            fontsize=font,
            color="0.15",
        )
    note = f", numbered in steps of {step}" if step > 1 else ""
    inputs = _get(answer, "input_vertices") + sum(
        len(m) for m in (_get(answer, "holes_vertex_map") or [])
    )
    ax.set_title(
        title
        or f"{n} edges (from {inputs} input vertices"
        + (f", {len(holes)} hole{'s' if len(holes) > 1 else ''}" if holes else "")
        + f"){note}; area {_get(answer, 'area'):.6g}",
        fontsize=10,
    )
    pad = 0.08 * size
    ax.set_xlim(v[:, 0].min() - pad, v[:, 0].max() + pad)
    ax.set_ylim(v[:, 1].min() - pad, v[:, 1].max() + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    return fig
