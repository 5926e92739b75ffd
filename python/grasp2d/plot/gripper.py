"""The figures of a parallel-jaw gripper (docs/gripper.md): the object, the two jaws at their
pose (plates across the closing line, outside the object), the closing line, the opening and
the contacts with their friction cones."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Polygon as PolygonPatch

from grasp2d.plot._common import _fmt, _get
from grasp2d.plot._object import _size, _vertices, plot_object


def _drawn(c: Any) -> dict:
    """A contact for plot_object: its edge and t, and with finite pads its own normal."""
    d = {"edge": c["edge"], "t": c["t"]}
    n = c.get("normal") if hasattr(c, "get") else None
    if n is not None:
        d["alpha"] = float(np.arctan2(n[1], n[0]))
    return d


def plot_jaw(
    polygon: Any,
    answer: Any,
    ax: Axes | None = None,
    center_of_mass: Any | None = None,
    mu: float | None = None,
    pad: float | None = None,
    obstacles: Any | None = None,
) -> Axes:
    """A jaw grasp of a ``check`` (with ``jaw``) or ``synthesize`` (with ``gripper``) answer
    on ``polygon``: the closing line (dashed) at ``jaw.angle``, ``jaw.offset``, the jaws as two
    plates ``pad`` wide (default the document's ``pad_width`` when given, else 15 % of the
    object) centred on the line and touching the object from outside, the
    opening between them, the contacts' forces and friction cones (with ``mu``), and the
    ``obstacles`` (rings of points, hatched) the jaws' approach must miss."""
    contacts = _get(answer, "contacts") or []
    ax = plot_object(
        polygon,
        ax=ax,
        center_of_mass=center_of_mass,
        contacts=[_drawn(c) for c in contacts],
        mu=mu if mu else None,
    )
    extra = []
    for k, ring in enumerate(obstacles or []):
        r = np.asarray(ring, dtype=float)
        extra.append(r)
        ax.add_patch(
            PolygonPatch(
                r,
                closed=len(r) > 2,
                fc="0.85",
                ec="0.3",
                hatch="///",
                lw=1.5,
                zorder=1,
                label="obstacles" if k == 0 else None,
            )
        )
    jaw = _get(answer, "jaw")
    if jaw is None:
        ax.set_title(f"no jaw grasp: {_get(answer, 'reason', '')}", fontsize=9, wrap=True)
        return ax
    angle, offset = float(jaw["angle"]), float(jaw["offset"])
    u = np.array([np.cos(angle), np.sin(angle)])
    w = np.array([-u[1], u[0]])
    v = _vertices(polygon)
    size = _size(v)
    pad = 0.15 * size if pad is None else pad
    s = v @ u
    lo, hi = float(s.min()), float(s.max())
    reach = 0.25 * size
    line = [offset * w + (lo - reach) * u, offset * w + (hi + reach) * u]
    ax.plot(*np.transpose(line), "--", color="0.35", lw=1, zorder=2, label="closing line")
    if len(contacts) >= 2:
        thick = 0.04 * size
        sc = [float(np.dot(np.asarray(c["point"], dtype=float), u)) for c in contacts]
        for k, (s_jaw, sign) in enumerate(((min(sc), -1.0), (max(sc), 1.0))):
            # The plate centred on the closing line, its face at the jaw's s, its body outside.
            p = offset * w + s_jaw * u
            face = [p - 0.5 * pad * w, p + 0.5 * pad * w]
            back = [q + sign * thick * u for q in face[::-1]]
            ax.add_patch(
                PolygonPatch(
                    np.array([*face, *back]),
                    closed=True,
                    fc="0.55",
                    ec="0.2",
                    alpha=0.85,
                    zorder=6,
                    label="jaws" if k == 0 else None,
                )
            )
            ax.annotate(
                "",
                p + sign * 2.5 * thick * u,
                p + sign * 5.5 * thick * u,
                arrowprops={"arrowstyle": "->", "color": "0.2", "lw": 1.2},
                zorder=6,
            )
        mid = offset * w + 0.5 * (min(sc) + max(sc)) * u + 0.06 * size * w
        ax.annotate(
            f"opening {_fmt(jaw.get('opening'), 4)}",
            mid,
            ha="center",
            fontsize=8,
            color="0.2",
            rotation=float(np.degrees(np.arctan2(u[1], u[0]) % np.pi)) if abs(u[0]) > 1e-9 else 90,
            rotation_mode="anchor",
        )
    q = _get(answer, "quality", 0.0)
    m = jaw.get("min_mu")
    title = (
        f"jaw at angle {_fmt(angle, 4)}, offset {_fmt(offset, 4)}: Q {_fmt(q, 4)}, "
        f"needs μ > {_fmt(m, 4) if m is not None else '∞'}"
    )
    if _get(answer, "upper_bound") is not None:
        state = "certified" if _get(answer, "certified") else "not certified"
        title += f" (bound {_fmt(_get(answer, 'upper_bound'), 4)}, {state})"
    if _get(answer, "reason"):
        title += f"\n{_get(answer, 'reason')}"
    ax.set_title(title, fontsize=9, wrap=True)
    ax.legend(fontsize=7, loc="best")
    pts = np.vstack([v, np.asarray(line), *extra])
    margin = 0.08 * size
    ax.set_xlim(pts[:, 0].min() - margin, pts[:, 0].max() + margin)
    ax.set_ylim(pts[:, 1].min() - margin, pts[:, 1].max() + margin)
    ax.set_aspect("equal")
    return ax
