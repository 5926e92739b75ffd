"""The papers' worked examples, solved and checked, with the tolerances of the checks.

The examples and the values the papers print come from the Rust core
(``grasp2d._core.paper_examples()``). :func:`solve_examples` solves the five examples of
paper 000 through the public API, :func:`grasp2d.fourth_finger`, and checks them against
the printed values; :func:`paper001_example` is paper 001's example. The demo
(:mod:`grasp2d.demo`) and the report (:mod:`grasp2d.report`) both read from here.

One tolerance per compared quantity, all here:

* :data:`TOLERANCE` — τ_opt, Q, Q_f and the internal bounds C_ij of paper 000;
* :data:`RANGE_TOLERANCE` — the ends of R_fc4 of paper 000;
* :data:`L_TOLERANCE` — the lengths L of paper 001's table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from grasp2d import _core
from grasp2d.api import fourth_finger

__all__ = [
    "L_TOLERANCE",
    "RANGE_TOLERANCE",
    "TOLERANCE",
    "Row",
    "example_problems",
    "paper001_example",
    "solve_examples",
]

#: Tolerance of the comparisons with the paper (it truncates in places; docs/conventions.md).
TOLERANCE = 1e-3
#: Tolerance of the ends of R_fc4: they move by up to 0.006 when the α of the paper's edge
#: table are rounded to its 3 decimals, and the printed ends lie within that spread.
RANGE_TOLERANCE = 3e-3
#: L of paper 001's table is reproduced to within 0.003 (the printed data are rounded;
#: docs/conventions.md).
L_TOLERANCE = 3e-3


@dataclass
class Row:
    """One example: its problem, the computed answer, the printed values and the checks."""

    name: str
    problem: dict
    computed: dict
    printed: dict
    checks: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return all(self.checks.values())


def example_problems(data: dict | None = None) -> list:
    """(example, problem) pairs: the examples of paper 000 as fourth-finger documents."""
    data = _core.paper_examples() if data is None else data
    edges = data["edges"]
    out = []
    for ex in data["examples"]:
        fingers = [
            {"alpha": edges[e]["alpha"], "tau": t}
            for e, t in zip(ex["finger_edges"], ex["tau"], strict=False)
        ]
        f = edges[ex["fourth_edge"]]
        fourth = {"alpha": f["alpha"], "tau_min": f["tau_min"], "tau_max": f["tau_max"]}
        out.append((ex, {"fingers": fingers, "fourth": fourth}))
    return out


def paper001_example() -> dict:
    """Paper 001's worked example as the core holds it (``_core.paper_examples()``): ``mu``,
    the three ``contacts`` as printed (θ, the range of τ_n, τ_t: the paper's convention),
    their ``edges`` on the paper object (L78, L67, L23) and the printed 12-row ``table``
    (combination, primitive wrenches, L, regions), ranked by L."""
    result: dict = _core.paper_examples()["regions_example"]
    return result


def _close(a: float | None, b: float | None, tolerance: float = TOLERANCE) -> bool:
    """Equal to ±tolerance; None (an infinite end) only matches None or ±inf."""
    if a is None or b is None or math.isinf(a) or math.isinf(b):
        return (a is None or math.isinf(a)) and (b is None or math.isinf(b))
    return abs(a - b) <= tolerance


def _range_close(computed: list | None, printed: list) -> bool:
    return computed is not None and all(
        _close(c, p, RANGE_TOLERANCE) for c, p in zip(computed, printed, strict=True)
    )


def solve_examples() -> list[Row]:
    """Solve the five examples; one :class:`Row` each, with the checks done."""
    rows = []
    for ex, problem in example_problems():
        answer: dict[str, Any] = fourth_finger(**problem).to_dict()
        printed = {
            "tau_opt": ex["tau_opt"],
            "quality": ex["quality"],
            "case": ex["case"],
            "degenerate": ex["degenerate"],
            "fc_range": ex["fc_range"],
            "q_f": ex["q_f"],
        }
        checks = {
            "tau_opt": answer.get("tau_opt") is not None
            and _close(answer["tau_opt"], ex["tau_opt"]),
            "quality": _close(answer.get("quality"), ex["quality"]),
            "case": answer.get("case") == ex["case"],
            "degenerate": answer.get("degenerate") == ex["degenerate"],
            "fc_range": _range_close(answer.get("fc_range"), ex["fc_range"]),
            "q_f": _close(answer.get("q_f"), ex["q_f"]),
        }
        rows.append(Row(ex["name"], problem, answer, printed, checks))
    return rows
