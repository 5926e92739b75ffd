"""A self-contained HTML report of the papers' worked examples, with their figures.

:func:`write_report` solves every worked example of the two papers through the public API
and writes ``report.html`` into a directory: one section per example with its input (the
JSON document), the computed answer beside the value the paper prints, and the figures
(embedded as base64 PNG, so the file opens offline and needs no other file). The figures
are also written next to it as PNG and SVG files.

* paper 000 (the optimal fourth finger): the five examples of section 4 (cases 1–4 and the
  degenerate case 2) at wrench level, drawn on the paper object (its Figures 4–8 and 2);
* paper 001 (independent regions): the example of section 5 — μ = 0.3, contacts on the
  paper object's edges L78, L67 and L23 in the paper's own convention — with its 12-row
  table and the regions of the best grasp (its Figure 4).

``python -m grasp2d.report DIR`` writes the report into DIR.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

from matplotlib.figure import Figure

from grasp2d import _core, plot
from grasp2d.api import Answer, regions, run
from grasp2d.paper import (
    L_TOLERANCE,
    RANGE_TOLERANCE,
    TOLERANCE,
    paper001_example,
    solve_examples,
)

__all__ = [
    "L_TOLERANCE",
    "Section",
    "build_sections",
    "fmt",
    "paper001_example",
    "write_report",
]


PAPER000 = "Cornellà & Suárez, optimal 2D 4-finger frictionless grasps (paper 000), section 4"
PAPER001 = "Cornellà & Suárez, force-closure independent regions (paper 001), section 5"


def fmt(x: Any, digits: int = 4) -> str:
    """A number as the report prints it: fixed ``digits`` decimals, ASCII minus, ±∞ for an
    infinite end (None), '—' for no value."""
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0  # no "-0.0000"
    return f"{x:.{digits}f}"


def _range(r: Sequence | None, digits: int = 4) -> str:
    if r is None:
        return "empty"
    lo = "-∞" if r[0] is None else fmt(r[0], digits)
    hi = "∞" if r[1] is None else fmt(r[1], digits)
    return f"[{lo}, {hi}]"


@dataclass
class Section:
    """One worked example: its input, the answer, the comparison rows and its figure."""

    key: str
    title: str
    source: str
    description: str
    document: Any
    answer: dict
    rows: list = field(default_factory=list)  # (quantity, computed, printed, ok | None)
    figure: Any = None
    extra_html: str = ""

    @property
    def ok(self) -> bool:
        return all(r[3] is not False for r in self.rows)


def _close(a: float | None, b: float | None, tolerance: float) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= tolerance


def _paper000_sections(samples: int) -> list[Section]:
    data = _core.paper_examples()
    edges = data["edges"]
    polygon = data["vertices"]
    sections = []
    examples = {ex["name"]: ex for ex in data["examples"]}
    for k, row in enumerate(solve_examples()):
        ex = examples[row.name]
        answer = cast(Answer, run("fourth-finger", {**row.problem, "samples": samples})).to_dict()
        computed = row.computed
        p = row.printed
        geometry = {
            "polygon": polygon,
            "center_of_mass": data["center_of_mass"],
            "fingers": [
                {
                    "edge": e,
                    "tau": t,
                    "alpha": edges[e]["alpha"],
                    "tau_range": [edges[e]["tau_min"], edges[e]["tau_max"]],
                }
                for e, t in zip(ex["finger_edges"], ex["tau"], strict=True)
            ],
            "fourth_edge": ex["fourth_edge"],
            "tau_range": [edges[ex["fourth_edge"]]["tau_min"], edges[ex["fourth_edge"]]["tau_max"]],
        }
        labels = [edges[e]["label"] for e in ex["finger_edges"]]
        fourth = edges[ex["fourth_edge"]]["label"]
        bound_name, bound_value = ex["internal_bound"]
        bounds = {
            f"C{b['fingers'][0]}{b['fingers'][1]}": b["value"] for b in computed["internal_bounds"]
        }
        bounds.update(
            {
                f"C{b['fingers'][1]}{b['fingers'][0]}": b["value"]
                for b in computed["internal_bounds"]
            }
        )
        rows = [
            ("τ4 opt", fmt(computed["tau_opt"]), fmt(p["tau_opt"], 3), row.checks["tau_opt"]),
            (
                "Q",
                fmt(computed["quality"]),
                fmt(p["quality"], 4 if round(p["quality"], 3) != p["quality"] else 3),
                row.checks["quality"],
            ),
            ("case", fmt(computed["case"]), fmt(p["case"]), row.checks["case"]),
            (
                "degenerate",
                fmt(computed["degenerate"]),
                fmt(p["degenerate"]),
                row.checks["degenerate"],
            ),
            (
                "R_fc4",
                _range(computed["fc_range"]),
                _range(p["fc_range"], 3),
                row.checks["fc_range"],
            ),
            (
                "Q_f" + (" (C_max)" if p["degenerate"] else ""),
                fmt(computed["q_f"]),
                fmt(p["q_f"], 3),
                row.checks["q_f"],
            ),
            (
                f"internal bound {bound_name}",
                fmt(bounds.get(bound_name)),
                fmt(bound_value, 3),
                _close(bounds.get(bound_name), bound_value, TOLERANCE)
                if bound_name in bounds
                else None,
            ),
        ]
        title = f"Paper 000, {row.name}"
        description = (
            f"Fingers 1–3 on {', '.join(labels)} at τ = {', '.join(fmt(t, 3) for t in ex['tau'])}; "
            f"the fourth finger on {fourth}, τ4 ∈ {_range(geometry['tau_range'], 3)} "
            f"(the paper's Figure {4 + k}). Wrench-level input from the paper's edge table, λ = 1."
        )
        fig = plot.fourth_finger_figure(
            row.problem,
            answer,
            title=f"{title}: τ4 = {fmt(computed['tau_opt'], 3)}, Q = {fmt(computed['quality'], 3)}",
            geometry=geometry,
        )
        sections.append(
            Section(
                key=f"paper000_{row.name.replace(' ', '_')}",
                title=title,
                source=PAPER000,
                description=description,
                document=row.problem,
                answer=computed,
                rows=rows,
                figure=fig,
            )
        )
    return sections


def _paper001_section() -> Section:
    data = _core.paper_examples()
    edges = data["edges"]
    example = paper001_example()
    mu, table_rows = example["mu"], example["table"]
    contacts = [
        {k: c[k] for k in ("theta", "tau_min", "tau_max", "tau_t")} for c in example["contacts"]
    ]
    document = {"mu": mu, "contacts": contacts}
    answer = regions(mu=mu, contacts=contacts).to_dict()
    by_labels = {tuple(sorted(g["grasp"])): g for g in answer["grasps"]}
    rows = []
    table = [
        "<table><thead><tr><th>comb.</th><th>primitive wrenches</th><th>L computed</th>"
        "<th>L printed</th><th></th><th>regions computed [τ1,n], [τ2,n], [τ3,n]</th>"
        "<th>regions printed</th></tr></thead><tbody>"
    ]
    matched = 0
    for printed in table_rows:
        comb, labels = printed["combination"], printed["wrenches"]
        length, printed_regions = printed["min_length"], printed["regions"]
        g = by_labels.get(tuple(sorted(labels)))
        ok = g is not None and _close(g["min_length"], length, L_TOLERANCE)
        computed_regions = "—" if g is None else ", ".join(_range(r, 3) for r in g["regions"])
        table.append(
            f"<tr><td>{comb}</td><td>{{{', '.join('ω' + x for x in labels)}}}</td>"
            f"<td>{fmt(None if g is None else g['min_length'])}</td><td>{fmt(length, 3)}</td>"
            f"<td class='{'ok' if ok else 'bad'}'>{'✓' if ok else '✗'}</td>"
            f"<td>{html.escape(computed_regions)}</td>"
            f"<td>{html.escape(', '.join(_range(r, 3) for r in printed_regions))}</td></tr>"
        )
        matched += ok
    table.append("</tbody></table>")
    n = len(table_rows)
    rows.append(
        (
            "L of the combinations (table below)",
            f"{matched} of {n} within ±{L_TOLERANCE:g}",
            f"{n} rows",
            matched == n,
        )
    )
    best = answer["best"]
    best_ok = best is not None and tuple(sorted(best["grasp"])) == tuple(
        sorted(table_rows[0]["wrenches"])
    )
    rows.insert(
        0,
        (
            "best grasp",
            "{" + ", ".join(best["grasp"]) + "}" if best else "—",
            "{" + ", ".join(table_rows[0]["wrenches"]) + "}",
            best_ok,
        ),
    )
    rows.insert(
        1,
        (
            "non-redundant grasps",
            str(len(answer["grasps"])),
            str(len(table_rows)),
            len(answer["grasps"]) == len(table_rows),
        ),
    )
    geometry = {
        "polygon": data["vertices"],
        "edges": list(example["edges"]),
        "center_of_mass": data["center_of_mass"],
        "tau_ranges": [[edges[e]["tau_min"], edges[e]["tau_max"]] for e in example["edges"]],
    }
    fig = plot.regions_figure(
        document,
        answer,
        title=f"Paper 001, section 5: best grasp {{{', '.join(best['grasp'])}}}, "
        f"L = {fmt(best['min_length'], 3)}",
        geometry=geometry,
    )
    note = (
        "<p>Only the shortest region of each row is fixed by the criterion (max L); the other "
        "regions of an optimal box are not unique, so the computed ones may differ from the "
        "printed ones while L agrees (e.g. combination 4's region 1).</p>"
    )
    return Section(
        key="paper001_regions",
        title="Paper 001, independent regions (μ = 0.3)",
        source=PAPER001,
        description=(
            "Three friction contacts on the paper object's edges L78, L67 and L23, μ = 0.3, "
            "in the paper's own convention (θ, the range of τ_n and τ_t of each contact as "
            "printed). "
            "The best non-redundant grasp and its independent regions (the paper's Figure 4), "
            "and the paper's 12-row table."
        ),
        document=document,
        answer=answer,
        rows=rows,
        figure=fig,
        extra_html="".join(table) + note,
    )


def _synthesis_section(examples: Sequence[Section]) -> Section:
    """Paper 000's next step (section 5): nothing fixed. The certified best four-finger grasp
    of the octagon (``grasp2d.synthesize``) beside the five examples' Q, which are what their
    fixed three fingers allow: the free optimum must beat every one of them."""
    data = _core.paper_examples()
    document = {
        "polygon": data["vertices"],
        "center_of_mass": data["center_of_mass"],
        "fingers": 4,
        "mu": 0,
        "lambda": 1,
        "tolerance": 1e-3,
        "top": 3,
    }
    answer = cast(Answer, run("synthesize", document)).to_dict()
    q = answer["quality"]
    rows: list = [
        ("Q, four fingers free (certified)", fmt(q), "—", None),
        ("upper bound (no grasp exceeds it)", fmt(answer["upper_bound"]), "—", None),
    ]
    names, values = [], []
    for ex in examples:
        qe = ex.answer["quality"]
        names.append(ex.title.removeprefix("Paper 000, "))
        values.append(qe)
        rows.append((f"{names[-1]}: Q with fingers 1–3 fixed", fmt(qe), "beaten", q > qe))
    fig = Figure(figsize=(12, 5.2), layout="constrained")
    left, right = fig.subplots(1, 2, width_ratios=[1.1, 1])
    plot.plot_synthesis(
        document["polygon"], answer, ax=left, center_of_mass=document["center_of_mass"]
    )
    left.set_title(
        f"The octagon's best grasp, nothing fixed: Q = {fmt(q, 4)} "
        f"(bound {fmt(answer['upper_bound'], 4)})",
        fontsize=10,
    )
    y = list(range(len(values) + 1))
    right.barh(y[1:], values, color="0.6", label="paper 000's examples (fourth finger optimal)")
    right.barh([0], [q], color="tab:blue", label="synthesize: all four fingers free")
    right.set_yticks(y, ["synthesize", *names], fontsize=8)
    right.invert_yaxis()
    right.axvline(q, color="tab:blue", lw=0.8, ls="--")
    right.set_xlabel("Q (wrench-space distance, λ = 1)")
    right.legend(fontsize=8, loc="lower right")
    right.set_title("Q of the five examples and of the free optimum", fontsize=10)
    return Section(
        key="paper000_synthesis",
        title="Paper 000, section 5: nothing fixed (synthesis)",
        source="grasp2d synthesize (docs/synthesis.md)",
        description=(
            "The certified best four-finger frictionless grasp of the rebuilt octagon (λ = 1, "
            "margin 0, tolerance 10⁻³), the question paper 000 leaves to future work. Each "
            "example fixes three fingers and places the fourth optimally, so the free optimum "
            "must beat all five (the examples are solved at wrench level from the paper's edge "
            "table, within 0.04 rad of the rebuilt edges: docs/conventions.md)."
        ),
        document=document,
        answer=answer,
        rows=rows,
        figure=fig,
    )


def build_sections(samples: int = plot.PROFILE_SAMPLES) -> list[Section]:
    """Every worked example of both papers, solved, with its figure (not yet written); the
    synthesis of the octagon after paper 000's examples."""
    examples = _paper000_sections(samples)
    return [*examples, _synthesis_section(examples), _paper001_section()]


CSS = """
body { font-family: system-ui, sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }
th { background: #f3f3f3; }
td.num { font-family: ui-monospace, monospace; }
.ok { color: #137333; font-weight: bold; } .bad { color: #b3261e; font-weight: bold; }
pre { background: #f7f7f7; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
img { max-width: 100%; height: auto; border: 1px solid #eee; }
.src { color: #666; font-size: 0.9em; }
"""


def _save(fig: Any, key: str, out: Path, formats: Sequence[str], dpi: int) -> tuple:
    """Render ``fig`` as PNG (for embedding) and write it as ``key.<ext>`` per format."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    png = buf.getvalue()
    files = []
    for ext in formats:
        name = f"{key}.{ext}"
        if ext == "png":
            (out / name).write_bytes(png)
        else:
            fig.savefig(out / name, format=ext, dpi=dpi)
        files.append(name)
    return png, files


def _object_figure() -> Any:
    data = _core.paper_examples()
    fig = Figure(figsize=(6.4, 4.6), layout="constrained")
    ax = plot.plot_object(
        data["vertices"], fig.add_subplot(), data["center_of_mass"], vertex_labels=True
    )
    ax.set_title("The object of the examples (paper 000, Figure 3, rebuilt)", fontsize=10)
    return fig


def _b64(png: bytes) -> str:
    return base64.b64encode(png).decode()


def _links(files: Sequence[str]) -> str:
    return " · ".join(f"<a href='{html.escape(f)}'>{html.escape(f)}</a>" for f in files)


def _check(ok: bool | None) -> str:
    if ok is None:
        return "<td>—</td>"
    return "<td class='ok'>✓</td>" if ok else "<td class='bad'>✗</td>"


def _json(value: Any) -> str:
    return html.escape(json.dumps(value, indent=2, ensure_ascii=False))


def _section_html(s: Section, png: bytes, files: list[str]) -> str:
    rows = "".join(
        f"<tr><td>{html.escape(q)}</td><td class='num'>{html.escape(c)}</td>"
        f"<td class='num'>{html.escape(p)}</td>{_check(ok)}</tr>"
        for q, c, p, ok in s.rows
    )
    answer = {k: v for k, v in s.answer.items() if k not in ("profile",)}
    mark = f"<span class='{'ok' if s.ok else 'bad'}'>{'✓' if s.ok else '✗'}</span>"
    image = _b64(png)
    links = _links(files)
    return f"""
<section id="{s.key}">
<h2>{html.escape(s.title)} {mark}</h2>
<p class="src">{html.escape(s.source)}</p>
<p>{html.escape(s.description)}</p>
<h3>Computed and printed</h3>
<table><thead><tr><th>quantity</th><th>grasp2d</th><th>paper</th><th>match</th></tr></thead>
<tbody>{rows}</tbody></table>
{s.extra_html}
<figure><img alt="{html.escape(s.title)}" src="data:image/png;base64,{image}">
<figcaption class="src">Files: {links}</figcaption></figure>
<details><summary>Input document</summary><pre>{_json(s.document)}</pre></details>
<details><summary>Computed answer</summary><pre>{_json(answer)}</pre></details>
</section>"""


def write_report(
    out_dir: str | os.PathLike,
    formats: Sequence[str] = ("png", "svg"),
    samples: int = plot.PROFILE_SAMPLES,
    dpi: int = 80,
    sections: Sequence[Section] | None = None,
) -> Path:
    """Solve the papers' worked examples and write ``report.html`` into ``out_dir``.

    The HTML is self-contained (figures embedded as base64 PNG, inline CSS, no scripts);
    each figure is also written next to it, once per format of ``formats`` (``"png"``,
    ``"svg"``), named after its section (``paper000_case_1.png``, …,
    ``paper001_regions.svg``). ``samples`` is the number of points of the D(τ4) curves.
    ``sections`` are those of :func:`build_sections` if already built. Returns the path of
    ``report.html``. A progress bar is shown on a terminal's stderr when this takes more
    than a second.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    sections = build_sections(samples) if sections is None else list(sections)
    progress = plot.progress(len(sections), "grasp2d: drawing the figures")
    parts = []
    obj_png, obj_files = _save(_object_figure(), "paper_object", out, formats, dpi)
    for s in sections:
        png, files = _save(s.figure, s.key, out, formats, dpi)
        parts.append(_section_html(s, png, files))
        progress.update(1)
    progress.close()
    matched = sum(s.ok for s in sections)
    summary = "".join(
        f"<tr><td><a href='#{s.key}'>{html.escape(s.title)}</a></td>{_check(s.ok)}</tr>"
        for s in sections
    )
    document = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>grasp2d {html.escape(_core.__version__)}: the papers' worked examples</title>
<style>{CSS}</style></head>
<body>
<h1>grasp2d {html.escape(_core.__version__)}: the papers' worked examples</h1>
<p>Every worked example of the two papers, solved by grasp2d and set beside the printed
values ({matched} of {len(sections)} match: τ4, Q, Q_f to ±{TOLERANCE:g}, R_fc4 to
±{RANGE_TOLERANCE:g}, L to ±{L_TOLERANCE:g}). τ, the regions and the object's coordinates are
in the object's length unit; Q, Q_f, C_ij and the face distances D are distances in wrench
space (f_x, f_y, λτ), λ = 1. Generated in {time.perf_counter() - start:.1f} s.</p>
<table><thead><tr><th>example</th><th>matches the paper</th></tr></thead>
<tbody>{summary}</tbody></table>
<h2>The object of the examples</h2>
<p>The papers' octagon (paper 000, Figure 3; its figure is lost, so it is rebuilt from the
edge table: docs/conventions.md), clockwise, centre of mass at the origin; edge Lij runs
from Vi to Vj.</p>
<figure><img alt="The paper object" src="data:image/png;base64,{_b64(obj_png)}">
<figcaption class="src">Files: {_links(obj_files)}</figcaption></figure>
{"".join(parts)}
</body></html>
"""
    path = out / "report.html"
    path.write_text(document, encoding="utf-8")
    return path


if __name__ == "__main__":
    print(write_report(sys.argv[1] if len(sys.argv) > 1 else "grasp2d-report"))
