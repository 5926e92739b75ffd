"""Issue 10: holes in image masks. The largest foreground region comes with its holes (the
background it encloses, 8-connected); holes of fewer than ``min_hole`` pixels are filled.
Masks are drawn here with numpy; areas, centroids and hole counts are computed here from the
pixels (scipy's labelling, independent of the scikit-image path of the reader)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from scipy import ndimage
from shapely.geometry import Polygon as ShapelyPolygon

import grasp2d
from grasp2d.io import image as _image_io


def _save(mask: np.ndarray, path: Path) -> Path:
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8), mode="L").save(path)
    return path


def _disc(h: int, w: int, c: tuple[float, float], r: float) -> np.ndarray:
    rows, cols = np.mgrid[0:h, 0:w]
    return (cols - c[0]) ** 2 + (rows - c[1]) ** 2 <= r * r


def _region(p: grasp2d.CleanPolygon) -> ShapelyPolygon:
    return ShapelyPolygon(p.vertices, [np.asarray(h) for h in p.holes])


def _pixel_holes(mask: np.ndarray) -> list[int]:
    """The sizes of the background components (8-connected) that do not reach the border of
    the padded image: the holes, counted here by scipy."""
    labels, n = ndimage.label(~np.pad(mask, 1), structure=np.ones((3, 3)))
    outside = labels[0, 0]
    return sorted(int((labels == k).sum()) for k in range(1, n + 1) if k != outside)


def test_a_disc_with_a_disc_hole_imports_to_its_pixel_area(tmp_path: Path):
    mask = _disc(120, 160, (70.3, 55.8), 40.0) & ~_disc(120, 160, (78.1, 50.2), 15.5)
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "d.png")))
    assert len(p.holes) == 1
    pixels = int(mask.sum())
    assert abs(p.area - pixels) <= 0.03 * pixels
    region = _region(p)
    assert region.is_valid and region.area == pytest.approx(p.area, rel=1e-12)
    rows, cols = np.nonzero(mask)
    assert np.hypot(*(np.asarray(p.center_of_mass) - [cols.mean(), rows.mean()])) < 0.5
    # The hole: within a pixel and a half of the circle drawn (x = column, y = row).
    r = np.hypot(*(np.asarray(p.holes[0]) - [78.1, 50.2]).T)
    assert np.all(np.abs(r - 15.5) < 1.5), (r.min(), r.max())
    hole = ShapelyPolygon(p.holes[0]).area
    assert abs(hole - (~mask[30:72, 60:96]).sum()) <= 0.05 * hole


def test_an_annulus_has_one_hole_and_its_answers_have_the_hole_edges(tmp_path: Path):
    mask = _disc(90, 90, (45, 45), 40) & ~_disc(90, 90, (45, 45), 20)
    path = _save(mask, tmp_path / "ring.png")
    p = grasp2d.load_polygon(str(path))
    assert len(p.holes) == 1 and _pixel_holes(mask) == [int((~mask[25:66, 25:66]).sum())]
    assert abs(p.area - mask.sum()) <= 0.03 * mask.sum()
    assert np.allclose(p.center_of_mass, [45, 45], atol=0.05)
    answer = grasp2d.polygon({"file": str(path)}).to_dict()
    rings = {e["ring"] for e in answer["edges"]}
    assert rings == {0, 1} and len(answer["holes"]) == 1
    # An internal grasp on the hole's edges, through the document.
    hole_edges = [e["index"] for e in answer["edges"] if e["ring"] == 1]
    k = len(hole_edges)
    contacts = [{"edge": hole_edges[i * k // 4], "t": 0.5} for i in range(4)]
    c = grasp2d.check(polygon={"file": str(path)}, contacts=contacts, mu=0.3)
    assert c.force_closure


def test_a_hole_that_touches_nothing_and_ones_that_are_not_holes(tmp_path: Path):
    mask = np.zeros((60, 80), dtype=bool)
    mask[5:55, 5:75] = True
    mask[15:25, 15:30] = False  # a hole touching nothing: its box exactly
    mask[30:40, 60:75] = False  # a notch open to the outside: part of the outline, no hole
    mask[40:50, 20:35] = False  # a hole with an island inside: the island is not the region's
    mask[44:46, 26:28] = True
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "m.png")))
    assert len(p.holes) == 2
    boxes = sorted(tuple(np.round(ShapelyPolygon(h).bounds, 6)) for h in p.holes)
    assert boxes == [(14.5, 14.5, 29.5, 24.5), (19.5, 39.5, 34.5, 49.5)]
    assert p.area == pytest.approx(50 * 70 - 150 - 150 - 150, abs=1e-9)
    ext = ShapelyPolygon(p.vertices)
    assert ext.area == pytest.approx(50 * 70 - 150, abs=1e-9)  # the notch cut from it


def test_tiny_holes_are_filled_below_min_hole(tmp_path: Path):
    mask = np.ones((40, 40), dtype=bool)
    mask[[0, -1], :] = mask[:, [0, -1]] = False
    mask[10, 10] = False  # 1 pixel
    mask[20:22, 10] = False  # 2 pixels
    mask[30:32, 30:32] = False  # 4 pixels: kept at the default
    mask[10:16, 25:31] = False  # 36 pixels
    path = _save(mask, tmp_path / "speckle.png")
    assert _image_io.MIN_HOLE_PIXELS == 4
    p = grasp2d.load_polygon(str(path))
    assert sorted(round(ShapelyPolygon(h).area) for h in p.holes) == [4, 36]
    # Traced exactly (a 1 px tolerance would cut a 1-pixel hole to a triangle).
    every = grasp2d.load_polygon({"file": str(path), "min_hole": 0, "tolerance": 0.01})
    assert sorted(round(ShapelyPolygon(h).area) for h in every.holes) == [1, 2, 4, 36]
    assert every.area == pytest.approx(mask.sum(), abs=1e-9)
    filled = grasp2d.load_polygon({"file": str(path), "min_hole": 1e9})
    assert filled.holes == () and filled.area == pytest.approx(38 * 38, abs=1e-9)


def test_holes_touching_at_a_corner_are_one_hole_that_the_core_accepts(tmp_path: Path):
    """Two background squares that share only a corner pixel point: one hole (8-connected),
    which passes the corner on both sides a quarter pixel apart instead of touching itself;
    likewise an exterior whose pixels touch only at a corner."""
    mask = np.zeros((40, 40), dtype=bool)
    mask[5:35, 5:35] = True
    mask[10:15, 10:15] = False
    mask[15:20, 15:20] = False
    path = _save(mask, tmp_path / "pinch.png")
    p = grasp2d.load_polygon({"file": str(path), "tolerance": 0.01})
    assert len(p.holes) == 1 and _region(p).is_valid
    # The pinch: the two cuts of the traced corner (a 2 × 2 sub-pixel's, 1/32 each) stay.
    assert p.area == pytest.approx(mask.sum() - 1 / 16, abs=1e-9)
    assert len(grasp2d.load_polygon(str(path)).holes) == 1
    # A frame with a diagonal gap at a corner: the inside reaches the outside through it
    # (8-connected), so no hole, and the outline passes the corner on both sides.
    c = np.zeros((30, 30), dtype=bool)
    c[5:25, 5:25] = True
    c[10:20, 10:20] = False
    for k in range(5, 10):  # a staircase of background pixels through the wall's corner
        c[k, k] = False
    q = grasp2d.load_polygon({"file": str(_save(c, tmp_path / "c.png")), "tolerance": 0.01})
    assert _pixel_holes(c) == [] and q.holes == ()
    assert ShapelyPolygon(q.vertices).is_valid
    assert q.area == pytest.approx(c.sum() - 5 / 16, abs=1e-9)  # five pinched corners kept cut


@pytest.mark.parametrize("seed", range(12))
def test_random_plates_with_holes(tmp_path: Path, seed: int):
    """A disc with 0-5 random disc holes, apart from each other and the rim: as many holes as
    drawn, the area within 3 % of the pixel count, a valid region."""
    rng = np.random.default_rng(seed)
    mask = _disc(160, 160, (80, 80), 70)
    drawn: list[tuple[float, float, float]] = []
    for _ in range(int(rng.integers(0, 6))):
        r = rng.uniform(3, 14)
        a, d = rng.uniform(0, 2 * math.pi), rng.uniform(0, 70 - r - 5)
        c = (80 + d * math.cos(a), 80 + d * math.sin(a))
        if all(math.dist(c, q[:2]) > r + q[2] + 4 for q in drawn):
            drawn.append((*c, r))
            mask &= ~_disc(160, 160, c, r)
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "p.png")))
    assert len(p.holes) == len(drawn) == len(_pixel_holes(mask))
    assert abs(p.area - mask.sum()) <= 0.03 * mask.sum()
    assert _region(p).is_valid


def test_a_jpeg_annulus_has_one_hole(tmp_path: Path):
    mask = _disc(100, 100, (50, 50), 42) & ~_disc(100, 100, (50, 50), 18)
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8)).save(tmp_path / "a.jpg", quality=70)
    p = grasp2d.load_polygon(str(tmp_path / "a.jpg"))
    assert len(p.holes) == 1
    assert abs(p.area - mask.sum()) <= 0.03 * mask.sum()


def test_the_polygon_command_lists_the_holes_of_a_mask(tmp_path: Path):
    mask = _disc(80, 80, (40, 40), 35) & ~_disc(80, 80, (40, 40), 10)
    _save(mask, tmp_path / "ring.png")
    out = subprocess.run(
        [sys.executable, "-m", "grasp2d", "polygon", str(tmp_path / "ring.png")],
        capture_output=True, text=True, check=False,
    )
    assert out.returncode == 0, out.stderr
    a = json.loads(out.stdout)
    assert len(a["holes"]) == 1 and abs(a["area"] - mask.sum()) <= 0.03 * mask.sum()
