"""Issue 21: the importers on mutated files never fail as a bug would (anything but
:class:`grasp2d.Grasp2dError` is the command line's exit 1). Valid SVG, DXF, GeoJSON and WKT
files are cut, spliced and sprinkled with bytes and special numbers (fixed seeds, from the
hypothesis profile of conftest.py); each read gives a polygon form or a refusal naming
``polygon.file`` / ``polygon.tolerance`` / ``polygon``."""

from __future__ import annotations

import io
import json
from pathlib import Path

import ezdxf
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import grasp2d
from grasp2d.io import files as _polygon_io

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'
SVG = (
    f'<svg {NS} width="200" height="200" viewBox="0 0 100 100"><defs><clipPath id="c">'
    '<circle cx="50" cy="50" r="40"/></clipPath><symbol id="s" viewBox="0 0 10 10">'
    '<rect width="10" height="10"/></symbol></defs><g transform="rotate(20 50 50)">'
    '<path fill-rule="evenodd" d="M10 10 H90 V90 H10 Z M30 30 C40 20 60 20 70 30 L70 70 Q50 80 '
    '30 70 Z"/><use xlink:href="#s" x="5" y="5" width="20" height="20"/></g>'
    '<rect width="100" height="30" clip-path="url(#c)" stroke="black" stroke-width="2"/>'
    '<ellipse cx="60" cy="60" rx="20" ry="8"/></svg>'
)
GEOJSON = json.dumps(
    {
        "type": "Feature",
        "properties": {},
        "geometry": {
            "type": "Polygon",
            "coordinates": [
                [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]],
                [[2, 2], [3, 2], [3, 3], [2, 2]],
            ],
        },
    }
)
WKT = "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 3 2, 3 3, 2 2))"
SPECIAL = [
    "NaN",
    "nan",
    "1e400",
    "-1e308",
    "1e-300",
    "0",
    "-0",
    "inf",
    "",
    "(",
    ")",
    "#",
    "&x;",
    "\x00",
]


def _dxf_text() -> str:
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0, 0, 0, 0.4), (10, 0), (10, 10), (0, 10)], format="xyb", close=True)
    msp.add_circle((5, 5), 2)
    msp.add_line((20, 0), (30, 0))
    msp.add_arc((25, 0), 5, 0, 180)
    blk = doc.blocks.new("B")
    blk.add_circle((0, 0), 1)
    msp.add_blockref("B", (40, 40), dxfattribs={"xscale": 2, "yscale": 1})
    s = io.StringIO()
    doc.write(s)
    return s.getvalue()


DXF = _dxf_text()


@st.composite
def mutated(draw: st.DrawFn, text: str) -> str:
    """``text`` with a few cuts, duplications and insertions of special tokens."""
    for _ in range(draw(st.integers(1, 4))):
        n = len(text)
        i = draw(st.integers(0, n))
        j = draw(st.integers(i, min(n, i + 40)))
        kind = draw(st.sampled_from(["cut", "dup", "insert", "number"]))
        if kind == "cut":
            text = text[:i] + text[j:]
        elif kind == "dup":
            text = text[:j] + text[i:j] * draw(st.integers(1, 3)) + text[j:]
        elif kind == "insert":
            text = text[:i] + draw(st.sampled_from(SPECIAL)) + text[i:]
        else:  # a number replaced by a special one
            text = text[:i] + draw(st.sampled_from(SPECIAL[:6])) + text[j:]
    return text


def _read(tmp_path: Path, name: str, text: str, **spec: object) -> None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        form = _polygon_io.read_file({"file": str(path), **spec}, "polygon")
        # What the file gave must be a document the JSON front end answers or refuses.
        grasp2d.run("polygon", json.dumps({"polygon": form}, allow_nan=False))
    except grasp2d.Grasp2dError as e:
        assert str(e).startswith("polygon"), str(e)
        assert "\n" not in str(e)


@settings(max_examples=80)
@given(mutated(SVG), st.sampled_from([None, 1e-3, 0.5]), st.booleans())
def test_svg(
    tmp_path_factory: pytest.TempPathFactory, text: str, tol: float | None, stroke: bool
) -> None:
    spec: dict = {"stroke": stroke} if tol is None else {"stroke": stroke, "tolerance": tol}
    _read(tmp_path_factory.mktemp("svg"), "m.svg", text, **spec)


@settings(max_examples=40)
@given(mutated(DXF))
def test_dxf(tmp_path_factory: pytest.TempPathFactory, text: str) -> None:
    _read(tmp_path_factory.mktemp("dxf"), "m.dxf", text)


@given(mutated(GEOJSON))
def test_geojson(tmp_path_factory: pytest.TempPathFactory, text: str) -> None:
    _read(tmp_path_factory.mktemp("geojson"), "m.geojson", text)


@given(mutated(WKT))
def test_wkt(tmp_path_factory: pytest.TempPathFactory, text: str) -> None:
    _read(tmp_path_factory.mktemp("wkt"), "m.wkt", text)
