"""Polygon-level batches: n grasps (or fourth-finger problems) on one polygon, the contacts given
as numpy arrays of ``(edge, t)`` or of points, λ, μ and the margin per row allowed (issue 11).

The polygon is any form the documents take, holes included (a shapely Polygon with interiors,
``{"exterior": …, "holes": […]}``, WKT, GeoJSON, a file): its edges are numbered as
:func:`grasp2d.load_polygon` numbers them, the exterior first and then hole by hole, so a
contact on a hole's edge (an internal grasp) is an edge index like any other.

Each row is the problem of the scalar :func:`grasp2d.check` / :func:`grasp2d.fourth_finger` call
with ``polygon=`` on the same polygon (cleaned as :func:`grasp2d.load_polygon` cleans it, so edge
indices are those of its ``edges``), solved in Rust with the GIL released over the cores. A row
whose contact, λ or margin is refused gets ``status`` 2 and its ``reason``; the others are
answered. ``lambda_`` is the metric factor λ of the documents' ``"lambda"``: a number or one
value per row, by default (``None``) 1/r_max of the cleaned polygon, the documents' ``"auto"``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from grasp2d import _core
from grasp2d._document import dumps, invalid
from grasp2d.api import polygon_source
from grasp2d.batch import BatchResult, _float, _float_array, _reasons


@dataclass(frozen=True)
class PolygonBatchResult(BatchResult):
    """:class:`grasp2d.BatchResult` with ``t`` (the optimum's parameter on the fourth edge, NaN
    where infeasible) and ``point`` (n, 2) of each optimum."""

    t: np.ndarray
    point: np.ndarray


def _int_array(value: Any, name: str) -> np.ndarray:
    array = np.asarray(value)
    if array.dtype.kind not in "iu":
        raise invalid(name, f"must be an integer array (edge indices), got dtype {array.dtype}")
    if array.dtype.kind == "u" and array.size and int(array.max()) > np.iinfo(np.int64).max:
        raise invalid(name, "has an edge index beyond int64")
    return np.ascontiguousarray(array, dtype=np.int64)


def _per_row(value: Any, name: str, n: int) -> np.ndarray:
    array = _float_array(value, name)
    if array.ndim == 0:
        return np.full(n, float(array))
    if array.shape != (n,):
        raise invalid(name, f"must be a number or have shape ({n},), got {array.shape}")
    return np.ascontiguousarray(array)


def _contacts(
    edge: Any, t: Any, points: Any, fingers: int | None
) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None, int]:
    """The contact arrays as the core takes them, and the number of rows."""
    if points is not None:
        if edge is not None or t is not None:
            raise invalid("points", "give either edge and t, or points")
        p = np.ascontiguousarray(_float_array(points, "points"))
        return None, None, p, (len(p) if p.ndim == 3 else 0)
    if edge is None or t is None:
        raise invalid("edge" if edge is None else "t", "is required (or give points)")
    e = _int_array(edge, "edge")
    tt = np.ascontiguousarray(_float_array(t, "t"))
    return e, tt, None, (len(e) if e.ndim == 2 else 0)


def _vertices(
    polygon: Any, center_of_mass: Sequence[float] | None, lambda_: Any
) -> tuple[np.ndarray, list[np.ndarray], Any, Any]:
    """The cleaned exterior and holes, the centre of mass as given and λ: ``None`` is the
    documents' default, 1/r_max of the cleaned polygon (docs/conventions.md, "Units"). The
    polygon is read and cleaned as :func:`grasp2d.load_polygon` does, by the JSON front end's
    reading of a ``polygon`` document (``_core.Polygon.from_document``), without building
    its answer (every edge's record)."""
    document: dict[str, Any] = {"polygon": polygon_source(polygon)}
    if center_of_mass is not None:
        document["center_of_mass"] = center_of_mass
    clean = _core.Polygon.from_document(document)
    if clean is NotImplemented:
        clean = _core.Polygon.from_document(dumps(document))
    com = None if center_of_mass is None else [float(x) for x in center_of_mass]
    if lambda_ is None:
        lambda_ = clean.auto_lambda
        if lambda_ is None:
            raise invalid("lambda_", "1/r_max of this polygon is outside [1e-9, 1e9]: give lambda_")
    return clean.exterior, clean.holes, com, lambda_


def _mu(value: Any, n: int) -> float | np.ndarray:
    """μ as the core takes it: a number (checked for the whole batch) or (n,) float64 (each
    row checked as ``mu[i]``, refusing only that row)."""
    array = _float_array(value, "mu")
    if array.ndim == 0:
        return float(array)
    if array.shape != (n,):
        raise invalid("mu", f"must be a number or have shape ({n},), got {array.shape}")
    return np.ascontiguousarray(array)


def check_polygon_batch(
    polygon: Any,
    edge: Any = None,
    t: Any = None,
    *,
    points: Any = None,
    mu: Any = 0.0,
    lambda_: Any = None,
    convention: str = "exact",
    center_of_mass: Sequence[float] | None = None,
    snap_tolerance: float | None = None,
) -> dict[str, np.ndarray]:
    """Force closure and Q of n grasps of k contacts on one polygon (loop in Rust).

    Contacts: ``edge`` (n, k) integer edge indices with ``t`` (n, k) parameters in [0, 1], or
    ``points`` (n, k, 2), each snapped to its nearest edge (within ``snap_tolerance``, default
    1e-6 of the polygon's extent); edge indices count the holes' edges after the exterior's
    (those of :func:`grasp2d.load_polygon`). ``convention`` and ``center_of_mass`` are as in
    :func:`grasp2d.check`; ``mu`` a number (an invalid one is an error) or an (n,) array (an
    invalid ``mu[i]`` refuses row i only); ``lambda_`` a number or (n,) array, by default
    1/r_max as in the documents.
    Returns a dict of arrays of length n: ``force_closure``, ``uncertain`` (bool), ``quality``
    (NaN on a refused row), ``status`` (int8: 0 answered, 2 the row was refused) and ``reason``
    (object array of str, "" where answered); row i equals
    ``check(polygon=polygon, contacts=list(zip(edge[i], t[i])), mu=mu[i], lambda_=lambda_[i])``.

    >>> sq = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> out = check_polygon_batch(sq, [[0, 2], [0, 1]], [[0.5, 0.5], [0.5, 0.5]], mu=0.5)
    >>> out["force_closure"].tolist(), out["status"].tolist()
    ([True, False], [0, 0])
    """
    e, tt, p, n = _contacts(edge, t, points, None)
    vertices, holes, com, lambda_ = _vertices(polygon, center_of_mass, lambda_)
    out = _core.check_polygon_batch(
        vertices,
        _per_row(lambda_, "lambda_", n),
        e,
        tt,
        p,
        _mu(mu, n),
        com,
        convention,
        None if snap_tolerance is None else _float(snap_tolerance, "snap_tolerance"),
        holes,
    )
    status = out["status"]
    result = {name: out[name] for name in ("force_closure", "quality", "uncertain", "status")}
    result["reason"] = _reasons(len(status), out["reason_rows"], out["reasons"])
    return result


def fourth_finger_polygon_batch(
    polygon: Any,
    edge: Any = None,
    t: Any = None,
    *,
    fourth_edge: Any,
    points: Any = None,
    lambda_: Any = None,
    margin: Any = 0.0,
    center_of_mass: Sequence[float] | None = None,
    snap_tolerance: float | None = None,
) -> PolygonBatchResult:
    """The optimal fourth finger of n problems on one polygon (loop in Rust).

    Three fingers per row: ``edge`` (n, 3) with ``t`` (n, 3), or ``points`` (n, 3, 2);
    ``fourth_edge`` (n,) the edge of each fourth finger; ``lambda_`` and ``margin`` numbers or
    (n,) arrays (``lambda_`` by default 1/r_max, as in the documents); edge indices, also
    ``fourth_edge``'s, count the holes' edges after the exterior's. Returns the
    :class:`grasp2d.BatchResult` of :func:`grasp2d.fourth_finger_batch`
    with two more fields: ``t`` (the optimum's parameter on the fourth edge, NaN where
    infeasible) and ``point`` (n, 2). Row i equals ``fourth_finger(polygon=polygon,
    fingers=list(zip(edge[i], t[i])), fourth_edge=fourth_edge[i], lambda_=…, margin=…)``.

    >>> import grasp2d
    >>> b = fourth_finger_polygon_batch(grasp2d.paper_object(), [[0, 4, 6]], [[0.5, 0.5, 0.5]],
    ...                                 fourth_edge=[5])
    >>> b.status.tolist(), b.feasible.tolist(), b.point.shape
    ([0], [True], (1, 2))
    """
    e, tt, p, n = _contacts(edge, t, points, 3)
    vertices, holes, com, lambda_ = _vertices(polygon, center_of_mass, lambda_)
    fourth = _int_array(fourth_edge, "fourth_edge")
    out = _core.fourth_finger_polygon_batch(
        vertices,
        fourth,
        _per_row(lambda_, "lambda_", n),
        _per_row(margin, "margin", n),
        e,
        tt,
        p,
        com,
        None if snap_tolerance is None else _float(snap_tolerance, "snap_tolerance"),
        holes,
    )
    fields = {
        name: out[name]
        for name in ("tau_opt", "quality", "case", "feasible", "degenerate", "fc_range", "q_f")
    }
    fields["status"] = out["status"]
    fields["reason"] = _reasons(n, out["reason_rows"], out["reasons"])
    result = PolygonBatchResult(**fields, t=out["t"], point=out["point"])
    for name in result.__dataclass_fields__:
        getattr(result, name).flags.writeable = False
    return result
