"""The Python API: functions over simple objects (lists, dicts, numpy arrays).

Every function builds the same JSON document the command line reads and runs it through
the Rust core (``grasp2d._core.run``), so the Python API and the CLI give the same answer.
Invalid input raises :class:`grasp2d.Grasp2dError` (a ``ValueError``) whose message starts
with the offending field, e.g. ``fingers[1].alpha: must be a finite number, got nan``.
"""

from __future__ import annotations

import json
import numbers
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from grasp2d import _core, _polygon_io
from grasp2d._answer import Answer, wrap
from grasp2d._document import dumps, invalid, record, records
from grasp2d._progress import SearchBar, SearchProgress, adapter

__all__ = [
    "Answer",
    "BatchResult",
    "CleanPolygon",
    "SearchProgress",
    "check",
    "check_batch",
    "fourth_finger",
    "fourth_finger_batch",
    "load_polygon",
    "paper_object",
    "polygon",
    "regions",
    "run",
    "synthesize",
]

Document = Mapping[str, Any] | Sequence[Mapping[str, Any]] | str


def run(command: str, document: Document) -> Answer | list:
    """Run a command of the command line on a document and return the answer.

    ``command`` is ``"fourth-finger"``, ``"regions"``, ``"check"`` or ``"polygon"``;
    ``document`` is a dict (one problem), a list of dicts (one answer per problem) or the JSON
    text itself. This is exactly what ``grasp2d COMMAND FILE`` does. A ``"polygon": {"file":
    PATH}`` is read here (PATH relative to the working directory).

    >>> doc = {"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
    ...                    {"alpha": 1.570, "tau": 0.4}],
    ...        "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}}
    >>> round(run("fourth-finger", doc).tau_opt, 3)
    -0.938
    """
    if isinstance(document, str):
        text = _polygon_io.resolve_text(document, None)
    else:
        text = dumps(document)
    return wrap(json.loads(_core.run(command, text)))


def _options(lambda_: Any, margin: Any, samples: Any = None) -> dict:
    options = {"margin": margin}
    if lambda_ is not None:
        options["lambda"] = lambda_
    if samples is not None:
        options["samples"] = samples
    return options


def fourth_finger(
    *,
    fingers: Sequence[Any],
    fourth: Any | None = None,
    polygon: Any | None = None,
    fourth_edge: int | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float | str | None = None,
    margin: float = 0.0,
    samples: int | None = None,
) -> Answer:
    """The optimal position of a fourth frictionless finger (paper 000, Proposition 3).

    Two forms, as in the JSON documents of ``grasp2d fourth-finger``:

    * wrench level: ``fingers`` = three ``{"alpha": α, "tau": τ}`` (or ``(α, τ)`` pairs) and
      ``fourth`` = ``{"alpha": α4, "tau_min": τmin, "tau_max": τmax}`` (or a triple), the
      force direction and torque range of the fourth finger's edge;
    * geometric: ``polygon`` (n×2 vertices; edge i runs from vertex i to i + 1), ``fingers`` =
      three ``{"edge": i, "t": t}`` (or ``(i, t)``; t ∈ [0, 1] along the edge) and
      ``fourth_edge`` = j; ``center_of_mass`` defaults to the area centroid.

    ``lambda_`` is the metric factor λ of the wrench (cos α, sin α, λτ): a number, or
    ``"auto"`` = 1/r_max (r_max the largest distance from the centre of mass to a vertex, so
    that the answer does not depend on the unit of length); by default ``"auto"`` with a
    polygon and 1 at wrench level (docs/conventions.md, "Units"). The answer's ``lambda`` is
    the value used. ``margin`` keeps the
    fourth finger that far (in τ units = length) from the edge's ends; ``samples`` = n adds
    the face distances and Q at n points over the edge (for plots).

    Returns an :class:`Answer` with the fields of the JSON answer: ``tau_opt``, ``quality``,
    ``case``, ``degenerate``, ``feasible``, ``fc_range`` (``None`` when empty; an infinite end
    is ``None``), ``fc_range_type``, ``q_f``, ``internal_bounds``, ``face_distances``,
    ``candidates``, ``method``, ``reason``, ``uncertain``, ``wrenches`` and, for geometric
    input, ``point``, ``t`` and ``fourth_edge`` (see the README for each).

    Example 3 of paper 000 (fingers on L12, L56, L78; the fourth on L67):

    >>> r = fourth_finger(fingers=[(0.0, 0.2), (2.774, 1.0), (1.570, 0.4)],
    ...                   fourth=(4.112, -2.463, -0.160))
    >>> round(r.tau_opt, 3), round(r.quality, 3), r.case
    (-0.938, 0.167, 3)
    """
    if polygon is None:
        if fourth is None:
            raise invalid("fourth", "is required (or give polygon and fourth_edge)")
        _no_polygon_options(fourth_edge=fourth_edge, center_of_mass=center_of_mass)
        document = {
            "fingers": records(fingers, "fingers", ("alpha", "tau")),
            "fourth": record(fourth, "fourth", ("alpha", "tau_min", "tau_max")),
            **_options(lambda_, margin, samples),
        }
    else:
        if fourth is not None:
            raise invalid("fourth", "give either fourth (wrench level) or polygon with fourth_edge")
        if fourth_edge is None:
            raise invalid("fourth_edge", "is required with polygon")
        document = {
            "polygon": polygon,
            "fingers": records(fingers, "fingers", ("edge", "t")),
            "fourth_edge": fourth_edge,
            **_options(lambda_, margin, samples),
        }
        if center_of_mass is not None:
            document["center_of_mass"] = center_of_mass
    return cast(Answer, run("fourth-finger", document))


def _friction_options(
    document: dict, mu: Any, lambda_: Any, convention: Any, center_of_mass: Any
) -> dict:
    for key, value in (
        ("mu", mu),
        ("lambda", lambda_),
        ("convention", convention),
        ("center_of_mass", center_of_mass),
    ):
        if value is not None:
            document[key] = value
    return document


def _no_polygon_options(**given: Any) -> None:
    for name, value in given.items():
        if value is not None:
            raise invalid(name, "only applies with polygon")


def regions(
    *,
    contacts: Sequence[Any] | None = None,
    polygon: Any | None = None,
    edges: Sequence[int] | None = None,
    mu: float | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float | str | None = None,
    convention: str | None = None,
    reachable_only: bool | None = None,
    margin: float | None = None,
) -> Answer:
    """Maximal force-closure independent regions (paper 001), as ``grasp2d regions``.

    Two forms:

    * wrench level: ``contacts`` = one ``{"theta": θ, "tau_min": τmin, "tau_max": τmax,
      "tau_t": τt}`` (or a tuple in that order; ``tau_t`` may be left out when ``mu`` is 0)
      per contact — θ the direction of the normal force, [τmin, τmax] the torque range of a
      unit normal force on the contact's edge, τt the torque of the tangential force. The
      torques follow paper 001's convention unless ``convention="exact"``;
    * geometric: ``polygon`` and ``edges`` = the edge index of each contact (may repeat);
      the primitive wrenches are the physically exact ones unless ``convention="paper"``.

    ``mu`` is the friction coefficient (absent or 0: frictionless contacts). ``lambda_`` is
    as in :func:`fourth_finger` (it does not change the regions: force closure is the same for
    every λ > 0; the answer reports it). ``reachable_only=True`` (with ``polygon``) holds each
    contact to a part of its edge that a finger along the normal can reach (non-convex
    objects; the answer adds ``reachable_ranges`` and ``reachable_t``). ``margin`` keeps every
    region that far from the ends of its edge (τ units = length). Returns an
    :class:`Answer` with ``best`` (``None`` when no grasp is force-closure, with ``reason``;
    else ``grasp``, ``min_length`` and ``regions``, one [lo, hi] of τ per contact) and
    ``grasps`` (every non-redundant grasp with a force-closure box, best first).

    The example of paper 001 (three friction contacts, μ = 0.3):

    >>> r = regions(mu=0.3, contacts=[(1.570, -0.603, 2.196, 0.331),
    ...                               (4.112, -2.463, -0.160, 0.083),
    ...                               (4.957, 0.032, 1.204, 0.278)])
    >>> r.best.grasp, round(r.best.min_length, 3)
    (['1r', '1l', '2l', '3r'], 1.172)
    """
    if polygon is None:
        if contacts is None:
            raise invalid("contacts", "is required (or give polygon and edges)")
        _no_polygon_options(
            edges=edges, center_of_mass=center_of_mass, reachable_only=reachable_only
        )
        document: dict[str, Any] = {
            "contacts": records(
                contacts, "contacts", ("theta", "tau_min", "tau_max", "tau_t"), required=3
            )
        }
    else:
        if contacts is not None:
            raise invalid("contacts", "give either contacts (wrench level) or polygon with edges")
        if edges is None:
            raise invalid("edges", "is required with polygon")
        document = {"polygon": polygon, "edges": edges}
        if reachable_only is not None:
            document["reachable_only"] = reachable_only
    if margin is not None:
        document["margin"] = margin
    return cast(
        Answer, run("regions", _friction_options(document, mu, lambda_, convention, center_of_mass))
    )


def check(
    *,
    contacts: Sequence[Any] | None = None,
    wrenches: Any | None = None,
    polygon: Any | None = None,
    mu: float | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float | str | None = None,
    convention: str | None = None,
    metrics: Sequence[str] | None = None,
    task_wrench: Sequence[float] | None = None,
) -> Answer:
    """Force-closure test and Ferrari-Canny quality of a grasp, as ``grasp2d check``.

    ``contacts`` are, at wrench level, ``{"theta": θ, "tau": τ, "tau_t": τt}`` (or tuples;
    ``tau_t`` may be left out when ``mu`` is 0) — θ the direction of the normal force, τ its
    torque; with ``polygon``, ``{"edge": i, "t": t}`` (or ``(i, t)``). ``mu`` and
    ``convention`` are as in :func:`regions`, ``lambda_`` as in :func:`fourth_finger`
    (default ``"auto"`` with a polygon, 1 at wrench level). Up to 1000 contacts. Instead of
    contacts, ``wrenches`` gives the points of wrench space themselves, ``[[fx, fy, τ], …]``
    or a (k, 3) array (no λ, no friction: the columns of a grasp matrix; up to 2000).

    Returns an :class:`Answer` with ``force_closure`` (bool, decided exactly: the origin
    strictly inside the hull of the primitive wrenches; true exactly when ``quality > 0``),
    ``quality`` (Q, 0 when not force-closure), ``uncertain`` (the origin within 1e-12 of the
    largest wrench norm from the hull's boundary, so a perturbation that small could change the
    answer), ``margin`` (of the LP test, informative only; None when it has none), ``rank`` and
    ``wrenches``. ``metrics`` (any of ``"l1"``, ``"linf"``, ``"volume"``, ``"min_singular"``,
    ``"isotropy"``, ``"task"``; docs/metrics.md) adds ``metrics``, a dict of their values;
    ``"task"`` needs ``task_wrench``, the disturbance ``[fx, fy, τ]``.

    The optimal grasp of example 3 of paper 000, frictionless:

    >>> c = check(contacts=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4), (4.112, -0.9384)])
    >>> c.force_closure, round(c.quality, 3)
    (True, 0.167)
    >>> cube = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    >>> check(wrenches=cube, metrics=["l1", "volume"]).metrics.to_dict()
    {'l1': 1.0, 'volume': 8.0}
    """
    document: dict[str, Any]
    if wrenches is not None:
        if contacts is not None:
            raise invalid("wrenches", "give either contacts or wrenches")
        _no_polygon_options(
            polygon=polygon,
            mu=mu,
            center_of_mass=center_of_mass,
            lambda_=lambda_,
            convention=convention,
        )
        document = {"wrenches": wrenches}
    elif contacts is None:
        raise invalid("contacts", "is required (or give wrenches)")
    elif polygon is None:
        _no_polygon_options(center_of_mass=center_of_mass)
        document = {"contacts": records(contacts, "contacts", ("theta", "tau", "tau_t"), 2)}
    else:
        document = {"polygon": polygon, "contacts": records(contacts, "contacts", ("edge", "t"))}
    if metrics is not None:
        document["metrics"] = list(metrics) if not isinstance(metrics, str) else metrics
    if task_wrench is not None:
        document["task_wrench"] = task_wrench
    return cast(
        Answer, run("check", _friction_options(document, mu, lambda_, convention, center_of_mass))
    )


def check_batch(
    wrenches: Any,
    *,
    metrics: Sequence[str] | None = None,
    task_wrench: Sequence[float] | None = None,
) -> dict[str, np.ndarray]:
    """The exact force-closure decision and Q of n grasps at once (loop in Rust, GIL released,
    rows spread over the cores; no JSON and no LP).

    ``wrenches`` is an (n, k, 3) float64 array: grasp i is the k points ``wrenches[i]`` of wrench
    space, as in ``check(wrenches=wrenches[i])``. Returns a dict of arrays of length n:
    ``force_closure`` and ``uncertain`` (bool) and ``quality`` (float64), equal to
    :func:`check`'s, plus one float64 array per name in ``metrics`` (as in :func:`check`, each
    wrench its own frictionless contact for ``"linf"``; ``task_wrench`` for ``"task"``). Errors
    name the argument, e.g. ``wrenches[3, 1, 2]: must be finite, got nan``.

    >>> import numpy as np
    >>> cube = np.array([[[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]], float)
    >>> out = check_batch(np.concatenate([cube, cube + 1.0]), metrics=["volume"])
    >>> out["force_closure"].tolist(), out["quality"].tolist(), out["volume"].tolist()
    ([True, False], [1.0, 0.0], [8.0, 8.0])
    """
    names = None
    if metrics is not None:
        if isinstance(metrics, str) or not isinstance(metrics, Sequence):
            raise invalid("metrics", "must be a list of metric names")
        names = []
        for i, name in enumerate(metrics):
            if not isinstance(name, str):
                raise invalid(f"metrics[{i}]", f"must be a metric name, got {name!r}")
            names.append(name)
    task = None
    if task_wrench is not None:
        task = [_float(x, f"task_wrench[{i}]") for i, x in enumerate(task_wrench)]
    array = np.ascontiguousarray(_float_array(wrenches, "wrenches"))
    return _core.check_batch(array, names, task)


def polygon(
    polygon: Any, *, center_of_mass: Sequence[float] | None = None, simplify: float | None = None
) -> Answer:
    """Import and clean a polygon only, as ``grasp2d polygon``.

    ``polygon`` is any form a document takes: an (n, 2) array (a closing repeat of the first
    vertex is dropped), WKT text, a GeoJSON Polygon (interior rings are holes), ``{"exterior":
    …, "holes": […]}``, ``{"file": PATH}`` (.svg, .dxf, .wkt, .geojson, .json; needs
    ``grasp2d[io]`` for SVG and DXF; image masks .png, .jpg, … in pixels, ``grasp2d[image]``)
    or a shapely geometry. Collinear vertices are merged; ``simplify`` = tol drops vertices
    within tol (Douglas–Peucker). Returns an :class:`Answer` with ``polygon`` (the cleaned
    vertices), ``holes`` (cleaned), ``center_of_mass`` and ``area`` (of the region, holes
    out), ``r_max`` (the largest distance from the centre of mass to a vertex), ``lambda``
    (1/r_max, the default λ of polygon documents), ``counter_clockwise``, ``input_vertices``,
    ``vertex_map`` (per input vertex, the polygon vertex it became, or ``None``),
    ``holes_vertex_map`` (the same per hole), ``edges`` (``index``, ``ring`` (0 the exterior,
    k + 1 hole k), ``from``, ``to``, ``length``, ``normal``, ``alpha``, ``from_vertices``).

    >>> p = polygon([[0, 0], [2, 0], [4, 0], [4, 3], [0, 3], [0, 0]])
    >>> p.polygon, p.area, p.vertex_map
    ([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]], 12.0, [0, None, 1, 2, 3, 0])
    """
    document: dict[str, Any] = {"polygon": polygon}
    if center_of_mass is not None:
        document["center_of_mass"] = center_of_mass
    if simplify is not None:
        document["simplify"] = simplify
    return cast(Answer, run("polygon", document))


@dataclass(frozen=True)
class CleanPolygon:
    """A polygon as grasp2d uses it (:func:`load_polygon`): ``vertices`` (n×2), ``holes`` (a
    tuple of m×2; arrays read-only), ``center_of_mass``, ``area``, ``edges`` (an :class:`Answer`
    per edge, as :func:`polygon`'s), ``vertex_map`` and ``answer`` (the whole answer of
    ``grasp2d polygon``). Any function takes it as ``polygon`` (``__geo_interface__``)."""

    vertices: np.ndarray
    center_of_mass: np.ndarray
    area: float
    edges: list
    vertex_map: list
    answer: Answer
    holes: tuple = ()

    @property
    def __geo_interface__(self) -> dict:
        rings = [self.vertices, *self.holes]
        return {"type": "Polygon", "coordinates": [[*r.tolist(), r[0].tolist()] for r in rings]}


def load_polygon(
    source: Any, simplify: float | None = None, center_of_mass: Sequence[float] | None = None
) -> CleanPolygon:
    """Read and clean a polygon: a file name (str or path: .svg, .dxf, .wkt, .geojson, .json,
    or an image mask .png, .jpg, …, whose options come as ``{"file": …, "threshold": …,
    "invert": …, "tolerance": …}``), WKT text (a str starting with ``POLYGON`` or
    ``MULTIPOLYGON``), a shapely geometry, an (n, 2) array or any other form of :func:`polygon`.

    >>> sq = load_polygon("POLYGON ((0 0, 1 0, 1 1, 0.5 1, 0 1, 0 0))")
    >>> sq.vertices.tolist(), sq.area, [e.from_vertices for e in sq.edges][2]
    ([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 1.0, [2, 3, 4])
    """
    if isinstance(source, os.PathLike) or (
        isinstance(source, str)
        and not source.lstrip().upper().startswith(("POLYGON", "MULTIPOLYGON"))
    ):
        source = {"file": os.fspath(source)}
    a = polygon(source, center_of_mass=center_of_mass, simplify=simplify)
    vertices = np.asarray(a.polygon, dtype=float)
    vertices.flags.writeable = False
    holes = tuple(np.array(h, dtype=float) for h in a.holes)
    for h in holes:
        h.flags.writeable = False
    return CleanPolygon(
        holes=holes,
        vertices=vertices,
        center_of_mass=np.asarray(a.center_of_mass, dtype=float),
        area=float(a.area),
        edges=list(a.edges),
        vertex_map=list(a.vertex_map),
        answer=a,
    )


def synthesize(
    polygon: Any,
    *,
    center_of_mass: Sequence[float] | None = None,
    fingers: int = 4,
    mu: float = 0.0,
    lambda_: float | str | None = None,
    margin: float = 0.0,
    tolerance: float = 1e-3,
    top: int = 1,
    time_limit: float | None = None,
    reachable_only: bool = False,
    progress: Callable[[SearchProgress], Any] | bool | None = None,
) -> Answer:
    """The certified best grasp of a polygon, as ``grasp2d synthesize`` (docs/synthesis.md).

    ``fingers`` (2, 3 or 4) anywhere on the boundary, frictionless (``mu`` 0: only four can
    reach force closure, fewer are an answer with the reason) or with friction ``mu`` > 0
    (each contact two primitive wrenches, the physical convention), each keeping ``margin``
    from its edge's ends, objective the Ferrari-Canny Q.
    Returns an :class:`Answer` with ``quality`` (Q of ``contacts``),
    ``upper_bound`` (no grasp has a larger Q), ``gap``, ``certified`` (gap ≤ ``tolerance``),
    ``contacts`` (``edge``, ``t``, ``point``, ``tau``, ``reachable``), ``wrenches``,
    ``grasps`` (the ``top`` best on distinct edge sets), ``stats``, ``trace``
    (``[seconds, lower, upper]`` rows, the bounds against time), ``timed_out``,
    ``box_limit_reached`` and ``reason`` (when Q is 0).
    ``time_limit`` (seconds) stops early with the bound reached, ``certified`` false.
    ``reachable_only=True`` searches only the parts of the edges a finger coming along the
    normal reaches (the certificate then holds over those contacts; ``margin`` is kept from
    the ends of each reachable part too).
    ``progress``: a callable, called about every 50 ms while the search runs with a
    :class:`grasp2d.SearchProgress` (``boxes``, ``lower``, ``upper``, ``gap``, ``seconds``;
    an exception it raises stops the search), or ``True`` for the command line's one-line
    bar on stderr (only on a terminal, after a second).

    >>> a = synthesize([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> a.certified, round(a.quality, 3), round(a["lambda"], 4)  # λ = 1/r_max = √2 by default
    (True, 0.408, 1.4142)
    >>> b = synthesize([[0, 0], [1, 0], [1, 1], [0, 1]], fingers=2, mu=0.5)
    >>> b.certified, len(b.contacts), len(b.wrenches)
    (True, 2, 4)
    """
    document: dict[str, Any] = {
        "polygon": polygon,
        "fingers": fingers,
        "mu": mu,
        "margin": margin,
        "tolerance": tolerance,
        "top": top,
    }
    if reachable_only is not False:
        document["reachable_only"] = reachable_only
    if lambda_ is not None:
        document["lambda"] = lambda_
    if center_of_mass is not None:
        document["center_of_mass"] = center_of_mass
    if time_limit is not None:
        document["time_limit"] = time_limit
    if progress is None or progress is False:
        return cast(Answer, run("synthesize", document))
    bar = SearchBar() if progress is True else None
    callback = bar if bar is not None else progress
    if not callable(callback):
        kind = type(progress).__name__
        raise invalid("progress", f"must be a callable, True or None, got {kind}")
    try:
        text = _core.run("synthesize", dumps(document), adapter(callback))
    finally:
        if bar is not None:
            bar.close()
    return cast(Answer, wrap(json.loads(text)))


@dataclass(frozen=True)
class BatchResult:
    """Answers of :func:`fourth_finger_batch`: one read-only numpy array per field.

    ``tau_opt`` (NaN where infeasible), ``quality``, ``case`` (int64, 0 when R_fc4 is empty),
    ``feasible`` and ``degenerate`` (bool), ``fc_range`` (n×2: the ends of R_fc4, ±inf for an
    infinite end, NaN when empty), ``q_f``, ``status`` (int8: 0 solved, 1 infeasible, 2 the row
    was refused — e.g. its edge is too short for the margin —, 3 a solver failure on the row) and
    ``reason`` (an object array of str: why, for status 2 and 3; "" otherwise). A refused row has
    NaN answers and ``case`` −1; the other rows are answered as if alone.
    """

    tau_opt: np.ndarray
    quality: np.ndarray
    case: np.ndarray
    feasible: np.ndarray
    degenerate: np.ndarray
    fc_range: np.ndarray
    q_f: np.ndarray
    status: np.ndarray
    reason: np.ndarray

    def __len__(self) -> int:
        return len(self.tau_opt)

    def to_dict(self) -> dict[str, np.ndarray]:
        """The fields as a dict of (writable) copies of the arrays."""
        return {name: getattr(self, name).copy() for name in self.__dataclass_fields__}


def _float_array(value: Any, name: str) -> np.ndarray:
    """``value`` as a float64 array; only real numbers are accepted: a bool, complex, str,
    date or object entry, or a masked array (whose mask would be dropped), is an error."""
    if isinstance(value, np.ma.MaskedArray):
        raise invalid(name, "must not be a masked array (fill or drop the masked entries)")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError, OverflowError, RecursionError) as e:
        raise invalid(name, f"cannot be converted to a float64 array ({e})") from None
    kind = array.dtype.kind
    if kind == "O":  # e.g. Python ints beyond int64: real numbers only, each as a float
        if not all(isinstance(x, numbers.Real) and not isinstance(x, bool) for x in array.flat):
            raise invalid(
                name,
                "cannot be converted to a float64 array (only real numbers are accepted, "
                "not bool, complex, str or other objects)",
            )
        try:
            return array.astype(np.float64)
        except (TypeError, ValueError, OverflowError) as e:
            raise invalid(name, f"cannot be converted to a float64 array ({e})") from None
    if kind not in "fiu":
        raise invalid(
            name,
            f"cannot be converted to a float64 array (it holds {array.dtype} entries; only "
            "real numbers are accepted)",
        )
    return np.asarray(array, dtype=np.float64)


def _float(value: Any, name: str) -> float:
    """A real number (int or float, also numpy's, not bool) as a float."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise invalid(name, f"must be a number, got {type(value).__name__}")
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise invalid(name, "is too large a number (beyond a float64)") from None


def _reasons(n: int, rows: Any, reasons: Any) -> np.ndarray:
    """The per-row reason as an object array of str ("" for the rows answered): 8 bytes a
    row, where numpy's str dtype would take 4 bytes per character of the longest reason for
    every row."""
    out = np.full(n, "", dtype=object)
    out[rows] = reasons
    return out


def fourth_finger_batch(
    alpha: Any, tau: Any, tau4_range: Any, lambda_: float = 1.0, margin: float = 0.0
) -> BatchResult:
    """Solve n wrench-level fourth-finger problems at once (loop in Rust, GIL released).

    ``alpha`` is (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth finger's edge;
    ``tau`` is (n, 3): τ1, τ2, τ3; ``tau4_range`` is (n, 2): [τ_min, τ_max] of the fourth
    edge. Every entry must be finite. Row i is the same problem as
    ``fourth_finger(fingers=list(zip(alpha[i, :3], tau[i])),
    fourth=(alpha[i, 3], *tau4_range[i]))``.
    Errors name the argument and row, e.g. ``alpha[12, 3]: must be finite, got nan``; a row the
    core refuses (``margin`` leaves no room on its edge, an unordered range) does not abort the
    batch: it gets ``status`` 2 and its ``reason``.

    >>> import numpy as np
    >>> b = fourth_finger_batch(np.array([[0.0, 2.774, 1.570, 4.112]]), np.array([[0.2, 1.0, 0.4]]),
    ...                         np.array([[-2.463, -0.160]]))
    >>> np.round(b.tau_opt, 3).tolist(), b.case.tolist()
    ([-0.938], [3])
    """
    out = _core.fourth_finger_batch(
        _float_array(alpha, "alpha"),
        _float_array(tau, "tau"),
        _float_array(tau4_range, "tau4_range"),
        _float(lambda_, "lambda_"),
        _float(margin, "margin"),
    )
    fields = {
        "tau_opt": out["tau_opt"],
        "quality": out["quality"],
        "case": out["case"],
        "feasible": out["feasible"],
        "degenerate": out["degenerate"],
        "fc_range": out["fc_range"],
        "q_f": out["q_f"],
        "status": out["status"],
        "reason": _reasons(len(out["status"]), out["reason_rows"], out["reasons"]),
    }
    for array in fields.values():
        array.flags.writeable = False
    return BatchResult(**fields)


def paper_object() -> np.ndarray:
    """The object of the papers' examples as an (8, 2) array of vertices V1..V8.

    Clockwise, centre of mass at the origin, edge i from vertex i to vertex i + 1
    (edge 0 is the paper's L12). Rebuilt from paper 000's edge table (its figure is lost).

    >>> paper_object().shape
    (8, 2)
    """
    return _core.paper_object()
