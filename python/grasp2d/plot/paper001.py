"""The figures of paper 001 (independent regions): the regions on the object's edges
(Figure 4 a), their box in τ_n space (Figure 4 b), the primitive forces of the friction
contacts, and the combined figure of one regions problem."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon, Rectangle

from grasp2d.plot._common import (
    COLORS,
    TAU_UNIT,
    _fmt,
    _get,
    _grid,
    _interval,
    _new_axes,
    _style_3d,
    _suptitle,
)
from grasp2d.plot._object import (
    _alpha,
    _com,
    _legend_room,
    _shape,
    _size,
    edge_torques,
    plot_object,
    tau_to_point,
)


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
    v = _shape(polygon)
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
    _legend_room(ax, _size(v.exterior))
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
        # Any: matplotlib's annotations know only 2-D Axes, so set_zlim is of unknown type.
        setters: tuple[Any, ...] = (ax.set_xlim, ax.set_ylim, ax.set_zlim)
        for d, setter in enumerate(setters):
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
        thetas = [_alpha(polygon, e) for e in edges]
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
