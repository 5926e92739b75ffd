"""``grasp2d demo``: the worked examples of paper 000, computed and beside the printed values.

The examples (three known fingers and the edge of the fourth, at wrench level) and the
values the paper prints come from the Rust core (``grasp2d._core.paper_examples()``);
each is solved through the public API, :func:`grasp2d.fourth_finger`. The demo then checks
paper 001's example and writes the report of :mod:`grasp2d.report` (``report.html`` with
the figures of every example) into ``--out DIR`` or a new temporary directory.
"""

from __future__ import annotations

import json
import math
import os
import sys
import tempfile
import time
from collections.abc import Callable
from typing import Any

from grasp2d import _core, report
from grasp2d._document import invalid

# The examples, their solving and the tolerances live in grasp2d.paper (shared with the
# report); their names stay importable from here.
from grasp2d.paper import (
    RANGE_TOLERANCE,
    TOLERANCE,
    Row,
    example_problems,
    solve_examples,
)

__all__ = [
    "RANGE_TOLERANCE",
    "TOLERANCE",
    "Row",
    "example_problems",
    "main",
    "solve_examples",
    "table",
]

PAPER = "paper 000 (Cornellà & Suárez, 2D 4-finger frictionless optimal grasps)"


def _num(x: float | None, digits: int = 4) -> str:
    if x is None:
        return "—"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    return f"{x:.{digits}f}".replace("-", "−")


def _end(x: float | None, lower: bool) -> str:
    if x is None or math.isinf(x):
        return "−∞" if lower else "∞"
    return _num(x, 3)


def _range(r: list | None) -> str:
    if r is None:
        return "empty"
    return f"({_end(r[0], True)}, {_end(r[1], False)})"


def _yes(b: Any) -> str:
    return {True: "yes", False: "no"}.get(b, "—")


HEADER = ("example", "", "case", "degen.", "τ_opt", "Q", "R_fc4", "Q_f", "")


def table(rows: list) -> str:
    """The rows as a text table: computed line, then the paper's line with ✓/✗."""
    lines = []
    for r in rows:
        c, p = r.computed, r.printed
        qf_label = " (C_max)" if p["degenerate"] else ""
        lines.append(
            (
                r.name,
                "grasp2d",
                str(c.get("case", "—")),
                _yes(c.get("degenerate")),
                _num(c.get("tau_opt")),
                _num(c.get("quality")),
                _range(c.get("fc_range")),
                _num(c.get("q_f")) + qf_label,
                "✓" if r.ok else "✗ " + ", ".join(k for k, v in r.checks.items() if not v),
            )
        )
        lines.append(
            (
                "",
                "paper",
                str(p["case"]),
                _yes(p["degenerate"]),
                _num(p["tau_opt"], 3),
                _num(p["quality"], 4 if round(p["quality"], 3) != p["quality"] else 3),
                _range(p["fc_range"]),
                _num(p["q_f"], 3) + qf_label,
                "",
            )
        )
    widths = [max(len(x[i]) for x in [HEADER, *lines]) for i in range(len(HEADER))]

    def fmt(cells: tuple) -> str:
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths, strict=False)).rstrip()

    out = [fmt(HEADER), "  ".join("─" * w for w in widths[:-1])]
    for i, line in enumerate(lines):
        out.append(fmt(line))
        if i % 2 == 1 and i != len(lines) - 1:
            out.append("")
    return "\n".join(out)


def check_out(out: str, force: bool = False) -> None:
    """Refuse an ``--out`` the demo must not write into: an empty name, or a directory that
    already holds files (the user's, which the report's would overwrite) unless ``force``."""
    if out == "":
        raise invalid("--out", "is empty; give a directory name")
    try:
        entries = os.listdir(out) if os.path.isdir(out) else []
    except OSError as e:
        raise invalid("--out", f"cannot read {out}: {e.strerror or e}") from None
    if entries and not force:
        raise invalid(
            "--out",
            f"{out} is not empty; give a new or empty directory, "
            "or add --force to write into it (overwriting the demo's files there)",
        )


def main(out: str | None = None, write: Callable[[str], None] = print, force: bool = False) -> int:
    """Run the demo; exit status 0 when every example matches the paper, else 1.

    ``out`` must be a new or empty directory unless ``force`` (see :func:`check_out`).
    """
    if out is not None:
        check_out(out, force)
    start = time.perf_counter()
    rows = solve_examples()
    elapsed = time.perf_counter() - start
    matched = sum(r.ok for r in rows)
    text = [
        f"grasp2d {_core.__version__} demo — {PAPER}:",
        "the optimal fourth finger in the five worked examples of section 4, computed by grasp2d",
        "and as printed in the paper.",
        "",
        table(rows),
        "",
        f"{matched} of {len(rows)} examples match the paper (τ_opt, Q, Q_f to ±{TOLERANCE:g}; "
        f"R_fc4 to ±{RANGE_TOLERANCE:g}, as its",
        "ends move by up to 0.006 when the table's α are rounded to 3 decimals; case and "
        "degenerate exactly).",
        f"Ran: {len(rows)} fourth-finger problems of paper 000 at wrench level (α, τ from its "
        "edge table),",
        f"solved by grasp2d.fourth_finger (Rust core) in {elapsed * 1000:.1f} ms.",
    ]
    # Paper 001's example and the report (figures of every example), into `out`.
    start = time.perf_counter()
    sections = report.build_sections()
    regions = sections[-1]
    best = regions.answer["best"]
    printed = report.paper001_example()["table"][0]
    text += [
        "",
        f"Paper 001, section 5 (independent regions, μ = {report.paper001_example()['mu']:g}): "
        f"best grasp {{{', '.join(best['grasp'])}}}, L = {best['min_length']:.4f} "
        f"(paper: {printed['min_length']:.3f});",
        f"L of its 12-row table: {regions.rows[-1][1]} {'✓' if regions.ok else '✗'}.",
    ]
    synthesis = sections[-2]
    beaten = max(r.computed["quality"] for r in rows)
    text += [
        "",
        "Nothing fixed (paper 000, section 5; grasp2d synthesize): the octagon's certified best "
        f"four-finger grasp has Q = {synthesis.answer['quality']:.4f}",
        f"(upper bound {synthesis.answer['upper_bound']:.4f}), above every example's "
        f"(best {beaten:.4f}) {'✓' if synthesis.ok else '✗'}.",
        "",
    ]
    out = tempfile.mkdtemp(prefix="grasp2d-demo-") if out is None else out
    path = os.path.join(out, "paper000_examples.json")
    record = [
        {
            "name": r.name,
            "problem": r.problem,
            "computed": r.computed,
            "printed": r.printed,
            "matches": r.checks,
        }
        for r in rows
    ]
    try:
        os.makedirs(out, exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(record, f, indent=2, ensure_ascii=False)
            f.write("\n")
        page = report.write_report(out, sections=sections)
    except OSError as e:
        raise invalid("--out", f"cannot write into {out}: {e.strerror or e}") from None
    text += [
        f"Wrote {path}",
        f"and the report {page} (self-contained HTML, open it in a browser;",
        f"its figures are beside it as PNG and SVG) in {time.perf_counter() - start:.1f} s.",
    ]
    write("\n".join(text))
    return 0 if matched == len(rows) and regions.ok and synthesis.ok else 1


if __name__ == "__main__":
    sys.exit(main())
