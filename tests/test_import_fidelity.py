"""Issue 21: the object read from a file is the one a renderer or CAD tool draws.

* SVG: a few hundred drawings made here (random rects, circles, ellipses, polygons and curved
  paths with transforms, fill rules, stacking, groups, ``<use>``, ``<symbol>`` with viewBox,
  clip paths, nested ``<svg>``, hidden and stroke-only shapes), each imported and rendered by
  an independent renderer, librsvg's ``rsvg-convert`` (Debian's librsvg2-bin; the Makefile's
  test dependencies install it): the imported polygon, mapped to pixels with the
  ``viewport_transform`` it reports, must cover the pixels the renderer fills (all but those
  its boundary crosses), and the area of all the filled parts must match the rendered
  coverage within the pixels along the boundary. Plus the issue's reproducers against their
  rendered areas (transform-origin, which librsvg 2.54 does not implement, against geometry).
* DXF: drawings made with ezdxf (circles, arcs chained, ellipses, closed splines, blocks
  inserted with transforms, polylines closed by coincidence, drilled holes) against areas
  computed here (closed forms, or ezdxf's own construction tools sampled densely).
* WKT: random polygons with holes against shapely's validity and area, and GEOS's refusals.
"""

from __future__ import annotations

import io
import itertools
import json
import math
import random
import shutil
import subprocess
import sys
from pathlib import Path

import ezdxf
import numpy as np
import pytest
import shapely
from PIL import Image

import grasp2d
from grasp2d import _core
from grasp2d.io import files as _polygon_io

RSVG = shutil.which("rsvg-convert")
needs_rsvg = pytest.mark.skipif(
    RSVG is None,
    reason="rsvg-convert (Debian librsvg2-bin) is not installed: make test installs it",
)

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'


def render(svg: str) -> np.ndarray:
    """The alpha coverage in [0, 1] of ``svg`` as librsvg draws it, at its own size."""
    assert RSVG is not None
    out = subprocess.run(
        [RSVG, "--format", "png"], input=svg.encode(), capture_output=True, check=True, timeout=30
    )
    return np.asarray(Image.open(io.BytesIO(out.stdout)).convert("RGBA"), dtype=float)[..., 3] / 255


def polygon_pixels(o: dict, shape: tuple[int, int]) -> tuple[np.ndarray, shapely.Geometry]:
    """The pixels whose centres the imported parts cover (the object and the other parts
    the answer lists), in the renderer's pixels."""
    a, b, c, d, e, f = o["viewport_transform"]

    def px(ring: list) -> list:
        return [(a * x + c * y + e, b * x + d * y + f) for x, y in ring]

    parts = [(o["exterior"], o["holes"]), *o.get("others", [])]
    geom = shapely.union_all(
        [shapely.Polygon(px(ext), [px(h) for h in holes]) for ext, holes in parts]
    )
    h, w = shape
    ys, xs = np.mgrid[0:h, 0:w]
    inside = shapely.contains_xy(geom, xs.ravel() + 0.5, ys.ravel() + 0.5).reshape(shape)
    return inside, geom


# --- generated drawings --------------------------------------------------------------------


class Scene:
    """A random drawing: ``svg`` (the file imported) and ``reference`` (the same drawing as
    the renderer should fill it: stroke-only shapes left out, as the importer leaves them)."""

    def __init__(self, rng: random.Random, k: int) -> None:
        self.rng = rng
        self.k = k
        self.defs: list[str] = []
        self.ids = 0
        body, ref = [], []
        for _ in range(rng.randint(1, 4)):
            s, r = self.item(depth=0)
            body.append(s)
            ref.append(r)
        root, size = self.root()
        defs = f"<defs>{''.join(self.defs)}</defs>" if self.defs else ""
        self.size = size
        self.svg = f"<svg {NS} {root}>{defs}{''.join(body)}</svg>"
        self.reference = f"<svg {NS} {root}>{defs}{''.join(ref)}</svg>"

    def num(self, lo: float, hi: float) -> str:
        return f"{self.rng.uniform(lo, hi):.3f}"

    def new_id(self) -> str:
        self.ids += 1
        return f"i{self.k}_{self.ids}"

    def root(self) -> tuple[str, tuple[int, int]]:
        r = self.rng.random()
        if r < 0.5:
            return 'width="200" height="200" viewBox="0 0 100 100"', (200, 200)
        if r < 0.7:
            return 'width="180" height="180" viewBox="-10 -10 120 120"', (180, 180)
        if r < 0.85:
            # A wide viewBox in a square viewport, centred ("meet").
            return 'width="200" height="200" viewBox="0 0 100 50"', (200, 200)
        return 'width="150" height="200" viewBox="0 0 100 100" preserveAspectRatio="none"', (
            200,
            150,
        )

    def transform(self) -> str:
        rng = self.rng
        kind = rng.choice(["", "", "translate", "rotate", "scale", "skew", "matrix"])
        if kind == "translate":
            return f' transform="translate({self.num(-15, 15)} {self.num(-15, 15)})"'
        if kind == "rotate":
            return f' transform="rotate({self.num(-180, 180)} 50 50)"'
        if kind == "scale":
            return (
                f' transform="translate(50 50) scale({self.num(0.5, 1.2)} {self.num(0.5, 1.2)})'
                ' translate(-50 -50)"'
            )
        if kind == "skew":
            return f' transform="translate(20 0) skewX({self.num(-20, 20)})"'
        if kind == "matrix":
            a, d = rng.uniform(0.6, 1.1), rng.uniform(0.6, 1.1)
            b, c = rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)
            e, f = self.num(0, 20), self.num(0, 20)
            return f' transform="matrix({a:.3f} {b:.3f} {c:.3f} {d:.3f} {e} {f})"'
        return ""

    def shape(self) -> str:
        rng = self.rng
        kind = rng.choice(["rect", "rect", "circle", "ellipse", "polygon", "path", "path"])
        if kind == "rect":
            rx = f' rx="{self.num(0, 8)}"' if rng.random() < 0.3 else ""
            return (
                f'<rect x="{self.num(5, 60)}" y="{self.num(5, 60)}" width="{self.num(5, 50)}"'
                f' height="{self.num(5, 50)}"{rx}'
            )
        if kind == "circle":
            return f'<circle cx="{self.num(20, 80)}" cy="{self.num(20, 80)}" r="{self.num(3, 30)}"'
        if kind == "ellipse":
            return (
                f'<ellipse cx="{self.num(20, 80)}" cy="{self.num(20, 80)}" rx="{self.num(3, 35)}"'
                f' ry="{self.num(3, 25)}"'
            )
        rule = f' fill-rule="{rng.choice(["evenodd", "nonzero"])}"'
        if kind == "polygon":
            n = rng.randint(3, 9)
            pts = " ".join(f"{self.num(5, 95)},{self.num(5, 95)}" for _ in range(n))
            return f'<polygon points="{pts}"{rule}'
        parts = []
        for _ in range(rng.randint(1, 3)):
            cx, cy, s = rng.uniform(25, 75), rng.uniform(25, 75), rng.uniform(5, 25)
            if rng.random() < 0.5:  # a square, either winding
                sq = [(cx - s, cy - s), (cx + s, cy - s), (cx + s, cy + s), (cx - s, cy + s)]
                if rng.random() < 0.5:
                    sq.reverse()
                parts.append("M" + " L".join(f"{x:.3f} {y:.3f}" for x, y in sq) + " Z")
            else:  # curves and an arc
                seg = [f"M{cx - s:.3f} {cy:.3f}"]
                seg.append(
                    f"C{cx - s:.3f} {cy - s * 1.3:.3f} {cx + s:.3f} {cy - s * 1.3:.3f}"
                    f" {cx + s:.3f} {cy:.3f}"
                )
                seg.append(f"Q{cx + s * 0.5:.3f} {cy + s:.3f} {cx:.3f} {cy + s * 0.6:.3f}")
                seg.append(f"A{s * 0.5:.3f} {s * 0.4:.3f} 20 0 1 {cx - s:.3f} {cy:.3f} Z")
                parts.append(" ".join(seg))
        return f'<path d="{" ".join(parts)}"{rule}'

    def item(self, depth: int) -> tuple[str, str]:
        """An element of the drawing, as imported and as the reference draws it."""
        rng = self.rng
        r = rng.random()
        if depth < 2 and r < 0.15:  # a group
            kids = [self.item(depth + 1) for _ in range(rng.randint(1, 3))]
            t = self.transform()
            return (
                f"<g{t}>{''.join(k[0] for k in kids)}</g>",
                f"<g{t}>{''.join(k[1] for k in kids)}</g>",
            )
        if r < 0.25:  # a <use> of a shape in <defs>
            i = self.new_id()
            self.defs.append(f'{self.shape()} id="{i}"/>')
            x, y = self.num(-10, 10), self.num(-10, 10)
            s = f'<use xlink:href="#{i}" x="{x}" y="{y}"{self.transform()}/>'
            return s, s
        if r < 0.32:  # a symbol with its viewBox, placed by a <use>
            i = self.new_id()
            # Kept inside the symbol's viewBox: librsvg 2.54 does not clip a symbol's content
            # to its viewport (Chromium and resvg do, as SVG says; so does the importer).
            shrink = "translate(50 50) scale(0.4) translate(-50 -50)"
            inner = f'<g transform="{shrink}">{self.shape()}/></g>'
            self.defs.append(f'<symbol id="{i}" viewBox="0 0 100 100">{inner}</symbol>')
            size = self.num(30, 90)
            x, y = self.num(0, 30), self.num(0, 30)
            s = f'<use xlink:href="#{i}" x="{x}" y="{y}" width="{size}" height="{size}"/>'
            return s, s
        if r < 0.45:  # a clip path (user space or object bounding box)
            i = self.new_id()
            if rng.random() < 0.6 or depth > 0:
                clip = f'<clipPath id="{i}">{self.shape()}{self.transform()}/></clipPath>'
                self.defs.append(clip)
                s = f'{self.shape()}{self.transform()} clip-path="url(#{i})"/>'
                return s, s
            # An object-bounding-box clip on an element without a transform, outside any
            # transformed group: librsvg 2.54 takes the box after the transforms (Chromium
            # and resvg before them, as SVG says; the importer follows them).
            clip = (
                f'<clipPath id="{i}" clipPathUnits="objectBoundingBox">'
                f'<circle cx="0.5" cy="0.5" r="{self.num(0.3, 0.7)}"/></clipPath>'
            )
            self.defs.append(clip)
            s = f'{self.shape()} clip-path="url(#{i})"/>'
            return s, s
        if r < 0.5:  # a nested viewport (clips what falls outside it)
            inner = self.shape() + "/>"
            s = (
                f'<svg x="{self.num(0, 30)}" y="{self.num(0, 30)}" width="{self.num(40, 70)}"'
                f' height="{self.num(40, 70)}" viewBox="0 0 100 100">{inner}</svg>'
            )
            return s, s
        if r < 0.56:  # not drawn
            hide = rng.choice(['display="none"', 'visibility="hidden"', 'fill="none"'])
            s = f"{self.shape()} {hide}/>"
            return s, s
        if r < 0.62:  # stroke only: not the object (left out of the reference)
            return f'{self.shape()} fill="none" stroke="black" stroke-width="3"/>', ""
        s = f"{self.shape()}{self.transform()}/>"
        return s, s


def _scenes(n: int, seed: int) -> list[Scene]:
    rng = random.Random(seed)
    return [Scene(rng, k) for k in range(n)]


def _check_scene(scene: Scene) -> str | None:
    """None when the import matches the rendering, else what differs."""
    alpha = render(scene.reference)
    drawn = alpha.sum()
    try:
        o = _core.svg_outline(scene.svg)
    except grasp2d.Grasp2dError as e:
        # Nothing filled (every shape hidden, clipped away or stroked): the renderer agrees.
        if "no filled area" in str(e) and drawn < 1.0:
            return None
        return f"refused ({e}) but the renderer fills {drawn:.1f} px"
    inside, geom = polygon_pixels(o, alpha.shape)
    scale = abs(np.linalg.det(np.array(o["viewport_transform"][:4]).reshape(2, 2)))
    # The area of all the parts against the rendered coverage, within the boundary's pixels.
    perimeter = geom.length
    total_px = o["total_area"] * scale
    if abs(total_px - drawn) > 0.1 * perimeter + 2:
        return f"area {total_px:.1f} px, rendered {drawn:.1f} px (perimeter {perimeter:.0f})"
    # Pixel by pixel: only pixels along the boundary may differ.
    wrong = int(np.count_nonzero(inside != (alpha > 0.5)))
    if wrong > 0.75 * perimeter + 2:
        return f"{wrong} pixels differ (perimeter {perimeter:.0f} px)"
    # Bounding boxes: the rendered one (any coverage) inside the polygon's grown by a pixel,
    # and the polygon's shrunk by a pixel (slivers the renderer barely covers vanish) inside
    # the rendered one.
    ys, xs = np.nonzero(alpha > 0.02)
    drawn_box = (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1)
    x0, y0, x1, y1 = geom.bounds
    if not (
        x0 - 1 <= drawn_box[0]
        and y0 - 1 <= drawn_box[1]
        and drawn_box[2] <= x1 + 1
        and drawn_box[3] <= y1 + 1
    ):
        return f"rendered bounds {drawn_box} outside the polygon's {geom.bounds}"
    core = geom.buffer(-1.0)
    if not core.is_empty:
        u0, v0, u1, v1 = core.bounds
        if not (
            drawn_box[0] <= u0 and drawn_box[1] <= v0 and u1 <= drawn_box[2] and v1 <= drawn_box[3]
        ):
            return f"polygon bounds {geom.bounds} beyond the rendered {drawn_box}"
    return None


@needs_rsvg
@pytest.mark.parametrize("batch", range(6))
def test_generated_drawings_match_the_renderer(batch: int) -> None:
    failures = []
    for scene in _scenes(50, 2100 + batch):
        why = _check_scene(scene)
        if why:
            failures.append(f"{why}\n{scene.svg}")
    assert not failures, f"{len(failures)} of 50 differ; first:\n" + "\n".join(failures[:3])


@needs_rsvg
def test_strokes_when_asked_match_the_renderer() -> None:
    rng = random.Random(77)
    for k in range(20):
        scene = Scene(rng, k)
        body = (
            f'<rect x="{20 + k}" y="20" width="40" height="{30 + k}" fill="none" stroke="black"'
            f' stroke-width="{2 + k % 5}" stroke-linejoin="{["miter", "round", "bevel"][k % 3]}"/>'
            f'<path d="M 10 80 Q 50 {40 + k} 90 80" fill="none" stroke="black" stroke-width="4"'
            f' stroke-linecap="{["butt", "round", "square"][k % 3]}"/>'
        )
        svg = f'<svg {NS} width="200" height="200" viewBox="0 0 100 100">{body}</svg>'
        alpha = render(svg)
        o = _core.svg_outline(svg, None, True)
        scale = 4.0
        perimeter = shapely.Polygon(o["exterior"]).length * 2
        assert abs(o["total_area"] * scale - alpha.sum()) < 0.25 * perimeter * o["parts"] + 4, k
        del scene


def _area_of(o: dict) -> float:
    return float(
        shapely.Polygon(o["exterior"], o["holes"]).area
        if o["holes"]
        else shapely.Polygon(o["exterior"]).area
    )


# --- the issue's reproducers ---------------------------------------------------------------

REPRODUCERS = {
    "stacked": (
        'width="100" height="100"',
        '<rect width="100" height="100"/><circle cx="50" cy="50" r="20"/>',
        10000,
    ),
    "nonzero": (
        'width="100" height="100"',
        '<path fill-rule="nonzero" d="M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z"/>',
        10000,
    ),
    "evenodd": (
        'width="100" height="100"',
        '<path fill-rule="evenodd" d="M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z"/>',
        8400,
    ),
    "clip": (
        'width="200" height="200"',
        '<clipPath id="c"><circle cx="100" cy="100" r="50"/></clipPath>'
        '<rect width="200" height="200" clip-path="url(#c)"/>',
        7854,
    ),
    "unused symbol": (
        'width="200" height="200"',
        '<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol>'
        '<circle cx="100" cy="100" r="40"/>',
        math.pi * 1600,
    ),
    "symbol viewBox": (
        'width="200" height="200"',
        '<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol>'
        '<use xlink:href="#s" width="80" height="80"/>',
        6400,
    ),
    "stroke-only frame": (
        'width="200" height="200"',
        '<rect x="1" y="1" width="198" height="198" fill="none" stroke="black"/>'
        '<path d="M50 50 L150 50 L100 150 Z"/>',
        5000,
    ),
    "em units": (
        'width="200" height="200" font-size="20"',
        '<rect width="8em" height="2em"/>',
        160 * 40,
    ),
    "missing height": (
        'width="100" height="100"',
        '<rect width="50"/><rect x="60" width="10" height="10"/>',
        100,
    ),
    "negative height": (
        'width="100" height="100"',
        '<rect width="50" height="-4"/><rect x="60" width="10" height="10"/>',
        100,
    ),
}


@pytest.mark.parametrize("name", sorted(REPRODUCERS))
def test_issue_reproducers(name: str, tmp_path: Path) -> None:
    attrs, body, want = REPRODUCERS[name]
    svg = f"<svg {NS} {attrs}>{body}</svg>"
    path = tmp_path / "r.svg"
    path.write_text(svg)
    p = grasp2d.load_polygon(path)
    assert p.area == pytest.approx(want, rel=5e-3)
    if RSVG is not None and name != "stroke-only frame":  # the renderer draws the stroke too
        assert render(svg).sum() == pytest.approx(want, rel=5e-3)


def test_transform_origin_and_hidden_root() -> None:
    o = _core.svg_outline(
        f'<svg {NS} width="100" height="100"><rect x="10" width="20" height="10" '
        'transform="rotate(90)" transform-origin="10 0"/></svg>'
    )
    x0, y0, x1, y1 = shapely.Polygon(o["exterior"]).bounds
    # rotate(90) about (10, 0): (x, y) -> (10 - y, x - 10).
    assert (x0, y0, x1, y1) == pytest.approx((0, 0, 10, 20), abs=1e-4)
    with pytest.raises(grasp2d.Grasp2dError, match="no filled area"):
        _core.svg_outline(
            f'<svg {NS} width="10" height="10" display="none"><rect width="5" height="5"/></svg>'
        )


def test_coordinates_are_user_units_with_the_viewport_transform(tmp_path: Path) -> None:
    path = tmp_path / "vb.svg"
    path.write_text(f'<svg {NS} viewBox="-1 -1 3 3"><path d="M 0,0 L 1,0 L 1,1 L 0,1 Z"/></svg>')
    a = grasp2d.polygon({"file": str(path)})
    assert sorted(map(tuple, a.polygon)) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert a.source["viewport_transform"] == [1, 0, 0, 1, 1, 1]
    assert a.source["units"].startswith("the root's user units")


# --- DXF -----------------------------------------------------------------------------------


def _dxf(tmp_path: Path, build, name: str = "d.dxf") -> Path:
    doc = ezdxf.new()
    build(doc, doc.modelspace())
    path = tmp_path / name
    doc.saveas(path)
    return path


def _load(path: Path, **spec):
    return grasp2d.load_polygon({"file": str(path), **spec})


def test_dxf_drilled_plate_circle_ellipse_spline(tmp_path: Path) -> None:
    def plate(doc, msp):
        msp.add_lwpolyline([(0, 0), (100, 0), (100, 50), (0, 50)], close=True)
        msp.add_circle((30, 25), 10)

    p = _load(_dxf(tmp_path, plate))
    assert p.area == pytest.approx(5000 - math.pi * 100, rel=1e-3)  # 4686, not 5000
    assert len(p.holes) == 1
    p = _load(_dxf(tmp_path, lambda d, m: m.add_circle((5, 5), 7)))
    assert p.area == pytest.approx(math.pi * 49, rel=1e-3)
    p = _load(_dxf(tmp_path, lambda d, m: m.add_ellipse((0, 0), major_axis=(10, 0), ratio=0.4)))
    assert p.area == pytest.approx(math.pi * 10 * 4, rel=1e-3)

    fit = [(0, 0, 0), (10, -3, 0), (20, 0, 0), (22, 10, 0), (10, 15, 0), (-2, 10, 0)]

    def spline(doc, msp):
        msp.add_spline().set_closed(fit)

    p = _load(_dxf(tmp_path, spline))
    # ezdxf's own construction tool sampled densely: the reference area.
    doc = ezdxf.readfile(tmp_path / "d.dxf")
    (s,) = doc.modelspace().query("SPLINE")
    dense = np.array([(v.x, v.y) for v in s.construction_tool().approximate(20000)])  # type: ignore[attr-defined]
    assert p.area == pytest.approx(shapely.Polygon(dense).area, rel=1e-3)


def test_dxf_arc_chains_coincident_closing_and_blocks(tmp_path: Path) -> None:
    def slot(doc, msp):
        # A slot: two lines and two half-circle arcs chained end to end (lines reversed).
        msp.add_line((0, 0), (40, 0))
        msp.add_arc((40, 5), 5, -90, 90)
        msp.add_line((0, 10), (40, 10))
        msp.add_arc((0, 5), 5, 90, 270)

    p = _load(_dxf(tmp_path, slot))
    assert p.area == pytest.approx(400 + math.pi * 25, rel=1e-3)

    def coincident(doc, msp):
        msp.add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10), (0, 0)])  # not flagged closed

    assert _load(_dxf(tmp_path, coincident)).area == pytest.approx(100)

    def blocks(doc, msp):
        blk = doc.blocks.new("PART")
        blk.add_lwpolyline([(0, 0), (2, 0), (2, 1), (0, 1)], close=True)
        msp.add_blockref("PART", (10, 10), dxfattribs={"xscale": 3, "yscale": 2, "rotation": 30})

    p = _load(_dxf(tmp_path, blocks))
    assert p.area == pytest.approx(2 * 3 * 2, rel=1e-9)
    assert np.mean(p.vertices, axis=0) == pytest.approx(
        [
            10 + (3 * math.cos(math.pi / 6) - 1 * math.sin(math.pi / 6)),
            10 + (3 * math.sin(math.pi / 6) + 1 * math.cos(math.pi / 6)),
        ]
    )


def test_dxf_bad_inputs_are_one_line_refusals(tmp_path: Path) -> None:
    def nan_bulge(doc, msp):
        msp.add_lwpolyline([(0, 0, 0, 0, float("nan")), (10, 0), (10, 10)], close=True)

    path = _dxf(tmp_path, nan_bulge)
    with pytest.raises(grasp2d.Grasp2dError, match=r"d\.dxf: .* bulge that is not a finite"):
        _load(path)
    tiny = _dxf(tmp_path, lambda d, m: m.add_arc((0, 0), 1, 0, 180), "arc.dxf")
    with pytest.raises(grasp2d.Grasp2dError, match=r"close no loop|enclose no area|no outline"):
        _load(tiny)
    circ = _dxf(tmp_path, lambda d, m: m.add_circle((0, 0), 1), "c.dxf")
    with pytest.raises(grasp2d.Grasp2dError, match=r"polygon\.tolerance: .* below the floor"):
        _load(circ, tolerance=1e-14)
    # Coordinates past grasp2d's limit on numbers: refused by name, not an infinite area
    # (which the command line could not write: exit 1 before).
    for big in (1e13, 1e300):
        huge = _dxf(
            tmp_path,
            lambda d, m, v=big: m.add_lwpolyline([(0, 0), (v, 0), (v, v), (0, v)], close=True),
            "huge.dxf",
        )
        with pytest.raises(grasp2d.Grasp2dError, match=r"huge\.dxf: LWPOLYLINE .*\(MAX_NUMBER\)"):
            _load(huge)


def test_dxf_warnings_are_captured_not_printed(tmp_path: Path) -> None:
    def drawing(doc, msp):
        msp.add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10)], close=True)
        msp.add_text("label")
        msp.add_line((20, 0), (30, 0))

    path = _dxf(tmp_path, drawing)
    r = subprocess.run(
        [sys.executable, "-m", "grasp2d", "polygon", str(path)], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    lines = r.stderr.strip().splitlines()
    assert all(line.startswith("grasp2d: warning: polygon.file: ") for line in lines), lines
    assert any("TEXT" in line for line in lines) and any("open piece" in line for line in lines)
    assert json.loads(r.stdout)["source"]["format"] == "dxf"


def _ezdxf_hatch_areas(path: Path) -> list[float]:
    """The areas of the boundary paths the file's one HATCH renders (its hatch style's
    ``rendering_paths``), by ezdxf alone: flattened by ezdxf at 1e-6, measured by
    ``ezdxf.math.area``."""
    import ezdxf.path as ezpath
    from ezdxf.math import area

    (h,) = ezdxf.readfile(path).modelspace().query("HATCH")
    out = []
    for boundary in h.paths.rendering_paths(h.dxf.hatch_style):  # type: ignore[attr-defined]
        p = ezpath.from_hatch_boundary_path(boundary, h.ocs(), h.dxf.elevation.z)  # type: ignore[attr-defined]
        out.append(area(list(p.flattening(1e-6, segments=64))))
    return out


def test_dxf_hatch_is_the_region_it_fills(tmp_path: Path) -> None:
    from ezdxf import const

    external, outermost = const.BOUNDARY_PATH_EXTERNAL, const.BOUNDARY_PATH_OUTERMOST

    def plate(style: int):
        def build(doc, msp):
            h = msp.add_hatch(color=1, dxfattribs={"hatch_style": style})
            h.paths.add_polyline_path([(0, 0), (100, 0), (100, 50), (0, 50)], flags=external)
            # A drilled hole (an edge path: one full circle arc), and an island in it.
            hole = h.paths.add_edge_path(flags=outermost)
            hole.add_arc((30, 25), 15, 0, 360)
            h.paths.add_polyline_path(
                [(25, 20), (35, 20, 0.5), (35, 30), (25, 30)], flags=const.BOUNDARY_PATH_DEFAULT
            )

        return build

    # Nested (odd parity): the island is material (a second part: the object is the plate
    # with its hole, and source.total_area counts both); outermost: the island is not drawn;
    # ignore: only the external boundary is filled.
    from grasp2d.io.files import read_file

    for style, rendered in ((0, 3), (1, 2), (2, 1)):
        path = _dxf(tmp_path, plate(style), f"hatch{style}.dxf")
        areas = _ezdxf_hatch_areas(path)
        assert len(areas) == rendered, style
        source = read_file({"file": str(path)}, "polygon")["source"]
        # outer − hole + island, as many as the style renders.
        assert source["total_area"] == pytest.approx(np.dot(areas, [1, -1, 1][:rendered]), rel=1e-4)
        assert source["parts"] == (2 if style == 0 else 1), style
        p = _load(path)
        assert p.area == pytest.approx(np.dot(areas[:2], [1, -1][:rendered]), rel=1e-4), style
        assert len(p.holes) == (1 if style < 2 else 0)

    # A slot of edges (lines and half-circle arcs), and the same hatch inside a block
    # reference scaled by 2 × 3 (its area by 6).
    def slot(doc, msp):
        block = doc.blocks.new("SLOT")
        edges = block.add_hatch(color=1).paths.add_edge_path(flags=external)
        edges.add_line((0, 0), (40, 0))
        edges.add_arc((40, 5), 5, -90, 90)
        edges.add_line((40, 10), (0, 10))
        edges.add_arc((0, 5), 5, 90, 270)
        msp.add_blockref("SLOT", (10, 10), dxfattribs={"xscale": 2, "yscale": 3})

    path = _dxf(tmp_path, slot, "slot.dxf")
    assert _load(path).area == pytest.approx(6 * (400 + math.pi * 25), rel=1e-4)

    # An outline drawn round its own hatch (the usual CAD drawing) is one object, not a hole;
    # lines inside a solid hatch do not cut it.
    def outlined(doc, msp):
        msp.add_lwpolyline([(0, 0), (10, 0), (10, 10), (0, 10)], close=True)
        msp.add_circle((5, 5), 2)
        msp.add_hatch(color=1).paths.add_polyline_path(
            [(0, 0), (10, 0), (10, 10), (0, 10)], flags=external
        )

    path = _dxf(tmp_path, outlined, "outlined.dxf")
    p = _load(path)
    assert p.area == pytest.approx(100, rel=1e-9) and not p.holes
    assert "HATCH" not in " ".join(read_file({"file": str(path)}, "polygon")["source"]["warnings"])


# --- WKT -----------------------------------------------------------------------------------


def test_wkt_against_shapely() -> None:
    rng = random.Random(5)
    accepted = 0
    for _ in range(150):
        n = rng.randint(3, 9)
        ang = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
        ext = [
            (10 * math.cos(a) * rng.uniform(0.5, 1), 10 * math.sin(a) * rng.uniform(0.5, 1))
            for a in ang
        ]
        holes = []
        if rng.random() < 0.5:
            cx, cy, r = rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.2, 4)
            holes.append([(cx - r, cy - r), (cx + r, cy - r), (cx + r, cy + r), (cx - r, cy + r)])
        if rng.random() < 0.2:  # a self-crossing exterior
            ext[0], ext[1] = ext[1], ext[0]
        geom = shapely.Polygon(ext, holes)
        wkt = shapely.to_wkt(geom, rounding_precision=-1)
        try:
            p = grasp2d.load_polygon(wkt)
        except grasp2d.Grasp2dError:
            # Refused: shapely must find it invalid, or its area degenerate.
            assert not geom.is_valid or geom.area < 1e-9, wkt
            continue
        accepted += 1
        assert geom.is_valid, wkt
        assert p.area == pytest.approx(geom.area, rel=1e-12)
    assert accepted > 60


@pytest.mark.parametrize(
    "wkt",
    [
        "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0)),(2 2, 3 2, 3 3, 2 2))",
        "POLYGON ((0 0, 1 0, 1 1, 0 0)) POLYGON ((0 0, 1 0, 1 1, 0 0))",
    ],
)
def test_wkt_trailing_text_refused_as_geos_does(wkt: str, tmp_path: Path) -> None:
    with pytest.raises(Exception, match="Unexpected text after end of geometry"):
        shapely.from_wkt(wkt)
    with pytest.raises(grasp2d.Grasp2dError, match="text after the end"):
        grasp2d.load_polygon(wkt)
    f = tmp_path / "p.wkt"
    f.write_text(wkt)
    with pytest.raises(grasp2d.Grasp2dError, match="text after the end"):
        grasp2d.load_polygon(f)
    assert _polygon_io  # the file path goes through the same parser


# --- docs/formats.md -----------------------------------------------------------------------

FORMATS = Path(__file__).resolve().parents[1] / "docs" / "formats.md"


def _formats_examples() -> list:
    from test_readme import FENCE

    found = [(m.group(1), m.group(2)) for m in FENCE.finditer(FORMATS.read_text(encoding="utf-8"))]
    return [
        (body, expected)
        for (lang, body), (_, expected) in itertools.pairwise(found)
        if lang == "sh"
    ]


def test_formats_has_examples() -> None:
    assert len(_formats_examples()) == 4


@pytest.mark.parametrize(("script", "expected"), _formats_examples())
def test_formats_examples(tmp_path: Path, script: str, expected: str) -> None:
    import os

    from test_readme import same_text

    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    r = subprocess.run(
        ["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120
    )
    shown = r.stdout + r.stderr
    assert same_text(shown, expected), shown


# --- image masks -----------------------------------------------------------------------------


def test_mask_border_warning_and_boundary_limit(tmp_path: Path) -> None:
    m = np.full((40, 60), 255, np.uint8)
    m[10:30, 10:50] = 0  # a dark object on a light background, as it comes
    Image.fromarray(m).save(tmp_path / "dark.png")
    a = grasp2d.polygon({"file": str(tmp_path / "dark.png")})
    assert a.area == 40 * 60 - 20 * 40 and len(a.holes) == 1
    assert "touches the image border" in a.source["warnings"][0]
    a = grasp2d.polygon({"file": str(tmp_path / "dark.png"), "invert": True})
    assert a.area == 800 and a.source["warnings"] == []
    # A comb of one-pixel teeth: its boundary's pixel edges past the limit, refused early.
    comb = np.zeros((800, 1400), np.uint8)
    comb[:, ::2] = 255
    comb[0, :] = 255
    Image.fromarray(comb).save(tmp_path / "comb.png")
    with pytest.raises(grasp2d.Grasp2dError, match="MAX_BOUNDARY_EDGES"):
        grasp2d.polygon({"file": str(tmp_path / "comb.png")})
