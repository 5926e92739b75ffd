"""grasp2d.synthesize and `grasp2d synthesize`: the document, its errors, the answer's promises."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import grasp2d

SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]


def test_square_is_certified_and_its_contacts_give_its_quality():
    a = grasp2d.synthesize(SQUARE, margin=0.05, top=3)
    assert a.certified
    assert a.upper_bound >= a.quality > 0
    assert a.gap <= 1e-3
    c = grasp2d.check(contacts=[(x["edge"], x["t"]) for x in a.contacts], polygon=SQUARE)
    assert c.force_closure
    assert c.quality == pytest.approx(a.quality, abs=1e-12)
    for x in a.contacts:
        assert 0.05 - 1e-12 <= x["t"] <= 0.95 + 1e-12  # unit edges: t is the distance
    assert len(a.grasps) <= 3
    assert a.grasps[0]["quality"] == a.quality


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"fingers": 3}, "fingers"),
        ({"fingers": 2}, "fingers"),
        ({"mu": 0.3}, "mu"),
        ({"tolerance": 0.0}, "tolerance"),
        ({"tolerance": 1.0}, "tolerance"),
        ({"top": 0}, "top"),
        ({"margin": -1.0}, "margin"),
        ({"time_limit": 0.0}, "time_limit"),
        ({"lambda_": 0.0}, "lambda"),
    ],
)
def test_bad_input_names_the_field(options, field):
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(SQUARE, **options)
    assert e.value.field == field


def test_not_yet_supported_says_so():
    with pytest.raises(grasp2d.Grasp2dError, match="see issue 9"):
        grasp2d.synthesize(SQUARE, fingers=3)


def test_a_margin_without_room_is_an_answer():
    a = grasp2d.synthesize(SQUARE, margin=0.5)
    assert a.quality == 0 and a.upper_bound == 0
    assert "margin" in a.reason
    assert a.contacts == []


def test_unknown_field_is_refused():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("synthesize", {"polygon": SQUARE, "objective": "regions"})
    assert e.value.field == "objective"


def test_cli_reads_standard_input():
    doc = json.dumps({"polygon": SQUARE, "margin": 0.05})
    r = subprocess.run(
        [sys.executable, "-m", "grasp2d", "synthesize", "-"],
        input=doc,
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    a = json.loads(r.stdout)
    assert a["certified"] is True
    assert sorted(c["edge"] for c in a["contacts"]) == [0, 1, 2, 3]
