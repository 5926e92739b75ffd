"""The Python API: functions over simple objects (lists, dicts, numpy arrays).

Every function builds the same document the command line reads and runs it through the
JSON front end of the Rust core, so the Python API and the CLI give the same answer. A
document of plain values goes to the front end as values and the answer comes back as
Python objects, with no JSON text between (``grasp2d._core.solve``); any other (numpy
scalars, shapely objects, files to read) is first turned into JSON text by
:func:`grasp2d._document.dumps`, which names the field of a value JSON cannot hold.
Invalid input raises :class:`grasp2d.Grasp2dError` (a ``ValueError``) whose message starts
with the offending field, e.g. ``fingers[1].alpha: must be a finite number, got nan``.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from grasp2d import _core
from grasp2d._answer import Answer, wrap
from grasp2d._document import dumps, invalid, record, records
from grasp2d._progress import SearchProgress
from grasp2d.io import files as _polygon_io

__all__ = [
    "Answer",
    "CleanPolygon",
    "SearchProgress",
    "check",
    "fourth_finger",
    "load_polygon",
    "paper_object",
    "polygon",
    "regions",
    "run",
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
    return wrap(_solve(command, document))


def _solve(command: str, document: Document, progress: Callable | None = None) -> Any:
    """The answer of ``command`` on ``document`` as plain Python data, the values' direct
    path when it takes them, else through the JSON text."""
    if isinstance(document, str):
        return _core.solve(command, _polygon_io.resolve_text(document, None), progress)
    answer = _core.solve(command, document, progress)
    if answer is NotImplemented:
        answer = _core.solve(command, dumps(document), progress)
    return answer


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
        if fourth_edge is not None or center_of_mass is not None:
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
    uncertainty: dict[str, Any] | None = None,
    gripper: Mapping[str, Any] | None = None,
    jaw: Mapping[str, float] | Sequence[float] | None = None,
    obstacles: Sequence[Any] | None = None,
    finger: Mapping[str, float] | None = None,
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

    ``uncertainty`` (polygon contacts only; docs/robust.md) asks for the certified worst case
    when each contact may land anywhere within arc length ``"contact"`` (a number or one per
    contact) of its point along the boundary and μ anywhere in ``"mu": [lo, hi]``; the answer
    gains ``robust`` with ``quality_lower`` (proved), ``quality_upper`` (the Q of ``worst``),
    ``certified``, ``worst`` (``contacts``, ``mu``) and ``boxes``. ``"radius": True`` (or
    ``{"q_min": q}``) adds the tolerance radius, ``"probability": {…}`` sampled estimates,
    ``"pose": [dx, dy, dθ]`` the proved worst case over object poses (``robust["pose"]``:
    ``quality_lower``, ``quality_upper``, ``certified``, ``worst`` with its ``pose``). With a
    jaw pose, ``uncertainty`` moves the jaws' two contacts and the object under the jaws.

    The optimal grasp of example 3 of paper 000, frictionless:

    >>> c = check(contacts=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4), (4.112, -0.9384)])
    >>> c.force_closure, round(c.quality, 3)
    (True, 0.167)
    >>> cube = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    >>> check(wrenches=cube, metrics=["l1", "volume"]).metrics.to_dict()
    {'l1': 1.0, 'volume': 8.0}

    With a polygon and two contacts the answer adds ``min_mu``, the exact least friction that
    holds them (an infimum; None when none does). Instead of contacts, a parallel-jaw
    ``gripper`` (``{"type": "parallel-jaw", "max_opening": w, "min_opening": 0}``) and a
    ``jaw`` pose ``{"angle": a, "offset": o}`` (or ``(a, o)``: closing along (cos a, sin a) on
    the line ⟨p, (−sin a, cos a)⟩ = o) put the contacts where the jaws touch; the answer adds
    ``jaw``, ``opening``, ``min_mu``, ``contact_quality`` and ``reason`` (docs/gripper.md).
    ``obstacles`` (rings ``[[x, y], …]`` of at least two points: a table line, a wall, the
    neighbouring parts) must not meet the jaws' approach along the closing line.
    ``finger={"radius": r}`` (polygon contacts): each contact's ``reachable`` says whether a
    round fingertip of radius r reaches it (docs/gripper.md), and with ``obstacles`` whether
    its approach along the normal misses them too.

    >>> j = check(polygon=[[0, 0], [1, 0], [1, 1], [0, 1]], mu=0.5, jaw=(0.0, 0.3),
    ...           gripper={"type": "parallel-jaw", "max_opening": 2})
    >>> j.force_closure, j.opening, [c.edge for c in j.contacts]
    (True, 1.0, [3, 1])
    """
    if jaw is not None:
        if contacts is not None or wrenches is not None:
            raise invalid("jaw", "give either contacts or a jaw pose")
        if polygon is None:
            raise invalid("polygon", "is required with a jaw pose")
        if isinstance(jaw, Mapping):
            pose = dict(jaw)
        else:
            if len(jaw) != 2:
                raise invalid("jaw", f"must be (angle, offset) or a mapping, got {jaw!r}")
            pose = {"angle": jaw[0], "offset": jaw[1]}
        jaw_document: dict[str, Any] = {"polygon": polygon, "jaw": pose}
        if gripper is not None:
            jaw_document["gripper"] = dict(gripper)
        if finger is not None:
            jaw_document["finger"] = dict(finger)
        if obstacles is not None:
            jaw_document["obstacles"] = [np.asarray(r, dtype=float).tolist() for r in obstacles]
        if uncertainty is not None:
            jaw_document["uncertainty"] = uncertainty
        options = _friction_options(jaw_document, mu, lambda_, convention, center_of_mass)
        return cast(Answer, run("check", options))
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
            finger=finger,
            obstacles=obstacles,
        )
        document = {"wrenches": wrenches}
    elif contacts is None:
        raise invalid("contacts", "is required (or give wrenches)")
    elif polygon is None:
        _no_polygon_options(center_of_mass=center_of_mass, finger=finger, obstacles=obstacles)
        document = {"contacts": records(contacts, "contacts", ("theta", "tau", "tau_t"), 2)}
    else:
        document = {"polygon": polygon, "contacts": records(contacts, "contacts", ("edge", "t"))}
        if gripper is not None:
            document["gripper"] = dict(gripper)
        if finger is not None:
            document["finger"] = dict(finger)
        if obstacles is not None:
            document["obstacles"] = [np.asarray(r, dtype=float).tolist() for r in obstacles]
    if metrics is not None:
        document["metrics"] = list(metrics) if not isinstance(metrics, str) else metrics
    if task_wrench is not None:
        document["task_wrench"] = task_wrench
    if uncertainty is not None:
        document["uncertainty"] = uncertainty
    return cast(
        Answer, run("check", _friction_options(document, mu, lambda_, convention, center_of_mass))
    )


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


def polygon_source(source: Any) -> Any:
    """The ``polygon`` form of :func:`load_polygon`'s ``source``: a file name (a str that is not
    WKT, or a path) becomes ``{"file": name}``; anything else is itself."""
    if isinstance(source, os.PathLike) or (
        isinstance(source, str)
        and not source.lstrip().upper().startswith(("POLYGON", "MULTIPOLYGON"))
    ):
        return {"file": os.fspath(source)}
    return source


def load_polygon(
    source: Any, simplify: float | None = None, center_of_mass: Sequence[float] | None = None
) -> CleanPolygon:
    """Read and clean a polygon: a file name (str or path: .svg, .dxf, .wkt, .geojson, .json,
    or an image mask .png, .jpg, …, whose options come as ``{"file": …, "threshold": …,
    "invert": …, "tolerance": …}``; an SVG's ``"stroke": true`` reads strokes too; what the
    reading did is ``answer.source``, docs/formats.md), WKT text (a str starting with ``POLYGON`` or
    ``MULTIPOLYGON``), a shapely geometry, an (n, 2) array or any other form of :func:`polygon`.

    >>> sq = load_polygon("POLYGON ((0 0, 1 0, 1 1, 0.5 1, 0 1, 0 0))")
    >>> sq.vertices.tolist(), sq.area, [e.from_vertices for e in sq.edges][2]
    ([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], 1.0, [2, 3, 4])
    """
    a = polygon(polygon_source(source), center_of_mass=center_of_mass, simplify=simplify)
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


def paper_object() -> np.ndarray:
    """The object of the papers' examples as an (8, 2) array of vertices V1..V8.

    Clockwise, centre of mass at the origin, edge i from vertex i to vertex i + 1
    (edge 0 is the paper's L12). Rebuilt from paper 000's edge table (its figure is lost).

    >>> paper_object().shape
    (8, 2)
    """
    return _core.paper_object()
