"""Figures of a robust ``check`` answer (issue 23, docs/robust.md): Q along each finger's
uncertainty interval (the others at their nominal points), against the certified worst case
over the whole set, and the worst grasp drawn on the object beside the nominal one, with each
contact's uncertainty set along the boundary."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from grasp2d.plot._common import COLORS, _fmt, _get
from grasp2d.plot._object import _edges, plot_object


def _ring_walk(edges: dict[str, Any], edge: int, t: float, s: float) -> tuple[int, float]:
    """The contact reached by moving arc length ``s`` (either sign) from ``t`` on ``edge``
    along its ring (modulo the perimeter)."""
    ring = edges["ring"]
    idx = np.flatnonzero(ring == ring[edge])
    lengths = edges["length"][idx]
    per = float(lengths.sum())
    k = int(np.flatnonzero(idx == edge)[0])
    pos = (float(lengths[:k].sum()) + t * float(lengths[k]) + s) % per
    for j, length in enumerate(lengths):
        if pos <= length or j == len(lengths) - 1:
            return int(idx[j]), float(min(max(pos / length, 0.0), 1.0))
        pos -= length
    raise AssertionError("unreachable")


def _point(edges: dict[str, Any], edge: int, t: float) -> np.ndarray:
    a, b = edges["starts"][edge], edges["ends"][edge]
    return np.asarray(a + t * (b - a))


def _radii(document: Mapping, k: int) -> list[float]:
    d = (document.get("uncertainty") or {}).get("contact", 0.0) or 0.0
    if isinstance(d, Sequence) and not isinstance(d, str):
        return [float(x) for x in d]
    return [float(d)] * k


def plot_robust_profiles(
    document: Mapping, answer: Any, ax: Axes | None = None, points: int = 81
) -> Axes:
    """Q of the grasp as each finger alone moves across its interval [−δ, δ] (arc length,
    others nominal, μ the document's), with the nominal Q and the certified worst case of the
    whole set (``robust.quality_lower``, every finger and μ moving at once) as lines."""
    from grasp2d.api import check

    robust = _get(answer, "robust")
    if robust is None:
        raise ValueError("robust: the answer has none (give the document an uncertainty)")
    polygon = document["polygon"]
    edges = _edges(polygon, document.get("center_of_mass"))
    nominal = [(int(c["edge"]), float(c["t"])) for c in _get(answer, "contacts")]
    radii = _radii(document, len(nominal))
    mu = document.get("mu")
    if ax is None:
        ax = Figure(figsize=(6.4, 4.2), layout="constrained").add_subplot()
    for i, ((e, t), d) in enumerate(zip(nominal, radii, strict=True)):
        if d <= 0:
            continue
        s = np.linspace(-d, d, points)
        q = []
        for si in s:
            moved = list(nominal)
            moved[i] = _ring_walk(edges, e, t, float(si))
            q.append(
                check(
                    polygon=polygon,
                    contacts=moved,
                    mu=mu,
                    center_of_mass=document.get("center_of_mass"),
                    lambda_=document.get("lambda"),
                    convention=document.get("convention"),
                ).quality
            )
        # Decreasing widths: curves that coincide (symmetric fingers) stay visible.
        lw = max(3.0 - 0.7 * i, 1.0)
        ax.plot(s, q, color=COLORS[i % len(COLORS)], lw=lw, label=f"finger {i + 1} moves")
    ax.axhline(_get(answer, "quality"), color="0.5", ls=":", lw=1.2, label="nominal Q")
    ax.axhline(
        robust["quality_lower"],
        color="crimson",
        ls="--",
        lw=1.4,
        label=f"certified worst, all moving: {_fmt(robust['quality_lower'], 4)}",
    )
    ax.set_xlabel("displacement along the boundary (arc length)")
    ax.set_ylabel("Q")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8, loc="lower center")
    ax.set_title("Q along each finger's uncertainty interval", fontsize=10)
    return ax


def plot_robust_worst(document: Mapping, answer: Any, ax: Axes | None = None) -> Axes:
    """The object with each contact's uncertainty set along the boundary (thick band), the
    nominal contacts (grey) and the certified worst grasp (``robust.worst``, red), with its
    friction cones at the worst μ."""
    robust = _get(answer, "robust")
    if robust is None:
        raise ValueError("robust: the answer has none (give the document an uncertainty)")
    polygon = document["polygon"]
    edges = _edges(polygon, document.get("center_of_mass"))
    nominal = [(int(c["edge"]), float(c["t"])) for c in _get(answer, "contacts")]
    worst = robust["worst"]
    drawn = [
        {"edge": c["edge"], "t": c["t"], "label": f"{i + 1}w", "color": "crimson"}
        for i, c in enumerate(worst["contacts"])
    ]
    drawn += [
        {"edge": e, "t": t, "label": str(i + 1), "color": "0.55"}
        for i, (e, t) in enumerate(nominal)
    ]
    wmu = worst.get("mu") or None
    ax = plot_object(
        polygon, ax=ax, center_of_mass=document.get("center_of_mass"), contacts=drawn, mu=wmu
    )
    for (e, t), d in zip(nominal, _radii(document, len(nominal)), strict=True):
        if d <= 0:
            continue
        pts = np.array(
            [_point(edges, *_ring_walk(edges, e, t, float(s))) for s in np.linspace(-d, d, 121)]
        )
        ax.plot(
            pts[:, 0], pts[:, 1], color="orange", lw=6, alpha=0.45, solid_capstyle="butt", zorder=2
        )
    ax.set_title(
        f"worst case (red): Q {_fmt(robust['quality_upper'], 4)}, proved ≥ "
        f"{_fmt(robust['quality_lower'], 4)}, μ {_fmt(wmu or 0.0, 3)}",
        fontsize=10,
    )
    return ax


def robust_figure(document: Mapping, answer: Any) -> Figure:
    """Both panels: the worst case on the object and the per-finger profiles."""
    fig = Figure(figsize=(12.0, 5.4), layout="constrained")
    a, b = fig.subplots(1, 2)
    plot_robust_worst(document, answer, ax=a)
    plot_robust_profiles(document, answer, ax=b)
    r = _get(answer, "robust")
    fig.suptitle(
        f"check with uncertainty: certified {r['certified']}, {r['boxes']} boxes", fontsize=10
    )
    return fig
