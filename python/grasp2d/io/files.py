"""Polygons from files and from geometry libraries, turned into the ``polygon`` forms the
JSON front end reads (an array of [x, y], WKT text, a GeoJSON object, ``{"exterior", "holes",
"source"}``).

* ``{"file": PATH, …}`` is read here, in Python, before the document reaches ``_core.run``
  (the core and the JSON crate do no file I/O), by the reader :mod:`grasp2d.io`'s table gives
  its extension (docs/formats.md says what each
  reads and refuses): ``.svg`` (:mod:`grasp2d.io.svg`: the filled area as resvg draws it,
  read in Rust by usvg), ``.dxf`` (:mod:`grasp2d.io.dxf`: ezdxf's entities, blocks exploded,
  loops by the even-odd rule), ``.wkt`` (the text, parsed by the JSON front end),
  ``.geojson``/``.json`` (a Polygon, a Feature of one, or a FeatureCollection of one
  feature), and image masks ``.png``, ``.jpg``, … (:mod:`grasp2d.io.image`). A relative
  PATH is relative to the directory of the document file on the command line, else to the
  working directory.
* SVG, DXF and image files give ``{"exterior", "holes", "source"}``; ``source`` says what
  the reading did (format, units, transform, tolerance, parts, warnings), ``grasp2d polygon``
  repeats it in its answer and the command line prints each warning on stderr
  (``grasp2d: warning: polygon.file: …``).
* Objects with ``__geo_interface__`` (shapely 2's Polygon, LinearRing, closed LineString;
  geopandas, …) become GeoJSON or a vertex array.

Errors are :class:`grasp2d.Grasp2dError` naming the field (``polygon.file: …``); a file type
whose library is not installed names the extra to install, ``grasp2d[io]`` (``grasp2d[image]``
for image masks).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import sys
from collections.abc import Callable, Mapping
from typing import Any

from grasp2d._core import Grasp2dError
from grasp2d.io import FILE_TYPES, GEOMETRY_FILES, READERS


def _invalid(field: str, reason: str) -> Grasp2dError:
    err = Grasp2dError(f"{field}: {reason}")
    err.field = field
    err.reason = reason
    return err


def _need(module: str, field: str, what: str) -> Any:
    """Import ``module`` (an optional dependency) or say which extra to install (the
    catalog's WKB geometries need shapely)."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise _invalid(
            field,
            f"reading {what} needs the optional dependency {module}: pip install 'grasp2d[io]'",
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
    fmt = READERS.get(ext)
    if fmt is None:
        raise _invalid(
            ffield,
            f"{path}: unknown file type {ext or '(none)'!r}; expected one of "
            f"{', '.join(FILE_TYPES)}",
        )
    keys = fmt.keys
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
    fmt.check_options(spec, field, _invalid)
    if not os.path.isfile(full):
        reason = "is a directory" if os.path.isdir(full) else "no such file"
        raise _invalid(ffield, f"cannot read {path}: {reason}")
    try:
        form = fmt.reader()(full, spec, ffield, None if tol is None else float(tol), _invalid)
    except OSError as e:
        raise _invalid(ffield, f"cannot read {path}: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise _invalid(ffield, f"{path}: is not UTF-8 text (byte {e.start})") from None
    except RecursionError:
        raise _invalid(ffield, f"{path}: is nested too deeply to read") from None
    if _ECHO and isinstance(form, Mapping) and isinstance(form.get("source"), Mapping):
        _ECHO.extend((ffield, w) for w in form["source"].get("warnings", ()))
    return form


#: While the command line resolves its document (cli_text): the (field, warning) pairs of
#: the files read, printed on stderr; a sentinel entry keeps the list true while empty.
_ECHO: list[tuple[str, str]] = []


def read_wkt(path: str, spec: Any, field: str, tol: float | None, invalid: Any) -> Any:
    """A ``.wkt`` file's text (the JSON front end parses it, as strict as GEOS)."""
    with open(path, encoding="utf-8-sig") as f:
        return f.read().strip()


def read_geojson(path: str, spec: Any, field: str, tol: float | None, invalid: Any) -> Any:
    """A ``.geojson``/``.json`` file's Polygon, Feature, or FeatureCollection's one feature."""
    name = os.path.basename(path)
    with open(path, encoding="utf-8-sig") as f:
        text = f.read()

    def pairs(items: list[tuple[str, Any]]) -> dict:
        seen: set[str] = set()
        for k, _ in items:
            if k in seen:
                raise _invalid(field, f"{name}: is not valid GeoJSON (duplicate key {k!r})")
            seen.add(k)
        return dict(items)

    def constant(c: str) -> Any:
        raise _invalid(field, f"{name}: is not valid JSON ({c} is not a JSON number)")

    def number(t: str) -> float:
        v = float(t)
        if not math.isfinite(v):
            shown = t if len(t) <= 24 else t[:21] + "…"
            raise _invalid(field, f"{name}: has the number {shown}, beyond double precision")
        return v

    try:
        doc = json.loads(text, object_pairs_hook=pairs, parse_constant=constant, parse_float=number)
    except RecursionError:
        raise _invalid(field, f"{name}: is JSON nested too deeply to read") from None
    except ValueError as e:
        if isinstance(e, Grasp2dError):
            raise
        raise _invalid(field, f"{name}: is not valid JSON ({e})") from None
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



def cli_text(command: str, path: str, read_document: Callable[[str], str]) -> str:
    """The document the command line runs for ``grasp2d COMMAND FILE``: ``FILE``'s text with
    its ``{"file": …}`` polygons read (relative to ``FILE``'s directory; to the working
    directory for ``-``); for ``grasp2d polygon`` a geometry file (.svg, .dxf, .wkt,
    .geojson) stands for ``{"polygon": {"file": FILE}}``."""
    _ECHO[:] = [("", "")]
    try:
        if command == "polygon" and os.path.splitext(path)[1].lower() in GEOMETRY_FILES:
            return json.dumps(
                {"polygon": read_file({"file": path}, "polygon")}, allow_nan=False
            )
        text = read_document(path)
        return resolve_text(text, None if path == "-" else os.path.dirname(path))
    finally:
        echoed, _ECHO[:] = _ECHO[1:], []
        for field, warning in echoed:
            # No standard error to say it on: the answer still carries it.
            with contextlib.suppress(OSError, ValueError, AttributeError):
                print(f"grasp2d: warning: {field}: {warning}", file=sys.stderr)
