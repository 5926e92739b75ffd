"""Issue 10, first slice: polygons in every form (arrays, closed and clockwise rings, WKT,
GeoJSON, shapely, SVG, DXF files), cleaning, the `polygon` command and contacts as points.

The same object in every form gives the same answers for the same contact points, and those
answers agree with an independent computation (shapely for the geometry, scipy's ConvexHull
for Q: tests/baseline.py)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import ezdxf
import numpy as np
import pytest
import shapely
from shapely.geometry import LinearRing, LineString, Point
from shapely.geometry import Polygon as ShapelyPolygon

import baseline
import grasp2d
from grasp2d.io import files as _polygon_io

# Three outlines: the papers' octagon (clockwise), an L-bracket in mm with a collinear vertex
# (30, 0) on its bottom edge, a convex pentagon far from the origin.
OUTLINES = {
    "octagon": grasp2d.paper_object().tolist(),
    "bracket": [[0, 0], [30, 0], [60, 0], [60, 10], [10, 10], [10, 40], [0, 40]],
    "pentagon": [[1000, 1000], [1004, 1000.5], [1005, 1003], [1002, 1005], [999.5, 1003]],
}
# Contact points as fractions of the perimeter (away from the vertices).
FRACTIONS = [0.07, 0.31, 0.55, 0.83]


def _svg(vertices) -> str:
    d = " ".join(f"{'M' if i == 0 else 'L'} {x!r} {y!r}" for i, (x, y) in enumerate(vertices))
    return f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{d} Z"/></svg>\n'


def _dxf(path: Path, vertices) -> None:
    doc = ezdxf.new()
    doc.modelspace().add_lwpolyline([tuple(v) for v in vertices], close=True)
    doc.saveas(path)


def forms(vertices, tmp_path: Path) -> dict:
    """The same object in every form a document takes."""
    ring = [*vertices, vertices[0]]
    wkt = "POLYGON ((" + ", ".join(f"{x!r} {y!r}" for x, y in ring) + "))"
    geojson = {"type": "Polygon", "coordinates": [ring]}
    (tmp_path / "o.wkt").write_text(wkt)
    (tmp_path / "o.geojson").write_text(json.dumps(geojson))
    (tmp_path / "o.svg").write_text(_svg(vertices))
    _dxf(tmp_path / "o.dxf", vertices)
    return {
        "array": vertices,
        "closed ring": ring,
        "clockwise ring": ring[::-1],
        "numpy": np.asarray(vertices, dtype=float),
        "wkt": wkt,
        "geojson": geojson,
        "exterior": {"exterior": ring, "holes": []},
        "shapely": ShapelyPolygon(vertices),
        "shapely ring": LinearRing(vertices),
        "shapely closed line": LineString(ring),
        "wkt file": {"file": str(tmp_path / "o.wkt")},
        "geojson file": {"file": str(tmp_path / "o.geojson")},
        "svg file": {"file": str(tmp_path / "o.svg")},
        "dxf file": {"file": str(tmp_path / "o.dxf")},
    }


#: SVG files are read in usvg's single precision (crates/grasp2d-svg): their coordinates are
#: within about 6e-8 × the largest coordinate of the file's numbers (the pentagon lies near
#: 1000 with sides of 5: 1.2e-5 of its size), every other form in double precision.
SINGLE = 2e-5


def _rel(form: str) -> float:
    return SINGLE if form == "svg file" else 1e-9


def independent_quality(vertices, points) -> float:
    """Q of frictionless contacts at ``points``, from shapely's geometry and scipy's hull, with
    the default λ = 1/r_max (r_max from the centroid to the farthest vertex)."""
    poly = shapely.geometry.polygon.orient(ShapelyPolygon(vertices), 1.0)  # counter-clockwise
    c = np.array(poly.centroid.coords[0])
    ring = np.array(poly.exterior.coords)
    lam = 1.0 / float(np.max(np.hypot(*(ring - c).T)))
    alpha, tau = [], []
    for p in points:
        k = int(
            np.argmin(
                [LineString(ring[i : i + 2]).distance(Point(p)) for i in range(len(ring) - 1)]
            )
        )
        d = ring[k + 1] - ring[k]
        n = np.array([-d[1], d[0]]) / np.hypot(*d)  # inward: left of a counter-clockwise edge
        alpha.append(math.atan2(n[1], n[0]))
        r = np.asarray(p) - c
        tau.append(lam * float(r[0] * n[1] - r[1] * n[0]))
    return baseline.quality(alpha, tau)


@pytest.mark.parametrize("name", sorted(OUTLINES))
def test_every_form_gives_the_same_check_answer(name, tmp_path):
    vertices = OUTLINES[name]
    exterior = ShapelyPolygon(vertices).exterior
    points = [list(exterior.interpolate(f, normalized=True).coords[0]) for f in FRACTIONS]
    expected = independent_quality(vertices, points)
    contacts = [{"point": p} for p in points]
    answers = {}
    for form, polygon in forms(vertices, tmp_path).items():
        a = grasp2d.check(polygon=polygon, contacts=contacts)
        answers[form] = a
        assert a.quality == pytest.approx(expected, rel=_rel(form), abs=1e-12), form
        for c, p in zip(a.contacts, points, strict=True):
            assert c.point == pytest.approx(p, rel=1e-12, abs=1e3 * _rel(form)), form
            assert 0 <= c.t <= 1
    assert len({a.force_closure for a in answers.values()}) == 1
    # And through the JSON text the command line reads (one code path).
    doc = {"polygon": forms(vertices, tmp_path)["wkt"], "contacts": contacts}
    assert grasp2d.run("check", json.dumps(doc)).quality == pytest.approx(expected, rel=1e-9)


def test_some_outline_is_force_closure():
    # The check test is not vacuous: the bracket's four contacts hold it.
    vertices = OUTLINES["octagon"]
    exterior = ShapelyPolygon(vertices).exterior
    points = [list(exterior.interpolate(f, normalized=True).coords[0]) for f in FRACTIONS]
    assert independent_quality(vertices, points) > 0


@pytest.mark.parametrize("name", sorted(OUTLINES))
def test_every_form_gives_the_same_fourth_finger(name, tmp_path):
    vertices = OUTLINES[name]
    exterior = ShapelyPolygon(vertices).exterior
    fingers = [
        {"point": list(exterior.interpolate(f, normalized=True).coords[0])} for f in FRACTIONS[:3]
    ]
    target = ShapelyPolygon(vertices).exterior.interpolate(0.7, normalized=True)
    first = None
    for form, polygon in forms(vertices, tmp_path).items():
        edges = grasp2d.polygon(polygon).edges
        # The fourth edge is the one through the target point, whatever its number here.
        fourth = min(edges, key=lambda e: LineString([e["from"], e["to"]]).distance(target))
        a = grasp2d.fourth_finger(polygon=polygon, fingers=fingers, fourth_edge=fourth["index"])
        assert len(a.fingers) == 3
        if first is None:
            first = a
            continue
        assert a.feasible == first.feasible, form
        assert a.quality == pytest.approx(first.quality, rel=_rel(form), abs=1e-12), form
        if a.point is not None:
            assert a.point == pytest.approx(first.point, rel=_rel(form), abs=1e-9), form
        for f, g in zip(a.fingers, first.fingers, strict=True):
            assert f.point == pytest.approx(g.point, rel=1e-12, abs=1e3 * _rel(form)), form


def test_points_and_edges_give_the_same_answer():
    v = OUTLINES["octagon"]
    by_edge = grasp2d.fourth_finger(
        polygon=v, fingers=[(0, 0.5), (4, 0.5), (6, 0.4)], fourth_edge=5, center_of_mass=[0, 0]
    )
    points = [{"point": f.point} for f in by_edge.fingers]
    by_point = grasp2d.fourth_finger(
        polygon=v, fingers=points, fourth_edge=5, center_of_mass=[0, 0]
    )
    assert by_point.quality == pytest.approx(by_edge.quality, rel=1e-12)
    assert by_point.point == pytest.approx(by_edge.point, rel=1e-12)
    assert [f.t for f in by_point.fingers] == pytest.approx([0.5, 0.5, 0.4], rel=1e-12)
    assert [f.edge for f in by_point.fingers] == [0, 4, 6]


def test_a_point_off_the_polygon_is_refused_with_the_tolerance():
    sq = [[0, 0], [1, 0], [1, 1], [0, 1]]
    with pytest.raises(
        grasp2d.Grasp2dError, match=r"^contacts\[1\]\.point: .* farther than the snap tolerance"
    ):
        grasp2d.check(polygon=sq, contacts=[{"point": [0.5, 0]}, {"point": [0.5, 0.5]}])
    a = grasp2d.run(
        "check",
        {
            "polygon": sq,
            "snap_tolerance": 0.01,
            "contacts": [{"point": [0.5, -0.005]}, {"point": [0.5, 1.0]}],
        },
    )
    assert [c.edge for c in a.contacts] == [0, 2]
    assert a.contacts[0].point == [0.5, 0.0]
    with pytest.raises(grasp2d.Grasp2dError, match=r"^contacts\[0\]: give either point or edge"):
        grasp2d.check(polygon=sq, contacts=[{"point": [0.5, 0], "edge": 0}])


def test_collinear_vertices_are_merged_and_mapped():
    a = grasp2d.polygon(OUTLINES["bracket"])
    assert len(a.polygon) == 6
    assert a.vertex_map == [0, None, 1, 2, 3, 4, 5]
    assert a.edges[0].from_vertices == [0, 1, 2]
    assert a.edges[0].length == 60
    assert a.area == pytest.approx(ShapelyPolygon(OUTLINES["bracket"]).area)
    assert a.center_of_mass == pytest.approx(
        list(ShapelyPolygon(OUTLINES["bracket"]).centroid.coords[0])
    )
    assert a.holes == [] and a.input_vertices == 7
    ring = np.array(OUTLINES["bracket"], dtype=float)
    r_max = float(np.max(np.hypot(*(ring - a.center_of_mass).T)))
    assert a.r_max == pytest.approx(r_max, rel=1e-15)
    assert a["lambda"] == pytest.approx(1 / r_max, rel=1e-15)


def test_simplify_agrees_with_shapely():
    circle = Point(0, 0).buffer(10, quad_segs=64)
    a = grasp2d.polygon(circle, simplify=0.05)
    s = circle.simplify(0.05, preserve_topology=False)
    assert len(a.polygon) < 0.5 * (len(circle.exterior.coords) - 1)
    # Every input vertex within the tolerance of the simplified outline, as with shapely's.
    simplified = ShapelyPolygon(a.polygon).exterior
    assert max(simplified.distance(Point(p)) for p in circle.exterior.coords) <= 0.05 + 1e-12
    assert abs(ShapelyPolygon(a.polygon).area - s.area) < 0.05 * circle.length


def test_load_polygon_returns_the_cleaned_object(tmp_path):
    (tmp_path / "b.svg").write_text(_svg(OUTLINES["bracket"]))
    p = grasp2d.load_polygon(tmp_path / "b.svg")
    assert isinstance(p, grasp2d.CleanPolygon)
    assert p.vertices.shape == (6, 2) and not p.vertices.flags.writeable
    assert p.area == pytest.approx(900.0)
    assert [e.index for e in p.edges] == list(range(6))
    # Usable as a polygon everywhere.
    a = grasp2d.check(polygon=p, contacts=[{"point": [30, 0]}, {"point": [30, 10]}], mu=0.5)
    assert a.force_closure
    assert grasp2d.load_polygon("POLYGON ((0 0, 1 0, 0 1, 0 0))").area == 0.5
    assert grasp2d.load_polygon(str(tmp_path / "b.svg"), simplify=0.1).vertices.shape == (6, 2)


# --- curves: SVG and DXF flattened within the stated tolerance --------------------------


def _ring_error(vertices: np.ndarray, curve: np.ndarray) -> float:
    """Largest distance from a dense sampling of the exact curve to the polygon."""
    ring = ShapelyPolygon(vertices).exterior
    return max(ring.distance(Point(p)) for p in curve)


@pytest.mark.parametrize("tolerance", [None, 0.01, 1e-4])
def test_svg_circle_and_ellipse_within_the_tolerance(tmp_path, tolerance):
    r, a, b = 20.0, 30.0, 12.0
    (tmp_path / "c.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        f'<path d="M {50 - r} 50 A {r} {r} 0 1 0 {50 + r} 50 A {r} {r} 0 1 0 {50 - r} 50 Z"/></svg>'
    )
    (tmp_path / "e.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        f'<ellipse cx="0" cy="0" rx="{a}" ry="{b}" transform="translate(100 40) rotate(30)"/></svg>'
    )
    spec = {} if tolerance is None else {"tolerance": tolerance}
    t = np.linspace(0, 2 * np.pi, 4000)
    for name, (rx, ry), curve in (
        ("c.svg", (r, r), np.c_[50 + r * np.cos(t), 50 + r * np.sin(t)]),
        ("e.svg", (a, b), None),
    ):
        p = grasp2d.load_polygon({"file": str(tmp_path / name), **spec})
        # The tolerance is the flattening's; usvg draws an arc (as resvg renders it) as cubic
        # Béziers within min(2.7e-4 × r, 0.1) of it: four a turn at these radii.
        tol = (tolerance if tolerance is not None else 1e-4 * 2 * max(rx, ry)) + 2.8e-4 * max(
            rx, ry
        )
        exact = math.pi * rx * ry
        perimeter = 2 * math.pi * max(rx, ry)
        assert exact - tol * perimeter <= p.area <= exact + tol * perimeter, name
        if curve is None:
            c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
            x, y = a * np.cos(t), b * np.sin(t)
            curve = np.c_[100 + c * x - s * y, 40 + s * x + c * y]
        assert _ring_error(p.vertices, curve) <= tol * (1 + 1e-6), name


def test_svg_beziers_within_the_tolerance(tmp_path):
    d = "M 0 0 L 100 0 C 130 30 70 70 100 100 Q 50 160 0 100 Z"
    (tmp_path / "q.svg").write_text(
        f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{d}"/></svg>'
    )
    p = grasp2d.load_polygon({"file": str(tmp_path / "q.svg"), "tolerance": 0.01})
    t = np.linspace(0, 1, 3000)[:, None]
    cubic = (
        (1 - t) ** 3 * [100, 0]
        + 3 * (1 - t) ** 2 * t * [130, 30]
        + 3 * (1 - t) * t**2 * [70, 70]
        + t**3 * [100, 100]
    )
    quad = (1 - t) ** 2 * [100, 100] + 2 * (1 - t) * t * [50, 160] + t**2 * [0, 100]
    assert _ring_error(p.vertices, np.r_[cubic, quad]) <= 0.01 * (1 + 1e-6)
    # Vertices lie on the curves (a flattening, not a fit).
    assert _ring_error(p.vertices, p.vertices) == 0


def test_dxf_bulges_and_polyline(tmp_path):
    doc = ezdxf.new()
    msp = doc.modelspace()
    # A 4 × 2 plate with a semicircular end of radius 1 (bulge 1 = half a turn, CCW).
    msp.add_lwpolyline([(0, 0, 0), (4, 0, 1), (4, 2, 0), (0, 2, 0)], format="xyb", close=True)
    doc.saveas(tmp_path / "plate.dxf")
    p = grasp2d.load_polygon({"file": str(tmp_path / "plate.dxf"), "tolerance": 1e-4})
    exact = 8 + math.pi / 2
    # ezdxf's arcs as cubic Béziers (32 a turn): within 1e-9 × r of the arc.
    assert exact - 1e-4 * (12 + math.pi) <= p.area <= exact + 1e-8
    t = np.linspace(-np.pi / 2, np.pi / 2, 2000)
    assert _ring_error(p.vertices, np.c_[4 + np.cos(t), 1 + np.sin(t)]) <= 1e-4 * (1 + 1e-6) + 1e-8
    # An old-style POLYLINE too.
    doc = ezdxf.new()
    doc.modelspace().add_polyline2d([(0, 0), (3, 0), (3, 3)], close=True)
    doc.saveas(tmp_path / "tri.dxf")
    assert grasp2d.load_polygon(tmp_path / "tri.dxf").area == pytest.approx(4.5)


# --- holes and errors ---------------------------------------------------------------------


def test_holes_are_read_in_every_form(tmp_path):
    # The region's answers for every form: tests/test_holes.py.
    outer = [(0, 0), (10, 0), (10, 10), (0, 10)]
    inner = [(4, 4), (6, 4), (6, 6), (4, 6)]
    with_hole = ShapelyPolygon(outer, [inner])
    (tmp_path / "h.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        '<path fill-rule="evenodd" d="M 0 0 H 10 V 10 H 0 Z M 4 4 H 6 V 6 H 4 Z"/></svg>'
    )
    for polygon in (
        with_hole,
        with_hole.wkt,
        {"exterior": outer, "holes": [inner]},
        {"file": str(tmp_path / "h.svg")},
    ):
        a = grasp2d.polygon(polygon)
        assert a.area == 96 and len(a.holes) == 1
    # The same rings both wound one way under the non-zero rule fill the square (no hole),
    # as a renderer fills them.
    (tmp_path / "nz.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        '<path d="M 0 0 H 10 V 10 H 0 Z M 4 4 H 6 V 6 H 4 Z"/></svg>'
    )
    assert grasp2d.load_polygon(tmp_path / "nz.svg").area == 100
    # A second object beside the outline is not a hole: the largest part is the object, and
    # the answer says there were two.
    (tmp_path / "two.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 H 10 V 10 H 0 Z"/>'
        '<rect x="20" y="0" width="1" height="1"/></svg>'
    )
    a = grasp2d.polygon({"file": str(tmp_path / "two.svg")})
    assert a.area == 100 and a.source["parts"] == 2
    assert "2 disjoint parts" in a.source["warnings"][0]


def test_file_errors_name_the_field(tmp_path):
    cases = {
        "missing.svg": r"^polygon\.file: cannot read missing\.svg: no such file",
        "x.txt": r"^polygon\.file: x\.txt: unknown file type '\.txt'",
    }
    (tmp_path / "x.txt").write_text("")
    for name, pattern in cases.items():
        with pytest.raises(grasp2d.Grasp2dError, match=pattern):
            grasp2d.run(
                "polygon", json.dumps({"polygon": {"file": name}})
            ) if False else _polygon_io.read_file({"file": name}, "polygon", str(tmp_path))
    with pytest.raises(grasp2d.Grasp2dError, match=r"^\[1\]\.polygon\.file: cannot read"):
        grasp2d.run(
            "polygon", [{"polygon": [[0, 0], [1, 0], [0, 1]]}, {"polygon": {"file": "nope.dxf"}}]
        )
    with pytest.raises(
        grasp2d.Grasp2dError, match=r"^polygon\.tolerance: must be a positive number"
    ):
        grasp2d.polygon({"file": "a.svg", "tolerance": -1})
    (tmp_path / "bad.svg").write_text("<svg")
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon\.file: bad\.svg: "):
        grasp2d.polygon({"file": str(tmp_path / "bad.svg")})
    with pytest.raises(grasp2d.Grasp2dError, match=r"^polygon: is a LineString that is not closed"):
        grasp2d.polygon(LineString([(0, 0), (1, 0), (0, 1)]))


def test_a_missing_extra_is_named(monkeypatch, tmp_path):
    # SVG needs no extra (read in Rust); DXF needs ezdxf.
    (tmp_path / "a.svg").write_text(_svg([[0, 0], [1, 0], [0, 1]]))
    _dxf(tmp_path / "a.dxf", [[0, 0], [1, 0], [0, 1]])
    monkeypatch.setitem(sys.modules, "ezdxf", None)  # import fails
    assert grasp2d.polygon({"file": str(tmp_path / "a.svg")}).area == pytest.approx(0.5)
    with pytest.raises(
        grasp2d.Grasp2dError, match=r"^polygon\.file: reading DXF files needs .*grasp2d\[io\]"
    ):
        grasp2d.polygon({"file": str(tmp_path / "a.dxf")})


# --- the command line ---------------------------------------------------------------------


def _cli(*args: str, cwd: Path, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "grasp2d", *args],
        cwd=cwd,
        input=stdin,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def test_cli_polygon_with_a_file_relative_to_the_document(tmp_path):
    sub = tmp_path / "parts"
    sub.mkdir()
    (sub / "b.svg").write_text(_svg(OUTLINES["bracket"]))
    (sub / "doc.json").write_text(json.dumps({"polygon": {"file": "b.svg"}}))
    r = _cli("polygon", "parts/doc.json", "--plot", "edges.svg", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    a = json.loads(r.stdout)
    assert len(a["edges"]) == 6 and a["area"] == 900
    assert (tmp_path / "edges.svg").stat().st_size > 1000
    # From standard input, relative to the working directory.
    r = _cli("polygon", "-", cwd=sub, stdin='{"polygon": {"file": "b.svg"}}')
    assert r.returncode == 0 and json.loads(r.stdout) == a
    # Bad input: exit 2, one line naming the field, nothing on stdout, no plot.
    r = _cli(
        "polygon", "-", "--plot", "x.png", cwd=tmp_path, stdin='{"polygon": {"file": "no.dxf"}}'
    )
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("grasp2d: error: polygon.file: cannot read no.dxf")
    assert not (tmp_path / "x.png").exists()


def test_cli_fourth_finger_plot_with_points_and_wkt(tmp_path):
    v = OUTLINES["octagon"]
    ring = [*v, v[0]]
    doc = {
        "polygon": "POLYGON ((" + ", ".join(f"{x} {y}" for x, y in ring) + "))",
        "center_of_mass": [0, 0],
        "fingers": [{"point": [-1.4025, 0.1475]}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
        "fourth_edge": 5,
    }
    (tmp_path / "d.json").write_text(json.dumps(doc))
    r = _cli("fourth-finger", "d.json", "--plot", "f.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["fingers"][0]["edge"] == 0
    assert (tmp_path / "f.png").exists()


def test_plot_of_many_edges_numbers_a_subset(tmp_path):
    from grasp2d.plot.polygon import MAX_LABELS, label_step, polygon_figure

    t = np.linspace(0, 2 * np.pi, 250, endpoint=False)
    v = np.c_[np.cos(t) * (1 + 0.1 * np.cos(9 * t)), np.sin(t) * (1 + 0.1 * np.cos(9 * t))]
    a = grasp2d.polygon(v)
    fig = polygon_figure({}, a)
    labels = [x.get_text() for x in fig.axes[0].texts if x.get_text().isdigit()]
    assert len(labels) <= MAX_LABELS and labels[:2] == ["0", str(label_step(250))]
    fig.savefig(tmp_path / "many.svg")
