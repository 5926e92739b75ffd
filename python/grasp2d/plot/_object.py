"""The object: its geometry, from the core (``grasp2d._core.polygon_edges``: inward normals,
edge torques, centre of mass), and the drawing of the polygon with its contacts, shared by
the figures of both papers.

A polygon here is an (n, 2) array of vertices or, with holes (issue 10), a mapping
``{"exterior": (n, 2), "holes": [(m, 2), …]}`` (or a :class:`grasp2d.CleanPolygon` from
:func:`grasp2d.load_polygon`): edges are numbered as in the documents, the exterior's first and
then each hole's, and every normal points into the material (docs/conventions.md, "Holes")."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import PathPatch, Polygon

from grasp2d import _core
from grasp2d.plot._common import COLORS, TAU_UNIT, _new_axes
from grasp2d.plot.polygon import label_offset, region_path


@dataclass(frozen=True, eq=False)
class Shape:
    """A polygon as the figures read it: the exterior and the holes, each an (m, 2) array."""

    exterior: np.ndarray
    holes: tuple[np.ndarray, ...] = ()


def _ring(points: Any, name: str) -> np.ndarray:
    v = np.asarray(points, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        raise ValueError(f"{name}: must be an (n, 2) array of n >= 3 vertices, got {v.shape}")
    return v


def _shape(polygon: Any) -> Shape:
    """``polygon`` (an array, ``{"exterior", "holes"}``, a :class:`grasp2d.CleanPolygon` or a
    :class:`Shape`) as a :class:`Shape`."""
    if isinstance(polygon, Shape):
        return polygon
    if isinstance(polygon, Mapping) and "exterior" in polygon:
        exterior, holes = polygon["exterior"], polygon.get("holes") or []
    elif hasattr(polygon, "vertices") and hasattr(polygon, "holes"):
        exterior, holes = polygon.vertices, polygon.holes
    else:
        exterior, holes = polygon, []
    return Shape(
        _ring(exterior, "polygon"),
        tuple(_ring(h, f"polygon.holes[{k}]") for k, h in enumerate(holes)),
    )


def _vertices(polygon: Any) -> np.ndarray:
    """The exterior's vertices (what sets the figure's extent)."""
    return _shape(polygon).exterior


def _edges(polygon: Any, center_of_mass: Any | None = None) -> dict[str, Any]:
    """The core's edges of the polygon (:func:`grasp2d._core.polygon_edges`): arrays
    ``starts``, ``ends``, ``alpha``, ``normal``, ``tau_start``, ``tau_end``, ``ring`` … row i
    for edge i (the holes' after the exterior's), and the ``center_of_mass`` (default: the
    centroid of the region)."""
    shape = _shape(polygon)
    com = None if center_of_mass is None else _point(center_of_mass)
    holes = [np.ascontiguousarray(h) for h in shape.holes]
    return _core.polygon_edges(np.ascontiguousarray(shape.exterior), com, holes or None)


def _point(p: Any) -> tuple[float, float]:
    x, y = np.asarray(p, dtype=float)
    return float(x), float(y)


def centroid(polygon: Any) -> np.ndarray:
    """The area centroid of a simple polygon, holes taken out (the default centre of mass of
    grasp2d)."""
    return np.asarray(_edges(polygon)["center_of_mass"])


def _edge(polygon: Any, edge: int) -> tuple[np.ndarray, np.ndarray]:
    """The two ends of edge ``edge`` (numbered over every ring)."""
    e = _edges(polygon)
    n = len(e["starts"])
    if not 0 <= int(edge) < n:
        raise ValueError(f"edge: {edge} is not an edge of a polygon with {n} edges")
    return e["starts"][int(edge)], e["ends"][int(edge)]


def inward_normal(polygon: Any, edge: int) -> np.ndarray:
    """The unit inward normal of edge ``edge`` (into the material; edge i runs from vertex i
    to vertex i + 1 of its ring)."""
    _edge(polygon, edge)
    return np.asarray(_edges(polygon)["normal"][int(edge)])


def _com(polygon: Any, center_of_mass: Any | None) -> np.ndarray:
    return centroid(polygon) if center_of_mass is None else np.asarray(center_of_mass, float)


def edge_torques(polygon: Any, edge: int, center_of_mass: Any | None = None) -> tuple[float, float]:
    """τ = (p − c) × f of the unit inward normal force f at the two ends of the edge.

    Returns (τ at vertex ``edge``, τ at vertex ``edge + 1``); τ varies linearly in between,
    by exactly the edge's length. ``center_of_mass`` defaults to the area centroid.
    """
    _edge(polygon, edge)
    e = _edges(polygon, center_of_mass)
    return float(e["tau_start"][int(edge)]), float(e["tau_end"][int(edge)])


def _alpha(polygon: Any, edge: int) -> float:
    """The direction of the inward normal of edge ``edge``, in [0, 2π)."""
    _edge(polygon, edge)
    return float(_edges(polygon)["alpha"][int(edge)])


def tau_to_point(
    polygon: Any,
    edge: int,
    tau: float,
    center_of_mass: Any | None = None,
    tau_range: Sequence[float] | None = None,
) -> np.ndarray:
    """The point of edge ``edge`` where the unit inward normal force has torque ``tau``.

    τ varies linearly along the edge between its values at the two ends (see
    :func:`edge_torques`). ``tau_range`` = [τ_min, τ_max] replaces those end values by a
    table's (e.g. paper 000's edge table for wrench-level examples on the paper object);
    the point is clipped to the edge.
    """
    a, b = _edge(polygon, edge)
    ta, tb = edge_torques(polygon, edge, center_of_mass)
    if tau_range is not None:
        lo, hi = float(tau_range[0]), float(tau_range[1])
        ta, tb = (lo, hi) if ta <= tb else (hi, lo)
    t = 0.5 if tb == ta else (float(tau) - ta) / (tb - ta)
    return a + min(max(t, 0.0), 1.0) * (b - a)


def _is_paper_object(shape: Shape) -> bool:
    p, v = _core.paper_object(), shape.exterior
    return not shape.holes and v.shape == p.shape and bool(np.allclose(v, p, atol=1e-6))


def edge_labels_for(polygon: Any) -> list[str]:
    """Edge names: the papers' L12, L23, … L81 on the paper object, else e0, e1, …

    The papers number vertices V1..V8 and name edge Lij from Vi to Vj; grasp2d's edge i is
    then L(i+1)(i+2). Other polygons get their 0-based edge index, as in the documents (the
    holes' edges after the exterior's).
    """
    shape = _shape(polygon)
    n = len(shape.exterior)
    if _is_paper_object(shape):
        return [f"L{i + 1}{(i + 1) % n + 1}" for i in range(n)]
    return [f"e{i}" for i in range(n + sum(len(h) for h in shape.holes))]


def _contact(
    v: Any, c: Any, com: np.ndarray, tau_range: Sequence[float] | None = None
) -> dict:
    """A contact as {point, alpha, label, edge}: from a dict or an (edge, t) pair."""
    c = dict(c) if isinstance(c, Mapping) else {"edge": int(c[0]), "t": float(c[1])}
    if "point" in c:
        p = np.asarray(c["point"], float)
    elif "t" in c:
        a, b = _edge(v, c["edge"])
        p = a + float(c["t"]) * (b - a)
    elif "tau" in c:
        p = tau_to_point(v, c["edge"], c["tau"], com, c.get("tau_range", tau_range))
    else:
        raise ValueError("contacts: each needs 'point', or 'edge' with 't' or 'tau'")
    if "alpha" in c:
        alpha = float(c["alpha"])
    elif "edge" in c:
        alpha = _alpha(v, c["edge"])
    else:
        raise ValueError("contacts: a contact given by 'point' needs 'alpha' (force direction)")
    return {"point": p, "alpha": alpha, "label": c.get("label"), "edge": c.get("edge")}


def _size(v: np.ndarray) -> float:
    return float(np.max(np.ptp(v, axis=0)))


def plot_object(
    polygon: Any,
    ax: Axes | None = None,
    center_of_mass: Any | None = None,
    contacts: Sequence[Any] | None = None,
    mu: float | None = None,
    edge_labels: bool | Sequence[str] = True,
    vertex_labels: bool = False,
) -> Axes:
    """The polygon, its centre of mass, edge labels and contacts with their forces.

    ``polygon``: an (n, 2) array, or with holes ``{"exterior": …, "holes": […]}`` (the holes
    are left blank, their edges numbered inside them, or beside them in the material when the
    hole is too small for its numbers; see :func:`grasp2d.plot.polygon.label_offset`).

    ``contacts``: ``(edge, t)`` pairs or dicts with ``point`` [x, y] or ``edge`` and ``t``
    (0..1 along the edge) or ``tau`` (the torque of the contact's unit normal force), and
    optionally ``alpha`` (force direction, default the edge's inward normal), ``label``
    (default 1, 2, …) and ``color``. Each contact gets an arrow of its (inward) force
    ending at the contact point; with ``mu`` also its friction cone, half-angle atan μ.

    ``edge_labels``: True for the papers' L12, L23, … on the paper object and e0, e1, …
    otherwise (see :func:`edge_labels_for`), False for none, or a list of names.
    ``vertex_labels``: name the vertices V1, V2, … with their coordinates (as the papers'
    Figure 3 does).
    """
    shape = _shape(polygon)
    v = shape.exterior
    com = _com(shape, center_of_mass)
    ax = _new_axes(ax)
    ax.add_patch(
        PathPatch(
            region_path(v, list(shape.holes)),
            facecolor="0.93",
            edgecolor="0.2",
            lw=1.2,
            zorder=1,
            gid="object",
        )
    )
    size = _size(v)
    ax.plot(*com, marker="+", color="k", ms=10, mew=1.5, ls="none", zorder=4, gid="com")
    ax.plot(*com, marker="o", mfc="none", mec="k", ms=7, ls="none", zorder=4)
    ax.annotate("CM", com, xytext=(5, -11), textcoords="offset points", fontsize=8)
    if vertex_labels:
        middle = v.mean(axis=0)
        for i, p in enumerate(v):
            d = (p - middle) / max(float(np.hypot(*(p - middle))), 1e-12)
            ax.annotate(
                f"V{i + 1} ({p[0]:.3f}, {p[1]:.3f})".replace("-", "−"),
                p,
                xytext=(14 * d[0], 10 * d[1]),
                textcoords="offset points",
                ha="left" if d[0] > 0.2 else ("right" if d[0] < -0.2 else "center"),
                va="center",
                fontsize=7.5,
                color="0.15",
            )
    drawn = [_contact(shape, c, com) for c in contacts or []]
    geometry = _edges(shape)
    if edge_labels:
        names = edge_labels_for(shape) if edge_labels is True else list(edge_labels)
        # Outside the edge, at the middle unless a contact's arrow is there.
        avoid = [c["point"] for c in drawn]
        normals, rings = geometry["normal"], geometry["ring"]
        for i, name in enumerate(names[: len(normals)]):
            a, b = geometry["starts"][i], geometry["ends"][i]
            hole = shape.holes[rings[i] - 1] if rings[i] else None
            length = float(np.hypot(*(b - a)))
            offset = -0.06 * size if hole is None else label_offset(length, hole, size, 0.06)
            out = offset * normals[i]
            spots = [a + t * (b - a) + out for t in (0.5, 0.3, 0.7, 0.15, 0.85)]
            m = spots[0]
            if avoid:
                clear = [min(np.hypot(*(q - x)) for x in avoid) for q in spots]
                m = spots[0] if clear[0] > 0.12 * size else spots[int(np.argmax(clear))]
            ax.text(*m, name, ha="center", va="center", fontsize=8, color="0.3", zorder=3)
    for i, (c, cc) in enumerate(zip(contacts or [], drawn, strict=True)):
        color = c.get("color") if isinstance(c, Mapping) else None
        length = 0.13 * size
        e = cc["edge"]
        if e is not None and 0 <= int(e) < len(geometry["ring"]) and geometry["ring"][int(e)]:
            # A finger inside a hole: its arrow starts inside the hole, short of its far side.
            hole = shape.holes[geometry["ring"][int(e)] - 1]
            f = np.array([math.cos(cc["alpha"]), math.sin(cc["alpha"])])
            length = min(length, 0.8 * _room(cc["point"], -f, hole))
        label = cc["label"] or str(i + 1)
        color = color or COLORS[i % len(COLORS)]
        _draw_contact(ax, cc, label, color, length, mu, cone=0.13 * size)
    ax.set_aspect("equal", adjustable="box")
    pad = 0.22 * size  # room for the arrows and their labels
    xpad = 0.45 * size if vertex_labels else pad
    ax.set_xlim(v[:, 0].min() - xpad, v[:, 0].max() + xpad)
    ax.set_ylim(v[:, 1].min() - pad, v[:, 1].max() + pad)
    ax.set_xlabel(f"x ({TAU_UNIT})")
    ax.set_ylabel("y")
    return ax


def _room(p: np.ndarray, d: np.ndarray, ring: np.ndarray) -> float:
    """How far the ray from ``p`` along the unit ``d`` runs before it meets ``ring`` again
    (``p`` lies on the ring: hits closer than 10⁻⁹ of the ring's size are ``p``'s own edge)."""
    a, b = ring, np.roll(ring, -1, axis=0)
    e = b - a
    denominator = d[0] * e[:, 1] - d[1] * e[:, 0]
    w = a - p
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / denominator
        u = (w[:, 0] * d[1] - w[:, 1] * d[0]) / denominator
    tiny = 1e-9 * float(np.max(np.ptp(ring, axis=0)))
    hits = s[(np.abs(denominator) > 0) & (s > tiny) & (u >= 0) & (u <= 1)]
    return float(hits.min()) if hits.size else float(np.max(np.ptp(ring, axis=0)))


def _legend_room(ax: Axes, size: float) -> None:
    """Extend the top of an object plot so that a legend fits above the object."""
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * size)


def _draw_contact(
    ax: Axes, c: dict, label: str, color: str, length: float, mu: float | None, cone: float
) -> None:
    """The contact's force: an arrow of ``length`` ending at the point, along the inward
    normal (into the material), and with ``mu`` its friction cone, of side ``cone``, in the
    material."""
    p, alpha = c["point"], c["alpha"]
    f = np.array([math.cos(alpha), math.sin(alpha)])
    start = p - length * f
    ax.annotate(
        "",
        xy=p,
        xytext=start,
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.6, "shrinkA": 0, "shrinkB": 0},
        zorder=5,
    )
    ax.plot(*p, "o", color=color, ms=4, zorder=6, gid=f"contact-{label}")
    ax.annotate(
        label,
        start,
        xytext=(-4 * f[0] - 3, -4 * f[1] - 3),
        textcoords="offset points",
        ha="right" if f[0] > 0.3 else ("left" if f[0] < -0.3 else "center"),
        va="top" if f[1] > 0.3 else ("bottom" if f[1] < -0.3 else "center"),
        fontsize=9,
        color=color,
        fontweight="bold",
    )
    if mu:
        phi = math.atan(mu)
        r = cone
        ends = [
            p + r * np.array([math.cos(alpha + s * phi), math.sin(alpha + s * phi)])
            for s in (-1, 1)
        ]
        ax.add_patch(
            Polygon(
                [p, *ends],
                closed=True,
                facecolor=color,
                alpha=0.2,
                edgecolor=color,
                lw=0.8,
                zorder=4,
            )
        )
