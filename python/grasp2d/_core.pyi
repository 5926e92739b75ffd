"""Type stubs of the extension module ``grasp2d._core`` (crates/grasp2d-py, built by maturin).

The user-facing API is the package :mod:`grasp2d`, which wraps these functions.
"""

from collections.abc import Callable, Sequence
from typing import Any, Final

import numpy as np
import numpy.typing as npt

__version__: Final[str]
#: Largest JSON document (bytes) that :func:`run` and the command line accept.
MAX_DOCUMENT_BYTES: Final[int]
#: The commands of :func:`run`: "fourth-finger", "regions", "check", "polygon", "synthesize".
COMMANDS: Final[list[str]]

class Grasp2dError(ValueError):
    """Invalid input: the message starts with the offending field (``fingers[1].alpha: ...``)."""

    field: str
    reason: str

class SolverError(RuntimeError):
    """A numerical routine failed on valid input (please report it with the input)."""

    field: str
    reason: str

def run(
    command: str,
    document: str,
    progress: Callable[[int, float, float, float], Any] | None = None,
) -> str:
    """Run ``command`` on the JSON text ``document``; the pretty-printed JSON answer.
    ``progress(boxes, lower, upper, seconds)`` is called about every 50 ms while a
    ``synthesize`` search runs."""

def solve(
    command: str,
    document: Any,
    progress: Callable[[int, float, float, float], Any] | None = None,
) -> Any:
    """:func:`run` with the document and the answer as Python values, no JSON text between:
    ``document`` a dict or a list of dicts of plain values (dict, list, tuple, str, bool, int,
    float, None, numpy arrays of float64, int64 or bool) or the JSON text; the answer as
    ``json.loads(run(command, text))`` gives it, bit for bit. ``NotImplemented`` for a
    document of other values (the caller passes its JSON text instead)."""

def _time_solve(command: str, document: str, repeat: int = 100, rounds: int = 5) -> float:
    """Seconds per solve of the one problem in the JSON text ``document`` by the front end
    and the core alone (no text, no Python), the fastest of ``rounds`` rounds of ``repeat``
    (bench/python_boundary.py)."""

def paper_examples() -> dict[str, Any]:
    """The papers' data: ``edges``, ``vertices``, ``center_of_mass``, ``examples`` (paper 000's
    five worked examples with the printed values) and ``regions_example`` (paper 001's)."""

def paper_object() -> npt.NDArray[np.float64]:
    """The papers' object as an (8, 2) float64 array (clockwise)."""

def fourth_finger_batch(
    alpha: npt.NDArray[np.float64],
    tau: npt.NDArray[np.float64],
    tau4_range: npt.NDArray[np.float64],
    lambda_: float | None = None,
    margin: float | None = None,
) -> dict[str, npt.NDArray[Any]]:
    """n fourth-finger problems from float64 arrays (n, 4), (n, 3), (n, 2), with λ (default 1)
    and the margin (default 0) of every row: a dict of arrays
    tau_opt, quality, case (int64), degenerate, feasible (bool), fc_range (n, 2), q_f, status
    (int8: 0 solved, 1 infeasible, 2 invalid row, 3 solver failure), reason_rows (int64: the
    rows with status 2 or 3) and reasons (list of str, one per such row)."""

def check_batch(
    wrenches: npt.NDArray[np.float64],
    metrics: list[str] | None = None,
    task_wrench: list[float] | None = None,
) -> dict[str, npt.NDArray[Any]]:
    """n grasps of k raw wrenches ((n, k, 3) float64): a dict of arrays force_closure and
    uncertain (bool), quality, and one float64 array per metric asked for."""

def check_polygon_batch(
    polygon: npt.NDArray[np.float64],
    lambda_: npt.NDArray[np.float64],
    edge: npt.NDArray[np.int64] | None = None,
    t: npt.NDArray[np.float64] | None = None,
    points: npt.NDArray[np.float64] | None = None,
    mu: float | npt.NDArray[np.float64] | None = None,
    center_of_mass: list[float] | None = None,
    convention: str = "exact",
    snap_tolerance: float | None = None,
    holes: Sequence[npt.NDArray[np.float64]] | None = None,
) -> dict[str, Any]:
    """n grasps on one polygon ((m, 2) vertices, holes a sequence of (h, 2) rings), contacts
    as edge (n, k) int64 with t (n, k), or points (n, k, 2); λ (n,), μ a number or (n,): a
    dict of arrays force_closure, quality, uncertain, status (int8: 0 answered, 2 refused),
    reason_rows (int64) and reasons (list of str)."""

def fourth_finger_polygon_batch(
    polygon: npt.NDArray[np.float64],
    fourth_edge: npt.NDArray[np.int64],
    lambda_: npt.NDArray[np.float64],
    margin: npt.NDArray[np.float64],
    edge: npt.NDArray[np.int64] | None = None,
    t: npt.NDArray[np.float64] | None = None,
    points: npt.NDArray[np.float64] | None = None,
    center_of_mass: list[float] | None = None,
    snap_tolerance: float | None = None,
    holes: Sequence[npt.NDArray[np.float64]] | None = None,
) -> dict[str, Any]:
    """n fourth-finger problems on one polygon (holes a sequence of (h, 2) rings):
    fourth_finger_batch's dict plus t and point."""

def polygon_edges(
    vertices: npt.NDArray[np.float64],
    center_of_mass: tuple[float, float] | list[float] | None = None,
    holes: Sequence[npt.NDArray[np.float64]] | None = None,
) -> dict[str, Any]:
    """The core's edges of the polygon ``vertices`` ((n, 2) float64) with its ``holes`` (a
    sequence of (h, 2) float64 rings), the exterior's edges first, then each hole's: arrays
    starts, ends (N, 2), length, alpha, tau_start, tau_end (N,), normal (N, 2), ring (N,
    int64: 0 the exterior, k + 1 hole k), and center_of_mass (2,), area (float) and
    counter_clockwise (bool, of the exterior)."""

class Polygon:
    """The core's polygon: ``exterior`` ((n, 2) float64) and ``holes`` (a sequence of (m, 2)
    float64 arrays), validated as the documents' polygons are (errors name ``polygon[i]``,
    ``polygon.holes[k]``), about ``center_of_mass`` (default the region's centroid). Immutable."""

    def __init__(
        self,
        exterior: npt.NDArray[np.float64],
        holes: Sequence[npt.NDArray[np.float64]] | None = None,
        center_of_mass: tuple[float, float] | list[float] | None = None,
    ) -> None: ...
    @staticmethod
    def from_document(document: Any) -> Polygon:
        """The cleaned polygon of a ``polygon`` document (``{"polygon": …, "center_of_mass"?,
        "simplify"?}``, plain values or the JSON text), read as ``grasp2d polygon`` reads
        it, without its answer; ``NotImplemented`` for values that need the text path."""
    @property
    def auto_lambda(self) -> float | None:
        """λ = 1/r_max, the documents' ``"lambda": "auto"``; None when outside λ's range."""
    @property
    def exterior(self) -> npt.NDArray[np.float64]:
        """The exterior's vertices, (n, 2), in the order given."""
    @property
    def holes(self) -> list[npt.NDArray[np.float64]]:
        """The holes' vertices, each (m, 2)."""
    @property
    def area(self) -> float:
        """The area of the region (the exterior's minus the holes')."""
    @property
    def center_of_mass(self) -> npt.NDArray[np.float64]:
        """The centre of mass, (2,)."""
    @property
    def counter_clockwise(self) -> bool:
        """Whether the exterior runs counter-clockwise."""
    def locate(self, points: npt.NDArray[np.float64]) -> npt.NDArray[np.int8]:
        """Where each of ``points`` ((m, 2) float64) lies, decided exactly: 1 inside the
        region, 0 on the boundary of the exterior or of a hole, -1 outside or in a hole."""
    def contains(self, points: npt.NDArray[np.float64]) -> npt.NDArray[np.bool_]:
        """Whether each point is strictly inside the region: ``locate(points) == 1``."""
    def simplify(self, tolerance: float) -> Polygon:
        """Each ring simplified as a document's ``"simplify": tolerance`` (repeats dropped,
        collinear vertices merged, Douglas-Peucker), the result validated again."""
    def edges(self) -> dict[str, Any]:
        """The core's edges, as :func:`polygon_edges` gives them."""

def signed_area(ring: npt.NDArray[np.float64]) -> float:
    """The signed area of the ring ((n, 2) float64; positive counter-clockwise, 0 for fewer
    than three points) by the core's shoelace; the ring need not be a valid polygon."""

def svg_outline(text: str, tolerance: float | None = None, stroke: bool = False) -> dict[str, Any]:
    """The filled area of the SVG document ``text`` as resvg draws it (crates/grasp2d-svg):
    ``exterior``, ``holes``, ``units``, ``viewport_transform``, ``tolerance``, ``parts``, ``area``,
    ``total_area``, ``warnings``. A refusal raises :class:`Grasp2dError` (``field``
    ``"tolerance"`` when the tolerance is at fault, else empty)."""
