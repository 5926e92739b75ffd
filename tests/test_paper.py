"""The five worked examples of paper 000 through the Python API, against the printed values.

Tolerances: ±0.001 (the paper truncates in places; docs/conventions.md). Q of case 2 and case 4 is
0.0935 and 0.0995 (docs/conventions.md's dense search; the paper prints 0.093 and 0.099). The ends
of R_fc4 are compared to ±0.003: they move by up to 0.006 when the table's α are rounded to 3
decimals, and the printed ends lie inside that spread (checked below).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import grasp2d
from baseline import quality
from conftest import batch_arrays, paper_problems

TOL = 1e-3
RANGE_TOL = 3e-3
EXAMPLES = paper_problems()
IDS = [ex["name"] for ex, _ in EXAMPLES]


@pytest.mark.parametrize(("ex", "doc"), EXAMPLES, ids=IDS)
def test_example(ex: dict, doc: dict):
    r = grasp2d.fourth_finger(**doc)
    assert r.feasible
    assert r.tau_opt == pytest.approx(ex["tau_opt"], abs=TOL)
    assert r.quality == pytest.approx(ex["quality"], abs=TOL)
    assert r.case == ex["case"]
    assert r.degenerate == ex["degenerate"]
    assert r.fc_range is not None
    for end, printed in zip(r.fc_range, ex["fc_range"], strict=False):
        if printed is None:
            assert end is None  # infinite end
        else:
            assert end == pytest.approx(printed, abs=RANGE_TOL)
    # For the degenerate example the paper prints C_max, which is then Q_f.
    assert r.q_f == pytest.approx(ex["q_f"], abs=TOL)
    # The printed internal bound, e.g. ("C23", 0.461). Fingers with the same force are the
    # same point of P_f (the degenerate example's fingers 1 and 3), so C14 is C34 there.
    label, value = ex["internal_bound"]
    alpha = [f["alpha"] for f in doc["fingers"]] + [doc["fourth"]["alpha"]]

    def same_pair(fingers: list) -> bool:
        printed = [int(c) for c in label[1:]]
        return any(
            all(alpha[a - 1] == alpha[b - 1] for a, b in zip(printed, order, strict=True))
            for order in (fingers, fingers[::-1])
        )

    matching = [b.value for b in r.internal_bounds if same_pair(list(b.fingers))]
    assert matching and matching[0] == pytest.approx(value, abs=TOL), r.internal_bounds
    # The reported Q is the convex hull's Q at τ_opt.
    tau = [f["tau"] for f in doc["fingers"]] + [r.tau_opt]
    assert r.quality == pytest.approx(quality(alpha, tau), abs=1e-9)


@pytest.mark.parametrize(("ex", "doc"), EXAMPLES, ids=IDS)
def test_printed_range_is_within_the_rounding_of_alpha(ex: dict, doc: dict):
    # Every α of the table perturbed by ±0.0005 (its rounding): the printed finite ends of
    # R_fc4 must fall inside the spread of the computed ends (widened by 0.0005 for the
    # rounding of the printed ends themselves).
    alpha, tau, rng = batch_arrays([doc])
    shifts = np.array(list(itertools.product([-5e-4, 0.0, 5e-4], repeat=4)))
    n = len(shifts)
    b = grasp2d.fourth_finger_batch(
        alpha + shifts, np.repeat(tau, n, axis=0), np.repeat(rng, n, axis=0)
    )
    for k, printed in enumerate(ex["fc_range"]):
        ends = b.fc_range[:, k]
        if printed is None:
            assert np.isinf(ends).all()
        else:
            assert ends.min() - 5e-4 <= printed <= ends.max() + 5e-4, (ends.min(), ends.max())


def test_degenerate_example_breaks_the_tie_as_the_paper():
    # docs/conventions.md: fingers 1 and 3 share L78, so D2 = 0.122 does not depend on τ4 and every
    # τ4 in [0.032, 0.320] reaches Q = 0.122; the paper takes the τ4 where D1 = D3 (0.088).
    _ex, doc = EXAMPLES[4]
    r = grasp2d.fourth_finger(**doc)
    d1, d2, d3 = r.face_distances
    assert d2 == pytest.approx(0.122, abs=TOL)
    assert d1 == pytest.approx(d3, abs=1e-9)
    assert r.tau_opt == pytest.approx(0.088, abs=TOL)
