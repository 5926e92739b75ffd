"""Round fingertips (issue 22, item 3): ``"finger": {"radius": r}`` in synthesize and check.

A disc of radius r reaches a contact when, coming from outside along the contact's normal,
it meets the object nowhere else. The check here is shapely's, independent of the core: the
region the disc sweeps (a buffered ray from its centre c = p + r·n) must not overlap the
object's interior, shrunk by 2 % for the tangency at p. On DejaVu glyphs (matplotlib's
TextPath) and a slot drawn here."""

from __future__ import annotations

import json

import numpy as np
import pytest
from matplotlib.font_manager import FontProperties
from matplotlib.textpath import TextPath
from shapely.geometry import LineString, Point
from shapely.geometry import Polygon as ShapelyPolygon

import grasp2d
from conftest import run_script

SLOT = [[0, 0], [10, 0], [10, 10], [6, 10], [6, 2], [4, 2], [4, 10], [0, 10]]


def glyph(ch: str) -> list:
    """The largest ring of the glyph's outline (1 unit tall), as a vertex list."""
    path = TextPath((0, 0), ch, size=1, prop=FontProperties(family="DejaVu Sans"))
    rings = [np.asarray(r, dtype=float)[:-1] for r in path.to_polygons()]
    ring = max(rings, key=lambda r: ShapelyPolygon(r).area)
    return grasp2d.polygon(ring.tolist(), simplify=1e-3).polygon


def sweep_is_free(vertices: list, contact: dict, normal: np.ndarray, r: float) -> bool:
    shape = ShapelyPolygon(vertices)
    p = np.asarray(contact["point"], dtype=float)
    c = p + r * normal
    far = c + 10.0 * normal * (1.0 + max(np.ptp(np.asarray(vertices), axis=0)))
    swept = LineString([c, far]).buffer(0.98 * r).union(Point(c).buffer(0.98 * r))
    return swept.intersection(shape).area <= 1e-9 * shape.area


def outward(vertices: list, edge: int) -> np.ndarray:
    v = np.asarray(vertices, dtype=float)
    a, b = v[edge], v[(edge + 1) % len(v)]
    d = (b - a) / np.linalg.norm(b - a)
    ccw = ShapelyPolygon(v).exterior.is_ccw
    # The material is on the left of a counter-clockwise ring: outward is to the right.
    return np.array([d[1], -d[0]]) if ccw else np.array([-d[1], d[0]])


# Glyphs whose best point-finger grasp puts a finger where a disc of radius 0.06 cannot go.
@pytest.mark.parametrize("ch", ["G", "&", "k", "3"])
def test_every_contact_of_a_synthesis_is_reached_by_the_disc(ch: str):
    vertices = glyph(ch)
    r = 0.06
    point = grasp2d.synthesize(vertices, fingers=3, mu=0.4)
    assert not all(
        sweep_is_free(vertices, c, outward(vertices, c["edge"]), r) for c in point.contacts
    )
    disc = grasp2d.synthesize(vertices, fingers=3, mu=0.4, finger={"radius": r})
    assert disc.certified
    for c in disc.contacts:
        assert c["reachable"]
        assert sweep_is_free(vertices, c, outward(vertices, c["edge"]), r), (ch, c)
    # Fewer contacts to choose from: never better than the point fingers' certified bound.
    assert disc.quality <= point.upper_bound * (1 + 1e-9)


def test_a_disc_wider_than_a_slot_does_not_reach_its_floor():
    floor = [{"edge": 4, "t": 0.5}, {"edge": 0, "t": 0.5}]
    thin = grasp2d.check(polygon=SLOT, contacts=floor, mu=0.3, finger={"radius": 0.9})
    wide = grasp2d.check(polygon=SLOT, contacts=floor, mu=0.3, finger={"radius": 1.1})
    assert [c["reachable"] for c in thin.contacts] == [True, True]
    assert [c["reachable"] for c in wide.contacts] == [False, True]
    # The verdict itself is the grasp's, whoever reaches it.
    assert thin.quality == wide.quality


def test_the_flag_is_the_documents_field(tmp_path):
    doc = tmp_path / "slot.json"
    doc.write_text(json.dumps({"polygon": SLOT, "fingers": 3, "mu": 0.3}))
    by_flag = run_script("synthesize", str(doc), "--finger-radius", "1.1")
    doc.write_text(
        json.dumps({"polygon": SLOT, "fingers": 3, "mu": 0.3, "finger": {"radius": 1.1}})
    )
    by_field = run_script("synthesize", str(doc))
    assert by_flag.returncode == 0 and by_field.returncode == 0, by_flag.stderr
    a, b = json.loads(by_flag.stdout), json.loads(by_field.stdout)
    assert a["contacts"] == b["contacts"] and a["quality"] == b["quality"]


@pytest.mark.parametrize(
    ("extra", "field"),
    [
        ({"finger": {"radius": -1}}, "finger.radius"),
        ({"finger": {"radius": "big"}}, "finger.radius"),
        ({"finger": {"radius": 1, "length": 2}}, "finger.length"),
        ({"finger": 2}, "finger"),
        ({"finger": {"radius": 1}, "objective": "regions"}, "finger"),
        (
            {"finger": {"radius": 1}, "gripper": {"type": "parallel-jaw", "max_opening": 20}},
            "finger",
        ),
    ],
)
def test_bad_fingers_are_refused_by_name(tmp_path, extra: dict, field: str):
    doc = tmp_path / "bad.json"
    doc.write_text(json.dumps({"polygon": SLOT, "fingers": 2, "mu": 0.3, **extra}))
    r = run_script("synthesize", str(doc))
    err = r.stderr.decode()
    assert r.returncode == 2 and r.stdout == b"", err
    assert err.startswith(f"grasp2d: error: {field}: ") and err.count("\n") == 1, err


def test_the_figure_draws_each_fingertip_touching_its_contact(tmp_path):
    from matplotlib.patches import Circle

    from grasp2d.plot import synthesis_figure

    vertices, finger = glyph("k"), {"radius": 0.06}
    doc = {"polygon": vertices, "fingers": 3, "mu": 0.4, "finger": finger}
    answer = grasp2d.synthesize(vertices, fingers=3, mu=0.4, finger=finger)
    fig = synthesis_figure(doc, answer)
    discs = [p for p in fig.axes[0].patches if isinstance(p, Circle)]
    assert len(discs) == 3
    for disc, c in zip(discs, answer.contacts, strict=True):
        # Each disc touches its contact: its centre is one radius from the point.
        gap = np.hypot(*(np.asarray(disc.center) - np.asarray(c["point"])))
        assert abs(gap - 0.06) < 1e-12 and disc.radius == 0.06
    fig.savefig(tmp_path / "k.png")


# The slot block resting on a table: the line y = 0 under it, wider than the block.
TABLE = [[[-5.0, 0.0], [15.0, 0.0]]]


def test_a_table_under_the_object_blocks_the_fingers_from_below():
    bottom = [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}]
    for finger in (None, {"radius": 0.5}):
        a = grasp2d.check(polygon=SLOT, contacts=bottom, mu=0.3, finger=finger, obstacles=TABLE)
        assert [c["reachable"] for c in a.contacts] == [False, True]
        free = grasp2d.check(polygon=SLOT, contacts=bottom, mu=0.3, finger=finger)
        assert [c["reachable"] for c in free.contacts] == [True, True]


def test_a_synthesis_among_obstacles_keeps_its_fingers_off_them():
    # A wall against the block's right side (edge 1), which the free optimum uses.
    wall = [[[10.0, -5.0], [10.0, 15.0]]]
    plain = grasp2d.synthesize(SLOT, fingers=3, mu=0.3)
    assert any(c["edge"] == 1 for c in plain.contacts)
    for finger in (None, {"radius": 0.5}):
        a = grasp2d.synthesize(SLOT, fingers=3, mu=0.3, finger=finger, obstacles=wall)
        assert a.certified and a.quality > 0
        assert all(c["edge"] != 1 and c["reachable"] for c in a.contacts), a.contacts
        assert a.quality <= plain.upper_bound * (1 + 1e-9)
    # With the table too no finger pushes from the right or from below: no force closure,
    # an answer with its reason.
    boxed = grasp2d.synthesize(SLOT, fingers=3, mu=0.3, obstacles=wall + TABLE)
    assert boxed.quality == 0 and boxed.contacts == [] and "span" in boxed.reason
