"""grasp2d.plot: the figures draw the computed quantities (not pixels), and save as PNG/SVG."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")  # no display; grasp2d.plot itself never touches pyplot

from matplotlib.figure import Figure

import grasp2d
from conftest import paper_problems, run_script
from grasp2d import plot

SAMPLES = 41
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
OCTAGON = grasp2d.paper_object().tolist()
GEOMETRIC = {
    "polygon": OCTAGON,
    "center_of_mass": [0, 0],
    "fingers": [{"edge": 0, "t": 0.5}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
    "fourth_edge": 5,
}
PAPER001 = {
    "mu": 0.3,
    "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278},
    ],
}


def solve(doc: dict, samples: int | None = SAMPLES) -> dict:
    if samples is not None:
        doc = {**doc, "samples": samples}
    return grasp2d.run("fourth-finger", doc).to_dict()


@pytest.fixture(scope="module")
def paper_answers() -> list:
    """(example, document, answer with profile and wrenches) of the five paper examples."""
    return [(ex, doc, solve(doc)) for ex, doc in paper_problems()]


def by_gid(ax, gid: str) -> list:
    return [line for line in ax.get_lines() if line.get_gid() == gid]


def assert_png(path: Path) -> None:
    data = path.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 1000, path


def assert_svg(path: Path) -> None:
    root = ET.parse(path).getroot()
    assert root.tag.endswith("svg") and len(root) > 0, path


def test_face_distances_mark_the_computed_optimum(paper_answers):
    for ex, _, answer in paper_answers:
        ax = plot.plot_face_distances(answer)
        (opt,) = by_gid(ax, "optimum")
        assert opt.get_xdata().tolist() == [answer["tau_opt"]], ex["name"]
        assert opt.get_ydata().tolist() == [answer["quality"]], ex["name"]
        profile = answer["profile"]
        faces = np.array(profile["faces"])
        tau_opt = answer["tau_opt"]
        # The curves are the solver's samples plus its values at the optimum.
        (q,) = by_gid(ax, "Q")
        x = q.get_xdata()
        sampled = x != tau_opt if tau_opt not in profile["tau"] else np.ones(len(x), bool)
        assert np.array_equal(x[sampled], profile["tau"]) and np.all(np.diff(x) >= 0)
        assert np.array_equal(q.get_ydata()[sampled], profile["quality"])
        assert q.get_ydata()[x == tau_opt][0] == answer["quality"]
        for k in range(3):
            (line,) = by_gid(ax, f"D{k + 1}")
            assert np.array_equal(line.get_xdata(), x)
            assert np.array_equal(line.get_ydata()[sampled], faces[:, k])
            assert line.get_ydata()[x == tau_opt][0] == answer["face_distances"][k]
        (d0,) = by_gid(ax, "D0")
        assert np.array_equal(d0.get_ydata()[sampled], faces[:, 3])
        # R4 ∩ R_fc4: the fc range clipped to the edge.
        (seg,) = by_gid(ax, "feasible")
        lo, hi = answer["fc_range"]
        lo = -math.inf if lo is None else lo
        hi = math.inf if hi is None else hi
        tau = profile["tau"]
        assert seg.get_xdata().tolist() == [max(lo, tau[0]), min(hi, tau[-1])]
        # The optimum lies on the sampled envelope's range and within the feasible range.
        assert seg.get_xdata()[0] <= answer["tau_opt"] <= seg.get_xdata()[1]
        labels = ax.get_legend_handles_labels()[1]
        assert any("optimum" in label for label in labels)


def test_face_distances_needs_the_profile(paper_answers):
    _, doc, _ = paper_answers[2]
    with pytest.raises(ValueError, match="samples"):
        plot.plot_face_distances(solve(doc, samples=None))


def test_infeasible_answer_draws_without_optimum():
    doc = {
        "fingers": [
            {"alpha": 0.0, "tau": 0.0},
            {"alpha": 0.1, "tau": 0.0},
            {"alpha": 0.2, "tau": 0},
        ],
        "fourth": {"alpha": 0.3, "tau_min": 0.0, "tau_max": 1.0},
    }
    answer = solve(doc)
    assert answer["tau_opt"] is None
    ax = plot.plot_face_distances(answer)
    assert by_gid(ax, "optimum") == []
    fig = plot.fourth_finger_figure(doc, answer)
    assert len(fig.axes) == 1
    with pytest.raises(ValueError, match="wrenches"):
        plot.plot_wrench_space(answer)


def test_wrench_space_ball_radius_is_q(paper_answers):
    for ex, _, answer in paper_answers:
        ax = plot.plot_wrench_space(answer)
        lines = by_gid(ax, "inscribed-ball")
        assert len(lines) == 3
        for line in lines:
            xyz = np.array(line.get_data_3d())
            assert np.allclose(np.linalg.norm(xyz, axis=0), answer["quality"]), ex["name"]
        # The tetrahedron's vertices are the answer's wrenches.
        edges = by_gid(ax, "P1-edge")
        assert len(edges) == 6
        ends = {tuple(p) for line in edges for p in np.array(line.get_data_3d()).T}
        assert ends == {tuple(w) for w in answer["wrenches"]}


def test_wrench_space_needs_a_3d_axes(paper_answers):
    ax = Figure().add_subplot()
    with pytest.raises(ValueError, match="3D"):
        plot.plot_wrench_space(paper_answers[0][2], ax)


def test_force_space_circle_and_internal_bounds(paper_answers):
    for ex, _, answer in paper_answers:
        ax = plot.plot_force_space(answer)
        (circle,) = by_gid(ax, "q_f-circle")
        r = np.hypot(circle.get_xdata(), circle.get_ydata())
        assert np.allclose(r, answer["q_f"]), ex["name"]
        (qc,) = by_gid(ax, "q-circle")
        assert np.allclose(np.hypot(qc.get_xdata(), qc.get_ydata()), answer["quality"])
        forces = np.array(answer["wrenches"])[:, :2]
        for b in answer["internal_bounds"]:
            i, j = b["fingers"]
            (diag,) = by_gid(ax, f"C{i}{j}")
            assert np.allclose(np.column_stack(diag.get_data()), forces[[i - 1, j - 1]])
            (dist,) = by_gid(ax, f"C{i}{j}-distance")
            x, y = dist.get_data()
            assert math.isclose(math.hypot(x[1], y[1]), b["value"], abs_tol=1e-9), ex["name"]
        labels = ax.get_legend_handles_labels()[1]
        assert f"Q_f = {plot._fmt(answer['q_f'])}" in labels


def test_tau_to_point_agrees_with_the_core():
    answer = solve(GEOMETRIC)
    p = plot.tau_to_point(OCTAGON, 5, answer["tau_opt"], center_of_mass=(0, 0))
    assert np.allclose(p, answer["point"], atol=1e-9)
    # Along an edge τ changes by exactly its length.
    for e in range(8):
        a, b = np.array(OCTAGON[e]), np.array(OCTAGON[(e + 1) % 8])
        ta, tb = plot.edge_torques(OCTAGON, e, (0, 0))
        assert math.isclose(abs(tb - ta), np.linalg.norm(b - a), rel_tol=1e-9)
    # The paper's edge table reproduces the torque ranges (docs/conventions.md):
    # L12 = [-0.647, 0.352].
    assert np.allclose(sorted(plot.edge_torques(OCTAGON, 0, (0, 0))), [-0.647, 0.352], atol=2e-3)
    # Clipped to the edge.
    assert np.allclose(plot.tau_to_point(OCTAGON, 0, 99.0, (0, 0)), OCTAGON[0]) or np.allclose(
        plot.tau_to_point(OCTAGON, 0, 99.0, (0, 0)), OCTAGON[1]
    )


def test_edge_labels_and_centroid():
    assert plot.edge_labels_for(OCTAGON) == ["L12", "L23", "L34", "L45", "L56", "L67", "L78", "L81"]
    square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    assert plot.edge_labels_for(square) == ["e0", "e1", "e2", "e3"]
    assert np.allclose(plot.centroid(square), [1, 1])
    assert np.allclose(plot.inward_normal(square, 0), [0, 1])  # counter-clockwise
    # Clockwise: edge 0 runs (0, 2) -> (2, 2), the top edge.
    assert np.allclose(plot.inward_normal(square[::-1], 0), [0, -1])
    ax = plot.plot_object(square, contacts=[(0, 0.5)], mu=0.5)
    texts = {t.get_text() for t in ax.texts}
    assert {"e0", "e1", "e2", "e3", "1", "CM"} <= texts
    (contact,) = by_gid(ax, "contact-1")
    assert np.allclose(np.ravel(contact.get_data()), [1, 0])


def test_fourth_finger_object_geometric():
    answer = solve(GEOMETRIC)
    ax = plot.plot_fourth_finger_object(
        OCTAGON, answer, fingers=GEOMETRIC["fingers"], center_of_mass=(0, 0)
    )
    (opt,) = by_gid(ax, "optimum-point")
    assert np.allclose(np.ravel(opt.get_data()), answer["point"])
    (seg,) = by_gid(ax, "feasible")
    ends = np.column_stack(seg.get_data())
    # The feasible segment is R4 ∩ R_fc4 of the answer, mapped onto the fourth edge.
    lo, hi = plot.feasible_range(answer, plot.edge_torques(OCTAGON, 5, (0, 0)))
    expect = np.array([plot.tau_to_point(OCTAGON, 5, t, (0, 0)) for t in (lo, hi)])
    assert np.allclose(ends, expect)
    for i, f in enumerate(GEOMETRIC["fingers"], start=1):
        (c,) = by_gid(ax, f"contact-{i}")
        a, b = np.array(OCTAGON[f["edge"]]), np.array(OCTAGON[(f["edge"] + 1) % 8])
        assert np.allclose(np.ravel(c.get_data()), a + f["t"] * (b - a))


def test_fourth_finger_object_wrench_level_on_the_paper_object(paper_answers):
    data = grasp2d._core.paper_examples()
    edges = data["edges"]
    for ex, _, answer in paper_answers:
        e4 = ex["fourth_edge"]
        rng = [edges[e4]["tau_min"], edges[e4]["tau_max"]]
        fingers = [
            {"edge": e, "tau": t} for e, t in zip(ex["finger_edges"], ex["tau"], strict=True)
        ]
        ax = plot.plot_fourth_finger_object(
            OCTAGON, answer, fingers=fingers, fourth_edge=e4, tau_range=rng, center_of_mass=(0, 0)
        )
        (opt,) = by_gid(ax, "optimum-point")
        expect = plot.tau_to_point(OCTAGON, e4, answer["tau_opt"], (0, 0), rng)
        assert np.allclose(np.ravel(opt.get_data()), expect), ex["name"]


@pytest.fixture(scope="module")
def regions_polygon() -> tuple:
    doc = {"polygon": OCTAGON, "center_of_mass": [0, 0], "mu": 0.3, "edges": [6, 5, 1]}
    return doc, grasp2d.run("regions", doc).to_dict()


def test_regions_on_the_object_are_the_answer_points(regions_polygon):
    doc, answer = regions_polygon
    best = answer["best"]
    ax = plot.plot_regions(OCTAGON, answer, edges=doc["edges"], center_of_mass=(0, 0), mu=0.3)
    for i, pts in enumerate(best["points"], start=1):
        (seg,) = by_gid(ax, f"region-{i}")
        assert np.allclose(np.column_stack(seg.get_data()), pts)


def test_regions_wrench_level_mapped_onto_edges():
    answer = grasp2d.run("regions", PAPER001).to_dict()
    best = answer["best"]
    ranges = [[c["tau_min"], c["tau_max"]] for c in PAPER001["contacts"]]
    ax = plot.plot_regions(
        OCTAGON, answer, edges=[6, 5, 1], center_of_mass=(0, 0), tau_ranges=ranges, mu=0.3
    )
    for i, (e, r) in enumerate(zip([6, 5, 1], best["regions"], strict=True), start=1):
        (seg,) = by_gid(ax, f"region-{i}")
        expect = [plot.tau_to_point(OCTAGON, e, t, (0, 0), ranges[i - 1]) for t in r]
        assert np.allclose(np.column_stack(seg.get_data()), expect)
    with pytest.raises(ValueError, match="edges"):
        plot.plot_regions(OCTAGON, answer)


def test_region_box_is_the_regions(regions_polygon):
    _, answer = regions_polygon
    r = np.array(answer["best"]["regions"])
    ax = plot.plot_region_box(answer, tau_ranges=r.tolist())
    lines = by_gid(ax, "region-box")
    assert len(lines) == 12
    pts = np.hstack([np.array(line.get_data_3d()) for line in lines])
    assert np.allclose(pts.min(axis=1), r[:, 0]) and np.allclose(pts.max(axis=1), r[:, 1])
    # Two contacts: a rectangle.
    two = {"best": {"grasp": ["1", "2"], "min_length": 0.5, "regions": [[0, 0.5], [1, 2]]}}
    ax = plot.plot_region_box(two)
    (rect,) = [p for p in ax.patches if p.get_gid() == "region-box"]
    assert (rect.get_x(), rect.get_y(), rect.get_width(), rect.get_height()) == (0, 1, 0.5, 1)
    # Other counts: one bar per contact.
    four = {"best": {"grasp": ["1", "2", "3", "4"], "min_length": 1, "regions": [[0, 1]] * 4}}
    ax = plot.plot_region_box(four)
    assert len([line for line in ax.get_lines() if line.get_gid().startswith("region-")]) == 4
    with pytest.raises(ValueError, match="no force-closure"):
        plot.plot_region_box({"best": None, "reason": "x", "grasps": []})


def test_primitive_wrenches_highlight_the_best_grasp():
    answer = grasp2d.run("regions", PAPER001).to_dict()
    ax = plot.plot_primitive_wrenches(answer, 0.3, contacts=PAPER001["contacts"])
    phi = math.atan(0.3)
    for i, c in enumerate(PAPER001["contacts"], start=1):
        for side, sign in (("r", -1), ("l", 1)):
            (line,) = by_gid(ax, f"primitive-{i}{side}")
            x, y = line.get_data()
            assert math.isclose(
                math.atan2(y[1], x[1]) % (2 * math.pi),
                (c["theta"] + sign * phi) % (2 * math.pi),
                abs_tol=1e-12,
            )
            assert (line.get_linestyle() == "-") == (f"{i}{side}" in answer["best"]["grasp"])


def test_figures_save_as_png_and_svg(tmp_path: Path, paper_answers, regions_polygon):
    # Every paper example is written as PNG and SVG by the report (test_report.py); here the
    # documents the report does not draw: geometric input, polygon regions, wrench-level
    # regions without an object, and a wrench-level fourth finger without an object.
    _, doc, answer = paper_answers[2]
    figures = {
        "wrench_level": plot.fourth_finger_figure(doc, answer),
        "geometric": plot.fourth_finger_figure(GEOMETRIC, solve(GEOMETRIC)),
        "regions_polygon": plot.regions_figure(*regions_polygon),
        "regions_paper": plot.regions_figure(PAPER001, grasp2d.run("regions", PAPER001)),
    }
    assert len(figures["wrench_level"].axes) == 3
    assert len(figures["geometric"].axes) == 4
    assert len(figures["regions_polygon"].axes) == 3
    assert len(figures["regions_paper"].axes) == 2
    for name, fig in figures.items():
        for ext, check in (("png", assert_png), ("svg", assert_svg)):
            path = tmp_path / f"{name}.{ext}"
            fig.savefig(path, dpi=40)
            check(path)


def test_save_plots_one_file_per_problem(tmp_path: Path):
    docs = [doc for _, doc in paper_problems()[:2]]
    paths = plot.save_plots("fourth-finger", json.dumps(docs), str(tmp_path / "ff.png"))
    assert [Path(p).name for p in paths] == ["ff-1.png", "ff-2.png"]
    for p in paths:
        assert_png(Path(p))
    (one,) = plot.save_plots("regions", PAPER001, str(tmp_path / "r.svg"))
    assert_svg(Path(one))
    with pytest.raises(grasp2d.Grasp2dError, match=r"^--plot: .*\.png or \.svg"):
        plot.save_plots("regions", PAPER001, str(tmp_path / "r.jpg"))
    with pytest.raises(grasp2d.Grasp2dError, match=r"^--plot: is not available for nope"):
        plot.save_plots("nope", {}, str(tmp_path / "c.png"))
    # check draws polygon documents only; nothing is written for a wrench-level one.
    with pytest.raises(grasp2d.Grasp2dError, match=r"^--plot: the check figure"):
        plot.save_plots("check", {"wrenches": [[1, 0, 0], [-1, 0, 0]]}, str(tmp_path / "c.png"))
    assert not (tmp_path / "c.png").exists()


# --- the command line: --plot and the demo's report ---------------------------------------


def test_cli_plot_writes_the_figure_and_prints_the_answer(tmp_path: Path):
    doc = tmp_path / "geo.json"
    doc.write_text(json.dumps(GEOMETRIC))
    r = run_script("fourth-finger", str(doc), "--plot", str(tmp_path / "geo.png"))
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == solve(GEOMETRIC, samples=None)  # the answer, no profile
    assert_png(tmp_path / "geo.png")
    doc = tmp_path / "regions.json"
    doc.write_text(json.dumps([PAPER001, PAPER001]))
    r = run_script("regions", str(doc), "--plot", str(tmp_path / "r.svg"))
    assert r.returncode == 0, r.stderr
    assert len(json.loads(r.stdout)) == 2
    for k in (1, 2):
        assert_svg(tmp_path / f"r-{k}.svg")
    assert not (tmp_path / "r.svg").exists()


def test_cli_plot_errors_are_bad_input(tmp_path: Path):
    doc = tmp_path / "regions.json"
    doc.write_text(json.dumps(PAPER001))
    for path in (tmp_path / "r.jpg", tmp_path / "missing" / "r.png"):
        r = run_script("regions", str(doc), "--plot", str(path))
        assert r.returncode == 2 and r.stdout == b"", r.stderr
        assert r.stderr.decode().startswith("grasp2d: error: --plot"), r.stderr
        assert len(r.stderr.decode().splitlines()) == 1
