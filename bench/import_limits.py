"""Issue 21's importer reproducers, run as a user would: every input of the issue (the renderer-
and CAD-fidelity cases and the whole "bad and huge files" list) through the command line
`grasp2d polygon FILE` (or the command named), each under `/usr/bin/time -v` in a fresh process:
exit status, the lines on standard error, wall time, peak RSS, and what was answered (the area)
or refused (the first error line).

The acceptance (issue 21): an answer (exit 0, with the rendered area where one is expected,
within 0.5 %) or a one-line refusal (exit 2, one `grasp2d: error: ` line), never exit 1, at most
30 s and 1.5 GB; Ctrl-C (SIGINT) while a large mask is traced: exit 130 with one line, promptly.
Each row says `ok` or why not; the exit status is 1 when a row fails.

    .venv/bin/python bench/import_limits.py [--quick] [--only NAME,…] [--markdown]

`--quick` leaves out the inputs above 1 Mpx or 1 s (the combs, the white image, Ctrl-C).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from machine import describe

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get("GRASP2D_CLI", os.path.join(HERE, "..", ".venv", "bin", "grasp2d"))
SVG = '<svg xmlns="http://www.w3.org/2000/svg"{attrs}>{body}</svg>'
MAX_SECONDS = 30.0
MAX_RSS_MB = 1536.0


def svg(body: str, attrs: str = ' width="100" height="100"') -> str:
    return SVG.format(attrs=attrs, body=body)


@dataclass
class Case:
    """One reproducer: the files it needs (name → text, bytes, or a function writing it),
    the command line after `grasp2d`, and what it must give."""

    name: str
    files: dict[str, Any]
    argv: list[str]
    #: The area of the answer (within 0.5 %), or None for a refusal (exit 2) or any answer.
    area: float | None = None
    #: "answer", "refuse", "either" (an answer or a refusal), or "interrupt" (SIGINT after
    #: `interrupt_after` seconds: exit 130).
    want: str = "answer"
    #: A regular expression the stderr line (refusal) or the answer text must match.
    match: str | None = None
    heavy: bool = False
    interrupt_after: float = 0.0
    stdin_closed_stderr: bool = False
    notes: list[str] = field(default_factory=list)


# --- inputs ------------------------------------------------------------------------------


def holes_svg(n: int) -> str:
    """A plate with n × n small square holes, one path, even-odd (1 600 holes: 41 kB)."""
    k = math.isqrt(n)
    d = [f"M0 0 H{4 * k + 2} V{4 * k + 2} H0 Z"]
    d += [f"M{4 * i + 2} {4 * j + 2} h2 v2 h-2 z" for i in range(k) for j in range(k)]
    return svg(f'<path fill-rule="evenodd" d="{" ".join(d)}"/>', "")


def use_bomb(depth: int = 9, width: int = 10) -> str:
    """Each level a group of `width` uses of the level below: width**depth elements."""
    defs = ['<rect id="l0" width="1" height="1"/>']
    for level in range(1, depth + 1):
        uses = "".join(f'<use href="#l{level - 1}" x="{i}"/>' for i in range(width))
        defs.append(f'<g id="l{level}">{uses}</g>')
    return svg(f'<defs>{"".join(defs)}</defs><use href="#l{depth}"/>', ' width="100" height="100"')


def dxf_file(build: Callable[[Any], None]) -> Callable[[str], None]:
    def write(path: str) -> None:
        import ezdxf

        doc = ezdxf.new()
        build(doc)
        doc.saveas(path)

    return write


def plate_with_circle(doc: Any) -> None:
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (100, 0), (100, 50), (0, 50)], close=True)
    msp.add_circle((50, 25), 10)


def circle_only(doc: Any) -> None:
    doc.modelspace().add_circle((0, 0), 10)


def ellipse_only(doc: Any) -> None:
    doc.modelspace().add_ellipse((0, 0), major_axis=(20, 0), ratio=0.5)


def closed_spline(doc: Any) -> None:
    doc.modelspace().add_spline(
        [(0, 0), (10, 0), (10, 10), (0, 10), (0, 0)], degree=3
    ).closed = True


def insert_block(doc: Any) -> None:
    blk = doc.blocks.new("SQ")
    blk.add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10)], close=True)
    doc.modelspace().add_blockref("SQ", (5, 5), dxfattribs={"xscale": 2, "yscale": 3})


def hatch_plate(doc: Any) -> None:
    from ezdxf import const

    h = doc.modelspace().add_hatch(color=1)
    h.paths.add_polyline_path(
        [(0, 0), (100, 0), (100, 50), (0, 50)], flags=const.BOUNDARY_PATH_EXTERNAL
    )
    h.paths.add_edge_path(flags=const.BOUNDARY_PATH_OUTERMOST).add_arc((50, 25), 10, 0, 360)


def coincident_close(doc: Any) -> None:
    doc.modelspace().add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10), (0, 0)])


def arc_chain(doc: Any) -> None:
    msp = doc.modelspace()
    msp.add_line((0, 0), (20, 0))
    msp.add_arc((20, 10), 10, -90, 90)
    msp.add_line((20, 20), (0, 20))
    msp.add_arc((0, 10), 10, 90, 270)


def nan_bulge(doc: Any) -> None:
    doc.modelspace().add_lwpolyline(
        [(0, 0, 0, 0, float("nan")), (10, 0), (10, 10), (0, 10)], format="xyseb", close=True
    )


def patch(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def nan_coordinates(path: str) -> None:
    """A closed polyline whose second vertex's x is NaN (written as text: ezdxf will not)."""
    dxf_file(lambda d: d.modelspace().add_lwpolyline([(0, 0), (12345.5, 0), (10, 10)], close=True))(
        path
    )
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(patch(text, "12345.5", "nan"))


def huge_coordinates(doc: Any) -> None:
    doc.modelspace().add_lwpolyline([(0, 0), (1e300, 0), (1e300, 1e300), (0, 1e300)], close=True)


def arc_fine(doc: Any) -> None:
    doc.modelspace().add_circle((0, 0), 10)


def image(kind: str, size: int) -> Callable[[str], None]:
    def write(path: str) -> None:
        import numpy as np
        from PIL import Image

        if kind == "comb":
            a = np.zeros((size, size), np.uint8)
            a[: size // 20, :] = 255
            a[:, ::2] = 255
            a[size - 1, :] = 0
        elif kind == "white":
            a = np.full((size, size), 255, np.uint8)
        elif kind == "disc":
            y, x = np.ogrid[:size, :size]
            c = (size - 1) / 2
            a = (((x - c) ** 2 + (y - c) ** 2) < (0.4 * size) ** 2).astype(np.uint8) * 255
        else:
            raise ValueError(kind)
        Image.fromarray(a).save(path)

    return write


def float_tiff_nan(path: str) -> None:
    import numpy as np
    from PIL import Image

    a = np.zeros((64, 64), np.float32)
    a[16:48, 16:48] = 1.0
    a[0, 0] = np.nan
    Image.fromarray(a, mode="F").save(path)


def horse(path: str) -> None:
    from PIL import Image
    from skimage import data

    Image.fromarray(data.horse()).save(path)


def nested_geojson(depth: int) -> str:
    return "[" * depth + "]" * depth


SQUARE = {"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}
NO_GRASP = {"polygon": [[0, 0], [4, 0], [4, 1], [0, 1]], "fingers": 3, "mu": 0.0}
CIRCLE = svg('<circle cx="50" cy="50" r="40"/>')


def cases() -> list[Case]:
    c: list[Case] = []
    add = c.append
    # SVG drawn as resvg draws it.
    add(
        Case(
            "svg stacked shapes",
            {"in.svg": svg('<rect width="100" height="100"/><circle cx="50" cy="50" r="20"/>')},
            ["polygon", "in.svg"],
            10000,
        )
    )
    add(
        Case(
            "svg nonzero",
            {
                "in.svg": svg(
                    '<path fill-rule="nonzero" d="M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z"/>'
                )
            },
            ["polygon", "in.svg"],
            10000,
        )
    )
    add(
        Case(
            "svg clip-path",
            {
                "in.svg": svg(
                    '<clipPath id="c"><circle cx="100" cy="100" r="50"/></clipPath>'
                    '<rect width="200" height="200" clip-path="url(#c)"/>',
                    ' width="200" height="200"',
                )
            },
            ["polygon", "in.svg"],
            math.pi * 2500,
        )
    )
    add(
        Case(
            "svg unused symbol",
            {
                "in.svg": svg(
                    '<symbol id="s"><rect width="100" height="100"/></symbol>'
                    '<circle cx="50" cy="50" r="20"/>'
                )
            },
            ["polygon", "in.svg"],
            math.pi * 400,
        )
    )
    add(
        Case(
            "svg symbol viewBox under use",
            {
                "in.svg": svg(
                    '<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol>'
                    '<use href="#s" width="80" height="80"/>',
                    ' width="160" height="160"',
                )
            },
            ["polygon", "in.svg"],
            6400,
        )
    )
    add(
        Case(
            "svg transform-origin",
            {
                "in.svg": svg(
                    '<rect x="40" y="40" width="20" height="20" transform="scale(2)" '
                    'transform-origin="50 50"/>'
                )
            },
            ["polygon", "in.svg"],
            1600,
            match=r'"center_of_mass": \[\s*50\.0,\s*50\.0',
        )
    )
    add(
        Case(
            "svg stroke-only frame",
            {
                "in.svg": svg(
                    '<rect x="1" y="1" width="98" height="98" fill="none" stroke="black"/>'
                    '<path d="M20 80 L80 80 L50 20 Z"/>'
                )
            },
            ["polygon", "in.svg"],
            1800,
        )
    )
    add(
        Case(
            "svg display=none root",
            {
                "in.svg": svg(
                    '<rect width="10" height="10"/>', ' width="100" height="100" display="none"'
                )
            },
            ["polygon", "in.svg"],
            want="either",
        )
    )
    add(
        Case(
            "svg em units",
            {
                "in.svg": svg(
                    '<rect width="8em" height="1em"/>', ' width="400" height="400" font-size="20"'
                )
            },
            ["polygon", "in.svg"],
            160 * 20,
        )
    )
    add(
        Case(
            "svg ex units",
            {
                "in.svg": svg(
                    '<rect width="8ex" height="4ex"/>', ' width="400" height="400" font-size="20"'
                )
            },
            ["polygon", "in.svg"],
            want="either",
        )
    )
    add(
        Case(
            "svg rect without height",
            {"in.svg": svg('<rect width="10"/><circle cx="50" cy="50" r="1"/>')},
            ["polygon", "in.svg"],
            math.pi,
        )
    )
    add(
        Case(
            "svg rect negative height",
            {"in.svg": svg('<rect width="10" height="-5"/><circle cx="50" cy="50" r="1"/>')},
            ["polygon", "in.svg"],
            math.pi,
        )
    )
    add(
        Case(
            "svg viewBox -1 -1 3 3, no size",
            {"in.svg": svg('<path d="M 0,0 L 1,0 L 1,1 L 0,1 Z"/>', ' viewBox="-1 -1 3 3"')},
            ["polygon", "in.svg"],
            1,
            match=r'"viewport_transform"',
        )
    )
    # DXF drawn as CAD draws it.
    add(
        Case(
            "dxf plate with CIRCLE hole",
            {"in.dxf": dxf_file(plate_with_circle)},
            ["polygon", "in.dxf"],
            5000 - math.pi * 100,
        )
    )
    add(Case("dxf CIRCLE", {"in.dxf": dxf_file(circle_only)}, ["polygon", "in.dxf"], math.pi * 100))
    add(
        Case(
            "dxf ELLIPSE", {"in.dxf": dxf_file(ellipse_only)}, ["polygon", "in.dxf"], math.pi * 200
        )
    )
    add(Case("dxf closed SPLINE", {"in.dxf": dxf_file(closed_spline)}, ["polygon", "in.dxf"]))
    add(Case("dxf INSERT", {"in.dxf": dxf_file(insert_block)}, ["polygon", "in.dxf"], 600))
    add(
        Case(
            "dxf closed by coincidence",
            {"in.dxf": dxf_file(coincident_close)},
            ["polygon", "in.dxf"],
            100,
        )
    )
    add(
        Case(
            "dxf ARC chain",
            {"in.dxf": dxf_file(arc_chain)},
            ["polygon", "in.dxf"],
            400 + math.pi * 100,
        )
    )
    add(
        Case(
            "dxf HATCH with a hole",
            {"in.dxf": dxf_file(hatch_plate)},
            ["polygon", "in.dxf"],
            5000 - math.pi * 100,
        )
    )
    # WKT as strict as GEOS.
    add(
        Case(
            "wkt trailing ring",
            {"in.wkt": "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0)),(2 2, 3 2, 3 3, 2 2))"},
            ["polygon", "in.wkt"],
            want="refuse",
        )
    )
    add(
        Case(
            "wkt two polygons",
            {"in.wkt": "POLYGON ((0 0, 1 0, 1 1, 0 0)) POLYGON ((0 0, 1 0, 1 1, 0 0))"},
            ["polygon", "in.wkt"],
            want="refuse",
        )
    )
    add(Case("wkt EMPTY", {"in.wkt": "POLYGON EMPTY"}, ["polygon", "in.wkt"], want="refuse"))
    add(
        Case(
            "wkt empty hole",
            {"in.wkt": "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), EMPTY)"},
            ["polygon", "in.wkt"],
            want="either",
        )
    )
    add(
        Case(
            "mask horse (dark on light)",
            {"in.png": horse},
            ["polygon", "in.png"],
            match=r"border|invert",
        )
    )
    # Bad and huge files.
    add(
        Case(
            "svg zero-size curve",
            {"in.svg": svg('<path d="M 0 0 C 0 0 0 0 0 0 Z"/>')},
            ["polygon", "in.svg"],
            want="refuse",
        )
    )
    add(
        Case(
            "svg circle r=1e-300",
            {"in.svg": svg('<circle r="1e-300"/>')},
            ["polygon", "in.svg"],
            want="refuse",
        )
    )
    add(
        Case(
            "svg circle r=1e400",
            {"in.svg": svg('<circle r="1e400"/>')},
            ["polygon", "in.svg"],
            want="refuse",
        )
    )
    add(
        Case(
            "svg C 1e308",
            {"in.svg": svg('<path d="M 0 0 C 1e308 0 -1e308 0 0 1 Z"/>')},
            ["polygon", "in.svg"],
            want="refuse",
        )
    )
    add(
        Case(
            "svg transform to infinity",
            {
                "in.svg": svg(
                    '<g transform="scale(1e30)"><g transform="scale(1e30)">'
                    '<rect width="1e10" height="1e10"/></g></g>'
                )
            },
            ["polygon", "in.svg"],
            want="either",
        )
    )
    nested = '<g transform="scale(1e11)">' * 3 + '<rect width="1e11" height="1e11"/>' + "</g>" * 3
    add(
        Case(
            "svg nested scales to 1e33",
            {"in.svg": svg(nested)},
            ["polygon", "in.svg"],
            want="refuse",
            match="MAX_NUMBER",
        )
    )
    add(
        Case(
            "svg scale(1e400)",
            {"in.svg": svg('<rect width="10" height="10" transform="scale(1e400)"/>')},
            ["polygon", "in.svg"],
            want="refuse",
            match="transform",
        )
    )
    add(
        Case(
            "svg tolerance 1e-300",
            {
                "in.svg": CIRCLE,
                "doc.json": json.dumps({"polygon": {"file": "in.svg", "tolerance": 1e-300}}),
            },
            ["polygon", "doc.json"],
            want="refuse",
        )
    )
    add(
        Case(
            "svg circle at tolerance 1e-12",
            {
                "in.svg": CIRCLE,
                "doc.json": json.dumps({"polygon": {"file": "in.svg", "tolerance": 1e-12}}),
            },
            ["polygon", "doc.json"],
            want="refuse",
        )
    )
    add(Case("svg nested <use> bomb", {"in.svg": use_bomb()}, ["polygon", "in.svg"], want="refuse"))
    add(
        Case(
            "svg 1 600 holes",
            {"in.svg": holes_svg(1600)},
            ["polygon", "in.svg"],
            (4 * 40 + 2) ** 2 - 1600 * 4,
        )
    )
    add(
        Case(
            "svg 6 400 holes",
            {"in.svg": holes_svg(6400)},
            ["polygon", "in.svg"],
            (4 * 80 + 2) ** 2 - 6400 * 4,
        )
    )
    add(
        Case("dxf bulge NaN", {"in.dxf": dxf_file(nan_bulge)}, ["polygon", "in.dxf"], want="refuse")
    )
    add(
        Case(
            "dxf NaN coordinates", {"in.dxf": nan_coordinates}, ["polygon", "in.dxf"], want="refuse"
        )
    )
    add(
        Case(
            "dxf coordinates 1e300",
            {"in.dxf": dxf_file(huge_coordinates)},
            ["polygon", "in.dxf"],
            want="refuse",
            match="MAX_NUMBER",
        )
    )
    add(
        Case(
            "dxf arc at tolerance 1e-14",
            {
                "in.dxf": dxf_file(arc_fine),
                "doc.json": json.dumps({"polygon": {"file": "in.dxf", "tolerance": 1e-14}}),
            },
            ["polygon", "doc.json"],
            want="refuse",
        )
    )
    add(
        Case(
            "geojson NaN",
            {
                "in.geojson": '{"type": "Polygon", '
                '"coordinates": [[[0, 0], [1, NaN], [1, 1], [0, 0]]]}'
            },
            ["polygon", "in.geojson"],
            want="refuse",
        )
    )
    add(
        Case(
            "geojson nested 1e5 deep",
            {"in.geojson": nested_geojson(100_000)},
            ["polygon", "in.geojson"],
            want="refuse",
        )
    )
    add(
        Case(
            "geojson duplicate keys",
            {
                "in.geojson": '{"type": "Polygon", "type": "Polygon", '
                '"coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}'
            },
            ["polygon", "in.geojson"],
            want="refuse",
        )
    )
    add(
        Case(
            "geojson 300-digit number",
            {
                "in.geojson": '{"type": "Polygon", "coordinates": '
                f"[[[0, 0], [1{'0' * 300}, 0], [1, 1], [0, 0]]]}}"
            },
            ["polygon", "in.geojson"],
            want="refuse",
            match=r"^.{0,400}$",
        )
    )
    add(
        Case(
            "json 300-digit number",
            {"doc.json": f'{{"polygon": [[0, 0], [1{"0" * 300}, 0], [1, 1]]}}'},
            ["polygon", "doc.json"],
            want="refuse",
            match=r"^.{0,400}$",
        )
    )
    add(
        Case(
            "tiff float with one NaN pixel",
            {"in.tif": float_tiff_nan},
            ["polygon", "in.tif"],
            want="either",
            match=r"NaN|nan|not a number|1024",
        )
    )
    add(
        Case(
            "synthesize, stderr closed",
            {"doc.json": json.dumps(SQUARE)},
            ["synthesize", "doc.json"],
            want="answer",
            stdin_closed_stderr=True,
        )
    )
    add(
        Case(
            "synthesize --plot, no grasp",
            {"doc.json": json.dumps(NO_GRASP)},
            ["synthesize", "doc.json", "--plot", "plot.png"],
            want="answer",
        )
    )
    add(
        Case(
            "png comb 4 Mpx",
            {"in.png": image("comb", 2000)},
            ["polygon", "in.png"],
            want="refuse",
            heavy=True,
        )
    )
    add(
        Case(
            "png comb 16 Mpx",
            {"in.png": image("comb", 4000)},
            ["polygon", "in.png"],
            want="refuse",
            heavy=True,
        )
    )
    add(
        Case(
            "png white 16 Mpx",
            {"in.png": image("white", 4000)},
            ["polygon", "in.png"],
            4000 * 4000,
            heavy=True,
        )
    )
    add(
        Case(
            "png disc 16 Mpx",
            {"in.png": image("disc", 4000)},
            ["polygon", "in.png"],
            math.pi * 1600**2,
            heavy=True,
        )
    )
    add(
        Case(
            "Ctrl-C while a 16 Mpx mask is traced",
            {"in.png": image("disc", 4000)},
            ["polygon", "in.png"],
            want="interrupt",
            heavy=True,
            interrupt_after=0.5,
        )
    )
    return c


# --- running -----------------------------------------------------------------------------


@dataclass
class Row:
    name: str
    status: int | None
    seconds: float
    rss_mb: float
    stderr: list[str]
    summary: str
    verdict: str


def write_inputs(case: Case, folder: str) -> None:
    for name, content in case.files.items():
        path = os.path.join(folder, name)
        if callable(content):
            content(path)
        elif isinstance(content, bytes):
            with open(path, "wb") as f:
                f.write(content)
        else:
            with open(path, "w") as f:
                f.write(content)


def run(case: Case, folder: str) -> Row:
    write_inputs(case, folder)
    if case.want == "interrupt":
        return interrupted(case, folder)
    timing = os.path.join(folder, "time.txt")
    cmd = ["/usr/bin/time", "-v", "-o", timing, CLI, *case.argv]
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        cmd,
        cwd=folder,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL if case.stdin_closed_stderr else subprocess.PIPE,
        start_new_session=True,
    )
    try:
        out, err = proc.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
    seconds = time.perf_counter() - t0
    with open(timing) as f:
        tv = f.read()
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv)
    status_m = re.search(r"Exit status: (\d+)", tv)
    signalled = re.search(r"Command terminated by signal (\d+)", tv)
    status = int(status_m.group(1)) if status_m else None
    if signalled:
        status = 128 + int(signalled.group(1))
    rss_mb = int(rss.group(1)) / 1024 if rss else float("nan")
    return judge(case, status, seconds, rss_mb, lines(err), out.decode(errors="replace"))


def lines(err: bytes | None) -> list[str]:
    return [ln for ln in (err or b"").decode(errors="replace").splitlines() if ln.strip()]


def interrupted(case: Case, folder: str) -> Row:
    """SIGINT after `interrupt_after` seconds, straight to grasp2d (GNU time would start it
    with SIGINT ignored): the time from the signal to the exit, the peak RSS by wait4. The
    output goes to files, so an answer being written cannot block on a pipe nobody reads."""
    out_path, err_path = os.path.join(folder, "out.txt"), os.path.join(folder, "err.txt")
    with open(out_path, "wb") as out_f, open(err_path, "wb") as err_f:
        proc = subprocess.Popen(
            [CLI, *case.argv], cwd=folder, stdin=subprocess.DEVNULL, stdout=out_f, stderr=err_f
        )
        time.sleep(case.interrupt_after)
        os.kill(proc.pid, signal.SIGINT)
        t0 = time.perf_counter()
        _, wstatus, usage = os.wait4(proc.pid, 0)
        seconds = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(wstatus)
    with open(out_path, "rb") as f:
        out = f.read()
    with open(err_path, "rb") as f:
        err = f.read()
    row = judge(
        case,
        proc.returncode,
        seconds,
        usage.ru_maxrss / 1024,
        lines(err),
        out.decode(errors="replace"),
    )
    if proc.returncode == 0:
        row.verdict = "finished before the signal: give it a larger input or an earlier signal"
    return row


def judge(
    case: Case, status: int | None, seconds: float, rss_mb: float, err: list[str], out: str
) -> Row:
    problems = []
    summary = ""
    if status == 0:
        try:
            answer = json.loads(out)
        except ValueError:
            answer = None
        if isinstance(answer, dict) and "area" in answer:
            summary = f"area {answer['area']:.6g}, {len(answer.get('edges', []))} edges"
            holes = answer.get("holes")
            if holes:
                summary += f", {len(holes)} holes"
            if case.area is not None and abs(answer["area"] - case.area) > 5e-3 * case.area:
                problems.append(f"area {answer['area']:.6g}, expected {case.area:.6g}")
        else:
            summary = "answered"
        warnings = [ln for ln in err if ln.startswith("grasp2d: warning: ")]
        if len(warnings) != len(err):
            problems.append(f"{len(err) - len(warnings)} stray stderr lines")
        if warnings:
            summary += "; " + warnings[0][:90]
        if case.want == "refuse":
            problems.append("answered, expected a refusal")
        if case.match and not re.search(case.match, out + "\n".join(err)):
            problems.append(f"no match for {case.match!r}")
    elif status == 2:
        summary = err[0][:110] if err else "(no stderr)"
        if len(err) != 1 or not err[0].startswith("grasp2d: error: "):
            problems.append(f"{len(err)} stderr lines")
        if case.want == "answer":
            problems.append("refused, expected an answer")
        if case.match and err and not re.search(case.match, err[0]):
            problems.append(f"no match for {case.match!r}")
    elif status == 130 and case.want == "interrupt":
        summary = err[0][:110] if err else "(no stderr)"
        # Nothing on stdout, or the whole answer (a Ctrl-C during the final write).
        whole = not out or json.loads(out).get("area") is not None
        if len(err) != 1 or not whole:
            problems.append(f"{len(err)} stderr lines, {len(out)} bytes on stdout")
    else:
        summary = " | ".join(err[-2:])[:110] if err else "(no stderr)"
        problems.append(f"exit {status}")
    if case.want == "interrupt" and status != 130:
        problems.append("not interrupted")
    if seconds > (2.0 if case.want == "interrupt" else MAX_SECONDS):
        problems.append(f"{seconds:.1f} s")
    if rss_mb > MAX_RSS_MB:
        problems.append(f"{rss_mb:.0f} MB")
    return Row(case.name, status, seconds, rss_mb, err, summary, "; ".join(problems) or "ok")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="leave out the heavy inputs")
    ap.add_argument("--only", help="comma-separated substrings of case names")
    ap.add_argument("--markdown", action="store_true", help="a markdown table")
    args = ap.parse_args()
    todo = [c for c in cases() if not (args.quick and c.heavy)]
    if args.only:
        keys = args.only.split(",")
        todo = [c for c in todo if any(k in c.name for k in keys)]
    print(f"# {describe()}", flush=True)
    print(f"# {CLI} (load average {os.getloadavg()[0]:.1f})", flush=True)
    if args.markdown:
        print("| input | exit | s | peak MB | answer or stderr | verdict |")
        print("| --- | --- | --- | --- | --- | --- |")
    failed = 0
    for case in todo:
        folder = tempfile.mkdtemp(prefix="grasp2d-limits-")
        try:
            row = run(case, folder)
        finally:
            shutil.rmtree(folder, ignore_errors=True)
        failed += row.verdict != "ok"
        summary = row.summary.replace("|", "\\|")
        if args.markdown:
            print(
                f"| {row.name} | {row.status} | {row.seconds:.2f} | {row.rss_mb:.0f} | "
                f"{summary} | {row.verdict} |",
                flush=True,
            )
        else:
            print(
                f"{row.name:40s} exit {row.status!s:4s} {row.seconds:6.2f} s {row.rss_mb:7.0f} MB "
                f"{row.verdict:8s} {summary}",
                flush=True,
            )
    print(f"# {len(todo) - failed} of {len(todo)} ok", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
