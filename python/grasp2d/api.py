"""The Python API: functions over simple objects (lists, dicts, numpy arrays).

Every function builds the same JSON document the command line reads and runs it through
the Rust core (``grasp2d._core.run``), so the Python API and the CLI give the same answer.
Invalid input raises :class:`grasp2d.Grasp2dError` (a ``ValueError``) whose message starts
with the offending field, e.g. ``fingers[1].alpha: must be a finite number, got nan``.
"""

from __future__ import annotations

import json
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from grasp2d import _core
from grasp2d._answer import Answer, wrap
from grasp2d._document import dumps, invalid, record, records

__all__ = [
    "Answer",
    "BatchResult",
    "check",
    "fourth_finger",
    "fourth_finger_batch",
    "paper_object",
    "regions",
    "run",
    "synthesize",
]

Document = Mapping[str, Any] | Sequence[Mapping[str, Any]] | str


def run(command: str, document: Document) -> Answer | list:
    """Run a command of the command line on a document and return the answer.

    ``command`` is ``"fourth-finger"``, ``"regions"`` or ``"check"``; ``document`` is a dict
    (one problem), a list of dicts (one answer per problem) or the JSON text itself. This is
    exactly what ``grasp2d COMMAND FILE`` does.

    >>> doc = {"fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
    ...                    {"alpha": 1.570, "tau": 0.4}],
    ...        "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}}
    >>> round(run("fourth-finger", doc).tau_opt, 3)
    -0.938
    """
    text = document if isinstance(document, str) else dumps(document)
    return wrap(json.loads(_core.run(command, text)))


def _options(lambda_: Any, margin: Any, samples: Any = None) -> dict:
    options = {"lambda": lambda_, "margin": margin}
    if samples is not None:
        options["samples"] = samples
    return options


def fourth_finger(
    *,
    fingers: Sequence[Any],
    fourth: Any | None = None,
    polygon: Any | None = None,
    fourth_edge: int | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float = 1.0,
    margin: float = 0.0,
    samples: int | None = None,
) -> Answer:
    """The optimal position of a fourth frictionless finger (paper 000, Proposition 3).

    Two forms, as in the JSON documents of ``grasp2d fourth-finger``:

    * wrench level: ``fingers`` = three ``{"alpha": α, "tau": τ}`` (or ``(α, τ)`` pairs) and
      ``fourth`` = ``{"alpha": α4, "tau_min": τmin, "tau_max": τmax}`` (or a triple), the
      force direction and torque range of the fourth finger's edge;
    * geometric: ``polygon`` (n×2 vertices; edge i runs from vertex i to i + 1), ``fingers`` =
      three ``{"edge": i, "t": t}`` (or ``(i, t)``; t ∈ [0, 1] along the edge) and
      ``fourth_edge`` = j; ``center_of_mass`` defaults to the area centroid.

    ``lambda_`` is the metric factor λ of the wrench (cos α, sin α, λτ); ``margin`` keeps the
    fourth finger that far (in τ units = length) from the edge's ends; ``samples`` = n adds
    the face distances and Q at n points over the edge (for plots).

    Returns an :class:`Answer` with the fields of the JSON answer: ``tau_opt``, ``quality``,
    ``case``, ``degenerate``, ``feasible``, ``fc_range`` (``None`` when empty; an infinite end
    is ``None``), ``fc_range_type``, ``q_f``, ``internal_bounds``, ``face_distances``,
    ``candidates``, ``method``, ``reason``, ``uncertain``, ``wrenches`` and, for geometric
    input, ``point``, ``t`` and ``fourth_edge`` (see the README for each).

    Example 3 of paper 000 (fingers on L12, L56, L78; the fourth on L67):

    >>> r = fourth_finger(fingers=[(0.0, 0.2), (2.774, 1.0), (1.570, 0.4)],
    ...                   fourth=(4.112, -2.463, -0.160))
    >>> round(r.tau_opt, 3), round(r.quality, 3), r.case
    (-0.938, 0.167, 3)
    """
    if polygon is None:
        if fourth is None:
            raise invalid("fourth", "is required (or give polygon and fourth_edge)")
        _no_polygon_options(fourth_edge=fourth_edge, center_of_mass=center_of_mass)
        document = {
            "fingers": records(fingers, "fingers", ("alpha", "tau")),
            "fourth": record(fourth, "fourth", ("alpha", "tau_min", "tau_max")),
            **_options(lambda_, margin, samples),
        }
    else:
        if fourth is not None:
            raise invalid("fourth", "give either fourth (wrench level) or polygon with fourth_edge")
        if fourth_edge is None:
            raise invalid("fourth_edge", "is required with polygon")
        document = {
            "polygon": polygon,
            "fingers": records(fingers, "fingers", ("edge", "t")),
            "fourth_edge": fourth_edge,
            **_options(lambda_, margin, samples),
        }
        if center_of_mass is not None:
            document["center_of_mass"] = center_of_mass
    return cast(Answer, run("fourth-finger", document))


def _friction_options(
    document: dict, mu: Any, lambda_: Any, convention: Any, center_of_mass: Any
) -> dict:
    for key, value in (
        ("mu", mu),
        ("lambda", lambda_),
        ("convention", convention),
        ("center_of_mass", center_of_mass),
    ):
        if value is not None:
            document[key] = value
    return document


def _no_polygon_options(**given: Any) -> None:
    for name, value in given.items():
        if value is not None:
            raise invalid(name, "only applies with polygon")


def regions(
    *,
    contacts: Sequence[Any] | None = None,
    polygon: Any | None = None,
    edges: Sequence[int] | None = None,
    mu: float | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float | None = None,
    convention: str | None = None,
) -> Answer:
    """Maximal force-closure independent regions (paper 001), as ``grasp2d regions``.

    Two forms:

    * wrench level: ``contacts`` = one ``{"theta": θ, "tau_min": τmin, "tau_max": τmax,
      "tau_t": τt}`` (or a tuple in that order; ``tau_t`` may be left out when ``mu`` is 0)
      per contact — θ the direction of the normal force, [τmin, τmax] the torque range of a
      unit normal force on the contact's edge, τt the torque of the tangential force. The
      torques follow paper 001's convention unless ``convention="exact"``;
    * geometric: ``polygon`` and ``edges`` = the edge index of each contact (may repeat);
      the primitive wrenches are the physically exact ones unless ``convention="paper"``.

    ``mu`` is the friction coefficient (absent or 0: frictionless contacts). Returns an
    :class:`Answer` with ``best`` (``None`` when no grasp is force-closure, with ``reason``;
    else ``grasp``, ``min_length`` and ``regions``, one [lo, hi] of τ per contact) and
    ``grasps`` (every non-redundant grasp with a force-closure box, best first).

    The example of paper 001 (three friction contacts, μ = 0.3):

    >>> r = regions(mu=0.3, contacts=[(1.570, -0.603, 2.196, 0.331),
    ...                               (4.112, -2.463, -0.160, 0.083),
    ...                               (4.957, 0.032, 1.204, 0.278)])
    >>> r.best.grasp, round(r.best.min_length, 3)
    (['1r', '1l', '2l', '3r'], 1.172)
    """
    if polygon is None:
        if contacts is None:
            raise invalid("contacts", "is required (or give polygon and edges)")
        _no_polygon_options(edges=edges, center_of_mass=center_of_mass)
        document: dict[str, Any] = {
            "contacts": records(
                contacts, "contacts", ("theta", "tau_min", "tau_max", "tau_t"), required=3
            )
        }
    else:
        if contacts is not None:
            raise invalid("contacts", "give either contacts (wrench level) or polygon with edges")
        if edges is None:
            raise invalid("edges", "is required with polygon")
        document = {"polygon": polygon, "edges": edges}
    return cast(
        Answer, run("regions", _friction_options(document, mu, lambda_, convention, center_of_mass))
    )


def check(
    *,
    contacts: Sequence[Any],
    polygon: Any | None = None,
    mu: float | None = None,
    center_of_mass: Sequence[float] | None = None,
    lambda_: float | None = None,
    convention: str | None = None,
) -> Answer:
    """Force-closure test and Ferrari-Canny quality of a grasp, as ``grasp2d check``.

    ``contacts`` are, at wrench level, ``{"theta": θ, "tau": τ, "tau_t": τt}`` (or tuples;
    ``tau_t`` may be left out when ``mu`` is 0) — θ the direction of the normal force, τ its
    torque; with ``polygon``, ``{"edge": i, "t": t}`` (or ``(i, t)``). ``mu``, ``lambda_`` and
    ``convention`` are as in :func:`regions`. Up to 1000 contacts.

    Returns an :class:`Answer` with ``force_closure`` (bool), ``quality`` (Q of the primitive
    wrenches, 0 when not force-closure), ``margin`` (of the LP test), ``rank``, ``uncertain``
    (floating point decides force closure) and ``wrenches``.

    The optimal grasp of example 3 of paper 000, frictionless:

    >>> c = check(contacts=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4), (4.112, -0.9384)])
    >>> c.force_closure, round(c.quality, 3)
    (True, 0.167)
    """
    if polygon is None:
        _no_polygon_options(center_of_mass=center_of_mass)
        document = {"contacts": records(contacts, "contacts", ("theta", "tau", "tau_t"), 2)}
    else:
        document = {"polygon": polygon, "contacts": records(contacts, "contacts", ("edge", "t"))}
    return cast(
        Answer, run("check", _friction_options(document, mu, lambda_, convention, center_of_mass))
    )


def synthesize(
    polygon: Any,
    *,
    center_of_mass: Sequence[float] | None = None,
    fingers: int = 4,
    mu: float = 0.0,
    lambda_: float = 1.0,
    margin: float = 0.0,
    tolerance: float = 1e-3,
    top: int = 1,
    time_limit: float | None = None,
) -> Answer:
    """The certified best grasp of a polygon, as ``grasp2d synthesize`` (docs/synthesis.md).

    Four frictionless fingers anywhere on the boundary (``fingers`` 2–3 and ``mu`` > 0 are
    refused for now), each keeping ``margin`` from its edge's ends, objective the
    Ferrari-Canny Q. Returns an :class:`Answer` with ``quality`` (Q of ``contacts``),
    ``upper_bound`` (no grasp has a larger Q), ``gap``, ``certified`` (gap ≤ ``tolerance``),
    ``contacts`` (``edge``, ``t``, ``point``, ``tau``), ``wrenches``, ``grasps`` (the ``top``
    best on distinct edge sets), ``stats``, ``timed_out``, ``box_limit_reached`` and ``reason``
    (when Q is 0).
    ``time_limit`` (seconds) stops early with the bound reached, ``certified`` false.

    >>> a = synthesize([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> a.certified, round(a.quality, 3)
    (True, 0.353)
    """
    document: dict[str, Any] = {
        "polygon": polygon,
        "fingers": fingers,
        "mu": mu,
        "lambda": lambda_,
        "margin": margin,
        "tolerance": tolerance,
        "top": top,
    }
    if center_of_mass is not None:
        document["center_of_mass"] = center_of_mass
    if time_limit is not None:
        document["time_limit"] = time_limit
    return cast(Answer, run("synthesize", document))


@dataclass(frozen=True)
class BatchResult:
    """Answers of :func:`fourth_finger_batch`: one read-only numpy array per field.

    ``tau_opt`` (NaN where infeasible), ``quality``, ``case`` (int64, 0 when R_fc4 is empty),
    ``feasible`` and ``degenerate`` (bool), ``fc_range`` (n×2: the ends of R_fc4, ±inf for an
    infinite end, NaN when empty) and ``q_f``.
    """

    tau_opt: np.ndarray
    quality: np.ndarray
    case: np.ndarray
    feasible: np.ndarray
    degenerate: np.ndarray
    fc_range: np.ndarray
    q_f: np.ndarray

    def __len__(self) -> int:
        return len(self.tau_opt)

    def to_dict(self) -> dict[str, np.ndarray]:
        """The fields as a dict of (writable) copies of the arrays."""
        return {name: getattr(self, name).copy() for name in self.__dataclass_fields__}


def _float_array(value: Any, name: str) -> np.ndarray:
    """``value`` as a float64 array; only real numbers are accepted: a bool, complex, str,
    date or object entry, or a masked array (whose mask would be dropped), is an error."""
    if isinstance(value, np.ma.MaskedArray):
        raise invalid(name, "must not be a masked array (fill or drop the masked entries)")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError, OverflowError, RecursionError) as e:
        raise invalid(name, f"cannot be converted to a float64 array ({e})") from None
    kind = array.dtype.kind
    if kind == "O":  # e.g. Python ints beyond int64: real numbers only, each as a float
        if not all(isinstance(x, numbers.Real) and not isinstance(x, bool) for x in array.flat):
            raise invalid(
                name,
                "cannot be converted to a float64 array (only real numbers are accepted, "
                "not bool, complex, str or other objects)",
            )
        try:
            return array.astype(np.float64)
        except (TypeError, ValueError, OverflowError) as e:
            raise invalid(name, f"cannot be converted to a float64 array ({e})") from None
    if kind not in "fiu":
        raise invalid(
            name,
            f"cannot be converted to a float64 array (it holds {array.dtype} entries; only "
            "real numbers are accepted)",
        )
    return np.asarray(array, dtype=np.float64)


def _float(value: Any, name: str) -> float:
    """A real number (int or float, also numpy's, not bool) as a float."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise invalid(name, f"must be a number, got {type(value).__name__}")
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise invalid(name, "is too large a number (beyond a float64)") from None


def fourth_finger_batch(
    alpha: Any, tau: Any, tau4_range: Any, lambda_: float = 1.0, margin: float = 0.0
) -> BatchResult:
    """Solve n wrench-level fourth-finger problems at once (loop in Rust, GIL released).

    ``alpha`` is (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth finger's edge;
    ``tau`` is (n, 3): τ1, τ2, τ3; ``tau4_range`` is (n, 2): [τ_min, τ_max] of the fourth
    edge. Every entry must be finite. Row i is the same problem as
    ``fourth_finger(fingers=list(zip(alpha[i, :3], tau[i])),
    fourth=(alpha[i, 3], *tau4_range[i]))``.
    Errors name the argument and row, e.g. ``alpha[12, 3]: must be finite, got nan``.

    >>> import numpy as np
    >>> b = fourth_finger_batch(np.array([[0.0, 2.774, 1.570, 4.112]]), np.array([[0.2, 1.0, 0.4]]),
    ...                         np.array([[-2.463, -0.160]]))
    >>> np.round(b.tau_opt, 3).tolist(), b.case.tolist()
    ([-0.938], [3])
    """
    out = _core.fourth_finger_batch(
        _float_array(alpha, "alpha"),
        _float_array(tau, "tau"),
        _float_array(tau4_range, "tau4_range"),
        _float(lambda_, "lambda_"),
        _float(margin, "margin"),
    )
    fields = {
        "tau_opt": out["tau_opt"],
        "quality": out["quality"],
        "case": out["case"],
        "feasible": out["feasible"],
        "degenerate": out["degenerate"],
        "fc_range": np.column_stack([out["fc_lo"], out["fc_hi"]]),
        "q_f": out["q_f"],
    }
    for array in fields.values():
        array.flags.writeable = False
    return BatchResult(**fields)


def paper_object() -> np.ndarray:
    """The object of the papers' examples as an (8, 2) array of vertices V1..V8.

    Clockwise, centre of mass at the origin, edge i from vertex i to vertex i + 1
    (edge 0 is the paper's L12). Rebuilt from paper 000's edge table (its figure is lost).

    >>> paper_object().shape
    (8, 2)
    """
    return _core.paper_object()
