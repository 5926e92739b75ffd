"""The figures of paper 000 (the optimal fourth finger): the face distances D(τ4) and
Q(τ4) (Figures 4-8 a), the object with the fingers and the optimum (Figures 4-8 b), the
wrench space P1 with its inscribed ball and the force subspace P_f (Figure 2), and the
combined figure of one fourth-finger problem."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from grasp2d.plot._common import (
    COLORS,
    FEASIBLE,
    TAU_UNIT,
    WRENCH_UNIT,
    _fmt,
    _get,
    _grid,
    _interval,
    _new_axes,
    _require,
    _style_3d,
    _suptitle,
)
from grasp2d.plot._object import (
    _com,
    _edge,
    _legend_room,
    _shape,
    _size,
    edge_torques,
    inward_normal,
    plot_object,
    tau_to_point,
)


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
    ``center_of_mass`` defaults to the area centroid, as in the documents. ``polygon`` may
    have holes (``{"exterior", "holes"}``, edges numbered over every ring): a finger on a hole
    edge pushes from inside the hole, into the material.
    """
    shape = _shape(polygon)
    v = shape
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
    size = _size(shape.exterior)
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


def _cross(p: np.ndarray, f: np.ndarray) -> float:
    return float(p[0] * f[1] - p[1] * f[0])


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
