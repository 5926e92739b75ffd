"""Issue 10: polygons from image masks (``{"polygon": {"file": "part.png"}}``).

Masks are drawn here with numpy (a disc, a rectangle, a ring, an L with a stray blob), saved as
PNG or JPEG with Pillow, and the imported outline is compared with the shape drawn: area and
centroid (computed here from the pixels) within a pixel or 3 %, the rectangle's corners within a
pixel, a handful of edges rather than a staircase, and the errors for bad masks and options."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import grasp2d
from grasp2d.io import files as _polygon_io
from grasp2d.io import image as _image_io


def _save(mask: np.ndarray, path: Path, bright: bool = True) -> Path:
    """``mask`` (bool) as an 8-bit grey image: foreground white unless ``bright`` is false."""
    grey = np.where(mask == bright, 255, 0).astype(np.uint8)
    Image.fromarray(grey, mode="L").save(path)
    return path


def _disc(h: int, w: int, c: tuple[float, float], r: float) -> np.ndarray:
    rows, cols = np.mgrid[0:h, 0:w]
    return (cols - c[0]) ** 2 + (rows - c[1]) ** 2 <= r * r


def _shoelace(v: np.ndarray) -> tuple[float, np.ndarray]:
    x, y = v[:, 0], v[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    w = x * yn - xn * y
    a = 0.5 * w.sum()
    return abs(a), np.array([((x + xn) * w).sum(), ((y + yn) * w).sum()]) / (6 * a)


def test_a_disc_imports_to_its_area_and_centre(tmp_path: Path):
    mask = _disc(120, 160, (70.3, 55.8), 40.0)
    path = _save(mask, tmp_path / "disc.png")
    p = grasp2d.load_polygon(str(path))
    area, centre = _shoelace(p.vertices)
    pixels = mask.sum()
    # Marching squares passes midway between pixel centres: the area is the pixel count less
    # the corners it cuts, and the outline of a drawn circle of radius r has area ≈ πr².
    assert abs(area - pixels) <= 0.03 * pixels
    assert abs(area - math.pi * 40.0**2) <= 0.03 * math.pi * 40.0**2
    rows, cols = np.nonzero(mask)
    assert np.hypot(*(centre - [cols.mean(), rows.mean()])) < 1.0
    assert np.allclose(p.center_of_mass, centre, atol=1e-6)
    # Simplified within 1 px: far fewer vertices than the traced staircase (~4·r·√2 points).
    assert 8 <= len(p.vertices) <= 80, len(p.vertices)
    r = np.hypot(*(p.vertices - [70.3, 55.8]).T)
    assert np.all(np.abs(r - 40.0) < 1.5), (r.min(), r.max())


def test_a_rectangle_has_its_corners(tmp_path: Path):
    mask = np.zeros((50, 80), dtype=bool)
    mask[10:30, 15:65] = True  # rows 10..29, columns 15..64: 20 × 50 pixels
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "rect.png")))
    # The outline runs along the pixel edges: exactly the box [14.5, 64.5] × [9.5, 29.5].
    assert p.area == 1000.0
    assert sorted(map(tuple, p.vertices.tolist())) == [
        (14.5, 9.5),
        (14.5, 29.5),
        (64.5, 9.5),
        (64.5, 29.5),
    ]


def test_largest_region_threshold_invert_alpha_and_jpeg(tmp_path: Path):
    # A big L and a small blob: the L is taken.
    mask = np.zeros((60, 60), dtype=bool)
    mask[5:55, 5:15] = True
    mask[45:55, 5:45] = True
    mask[5:12, 40:47] = True
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "l.png")))
    assert abs(_shoelace(p.vertices)[0] - (500 + 300)) <= 2.0
    # Dark object on white paper: invert.
    dark = _save(mask, tmp_path / "dark.png", bright=False)
    paper = grasp2d.load_polygon(str(dark))  # without invert, the paper is the region
    assert _shoelace(paper.vertices)[0] > 3500
    q = grasp2d.load_polygon({"file": str(dark), "invert": True})
    assert np.allclose(_shoelace(q.vertices)[0], _shoelace(p.vertices)[0])
    # A grey object: the threshold decides.
    grey = np.where(mask, 100, 20).astype(np.uint8)
    Image.fromarray(grey, mode="L").save(tmp_path / "grey.png")
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon.file: grey.png: has no foreground"):
        grasp2d.load_polygon(str(tmp_path / "grey.png"))
    g = grasp2d.load_polygon({"file": str(tmp_path / "grey.png"), "threshold": 0.2})
    assert np.allclose(_shoelace(g.vertices)[0], 800, atol=2.0)
    # Opaque object on a transparent background: the alpha channel is the mask.
    rgba = np.zeros((60, 60, 4), dtype=np.uint8)
    rgba[..., :3] = 255
    rgba[..., 3] = np.where(mask, 255, 0)
    Image.fromarray(rgba, mode="RGBA").save(tmp_path / "alpha.png")
    a = grasp2d.load_polygon(str(tmp_path / "alpha.png"))
    assert np.allclose(_shoelace(a.vertices)[0], 800, atol=2.0)
    # JPEG: lossy, the threshold absorbs its ringing.
    Image.fromarray(np.where(_disc(80, 80, (40, 40), 25), 255, 0).astype(np.uint8)).save(
        tmp_path / "disc.jpg", quality=85
    )
    j = grasp2d.load_polygon(str(tmp_path / "disc.jpg"))
    assert abs(_shoelace(j.vertices)[0] - math.pi * 625) <= 0.03 * math.pi * 625


def test_a_ring_keeps_its_outer_contour(tmp_path: Path):
    mask = _disc(80, 80, (40, 40), 30) & ~_disc(80, 80, (40, 40), 12)
    p = grasp2d.load_polygon(str(_save(mask, tmp_path / "ring.png")))
    area, _ = _shoelace(p.vertices)
    assert abs(area - math.pi * 900) <= 0.03 * math.pi * 900  # the exterior; the hole apart
    assert len(p.holes) == 1  # tests/test_image_mask_holes.py


def test_tolerance_trades_edges_for_accuracy(tmp_path: Path):
    path = _save(_disc(200, 200, (100, 100), 80), tmp_path / "big.png")
    counts = []
    for tol in (0.2, 1.0, 4.0):
        p = grasp2d.load_polygon({"file": str(path), "tolerance": tol})
        r = np.hypot(*(p.vertices - 100).T)
        assert np.all(np.abs(r - 80) < tol + 1.0)
        counts.append(len(p.vertices))
    assert counts[0] > counts[1] > counts[2], counts


def test_a_grasp_on_a_mask_through_the_cli(tmp_path: Path):
    # Pixels rows 5..34, columns 5..64: the outline is the box [4.5, 64.5] × [4.5, 34.5].
    mask = np.zeros((40, 70), dtype=bool)
    mask[5:35, 5:65] = True
    _save(mask, tmp_path / "box.png")
    points = [[4.5, 10], [64.5, 30], [20, 4.5], [50, 34.5]]
    doc = {"polygon": {"file": "box.png"}, "contacts": [{"point": p} for p in points]}
    (tmp_path / "g.json").write_text(json.dumps(doc))
    out = subprocess.run(
        [sys.executable, "-m", "grasp2d", "check", str(tmp_path / "g.json")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    a = json.loads(out.stdout)
    box = [[4.5, 4.5], [64.5, 4.5], [64.5, 34.5], [4.5, 34.5]]
    b = grasp2d.check(polygon=box, contacts=[{"point": p} for p in points])
    assert a["force_closure"] is b.force_closure is True
    assert a["quality"] == pytest.approx(b.quality, rel=1e-12)
    assert a["lambda"] == pytest.approx(b["lambda"], rel=1e-12)
    out = subprocess.run(
        [sys.executable, "-m", "grasp2d", "polygon", str(tmp_path / "box.png")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["area"] == 1800.0


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ({"threshold": 1.5}, r"^polygon.threshold: must be a number in \[0, 1\)"),
        ({"threshold": True}, r"^polygon.threshold: must be a number"),
        ({"invert": "yes"}, r"^polygon.invert: must be true or false"),
        ({"tolerance": 0}, r"^polygon.tolerance: must be a positive number"),
        ({"scale": 2}, r"^polygon.scale: unknown field; expected one of \['file', 'tolerance'"),
        ({"min_hole": -1}, r"^polygon.min_hole: must be a non-negative number of pixels"),
        ({"min_hole": "4"}, r"^polygon.min_hole: must be a non-negative number"),
        ({"min_hole": float("inf")}, r"^polygon.min_hole: must be a finite number"),
    ],
)
def test_bad_options_name_the_field(tmp_path: Path, spec: dict, message: str):
    path = _save(_disc(30, 30, (15, 15), 8), tmp_path / "d.png")
    with pytest.raises(grasp2d.Grasp2dError, match=message):
        grasp2d.load_polygon({"file": str(path), **spec})


def test_bad_masks_name_the_problem(tmp_path: Path):
    empty = _save(np.zeros((20, 20), dtype=bool), tmp_path / "empty.png")
    with pytest.raises(grasp2d.Grasp2dError, match=r"has no foreground pixel.*set \"invert\""):
        grasp2d.load_polygon(str(empty))
    dot = np.zeros((20, 20), dtype=bool)
    dot[10, 10] = True
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon.file: dot.png: its largest"):
        grasp2d.load_polygon(str(_save(dot, tmp_path / "dot.png")))
    (tmp_path / "fake.png").write_text("not an image")
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon.file: fake.png: is not a readable"):
        grasp2d.load_polygon(str(tmp_path / "fake.png"))
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon.file: cannot read .*nope.png: no"):
        grasp2d.load_polygon({"file": str(tmp_path / "nope.png")})


def test_a_missing_extra_is_named(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    path = _save(_disc(30, 30, (15, 15), 8), tmp_path / "d.png")
    monkeypatch.setitem(sys.modules, "skimage.measure", None)
    message = r"needs the optional dependency skimage.measure: pip install 'grasp2d\[image\]'"
    with pytest.raises(grasp2d.Grasp2dError, match=message):
        _polygon_io.read_file({"file": str(path)}, "polygon")
    assert _image_io.IMAGE_EXTRA == "grasp2d[image]"


def test_a_too_large_image_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    path = _save(_disc(40, 50, (25, 20), 10), tmp_path / "big.png")
    monkeypatch.setattr(_image_io, "MAX_IMAGE_PIXELS", 1999)
    with pytest.raises(
        grasp2d.Grasp2dError, match=r"^polygon.file: big.png: has 50 × 40 pixels, above the limit"
    ):
        grasp2d.load_polygon(str(path))
    monkeypatch.setattr(_image_io, "MAX_IMAGE_PIXELS", 2000)
    assert grasp2d.load_polygon(str(path)).area > 0
