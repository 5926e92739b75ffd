"""The HTML page of a catalog (``grasp2d catalog … --report FILE``): one self-contained file
(figures embedded as base64 PNG, inline CSS, no scripts) with the counts by status, the
distributions of the score (Q for synthesize, check and fourth-finger; L for regions; the area
for polygon) and of the seconds, the figures of the best and worst answered parts (drawn
from the row's own document and answer with :mod:`grasp2d.plot`), and the failed parts with
their errors.
"""

from __future__ import annotations

import base64
import html
import io
import json
import os
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from grasp2d.report import CSS, fmt

#: Parts drawn at each end (best and worst), and failed parts listed.
SHOWN = 3
MAX_FAILED = 100

#: The score of a row, by command: its column and what it is.
SCORES = {
    "synthesize": ("quality", "Q (Ferrari–Canny)"),
    "check": ("quality", "Q (Ferrari–Canny)"),
    "fourth-finger": ("quality", "Q (Ferrari–Canny)"),
    "regions": ("min_length", "L (shortest region)"),
    "polygon": ("area", "area"),
}


def _png(fig: Figure, dpi: int = 80) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return base64.b64encode(buf.getvalue()).decode()


def _score(table: Any, command: str) -> tuple[str, str]:
    column, label = SCORES[command]
    if command == "synthesize" and table[column].isna().all() and table["min_length"].notna().any():
        return "min_length", "L (shortest region)"  # "objective": "regions"
    return column, label


def distributions(table: Any, command: str) -> Figure:
    """Counts by status, the score's and the seconds' histograms, score against seconds."""
    fig = Figure(figsize=(11, 7.5), layout="constrained")
    (a, b), (c, d) = fig.subplots(2, 2)
    column, label = _score(table, command)
    ok = table[table["status"] == 0]
    certified = ok["certified"].fillna(False).astype(bool) if "certified" in ok else None
    kinds = {
        "answered": len(ok),
        "bad input (2)": int((table["status"] == 2).sum()),
        "grasp2d failure (1)": int((table["status"] == 1).sum()),
    }
    if certified is not None:
        kinds = {
            "certified": int(certified.sum()),
            "answered, not certified": int((~certified).sum()),
            **{k: v for k, v in kinds.items() if k != "answered"},
        }
    colors = ["tab:green", "tab:olive", "tab:orange", "tab:red"][-len(kinds) :]
    bars = a.bar(range(len(kinds)), list(kinds.values()), color=colors)
    a.bar_label(bars)
    a.set_xticks(range(len(kinds)), list(kinds), fontsize=8)
    a.set_title(f"{len(table)} parts by status", fontsize=10)
    a.set_ylabel("parts")
    scores = ok[column].dropna().to_numpy(dtype=float)
    b.hist(scores, bins=30, color="tab:blue")
    b.set_xlabel(label)
    b.set_ylabel("parts")
    b.set_title(f"{label} of the {len(scores)} answered parts", fontsize=10)
    seconds = table["seconds"].dropna().to_numpy(dtype=float)
    positive = np.maximum(seconds, 1e-4)
    if len(positive):
        edges = np.geomspace(positive.min(), max(positive.max(), positive.min() * 1.01), 31)
        c.hist(positive, bins=edges, color="tab:gray")
        c.set_xscale("log")
    c.set_xlabel("seconds per part (reading the file and answering)")
    c.set_ylabel("parts")
    total = float(seconds.sum()) if len(seconds) else 0.0
    c.set_title(
        f"time: median {fmt(float(np.median(seconds)) if len(seconds) else None, 3)} s, "
        f"total {total:.1f} s of worker time",
        fontsize=10,
    )
    if certified is not None:
        for mask, color, name in (
            (certified, "tab:green", "certified"),
            (~certified, "tab:olive", "not certified"),
        ):
            d.scatter(
                np.maximum(ok["seconds"][mask], 1e-4),
                ok[column][mask],
                s=10,
                color=color,
                label=name,
            )
        d.legend(fontsize=8)
    else:
        d.scatter(np.maximum(ok["seconds"], 1e-4), ok[column], s=10)
    d.set_xscale("log")
    d.set_xlabel("seconds")
    d.set_ylabel(label)
    d.set_title(f"{label} against time", fontsize=10)
    for ax in (a, b, c, d):
        ax.grid(alpha=0.3)
    return fig


def part_figure(row: Any, command: str) -> Figure | None:
    """The figure of one answered row (``grasp2d COMMAND --plot``'s), from its document and
    answer; None when it cannot be drawn."""
    from grasp2d import plot
    from grasp2d.plot._files import _plain_problem

    try:
        answer = json.loads(row.answer)
        document = _plain_problem(command, json.loads(row.document), answer)
        return plot.FIGURES[command](document, answer)
    except Exception:  # a figure that cannot be drawn leaves the page without it
        return None


def _rows(table: Any) -> str:
    return "".join(
        f"<tr><td>{html.escape(k)}</td><td class='num'>{html.escape(v)}</td></tr>" for k, v in table
    )


def _quantiles(x: Any, digits: int) -> str:
    x = np.asarray(x, dtype=float)
    if not len(x):
        return "—"
    q = np.quantile(x, [0, 0.1, 0.5, 0.9, 1])
    return " / ".join(fmt(float(v), digits) for v in q)


def write_report(table: Any, path: str | os.PathLike, command: str = "synthesize") -> str:
    """Write the page of ``table`` (a catalog's DataFrame) to ``path``; returns ``path``."""
    column, label = _score(table, command)
    ok = table[table["status"] == 0].sort_values(column, kind="stable", na_position="first")
    facts = [
        ("parts", str(len(table))),
        ("answered (status 0)", str(len(ok))),
        ("bad input (status 2)", str(int((table["status"] == 2).sum()))),
        ("grasp2d failures (status 1)", str(int((table["status"] == 1).sum()))),
    ]
    if "certified" in table:
        n = int(ok["certified"].fillna(False).astype(bool).sum())
        rate = f"{n} ({100 * n / len(ok):.1f} % of answered)" if len(ok) else "0"
        facts.append(("certified", rate))
    facts.append((f"{label}: min / 10 % / median / 90 % / max", _quantiles(ok[column].dropna(), 4)))
    facts.append(
        ("seconds: min / 10 % / median / 90 % / max", _quantiles(table["seconds"].dropna(), 3))
    )
    sections = []
    ends = [("Best", ok.iloc[::-1][:SHOWN]), ("Worst", ok.iloc[:SHOWN])]
    for title, rows in ends:
        items = []
        for row in rows.itertuples(index=False):
            fig = part_figure(row, command)
            image = (
                f"<img alt='{html.escape(str(row.id))}' src='data:image/png;base64,{_png(fig)}'>"
                if fig is not None
                else "<p>(no figure)</p>"
            )
            items.append(
                f"<figure>{image}<figcaption>{html.escape(str(row.id))}: {label} "
                f"{fmt(getattr(row, column))}, {fmt(row.seconds, 3)} s</figcaption></figure>"
            )
        sections.append(f"<h2>{title} {len(rows)} by {html.escape(label)}</h2>{''.join(items)}")
    failed = table[table["status"] != 0]
    listed = "".join(
        f"<tr><td>{html.escape(str(r.id))}</td><td class='num'>{int(r.status)}</td>"
        f"<td>{html.escape(str(r.error))}</td></tr>"
        for r in failed[:MAX_FAILED].itertuples(index=False)
    )
    more = f"<p>… and {len(failed) - MAX_FAILED} more.</p>" if len(failed) > MAX_FAILED else ""
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>grasp2d catalog: {len(table)} parts</title>
<style>{CSS}</style></head>
<body>
<h1>grasp2d catalog: {len(table)} parts, {html.escape(command)}</h1>
<table><tbody>{_rows(facts)}</tbody></table>
<figure><img alt="distributions" src="data:image/png;base64,{_png(distributions(table, command))}">
</figure>
{"".join(sections)}
<h2>Failed parts ({len(failed)})</h2>
<table><thead><tr><th>id</th><th>status</th><th>error</th></tr></thead><tbody>{listed}</tbody>
</table>{more}
</body></html>
"""
    with open(path, "w", encoding="utf-8") as f:
        f.write(page)
    return os.fspath(path)
