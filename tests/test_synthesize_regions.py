"""grasp2d.synthesize(..., objective="regions") and its CLI figure (docs/synthesis.md,
"Objective: regions"): paper 001's regions over every edge set."""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys

import pytest

import grasp2d
from grasp2d import plot

PENTAGON = [[0.0, 0.0], [2.0, 0.0], [2.4, 1.2], [1.0, 2.0], [-0.3, 1.0]]


@pytest.mark.parametrize(("mu", "fingers"), [(0.0, 4), (0.3, 3), (0.5, 2)])
def test_the_answer_is_the_regions_answer_of_its_edges(mu, fingers):
    a = grasp2d.synthesize(PENTAGON, objective="regions", mu=mu, fingers=fingers, top=3)
    assert len(a["edges"]) == fingers
    assert a["min_length"] == a["best"]["min_length"] > 0
    r = grasp2d.regions(polygon=PENTAGON, edges=a["edges"], mu=mu)
    assert r["best"] == a["best"]
    top = a["top"]
    assert top[0]["edges"] == a["edges"]
    assert [t["min_length"] for t in top] == sorted((t["min_length"] for t in top), reverse=True)
    assert a["stats"]["solved"] <= a["stats"]["edge_sets"] <= len(PENTAGON) ** fingers


def test_degenerate_and_bad_input():
    a = grasp2d.synthesize(PENTAGON, objective="regions", fingers=3)
    assert a["best"] is None and a["min_length"] == 0 and "frictionless" in a["reason"]
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(PENTAGON, objective="area")
    assert e.value.field == "objective"
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize(PENTAGON, objective="regions", time_limit=0)
    assert e.value.field == "time_limit"


def regular(n: int) -> list[list[float]]:
    return [[math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)] for k in range(n)]


def test_time_limit_gives_an_honest_uncertified_answer():
    full = grasp2d.synthesize(PENTAGON, objective="regions", mu=0.3, fingers=3)
    assert full["certified"] and not full["timed_out"] and full["gap"] == 0
    assert full["upper_bound"] == full["min_length"]
    a = grasp2d.synthesize(PENTAGON, objective="regions", mu=0.3, fingers=3, time_limit=1e-12)
    assert a["timed_out"] and not a["certified"]
    assert a["stats"]["solved"] == 1 and a["stats"]["unexplored"] > 0
    assert a["min_length"] <= full["min_length"] <= a["upper_bound"]
    assert 0 <= a["gap"] <= 1


def test_progress_reads_the_regions_search():
    # A regular 32-gon, four friction fingers: 9 087 of 52 360 edge sets solved (about 0.4 s
    # alone), read every 50 ms.
    seen: list[grasp2d.SearchProgress] = []
    a = grasp2d.synthesize(regular(32), objective="regions", mu=0.2, progress=seen.append)
    assert a["certified"]
    assert seen, "a search of tenths of a second is read at least once"
    for p in seen:
        assert 0 < p.boxes <= a["stats"]["solved"]
        assert p.lower <= a["min_length"] + 1e-12 <= p.upper + 2e-12
    for before, after in itertools.pairwise(seen):
        assert after.lower >= before.lower and after.upper <= before.upper
        assert after.boxes >= before.boxes


def test_cli_plot_draws_the_regions(tmp_path):
    doc = tmp_path / "d.json"
    document = {"polygon": PENTAGON, "objective": "regions", "mu": 0.3, "fingers": 3}
    doc.write_text(json.dumps(document))
    out = tmp_path / "r.png"
    r = subprocess.run(
        [sys.executable, "-m", "grasp2d", "synthesize", str(doc), "--plot", str(out)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["objective"] == "regions"
    assert out.stat().st_size > 0
    # No force-closure edge set: the figure says why.
    none = tmp_path / "n.png"
    assert plot.save_plots(
        "synthesize", {"polygon": PENTAGON, "objective": "regions", "fingers": 3}, str(none)
    ) == [str(none)]
