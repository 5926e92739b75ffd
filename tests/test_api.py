"""The Python API: same answers as the CLI, named errors, read-only answer objects."""

from __future__ import annotations

import doctest
import json
import math
from pathlib import Path

import numpy as np
import pytest

import grasp2d
import grasp2d.synthesis
from conftest import paper_problems, run_script
from grasp2d import Grasp2dError, api

FOURTH_FINGER_KEYS = {
    "tau_opt",
    "quality",
    "case",
    "degenerate",
    "feasible",
    "fc_range",
    "fc_range_type",
    "q_f",
    "internal_bounds",
    "face_distances",
    "candidates",
}


def test_error_classes():
    assert issubclass(grasp2d.Grasp2dError, ValueError)
    assert issubclass(grasp2d.SolverError, RuntimeError)
    assert grasp2d.Grasp2dError.__module__ == "grasp2d"


@pytest.mark.parametrize("index", range(5))
def test_python_api_equals_cli(tmp_path: Path, index: int):
    _, doc = paper_problems()[index]
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(doc))
    r = run_script("fourth-finger", str(path))
    assert r.returncode == 0, r.stderr
    from_cli = json.loads(r.stdout)
    answer = grasp2d.fourth_finger(**doc)
    assert answer.to_dict() == from_cli
    assert grasp2d.run("fourth-finger", doc) == from_cli
    assert grasp2d.run("fourth-finger", json.dumps(doc)) == from_cli
    assert set(answer) >= FOURTH_FINGER_KEYS


def test_tuple_forms_equal_dict_forms():
    _, doc = paper_problems()[2]
    as_tuples = grasp2d.fourth_finger(
        fingers=[(f["alpha"], f["tau"]) for f in doc["fingers"]],
        fourth=tuple(doc["fourth"].values()),
    )
    assert as_tuples == grasp2d.fourth_finger(**doc)
    as_numpy = grasp2d.fourth_finger(
        fingers=np.array([[f["alpha"], f["tau"]] for f in doc["fingers"]]),
        fourth=np.array(list(doc["fourth"].values())),
    )
    assert as_numpy == as_tuples


def test_answer_is_read_only_and_to_dict_is_a_copy():
    _, doc = paper_problems()[0]
    a = grasp2d.fourth_finger(**doc)
    assert a.quality == a["quality"] == a.to_dict()["quality"]
    with pytest.raises(AttributeError):
        a.quality = 1.0
    with pytest.raises(AttributeError, match="no field"):
        _ = a.no_such_field
    d = a.to_dict()
    d["quality"] = -1.0
    assert a.quality != -1.0
    if a.internal_bounds:
        assert a.internal_bounds[0].value == a.to_dict()["internal_bounds"][0]["value"]
    assert "quality=" in repr(a)


def test_geometric_form_matches_the_cli(tmp_path: Path):
    # Three fingers and the fourth edge on the papers' octagon (centre of mass at the origin).
    polygon = grasp2d.paper_object()
    doc = {
        "polygon": polygon.tolist(),
        "center_of_mass": [0.0, 0.0],
        "fingers": [{"edge": 0, "t": 0.5}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
        "fourth_edge": 5,
        "lambda": 1.0,
        "margin": 0.0,
    }
    answer = grasp2d.fourth_finger(
        polygon=polygon,
        fingers=[(0, 0.5), (4, 0.5), (6, 0.4)],
        fourth_edge=5,
        center_of_mass=(0.0, 0.0),
        lambda_=1.0,
    )
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(doc))
    r = run_script("fourth-finger", str(path))
    assert r.returncode == 0, r.stderr
    assert answer.to_dict() == json.loads(r.stdout)
    assert FOURTH_FINGER_KEYS | {"point"} <= set(answer)
    if answer.feasible:
        # The point lies on the fourth edge (vertex 5 to vertex 6).
        p, a, b = np.array(answer.point), polygon[5], polygon[6]
        cross = (b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0]
        assert abs(cross) < 1e-9
        assert np.dot(p - a, b - a) >= -1e-12 and np.dot(p - b, a - b) >= -1e-12


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        (
            {"fingers": [(0.0, float("nan")), (1.0, 0.0), (2.0, 0.0)], "fourth": (3.0, 0, 1)},
            "fingers[0].tau",
        ),
        (
            {"fingers": [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)], "fourth": (3.0, 0, math.inf)},
            "fourth.tau_max",
        ),
        ({"fingers": [(0.0, 0.0), (1.0, 0.0)], "fourth": (3.0, 0, 1)}, "fingers"),
        (
            {"fingers": [(0.0, 0.0, 1.0), (1.0, 0.0), (2.0, 0.0)], "fourth": (3.0, 0, 1)},
            "fingers[0]",
        ),
        ({"fingers": [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]}, "fourth"),
        (
            {
                "fingers": [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)],
                "fourth": (3.0, 0, 1),
                "fourth_edge": 2,
            },
            "fourth_edge",
        ),
        ({"fingers": [(0, 0.5)] * 3, "polygon": [[0, 0], [1, 0], [0, 1]]}, "fourth_edge"),
        (
            {"fingers": [(0, 0.5)] * 3, "polygon": [[0, 0], [1, 0], [0, 1]], "fourth_edge": 7},
            "fourth_edge",
        ),
        (
            {
                "fingers": [(0, 0.5)] * 3,
                "polygon": [[0, 0], [1, 0], [0, 1]],
                "fourth_edge": 1,
                "lambda_": 0.0,
            },
            "lambda",
        ),
        (
            {
                "fingers": [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)],
                "fourth": (3.0, 0, 1),
                "margin": object(),
            },
            "margin",
        ),
    ],
)
def test_invalid_input_names_the_field(kwargs: dict, field: str):
    with pytest.raises(Grasp2dError) as info:
        grasp2d.fourth_finger(**kwargs)
    assert str(info.value).startswith(f"{field}"), str(info.value)
    assert info.value.field.startswith(field)


def test_regions_and_check_reject_bad_input_with_the_field():
    with pytest.raises(Grasp2dError, match=r"^mu"):
        grasp2d.regions(mu=float("nan"), contacts=[(0.0, 0.0, 1.0, 0.1)] * 3)
    with pytest.raises(Grasp2dError, match=r"^contacts\[1\]"):
        grasp2d.regions(mu=0.3, contacts=[(0.0, 0.0, 1.0, 0.1), (0.0, 1.0)])
    with pytest.raises(Grasp2dError, match=r"^edges"):
        grasp2d.regions(mu=0.3, polygon=grasp2d.paper_object())
    with pytest.raises(Grasp2dError, match=r"^document"):
        grasp2d.run("check", "{")


def test_paper_object():
    p = grasp2d.paper_object()
    assert p.shape == (8, 2) and p.dtype == np.float64
    vertices = np.array(grasp2d._core.paper_examples()["vertices"])
    np.testing.assert_array_equal(p, vertices)
    # Clockwise (negative signed area), centroid within 0.02 of the origin (docs/conventions.md).
    x, y = p[:, 0], p[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    area2 = cross.sum()
    assert area2 < 0
    cx = ((x + np.roll(x, -1)) * cross).sum() / (3 * area2)
    cy = ((y + np.roll(y, -1)) * cross).sum() / (3 * area2)
    assert math.hypot(cx, cy) < 0.02


@pytest.mark.parametrize("module", [api, grasp2d.synthesis, grasp2d._answer])
def test_docstring_examples(module):
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0
