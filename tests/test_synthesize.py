"""grasp2d.synthesize and `grasp2d synthesize`: the document, its errors, the answer's promises."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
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
    # The first is certified; a later one is when its Q is within the tolerance of its own
    # bound and of every edge set left out (docs/synthesis.md, "Top k"). Each names its edge
    # set, all distinct, and its own bound.
    assert a.grasps[0]["certified"] is True
    for g in a.grasps:
        assert g["quality"] <= g["upper_bound"] <= a.upper_bound
        if g["certified"]:
            assert g["quality"] >= (1 - 1e-3) * g["upper_bound"]
    sets = [tuple(g["edges"]) for g in a.grasps]
    assert len(set(sets)) == len(sets)
    for edges, g in zip(sets, a.grasps, strict=True):
        assert list(edges) == [c["edge"] for c in g["contacts"]]


@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"fingers": 1}, "fingers"),
        ({"fingers": 5}, "fingers"),
        ({"mu": -0.3}, "mu"),
        ({"mu": float("nan")}, "mu"),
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


@pytest.mark.parametrize("fingers", [2, 3])
def test_few_frictionless_fingers_are_an_answer_with_the_reason(fingers):
    a = grasp2d.synthesize(SQUARE, fingers=fingers)
    assert a.quality == 0 and a.upper_bound == 0 and a.certified
    assert "at least 4" in a.reason
    assert a.contacts == []


@pytest.mark.parametrize("fingers", [2, 3, 4])
def test_friction_grasps_are_certified_and_checked(fingers):
    a = grasp2d.synthesize(SQUARE, fingers=fingers, mu=0.4, margin=0.05, top=2)
    assert a.certified and a.upper_bound >= a.quality > 0
    assert len(a.contacts) == fingers and len(a.wrenches) == 2 * fingers
    c = grasp2d.check(contacts=[(x["edge"], x["t"]) for x in a.contacts], polygon=SQUARE, mu=0.4)
    assert c.force_closure
    assert c.quality == pytest.approx(a.quality, abs=1e-9)
    trace = a.trace
    assert trace[-1][1] == a.quality and trace[-1][2] == a.upper_bound


def test_a_margin_without_room_is_an_answer():
    a = grasp2d.synthesize(SQUARE, margin=0.5)
    assert a.quality == 0 and a.upper_bound == 0
    assert "margin" in a.reason
    assert a.contacts == []


def test_unknown_field_is_refused():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("synthesize", {"polygon": SQUARE, "objective": "area"})
    assert e.value.field == "objective"
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("synthesize", {"polygon": SQUARE, "goal": "regions"})
    assert e.value.field == "goal"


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


def test_plot_synthesis_draws_the_grasp_and_the_bounds(tmp_path):
    from grasp2d import plot

    a = grasp2d.synthesize(SQUARE, fingers=3, mu=0.3, top=3)
    ax = plot.plot_synthesis(SQUARE, a, mu=0.3)
    assert "certified" in ax.get_title()
    # One arrow per contact of the best grasp, other grasps as markers with their Q.
    legend = ax.get_legend()
    labels = [t.get_text() for t in legend.get_texts()] if legend is not None else []
    assert len(labels) == len(a.grasps) - 1
    assert all(lbl.startswith("grasp ") for lbl in labels)
    bx = plot.plot_bounds(a)
    lines = {ln.get_label(): ln for ln in bx.get_lines()}
    assert np.asarray(lines["upper bound"].get_ydata())[-1] == pytest.approx(a.upper_bound)
    assert np.asarray(lines["best Q found"].get_ydata())[-1] == pytest.approx(a.quality)
    out = tmp_path / "s.png"
    assert plot.save_plots("synthesize", {"polygon": SQUARE, "fingers": 4}, str(out)) == [str(out)]
    assert out.stat().st_size > 0


def test_cli_plot_writes_the_figure(tmp_path):
    doc = tmp_path / "d.json"
    doc.write_text(json.dumps({"polygon": SQUARE, "fingers": 2, "mu": 0.5}))
    out = tmp_path / "s.svg"
    r = subprocess.run(
        [sys.executable, "-m", "grasp2d", "synthesize", str(doc), "--plot", str(out)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["certified"] is True
    assert out.read_text().startswith("<?xml")
    bad = subprocess.run(
        [
            sys.executable,
            "-m",
            "grasp2d",
            "synthesize",
            str(doc),
            "--plot",
            str(tmp_path / "x.gif"),
        ],
        capture_output=True,
        text=True,
        check=False,
    )
    assert bad.returncode == 2 and "--plot" in bad.stderr and bad.stdout == ""


C_SHAPE = [[0, 0], [4, 0], [4, 1], [1, 1], [1, 3], [4, 3], [4, 4], [0, 4]]


def test_reachable_only_on_a_c_keeps_every_contact_reachable():
    a = grasp2d.synthesize(C_SHAPE, margin=0.05, reachable_only=True, top=3)
    assert a.certified
    for g in a.grasps:
        assert all(c["reachable"] for c in g["contacts"])
        # The floor (edge 2) and the ceiling (edge 4) of the cavity face each other.
        assert not {2, 4} & set(g["edges"])
    free = grasp2d.synthesize(C_SHAPE, margin=0.05)
    assert free.upper_bound >= a.quality
    # Each contact's flag is the polygon's own reachability test (grasp2d.check's).
    c = grasp2d.check(polygon=C_SHAPE, contacts=[(x["edge"], x["t"]) for x in free.contacts])
    assert [k.reachable for k in c.contacts] == [x["reachable"] for x in free.contacts]


def test_reachable_only_on_a_convex_polygon_changes_nothing():
    a = grasp2d.synthesize(SQUARE, margin=0.05).to_dict()
    b = grasp2d.synthesize(SQUARE, margin=0.05, reachable_only=True).to_dict()
    for d in (a, b):
        d.pop("stats")
        d.pop("trace")
    assert a == b


HOUSE = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.8], [0.0, 1.0]]


@pytest.mark.parametrize(("fingers", "mu"), [(4, 0.0), (3, 0.4), (2, 0.6)])
def test_certify_top_certifies_every_listed_grasp(fingers, mu):
    plain = grasp2d.synthesize(HOUSE, fingers=fingers, mu=mu, margin=0.05, top=4)
    a = grasp2d.synthesize(HOUSE, fingers=fingers, mu=mu, margin=0.05, top=4, certify_top=True)
    assert a.certified and len(a.grasps) == 4
    assert all(g["certified"] for g in a.grasps)
    # Searching on never loses the best: the same Q within the tolerance, a bound no higher.
    assert a.quality >= (1 - 1e-3) * plain.quality
    assert a.upper_bound <= plain.upper_bound
    qs = [g["quality"] for g in a.grasps]
    assert qs == sorted(qs, reverse=True)
    for g in a.grasps:
        assert g["quality"] >= (1 - 1e-3) * g["upper_bound"]
        c = grasp2d.check(
            polygon=HOUSE, contacts=[(x["edge"], x["t"]) for x in g["contacts"]], mu=mu
        )
        assert c.quality == pytest.approx(g["quality"], rel=1e-9)
    # Each listed grasp is certified against every edge set left out, so the later ones of
    # the plain answer are no better than the certified list's, to the tolerance.
    for g, h in zip(plain.grasps, a.grasps, strict=False):
        assert g["quality"] <= h["quality"] / (1 - 1e-3) + 1e-12


def test_certify_top_with_a_time_limit_keeps_its_promises():
    a = grasp2d.synthesize(HOUSE, margin=0.05, top=6, certify_top=True, time_limit=1e-9)
    assert not a.certified and a.timed_out
    for g in a.grasps:
        assert g["quality"] <= g["upper_bound"] <= a.upper_bound


@pytest.mark.parametrize("value", [1, "yes", [True]])
def test_certify_top_must_be_a_bool(value):
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(HOUSE, certify_top=value)
    assert e.value.field == "certify_top"
    doc = json.dumps({"polygon": HOUSE, "certify_top": value})
    r = subprocess.run([sys.executable, "-m", "grasp2d", "synthesize", "-"], input=doc,
                       capture_output=True, text=True, check=False)
    assert r.returncode == 2 and r.stdout == ""
    assert "certify_top" in r.stderr


@pytest.mark.parametrize("value", [1, "yes", [True]])
def test_reachable_only_must_be_a_bool(value):
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(SQUARE, reachable_only=value)
    assert e.value.field == "reachable_only"


def test_cli_reachable_only_bad_value_exits_2():
    doc = json.dumps({"polygon": C_SHAPE, "reachable_only": "no"})
    r = subprocess.run([sys.executable, "-m", "grasp2d", "synthesize", "-"], input=doc,
                       capture_output=True, text=True, check=False)
    assert r.returncode == 2 and r.stdout == ""
    assert "reachable_only" in r.stderr
