"""check with uncertainty through the Python API (issue 23, docs/robust.md): the robust block,
its worst grasp recomputed by a plain check, the tolerance radius, and the figures."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import grasp2d
from grasp2d.plot import check_figure, plot_robust_profiles, robust_figure

PLATE = {
    "exterior": [[0, 0], [3, -0.4], [4.2, 1], [3.6, 3], [1, 3.4], [-0.6, 1.5]],
    "holes": [[[1.2, 1.0], [2.2, 1.0], [2.2, 2.0], [1.2, 2.0]]],
}
CONTACTS = [(0, 0.5), (3, 0.5), (7, 0.5)]
UNC = {"contact": 0.3, "mu": [0.4, 0.6]}


def test_robust_block_and_worst_recomputed():
    a = grasp2d.check(polygon=PLATE, mu=0.5, contacts=CONTACTS, uncertainty=UNC)
    r = a.robust
    assert r["certified"] and r["stop"] == "done"
    assert r["quality_lower"] <= r["quality_upper"] <= a.quality
    worst = [(c["edge"], c["t"]) for c in r["worst"]["contacts"]]
    again = grasp2d.check(polygon=PLATE, mu=r["worst"]["mu"], contacts=worst)
    assert again.quality == r["quality_upper"]


def test_radius_and_probability():
    unc = dict(UNC, radius={"q_min": 0.05}, probability={"samples": 200, "seed": 2})
    a = grasp2d.check(polygon=PLATE, mu=0.5, contacts=CONTACTS, uncertainty=unc)
    rad = a.robust["radius"]
    assert rad["quality"]["proved"] <= rad["force_closure"]["proved"]
    assert len(rad["fingers"]) == 3
    p = a.robust["probability"]
    assert p["samples"] == 200
    assert p["min_quality"] >= a.robust["quality_lower"] - 1e-12


def test_uncertainty_needs_a_polygon():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.check(contacts=[(0.0, 0.2), (3.1, 0.1)], uncertainty={"contact": 0.1})
    assert str(e.value).startswith("uncertainty")
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.check(polygon=PLATE, contacts=CONTACTS, uncertainty={"contact": -1})
    assert str(e.value).startswith("uncertainty.contact")


def test_figures(tmp_path: Path):
    doc = {
        "polygon": PLATE,
        "mu": 0.5,
        "contacts": [dict(edge=e, t=t) for e, t in CONTACTS],
        "uncertainty": UNC,
    }
    a = grasp2d.check(polygon=PLATE, mu=0.5, contacts=CONTACTS, uncertainty=UNC)
    fig = robust_figure(doc, a)
    assert len(fig.axes) == 2
    fig.savefig(tmp_path / "robust.png")
    assert (tmp_path / "robust.png").stat().st_size > 10_000
    # check --plot draws the same two panels when the answer is robust.
    assert len(check_figure(doc, a).axes) == 2
    # Each finger's curve lies in the set (μ nominal inside the interval): never below the
    # certified worst case.
    ax = plot_robust_profiles(doc, a, points=21)
    lower = a.robust["quality_lower"]
    curves = [ln for ln in ax.get_lines() if np.asarray(ln.get_xdata()).size == 21]
    assert len(curves) == 3
    for ln in curves:
        assert np.min(ln.get_ydata()) >= lower - 1e-12


def test_robust_synthesis_python_and_cli():
    rect = [[0, 0], [2, 0], [2, 1], [0, 1]]
    a = grasp2d.synthesize(rect, fingers=2, mu=0.5, uncertainty={"contact": 0.2})
    r = a.robust
    assert a.certified and a.quality == r["quality_lower"] > 0
    assert r["upper_bound"] >= r["quality_lower"] and r["quality_upper"] >= r["quality_lower"]
    plain = grasp2d.synthesize(rect, fingers=2, mu=0.5)
    assert r["nominal_optimum"] == plain.quality
    assert r["given_up"] == pytest.approx(plain.quality - r["nominal_quality"], abs=1e-15)
    # The worst grasp of the chosen set, checked plainly, has quality_upper.
    worst = [(c["edge"], c["t"]) for c in r["worst"]["contacts"]]
    w = grasp2d.check(polygon=rect, mu=r["worst"]["mu"], contacts=worst, lambda_=a["lambda"])
    assert w.quality == r["quality_upper"]
    with pytest.raises(grasp2d.Grasp2dError, match=r"uncertainty\.contact"):
        grasp2d.synthesize(rect, fingers=2, mu=0.5, uncertainty={"contact": -1})
    with pytest.raises(grasp2d.Grasp2dError, match="top"):
        grasp2d.synthesize(rect, fingers=2, mu=0.5, top=2, uncertainty={"contact": 0.1})
    cli = Path(sys.executable).with_name("grasp2d")
    doc = json.dumps({"polygon": rect, "fingers": 2, "mu": 0.5, "uncertainty": {"contact": -1}})
    p = subprocess.run([str(cli), "synthesize", "-"], input=doc, capture_output=True, text=True)
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.startswith("grasp2d: error: uncertainty.contact:")


def test_pose_is_proved_for_fingers_and_jaws():
    unc = {"pose": [0.02, 0.02, 0.01], "pose_samples": 50, "tolerance": 0.01}
    a = grasp2d.check(polygon=PLATE, mu=0.5, contacts=CONTACTS, uncertainty=unc)
    p = a.robust["pose"]
    assert p["proved"] is True
    assert 0 < p["quality_lower"] <= p["quality_upper"] <= p["min_quality"] <= a.quality
    worst = [(c["edge"], c["t"]) for c in p["worst"]["contacts"]]
    again = grasp2d.check(polygon=PLATE, mu=p["worst"]["mu"], contacts=worst)
    assert again.quality == p["quality_upper"]
    gripper = {"type": "parallel-jaw", "max_opening": 6}
    j = grasp2d.check(
        polygon=PLATE,
        mu=0.5,
        jaw=(0.3, 1.2),
        gripper=gripper,
        uncertainty=dict(unc, contact=0.05),
    )
    jp = j.robust["pose"]
    assert 0 < jp["quality_lower"] <= jp["quality_upper"]
    w = jp["worst"]["jaw"]
    again = grasp2d.check(
        polygon=PLATE, mu=jp["worst"]["mu"], jaw=(w["angle"], w["offset"]), gripper=gripper
    )
    assert again.quality == jp["quality_upper"]
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.check(
            polygon=PLATE, mu=0.5, jaw=(0.3, 1.2), gripper=gripper, uncertainty={"pose": [1, 2]}
        )
    assert str(e.value).startswith("uncertainty.pose")
