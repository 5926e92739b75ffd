"""Issue 10, holes in the figures of fourth-finger, regions, check and synthesize: the region
is drawn with its holes blank, every ring's edges numbered, and the contacts, forces and regions
on hole edges where the answer puts them, each force pointing into the material (checked with
shapely, independently of the core's normals); small holes keep their edge numbers apart."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.patches import Polygon as MplPolygon
from matplotlib.text import Annotation
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon as ShapelyPolygon

import grasp2d
from conftest import run_script
from grasp2d import plot
from grasp2d.plot.check import check_figure, plot_check
from grasp2d.plot.polygon import polygon_figure

# A square plate with a square hole (edges 0-3 the exterior, 4-7 the hole).
PLATE: dict[str, Any] = {
    "exterior": [[-2, -2], [2, -2], [2, 2], [-2, 2]],
    "holes": [[[-1, -1], [1, -1], [1, 1], [-1, 1]]],
}
# A plate with two holes: a rectangle (edges 4-7) and a small triangle (edges 8-10).
TWO_HOLES: dict[str, Any] = {
    "exterior": [[0, 0], [6, 0], [6, 4], [0, 4]],
    "holes": [[[1, 1], [1, 3], [2.5, 3], [2.5, 1]], [[4, 1], [5, 1], [4.5, 2.2]]],
}
INTERNAL: dict[str, Any] = {  # four fingers inside the hole, pushing outward
    "polygon": PLATE,
    "mu": 0.2,
    "contacts": [{"point": [-0.5, -1]}, {"point": [1, 0.5]}, {"point": [0.5, 1]},
                 {"point": [-1, -0.5]}],
}


def solve(command: str, doc: dict) -> dict:
    answer = grasp2d.run(command, doc)
    assert isinstance(answer, grasp2d.Answer)
    return answer.to_dict()


def region(polygon: dict) -> ShapelyPolygon:
    return ShapelyPolygon(polygon["exterior"], polygon["holes"])


def arrows(ax) -> list[Annotation]:
    """The contact arrows: annotations without text, with an arrow."""
    return [t for t in ax.texts if isinstance(t, Annotation) and t.arrow_patch and not t.get_text()]


def assert_forces_into_the_material(ax, polygon: dict, points: list) -> None:
    """Each arrow ends at a contact point and starts outside the material (in the hole or
    beyond the exterior); a step from the point along the arrow enters the material."""
    shape = region(polygon)
    ends = []
    for a in arrows(ax):
        p, start = np.asarray(a.xy, float), np.asarray(a.xyann, float)
        f = (p - start) / np.linalg.norm(p - start)
        assert not shape.contains(ShapelyPoint(start)), (start, p)
        assert shape.contains(ShapelyPoint(p + 1e-3 * f)), (start, p)
        assert not shape.contains(ShapelyPoint(p - 1e-3 * f)), (start, p)
        ends.append(p)
    for q in points:
        assert min(np.linalg.norm(np.asarray(q) - e) for e in ends) < 1e-12, q


def pixel_reader(fig):
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    rgba = np.asarray(canvas.buffer_rgba())

    def pixel(ax, x: float, y: float) -> tuple:
        px, py = ax.transData.transform((x, y))
        return tuple(int(c) for c in rgba[int(rgba.shape[0] - py), int(px), :3])

    return pixel


def object_axes(fig):
    return next(ax for ax in fig.axes if any(p.get_gid() == "object" for p in ax.patches))


def test_fourth_finger_figure_of_an_internal_grasp(tmp_path: Path):
    doc = {"polygon": PLATE, "fingers": INTERNAL["contacts"][:3], "fourth_edge": 7}
    paths = plot.save_plots("fourth-finger", doc, str(tmp_path / "ff.png"))
    assert paths == [str(tmp_path / "ff.png")]
    answer = grasp2d.fourth_finger(**{k: v for k, v in doc.items() if k != "fourth_edge"},
                                   fourth_edge=7).to_dict()
    problem = plot._files._plain_problem("fourth-finger", doc, answer)
    assert problem["polygon"]["holes"] and [f["edge"] for f in problem["fingers"]] == [4, 5, 6]
    fig = plot.fourth_finger_figure(problem, answer)
    ax = object_axes(fig)
    points = [f["point"] for f in answer["fingers"]] + [answer["point"]]
    assert_forces_into_the_material(ax, PLATE, points)
    # The feasible segment lies on edge 7, the hole's left side x = -1.
    seg = next(line for line in ax.get_lines() if line.get_gid() == "feasible").get_xydata()
    assert np.allclose(seg[:, 0], -1.0) and (np.abs(seg[:, 1]) <= 1 + 1e-12).all()
    labels = {t.get_text() for t in ax.texts}
    assert {f"e{i}" for i in range(8)} <= labels
    pixel = pixel_reader(fig)
    assert pixel(ax, 0.2, -0.6) == pixel(ax, -2.5, 0) == (255, 255, 255)  # the hole, outside
    assert pixel(ax, 1.5, -1.5) != (255, 255, 255)  # the material


def test_check_figure_of_an_internal_grasp(tmp_path: Path):
    answer = solve("check", INTERNAL)
    assert answer["force_closure"]
    fig = check_figure(INTERNAL, answer)
    ax = fig.axes[0]
    assert ax.get_title().startswith("force closure: Q")
    assert_forces_into_the_material(ax, PLATE, [c["point"] for c in answer["contacts"]])
    # Friction cones (μ 0.2): one per contact, in the material.
    cones = [p for p in ax.patches if isinstance(p, MplPolygon)]
    assert len(cones) == 4
    shape = region(PLATE)
    for cone in cones:
        tip, *ends = cone.get_xy()[:3]
        assert all(shape.contains(ShapelyPoint(tip + 0.9 * (e - tip))) for e in ends)
    fig.savefig(tmp_path / "check.png")
    # A grasp that is not force closure says so; an answer without contacts is refused.
    two = {**INTERNAL, "contacts": INTERNAL["contacts"][:2], "mu": 0}
    fig = check_figure(two, solve("check", two))
    assert fig.axes[0].get_title().startswith("not force closure")
    with pytest.raises(ValueError, match=r"^contacts: "):
        plot_check(PLATE, {"force_closure": False})


def test_check_figure_refuses_a_wrench_level_document():
    doc = {"wrenches": [[1, 0, 0], [0, 1, 0], [-1, -1, 0]]}
    with pytest.raises(grasp2d.Grasp2dError, match=r"^--plot: the check figure draws a grasp"):
        check_figure(doc, solve("check", doc))


def test_regions_on_hole_edges_are_the_answer_points(tmp_path: Path):
    doc = {"polygon": PLATE, "edges": [4, 5, 6], "mu": 0.4}
    answer = solve("regions", doc)
    problem = plot._files._plain_problem("regions", doc, answer)
    fig = plot.regions_figure(problem, answer)
    ax = object_axes(fig)
    shape = region(PLATE)
    hole = ShapelyPolygon(PLATE["holes"][0]).exterior
    for i, seg in enumerate(answer["best"]["points"]):
        line = next(x for x in ax.get_lines() if x.get_gid() == f"region-{i + 1}")
        assert np.allclose(line.get_xydata(), seg, rtol=0, atol=1e-12)
        assert all(hole.distance(ShapelyPoint(p)) < 1e-12 for p in seg)
    mids = [0.5 * (np.asarray(s[0]) + np.asarray(s[1])) for s in answer["best"]["points"]]
    assert_forces_into_the_material(ax, PLATE, mids)
    assert shape.area == pytest.approx(12.0)
    fig.savefig(tmp_path / "regions.png")


def test_synthesize_figure_of_a_plate_with_two_holes(tmp_path: Path):
    doc = {"polygon": TWO_HOLES, "fingers": 3, "mu": 0.5, "time_limit": 20}
    paths = plot.save_plots("synthesize", doc, str(tmp_path / "s.svg"))
    assert Path(paths[0]).read_text().lstrip().startswith("<?xml")
    answer = solve("synthesize", doc)
    problem = plot._files._plain_problem("synthesize", doc, answer)
    fig = plot.synthesis_figure(problem, answer)
    ax = object_axes(fig)
    assert_forces_into_the_material(ax, TWO_HOLES, [c["point"] for c in answer["contacts"]])
    assert {f"e{i}" for i in range(11)} <= {t.get_text() for t in ax.texts}
    pixel = pixel_reader(fig)
    assert pixel(ax, 1.75, 2) == pixel(ax, 4.5, 1.4) == (255, 255, 255)  # both holes blank
    assert pixel(ax, 3.3, 3.5) != (255, 255, 255)


def _label_boxes(fig, ax, names: set[str]) -> list:
    renderer = FigureCanvasAgg(fig).get_renderer()
    return [t.get_window_extent(renderer) for t in ax.texts if t.get_text() in names]


@pytest.mark.parametrize("scale", [1.0, 0.3, 0.05])
def test_the_numbers_of_a_small_hole_do_not_overlap(scale: float):
    """The polygon figure and the object of the other figures: a triangle hole shrunk to
    `scale` keeps its three edge numbers apart (they overlapped when placed inside it)."""
    tri = np.array([[4, 1], [5, 1], [4.5, 2.2]])
    tri = tri.mean(axis=0) + scale * (tri - tri.mean(axis=0))
    polygon = {"exterior": TWO_HOLES["exterior"], "holes": [TWO_HOLES["holes"][0], tri.tolist()]}
    fig = polygon_figure({}, grasp2d.polygon(polygon))
    boxes = _label_boxes(fig, fig.axes[0], {"8", "9", "10"})
    assert len(boxes) == 3
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :])
    ax = plot.plot_object(polygon)
    boxes = _label_boxes(ax.figure, ax, {"e8", "e9", "e10"})
    assert len(boxes) == 3
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :])


def test_helpers_take_holes():
    """centroid, inward_normal, edge_torques and tau_to_point number the hole's edges after
    the exterior's, as the documents do."""
    assert np.allclose(plot.centroid(PLATE), [0, 0])
    assert np.allclose(plot.inward_normal(PLATE, 4), [0, -1], atol=1e-15)  # hole bottom
    assert plot.edge_labels_for(PLATE) == [f"e{i}" for i in range(8)]
    ta, tb = plot.edge_torques(PLATE, 4)
    assert abs(tb - ta) == pytest.approx(2.0)
    p = plot.tau_to_point(PLATE, 4, 0.5 * (ta + tb))
    assert np.allclose(p, [0, -1], atol=1e-12)
    clean = grasp2d.load_polygon(PLATE)
    assert np.allclose(plot.centroid(clean), [0, 0])
    with pytest.raises(ValueError, match=r"^edge: 8 is not an edge of a polygon with 8 edges"):
        plot.inward_normal(PLATE, 8)
    with pytest.raises(ValueError, match=r"^polygon\.holes\[0\]: must be an \(n, 2\) array"):
        plot.plot_object({"exterior": PLATE["exterior"], "holes": [[[0, 0], [0.5, 0]]]})


def test_cli_plots_holes_and_prints_the_answer(tmp_path: Path):
    for command, doc in [
        ("check", INTERNAL),
        ("fourth-finger", {"polygon": PLATE, "fingers": INTERNAL["contacts"][:3],
                           "fourth_edge": 7}),
        ("regions", {"polygon": PLATE, "edges": [4, 5, 6], "mu": 0.4}),
    ]:
        path = tmp_path / f"{command}.json"
        path.write_text(json.dumps(doc))
        r = run_script(command, str(path), "--plot", str(tmp_path / f"{command}.png"))
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout) == solve(command, doc)
        assert (tmp_path / f"{command}.png").read_bytes().startswith(b"\x89PNG")
    # A hole that crosses the exterior: the document's error, exit 2, no file.
    bad = {**INTERNAL, "polygon": {"exterior": PLATE["exterior"],
                                   "holes": [[[1, 1], [3, 1], [3, 1.5]]]}}
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    r = run_script("check", str(tmp_path / "bad.json"), "--plot", str(tmp_path / "bad.png"))
    assert r.returncode == 2 and r.stdout == b""
    assert r.stderr.decode().startswith("grasp2d: error: polygon.holes[0]: crosses or touches")
    assert not (tmp_path / "bad.png").exists()
    wrench = tmp_path / "w.json"
    wrench.write_text(json.dumps({"wrenches": [[1, 0, 0], [0, 1, 0], [-1, -1, 0]]}))
    r = run_script("check", str(wrench), "--plot", str(tmp_path / "w.png"))
    assert r.returncode == 2 and r.stdout == b"" and not (tmp_path / "w.png").exists()
    assert r.stderr.decode().startswith("grasp2d: error: --plot: the check figure")


def test_a_finger_in_a_small_hole_starts_inside_it():
    """The arrow of a contact on a small hole's edge is shortened to start inside the hole;
    its friction cone keeps its size, in the material."""
    tri = np.array([[4, 1], [5, 1], [4.5, 2.2]])
    tri = tri.mean(axis=0) + 0.3 * (tri - tri.mean(axis=0))
    polygon = {"exterior": TWO_HOLES["exterior"], "holes": [TWO_HOLES["holes"][0], tri.tolist()]}
    contacts: list[dict[str, Any]] = [
        {"edge": 9, "t": 0.5},
        {"edge": 8, "t": 0.2},
        {"edge": 5, "t": 0.3},
    ]
    ax = plot.plot_object(polygon, contacts=contacts, mu=0.3)
    geo = grasp2d.load_polygon(polygon)
    points = []
    for c in contacts:
        e = geo.edges[int(c["edge"])]
        a, b = np.asarray(e["from"], float), np.asarray(e["to"], float)
        points.append(a + float(c["t"]) * (b - a))
    assert_forces_into_the_material(ax, polygon, points)
    hole = ShapelyPolygon(tri)
    starts = [np.asarray(a.xyann) for a in arrows(ax)]
    assert hole.contains(ShapelyPoint(starts[0])) and hole.contains(ShapelyPoint(starts[1]))
    sides = [np.ptp(p.get_xy()[:3], axis=0).max() for p in ax.patches if isinstance(p, MplPolygon)]
    assert min(sides) > 0.1 * 6  # the cones are not shrunk with the arrows
