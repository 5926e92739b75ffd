"""The parallel-jaw gripper and the least friction through Python (issue 22): grasp2d.check with
a gripper and a jaw pose, grasp2d.synthesize with a gripper and objective "min_mu", the CLI's
exit codes and the jaw figure. The algorithms are cross-checked in Rust
(crates/grasp2d/tests/gripper_props.rs); here the front end's promises."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import grasp2d
from grasp2d.plot import plot_jaw

RECT = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
JAW = {"type": "parallel-jaw", "max_opening": 1.5}


def test_synthesize_with_a_gripper_and_check_its_pose():
    a = grasp2d.synthesize(RECT, mu=0.4, gripper=JAW)
    assert a.certified and a.quality > 0
    assert a.jaw.opening <= 1.5
    assert [c.edge for c in a.contacts] == [0, 2]
    c = grasp2d.check(polygon=RECT, mu=0.4, gripper=JAW, jaw=(a.jaw.angle, a.jaw.offset))
    assert c.force_closure
    assert c.quality == pytest.approx(a.quality, rel=1e-12)
    assert c.opening == pytest.approx(a.jaw.opening, rel=1e-12)
    same = grasp2d.check(
        polygon=RECT, mu=0.4, gripper=JAW, jaw={"angle": a.jaw.angle, "offset": a.jaw.offset}
    )
    assert same.quality == c.quality


def test_a_jaw_too_narrow_is_an_answer():
    c = grasp2d.check(polygon=RECT, mu=0.4, gripper=JAW, jaw=(0.0, 0.5))
    assert c.quality == 0.0 and not c.force_closure
    assert "max_opening" in c.reason
    assert c.contact_quality > 0
    a = grasp2d.synthesize(RECT, mu=0.4, gripper={"type": "parallel-jaw", "max_opening": 0.5})
    assert a.quality == 0.0 and a.certified and a.reason
    assert a.jaw is None


def test_min_mu_of_two_contacts_is_the_threshold():
    contacts = [(0, 0.3), (2, 0.5)]  # (0.6, 0) and (1, 1): tan β = 0.4
    m = grasp2d.check(polygon=RECT, mu=0.1, contacts=contacts).min_mu
    assert m == pytest.approx(0.4, rel=1e-15)
    assert grasp2d.check(polygon=RECT, mu=m * (1 + 1e-9), contacts=contacts).force_closure
    assert not grasp2d.check(polygon=RECT, mu=m * (1 - 1e-9), contacts=contacts).force_closure


def test_objective_min_mu():
    tri = [[0, 0], [1, 0], [0.5, math.sqrt(3) / 2]]
    for gripper in (None, {"type": "parallel-jaw", "max_opening": 2}):
        a = grasp2d.synthesize(tri, objective="min_mu", gripper=gripper, mu=0.7)
        assert a.certified
        want = math.tan(math.pi / 6)
        assert want * (1 - 1e-9) <= a.min_mu <= want * (1 + 2e-3)
        assert a.lower_bound <= want * (1 + 1e-9)
        assert a.quality > 0
    assert grasp2d.synthesize(RECT, objective="min_mu").min_mu < 1e-12


def test_errors_name_the_field():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.check(polygon=RECT, gripper={"type": "parallel-jaw", "max_opening": -1}, jaw=(0, 0))
    assert e.value.field == "gripper.max_opening"
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(RECT, mu=0.4, gripper=dict(JAW, pad_width=0.1))
    assert e.value.field == "gripper.pad_width"
    # check takes a finite pad: flat on the rectangle's short sides, two contacts each.
    pads = dict(JAW, max_opening=3, pad_width=2)
    c = grasp2d.check(polygon=RECT, mu=0.4, gripper=pads, jaw=(0, 0.5))
    assert len(c.contacts) == 4 and c.force_closure
    assert [round(x.normal[0]) for x in c.contacts] == [1, 1, -1, -1]
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(RECT, gripper=JAW, fingers=3)
    assert e.value.field == "fingers"
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.check(polygon=RECT, jaw=(0, 0.5))
    assert e.value.field == "gripper"


def test_cli_jaw_documents(tmp_path):
    doc = {"polygon": RECT, "mu": 0.4, "gripper": JAW, "jaw": {"angle": 1.5708, "offset": -1}}
    cli = [sys.executable, "-m", "grasp2d.cli"]
    png = tmp_path / "jaw.png"
    r = subprocess.run(
        [*cli, "check", "-", "--plot", str(png)],
        input=json.dumps(doc),
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["force_closure"] is True
    assert png.stat().st_size > 10_000
    bad = dict(doc, gripper={"type": "suction", "max_opening": 1})
    r = subprocess.run([*cli, "check", "-"], input=json.dumps(bad), capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.startswith("grasp2d: error: gripper.type:")
    png = tmp_path / "synth.png"
    doc = {"polygon": RECT, "mu": 0.4, "gripper": JAW}
    r = subprocess.run(
        [*cli, "synthesize", "-", "--plot", str(png)],
        input=json.dumps(doc),
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 10_000


def test_plot_jaw_draws_the_jaws_and_the_line():
    a = grasp2d.synthesize(RECT, mu=0.4, gripper=JAW)
    ax = plot_jaw(RECT, a, mu=0.4)
    labels = [t.get_text() for t in ax.texts]
    assert any(t.startswith("opening 1") for t in labels), labels
    jaws = [p for p in ax.patches if p.get_label() == "jaws"]
    assert len(jaws) == 1  # one legend entry; both plates drawn
    line = [ln for ln in ax.lines if ln.get_label() == "closing line"]
    assert len(line) == 1
    xy = np.asarray(line[0].get_xydata(), dtype=float)
    # The line drawn is the pose's: ⟨p, u⊥⟩ = offset at both ends.
    w = np.array([-math.sin(a.jaw.angle), math.cos(a.jaw.angle)])
    assert xy @ w == pytest.approx([a.jaw.offset] * len(xy), abs=1e-12)
    assert "certified" in ax.get_title()


def test_obstacles_block_the_approach():
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    table = [[-5, -0.01], [5, -0.01]]
    gripper = {"type": "parallel-jaw", "max_opening": 2}
    c = grasp2d.check(
        polygon=square, mu=0.5, gripper=gripper, jaw=(math.pi / 2, -0.5), obstacles=[table]
    )
    assert c.quality == 0.0 and "obstacle 0" in c.reason
    free = grasp2d.synthesize(square, mu=0.5, gripper=gripper)
    a = grasp2d.synthesize(square, mu=0.5, gripper=gripper, obstacles=[np.array(table)])
    assert a.certified and 0 < a.quality <= free.quality
    # Its approach is free: checked again at its pose among the same obstacles.
    again = grasp2d.check(
        polygon=square,
        mu=0.5,
        gripper=gripper,
        jaw=(a.jaw.angle, a.jaw.offset),
        obstacles=[table],
    )
    assert again.quality == pytest.approx(a.quality, rel=1e-9)
    ax = plot_jaw(square, a, mu=0.5, obstacles=[table])
    assert any(p.get_label() == "obstacles" for p in ax.patches)
