"""SVG files read as a renderer draws them: ``{"file": "part.svg"}`` (options ``"tolerance"``,
the flattening tolerance of curves in the file's user units, and ``"stroke"``: strokes are
part of the object too), read by :func:`grasp2d.io.files.read_file`.

The reading is the Rust crate ``grasp2d-svg`` (``_core.svg_outline``): usvg, the tree resvg
renders from, resolves the SVG rules (CSS, ``<use>``/``<symbol>`` with their viewBox, nested
``<svg>``, units, ``transform-origin``, ``display``, ``visibility``, ``clip-path``), and the
object is the filled area: every visible shape with a fill, resolved by its ``fill-rule``,
stacked shapes united, clip paths intersected; strokes only with ``"stroke": true``;
``<mask>`` refused; text, images and filters left out with a warning. When the fill has
several disjoint parts the largest is the object, and a warning says so.

Coordinates are the root's user units (the outermost viewBox's; y down, so the object is
drawn mirrored in y-up axes, which changes no quality or region length). The polygon form
carries ``"source"``: ``format``, ``file``, ``units``, ``viewport_transform`` (``[a, b, c, d,
e, f]``, user units to the renderer's pixels: ``x' = a x + c y + e``, ``y' = b x + d y +
f``), ``tolerance``, ``parts``, ``area``, ``total_area`` and ``warnings``; ``grasp2d
polygon`` repeats it in its answer.
"""

from __future__ import annotations

import os
from typing import Any

from grasp2d import _core
from grasp2d._core import Grasp2dError
from grasp2d.io import READERS

#: The keys a ``{"file": …}`` of an SVG file may have.
SVG_KEYS = READERS[".svg"].keys

#: Largest SVG file read, in bytes (the Rust reader's own limit, checked before reading).
MAX_SVG_BYTES = 32 << 20


def read_svg(path: str, spec: Any, field: str, tol: float | None, invalid: Any) -> Any:
    """The ``polygon`` form of the SVG file at ``path`` (``field`` names ``polygon.file``)."""
    name = os.path.basename(path)
    parent = field.rsplit(".", 1)[0]
    stroke = spec.get("stroke", False)
    if not isinstance(stroke, bool):
        raise invalid(f"{parent}.stroke", f"must be true or false, got {stroke!r}")
    size = os.path.getsize(path)
    if size > MAX_SVG_BYTES:
        raise invalid(
            field, f"{name}: has {size} bytes, above the limit of {MAX_SVG_BYTES} (MAX_BYTES)"
        )
    with open(path, encoding="utf-8-sig") as f:
        text = f.read()
    try:
        o = _core.svg_outline(text, tol, stroke)
    except Grasp2dError as e:
        if e.field:
            raise invalid(f"{parent}.{e.field}", e.reason) from None
        raise invalid(field, f"{name}: {e.reason}") from None
    source = {
        "format": "svg",
        "file": name,
        "units": o["units"],
        "viewport_transform": o["viewport_transform"],
        "tolerance": o["tolerance"],
        "stroke": stroke,
        "parts": o["parts"],
        "area": o["area"],
        "total_area": o["total_area"],
        "warnings": o["warnings"],
    }
    return {"exterior": o["exterior"], "holes": o["holes"], "source": source}
