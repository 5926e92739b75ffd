"""The batch APIs over numpy arrays: n wrench sets or n wrench-level fourth-finger problems in
one call, looped in Rust with the GIL released and the rows spread over the cores (no JSON).
Arguments are checked here, so errors name the argument and, for a row, its index.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from grasp2d import _core
from grasp2d._document import invalid

__all__ = ["BatchResult", "check_batch", "fourth_finger_batch"]


def check_batch(
    wrenches: Any,
    *,
    metrics: Sequence[str] | None = None,
    task_wrench: Sequence[float] | None = None,
) -> dict[str, np.ndarray]:
    """The exact force-closure decision and Q of n grasps at once (loop in Rust, GIL released,
    rows spread over the cores; no JSON and no LP).

    ``wrenches`` is an (n, k, 3) float64 array: grasp i is the k points ``wrenches[i]`` of wrench
    space, as in ``check(wrenches=wrenches[i])``. Returns a dict of arrays of length n:
    ``force_closure`` and ``uncertain`` (bool) and ``quality`` (float64), equal to
    :func:`check`'s, plus one float64 array per name in ``metrics`` (as in :func:`check`, each
    wrench its own frictionless contact for ``"linf"``; ``task_wrench`` for ``"task"``). Errors
    name the argument, e.g. ``wrenches[3, 1, 2]: must be finite, got nan``.

    >>> import numpy as np
    >>> cube = np.array([[[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]], float)
    >>> out = check_batch(np.concatenate([cube, cube + 1.0]), metrics=["volume"])
    >>> out["force_closure"].tolist(), out["quality"].tolist(), out["volume"].tolist()
    ([True, False], [1.0, 0.0], [8.0, 8.0])
    """
    names = None
    if metrics is not None:
        if isinstance(metrics, str) or not isinstance(metrics, Sequence):
            raise invalid("metrics", "must be a list of metric names")
        names = []
        for i, name in enumerate(metrics):
            if not isinstance(name, str):
                raise invalid(f"metrics[{i}]", f"must be a metric name, got {name!r}")
            names.append(name)
    task = None
    if task_wrench is not None:
        task = [_float(x, f"task_wrench[{i}]") for i, x in enumerate(task_wrench)]
    array = np.ascontiguousarray(_float_array(wrenches, "wrenches"))
    return _core.check_batch(array, names, task)


@dataclass(frozen=True)
class BatchResult:
    """Answers of :func:`fourth_finger_batch`: one read-only numpy array per field.

    ``tau_opt`` (NaN where infeasible), ``quality``, ``case`` (int64, 0 when R_fc4 is empty),
    ``feasible`` and ``degenerate`` (bool), ``fc_range`` (n×2: the ends of R_fc4, ±inf for an
    infinite end, NaN when empty), ``q_f``, ``status`` (int8: 0 solved, 1 infeasible, 2 the row
    was refused — e.g. its edge is too short for the margin —, 3 a solver failure on the row) and
    ``reason`` (an object array of str: why, for status 2 and 3; "" otherwise). A refused row has
    NaN answers and ``case`` −1; the other rows are answered as if alone.
    """

    tau_opt: np.ndarray
    quality: np.ndarray
    case: np.ndarray
    feasible: np.ndarray
    degenerate: np.ndarray
    fc_range: np.ndarray
    q_f: np.ndarray
    status: np.ndarray
    reason: np.ndarray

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


def _reasons(n: int, rows: Any, reasons: Any) -> np.ndarray:
    """The per-row reason as an object array of str ("" for the rows answered): 8 bytes a
    row, where numpy's str dtype would take 4 bytes per character of the longest reason for
    every row."""
    out = np.full(n, "", dtype=object)
    out[rows] = reasons
    return out


def fourth_finger_batch(
    alpha: Any, tau: Any, tau4_range: Any, lambda_: float = 1.0, margin: float = 0.0
) -> BatchResult:
    """Solve n wrench-level fourth-finger problems at once (loop in Rust, GIL released).

    ``alpha`` is (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth finger's edge;
    ``tau`` is (n, 3): τ1, τ2, τ3; ``tau4_range`` is (n, 2): [τ_min, τ_max] of the fourth
    edge. Every entry must be finite. Row i is the same problem as
    ``fourth_finger(fingers=list(zip(alpha[i, :3], tau[i])),
    fourth=(alpha[i, 3], *tau4_range[i]))``.
    Errors name the argument and row, e.g. ``alpha[12, 3]: must be finite, got nan``; a row the
    core refuses (``margin`` leaves no room on its edge, an unordered range) does not abort the
    batch: it gets ``status`` 2 and its ``reason``.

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
        "fc_range": out["fc_range"],
        "q_f": out["q_f"],
        "status": out["status"],
        "reason": _reasons(len(out["status"]), out["reason_rows"], out["reasons"]),
    }
    for array in fields.values():
        array.flags.writeable = False
    return BatchResult(**fields)
