"""The figure of ``grasp2d check --plot``: the object of a polygon document with the grasp's
contacts, their inward forces and friction cones, and the verdict (force closure, Q) in the
title. Contacts on a hole's edges (internal grasps, issue 10) push from inside the hole."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from grasp2d import _core
from grasp2d.plot._common import _fmt, _get
from grasp2d.plot._object import plot_object


def plot_check(
    polygon: Any,
    answer: Any,
    ax: Axes | None = None,
    center_of_mass: Any | None = None,
    mu: float | None = None,
) -> Axes:
    """The contacts of a polygon ``check`` answer (its ``contacts``: ``edge``, ``t``,
    ``point``) on ``polygon`` (an array, or ``{"exterior", "holes"}``), each with its force
    along the edge's inward normal and, with ``mu``, its friction cone; an unreachable contact
    (``"reachable": false``) is labelled so."""
    contacts = _get(answer, "contacts")
    if contacts is None:
        raise ValueError("contacts: the answer has none (a wrench-level check has no object)")
    drawn = [
        {
            "edge": c["edge"],
            "t": c["t"],
            "label": str(i + 1) + ("" if c.get("reachable", True) else " (unreachable)"),
        }
        for i, c in enumerate(contacts)
    ]
    ax = plot_object(polygon, ax=ax, center_of_mass=center_of_mass, contacts=drawn, mu=mu or None)
    if _get(answer, "force_closure"):
        title = f"force closure: Q {_fmt(_get(answer, 'quality'), 4)}"
    else:
        title = f"not force closure (rank {_get(answer, 'rank')})"
    if _get(answer, "uncertain"):
        title += ", uncertain (Q within rounding of 0)"
    ax.set_title(title, fontsize=10)
    return ax


def check_figure(document: Mapping, answer: Any) -> Figure:
    """The figure of one polygon ``check`` problem (:func:`plot_check`). A wrench-level
    document (contacts by θ and τ, or raw wrenches) has no object to draw: an error naming
    ``--plot``."""
    if not isinstance(document, Mapping) or "polygon" not in document:
        reason = (
            "the check figure draws a grasp on a polygon; this document is wrench-level "
            "(no polygon): run it without --plot"
        )
        err = _core.Grasp2dError(f"--plot: {reason}")
        err.field, err.reason = "--plot", reason
        raise err
    if _get(answer, "robust") is not None:
        # Issue 23: the worst case on the object and Q along each finger's interval.
        from grasp2d.plot.robust import robust_figure

        return robust_figure(document, answer)
    fig = Figure(figsize=(6.4, 5.6), layout="constrained")
    ax = fig.add_subplot()
    mu = document.get("mu")
    if "jaw" in document:
        from grasp2d.plot.gripper import plot_jaw

        plot_jaw(
            document["polygon"],
            answer,
            ax=ax,
            center_of_mass=document.get("center_of_mass"),
            mu=float(mu) if mu else None,
            obstacles=document.get("obstacles"),
            pad=(document.get("gripper") or {}).get("pad_width") or None,
        )
        fig.suptitle(
            f"check: parallel jaw, μ {document.get('mu', 0)}, "
            f"λ {_fmt(_get(answer, 'lambda'), 4)}",
            fontsize=10,
        )
        return fig
    plot_check(
        document["polygon"],
        answer,
        ax=ax,
        center_of_mass=document.get("center_of_mass"),
        mu=float(mu) if mu else None,
    )
    n = len(_get(answer, "contacts") or [])
    fig.suptitle(
        f"check: {n} contacts, μ {document.get('mu', 0)}, λ {_fmt(_get(answer, 'lambda'), 4)}",
        fontsize=10,
    )
    return fig
