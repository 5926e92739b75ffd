"""fourth_finger_batch: equal to single solves, and to the scipy baseline; validated input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import grasp2d
from baseline import best_fourth, quality
from conftest import batch_arrays, paper_problems
from grasp2d import Grasp2dError

angle = st.floats(0.0, 2 * math.pi, allow_nan=False)
torque = st.floats(-2.0, 2.0, allow_nan=False)


@st.composite
def problems(draw) -> dict:
    lo = draw(st.floats(-3.0, 2.5))
    length = draw(st.floats(0.05, 3.0))
    return {
        "fingers": [{"alpha": draw(angle), "tau": draw(torque)} for _ in range(3)],
        "fourth": {"alpha": draw(angle), "tau_min": lo, "tau_max": lo + length},
    }


def check_row(batch: grasp2d.BatchResult, i: int, single: grasp2d.Answer) -> None:
    assert batch.feasible[i] == single.feasible
    assert batch.case[i] == single.case
    assert batch.degenerate[i] == single.degenerate
    assert batch.quality[i] == pytest.approx(single.quality, abs=1e-12)
    assert batch.q_f[i] == pytest.approx(single.q_f, abs=1e-12)
    if single.tau_opt is None:
        assert math.isnan(batch.tau_opt[i])
    else:
        assert batch.tau_opt[i] == pytest.approx(single.tau_opt, abs=1e-12)
    if single.fc_range is None:
        assert np.isnan(batch.fc_range[i]).all()
    else:
        for k, end in enumerate(single.fc_range):
            value = batch.fc_range[i, k]
            if end is None:  # an infinite end
                assert value == (-math.inf if k == 0 else math.inf)
            else:
                assert value == pytest.approx(end, abs=1e-12)


@given(st.lists(problems(), min_size=1, max_size=8))
def test_batch_equals_single_solves(docs: list):
    batch = grasp2d.fourth_finger_batch(*batch_arrays(docs))
    assert len(batch) == len(docs)
    for i, doc in enumerate(docs):
        check_row(batch, i, grasp2d.fourth_finger(**doc))


@given(problems())
def test_quality_matches_the_convex_hull_and_beats_the_grid(doc: dict):
    alpha, tau, rng = batch_arrays([doc])
    b = grasp2d.fourth_finger_batch(alpha, tau, rng)
    lo, hi = rng[0]
    _, grid_q = best_fourth(alpha[0], tau[0], lo, hi, grid=401)
    if b.feasible[0]:
        t = b.tau_opt[0]
        assert lo - 1e-12 <= t <= hi + 1e-12
        # Q reported at τ_opt is the hull's Q there ...
        assert b.quality[0] == pytest.approx(quality(alpha[0], [*tau[0], t]), abs=1e-9)
        assert b.fc_range[0, 0] <= t <= b.fc_range[0, 1] or b.quality[0] == 0
    else:
        assert b.quality[0] == 0
    # ... and no point of a fine grid (refined by minimize_scalar) does better.
    assert b.quality[0] >= grid_q - 1e-9


def test_paper_examples_through_the_batch():
    examples = paper_problems()
    b = grasp2d.fourth_finger_batch(*batch_arrays([d for _, d in examples]))
    for i, (ex, _) in enumerate(examples):
        assert b.tau_opt[i] == pytest.approx(ex["tau_opt"], abs=1e-3), ex["name"]
        assert b.quality[i] == pytest.approx(ex["quality"], abs=1e-3), ex["name"]
        assert b.case[i] == ex["case"]
        assert b.degenerate[i] == ex["degenerate"]


def test_result_arrays():
    docs = [d for _, d in paper_problems()]
    b = grasp2d.fourth_finger_batch(*batch_arrays(docs), lambda_=1.0, margin=0.0)
    assert b.tau_opt.dtype == np.float64 and b.tau_opt.shape == (5,)
    assert b.case.dtype == np.int64
    assert b.feasible.dtype == np.bool_ and b.degenerate.dtype == np.bool_
    assert b.fc_range.shape == (5, 2)
    with pytest.raises(ValueError):
        b.quality[0] = 1.0  # read-only
    d = b.to_dict()
    d["quality"][0] = 1.0  # a writable copy
    assert b.quality[0] != 1.0
    empty = grasp2d.fourth_finger_batch(np.zeros((0, 4)), np.zeros((0, 3)), np.zeros((0, 2)))
    assert len(empty) == 0 and empty.fc_range.shape == (0, 2)


def test_lambda_and_margin_reach_the_solver():
    docs = [d for _, d in paper_problems()]
    arrays = batch_arrays(docs)
    for lam, margin in [(2.0, 0.0), (1.0, 0.1)]:
        b = grasp2d.fourth_finger_batch(*arrays, lambda_=lam, margin=margin)
        for i, doc in enumerate(docs):
            check_row(b, i, grasp2d.fourth_finger(**doc, lambda_=lam, margin=margin))
    plain = grasp2d.fourth_finger_batch(*arrays)
    shrunk = grasp2d.fourth_finger_batch(*arrays, margin=0.1)
    # Case 1 of paper 000 sits at an edge end; a margin moves it inward by the margin.
    assert shrunk.tau_opt[0] == pytest.approx(plain.tau_opt[0] + 0.1, abs=1e-9)


def test_infinite_range_ends_are_rejected_like_the_core():
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    rng[1, 0] = -math.inf
    with pytest.raises(Grasp2dError, match=r"^tau4_range\[1, 0\]: must be finite"):
        grasp2d.fourth_finger_batch(alpha, tau, rng)
    with pytest.raises(Grasp2dError, match=r"^fourth.tau_min"):
        grasp2d.fourth_finger(
            fingers=[(0.0, 0.2), (2.774, 1.0), (1.570, 0.4)],
            fourth={"alpha": 4.112, "tau_min": None, "tau_max": -0.16},
        )


def bad(alpha=None, tau=None, rng=None, **kw):
    a, t, r = batch_arrays([d for _, d in paper_problems()])
    return grasp2d.fourth_finger_batch(
        a if alpha is None else alpha, t if tau is None else tau, r if rng is None else rng, **kw
    )


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: bad(alpha=np.zeros(4)), r"^alpha: must have shape \(n, 4\), got \(4,\)"),
        (lambda: bad(alpha=np.zeros((5, 3))), r"^alpha: must have shape \(n, 4\), got \(5, 3\)"),
        (lambda: bad(tau=np.zeros((5, 3, 1))), r"^tau: must have shape \(n, 3\)"),
        (lambda: bad(rng=np.zeros((4, 2))), r"^tau: alpha, tau and tau4_range must have"),
        (lambda: bad(alpha=[["a", 1, 2, 3]] * 5), r"^alpha: cannot be converted"),
        (lambda: bad(lambda_=0.0), r"^lambda_: must lie in \[1e-9, 1e9\], got 0"),
        (lambda: bad(lambda_=1e10), r"^lambda_: must lie in"),
        (lambda: bad(lambda_=math.nan), r"^lambda_: must be a finite number"),
        (lambda: bad(margin=-1.0), r"^margin: must be finite and non-negative"),
        (lambda: bad(margin="wide"), r"^margin: must be a number"),
    ],
)
def test_shapes_and_arguments_are_validated(call, message: str):
    with pytest.raises(Grasp2dError, match=message):
        call()


@pytest.mark.parametrize(("row", "col"), [(0, 0), (3, 2), (4, 3)])
@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_non_finite_entries_are_named_by_row_and_column(row: int, col: int, value: float):
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    alpha[row, col] = value
    with pytest.raises(Grasp2dError, match=rf"^alpha\[{row}, {col}\]: must be finite"):
        grasp2d.fourth_finger_batch(alpha, tau, rng)
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    tau[row, min(col, 2)] = value
    with pytest.raises(Grasp2dError, match=rf"^tau\[{row}, {min(col, 2)}\]: must be finite"):
        grasp2d.fourth_finger_batch(alpha, tau, rng)


def test_bad_ranges_are_named_by_row():
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    r = rng.copy()
    r[2, 0] = math.nan
    with pytest.raises(Grasp2dError, match=r"^tau4_range\[2, 0\]"):
        grasp2d.fourth_finger_batch(alpha, tau, r)
    r = rng.copy()
    r[1] = [1.0, 0.0]
    # An unordered range is the row's own problem: a status and reason, not an aborted batch.
    b = grasp2d.fourth_finger_batch(alpha, tau, r)
    assert b.status[1] == 2
    assert b.reason[1].startswith("tau4_range[1]: tau_min 1 is above tau_max 0")
    r = rng.copy()
    r[4, 1] = math.inf
    with pytest.raises(Grasp2dError, match=r"^tau4_range\[4, 1\]: must be finite"):
        grasp2d.fourth_finger_batch(alpha, tau, r)


def test_non_contiguous_and_integer_input():
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    wide = np.zeros((5, 8))
    wide[:, ::2] = alpha
    b1 = grasp2d.fourth_finger_batch(wide[:, ::2], tau, rng)
    b2 = grasp2d.fourth_finger_batch(alpha, tau, rng)
    np.testing.assert_array_equal(b1.quality, b2.quality)
    b3 = grasp2d.fourth_finger_batch(np.asfortranarray(alpha), np.asfortranarray(tau), rng)
    np.testing.assert_array_equal(b3.tau_opt, b2.tau_opt)
    np.testing.assert_array_equal(b3.quality, b2.quality)
    ints = grasp2d.fourth_finger_batch(
        np.array([[0, 2, 3, 4]]), np.array([[0, 1, -1]]), np.array([[-1, 1]])
    )
    assert ints.quality.dtype == np.float64


def test_a_refused_row_gets_a_status_and_the_others_are_answered():
    alpha, tau, rng = batch_arrays([d for _, d in paper_problems()])
    # A margin of 0.6 leaves no room on row 1's edge (L81, length 1.13), but fits row 0's.
    b = grasp2d.fourth_finger_batch(alpha, tau, rng, margin=0.6)
    assert b.status[1] == 2 and b.reason[1].startswith("margin: ")
    assert math.isnan(b.tau_opt[1]) and math.isnan(b.quality[1]) and b.case[1] == -1
    assert not b.feasible[1]
    # The same problem alone raises the same message.
    with pytest.raises(Grasp2dError, match=r"^margin: ") as single:
        grasp2d.fourth_finger(**paper_problems()[1][1], margin=0.6)
    assert b.reason[1] == str(single.value)
    # Row 0 is answered as if alone.
    check_row(b, 0, grasp2d.fourth_finger(**paper_problems()[0][1], margin=0.6))
    assert b.status[0] in (0, 1) and b.reason[0] == ""
    assert ((b.status == 0) == b.feasible).all()
    # An unordered range is a refused row too, not an aborted batch.
    rng2 = rng.copy()
    rng2[2] = rng2[2][::-1]
    b2 = grasp2d.fourth_finger_batch(alpha, tau, rng2)
    assert b2.status[2] == 2 and b2.reason[2].startswith("tau4_range[2]")
    assert (b2.status[[0, 1, 3, 4]] != 2).all()
