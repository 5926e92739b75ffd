"""Figures of grasp2d's answers (matplotlib), after the figures of the papers.

Every ``plot_*`` function draws into the matplotlib ``Axes`` it is given (or into a new
figure when ``ax`` is None) and returns that Axes. The inputs are the plain answers of the
API — :class:`grasp2d.Answer` objects or the dicts the command line prints — plus the
polygon where a figure shows the object. Nothing here needs a display: new figures are
:class:`matplotlib.figure.Figure` objects (no pyplot, no GUI backend); save them with
``ax.figure.savefig("out.png")`` (PNG, SVG, PDF … by extension).

Paper 000 (the optimal fourth finger):

* :func:`plot_face_distances` — D1, D2, D3 and the fixed face D0 as functions of τ4, the
  lower envelope Q(τ4), R4 ∩ R_fc4 and the optimum (Figures 4-8 a). Needs the answer of a
  document with ``"samples": N`` (its ``profile``).
* :func:`plot_fourth_finger_object` — the object, the three fingers, the feasible segment
  on the fourth edge and the optimal contact (Figures 4-8 b).
* :func:`plot_wrench_space` — the tetrahedron P1 = conv{ω1..ω4} and the largest ball
  centred at the origin inside it (radius Q); :func:`plot_force_space` — the polygon P_f of
  the unit forces, the circle of radius Q_f and the internal bounds C_ij (Figure 2).

Paper 001 (independent regions):

* :func:`plot_regions` — the regions on the object's edges (Figure 4 a);
* :func:`plot_region_box` — the box of the regions in τ_n space (Figure 4 b);
* :func:`plot_primitive_wrenches` — the primitive forces of the friction contacts, those of
  the best non-redundant grasp highlighted.

:func:`plot_object` draws a polygon with its centre of mass, edge labels and contacts.
The helpers :func:`tau_to_point` and :func:`edge_torques` convert between a contact's
torque τ = (p − c) × f (f the unit inward normal) and its point on an edge.

Units: τ, region lengths and the object's coordinates are in the polygon's length unit;
Q, Q_f, C_ij and the face distances D are Euclidean distances in wrench space
(f_x, f_y, λτ), forces being unit.

The figures the command line writes (``--plot FILE``) are :func:`fourth_finger_figure`
and :func:`regions_figure`; :func:`save_plots` runs a document and writes them.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon, Rectangle

__all__ = [
    "PROFILE_SAMPLES",
    "centroid",
    "edge_labels_for",
    "edge_torques",
    "fourth_finger_figure",
    "inward_normal",
    "plot_face_distances",
    "plot_force_space",
    "plot_fourth_finger_object",
    "plot_object",
    "plot_primitive_wrenches",
    "plot_region_box",
    "plot_regions",
    "plot_wrench_space",
    "regions_figure",
    "save_plots",
    "tau_to_point",
]

#: Points of the D(τ4) curves the combined figures ask the solver for.
PROFILE_SAMPLES = 401

TAU_UNIT = "length units of the object"
WRENCH_UNIT = "wrench-space distance"

# One colour per finger / face / contact, the same in every figure.
COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")
FEASIBLE = "0.15"  # the papers' "dark segment"


# --------------------------------------------------------------------------------------
# Geometry helpers
# --------------------------------------------------------------------------------------


def _vertices(polygon: Any) -> np.ndarray:
    v = np.asarray(polygon, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        raise ValueError(f"polygon: must be an (n, 2) array of n >= 3 vertices, got {v.shape}")
    return v


def _signed_area(v: np.ndarray) -> float:
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def centroid(polygon: Any) -> np.ndarray:
    """The area centroid of a simple polygon (the default centre of mass of grasp2d)."""
    v = _vertices(polygon)
    x, y = v[:, 0], v[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = 0.5 * cross.sum()
    cx = ((x + np.roll(x, -1)) * cross).sum() / (6 * a)
    cy = ((y + np.roll(y, -1)) * cross).sum() / (6 * a)
    return np.array([cx, cy])


def _edge(v: np.ndarray, edge: int) -> tuple[np.ndarray, np.ndarray]:
    n = len(v)
    if not 0 <= int(edge) < n:
        raise ValueError(f"edge: {edge} is not an edge of a polygon with {n} edges")
    return v[int(edge)], v[(int(edge) + 1) % n]


def inward_normal(polygon: Any, edge: int) -> np.ndarray:
    """The unit inward normal of edge ``edge`` (from vertex edge to vertex edge + 1)."""
    v = _vertices(polygon)
    a, b = _edge(v, edge)
    d = (b - a) / np.linalg.norm(b - a)
    # Counter-clockwise polygon: the interior is on the left of each edge.
    return np.array([-d[1], d[0]]) if _signed_area(v) > 0 else np.array([d[1], -d[0]])


def _cross(p: np.ndarray, f: np.ndarray) -> float:
    return float(p[0] * f[1] - p[1] * f[0])


def _com(polygon: np.ndarray, center_of_mass: Any | None) -> np.ndarray:
    return centroid(polygon) if center_of_mass is None else np.asarray(center_of_mass, float)


def edge_torques(polygon: Any, edge: int, center_of_mass: Any | None = None) -> tuple:
    """τ = (p − c) × f of the unit inward normal force f at the two ends of the edge.

    Returns (τ at vertex ``edge``, τ at vertex ``edge + 1``); τ varies linearly in between,
    by exactly the edge's length. ``center_of_mass`` defaults to the area centroid.
    """
    v = _vertices(polygon)
    c = _com(v, center_of_mass)
    a, b = _edge(v, edge)
    f = inward_normal(v, edge)
    return _cross(a - c, f), _cross(b - c, f)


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
    v = _vertices(polygon)
    a, b = _edge(v, edge)
    ta, tb = edge_torques(v, edge, center_of_mass)
    if tau_range is not None:
        lo, hi = float(tau_range[0]), float(tau_range[1])
        ta, tb = (lo, hi) if ta <= tb else (hi, lo)
    t = 0.5 if tb == ta else (float(tau) - ta) / (tb - ta)
    return a + min(max(t, 0.0), 1.0) * (b - a)


def _is_paper_object(v: np.ndarray) -> bool:
    from grasp2d.api import paper_object

    p = paper_object()
    return v.shape == p.shape and bool(np.allclose(v, p, atol=1e-6))


def edge_labels_for(polygon: Any) -> list[str]:
    """Edge names: the papers' L12, L23, … L81 on the paper object, else e0, e1, …

    The papers number vertices V1..V8 and name edge Lij from Vi to Vj; grasp2d's edge i is
    then L(i+1)(i+2). Other polygons get their 0-based edge index, as in the documents.
    """
    v = _vertices(polygon)
    n = len(v)
    if _is_paper_object(v):
        return [f"L{i + 1}{(i + 1) % n + 1}" for i in range(n)]
    return [f"e{i}" for i in range(n)]


def _get(answer: Any, key: str, default: Any = None) -> Any:
    """A field of an Answer or a dict, as plain data."""
    if answer is None:
        return default
    try:
        value = answer[key]
    except (KeyError, TypeError):
        return default
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, list):
        return [x.to_dict() if hasattr(x, "to_dict") else x for x in value]
    return value


def _new_axes(ax: Axes | None, projection: str | None = None, size=(6.4, 4.8)) -> Axes:
    if ax is not None:
        return ax
    fig = Figure(figsize=size, layout="constrained")
    return fig.add_subplot(projection=projection)


def _fmt(x: float | None, digits: int = 3) -> str:
    if x is None:
        return "∞"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0  # no "−0.000"
    return f"{x:.{digits}f}".replace("-", "−")


def _interval(lo: float | None, hi: float | None) -> str:
    return f"[{_fmt(-math.inf if lo is None else lo)}, {_fmt(math.inf if hi is None else hi)}]"


def feasible_range(answer: Any, tau_range: Sequence[float] | None = None) -> tuple | None:
    """R4 ∩ R_fc4 as (lo, hi), or None when empty.

    R4 is ``tau_range`` or else the τ span of the answer's profile.
    """
    fc = _get(answer, "fc_range")
    if fc is None:
        return None
    if tau_range is None:
        profile = _get(answer, "profile")
        if profile is None:
            return None
        tau_range = (profile["tau"][0], profile["tau"][-1])
    lo = max(-math.inf if fc[0] is None else fc[0], min(tau_range))
    hi = min(math.inf if fc[1] is None else fc[1], max(tau_range))
    return (lo, hi) if lo <= hi else None


# --------------------------------------------------------------------------------------
# The object
# --------------------------------------------------------------------------------------


def _contact(v: np.ndarray, c: Any, com: np.ndarray, tau_range=None) -> dict:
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
        n = inward_normal(v, c["edge"])
        alpha = math.atan2(n[1], n[0])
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
    v = _vertices(polygon)
    com = _com(v, center_of_mass)
    ax = _new_axes(ax)
    ax.add_patch(Polygon(v, closed=True, facecolor="0.93", edgecolor="0.2", lw=1.2, zorder=1))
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
    drawn = [_contact(v, c, com) for c in contacts or []]
    if edge_labels:
        names = edge_labels_for(v) if edge_labels is True else list(edge_labels)
        # Outside the edge, at the middle unless a contact's arrow is there.
        avoid = [c["point"] for c in drawn]
        for i, name in enumerate(names[: len(v)]):
            a, b = _edge(v, i)
            out = -0.06 * size * inward_normal(v, i)
            spots = [a + t * (b - a) + out for t in (0.5, 0.3, 0.7, 0.15, 0.85)]
            m = spots[0]
            if avoid:
                clear = [min(np.hypot(*(q - x)) for x in avoid) for q in spots]
                m = spots[0] if clear[0] > 0.12 * size else spots[int(np.argmax(clear))]
            ax.text(*m, name, ha="center", va="center", fontsize=8, color="0.3", zorder=3)
    for i, (c, cc) in enumerate(zip(contacts or [], drawn, strict=True)):
        color = c.get("color") if isinstance(c, Mapping) else None
        _draw_contact(ax, cc, cc["label"] or str(i + 1), color or COLORS[i % len(COLORS)], size, mu)
    ax.set_aspect("equal", adjustable="box")
    pad = 0.22 * size  # room for the arrows and their labels
    xpad = 0.45 * size if vertex_labels else pad
    ax.set_xlim(v[:, 0].min() - xpad, v[:, 0].max() + xpad)
    ax.set_ylim(v[:, 1].min() - pad, v[:, 1].max() + pad)
    ax.set_xlabel(f"x ({TAU_UNIT})")
    ax.set_ylabel("y")
    return ax


def _legend_room(ax: Axes, size: float) -> None:
    """Extend the top of an object plot so that a legend fits above the object."""
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * size)


def _draw_contact(ax: Axes, c: dict, label: str, color: str, size: float, mu: float | None):
    p, alpha = c["point"], c["alpha"]
    f = np.array([math.cos(alpha), math.sin(alpha)])
    length = 0.13 * size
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
        r = 0.13 * size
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


# --------------------------------------------------------------------------------------
# Paper 000: the fourth finger
# --------------------------------------------------------------------------------------


def _require(answer: Any, key: str, hint: str) -> Any:
    value = _get(answer, key)
    if value is None:
        raise ValueError(f"{key}: the answer has no {key!r}; {hint}")
    return value


def plot_face_distances(answer: Any, ax: Axes | None = None, title: str | None = None) -> Axes:
    """D1, D2, D3, D0 and Q as functions of τ4 (paper 000, Figures 4-8 a).

    ``answer`` is a fourth-finger answer of a document with ``"samples": N``: its
    ``profile`` holds the curves over the whole fourth edge. D_ρ is the distance from the
    origin to the plane of the face of P1 through ω4 and the two known fingers other than
    ρ; D0 is the face of fingers 1-3 (it does not move with τ4); Q(τ4) is their lower
    envelope inside R_fc4 (0 outside). The dark segment is R4 ∩ R_fc4 and the white
    circle the optimum (τ4 = ``tau_opt``, Q = ``quality``).
    """
    profile = _require(answer, "profile", 'add "samples": N to the fourth-finger document')
    tau = np.asarray(profile["tau"], float)
    faces = np.asarray(profile["faces"], float)
    quality = np.asarray(profile["quality"], float)
    tau_opt, q = _get(answer, "tau_opt"), _get(answer, "quality")
    at_opt = _get(answer, "face_distances")
    if tau_opt is not None and at_opt is not None and tau_opt not in tau:
        # The solver's own values at the optimum, so that coarse curves pass through it.
        k = int(np.searchsorted(tau, tau_opt))  # τ increases along the profile
        tau = np.insert(tau, k, tau_opt)
        faces = np.insert(faces, k, [*at_opt, faces[0, 3]], axis=0)
        quality = np.insert(quality, k, q)
    ax = _new_axes(ax)
    for k in range(3):
        ax.plot(
            tau, faces[:, k], color=COLORS[k], lw=1.3, label=f"D{k + 1}", gid=f"D{k + 1}", zorder=3
        )
    ax.plot(tau, faces[:, 3], color="0.45", lw=1.2, ls="--", label="D0 (fingers 1-3)", gid="D0")
    # Under the D curves, as a halo: Q is one of them wherever it is not 0.
    ax.plot(tau, quality, color="k", lw=5, alpha=0.35, label="Q(τ4) = min D", gid="Q", zorder=2)
    feasible = feasible_range(answer, (tau[0], tau[-1]))
    if feasible is not None:
        lo, hi = feasible
        ax.axvspan(lo, hi, color="0.92", zorder=0, lw=0)
        ax.plot(
            [lo, hi],
            [0, 0],
            color=FEASIBLE,
            lw=6,
            solid_capstyle="butt",
            clip_on=False,
            label=f"R4 ∩ R_fc4 = {_interval(lo, hi)}",
            gid="feasible",
            zorder=4,
        )
    if tau_opt is not None:
        ax.plot(
            [tau_opt],
            [q],
            "o",
            mfc="white",
            mec="k",
            mew=1.5,
            ms=10,
            zorder=6,
            clip_on=False,
            label=f"optimum τ4 = {_fmt(tau_opt)}, Q = {_fmt(q)}",
            gid="optimum",
        )
    else:
        ax.text(
            0.5,
            0.5,
            "R4 ∩ R_fc4 is empty: no force closure",
            transform=ax.transAxes,
            ha="center",
            va="center",
        )
    top = float(np.nanmax(faces[:, :3])) if faces.size else 1.0
    # Headroom above the curves holds the legend, so it never covers D or Q.
    ax.set_ylim(0, 1.6 * max(top, float(faces[0, 3]) if faces.size else 0.0, 1e-9))
    ax.set_xlim(tau[0], tau[-1]) if tau[0] < tau[-1] else None
    ax.set_xlabel(f"τ4 ({TAU_UNIT})")
    ax.set_ylabel(f"D, Q ({WRENCH_UNIT})")
    ax.set_title(title or "Face distances of P1 along the fourth edge", fontsize=10)
    ax.legend(fontsize=7, loc="upper center", ncol=3, framealpha=0.9)
    ax.grid(alpha=0.3)
    return ax


def plot_fourth_finger_object(
    polygon: Any,
    answer_geometric: Any,
    ax: Axes | None = None,
    fingers: Sequence[Any] | None = None,
    center_of_mass: Any | None = None,
    fourth_edge: int | None = None,
    tau_range: Sequence[float] | None = None,
    edge_labels: bool | Sequence[str] = True,
) -> Axes:
    """The object, the fingers, R4 ∩ R_fc4 on the fourth edge and the optimum (Fig. 4-8 b).

    ``answer_geometric`` is a fourth-finger answer; a geometric one carries ``point`` and
    ``fourth_edge``. ``fingers`` are the three known fingers as in the document —
    ``(edge, t)`` pairs or ``{"edge": i, "t": t}`` — or, for a wrench-level example on
    this polygon, ``{"edge": i, "tau": τ}`` (converted with :func:`tau_to_point`).
    ``fourth_edge`` is needed when the answer has none; ``tau_range`` is the fourth edge's
    [τ_min, τ_max] if it comes from a table rather than from the polygon.
    ``center_of_mass`` defaults to the area centroid, as in the documents.
    """
    v = _vertices(polygon)
    com = _com(v, center_of_mass)
    edge4 = _get(answer_geometric, "fourth_edge", fourth_edge)
    if edge4 is None:
        raise ValueError("fourth_edge: the answer has none; pass fourth_edge=")
    contacts = []
    for i, f in enumerate(fingers or []):
        c = dict(f) if isinstance(f, Mapping) else {"edge": int(f[0]), "t": float(f[1])}
        c.setdefault("label", str(i + 1))
        contacts.append(c)

    def point(tau: float) -> np.ndarray:
        return tau_to_point(v, edge4, tau, com, tau_range)

    tau_opt = _get(answer_geometric, "tau_opt")
    p = None
    if tau_opt is not None:
        p = _get(answer_geometric, "point")
        p = np.asarray(p, float) if p is not None else point(tau_opt)
        w = _get(answer_geometric, "wrenches")
        n = np.asarray(w[3][:2], float) if w is not None else inward_normal(v, edge4)
        contacts.append(
            {"point": p, "alpha": math.atan2(n[1], n[0]), "label": "4", "color": "tab:red"}
        )
    ax = plot_object(v, ax, com, contacts, edge_labels=edge_labels)
    size = _size(v)
    a, b = _edge(v, edge4)
    ax.plot(*np.array([a, b]).T, color="tab:red", lw=1.0, alpha=0.6, zorder=2)
    r4 = tau_range if tau_range is not None else edge_torques(v, edge4, com)
    feasible = feasible_range(answer_geometric, r4)
    if feasible is not None:
        seg = np.array([point(feasible[0]), point(feasible[1])])
        ax.plot(
            *seg.T,
            color=FEASIBLE,
            lw=5,
            solid_capstyle="butt",
            zorder=3,
            gid="feasible",
            label=f"R4 ∩ R_fc4, τ4 ∈ {_interval(*feasible)}",
        )
    if p is not None:
        ax.plot(
            *p,
            "o",
            mfc="white",
            mec="k",
            mew=1.5,
            ms=10,
            zorder=7,
            clip_on=False,
            gid="optimum-point",
            label=f"optimal 4th finger ({_fmt(p[0])}, {_fmt(p[1])})",
        )
    _legend_room(ax, size)
    ax.legend(fontsize=7.5, loc="upper right", framealpha=0.9)
    ax.set_title("Fingers and the optimal fourth finger", fontsize=10)
    return ax


def _wrenches(answer: Any) -> np.ndarray:
    w = _require(answer, "wrenches", "the answer is infeasible (no optimum, so no grasp)")
    return np.asarray(w, float)


def plot_wrench_space(answer: Any, ax: Axes | None = None, ball_resolution: int = 24) -> Axes:
    """The tetrahedron P1 = conv{ω1..ω4} and its largest ball centred at the origin (3D).

    The wrenches are the answer's ``wrenches`` (fx, fy, λτ) at the optimum; the ball's radius
    is the answer's ``quality`` Q (paper 000, Figure 2 and eq. 1-2). ``ax`` must be a 3D
    Axes (``projection="3d"``) when given.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    w = _wrenches(answer)
    q = float(_get(answer, "quality", 0.0) or 0.0)
    ax = _new_axes(ax, "3d")
    if getattr(ax, "name", "") != "3d":
        raise ValueError("ax: plot_wrench_space needs a 3D Axes (projection='3d')")
    faces = [[w[j] for j in range(4) if j != k] for k in range(4)]
    ax.add_collection3d(Poly3DCollection(faces, facecolor="tab:blue", alpha=0.12, lw=0))
    for i in range(4):
        for j in range(i + 1, 4):
            ax.plot(*np.array([w[i], w[j]]).T, color="tab:blue", lw=0.8, gid="P1-edge")
    for i, wi in enumerate(w):
        ax.scatter(*wi, color=COLORS[i], s=22, depthshade=False)
        ax.text(*wi, f"  ω{i + 1}", color=COLORS[i], fontsize=9, ha="left", va="bottom")
    if q > 0:
        u, s = np.meshgrid(
            np.linspace(0, 2 * np.pi, ball_resolution), np.linspace(0, np.pi, ball_resolution // 2)
        )
        ax.plot_surface(
            q * np.cos(u) * np.sin(s),
            q * np.sin(u) * np.sin(s),
            q * np.cos(s),
            color="tab:red",
            alpha=0.35,
            lw=0,
            shade=True,
        )
        t = np.linspace(0, 2 * np.pi, 97)
        for k, (x, y, z) in enumerate(
            [
                (np.cos(t), np.sin(t), 0 * t),
                (np.cos(t), 0 * t, np.sin(t)),
                (0 * t, np.cos(t), np.sin(t)),
            ]
        ):
            ax.plot(
                q * x,
                q * y,
                q * z,
                color="tab:red",
                lw=0.8,
                gid="inscribed-ball",
                label=f"ball of radius Q = {_fmt(q)}" if k == 0 else None,
            )
    ax.scatter(0, 0, 0, color="k", s=10, marker="o", depthshade=False)
    lo, hi = np.minimum(w.min(axis=0), -q), np.maximum(w.max(axis=0), q)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(np.maximum(hi - lo, 1e-9)), zoom=0.8)
    _style_3d(ax, ("f_x", "f_y", "λτ"))
    ax.set_title(f"Wrench space: P1 and its inscribed ball (Q = {_fmt(q)})", fontsize=10)
    if q > 0:
        ax.legend(fontsize=7.5, loc="upper left")
    return ax


def _style_3d(ax: Axes, labels: Sequence[str]) -> None:
    """Few ticks, small tick labels and axis labels clear of them, on a 3D Axes."""
    from matplotlib.ticker import MaxNLocator

    for axis, label in zip((ax.xaxis, ax.yaxis, ax.zaxis), labels, strict=True):
        axis.set_major_locator(MaxNLocator(4))
        axis.set_label_text(label, fontsize=8)
        axis.labelpad = 0
    ax.tick_params(labelsize=6, pad=0)


def _segment_distance(a: np.ndarray, b: np.ndarray) -> tuple[float, np.ndarray]:
    """Distance from the origin to segment ab, and the nearest point."""
    d = b - a
    t = 0.0 if not d.any() else min(max(-float(a @ d) / float(d @ d), 0.0), 1.0)
    p = a + t * d
    return float(np.hypot(*p)), p


def plot_force_space(answer: Any, ax: Axes | None = None) -> Axes:
    """The force subspace: P_f, the circle of radius Q_f and the internal bounds C_ij.

    P_f is the polygon of the four unit forces f1..f4 (paper 000, eq. 12 and Figure 2);
    Q_f (``q_f``) the distance from the origin to its boundary; C_ij (``internal_bounds``)
    the distance from the origin to the segment f_i f_j of two non-consecutive vertices
    (the diagonals; two sides when two forces are parallel). The dotted circle has radius
    Q (≤ Q_f, Lemma 1).
    """
    w = _wrenches(answer)
    forces = w[:, :2]
    q_f = _get(answer, "q_f")
    q = _get(answer, "quality")
    ax = _new_axes(ax)
    hull = _convex_hull(forces)
    ax.add_patch(
        Polygon(
            forces[hull],
            closed=True,
            facecolor="tab:blue",
            alpha=0.12,
            edgecolor="tab:blue",
            lw=1.2,
            label="P_f",
            gid="P_f",
        )
    )
    t = np.linspace(0, 2 * np.pi, 181)
    if q_f is not None:
        ax.plot(
            q_f * np.cos(t),
            q_f * np.sin(t),
            color="tab:purple",
            lw=1.3,
            gid="q_f-circle",
            label=f"Q_f = {_fmt(q_f)}",
        )
    if q:
        ax.plot(
            q * np.cos(t),
            q * np.sin(t),
            color="tab:red",
            lw=1.0,
            ls=":",
            gid="q-circle",
            label=f"Q = {_fmt(q)}",
        )
    for k, b in enumerate(_get(answer, "internal_bounds") or []):
        i, j = (int(x) for x in b["fingers"])
        a, c = forces[i - 1], forces[j - 1]
        color = ("tab:olive", "tab:cyan")[k % 2]
        ax.plot(*np.array([a, c]).T, color=color, lw=1.2, ls="--", gid=f"C{i}{j}")
        _, p = _segment_distance(a, c)
        ax.plot(
            *np.array([[0.0, 0.0], p]).T,
            color=color,
            lw=2.0,
            gid=f"C{i}{j}-distance",
            label=f"C{i}{j} = {_fmt(b['value'])}",
        )
        u = p / max(float(np.hypot(*p)), 1e-12)
        ax.annotate(
            f"C{i}{j}",
            p,
            xytext=(12 * u[0], 12 * u[1]),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=9,
            color=color,
            fontweight="bold",
        )
    for i, f in enumerate(forces):
        ax.annotate(
            "",
            xy=f,
            xytext=(0, 0),
            arrowprops={
                "arrowstyle": "-|>",
                "color": COLORS[i],
                "lw": 1.2,
                "shrinkA": 0,
                "shrinkB": 0,
            },
        )
        same = [k for k in range(len(forces)) if np.allclose(forces[k], f, atol=1e-9)]
        if same[0] != i:
            continue  # parallel forces share a vertex of P_f: one label "f1 = f3"
        ax.annotate(
            " = ".join(f"f{k + 1}" for k in same),
            f,
            xytext=(12 * f[0], 12 * f[1]),
            textcoords="offset points",
            ha="center",
            va="center",
            color=COLORS[i],
            fontsize=9,
            fontweight="bold",
        )
    ax.plot(0, 0, "k+", ms=8)
    ax.set_aspect("equal")
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.3, 1.3)
    ax.set_xlabel("f_x (unit forces)")
    ax.set_ylabel("f_y")
    ax.set_title("Force subspace: P_f, Q_f and the internal bounds", fontsize=10)
    ax.legend(fontsize=7.5, loc="best", framealpha=0.9)
    ax.grid(alpha=0.3)
    return ax


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Indices of the convex hull of 2D points, counter-clockwise (monotone chain)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))

    def half(idx):
        out: list[int] = []
        for i in idx:
            while len(out) >= 2:
                o, a = points[out[-2]], points[out[-1]]
                if _cross(a - o, points[i] - o) > 1e-12:
                    break
                out.pop()
            out.append(i)
        return out

    lower, upper = half(order), half(order[::-1])
    return np.array(lower[:-1] + upper[:-1])


# --------------------------------------------------------------------------------------
# Paper 001: independent regions
# --------------------------------------------------------------------------------------


def _grasp(answer: Any, grasp: Any | None) -> dict:
    """The grasp to draw: ``grasp`` (a dict of ``grasps`` or an index into it) or ``best``."""
    if isinstance(grasp, int):
        return _get(answer, "grasps")[grasp]
    if grasp is not None:
        return grasp.to_dict() if hasattr(grasp, "to_dict") else dict(grasp)
    best = _get(answer, "best")
    if best is None:
        reason = _get(answer, "reason") or "no combination of the contacts is force-closure"
        raise ValueError(f"best: the answer has no force-closure grasp ({reason})")
    return best


def _grasp_name(g: dict) -> str:
    return "{" + ", ".join(g.get("grasp", [])) + "}"


def plot_regions(
    polygon: Any,
    answer: Any,
    ax: Axes | None = None,
    edges: Sequence[int] | None = None,
    center_of_mass: Any | None = None,
    mu: float | None = None,
    tau_ranges: Sequence[Sequence[float]] | None = None,
    grasp: Any | None = None,
    edge_labels: bool | Sequence[str] = True,
) -> Axes:
    """The independent regions of a grasp on the object's edges (paper 001, Figure 4 a).

    ``answer`` is a ``regions`` answer; the grasp drawn is its ``best`` (or ``grasp``: an
    entry of ``grasps`` or its index). A polygon answer has the regions' end ``points``;
    for a wrench-level answer give ``edges`` (the edge of each contact) and the regions
    are placed with :func:`tau_to_point` (``tau_ranges`` = each edge's [τ_min, τ_max] when
    they come from a table, e.g. paper 001's). With ``edges``, each contact also gets its
    normal force at the middle of its region, and with ``mu`` its friction cone.
    """
    v = _vertices(polygon)
    com = _com(v, center_of_mass)
    g = _grasp(answer, grasp)
    regions = g["regions"]
    points = g.get("points")
    if points is None:
        if edges is None:
            raise ValueError("edges: a wrench-level answer has no points; pass edges=")
        points = [
            [
                tau_to_point(v, e, r[k], com, None if tau_ranges is None else tau_ranges[i])
                for k in (0, 1)
            ]
            for i, (e, r) in enumerate(zip(edges, regions, strict=True))
        ]
    contacts = []
    if edges is not None:
        for i, (e, seg) in enumerate(zip(edges, points, strict=True)):
            contacts.append(
                {
                    "point": 0.5 * (np.asarray(seg[0]) + np.asarray(seg[1])),
                    "edge": e,
                    "label": str(i + 1),
                    "color": COLORS[i % len(COLORS)],
                }
            )
    ax = plot_object(v, ax, com, contacts, mu=mu, edge_labels=edge_labels)
    for i, (seg, r) in enumerate(zip(points, regions, strict=True)):
        seg = np.asarray(seg, float)
        ax.plot(
            *seg.T,
            color=COLORS[i % len(COLORS)],
            lw=5,
            solid_capstyle="butt",
            zorder=3,
            alpha=0.85,
            gid=f"region-{i + 1}",
            label=f"region {i + 1}: τ{i + 1},n ∈ {_interval(*r)}",
        )
    _legend_room(ax, _size(v))
    ax.legend(fontsize=7.5, loc="upper right", framealpha=0.9)
    ax.set_title(
        f"Independent regions of {_grasp_name(g)}, L = {_fmt(g['min_length'])}", fontsize=10
    )
    return ax


def _box_lines(lo: np.ndarray, hi: np.ndarray) -> list:
    """The 12 edges of the box [lo, hi] in 3D, as pairs of corners."""
    corners = [
        np.array([x, y, z]) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])
    ]
    return [
        (a, b)
        for i, a in enumerate(corners)
        for b in corners[i + 1 :]
        if np.count_nonzero(a != b) == 1
    ]


def plot_region_box(
    answer: Any,
    ax: Axes | None = None,
    tau_ranges: Sequence[Sequence[float]] | None = None,
    grasp: Any | None = None,
) -> Axes:
    """The regions as a box in the space of the contacts' normal torques (Figure 4 b).

    Three contacts: the parallelepiped in (τ1,n, τ2,n, τ3,n) (3D; ``ax`` must then be a 3D
    Axes); two: the rectangle in (τ1,n, τ2,n); any other number: one bar per contact.
    ``tau_ranges`` (each edge's [τ_min, τ_max]) adds the box of the whole edges, thin.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    g = _grasp(answer, grasp)
    r = np.asarray(g["regions"], float)
    n = len(r)
    full = None if tau_ranges is None else np.asarray(tau_ranges, float)
    title = f"Regions of {_grasp_name(g)} in τ_n space, L = {_fmt(g['min_length'])}"
    if n == 3:
        ax = _new_axes(ax, "3d")
        if getattr(ax, "name", "") != "3d":
            raise ValueError("ax: three regions need a 3D Axes (projection='3d')")
        if full is not None:
            for k, (a, b) in enumerate(_box_lines(full[:, 0], full[:, 1])):
                ax.plot(
                    *np.array([a, b]).T,
                    color="0.6",
                    lw=0.7,
                    ls="--",
                    gid="edge-box",
                    label="the edges' ranges R1 × R2 × R3" if k == 0 else None,
                )
        for k, (a, b) in enumerate(_box_lines(r[:, 0], r[:, 1])):
            ax.plot(
                *np.array([a, b]).T,
                color="tab:blue",
                lw=1.4,
                gid="region-box",
                label="independent regions" if k == 0 else None,
            )
        lo, hi = r[:, 0], r[:, 1]
        quads = []
        for axis in range(3):
            for side in (lo, hi):
                others = [d for d in range(3) if d != axis]
                quad = []
                for s0, s1 in ((0, 0), (0, 1), (1, 1), (1, 0)):
                    p = np.empty(3)
                    p[axis] = side[axis]
                    p[others[0]] = (lo, hi)[s0][others[0]]
                    p[others[1]] = (lo, hi)[s1][others[1]]
                    quad.append(p)
                quads.append(quad)
        ax.add_collection3d(Poly3DCollection(quads, facecolor="tab:blue", alpha=0.15, lw=0))
        span = full if full is not None else r
        for d, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            pad = 0.05 * max(span[d, 1] - span[d, 0], 1e-9)
            setter(span[d, 0] - pad, span[d, 1] + pad)
        # A cube, not true proportions: the three ranges stay readable.
        ax.set_box_aspect((1, 1, 1), zoom=0.9)
        _style_3d(ax, ("τ1,n", "τ2,n", "τ3,n"))
        ax.legend(fontsize=7.5, loc="upper left")
        ax.set_title(title + f"\n(τ in {TAU_UNIT})", fontsize=9)
        return ax
    ax = _new_axes(ax)
    if n == 2:
        if full is not None:
            ax.add_patch(
                Rectangle(
                    full[:, 0],
                    *(full[:, 1] - full[:, 0]),
                    fill=False,
                    ls="--",
                    ec="0.6",
                    label="the edges' ranges R1 × R2",
                )
            )
        ax.add_patch(
            Rectangle(
                r[:, 0],
                *(r[:, 1] - r[:, 0]),
                facecolor="tab:blue",
                alpha=0.25,
                ec="tab:blue",
                label="independent regions",
                gid="region-box",
            )
        )
        span = full if full is not None else r
        pad = 0.05 * np.maximum(span[:, 1] - span[:, 0], 1e-9)
        ax.set_xlim(span[0, 0] - pad[0], span[0, 1] + pad[0])
        ax.set_ylim(span[1, 0] - pad[1], span[1, 1] + pad[1])
        ax.set_xlabel(f"τ1,n ({TAU_UNIT})")
        ax.set_ylabel("τ2,n")
    else:
        for i in range(n):
            if full is not None:
                ax.plot(full[i], [i, i], color="0.6", lw=1, ls="--")
            ax.plot(
                r[i],
                [i, i],
                color=COLORS[i % len(COLORS)],
                lw=6,
                solid_capstyle="butt",
                gid=f"region-{i + 1}",
            )
        ax.set_yticks(range(n), [f"τ{i + 1},n" for i in range(n)])
        ax.set_xlabel(f"τ_n ({TAU_UNIT})")
    ax.legend(fontsize=7.5, loc="best") if n == 2 else None
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    return ax


def _primitive_directions(thetas: Sequence[float], mu: float) -> dict:
    phi = math.atan(mu)
    out = {}
    for i, th in enumerate(thetas):
        if mu > 0:
            out[f"{i + 1}r"] = (i, th - phi)
            out[f"{i + 1}l"] = (i, th + phi)
        else:
            out[f"{i + 1}"] = (i, th)
    return out


def plot_primitive_wrenches(
    answer: Any,
    mu: float,
    contacts: Sequence[Any] | None = None,
    polygon: Any | None = None,
    edges: Sequence[int] | None = None,
    ax: Axes | None = None,
    grasp: Any | None = None,
) -> Axes:
    """The primitive forces of the friction contacts; the best grasp's four highlighted.

    Contact i's friction cone (half-angle φ = atan μ about its normal direction θ_i) has
    the primitive forces ω_{i,r} at θ_i − φ and ω_{i,l} at θ_i + φ (paper 001, eq. 6-7).
    The directions θ come from ``contacts`` (the wrench-level contacts with ``theta``, or
    plain angles) or from ``polygon`` and ``edges`` (the inward normals). The grasp drawn
    is ``best`` (or ``grasp``); its primitive wrenches are the coloured arrows.
    """
    if contacts is not None:
        thetas = [float(c["theta"]) if isinstance(c, Mapping) else float(c) for c in contacts]
    elif polygon is not None and edges is not None:
        thetas = [math.atan2(*inward_normal(polygon, e)[::-1]) for e in edges]
    else:
        raise ValueError("contacts: give the contacts (with theta) or polygon and edges")
    g = _grasp(answer, grasp)
    chosen = set(g.get("grasp", []))
    phi = math.atan(mu) if mu > 0 else 0.0
    ax = _new_axes(ax)
    t = np.linspace(0, 2 * np.pi, 181)
    ax.plot(np.cos(t), np.sin(t), color="0.85", lw=0.8)
    for i, th in enumerate(thetas):
        if phi > 0:
            wedge = np.linspace(th - phi, th + phi, 20)
            pts = np.vstack([[0, 0], np.column_stack([np.cos(wedge), np.sin(wedge)])])
            ax.add_patch(
                Polygon(pts, closed=True, facecolor=COLORS[i % len(COLORS)], alpha=0.12, lw=0)
            )
    for label, (i, a) in _primitive_directions(thetas, mu).items():
        f = np.array([math.cos(a), math.sin(a)])
        used = label in chosen
        color = COLORS[i % len(COLORS)] if used else "0.6"
        ax.plot(
            [0, f[0]],
            [0, f[1]],
            color=color,
            lw=1.8 if used else 0.9,
            ls="-" if used else "--",
            gid=f"primitive-{label}",
        )
        ax.annotate(
            "",
            xy=f,
            xytext=0.9 * f,
            arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.0, "shrinkA": 0, "shrinkB": 0},
        )
        ax.annotate(
            f"ω{label}",
            f,
            xytext=(13 * f[0], 13 * f[1]),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=8.5,
            color=color,
            fontweight="bold" if used else "normal",
        )
    ax.plot(0, 0, "k+", ms=8)
    ax.set_aspect("equal")
    ax.set_xlim(-1.45, 1.45)
    ax.set_ylim(-1.45, 1.45)
    ax.set_xlabel("f_x (unit forces)")
    ax.set_ylabel("f_y")
    ax.set_title(f"Primitive forces (μ = {mu:g}); grasp {_grasp_name(g)}", fontsize=10)
    # No legend: it would hide the arrows' labels, which carry the same names.
    ax.text(
        0.02,
        0.02,
        "solid: the grasp's primitive wrenches\ndashed: the others; shaded: friction cones",
        transform=ax.transAxes,
        fontsize=7,
        va="bottom",
        bbox={"facecolor": "white", "alpha": 0.85, "edgecolor": "0.8"},
    )
    ax.grid(alpha=0.3)
    return ax


# --------------------------------------------------------------------------------------
# Combined figures of the command line's --plot
# --------------------------------------------------------------------------------------


def _grid(n: int, cols: int, size: tuple) -> tuple[Figure, int, int]:
    """A figure for n panels of ``size`` inches in rows of ``cols``, with fixed margins in
    inches (a layout engine would double the drawing time)."""
    cols = min(n, cols)
    rows = math.ceil(n / cols)
    top, bottom, left, right = 0.75, 0.55, 0.75, 0.25
    width, height = size[0] * cols, size[1] * rows + top
    fig = Figure(figsize=(width, height))
    fig.subplots_adjust(
        left=left / width,
        right=1 - right / width,
        bottom=bottom / height,
        top=1 - top / height,
        wspace=0.28,
        hspace=0.4,
    )
    return fig, rows, cols


def _suptitle(fig: Figure, text: str) -> None:
    fig.suptitle(text, fontsize=12, y=1 - 0.15 / fig.get_figheight(), va="top")


def fourth_finger_figure(
    document: Mapping,
    answer: Any,
    title: str | None = None,
    geometry: Mapping | None = None,
) -> Figure:
    """The figure of one fourth-finger problem, one panel each: D(τ4) and Q (when the
    answer has a ``profile``), the object (a geometric document, or ``geometry``), the
    force subspace and the wrench space (when the answer has ``wrenches``).

    ``geometry`` = keyword arguments of :func:`plot_fourth_finger_object` (``polygon``,
    ``fingers``, ``fourth_edge``, ``tau_range``, ``center_of_mass``) to draw a
    wrench-level problem on an object, e.g. a paper example on the paper object.
    """
    if geometry is None and "polygon" in document:
        geometry = {
            "polygon": document["polygon"],
            "fingers": document.get("fingers", []),
            "center_of_mass": document.get("center_of_mass"),
        }
    panels = []
    if _get(answer, "profile") is not None:
        panels.append("faces")
    if geometry is not None:
        panels.append("object")
    if _get(answer, "wrenches") is not None:
        panels += ["force", "wrench"]
    if not panels:
        panels = ["empty"]
    fig, rows, cols = _grid(len(panels), 2 if len(panels) == 4 else 3, (6.0, 4.6))
    for k, name in enumerate(panels):
        proj = "3d" if name == "wrench" else None
        ax = fig.add_subplot(rows, cols, k + 1, projection=proj)
        if name == "faces":
            plot_face_distances(answer, ax)
        elif name == "object":
            geo = dict(geometry)
            plot_fourth_finger_object(geo.pop("polygon"), answer, ax, **geo)
        elif name == "force":
            plot_force_space(answer, ax)
        elif name == "wrench":
            plot_wrench_space(answer, ax)
        else:
            ax.set_axis_off()
            ax.text(
                0.5,
                0.5,
                _get(answer, "reason") or "no answer to draw",
                ha="center",
                va="center",
                wrap=True,
            )
    _suptitle(fig, title or _fourth_finger_title(answer))
    return fig


def _fourth_finger_title(answer: Any) -> str:
    if _get(answer, "tau_opt") is None:
        return "Fourth finger: infeasible"
    return (
        f"Fourth finger: case {_get(answer, 'case')}, τ4 = {_fmt(_get(answer, 'tau_opt'))}, "
        f"Q = {_fmt(_get(answer, 'quality'))}"
    )


def regions_figure(
    document: Mapping,
    answer: Any,
    title: str | None = None,
    geometry: Mapping | None = None,
) -> Figure:
    """The figure of one regions problem: the regions on the object (a polygon document,
    or ``geometry``), the box in τ_n space and, with friction, the primitive forces of the
    best grasp.

    ``geometry`` = keyword arguments of :func:`plot_regions` (``polygon``, ``edges``,
    ``tau_ranges``, ``center_of_mass``) to draw a wrench-level problem on an object.
    """
    mu = float(document.get("mu", 0.0) or 0.0)
    best = _get(answer, "best")
    if best is None:
        fig = Figure(figsize=(6, 2.5))
        ax = fig.add_subplot()
        ax.set_axis_off()
        ax.text(
            0.5,
            0.5,
            "No force-closure grasp:\n" + str(_get(answer, "reason", "")),
            ha="center",
            va="center",
            wrap=True,
        )
        return fig
    if geometry is None and "polygon" in document:
        geometry = {
            "polygon": document["polygon"],
            "edges": list(document["edges"]),
            "center_of_mass": document.get("center_of_mass"),
        }
    if geometry is not None and geometry.get("tau_ranges") is None:
        com = geometry.get("center_of_mass")
        ranges = [sorted(edge_torques(geometry["polygon"], e, com)) for e in geometry["edges"]]
    elif geometry is not None:
        ranges = geometry["tau_ranges"]
    else:
        ranges = [[c["tau_min"], c["tau_max"]] for c in document["contacts"]]
    panels = (["object"] if geometry is not None else []) + ["box"]
    if mu > 0:
        panels.append("primitives")
    fig, rows, cols = _grid(len(panels), 3, (5.4, 4.8))
    n = len(best["regions"])
    for k, name in enumerate(panels):
        proj = "3d" if name == "box" and n == 3 else None
        ax = fig.add_subplot(rows, cols, k + 1, projection=proj)
        if name == "object":
            geo = dict(geometry)
            plot_regions(geo.pop("polygon"), answer, ax, mu=mu or None, **geo)
        elif name == "box":
            plot_region_box(answer, ax, tau_ranges=ranges)
        elif geometry is not None and "contacts" not in document:
            plot_primitive_wrenches(
                answer, mu, polygon=geometry["polygon"], edges=geometry["edges"], ax=ax
            )
        else:
            plot_primitive_wrenches(answer, mu, contacts=document["contacts"], ax=ax)
    _suptitle(
        fig,
        title
        or f"Independent regions: best grasp {_grasp_name(best)}, "
        f"L = {_fmt(best['min_length'])} ({TAU_UNIT})",
    )
    return fig


FIGURES: dict[str, Callable[[Mapping, Any], Figure]] = {
    "fourth-finger": fourth_finger_figure,
    "regions": regions_figure,
}

PLOT_FORMATS = (".png", ".svg")


def _numbered(path: str, k: int, n: int) -> str:
    root, ext = os.path.splitext(path)
    return f"{root}-{k + 1:0{len(str(n))}d}{ext}"


class Progress:
    """A one-line progress bar on stderr, shown only once the work has run for ``delay`` s
    and only on a terminal (so pipes and logs stay clean)."""

    def __init__(self, total: int, label: str, stream=None, delay: float = 1.0):
        self.total, self.label, self.delay = total, label, delay
        self.stream = sys.stderr if stream is None else stream
        self.start = time.perf_counter()
        self.shown = False
        self.enabled = total > 1 and getattr(self.stream, "isatty", lambda: False)()

    def update(self, done: int) -> None:
        if not self.enabled or time.perf_counter() - self.start < self.delay:
            return
        width = 30
        filled = round(width * done / self.total)
        self.stream.write(
            f"\r{self.label} [{'#' * filled}{'.' * (width - filled)}] {done}/{self.total}"
        )
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()


def save_plots(command: str, document: str | Mapping | Sequence, path: str) -> list[str]:
    """Solve ``document`` with ``command`` and write its figure to ``path``.

    The format follows the extension (``.png`` or ``.svg``). A document that is an array
    of problems gives one file per problem, numbered from 1 before the extension
    (``plot.png`` → ``plot-1.png``, ``plot-2.png``, …). For ``fourth-finger`` the document
    is solved with ``"samples"`` (:data:`PROFILE_SAMPLES` unless it sets its own) to draw
    the D(τ4) curves. Returns the paths written. Bad input raises :class:`Grasp2dError`.
    """
    from grasp2d._document import invalid
    from grasp2d.api import run

    if command not in FIGURES:
        raise invalid("--plot", f"is not available for {command}")
    ext = os.path.splitext(path)[1].lower()
    if ext not in PLOT_FORMATS:
        raise invalid("--plot", f"{path}: the file name must end in .png or .svg")
    doc = json.loads(document) if isinstance(document, str) else document
    problems = list(doc) if isinstance(doc, list) else [doc]
    if command == "fourth-finger":
        problems = [
            {**p, "samples": p.get("samples", PROFILE_SAMPLES)} if isinstance(p, Mapping) else p
            for p in problems
        ]
    answers = run(command, problems if isinstance(doc, list) else problems[0])
    answers = answers if isinstance(doc, list) else [answers]
    paths = (
        [path]
        if not isinstance(doc, list)
        else [_numbered(path, k, len(problems)) for k in range(len(problems))]
    )
    progress = Progress(len(problems), f"grasp2d: plotting to {path}")
    for k, (problem, answer, out) in enumerate(zip(problems, answers, paths, strict=True)):
        fig = FIGURES[command](problem, answer)
        try:
            fig.savefig(out, dpi=100)
        except OSError as e:
            raise invalid("--plot", f"cannot write {out}: {e.strerror or e}") from None
        progress.update(k + 1)
    progress.close()
    return paths
