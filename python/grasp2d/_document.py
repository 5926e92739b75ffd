"""Turning Python values into the JSON documents of the Rust front end."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from grasp2d._core import Grasp2dError
from grasp2d.io import files as _polygon_io


def invalid(field: str, reason: str) -> Grasp2dError:
    """A :class:`Grasp2dError` for ``field`` (message ``"field: reason"``)."""
    err = Grasp2dError(f"{field}: {reason}")
    err.field = field
    err.reason = reason
    return err


#: Deepest nesting of lists and dicts a document may have (the Rust parser's own limit is
#: 128; no document of grasp2d needs more than 4).
MAX_DEPTH = 100

#: Longest key quoted in a field name, in characters (as the JSON front end).
SHOWN_CHARS = 64


def _unsafe(c: str) -> bool:
    """A control character (C0, DEL, C1) or a lone surrogate: escaped in field names."""
    n = ord(c)
    return n < 0x20 or 0x7F <= n < 0xA0 or 0xD800 <= n < 0xE000


def _key(key: str) -> str:
    """A key as a field name shows it: control characters escaped, cut to SHOWN_CHARS."""
    shown = "".join(f"\\u{ord(c):04x}" if _unsafe(c) else c for c in key[:SHOWN_CHARS])
    return shown + "…" if len(key) > SHOWN_CHARS else shown


def _text(value: str, field: str) -> str:
    """``value`` if it can be UTF-8 (the JSON text); a lone surrogate is an error."""
    try:
        value.encode("utf-8")
    except UnicodeEncodeError as e:
        raise invalid(
            field, f"is not valid Unicode text (a lone surrogate at index {e.start})"
        ) from None
    return value


def _int(value: int, field: str) -> int | float:
    """An int as JSON: exactly when it fits 64 bits, else as the float it is near (the core
    reads numbers as f64 and names the field if it is too large); beyond a float, an error."""
    if -(2**63) <= value < 2**64:
        return value
    try:
        return float(value)
    except OverflowError:
        raise invalid(field, "is too large a number (beyond a float64)") from None


def to_json_value(value: Any, field: str, _depth: int = 0, _open: frozenset = frozenset()) -> Any:
    """Convert ``value`` to plain JSON data, naming ``field`` in any error.

    numpy scalars and arrays become numbers and lists; tuples become lists. NaN and
    infinities are rejected here (JSON has no token for them, and the Rust parser rejects
    Python's ``NaN``/``Infinity`` extensions), so that the error names the field; so are
    strings with lone surrogates (not UTF-8), ints beyond a float, lists or dicts that
    contain themselves or are nested more than :data:`MAX_DEPTH` deep.
    """
    if value is None or isinstance(value, bool):
        return value
    if isinstance(value, str):
        return _text(value, field)
    if isinstance(value, np.generic):
        value = value.item()
        if isinstance(value, bool):
            return value
        if isinstance(value, str):
            return _text(value, field)
    if isinstance(value, int):
        return _int(value, field)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise invalid(field, f"must be a finite number, got {value}")
        return value
    if isinstance(value, (Mapping, Sequence, np.ndarray)) and not isinstance(value, bytes):
        name = field or "document"
        if id(value) in _open:
            raise invalid(name, "contains itself (a list or dict that holds itself)")
        if _depth >= MAX_DEPTH:
            raise invalid(name, f"is nested more than {MAX_DEPTH} levels deep")
        inner = _open | {id(value)}
        if isinstance(value, Mapping):
            out = {}
            for key, item in value.items():
                if not isinstance(key, str):
                    raise invalid(name, f"keys must be strings, got {type(key).__name__}")
                sub = f"{field}.{_key(key)}" if field else _key(key)
                out[_text(key, sub)] = to_json_value(item, sub, _depth + 1, inner)
            return out
        items = value.tolist() if isinstance(value, np.ndarray) else value
        if not isinstance(items, list | Sequence):  # a 0-d array's tolist() is a scalar
            return to_json_value(items, field, _depth + 1, inner)
        return [
            to_json_value(item, f"{field}[{i}]", _depth + 1, inner) for i, item in enumerate(items)
        ]
    if hasattr(value, "__geo_interface__"):  # shapely, geopandas, …: GeoJSON or a ring
        return to_json_value(_polygon_io.geo_value(value, field or "document"), field, _depth + 1)
    raise invalid(field, f"cannot be converted to JSON (type {type(value).__name__})")


def dumps(document: Any, base: str | None = None) -> str:
    """The JSON text of ``document`` (a dict, or a list of dicts for several problems), with
    each ``"polygon": {"file": PATH}`` read (PATH relative to ``base``, default the working
    directory; :mod:`grasp2d.io.files`)."""
    doc = _polygon_io.resolve_document(to_json_value(document, ""), base)
    return json.dumps(doc, allow_nan=False)


def records(items: Any, field: str, keys: Sequence[str], required: int | None = None) -> list:
    """Normalise a list of records given as mappings or as sequences in ``keys`` order."""
    if type(items) is list or type(items) is tuple:  # the common case, without the ABCs
        return [
            dict(item) if type(item) is dict else record(item, f"{field}[{i}]", keys, required)
            for i, item in enumerate(items)
        ]
    if isinstance(items, np.ndarray):
        items = items.tolist()
    if isinstance(items, (str, bytes, Mapping)) or not isinstance(items, Sequence):
        raise invalid(field, f"must be a list of objects with keys {', '.join(keys)}")
    return [record(item, f"{field}[{i}]", keys, required) for i, item in enumerate(items)]


def record(item: Any, field: str, keys: Sequence[str], required: int | None = None) -> dict:
    """One record given as a mapping or as a sequence in ``keys`` order.

    A sequence has all the keys' values, or at least the first ``required`` of them.
    """
    if type(item) is dict:  # the common case, without the ABCs
        return dict(item)
    if isinstance(item, np.ndarray):
        item = item.tolist()
    if isinstance(item, Mapping):
        return dict(item)
    if isinstance(item, Sequence) and not isinstance(item, (str, bytes)):
        least = len(keys) if required is None else required
        if not least <= len(item) <= len(keys):
            count = f"{len(keys)}" if least == len(keys) else f"{least} to {len(keys)}"
            raise invalid(field, f"expected {count} values ({', '.join(keys)}), got {len(item)}")
        return dict(zip(keys, item, strict=False))
    raise invalid(field, f"must be an object with keys {', '.join(keys)} or a sequence")
