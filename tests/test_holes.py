"""Issue 10, "Holes": polygons with holes in every form (shapely, WKT, GeoJSON, SVG, DXF), the
region's area and centre of mass against shapely on random polygons with random holes (fixed
seeds), errors naming ``polygon.holes[k]``, and an internal grasp through the Python API."""

from __future__ import annotations

import json
import math

import ezdxf
import numpy as np
import pytest
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon as ShapelyPolygon

import grasp2d


def _star(rng: np.random.Generator, c, r_lo: float, r_hi: float, n_min: int) -> list:
    n = int(rng.integers(n_min, n_min + 10))
    a = 2 * math.pi * (np.arange(n) + rng.uniform(-0.3, 0.3, n)) / n
    r = rng.uniform(r_lo, r_hi, n)
    ring = np.c_[c[0] + r * np.cos(a), c[1] + r * np.sin(a)].tolist()
    return ring[::-1] if rng.random() < 0.5 else ring


def _region(rng: np.random.Generator):
    ext = _star(rng, (0, 0), 8.0, 10.0, 8)
    holes: list[list] = []
    placed: list[tuple[tuple[float, float], float]] = []
    for _ in range(int(rng.integers(0, 5))):
        r = rng.uniform(0.2, 1.5)
        a, d = rng.uniform(0, 2 * math.pi), rng.uniform(0, 4.5)
        c = (d * math.cos(a), d * math.sin(a))
        if all(math.dist(c, c2) > r + r2 + 0.05 for c2, r2 in placed):
            placed.append((c, r))
            holes.append(_star(rng, c, 0.4 * r, r, 3))
    return ext, holes


def test_area_and_centre_of_mass_match_shapely():
    rng = np.random.default_rng(20261213)
    shift = np.array([1e5, -3e4])
    seen = 0
    for case in range(300):
        ext, holes = _region(rng)
        if case % 2:
            ext = (np.asarray(ext) + shift).tolist()
            holes = [(np.asarray(h) + shift).tolist() for h in holes]
        ref = ShapelyPolygon(ext, holes)
        if not ref.is_valid:
            continue
        seen += bool(holes)
        a = grasp2d.polygon({"exterior": ext, "holes": holes})
        assert a.area == pytest.approx(ref.area, rel=1e-11), case
        c = ref.centroid
        size = 20.0
        assert a.center_of_mass[0] == pytest.approx(c.x, abs=1e-10 * size + 1e-15 * abs(c.x))
        assert a.center_of_mass[1] == pytest.approx(c.y, abs=1e-10 * size + 1e-15 * abs(c.y))
        assert len(a.holes) == len(holes)
        assert len(a.edges) == len(ext) + sum(len(h) for h in holes)
        # The shapely object itself gives the same answer (interiors are holes).
        b = grasp2d.polygon(ref)
        assert b.area == pytest.approx(a.area, rel=1e-12)
    assert seen > 150


def _plate_files(tmp_path):
    outer = [(0, 0), (10, 0), (10, 10), (0, 10)]
    inner = [(4, 4), (6, 4), (6, 6), (4, 6)]
    # evenodd: under the default nonzero rule a renderer fills a same-wound inner square.
    (tmp_path / "h.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        '<path fill-rule="evenodd" d="M 0 0 H 10 V 10 H 0 Z M 4 4 H 6 V 6 H 4 Z"/></svg>'
    )
    doc = ezdxf.new()
    doc.modelspace().add_lwpolyline(outer, close=True)
    doc.modelspace().add_lwpolyline(inner, close=True)
    doc.saveas(tmp_path / "h.dxf")
    with_hole = ShapelyPolygon(outer, [inner])
    (tmp_path / "h.wkt").write_text(with_hole.wkt)
    geojson = {"type": "Polygon", "coordinates": [[*outer, outer[0]], [*inner, inner[0]]]}
    (tmp_path / "h.geojson").write_text(json.dumps(geojson))
    return outer, inner, with_hole


def test_every_form_with_a_hole_gives_the_same_answers(tmp_path):
    outer, inner, with_hole = _plate_files(tmp_path)
    forms = [
        with_hole,
        with_hole.wkt,
        {"exterior": outer, "holes": [inner]},
        {"exterior": outer[::-1], "holes": [inner[::-1]]},
        {"file": str(tmp_path / "h.svg")},
        {"file": str(tmp_path / "h.dxf")},
        {"file": str(tmp_path / "h.wkt")},
        {"file": str(tmp_path / "h.geojson")},
    ]
    # Four fingers in the hole, pushing outward; as points, so the vertex order does not matter.
    points = [[4.5, 4], [6, 5.5], [5.5, 6], [4, 4.5]]
    first = grasp2d.check(polygon=forms[0], contacts=[{"point": q} for q in points])
    assert first.quality > 0.05
    for f in forms:
        p = grasp2d.polygon(f)
        assert p.area == pytest.approx(96.0), f
        assert p.center_of_mass == pytest.approx([5.0, 5.0]), f
        assert sum(e.ring == 1 for e in p.edges) == 4
        a = grasp2d.check(polygon=f, contacts=[{"point": q} for q in points])
        assert a.force_closure, f
        assert a.quality == pytest.approx(first.quality, rel=1e-12), f
        assert all(c.reachable and c.edge >= 4 for c in a.contacts), f
    loaded = grasp2d.load_polygon(tmp_path / "h.svg")
    assert len(loaded.holes) == 1 and loaded.area == pytest.approx(96.0)
    # A CleanPolygon keeps its hole through __geo_interface__.
    assert grasp2d.polygon(loaded).area == pytest.approx(96.0)


def test_bad_holes_name_the_hole(tmp_path):
    outer = [(0, 0), (10, 0), (10, 10), (0, 10)]
    cases = {
        "lies outside the exterior": [(20, 0), (21, 0), (21, 1)],
        "crosses or touches the exterior": [(9, 4), (11, 4), (11, 6), (9, 6)],
    }
    for reason, hole in cases.items():
        for f in (ShapelyPolygon(outer, [[(1, 1), (2, 1), (2, 2)], hole]).wkt,
                  {"exterior": outer, "holes": [[(1, 1), (2, 1), (2, 2)], hole]}):
            with pytest.raises(grasp2d.Grasp2dError, match=rf"^polygon\.holes\[1\]: {reason}") as e:
                grasp2d.polygon(f)
            assert e.value.field == "polygon.holes[1]"
    # Touching the exterior at a vertex.
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon\.holes\[0\]: crosses or touches"):
        grasp2d.polygon({"exterior": outer, "holes": [[(0, 0), (2, 1), (1, 2)]]})
    two = [[(1, 1), (3, 1), (3, 3), (1, 3)], [(2, 2), (4, 2), (4, 4), (2, 4)]]
    pattern = r"^polygon\.holes\[1\]: crosses or touches polygon\.holes\[0\]"
    with pytest.raises(grasp2d.Grasp2dError, match=pattern):
        grasp2d.polygon({"exterior": outer, "holes": two})
    # An island in a hole of an SVG file is a second part (issue 21: the drawing as rendered):
    # the plate with its hole is the object, and the answer says the island was left out.
    (tmp_path / "island.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        '<path fill-rule="evenodd" '
        'd="M 0 0 H 10 V 10 H 0 Z M 2 2 H 8 V 8 H 2 Z M 4 4 H 6 V 6 H 4 Z"/></svg>'
    )
    a = grasp2d.polygon({"file": str(tmp_path / "island.svg")})
    assert a.area == pytest.approx(64.0) and len(a.holes) == 1 and a.source["parts"] == 2
    assert "2 disjoint parts" in a.source["warnings"][0]


def test_the_polygon_figure_draws_the_holes(tmp_path):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from grasp2d.plot.polygon import polygon_figure

    with_hole = _plate_files(tmp_path)[2]
    answer = grasp2d.polygon(with_hole)
    fig = polygon_figure({}, answer)
    assert "1 hole" in fig.axes[0].get_title()
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    rgba = np.asarray(canvas.buffer_rgba())
    height = rgba.shape[0]

    def pixel(x: float, y: float) -> tuple:
        px, py = fig.axes[0].transData.transform((x, y))
        return tuple(rgba[int(height - py), int(px), :3])

    # The material is filled grey, the hole left white (like the outside).
    assert pixel(1, 2) != (255, 255, 255)
    assert pixel(5, 4.7) == pixel(-0.5, 5) == (255, 255, 255)
    fig.savefig(tmp_path / "h.png")


def test_polygon_edges_takes_holes_and_numbers_them_after_the_exterior():
    """The binding the figures use: the exterior's edges, then each hole's, with ``ring``;
    the normals point into the material (away from the hole); the one-ring call unchanged;
    checked on random regions against shapely (area, centroid) and a numpy normal."""
    core = grasp2d._core
    ext = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], float)
    hole = np.array([[1, 1], [1, 3], [3, 3], [3, 1]], float)  # clockwise
    one = core.polygon_edges(ext)
    assert one["ring"].tolist() == [0] * 4 and one["area"] == 16.0
    assert np.array_equal(core.polygon_edges(ext, [2.0, 2.0])["normal"], one["normal"])
    e = core.polygon_edges(ext, None, [hole])
    assert e["ring"].tolist() == [0] * 4 + [1] * 4 and e["area"] == 12.0
    assert np.allclose(e["starts"][4:], hole) and np.allclose(e["ends"][4], hole[1])
    # Edge 4 runs up x = 1: the material is on its left (x < 1).
    assert np.allclose(e["normal"][4], [-1, 0], atol=1e-15)
    assert np.allclose(e["normal"][:4], one["normal"])
    rng = np.random.default_rng(77)
    for _ in range(200):
        ring, holes = _region(rng)
        r = core.polygon_edges(np.array(ring, float), None, [np.array(h, float) for h in holes])
        shape = ShapelyPolygon(ring, holes)
        assert r["area"] == pytest.approx(shape.area, rel=1e-12)
        assert np.allclose(r["center_of_mass"], shape.centroid.coords[0], rtol=0, atol=1e-9)
        assert r["ring"].tolist() == [k for k, h in enumerate([ring, *holes]) for _ in h]
        # The normal points into the material: a step along it from the edge's middle.
        mid = 0.5 * (r["starts"] + r["ends"])
        step = 1e-4 * np.minimum(r["length"], 1.0)[:, None]
        inside = [shape.contains(ShapelyPoint(p)) for p in mid + step * r["normal"]]
        outside = [shape.contains(ShapelyPoint(p)) for p in mid - step * r["normal"]]
        assert all(inside) and not any(outside)


def test_polygon_edges_bad_holes_are_named():
    core = grasp2d._core
    ext = np.array([[0, 0], [4, 0], [4, 4], [0, 4]], float)
    with pytest.raises(grasp2d.Grasp2dError, match=r"^holes: must be a sequence"):
        core.polygon_edges(ext, None, 3)  # type: ignore[arg-type]
    with pytest.raises(grasp2d.Grasp2dError, match=r"^holes\[1\]: must be a float64"):
        core.polygon_edges(ext, None, [ext / 4 + 0.5, [[1, 1], [2, 2]]])  # type: ignore[list-item]
    with pytest.raises(grasp2d.Grasp2dError, match=r"^holes\[0\]: must have shape \(n, 2\)"):
        core.polygon_edges(ext, None, [np.zeros((3, 3))])
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon\.holes\[0\]: lies outside"):
        core.polygon_edges(ext, None, [ext + 10])
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon\.holes\[0\]: needs at least 3"):
        core.polygon_edges(ext, None, [np.array([[1.0, 1], [2, 1]])])
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon\.holes\[0\]\[1\]\[0\]"):
        core.polygon_edges(ext, None, [np.array([[1.0, 1], [np.nan, 1], [2, 2]])])
    assert core.polygon_edges(ext, None, [])["ring"].tolist() == [0] * 4
