"""Benchmark: ``grasp2d.catalog`` over a corpus that packages ship, on 1 and 2 local workers.

The corpus: the glyphs of DejaVu Sans, the font matplotlib bundles (mpl-data/fonts/ttf), each
written as an SVG file with its quadratic and cubic curves (matplotlib.textpath.TextPath; one em
= 100 units; the outline is the glyph's largest closed path, the paths inside it its holes, as
grasp2d's SVG reader takes them), and scikit-image's ``data.horse()`` mask as a PNG. By default
the printable ASCII and Latin-1 glyphs (``--chars all``: every glyph of the font's cmap). With
``--icons DIR`` also the filled icons of bootstrap-icons (``npm pack bootstrap-icons``, its
``package/icons``: the ``*-fill.svg`` files, the first ``--icons-max`` of them), each scaled from
its 16-unit view box to the em of 100 so that one ``--simplify`` fits both.

The question: ``synthesize`` with its defaults (four frictionless fingers, certified to 1e-3),
``--time-limit`` seconds a part, each outline first simplified by ``--simplify`` units (the
curves are read to 1e-4 of the glyph, hundreds of edges; an older synthesize refused more than
100, and such refusals are still counted if a build has them).

Reported, in one run: the machine's load average before and after, the counts by status, the
certified rate, the Q and seconds distributions, the wall time on 1 and on 2 worker processes
side by side on the same parts (LocalCluster, cluster start included; ``--repeat N`` runs the
pair N times, alternating, and keeps each one's best) and their ratio, the re-run of the
finished catalog (reads, computes nothing), the per-task cost that batching removes (the cheap
``polygon`` question on the same parts, one part a task against the default batches), the peer
a user would write on a sample of the parts (uniform random four-contact grasps, their Q by
``grasp2d.check_polygon_batch``, the best kept) against the certified Q, and the plan for 10⁵
parts on a cluster from the measured cost per part. Not a test:

    .venv/bin/python bench/catalog.py [--chars latin|all] [--time-limit 2] [--simplify 1]
        [--no-horse] [--icons DIR] [--icons-max 100] [--sample 20] [--samples 5000]
        [--repeat 1] [--report catalog.html] [--out table.md]

The scaling alone (1 against 2 workers, twice each, the load before and after; under 3 minutes
on 2 cores), for a quiet machine:

    .venv/bin/python bench/catalog.py --scaling
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.font_manager import FontProperties
from matplotlib.path import Path as MplPath
from matplotlib.textpath import TextPath

import grasp2d
from machine import describe

FONT = os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")
EM = 100.0


def characters(which: str) -> list[str]:
    """The characters of the corpus: printable ASCII and Latin-1, or every one of the font."""
    if which == "all":
        from fontTools.ttLib import TTFont  # type: ignore[import-untyped]

        return [chr(c) for c in sorted(TTFont(FONT).getBestCmap())]
    return [chr(c) for c in [*range(0x21, 0x7F), *range(0xA1, 0x100)]]


def glyph_svg(ch: str, prop: FontProperties) -> str | None:
    """The glyph as an SVG path with its curves (None when it has no closed outline)."""
    try:
        path = TextPath((0, 0), ch, size=EM, prop=prop)
    except AttributeError:  # matplotlib fails on a glyph with no contour at all
        return None
    if len(path.vertices) < 3:
        return None
    d = []
    for verts, code in path.iter_segments(curves=True, simplify=False):
        xy = " ".join(f"{v:.4f}" for v in verts)
        if code == MplPath.MOVETO:
            d.append(f"M {xy}")
        elif code == MplPath.LINETO:
            d.append(f"L {xy}")
        elif code == MplPath.CURVE3:
            d.append(f"Q {xy}")
        elif code == MplPath.CURVE4:
            d.append(f"C {xy}")
        elif code == MplPath.CLOSEPOLY:
            d.append("Z")
    return f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{" ".join(d)}"/></svg>\n'


def icons(folder: Path, source: Path, most: int) -> int:
    """bootstrap-icons' filled icons, each wrapped in a scale from 16 units to the em of 100."""
    n = 0
    for path in sorted(source.glob("*-fill.svg"))[:most]:
        text = path.read_text(encoding="utf-8")
        inner = text[text.index(">", text.index("<svg")) + 1 : text.rindex("</svg>")]
        (folder / f"icon-{path.name}").write_text(
            f'<svg xmlns="http://www.w3.org/2000/svg"><g transform="scale({EM / 16:g})">'
            f"{inner}</g></svg>\n",
            encoding="utf-8",
        )
        n += 1
    return n


def corpus(folder: Path, which: str, horse: bool) -> int:
    prop = FontProperties(fname=FONT)
    n = 0
    for ch in characters(which):
        svg = glyph_svg(ch, prop)
        if svg is not None:
            (folder / f"glyph-U+{ord(ch):04X}.svg").write_text(svg)
            n += 1
    if horse:
        from PIL import Image
        from skimage import data

        mask = ~data.horse()  # the horse is the dark region
        Image.fromarray(np.where(mask, 255, 0).astype(np.uint8)).save(folder / "horse.png")
        n += 1
    return n


def quantiles(x, digits: int) -> str:
    x = np.asarray(x, dtype=float)
    if not len(x):
        return "—"
    return " / ".join(f"{v:.{digits}f}" for v in np.quantile(x, [0, 0.1, 0.5, 0.9, 1]))


def sampling_peer(document: dict, samples: int, rng) -> tuple[float, float]:
    """Best Q of ``samples`` uniform random four-contact grasps (edge by length, t uniform),
    by grasp2d.check_polygon_batch; returns (Q, seconds)."""
    start = time.perf_counter()
    clean = grasp2d.load_polygon(document["polygon"])
    lengths = np.array([e.length for e in clean.edges])
    edge = rng.choice(len(lengths), size=(samples, 4), p=lengths / lengths.sum())
    t = rng.uniform(0, 1, (samples, 4))
    out = grasp2d.check_polygon_batch(document["polygon"], edge, t)
    return float(np.nanmax(out["quality"])), time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--chars", choices=("latin", "all"), default="latin")
    ap.add_argument("--time-limit", type=float, default=2.0)
    ap.add_argument("--simplify", type=float, default=1.0, help="units of an em of 100")
    ap.add_argument("--no-horse", action="store_true")
    ap.add_argument("--icons", type=Path, help="bootstrap-icons' icons/ folder")
    ap.add_argument("--icons-max", type=int, default=100)
    ap.add_argument("--sample", type=int, default=20, help="parts compared with sampling")
    ap.add_argument("--samples", type=int, default=5000, help="random grasps per part")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--report", help="write the HTML report of the 2-worker run here")
    ap.add_argument("--out", help="also write the table (markdown) here")
    ap.add_argument(
        "--repeat", type=int, help="runs of each worker count (default 1; 2 with --scaling)"
    )
    ap.add_argument(
        "--scaling",
        action="store_true",
        help="only the wall times of 1 and 2 workers (--repeat 2), the load before and after",
    )
    args = ap.parse_args()
    repeat = args.repeat or (2 if args.scaling else 1)
    lines = [f"machine: {describe()}", f"load average before (1, 5, 15 min): {load()}"]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "corpus"
        folder.mkdir()
        n = corpus(folder, args.chars, not args.no_horse)
        n_icons = icons(folder, args.icons, args.icons_max) if args.icons else 0
        lines.append(
            f"corpus: {n + n_icons} parts (DejaVu Sans {args.chars} glyphs as SVG"
            + (", the scikit-image horse as PNG" if not args.no_horse else "")
            + (f", {n_icons} bootstrap-icons filled icons" if n_icons else "")
            + f"); synthesize defaults, time_limit {args.time_limit:g} s, simplify "
            f"{args.simplify:g} (em = {EM:g})"
        )
        walls: dict[int, list[float]] = {1: [], 2: []}
        tables = {}
        for k in range(repeat):
            for workers in (1, 2):  # alternating, so that a change of load hits both
                out = Path(tmp) / f"R{workers}-{k}.parquet"
                start = time.perf_counter()
                tables[workers] = grasp2d.catalog(
                    str(folder),
                    out=out,
                    workers=workers,
                    time_limit=args.time_limit,
                    simplify=args.simplify,
                )
                walls[workers].append(time.perf_counter() - start)
        if args.scaling:
            scaling(lines, walls, tables, args.time_limit)
            return
        start = time.perf_counter()
        grasp2d.catalog(
            str(folder),
            out=Path(tmp) / f"R2-{repeat - 1}.parquet",
            workers=2,
            time_limit=args.time_limit,
            simplify=args.simplify,
        )
        rerun = time.perf_counter() - start
        size = sum(
            p.stat().st_size for p in (Path(tmp) / f"R2-{repeat - 1}.parquet").glob("part-*")
        )
        t = tables[2]
        # What batching saves: the cheap polygon question (milliseconds a part), one part a
        # task against the default batches, on 2 workers.
        cheap = {}
        for batch in (1, None):
            start = time.perf_counter()
            grasp2d.catalog(str(folder), command="polygon", workers=2, batch=batch)
            cheap[batch] = time.perf_counter() - start
        if args.report:
            from grasp2d._catalog.report import write_report

            write_report(t, args.report)
    ok = t[t.status == 0]
    certified = ok.certified.fillna(False).astype(bool)
    timed_out = int(ok.timed_out.fillna(False).astype(bool).sum())
    refused = t[t.status == 2]
    too_many = int(refused.error.str.contains("at most 100").sum())
    lines += [
        "",
        "| quantity | value |",
        "|---|---|",
        f"| parts | {len(t)} |",
        f"| status 0 (answered) | {len(ok)} |",
        f"| status 2 (bad input) | {len(refused)} ({too_many} over synthesize's 100 edges) |",
        f"| status 1 (grasp2d failure) | {int((t.status == 1).sum())} |",
        f"| certified (gap ≤ 1e-3) | {int(certified.sum())} = "
        f"{100 * certified.mean() if len(ok) else 0:.1f} % of answered ({timed_out} stopped by "
        f"the time limit) |",
        f"| Q, min / 10 % / median / 90 % / max | {quantiles(ok.quality, 4)} |",
        f"| seconds a part (worker), same quantiles | {quantiles(t.seconds.dropna(), 3)} |",
        f"| worker seconds, total | {t.seconds.sum():.1f} |",
        *wall_rows(walls, len(t)),
        f"| re-run of the finished catalog (2 workers) | {rerun:.2f} s, nothing computed |",
        f"| `polygon` on the same parts, 2 workers: one part a task / default batches | "
        f"{cheap[1]:.1f} s / {cheap[None]:.1f} s ({cheap[1] / cheap[None]:.2f}x) |",
        f"| result size | {size / 1e3:.0f} kB ({size / len(t):.0f} B a row, zstd Parquet) |",
    ]
    for prefix, name in (("glyph-", "glyphs"), ("icon-", "icons"), ("horse", "horse")):
        g = t[t.id.str.startswith(prefix)]
        if len(g):
            a = g[g.status == 0]
            lines.append(
                f"| {name}: parts, answered, certified, median Q | {len(g)}, {len(a)}, "
                f"{int(a.certified.fillna(False).astype(bool).sum())}, "
                f"{a.quality.median() if len(a) else float('nan'):.4f} |"
            )
    # Equal rows where the search ran to its end in both runs; a part stopped by the time
    # limit has the answer it reached, which depends on the machine's speed at that moment.
    pairs = list(zip(tables[1].itertuples(), t.itertuples(), strict=True))

    def flag(v) -> bool:
        return bool(v) if v is not None and v is not pd.NA else False

    stopped = [a.id for a, b in pairs if flag(a.timed_out) or flag(b.timed_out)]
    differ = [
        a.id
        for a, b in pairs
        if a.id not in stopped
        and (a.status != b.status or (a.status == 0 and a.quality != b.quality))
    ]
    lines.append(
        f"| rows of 1 and 2 workers equal (status, Q), the {len(stopped)} parts stopped by the "
        f"time limit in either run apart | {not differ} {' '.join(differ)} |"
    )
    # The sampling peer on a sample of the answered parts.
    rng = np.random.default_rng(args.seed)
    import json

    pick = ok[ok.quality > 0].sample(
        min(args.sample, int((ok.quality > 0).sum())), random_state=args.seed
    )
    ratios, peer_s = [], []
    for row in pick.itertuples():
        q, s = sampling_peer(json.loads(row.document), args.samples, rng)
        ratios.append(q / row.quality)
        peer_s.append(s / row.seconds if row.seconds > 0 else np.nan)
    lines += [
        "",
        f"Sampling peer on {len(pick)} answered parts ({args.samples} uniform random "
        "four-contact grasps each, best Q kept; it certifies nothing):",
        "",
        f"- Q(sampling) / Q(certified), min / 10 % / median / 90 % / max: {quantiles(ratios, 3)}",
        f"- its seconds / synthesize's (the row's, file reading included): "
        f"median {np.nanmedian(peer_s):.2f}x",
    ]
    # The plan for 10^5 parts from the measured cost.
    per_part = float(t.seconds.sum()) / len(t)
    cores = [64, 256, 1024]
    plan = ", ".join(f"{c} worker cores ≈ {1e5 * per_part / c / 60:.1f} min" for c in cores)
    lines += [
        "",
        f"Plan for 10⁵ parts like these: {per_part:.3f} worker-seconds a part measured here "
        f"(mean, time limit {args.time_limit:g} s), {1e5 * per_part / 3600:.1f} core-hours in "
        f"all: {plan}. Dask's scheduler spends about 1 ms a task, serially: ≈ 100 s for 10⁵ "
        "tasks, but the parts go up to 16 a task (--batch), ≈ 6 s of scheduling for 10⁵ parts, "
        "so the parts, not the scheduler, set the wall time. Result ≈ "
        f"{1e5 * size / len(t) / 1e6:.0f} MB. The worst case is the time limit on every part: "
        f"{1e5 * args.time_limit / 3600:.0f} core-hours.",
    ]
    lines.append(f"\nload average after (1, 5, 15 min): {load()}")
    text = "\n".join(lines)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n", encoding="utf-8")


def load() -> str:
    return " / ".join(f"{v:.2f}" for v in os.getloadavg())


def wall_rows(walls: dict[int, list[float]], n: int) -> list[str]:
    """The table's rows of the wall times: every run, the best, the ratio of the best."""
    rows = []
    for w in (1, 2):
        runs = ", ".join(f"{x:.1f}" for x in walls[w])
        best = min(walls[w])
        rows.append(
            f"| wall, {w} worker{'s' if w > 1 else ''} (runs: {runs} s) | best {best:.1f} s "
            f"({n / best:.1f} parts/s) |"
        )
    rows.append(f"| speed-up 2 workers / 1 (best runs) | {min(walls[1]) / min(walls[2]):.2f}x |")
    return rows


def scaling(lines: list[str], walls: dict[int, list[float]], tables: dict, limit: float) -> None:
    """--scaling: the walls, whether the rows agree, the load after."""
    a, b = tables[1], tables[2]
    same = (a.status.tolist() == b.status.tolist()) and all(
        x == y or (pd.isna(x) and pd.isna(y)) or bool(s1) or bool(s2)
        for x, y, s1, s2 in zip(
            a.quality, b.quality, a.timed_out.fillna(False), b.timed_out.fillna(False), strict=True
        )
    )
    lines += [
        "",
        "| quantity | value |",
        "|---|---|",
        f"| parts | {len(a)} (time limit {limit:g} s) |",
        *wall_rows(walls, len(a)),
        f"| rows of 1 and 2 workers equal (status, Q; parts stopped by the time limit apart) | "
        f"{same} |",
        "",
        f"load average after (1, 5, 15 min): {load()}",
    ]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
