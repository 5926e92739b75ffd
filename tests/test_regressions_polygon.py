"""Regressions of polygons far from the origin (issue 8, item 3), through the console script.

Moving a polygon by s rounds its coordinates to ~2.2e-16·|s|; for the octagon (size ~3.4)
moved by 5e8 that is ~1e-7 of its size, so the answers agree to 1e-5 with a wide margin.
"""

from __future__ import annotations

import json

import pytest

from conftest import run_script

OCTAGON = [
    [-1.403, -0.352],
    [-1.402, 0.647],
    [-0.276, 0.975],
    [0.296, 2.247],
    [0.797, 1.447],
    [0.295, 0.148],
    [2.195, -1.154],
    [-0.604, -1.151],
]


def octagon_document(shift: float, center_of_mass: bool) -> dict:
    doc = {
        "polygon": [[x + shift, y + shift] for x, y in OCTAGON],
        "fingers": [{"edge": 0, "t": 0.5}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
        "fourth_edge": 5,
        "lambda": 1,  # the values below are the papers' metric
    }
    if center_of_mass:
        doc["center_of_mass"] = [shift, shift]
    return doc


def fourth_finger(tmp_path, doc: dict) -> dict:
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(doc))
    r = run_script("fourth-finger", str(path))
    assert r.returncode == 0, r.stderr.decode()
    assert r.stderr == b""
    return json.loads(r.stdout)


@pytest.mark.parametrize("center_of_mass", [False, True])
def test_shifted_octagon_fourth_finger(tmp_path, center_of_mass):
    # The default centre of mass gave Q = 0.03817 instead of 0.06353 at (5e8, 5e8).
    a0 = fourth_finger(tmp_path, octagon_document(0.0, center_of_mass))
    a1 = fourth_finger(tmp_path, octagon_document(5e8, center_of_mass))
    expected = 0.06356240120467184 if center_of_mass else 0.06353
    assert a0["quality"] == pytest.approx(expected, abs=1e-5)
    assert a1["feasible"] is True
    assert a1["quality"] == pytest.approx(a0["quality"], abs=1e-5)
    assert a1["t"] == pytest.approx(a0["t"], abs=1e-5)
    assert a1["fourth_edge"] == 5
    for k in range(2):
        assert a1["point"][k] - 5e8 == pytest.approx(a0["point"][k], abs=1e-5)


def test_shifted_rectangle_is_valid(tmp_path):
    # The 2×1 rectangle at (1e9, 1e9) "has zero area"; its opposite edges now grasp it.
    s = 1e9
    doc = {
        "polygon": [[s, s], [s + 2, s], [s + 2, s + 1], [s, s + 1]],
        "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}],
        "mu": 0.5,
    }
    path = tmp_path / "rect.json"
    path.write_text(json.dumps(doc))
    r = run_script("check", str(path))
    assert r.returncode == 0, r.stderr.decode()
    moved = json.loads(r.stdout)
    doc["polygon"] = [[0, 0], [2, 0], [2, 1], [0, 1]]
    path.write_text(json.dumps(doc))
    r = run_script("check", str(path))
    assert r.returncode == 0, r.stderr.decode()
    home = json.loads(r.stdout)
    assert moved["force_closure"] == home["force_closure"]
    assert moved["quality"] == pytest.approx(home["quality"], abs=1e-12)
