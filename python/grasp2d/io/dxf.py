"""DXF files read as a CAD tool draws them: ``{"file": "part.dxf"}`` (option ``"tolerance"``,
the flattening tolerance of curves in drawing units), read by
:func:`grasp2d.io.files.read_file`.

* The entities of the modelspace, with block references (INSERT, also arrays of them)
  exploded by ezdxf with their transforms (``virtual_entities``), nested up to
  :data:`MAX_INSERT_DEPTH` deep and :data:`MAX_ENTITIES` entities in all.
* Read: LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE and 2-D POLYLINE (with bulges),
  each made a path by ezdxf (``ezdxf.path.make_path``, in world coordinates) and flattened by
  ezdxf (``Path.flattening``: every point of a curve within ``tolerance`` of the polygon;
  default :data:`FLATTEN_RELATIVE` × the drawing's extent, floor
  :data:`MIN_TOLERANCE_RELATIVE` × it), :data:`MAX_VERTICES` vertices in all.
* Loops: an entity that is closed (a circle, a full ellipse, a closed spline or polyline,
  or one whose last point is its first, within :data:`JOIN_RELATIVE` × the extent), and
  chains of open pieces (lines, arcs, open polylines…) joined end to end at such
  coincident points. Pieces that close no loop are left out, with a warning.
* The object is the area inside the loops by the even-odd rule, as CAD hatching nests
  islands: a loop inside the outline is a hole (a drilled CIRCLE), a loop inside a hole is
  material again. Loops that cross each other are combined the same way (their symmetric
  difference). When the area has several disjoint parts the largest is the object and a
  warning says so.
* HATCH: the region it fills, as ezdxf's drawing add-on renders it: the boundary paths its
  hatch style uses (``rendering_paths``: all of them when nested, the external and outermost
  ones, or the external only), each made a closed path by ezdxf
  (``ezdxf.path.from_hatch_boundary_path``) and flattened as above, filled by the even-odd rule
  (a boundary inside the outer one is a hole, an island inside it material again). Each
  hatch's region is united with the area of the outlines (an outline drawn round its own
  hatch is the same object, not a hole).
* Other entities (TEXT, DIMENSION, POINT, …) are not read; a warning names them.
  ezdxf's own log messages are collected as warnings instead of being printed.

The polygon form carries ``"source"`` (``format``, ``file``, ``units`` from ``$INSUNITS``,
``tolerance``, ``parts``, ``area``, ``total_area``, ``warnings``).
"""

from __future__ import annotations

import itertools
import logging
import math
import os
import warnings as _warnings
from collections.abc import Iterator
from typing import Any

import numpy as np

from grasp2d._core import Grasp2dError

#: The default flattening tolerance of curves, relative to the drawing's extent.
FLATTEN_RELATIVE = 1e-4
#: The smallest tolerance accepted, relative to the extent (finer only adds vertices).
MIN_TOLERANCE_RELATIVE = 1e-9
#: Points closer than this × the extent coincide (a polyline closed by its last point, the
#: ends of pieces chained into a loop).
JOIN_RELATIVE = 1e-8
#: The most vertices the flattened drawing may have.
MAX_VERTICES = 2_000_000
#: The most entities read, block references exploded.
MAX_ENTITIES = 200_000
#: The deepest nesting of block references.
MAX_INSERT_DEPTH = 16
#: Largest DXF file read, in bytes.
MAX_DXF_BYTES = 64 << 20
#: Largest magnitude of a coordinate (grasp2d's limit on input numbers, the core's
#: ``MAX_MAGNITUDE``; the SVG reader's ``MAX_NUMBER``): past it areas overflow to infinity.
MAX_NUMBER = 1e12

#: Cubic Béziers a full turn of an arc, circle, ellipse or bulge is made of before flattening.
ARC_SEGMENTS = 32

READ_TYPES = ("LINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE", "LWPOLYLINE", "POLYLINE")


class _Refused(Exception):
    pass


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        try:
            self.messages.append(record.getMessage())
        except Exception:  # a record that cannot be formatted is not worth a crash
            self.messages.append(str(record.msg))


def _need(module: str, field: str, invalid: Any) -> Any:
    """Import ``module`` (an optional dependency) or say which extra to install."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise invalid(
            field,
            f"reading DXF files needs the optional dependency {module}: pip install 'grasp2d[io]'",
        ) from None


def _entities(entities: Any, depth: int, count: list[int]) -> Iterator[Any]:
    """The entities with every INSERT exploded, within the limits."""
    for e in entities:
        if e.dxftype() == "INSERT":
            if depth >= MAX_INSERT_DEPTH:
                raise _Refused(
                    f"block references nest more than {MAX_INSERT_DEPTH} deep "
                    "(the limit MAX_INSERT_DEPTH)"
                )
            subs = e.multi_insert() if e.mcount > 1 else [e]
            for s in subs:
                yield from _entities(s.virtual_entities(), depth + 1, count)
            continue
        count[0] += 1
        if count[0] > MAX_ENTITIES:
            raise _Refused(
                f"has more than {MAX_ENTITIES} entities with its blocks exploded "
                "(the limit MAX_ENTITIES)"
            )
        yield e


def _name(e: Any) -> str:
    handle = getattr(e.dxf, "handle", None)
    return f"{e.dxftype()} #{handle}" if handle else e.dxftype()


def read_dxf(path: str, spec: Any, field: str, tol: float | None, invalid: Any) -> Any:
    """The ``polygon`` form of the DXF file at ``path`` (``field`` names ``polygon.file``)."""
    ezdxf = _need("ezdxf", field, invalid)
    shapely = _need("shapely", field, invalid)
    name = os.path.basename(path)
    parent = field.rsplit(".", 1)[0]
    size = os.path.getsize(path)
    if size > MAX_DXF_BYTES:
        raise invalid(
            field, f"{name}: has {size} bytes, above the limit of {MAX_DXF_BYTES} (MAX_DXF_BYTES)"
        )
    logger = logging.getLogger("ezdxf")
    handler = _Collect()
    propagate = logger.propagate
    logger.addHandler(handler)
    logger.propagate = False
    try:
        with np.errstate(all="ignore"), _warnings.catch_warnings():
            _warnings.simplefilter("ignore")
            return _read(ezdxf, shapely, path, name, field, parent, tol, invalid, handler)
    except _Refused as refused:
        raise invalid(field, f"{name}: {refused}") from None
    finally:
        logger.removeHandler(handler)
        logger.propagate = propagate


def _read(
    ezdxf: Any,
    shapely: Any,
    path: str,
    name: str,
    field: str,
    parent: str,
    tol: float | None,
    invalid: Any,
    log: _Collect,
) -> Any:
    import ezdxf.path as ezpath

    # ezdxf parses untrusted text: whatever it raises on a malformed file (DXFStructureError,
    # ValueError, OverflowError on '1e4000' for an integer, …) is the file's fault, refused.
    try:
        doc = ezdxf.readfile(path)
    except Exception as bad:
        raise _unreadable(bad, "is not a readable DXF") from None
    try:
        return _outline(ezpath, shapely, doc, parent, tol, invalid, log, name)
    except (_Refused, Grasp2dError):
        raise
    except Exception as bad:
        raise _unreadable(bad, "has entities ezdxf cannot read") from None


def _unreadable(err: BaseException, what: str) -> _Refused:
    detail = str(err).splitlines()[0][:120] if str(err) else ""
    return _Refused(f"{what} ({type(err).__name__}{': ' + detail if detail else ''})")


def _outline(
    ezpath: Any,
    shapely: Any,
    doc: Any,
    parent: str,
    tol: float | None,
    invalid: Any,
    log: _Collect,
    name: str,
) -> Any:
    warnings: list[str] = []
    skipped: dict[str, int] = {}
    paths: list[tuple[Any, Any]] = []
    hatches: list[tuple[Any, list[Any]]] = []
    for e in _entities(doc.modelspace(), 0, [0]):
        kind = e.dxftype()
        if kind == "HATCH":
            try:
                boundary = _hatch_loops(ezpath, e)
            except (ValueError, ZeroDivisionError, ArithmeticError, TypeError) as err:
                raise _Refused(f"{_name(e)}: cannot be read ({err})") from None
            if boundary:
                hatches.append((e, boundary))
            continue
        if kind not in READ_TYPES or (kind == "POLYLINE" and not e.is_2d_polyline):
            skipped[kind] = skipped.get(kind, 0) + 1
            continue
        if kind == "LWPOLYLINE" and not all(
            math.isfinite(v) for q in e.get_points("xyb") for v in q
        ):
            raise _Refused(f"{_name(e)}: has a vertex or bulge that is not a finite number")
        try:
            # A SPLINE as ezdxf's B-spline (make_path misplaces a closed, periodic one).
            # Arcs as at least 32 cubic Béziers a full turn: each within 1e-9 × its radius of
            # the arc (4 a turn, the default, are only within 2.7e-4 × it).
            p = (
                e.construction_tool()
                if kind == "SPLINE"
                else ezpath.make_path(e, segments=ARC_SEGMENTS)
            )
        except (ValueError, ZeroDivisionError, ArithmeticError, TypeError) as err:
            raise _Refused(f"{_name(e)}: cannot be read ({err})") from None
        if kind != "SPLINE" and len(p) == 0 and p.start == p.end:
            continue
        paths.append((e, p))
    if skipped:
        listed = ", ".join(f"{n} {k}" for k, n in sorted(skipped.items()))
        warnings.append(f"entities not read (not outlines): {listed}")
    if not paths and not hatches:
        raise _Refused(
            "has no outline entity (LINE, ARC, CIRCLE, ELLIPSE, SPLINE, LWPOLYLINE, POLYLINE, "
            "HATCH)"
        )
    cvs = []
    for e, p in paths + [(e, sub) for e, subs in hatches for sub in subs]:
        cv = p.control_points if e.dxftype() == "SPLINE" else p.control_vertices()
        v = np.array([(q.x, q.y) for q in cv], dtype=float).reshape(-1, 2)
        if not np.isfinite(v).all():
            raise _Refused(f"{_name(e)}: has a coordinate that is not a finite number")
        big = float(np.abs(v).max()) if v.size else 0.0
        if big > MAX_NUMBER:
            raise _Refused(
                f"{_name(e)}: has a coordinate of magnitude {big:.3e}, above the limit of "
                f"{MAX_NUMBER:g} (MAX_NUMBER): use smaller units"
            )
        cvs.append(v)
    allv = np.concatenate(cvs)
    extent = float(np.max(np.ptp(allv, axis=0)))
    if not (math.isfinite(extent) and extent > 0):
        raise _Refused("its outline entities span no area")
    if tol is None:
        tol = FLATTEN_RELATIVE * extent
    elif tol < MIN_TOLERANCE_RELATIVE * extent:
        raise invalid(
            f"{parent}.tolerance",
            f"{tol:.3e} is below the floor of {MIN_TOLERANCE_RELATIVE:g} × the drawing's extent "
            f"({extent:.6e})",
        )
    join = JOIN_RELATIVE * extent
    budget = MAX_VERTICES
    loops: list[np.ndarray] = []
    pieces: list[np.ndarray] = []

    def flatten(e: Any, sub: Any, spline: bool) -> np.ndarray:
        nonlocal budget
        pts = []
        flat = _spline_points(sub, tol) if spline else sub.flattening(tol, segments=1)
        try:
            for q in flat:
                pts.append((q.x, q.y))
                if len(pts) > budget:
                    raise _Refused(
                        f"its curves flatten to more than {MAX_VERTICES} vertices at "
                        f"tolerance {tol:.3e} (the limit MAX_VERTICES); give a larger "
                        '"tolerance"'
                    )
        except (ValueError, ZeroDivisionError, ArithmeticError) as err:
            raise _Refused(f"{_name(e)}: cannot be flattened ({err})") from None
        budget -= len(pts)
        xy = np.asarray(pts, dtype=float).reshape(-1, 2)
        if not np.isfinite(xy).all():
            raise _Refused(f"{_name(e)}: has a coordinate that is not a finite number")
        return xy

    for e, p in paths:
        spline = e.dxftype() == "SPLINE"
        for sub in [p] if spline or not p.has_sub_paths else p.sub_paths():
            xy = flatten(e, sub, spline)
            if len(xy) < 2:
                continue
            if (not spline and sub.is_closed) or np.hypot(*(xy[-1] - xy[0])) <= join:
                loops.append(xy[:-1] if np.hypot(*(xy[-1] - xy[0])) <= join else xy)
            else:
                pieces.append(xy)
    chained, left = _chain(pieces, join)
    loops += chained
    if left:
        warnings.append(
            f"{left} open piece{'s' * (left > 1)} (lines, arcs, open polylines) close no loop "
            "and were left out"
        )
    region = _even_odd([r for r in loops if len(r) >= 3], shapely)
    if hatches:
        # Each hatch fills its boundary loops by the even-odd rule; what it fills is
        # material whatever the outlines around it are.
        filled = []
        for e, subs in hatches:
            rings = [flatten(e, sub, False) for sub in subs]
            rings = [r[:-1] if np.hypot(*(r[-1] - r[0])) <= join else r for r in rings]
            filled.append(_even_odd([r for r in rings if len(r) >= 3], shapely))
        region = shapely.union_all([region, *filled])
    parts = [g for g in getattr(region, "geoms", [region]) if not g.is_empty and g.area > 0]
    if not parts:
        raise _Refused("its closed loops enclose no area")
    best = max(parts, key=lambda g: g.area)
    total = float(sum(g.area for g in parts))
    if len(parts) > 1:
        warnings.append(
            f"the drawing encloses {len(parts)} disjoint parts; the largest (area "
            f"{best.area:.6e} of {total:.6e} in all) is the object, the others are left out"
        )
    warnings += [f"ezdxf: {m}" for m in log.messages]
    insunits = int(doc.header.get("$INSUNITS", 0) or 0)
    from ezdxf import units

    unit = units.decode(insunits) if insunits else None
    source = {
        "format": "dxf",
        "file": name,
        "units": f"drawing units ({unit})" if unit else "drawing units (unitless)",
        "tolerance": tol,
        "parts": len(parts),
        "area": float(best.area),
        "total_area": total,
        "warnings": warnings,
    }
    exterior = np.asarray(best.exterior.coords, dtype=float)[:-1].tolist()
    holes = [np.asarray(h.coords, dtype=float)[:-1].tolist() for h in best.interiors]
    return {"exterior": exterior, "holes": holes, "source": source}


def _hatch_loops(ezpath: Any, hatch: Any) -> list[Any]:
    """The closed loops a HATCH fills, as ezdxf's drawing add-on draws it: the boundary
    paths its hatch style uses (``rendering_paths``), each in world coordinates
    (``from_hatch_boundary_path``), every non-empty sub-path closed."""
    loops = []
    for boundary in hatch.paths.rendering_paths(hatch.dxf.hatch_style):
        path = ezpath.from_hatch_boundary_path(boundary, hatch.ocs(), hatch.dxf.elevation.z)
        for sub in path.sub_paths():
            if len(sub):
                sub.close()
                loops.append(sub)
    return loops


def _spline_points(spline: Any, tol: float) -> Iterator[Any]:
    """The points of ezdxf's B-spline ``spline`` at parameters refined until the curve at
    each step's middle is within ``tol`` of its chord (4 steps a knot span at least), over
    the spline's own domain: ``BSpline.flattening`` runs from the first knot to the last,
    past the domain of a closed (periodic) spline."""
    ev = spline.evaluator
    t0, t1 = (float(t) for t in spline.params(1))
    knots = sorted({float(k) for k in spline.knots() if t0 < float(k) < t1} | {t0, t1})
    start = ev.point(t0)
    yield start
    for a, b in itertools.pairwise(knots):
        for k in range(4):
            ta, tb = a + (b - a) * k / 4, a + (b - a) * (k + 1) / 4
            stack = [(ta, tb, ev.point(ta), ev.point(tb), 0)]
            while stack:
                sa, sb, pa, pb, depth = stack.pop()
                tm = (sa + sb) / 2
                pm = ev.point(tm)
                dx, dy = pb.x - pa.x, pb.y - pa.y
                chord = math.hypot(dx, dy)
                if chord > 0:
                    dist = abs(dx * (pm.y - pa.y) - dy * (pm.x - pa.x)) / chord
                else:
                    dist = math.hypot(pm.x - pa.x, pm.y - pa.y)
                if dist <= tol or depth >= 40:
                    yield pb
                else:  # the first half is emitted first: pushed last
                    stack.append((tm, sb, pm, pb, depth + 1))
                    stack.append((sa, tm, pa, pm, depth + 1))


def _chain(pieces: list[np.ndarray], join: float) -> tuple[list[np.ndarray], int]:
    """Open pieces joined end to end into closed loops (ends within ``join`` coincide), and
    the number of pieces left in no loop. Ends are hashed into cells of side ``join``, so a
    match is found among the 3 × 3 cells around an end: O(n) expected."""
    if not pieces:
        return [], 0
    cell = join if join > 0 else 1.0
    grid: dict[tuple[int, int], list[tuple[int, int]]] = {}

    def key(p: np.ndarray) -> tuple[int, int]:
        return (math.floor(p[0] / cell), math.floor(p[1] / cell))

    for i, pc in enumerate(pieces):
        for end, p in ((0, pc[0]), (1, pc[-1])):
            grid.setdefault(key(p), []).append((i, end))

    used = [False] * len(pieces)

    def partner(p: np.ndarray) -> tuple[int, int] | None:
        kx, ky = key(p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for i, end in grid.get((kx + dx, ky + dy), ()):
                    q = pieces[i][0] if end == 0 else pieces[i][-1]
                    if not used[i] and math.hypot(q[0] - p[0], q[1] - p[1]) <= join:
                        return i, end
        return None

    loops: list[np.ndarray] = []
    left = 0
    for start in range(len(pieces)):
        if used[start]:
            continue
        used[start] = True
        chain = [pieces[start]]
        first = pieces[start][0]
        members = 1
        while True:
            tail = chain[-1][-1]
            if math.hypot(tail[0] - first[0], tail[1] - first[1]) <= join and members > 1:
                ring = np.concatenate([c[:-1] for c in chain])
                loops.append(ring)
                break
            nxt = partner(tail)
            if nxt is None:
                left += members
                break
            i, end = nxt
            used[i] = True
            members += 1
            chain.append(pieces[i] if end == 0 else pieces[i][::-1])
    return loops, left


def _even_odd(rings: list[np.ndarray], shapely: Any) -> Any:
    """The area inside an odd number of ``rings``. Loops apart or nested (the usual drawing):
    each loop at an even depth minus the loops directly inside it, found with an STRtree
    (O(n log n) for n loops); loops that cross: their symmetric difference, one at a time."""
    polys = [shapely.make_valid(shapely.Polygon(r)) for r in rings]
    polys = [p for p in polys if not p.is_empty and p.area > 0]
    if not polys:
        return shapely.Polygon()
    tree = shapely.STRtree(polys)
    crossing = tree.query(polys, predicate="overlaps")
    if crossing.shape[1] > 0 or any(p.geom_type != "Polygon" for p in polys):
        out = polys[0]
        for p in polys[1:]:
            out = out.symmetric_difference(p)
        return out
    within = tree.query(polys, predicate="within")
    depth = np.zeros(len(polys), dtype=int)
    parent = np.full(len(polys), -1)
    best = np.full(len(polys), np.inf)
    for i, j in within.T:
        if i == j:
            continue
        depth[i] += 1
        if polys[j].area < best[i]:
            best[i], parent[i] = polys[j].area, j
    holes: dict[int, list[Any]] = {}
    for i in range(len(polys)):
        if depth[i] % 2 == 1 and parent[i] >= 0:
            holes.setdefault(int(parent[i]), []).append(polys[i].exterior.coords)
    pieces = [
        shapely.Polygon(polys[i].exterior.coords, holes.get(i, []))
        for i in range(len(polys))
        if depth[i] % 2 == 0
    ]
    return shapely.union_all(pieces)
