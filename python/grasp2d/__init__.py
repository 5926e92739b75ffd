"""grasp2d: force-closure grasps of planar polygons (after Cornellà & Suárez).

Functions over simple objects — lists, dicts, numpy arrays — backed by a Rust core:

* :func:`fourth_finger` — the optimal position of a fourth frictionless finger;
* :func:`fourth_finger_batch` — the same for n problems given as numpy arrays;
* :func:`regions` — maximal force-closure independent regions of friction contacts;
* :func:`check` — exact force-closure test, Ferrari-Canny quality and other metrics of a grasp;
* :func:`check_batch` — the same for n grasps of raw wrenches given as an (n, k, 3) array;
* :func:`check_polygon_batch`, :func:`fourth_finger_polygon_batch` — n grasps or fourth-finger
  problems on one polygon, contacts as arrays of (edge, t) or points, λ per row;
* :func:`polygon`, :func:`load_polygon` — a polygon from an array, WKT, GeoJSON, shapely, or
  an SVG, DXF, WKT or GeoJSON file, cleaned (closing repeats, collinear edges), with its edges;
* :func:`synthesize` — the certified best four-finger frictionless grasp of a polygon;
* :func:`catalog` — one question over many parts (files, JSON Lines, a table), on Dask: one
  row per part, resumable (``grasp2d[catalog]``);
* :func:`run` — any command of the ``grasp2d`` command line on a JSON document;
* :func:`paper_object` — the octagon of the papers' examples.

Invalid input raises :class:`Grasp2dError` (a ``ValueError``; its message starts with the
field, and it has ``field`` and ``reason`` attributes). A numerical failure on valid input
raises :class:`SolverError` (a ``RuntimeError``).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from grasp2d._core import MAX_DOCUMENT_BYTES, Grasp2dError, SolverError, __version__

if TYPE_CHECKING:
    from grasp2d._catalog import catalog
    from grasp2d.api import (
        Answer,
        CleanPolygon,
        SearchProgress,
        check,
        fourth_finger,
        load_polygon,
        paper_object,
        polygon,
        regions,
        run,
    )
    from grasp2d.batch import BatchResult, check_batch, fourth_finger_batch
    from grasp2d.polygon_batch import (
        PolygonBatchResult,
        check_polygon_batch,
        fourth_finger_polygon_batch,
    )
    from grasp2d.synthesis import synthesize

# The functions live in modules that import numpy (about 40 ms); they are imported on first
# use (PEP 562), so that `import grasp2d` and the command line start fast. The names and
# what they are stay the same as with eager imports.
_LAZY = {
    **dict.fromkeys(
        (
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
        ),
        "grasp2d.api",
    ),
    "synthesize": "grasp2d.synthesis",
    **dict.fromkeys(("BatchResult", "check_batch", "fourth_finger_batch"), "grasp2d.batch"),
    "catalog": "grasp2d._catalog",
    **dict.fromkeys(
        ("PolygonBatchResult", "check_polygon_batch", "fourth_finger_polygon_batch"),
        "grasp2d.polygon_batch",
    ),
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'grasp2d' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # once: later lookups are plain attribute reads
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})


__all__ = [
    "MAX_DOCUMENT_BYTES",
    "Answer",
    "BatchResult",
    "CleanPolygon",
    "Grasp2dError",
    "PolygonBatchResult",
    "SearchProgress",
    "SolverError",
    "__version__",
    "catalog",
    "check",
    "check_batch",
    "check_polygon_batch",
    "fourth_finger",
    "fourth_finger_batch",
    "fourth_finger_polygon_batch",
    "load_polygon",
    "paper_object",
    "polygon",
    "regions",
    "run",
    "synthesize",
]
