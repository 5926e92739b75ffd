"""Polygons from files and from geometry libraries, turned into the ``polygon`` forms the
JSON front end reads (an array of [x, y], WKT text, a GeoJSON object).

* ``{"file": PATH}`` (optionally ``"tolerance"``: the flattening tolerance of curves, in the
  file's length unit) is read here, in Python, before the document reaches ``_core.run``
  (the core and the JSON crate do no file I/O). By extension: ``.wkt`` (the text, parsed by
  the JSON front end), ``.geojson``/``.json`` (a Polygon, a Feature of one, or a
  FeatureCollection of one feature), ``.svg`` (svgelements: the whole document with its
  transforms; lines kept, curves flattened) and ``.dxf`` (ezdxf: closed LWPOLYLINE and
  POLYLINE entities of the modelspace, arcs by bulge flattened), and image masks ``.png``,
  ``.jpg``, … (:mod:`grasp2d._image_io`: the largest foreground region with its holes, in
  pixels, with ``"threshold"``, ``"invert"`` and ``"min_hole"``). A relative PATH is relative
  to the directory of the document file on the command line, else to the working directory.
* In SVG and DXF files the outline is the closed path (or polyline) of largest area; the
  closed paths that lie inside it are its holes (the answer is then ``{"exterior", "holes"}``);
  a path inside a hole (an island) is refused, the paths outside the outline are ignored.
  Coordinates are the file's own (SVG's y axis points down: the object is drawn mirrored in
  y-up axes, which changes no quality or region length).
* Curves are flattened so that every point of the curve is within ``tolerance`` of the
  polygon (default :data:`FLATTEN_RELATIVE` × the larger side of the outline's bounding
  box): a curve of degree d with control points P is cut into n equal parameter steps with
  n ≥ sqrt(d(d−1)·max|Pᵢ − 2Pᵢ₊₁ + Pᵢ₊₂| / (8·tol)) (the chord error of a step h is at
  most h²·max|c''|/8), an elliptical arc of radii a ≥ b and sweep Δ into
  n ≥ |Δ|·sqrt(a/(8·tol)) steps of its angle parameter.
* Objects with ``__geo_interface__`` (shapely 2's Polygon, LinearRing, closed LineString;
  geopandas, …) become GeoJSON or a vertex array.

Errors are :class:`grasp2d.Grasp2dError` naming the field (``polygon.file: …``); a file type
whose library is not installed names the extra to install, ``grasp2d[io]`` (``grasp2d[image]``
for image masks).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from grasp2d import _image_io
from grasp2d._core import Grasp2dError

#: The default flattening tolerance of curves, relative to the outline's extent.
FLATTEN_RELATIVE = 1e-4

#: The file types read, by extension.
FILE_TYPES = (".svg", ".dxf", ".wkt", ".geojson", ".json", *_image_io.IMAGE_TYPES)

IO_EXTRA = "grasp2d[io]"


def _invalid(field: str, reason: str) -> Grasp2dError:
    err = Grasp2dError(f"{field}: {reason}")
    err.field = field
    err.reason = reason
    return err


def _need(module: str, field: str, what: str) -> Any:
    """Import ``module`` (an optional dependency) or say which extra to install."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise _invalid(
            field,
            f"reading {what} needs the optional dependency {module}: pip install '{IO_EXTRA}'",
        ) from None


# --- objects with __geo_interface__ ------------------------------------------------------


def geo_value(value: Any, field: str) -> Any:
    """The ``polygon`` form of an object with ``__geo_interface__``: GeoJSON for a Polygon,
    MultiPolygon or Feature, the vertex list for a LinearRing or a closed LineString."""
    gi = value.__geo_interface__
    kind = gi.get("type") if isinstance(gi, Mapping) else None
    if kind in ("Polygon", "MultiPolygon", "Feature"):
        return _plain(gi)
    if kind in ("LinearRing", "LineString"):
        coords = [list(c)[:2] for c in gi.get("coordinates", ())]
        if kind == "LineString" and (len(coords) < 4 or coords[0] != coords[-1]):
            raise _invalid(
                field,
                "is a LineString that is not closed (its last point must repeat the first); "
                "give a Polygon or a LinearRing",
            )
        return coords
    raise _invalid(
        field,
        f"is a {kind or type(value).__name__}; expected a Polygon, LinearRing or a "
        "closed LineString",
    )


def _plain(v: Any) -> Any:
    """Tuples to lists, recursively (``__geo_interface__`` uses tuples)."""
    if isinstance(v, Mapping):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    return v


# --- files -------------------------------------------------------------------------------


def read_file(spec: Mapping, field: str, base: str | None = None) -> Any:
    """The ``polygon`` form of ``{"file": PATH, "tolerance"?: tol}`` (``field`` names the
    polygon, e.g. ``polygon``)."""
    path = spec["file"]
    ffield = f"{field}.file"
    if not isinstance(path, (str, os.PathLike)) or not str(path):
        raise _invalid(ffield, f"must be a file name, got {path!r}")
    ext = os.path.splitext(os.fspath(path))[1].lower()
    keys = _image_io.IMAGE_KEYS if ext in _image_io.IMAGE_TYPES else ("file", "tolerance")
    extra = set(spec) - set(keys)
    if extra:
        key = sorted(extra)[0]
        raise _invalid(f"{field}.{key}", f"unknown field; expected one of {list(keys)}")
    tol = spec.get("tolerance")
    if tol is not None and (
        isinstance(tol, bool)
        or not isinstance(tol, (int, float))
        or not math.isfinite(tol)
        or tol <= 0
    ):
        raise _invalid(f"{field}.tolerance", f"must be a positive number, got {tol!r}")
    path = os.fspath(path)
    full = path if base is None or os.path.isabs(path) else os.path.join(base, path)
    if ext in _image_io.IMAGE_TYPES:
        _image_io.options(spec, field, _invalid)
    readers: dict[str, Callable[[str, str, float | None], Any]] = {
        ".wkt": _read_wkt,
        ".geojson": _read_geojson,
        ".json": _read_geojson,
        ".svg": _read_svg,
        ".dxf": _read_dxf,
    }

    def read_image(p: str, f: str, t: float | None) -> Any:
        return _image_io.read_mask(p, spec, f, _invalid)

    readers.update(dict.fromkeys(_image_io.IMAGE_TYPES, read_image))
    if ext not in readers:
        raise _invalid(
            ffield,
            f"{path}: unknown file type {ext or '(none)'!r}; expected one of "
            f"{', '.join(FILE_TYPES)}",
        )
    if not os.path.isfile(full):
        reason = "is a directory" if os.path.isdir(full) else "no such file"
        raise _invalid(ffield, f"cannot read {path}: {reason}")
    try:
        return readers[ext](full, ffield, None if tol is None else float(tol))
    except OSError as e:
        raise _invalid(ffield, f"cannot read {path}: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise _invalid(ffield, f"{path}: is not UTF-8 text (byte {e.start})") from None


def _read_wkt(path: str, field: str, tol: float | None) -> Any:
    with open(path, encoding="utf-8-sig") as f:
        return f.read().strip()


def _read_geojson(path: str, field: str, tol: float | None) -> Any:
    with open(path, encoding="utf-8-sig") as f:
        try:
            doc = json.load(f)
        except ValueError as e:
            raise _invalid(field, f"{os.path.basename(path)}: is not valid JSON ({e})") from None
    if isinstance(doc, Mapping) and doc.get("type") == "FeatureCollection":
        features = doc.get("features")
        if not isinstance(features, list) or len(features) != 1:
            count = len(features) if isinstance(features, list) else 0
            raise _invalid(
                field,
                f"{os.path.basename(path)}: a FeatureCollection of {count} features; "
                "give one polygon",
            )
        return features[0]
    return doc


def _pick(rings: list[np.ndarray], field: str, name: str, what: str) -> tuple[int, list[int]]:
    """The index of the ring of largest area and of the rings inside it (its holes); a ring
    inside a hole (an island) is refused, rings outside the outline are ignored."""
    keep = [i for i, r in enumerate(rings) if len(r) >= 3]
    if not keep:
        raise _invalid(field, f"{name}: has no closed {what}")
    k = max(keep, key=lambda i: abs(_area(rings[i])))
    from matplotlib.path import Path as MplPath

    mpl = MplPath(rings[k])
    holes = [i for i in keep if i != k and mpl.contains_point(tuple(rings[i][0]))]
    for i in holes:
        inner = MplPath(rings[i])
        for j in holes:
            if j != i and inner.contains_point(tuple(rings[j][0])):
                raise _invalid(
                    field,
                    f"{name}: a closed {what} lies inside a hole of the outline (an island): "
                    "give one object",
                )
    return k, holes


def _rings_form(exterior: list, holes: list[list]) -> Any:
    """The ``polygon`` form of an outline and its holes."""
    return {"exterior": exterior, "holes": holes} if holes else exterior


def _area(r: np.ndarray) -> float:
    x, y = r[:, 0], r[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _extent(points: np.ndarray) -> float:
    return float(np.max(np.ptp(points, axis=0))) if len(points) else 0.0


def _steps_bezier(ctrl: np.ndarray, tol: float) -> int:
    """Equal parameter steps for a Bézier curve with control points ``ctrl`` (Wang's bound)."""
    d = len(ctrl) - 1
    if d < 2:
        return 1
    m = max(float(np.hypot(*(ctrl[i] - 2 * ctrl[i + 1] + ctrl[i + 2]))) for i in range(d - 1))
    return max(1, math.ceil(math.sqrt(d * (d - 1) * m / (8 * tol))))


# --- SVG ---------------------------------------------------------------------------------


def _read_svg(path: str, field: str, tol: float | None) -> Any:
    se = _need("svgelements", field, "SVG files")
    try:
        svg = se.SVG.parse(path)
    except Exception as e:  # svgelements raises ParseError, ValueError, … on bad files
        raise _invalid(field, f"{os.path.basename(path)}: is not a readable SVG ({e})") from None
    # Each closed subpath as its segments (transforms applied by svgelements).
    subpaths: list[list[Any]] = []
    for element in svg.elements():
        if not isinstance(element, se.Shape) or isinstance(element, se.SimpleLine):
            continue
        # A shape as a path, with its transform applied (reify: the coordinates it is drawn at).
        p = se.Path(element)
        p.reify()
        for sub in p.as_subpaths():
            segs = [s for s in sub if not isinstance(s, se.Move)]
            if not segs:
                continue
            closed = isinstance(segs[-1], se.Close) or (
                segs[0].start is not None and segs[-1].end == segs[0].start
            )
            if closed:
                subpaths.append(segs)
    if not subpaths:
        raise _invalid(field, f"{os.path.basename(path)}: has no closed path")
    # Rough rings (16 steps a curve) pick the outline; then it is flattened to the tolerance.
    rough = [_flatten_svg(se, s, None) for s in subpaths]
    k, holes = _pick(rough, field, os.path.basename(path), "path")
    tol = FLATTEN_RELATIVE * _extent(rough[k]) if tol is None else tol
    return _rings_form(
        _flatten_svg(se, subpaths[k], tol).tolist(),
        [_flatten_svg(se, subpaths[i], tol).tolist() for i in holes],
    )


def _flatten_svg(se: Any, segs: list[Any], tol: float | None) -> np.ndarray:
    """The vertices of a closed subpath: segment ends, and curves cut into steps (a fixed
    16 per curve when ``tol`` is None, for choosing the outline)."""
    pts: list[tuple[float, float]] = [(segs[0].start.x, segs[0].start.y)]
    for s in segs:
        if isinstance(s, (se.Line, se.Close)):
            n = 1
        elif tol is None:
            n = 16
        elif isinstance(s, se.Arc):
            a = max(abs(s.rx), abs(s.ry))
            n = max(1, math.ceil(abs(s.sweep) * math.sqrt(a / (8 * tol))))
        elif isinstance(s, se.CubicBezier):
            ctrl = np.array([[q.x, q.y] for q in (s.start, s.control1, s.control2, s.end)])
            n = _steps_bezier(ctrl, tol)
        elif isinstance(s, se.QuadraticBezier):
            ctrl = np.array([[q.x, q.y] for q in (s.start, s.control, s.end)])
            n = _steps_bezier(ctrl, tol)
        else:
            n = 1
        if n == 1:
            pts.append((s.end.x, s.end.y))
        else:
            xy = np.asarray(s.npoint(np.linspace(0.0, 1.0, n + 1)[1:]), dtype=float)
            pts += [(float(x), float(y)) for x, y in xy]
    return np.asarray(pts, dtype=float)


# --- DXF ---------------------------------------------------------------------------------


def _read_dxf(path: str, field: str, tol: float | None) -> Any:
    ezdxf = _need("ezdxf", field, "DXF files")
    try:
        doc = ezdxf.readfile(path)
    except (ezdxf.DXFError, ValueError) as e:
        raise _invalid(field, f"{os.path.basename(path)}: is not a readable DXF ({e})") from None
    # (vertices with bulges, OCS → WCS) of each closed polyline.
    polylines: list[tuple[np.ndarray, Any]] = []
    for entity in doc.modelspace().query("LWPOLYLINE POLYLINE"):
        if entity.dxftype() == "LWPOLYLINE":
            if not entity.closed:
                continue
            xyb = np.array([(x, y, b) for x, y, b in entity.get_points("xyb")], dtype=float)
        else:
            if not entity.is_closed or not entity.is_2d_polyline:
                continue
            xyb = np.array(
                [(v.dxf.location.x, v.dxf.location.y, v.dxf.bulge) for v in entity.vertices],
                dtype=float,
            )
        if len(xyb) >= 2:
            polylines.append((xyb, entity.ocs()))
    if not polylines:
        raise _invalid(field, f"{os.path.basename(path)}: has no closed LWPOLYLINE or POLYLINE")

    def wcs(ring: np.ndarray, ocs: Any) -> np.ndarray:
        if ocs.transform:
            return np.array([(p.x, p.y) for p in ocs.points_to_wcs(ring.tolist())], dtype=float)
        return ring

    rough = [wcs(_flatten_bulges(xyb, None), ocs) for xyb, ocs in polylines]
    k, holes = _pick(rough, field, os.path.basename(path), "polyline")
    tol = FLATTEN_RELATIVE * _extent(rough[k]) if tol is None else tol

    def ring(i: int) -> list:
        xyb, ocs = polylines[i]
        return wcs(_flatten_bulges(xyb, tol), ocs).tolist()

    return _rings_form(ring(k), [ring(i) for i in holes])


def _flatten_bulges(xyb: np.ndarray, tol: float | None) -> np.ndarray:
    """The vertices of a closed polyline with bulges (bulge = tan(θ/4), θ the arc's signed
    angle from a vertex to the next); arcs cut into equal angles (16 when ``tol`` is None)."""
    out: list[np.ndarray] = []
    n = len(xyb)
    for i in range(n):
        p, q, b = xyb[i, :2], xyb[(i + 1) % n, :2], xyb[i, 2]
        out.append(p)
        if b == 0 or np.allclose(p, q):
            continue
        theta = 4 * math.atan(b)
        chord = float(np.hypot(*(q - p)))
        r = chord / (2 * abs(math.sin(theta / 2)))
        steps = 16 if tol is None else max(1, math.ceil(abs(theta) * math.sqrt(r / (8 * tol))))
        # The centre: from the chord's midpoint along its normal, to the side the bulge turns.
        mid, d = (p + q) / 2, (q - p) / chord
        normal = np.array([-d[1], d[0]])
        h = r * math.cos(theta / 2)  # signed: the centre is left of p→q for b > 0 when θ < π
        centre = mid + normal * h * (1 if b > 0 else -1)
        a0 = math.atan2(p[1] - centre[1], p[0] - centre[0])
        for k in range(1, steps):
            a = a0 + theta * k / steps
            out.append(centre + r * np.array([math.cos(a), math.sin(a)]))
    return np.asarray(out, dtype=float)


# --- documents ---------------------------------------------------------------------------


def resolve_problem(problem: Any, prefix: str, base: str | None) -> Any:
    """``problem`` with a ``{"file": …}`` polygon replaced by what the file holds (the same
    object when there is none)."""
    if not isinstance(problem, Mapping):
        return problem
    poly = problem.get("polygon")
    if isinstance(poly, Mapping) and "file" in poly:
        field = f"{prefix}polygon" if not prefix else f"{prefix}.polygon"
        return {**problem, "polygon": read_file(poly, field, base)}
    return problem


def resolve_document(doc: Any, base: str | None) -> Any:
    """A document (one problem or an array) with its ``{"file": …}`` polygons read."""
    if isinstance(doc, list):
        return [resolve_problem(p, f"[{i}]", base) for i, p in enumerate(doc)]
    return resolve_problem(doc, "", base)


class _Unsure(Exception):
    """The text is not one the Python parser reads as the JSON front end does."""


def _pairs(pairs: list[tuple[str, Any]]) -> dict:
    d = dict(pairs)
    if len(d) != len(pairs):
        raise _Unsure  # a duplicate key: the JSON front end names it
    return d


def _constant(name: str) -> Any:
    raise _Unsure  # NaN, Infinity: not JSON; the JSON front end says so


def resolve_text(text: str, base: str | None) -> str:
    """The JSON text ``text`` with its ``{"file": …}`` polygons read; the text itself, byte
    for byte, when it has none or is not valid JSON (the JSON front end then reports it)."""
    if '"file"' not in text:
        return text
    try:
        doc = json.loads(text.lstrip("\ufeff"), object_pairs_hook=_pairs, parse_constant=_constant)
    except (ValueError, _Unsure, RecursionError):
        return text
    resolved = resolve_document(doc, base)
    if resolved is doc or (
        isinstance(doc, list) and all(a is b for a, b in zip(resolved, doc, strict=True))
    ):
        return text
    return json.dumps(resolved, allow_nan=False)


#: What ``grasp2d polygon FILE`` reads as a geometry file rather than a JSON document.
GEOMETRY_FILES = (".svg", ".dxf", ".wkt", ".geojson", *_image_io.IMAGE_TYPES)


def cli_text(command: str, path: str, read_document: Callable[[str], str]) -> str:
    """The document the command line runs for ``grasp2d COMMAND FILE``: ``FILE``'s text with
    its ``{"file": …}`` polygons read (relative to ``FILE``'s directory; to the working
    directory for ``-``); for ``grasp2d polygon`` a geometry file (.svg, .dxf, .wkt,
    .geojson) stands for ``{"polygon": {"file": FILE}}``."""
    if command == "polygon" and os.path.splitext(path)[1].lower() in GEOMETRY_FILES:
        return json.dumps({"polygon": read_file({"file": path}, "polygon")})
    text = read_document(path)
    return resolve_text(text, None if path == "-" else os.path.dirname(path))
