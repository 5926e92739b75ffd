"""The figures of ``grasp2d synthesize`` (docs/synthesis.md): the best grasp and the other
top grasps on the object, and the search's lower and upper bounds against time."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from grasp2d.plot._common import _fmt, _get, _new_axes
from grasp2d.plot._object import _shape, plot_object
from grasp2d.plot.paper001 import regions_figure

#: Other grasps of ``grasps`` drawn beside the best one (their contact points only).
MAX_OTHER_GRASPS = 5

# The other grasps' colours: none of the fingers' (COLORS), so a marker is never read as one.
OTHER_COLORS = ("tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")


def plot_synthesis(
    polygon: Any,
    answer: Any,
    ax: Axes | None = None,
    center_of_mass: Any | None = None,
    mu: float | None = None,
    others: int = MAX_OTHER_GRASPS,
    finger_radius: float | None = None,
) -> Axes:
    """The best grasp of a ``synthesize`` answer on ``polygon``: its contacts with their
    forces (and friction cones with ``mu``), and the contact points of up to ``others`` of
    the next grasps of ``grasps`` as small numbered markers (grasp 2, 3, …). With
    ``finger_radius`` each fingertip is drawn as its disc, touching the contact from outside."""
    contacts = _get(answer, "contacts") or []
    ax = plot_object(
        polygon,
        ax=ax,
        center_of_mass=center_of_mass,
        contacts=[{"edge": c["edge"], "t": c["t"]} for c in contacts],
        mu=mu if mu else None,
    )
    if finger_radius and contacts:
        _fingertips(ax, polygon, contacts, float(finger_radius), center_of_mass)
    grasps = _get(answer, "grasps") or []
    for k, g in enumerate(grasps[1 : 1 + others], start=2):
        pts = np.asarray([c["point"] for c in g["contacts"]], dtype=float)
        color = OTHER_COLORS[(k - 2) % len(OTHER_COLORS)]
        ax.plot(
            pts[:, 0],
            pts[:, 1],
            "o",
            ms=5,
            mfc="none",
            mec=color,
            mew=1.2,
            zorder=5,
            label=f"grasp {k}: Q {_fmt(g['quality'], 4)} "
            + ("(certified)" if g["certified"] else "(best found on its edges)"),
        )
        for p in pts:
            ax.annotate(
                str(k), p, xytext=(4, 4), textcoords="offset points", fontsize=7, color=color
            )
    q, ub = _get(answer, "quality", 0.0), _get(answer, "upper_bound", 0.0)
    state = "certified" if _get(answer, "certified") else "not certified"
    title = f"best grasp: Q {_fmt(q, 4)} ≤ bound {_fmt(ub, 4)} ({state})"
    if not contacts:
        title = f"no force-closure grasp: {_get(answer, 'reason', '')}"
    ax.set_title(title, fontsize=9, wrap=True)
    if len(grasps) > 1 or (finger_radius and contacts):
        ax.legend(fontsize=7, loc="best")
    return ax


def _fingertips(
    ax: Axes, polygon: Any, contacts: list, radius: float, center_of_mass: Any | None
) -> None:
    """Each contact's round fingertip: the disc of ``radius`` centred on the outward normal."""
    from matplotlib.patches import Circle

    from grasp2d.plot._object import _edges

    normals = np.asarray(_edges(polygon, center_of_mass)["normal"], dtype=float)
    for k, c in enumerate(contacts):
        p = np.asarray(c["point"], dtype=float)
        # The core's normal points into the material: the disc sits on the other side.
        centre = p - radius * normals[c["edge"]]
        ax.add_patch(
            Circle(
                tuple(centre),
                radius,
                fill=False,
                ec="0.35",
                lw=1.0,
                ls="--",
                zorder=4,
                label=f"fingertip, radius {_fmt(radius, 4)}" if k == 0 else None,
            )
        )


def plot_bounds(answer: Any, ax: Axes | None = None) -> Axes:
    """The search's history (``trace``): the best Q found (lower bound) and the upper bound
    against seconds, with the final gap."""
    ax = _new_axes(ax)
    trace = np.asarray(_get(answer, "trace") or [], dtype=float).reshape(-1, 3)
    if len(trace):
        t = np.maximum(trace[:, 0], 1e-6)
        ax.step(t, trace[:, 2], where="post", color="tab:red", label="upper bound")
        ax.step(t, trace[:, 1], where="post", color="tab:blue", label="best Q found")
        ax.set_xscale("log")
        top = float(np.max(trace[:, 2]))
        ax.set_ylim(0, 1.05 * top if top > 0 else 1)
    ax.set_xlabel("seconds")
    ax.set_ylabel("Q (wrench-space distance)")
    ax.set_title(f"bounds against time: gap {_fmt(_get(answer, 'gap', 0.0), 6)}", fontsize=9)
    ax.grid(alpha=0.3)
    # No trace (no search ran: e.g. too few frictionless fingers) leaves nothing to name.
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="lower right")
    return ax


def synthesis_figure(document: Mapping, answer: Any) -> Figure:
    """The figure of ``grasp2d synthesize --plot``: :func:`plot_synthesis` beside
    :func:`plot_bounds`; for ``"objective": "regions"`` the regions figure of paper 001
    (:func:`grasp2d.plot.regions_figure`) of the edge set chosen."""
    if _get(answer, "objective") == "regions":
        s = _get(answer, "stats") or {}
        edges = _get(answer, "edges")
        return regions_figure(
            {**document, "edges": edges or []},
            answer,
            title=f"synthesize, objective regions: edges {edges}, "
            f"L = {_fmt(_get(answer, 'min_length'))}; {s.get('solved', 0)} of "
            f"{s.get('edge_sets', 0)} edge sets solved ({s.get('pruned_by_bound', 0)} pruned "
            "by the bound on L)",
        )
    if "gripper" in document or _get(answer, "objective") == "min_mu":
        from grasp2d.plot.gripper import plot_jaw

        fig = Figure(figsize=(6.8, 5.8), layout="constrained")
        ax = fig.add_subplot()
        polygon = _shape(document["polygon"])
        com = document.get("center_of_mass")
        if _get(answer, "jaw") is not None or "gripper" in document:
            plot_jaw(
                polygon,
                answer,
                ax=ax,
                center_of_mass=com,
                mu=document.get("mu"),
                obstacles=document.get("obstacles"),
            )
        else:
            plot_synthesis(polygon, answer, ax=ax, center_of_mass=com, mu=document.get("mu"))
            ax.set_title(
                f"least friction: μ* {_fmt(_get(answer, 'min_mu'), 4)} ≥ bound "
                f"{_fmt(_get(answer, 'lower_bound'), 4)}",
                fontsize=9,
            )
        s = _get(answer, "stats") or {}
        what = "least friction" if _get(answer, "objective") == "min_mu" else "best Q"
        fig.suptitle(
            f"synthesize, {what}: μ {document.get('mu', 0)}, {s.get('boxes', 0)} boxes, "
            f"{_fmt(s.get('seconds'), 3)} s",
            fontsize=10,
        )
        return fig
    fig = Figure(figsize=(12, 5.2), layout="constrained")
    left, right = fig.subplots(1, 2, width_ratios=[1.1, 1])
    polygon = _shape(document["polygon"])
    plot_synthesis(
        polygon,
        answer,
        ax=left,
        center_of_mass=document.get("center_of_mass"),
        mu=document.get("mu"),
        finger_radius=(document.get("finger") or {}).get("radius"),
    )
    plot_bounds(answer, ax=right)
    s = _get(answer, "stats") or {}
    fig.suptitle(
        f"synthesize: {document.get('fingers', 4)} fingers, μ {document.get('mu', 0)}, "
        f"margin {document.get('margin', 0)}; {s.get('edge_sets', 0)} edge sets, "
        f"{s.get('solved', 0)} opened, {s.get('boxes', 0)} boxes, {_fmt(s.get('seconds'), 3)} s",
        fontsize=10,
    )
    return fig
