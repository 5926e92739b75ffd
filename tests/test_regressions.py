"""Regressions found after release, each through the installed `grasp2d` console script."""

from __future__ import annotations

import json
from pathlib import Path

from conftest import run_script

# Issue 8, item 1: a long fourth edge (tau_max ~ 1.2e4) with a small lambda. The crossing
# D1 = D2 at tau = -1.47928 was lost by the closed-form quartic, and the answer was the
# crossing D1 = D3 at tau = -1.0552 with Q = 4.27e-7, 37 times below the optimum.
ISSUE_8_LONG_EDGE = {
    "fingers": [
        {"alpha": 0.35402018086828835, "tau": 0.6400679429196248},
        {"alpha": 4.83687228683177, "tau": -0.012960326427576607},
        {"alpha": 1.1502922238016635, "tau": 1.369715182727235},
    ],
    "fourth": {
        "alpha": 3.8455817771871463,
        "tau_min": -2.149422441184432,
        "tau_max": 11571.68568759007,
    },
    "lambda": 7.68535928851767e-05,
}


def fourth_finger(doc: dict, tmp_path: Path) -> dict:
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(doc))
    r = run_script("fourth-finger", str(path))
    assert r.returncode == 0, r.stderr
    assert r.stderr == b""
    return json.loads(r.stdout)


def test_issue_8_long_edge_small_lambda(tmp_path: Path):
    answer = fourth_finger(ISSUE_8_LONG_EDGE, tmp_path)
    assert answer["feasible"] is True
    assert answer["uncertain"] is False
    assert abs(answer["tau_opt"] - (-1.47928)) < 1e-4
    assert abs(answer["quality"] - 1.607e-5) < 1e-8
    # The far end of the edge does not change the answer: the same with tau_max = 0.
    short = json.loads(json.dumps(ISSUE_8_LONG_EDGE))
    short["fourth"]["tau_max"] = 0.0
    cut = fourth_finger(short, tmp_path)
    assert abs(cut["tau_opt"] - answer["tau_opt"]) < 1e-9
    assert abs(cut["quality"] - answer["quality"]) < 1e-12
