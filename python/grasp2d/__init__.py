"""grasp2d: force-closure grasps of planar polygons (after Cornellà & Suárez).

Functions over simple objects — lists, dicts, numpy arrays — backed by a Rust core:

* :func:`fourth_finger` — the optimal position of a fourth frictionless finger;
* :func:`fourth_finger_batch` — the same for n problems given as numpy arrays;
* :func:`regions` — maximal force-closure independent regions of friction contacts;
* :func:`check` — force-closure test and Ferrari-Canny quality of a grasp;
* :func:`synthesize` — the certified best four-finger frictionless grasp of a polygon;
* :func:`run` — any command of the ``grasp2d`` command line on a JSON document;
* :func:`paper_object` — the octagon of the papers' examples.

Invalid input raises :class:`Grasp2dError` (a ``ValueError``; its message starts with the
field, and it has ``field`` and ``reason`` attributes). A numerical failure on valid input
raises :class:`SolverError` (a ``RuntimeError``).
"""

from grasp2d._core import MAX_DOCUMENT_BYTES, Grasp2dError, SolverError, __version__
from grasp2d.api import (
    Answer,
    BatchResult,
    check,
    fourth_finger,
    fourth_finger_batch,
    paper_object,
    regions,
    run,
    synthesize,
)

__all__ = [
    "MAX_DOCUMENT_BYTES",
    "Answer",
    "BatchResult",
    "Grasp2dError",
    "SolverError",
    "__version__",
    "check",
    "fourth_finger",
    "fourth_finger_batch",
    "paper_object",
    "regions",
    "run",
    "synthesize",
]
