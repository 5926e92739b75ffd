"""regions and check through the Python API: paper 001's table, and the CLI's answers."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import grasp2d
from baseline import quality
from conftest import paper_problems, run_script
from grasp2d import Grasp2dError, _core

EXAMPLE = _core.paper_examples()["regions_example"]
CONTACTS = [
    {k: c[k] for k in ("theta", "tau_min", "tau_max", "tau_t")} for c in EXAMPLE["contacts"]
]
# docs/conventions.md: the paper's convention reproduces all 12 rows, L to within 0.003.
L_TOL = 3e-3


def test_paper_001_table():
    r = grasp2d.regions(mu=EXAMPLE["mu"], contacts=CONTACTS)
    table = EXAMPLE["table"]
    assert [g.grasp for g in r.grasps] == [row["wrenches"] for row in table]
    for g, row in zip(r.grasps, table, strict=True):
        assert g.min_length == pytest.approx(row["min_length"], abs=L_TOL), row["combination"]
        # Only the shortest region is fixed by max L; it has the printed length.
        lengths = [hi - lo for lo, hi in g.regions]
        assert min(lengths) == pytest.approx(g.min_length, abs=1e-9)
    assert r.best.grasp == table[0]["wrenches"]
    assert r.best.min_length == pytest.approx(table[0]["min_length"], abs=L_TOL)


def test_regions_api_equals_cli(tmp_path: Path):
    doc = {"mu": EXAMPLE["mu"], "contacts": CONTACTS}
    path = tmp_path / "regions.json"
    path.write_text(json.dumps(doc))
    r = run_script("regions", str(path))
    assert r.returncode == 0, r.stderr
    assert grasp2d.regions(**doc).to_dict() == json.loads(r.stdout)
    tuples = [tuple(c.values()) for c in CONTACTS]
    assert grasp2d.regions(mu=EXAMPLE["mu"], contacts=tuples).to_dict() == json.loads(r.stdout)


def test_regions_on_the_polygon_uses_the_exact_convention():
    r = grasp2d.regions(
        mu=EXAMPLE["mu"],
        polygon=grasp2d.paper_object(),
        edges=EXAMPLE["edges"],
        center_of_mass=(0.0, 0.0),
    )
    assert r.convention == "exact"
    # The exact primitive wrenches differ from the paper's by about 4 % in τ_n
    # (docs/conventions.md), so the optimum is close to, but not exactly, the table's.
    assert r.best.grasp == EXAMPLE["table"][0]["wrenches"]
    assert r.best.min_length == pytest.approx(EXAMPLE["table"][0]["min_length"], abs=0.05)
    for points in r.best.points:
        assert len(points) == 2


@pytest.mark.parametrize("index", range(5))
def test_check_agrees_with_the_fourth_finger_optimum(index: int):
    # Two independent paths: the LP test + Q of check, and the fourth-finger solver.
    _, doc = paper_problems()[index]
    opt = grasp2d.fourth_finger(**doc)
    contacts = [(f["alpha"], f["tau"]) for f in doc["fingers"]]
    contacts.append((doc["fourth"]["alpha"], opt.tau_opt))
    c = grasp2d.check(contacts=contacts)
    assert c.force_closure
    assert c.quality == pytest.approx(opt.quality, abs=1e-9)
    alpha = [a for a, _ in contacts]
    assert c.quality == pytest.approx(quality(alpha, [t for _, t in contacts]), abs=1e-9)


def test_check_outside_the_force_closure_range():
    _, doc = paper_problems()[2]  # R_fc4 ≈ (−2.838, −0.443)
    contacts = [(f["alpha"], f["tau"]) for f in doc["fingers"]] + [(doc["fourth"]["alpha"], 0.5)]
    c = grasp2d.check(contacts=contacts)
    assert not c.force_closure
    assert c.quality == 0


def test_check_api_equals_cli(tmp_path: Path):
    doc = {
        "polygon": grasp2d.paper_object().tolist(),
        "center_of_mass": [0.0, 0.0],
        "mu": 0.3,
        "contacts": [{"edge": 6, "t": 0.3}, {"edge": 5, "t": 0.5}, {"edge": 1, "t": 0.5}],
    }
    path = tmp_path / "check.json"
    path.write_text(json.dumps(doc))
    r = run_script("check", str(path))
    assert r.returncode == 0, r.stderr
    answer = grasp2d.check(
        polygon=grasp2d.paper_object(),
        center_of_mass=(0.0, 0.0),
        mu=0.3,
        contacts=[(6, 0.3), (5, 0.5), (1, 0.5)],
    )
    assert answer.to_dict() == json.loads(r.stdout)
    assert len(answer.wrenches) == 6  # two primitive wrenches per friction contact


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: grasp2d.regions(mu=-0.1, contacts=CONTACTS), "mu"),
        (lambda: grasp2d.regions(mu=0.3, contacts=CONTACTS, convention="nope"), "convention"),
        (lambda: grasp2d.regions(mu=0.3, contacts=CONTACTS, edges=[1, 2, 3]), "edges"),
        (
            lambda: grasp2d.regions(mu=0.3, polygon=[[0, 0], [1, 0], [0, 1]], edges=[0, 9]),
            "edges[1]",
        ),
        (lambda: grasp2d.check(contacts=[(0.0, 0.1, 0.2, 0.3)]), "contacts[0]"),
        (lambda: grasp2d.check(contacts=[(0.0, "x")] * 4), "contacts[0].tau"),
        (
            lambda: grasp2d.check(polygon=[[0, 0], [1, 0], [0, 1]], contacts=[(0, 2.0)]),
            "contacts[0].t",
        ),
    ],
)
def test_errors_name_the_field(call, field: str):
    with pytest.raises(Grasp2dError) as info:
        call()
    assert str(info.value).startswith(field), str(info.value)
