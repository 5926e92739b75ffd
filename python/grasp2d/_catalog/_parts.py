"""What a catalog runs over: its INPUT turned into parts, each an ``id`` and where its
polygon (or whole document) comes from.

* a folder (every outline file under it, recursively: the extensions ``polygon`` reads) or a
  glob (``parts/*.svg``), one part per file, ``id`` the path relative to the folder or as
  matched;
* a JSON Lines file (``.jsonl``, ``.ndjson``): one document per line, merged over the
  template; ``id`` the line's own ``"id"`` (removed from the document) or ``line N``;
* a (Geo)Parquet file or a pandas / GeoPandas table with a geometry column (WKB bytes, WKT
  or GeoJSON text, or geometry objects with ``__geo_interface__``; by default a GeoDataFrame's
  active geometry, a GeoParquet file's primary column, else ``geometry``); ``id`` its ``id``
  column if it has one, else the row index;
* in Python also a mapping ``{id: polygon}`` or a sequence of polygons (ids ``0``, ``1``, …).

Nothing is read here but the list of files and the table's rows: each file is read where
its part runs (on a worker), so a broken file is that part's row, not the catalog's end.
"""

from __future__ import annotations

import glob
import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from grasp2d.io import files as _polygon_io

#: JSON Lines inputs, by extension.
JSONL_TYPES = (".jsonl", ".ndjson")


class PartsError(ValueError):
    """An INPUT that gives no parts: ``field: problem`` (the CLI's exit 2)."""


@dataclass(frozen=True)
class Part:
    """One part: ``kind`` is ``"file"`` (``value`` its path), ``"polygon"`` (a ``polygon``
    form), ``"wkb"`` (bytes), ``"document"`` (a whole problem) or ``"error"`` (``value`` the
    message); ``base`` is the folder relative file names are read from (absolute)."""

    id: str
    kind: str
    value: Any
    base: str | None = None


def _is_table(x: Any) -> bool:
    return hasattr(x, "columns") and hasattr(x, "iterrows")


def parts_of(
    source: Any, geometry: str | None = None, id_column: str | None = None, field: str = "INPUT"
) -> list[Part]:
    """The parts of ``source`` (see the module's doc), in order, ids unique."""
    if isinstance(source, (str, os.PathLike)):
        parts = _path_parts(os.fspath(source), geometry, id_column, field)
    elif _is_table(source):
        parts = _table_parts(source, geometry, id_column, field)
    elif isinstance(source, Mapping):
        parts = [_polygon_part(str(k), v) for k, v in source.items()]
    elif isinstance(source, Sequence):
        parts = [_polygon_part(str(i), v) for i, v in enumerate(source)]
    else:
        raise PartsError(
            f"{field}: expected a folder, a glob, a .jsonl or .parquet file, a table, a "
            f"mapping or a sequence of polygons, got {type(source).__name__}"
        )
    seen: set[str] = set()
    for p in parts:
        if p.id in seen:
            raise PartsError(f"{field}: the id {p.id!r} is given to two parts; ids must be unique")
        seen.add(p.id)
    return parts


def _polygon_part(id_: str, value: Any) -> Part:
    if hasattr(value, "__geo_interface__"):
        try:
            value = _polygon_io.geo_value(value, "polygon")
        except ValueError as e:
            return Part(id_, "error", str(e))
    return Part(id_, "polygon", value)


def _is_outline(path: str) -> bool:
    return os.path.splitext(path)[1].lower() in _polygon_io.FILE_TYPES


def _path_parts(path: str, geometry: str | None, id_column: str | None, field: str) -> list[Part]:
    ext = os.path.splitext(path.rstrip(os.sep))[1].lower()
    if ext == ".parquet" and os.path.exists(path):
        import pandas as pd

        try:
            table = pd.read_parquet(path)
        except Exception as e:  # pyarrow raises ArrowInvalid, OSError, … on a bad file
            raise PartsError(f"{field}: {path}: is not a readable Parquet table ({e})") from None
        return _table_parts(table, geometry or _geoparquet_column(path), id_column, field)
    if ext in JSONL_TYPES and os.path.isfile(path):
        return _jsonl_parts(path, field)
    if os.path.isdir(path):
        found = []
        for root, dirs, files in os.walk(path):
            # Hidden folders and catalogs' own output folders (R.parquet/) are not parts.
            dirs[:] = sorted(
                d for d in dirs if not d.startswith(".") and not d.endswith(".parquet")
            )
            found += [
                os.path.join(root, f)
                for f in files
                if not f.startswith((".", "_")) and _is_outline(f)
            ]
        files_ = sorted(found, key=lambda f: os.path.relpath(f, path))
        # Read relative to the folder, so that an error names the file as the CLI does for
        # a document in that folder ({"polygon": {"file": "a/b.svg"}}).
        base = os.path.abspath(path)
        parts = []
        for f in files_:
            rel = os.path.relpath(f, path)
            parts.append(Part(rel.replace(os.sep, "/"), "file", rel, base))
        if not parts:
            kinds = ", ".join(_polygon_io.FILE_TYPES)
            raise PartsError(f"{field}: {path}: holds no outline file ({kinds})")
        return parts
    if glob.has_magic(path):
        matched = sorted(f for f in glob.glob(path, recursive=True) if os.path.isfile(f))
        if not matched:
            raise PartsError(f"{field}: {path}: matches no file")
        return [Part(f, "file", f, os.getcwd()) for f in matched]
    if os.path.isfile(path):
        return [Part(path, "file", path, os.getcwd())]
    raise PartsError(f"{field}: {path}: no such file or directory")


def _geoparquet_column(path: str) -> str | None:
    """The primary geometry column a GeoParquet file names in its ``geo`` metadata (GeoPandas
    writes the GeoDataFrame's active geometry there, whatever its name); None if it has none."""
    import pyarrow.parquet as pq

    try:
        meta = pq.read_schema(path).metadata or {}
        column = json.loads(meta[b"geo"])["primary_column"]
    except Exception:  # a folder, no `geo` key, other JSON: the column named geometry
        return None
    return column if isinstance(column, str) else None


def _jsonl_parts(path: str, field: str) -> list[Part]:
    base = os.path.dirname(os.path.abspath(path))
    parts = []
    try:
        with open(path, encoding="utf-8-sig") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError) as e:
        raise PartsError(f"{field}: {path}: cannot read: {e}") from None
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        name = f"line {n}"
        try:
            doc = json.loads(line)
        except ValueError as e:
            parts.append(Part(name, "error", f"{name}: is not valid JSON ({e})"))
            continue
        if not isinstance(doc, dict):
            kind = type(doc).__name__
            parts.append(
                Part(name, "error", f"{name}: must be a JSON object (one problem), got {kind}")
            )
            continue
        if "id" in doc:
            given = doc.pop("id")
            name = given if isinstance(given, str) else json.dumps(given)
        parts.append(Part(name, "document", doc, base))
    if not parts:
        raise PartsError(f"{field}: {path}: holds no document")
    return parts


def _table_parts(table: Any, geometry: str | None, id_column: str | None, field: str) -> list[Part]:
    column = geometry or getattr(getattr(table, "geometry", None), "name", None) or "geometry"
    if column not in table.columns:
        raise PartsError(
            f"{field}: the table has no geometry column {column!r} (columns: "
            f"{', '.join(map(str, table.columns))}); name it with --geometry"
        )
    if id_column is not None and id_column not in table.columns:
        raise PartsError(f"{field}: the table has no id column {id_column!r}")
    idc = id_column or ("id" if "id" in table.columns else None)
    ids = [str(v) for v in (table[idc] if idc else table.index)]
    parts = []
    for id_, g in zip(ids, table[column], strict=True):
        if isinstance(g, (bytes, bytearray, memoryview)):
            g = bytes(g)
            if g[:1] in (b"\x00", b"\x01"):  # WKB opens with its byte order, 0 or 1
                parts.append(Part(id_, "wkb", g))
                continue
            try:  # text stored as binary
                g = g.decode("utf-8")
            except UnicodeDecodeError:
                parts.append(Part(id_, "error", f"{column}: is neither WKB nor WKT text"))
                continue
        if g is None or (isinstance(g, float) and g != g):
            parts.append(Part(id_, "error", f"{column}: is missing"))
        elif isinstance(g, str) and g.lstrip().startswith("{"):
            try:
                parts.append(Part(id_, "polygon", json.loads(g)))
            except ValueError as e:
                parts.append(Part(id_, "error", f"{column}: is not valid GeoJSON ({e})"))
        else:
            parts.append(_polygon_part(id_, g))
    return parts
