"""``_core.Polygon`` and ``_core.signed_area`` (issue 25, item 4) against formulas written
here: the shoelace in exact fractions, and even-odd ray casting in exact fractions, on random
star-shaped rings (with holes) and degenerate ones (points on vertices and edges, collinear
and self-crossing rings, a closing repeat). Fixed seeds."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import grasp2d
from grasp2d import Grasp2dError, _core


def shoelace(ring: np.ndarray) -> Fraction:
    """The signed area, exactly (every float is a fraction)."""
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in ring]
    n = len(pts)
    twice = sum(
        (pts[i][0] * pts[(i + 1) % n][1] - pts[(i + 1) % n][0] * pts[i][1] for i in range(n)),
        Fraction(0),
    )
    return twice / 2


def ray_cast(ring: np.ndarray, p: np.ndarray) -> int:
    """1 inside, 0 on the ring, -1 outside, by even-odd ray casting to +x, exactly."""
    px, py = Fraction(float(p[0])), Fraction(float(p[1]))
    pts = [(Fraction(float(x)), Fraction(float(y))) for x, y in ring]
    inside = False
    for i in range(len(pts)):
        (ax, ay), (bx, by) = pts[i], pts[(i + 1) % len(pts)]
        cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
        if cross == 0 and min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by):
            return 0
        if (ay > py) != (by > py):
            x = ax + (py - ay) * (bx - ax) / (by - ay)
            if px < x:
                inside = not inside
    return 1 if inside else -1


def region(exterior: np.ndarray, holes: list[np.ndarray], p: np.ndarray) -> int:
    at = ray_cast(exterior, p)
    if at != 1:
        return at
    for h in holes:
        a = ray_cast(h, p)
        if a != -1:
            return -1 if a == 1 else 0
    return 1


def star(rng: np.random.Generator, n: int, center: tuple, rmin: float, rmax: float) -> np.ndarray:
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    radii = rng.uniform(rmin, rmax, n)
    return np.column_stack([center[0] + radii * np.cos(angles), center[1] + radii * np.sin(angles)])


def probes(rng: np.random.Generator, rings: list[np.ndarray], m: int) -> np.ndarray:
    """Random points, the rings' vertices and points exactly on their axis-parallel edges."""
    pts = [rng.uniform(-4, 4, (m, 2))]
    for r in rings:
        pts.append(r)
        pts.append((r + np.roll(r, -1, axis=0)) / 2)  # near an edge (on it when exact)
    return np.vstack(pts)


@pytest.mark.parametrize("seed", range(6))
def test_area_and_locate_against_exact_formulas(seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(15):
        exterior = star(rng, int(rng.integers(3, 14)), (0.0, 0.0), 2.0, 3.5)
        if rng.random() < 0.5:
            exterior = exterior[::-1].copy()
        holes = [star(rng, int(rng.integers(3, 7)), (0.0, 0.0), 0.3, 1.0)] if seed % 2 else []
        try:
            p = _core.Polygon(exterior, holes)
        except Grasp2dError:
            continue  # a random ring the core refuses (a hole too close, a collinear vertex)
        want = abs(shoelace(exterior)) - sum(abs(shoelace(h)) for h in holes)
        assert p.area == pytest.approx(float(want), rel=1e-12, abs=1e-12)
        assert p.counter_clockwise == (shoelace(exterior) > 0)
        pts = probes(rng, [exterior, *holes], 60)
        got = p.locate(pts)
        assert got.dtype == np.int8
        assert got.tolist() == [region(exterior, holes, q) for q in pts]
        assert p.contains(pts).tolist() == [g == 1 for g in got.tolist()]


def test_locate_on_an_axis_aligned_ring_with_a_hole():
    outer = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]])
    hole = np.array([[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]])
    p = _core.Polygon(outer, [hole])
    pts = np.array(
        [
            [0.5, 0.5],
            [2.0, 2.0],
            [1.0, 2.0],
            [0.0, 0.0],
            [4.0, 2.0],
            [2.0, 4.0],
            [5.0, 2.0],
            [2.0, -1e-300],
            [0.5, 4.0],
            [3.5, 3.5],
            [1.0, 1.0],
            [-0.0, 2.0],
        ]
    )
    assert p.locate(pts).tolist() == [region(outer, [hole], q) for q in pts]
    assert p.locate(pts).tolist() == [1, -1, 0, 0, 0, 0, -1, -1, 0, 1, 0, 0]
    assert p.area == 12.0
    assert p.center_of_mass.tolist() == [2.0, 2.0]


@pytest.mark.parametrize("seed", range(3))
def test_signed_area_of_any_ring_is_the_exact_shoelace_rounded(seed: int):
    rng = np.random.default_rng(100 + seed)
    rings = [
        np.zeros((0, 2)),
        np.array([[1.0, 2.0]]),
        np.array([[0.0, 0.0], [1.0, 1.0]]),
        np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]),  # collinear
        np.array([[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),  # a bow tie
        np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 0.0]]),  # a closing repeat
    ]
    rings += [rng.uniform(-1e3, 1e3, (int(rng.integers(3, 40)), 2)) for _ in range(30)]
    rings += [1e8 + rng.uniform(0, 1, (5, 2)) for _ in range(10)]  # far from the origin
    for r in rings:
        want = shoelace(r) if len(r) >= 3 else Fraction(0)
        got = _core.signed_area(np.ascontiguousarray(r))
        scale = float(max(np.ptp(r, axis=0).max(), 1.0) ** 2) if len(r) else 1.0
        assert abs(Fraction(got) - want) <= Fraction(1e-12) * Fraction(scale) * len(r), r


def test_simplify_is_the_documents_simplify():
    rng = np.random.default_rng(3)
    angles = np.linspace(0, 2 * math.pi, 120, endpoint=False)
    radius = 2.0 + 0.05 * rng.standard_normal(120)
    ring = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])
    hole = 0.5 * ring[::-1] + 0.01 * rng.standard_normal((120, 2))
    for tol in (0.0, 0.02, 0.1, 0.3):
        mine = _core.Polygon(ring, [hole]).simplify(tol)
        doc = grasp2d.polygon({"exterior": ring, "holes": [hole]}, simplify=tol)
        assert mine.exterior.tolist() == doc.polygon
        assert [h.tolist() for h in mine.holes] == doc.holes
        assert mine.area == doc.area
    with pytest.raises(Grasp2dError, match=r"^simplify: "):
        _core.Polygon(ring).simplify(-1.0)
    with pytest.raises(Grasp2dError, match=r"^simplify: "):
        _core.Polygon(ring).simplify(100.0)


def test_bad_input_names_the_argument():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    with pytest.raises(Grasp2dError, match=r"^points\[1, 0\]: must be finite"):
        _core.Polygon(square).locate(np.array([[0.5, 0.5], [math.nan, 0.0]]))
    with pytest.raises(Grasp2dError, match=r"^points: must have shape"):
        _core.Polygon(square).contains(np.zeros((3, 3)))
    with pytest.raises(Grasp2dError, match=r"^polygon\[2\]"):
        _core.Polygon(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]))
    with pytest.raises(Grasp2dError, match=r"^ring\[1\]\[0\]: "):
        _core.signed_area(np.array([[0.0, 0.0], [math.inf, 0.0], [0.0, 1.0]]))


@pytest.mark.parametrize(
    "form",
    [
        [[0, 0], [2, 0], [4, 0], [4, 3], [0, 3], [0, 0]],
        np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]]),
        "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))",
        {"type": "Polygon", "coordinates": [[[0, 0], [3, 0], [0, 3], [0, 0]]]},
        {"exterior": [[0, 0], [4, 0], [4, 4], [0, 4]], "holes": [[[1, 1], [2, 1], [2, 2]]]},
    ],
)
def test_from_document_is_the_polygon_command_s_polygon(form):
    doc = {"polygon": form, "center_of_mass": [1.0, 1.5]}
    p = _core.Polygon.from_document(doc)
    assert p is not NotImplemented
    answer = grasp2d.polygon(form, center_of_mass=[1.0, 1.5])
    assert p.exterior.tolist() == answer.polygon
    assert [h.tolist() for h in p.holes] == answer.holes
    assert (p.area, p.center_of_mass.tolist(), p.auto_lambda) == (
        answer.area,
        answer.center_of_mass,
        answer["lambda"],
    )


def test_from_document_refuses_as_the_polygon_command():
    docs: list[dict] = [{"polygon": [[0, 0], [1, 0]]}, {"polygon": "POLYGON (("}, {"polygn": []}]
    for doc in docs:
        with pytest.raises(Grasp2dError) as mine:
            _core.Polygon.from_document(doc)
        with pytest.raises(Grasp2dError) as theirs:
            grasp2d.run("polygon", doc)
        assert str(mine.value) == str(theirs.value)
    assert _core.Polygon.from_document({"polygon": {"file": "part.svg"}}) is NotImplemented
