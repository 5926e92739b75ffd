"""Turning Python values into the JSON documents of the Rust front end."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from grasp2d._core import Grasp2dError


def invalid(field: str, reason: str) -> Grasp2dError:
    """A :class:`Grasp2dError` for ``field`` (message ``"field: reason"``)."""
    err = Grasp2dError(f"{field}: {reason}")
    err.field = field
    err.reason = reason
    return err


def to_json_value(value: Any, field: str) -> Any:
    """Convert ``value`` to plain JSON data, naming ``field`` in any error.

    numpy scalars and arrays become numbers and lists; tuples become lists. NaN and
    infinities are rejected here (JSON has no token for them, and the Rust parser rejects
    Python's ``NaN``/``Infinity`` extensions), so that the error names the field.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.generic):
        value = value.item()
        if isinstance(value, (bool, str)):
            return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        if not math.isfinite(value):
            raise invalid(field, f"must be a finite number, got {value}")
        return value
    if isinstance(value, Mapping):
        out = {}
        for key, item in value.items():
            if not isinstance(key, str):
                raise invalid(field, f"keys must be strings, got {key!r}")
            out[key] = to_json_value(item, f"{field}.{key}" if field else key)
        return out
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, Sequence):
        return [to_json_value(item, f"{field}[{i}]") for i, item in enumerate(value)]
    raise invalid(field, f"cannot be converted to JSON (type {type(value).__name__})")


def dumps(document: Any) -> str:
    """The JSON text of ``document`` (a dict, or a list of dicts for several problems)."""
    return json.dumps(to_json_value(document, ""), allow_nan=False)


def records(items: Any, field: str, keys: Sequence[str], required: int | None = None) -> list:
    """Normalise a list of records given as mappings or as sequences in ``keys`` order."""
    if isinstance(items, np.ndarray):
        items = items.tolist()
    if isinstance(items, (str, bytes, Mapping)) or not isinstance(items, Sequence):
        raise invalid(field, f"must be a list of objects with keys {', '.join(keys)}")
    return [record(item, f"{field}[{i}]", keys, required) for i, item in enumerate(items)]


def record(item: Any, field: str, keys: Sequence[str], required: int | None = None) -> dict:
    """One record given as a mapping or as a sequence in ``keys`` order.

    A sequence has all the keys' values, or at least the first ``required`` of them.
    """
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
