"""check: the exact decision, raw wrenches, the metrics against scipy/numpy, check_batch.

Each metric is checked against an independent computation on random grasps (fixed seeds):
scipy.spatial.ConvexHull (qhull) for Q (its facet offsets), the volume, the task resistance
(its facet equations) and Q∞ (the hull of the Minkowski sum's vertex sums, enumerated), and
numpy.linalg.svd for the smallest singular value and the isotropy.
"""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import grasp2d
from conftest import run_script
from grasp2d import Grasp2dError

ITEM6 = [
    # issue 8 item 6: the force-closure LP failed (exit 1, "please report").
    {
        "contacts": [
            {"theta": 0.5, "tau": 0.3},
            {"theta": 2.0, "tau": 1e-30},
            {"theta": 3.5, "tau": -0.4},
            {"theta": 5.0, "tau": 0.2},
        ]
    },
    {
        "contacts": [
            {"theta": 0, "tau": -2.7, "tau_t": 1e8},
            {"theta": 0, "tau": -2.4, "tau_t": -1.6},
        ],
        "mu": 10,
    },
]


@pytest.mark.parametrize("doc", ITEM6)
def test_former_solver_failures_exit_0_with_an_answer(doc: dict):
    r = run_script("check", "-", stdin=json.dumps(doc).encode())
    assert r.returncode == 0, r.stderr.decode()
    answer = json.loads(r.stdout)
    assert answer["force_closure"] == (answer["quality"] > 0)
    assert isinstance(answer["uncertain"], bool)


def hull_quality(w: np.ndarray) -> float:
    """Q by qhull: min distance to a facet plane when the origin is inside, else 0."""
    h = ConvexHull(w)
    offsets = -h.equations[:, 3]  # n·x + d ≤ 0 inside, |n| = 1: distance of 0 is −d
    return float(offsets.min()) if (offsets > 0).all() else 0.0


def random_grasps(seed: int, count: int, k: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    w = rng.uniform(-1.0, 1.0, size=(count, k, 3))
    w[:, :, :2] += rng.uniform(-0.4, 0.4, size=(count, 1, 2))
    return w


def test_l1_volume_task_against_qhull():
    task = np.array([0.1, -1.0, 0.3])
    fc = 0
    for w in random_grasps(1, 60, 8):
        a = grasp2d.check(
            wrenches=w, metrics=["l1", "volume", "task"], task_wrench=task.tolist()
        )
        h = ConvexHull(w)
        q = hull_quality(w)
        assert a.force_closure == (q > 1e-12)
        assert a.quality == pytest.approx(q, rel=1e-9, abs=1e-15)
        assert a.metrics["l1"] == a.quality
        assert a.metrics["volume"] == pytest.approx(h.volume, rel=1e-9)
        if a.force_closure:
            fc += 1
            n, d = h.equations[:, :3], h.equations[:, 3]
            along = n @ (-task)
            t = float(np.min(-d[along > 0] / along[along > 0]))
            assert a.metrics["task"] == pytest.approx(t, rel=1e-9)
        else:
            assert a.metrics["task"] == 0.0
    assert 10 < fc < 50


def test_singular_values_against_numpy():
    for w in random_grasps(2, 40, 6):
        a = grasp2d.check(wrenches=w, metrics=["min_singular", "isotropy"])
        s = np.linalg.svd(w.T, compute_uv=False)
        assert a.metrics["min_singular"] == pytest.approx(s[-1], rel=1e-9)
        assert a.metrics["isotropy"] == pytest.approx(s[-1] / s[0], rel=1e-9)


def minkowski_linf(groups: list) -> float:
    """Q∞ by brute force: every vertex sum of ⊕ conv(0, group), hull by qhull."""
    choices = [[np.zeros(3), *g] for g in groups]
    points = np.array([np.sum(c, axis=0) for c in itertools.product(*choices)])
    return hull_quality(points)


def test_linf_frictionless_against_the_zonotope():
    seen = 0
    for w in random_grasps(3, 40, 6):
        a = grasp2d.check(wrenches=w, metrics=["linf"])
        expected = minkowski_linf([[x] for x in w])
        assert a.metrics["linf"] == pytest.approx(expected, rel=1e-9, abs=1e-12)
        if a.force_closure:
            seen += 1
            assert a.metrics["linf"] >= a.quality
    assert seen > 5


def test_linf_with_friction_against_the_minkowski_sum():
    rng = np.random.default_rng(4)
    seen = 0
    for _ in range(25):
        contacts = [
            {"theta": float(rng.uniform(0, 2 * np.pi)), "tau": float(rng.uniform(-1, 1)),
             "tau_t": float(rng.uniform(0.05, 0.4))}
            for _ in range(3)
        ]
        a = grasp2d.check(contacts=contacts, mu=0.4, metrics=["linf", "l1"])
        w = np.array(a.wrenches)
        groups = [[w[2 * i], w[2 * i + 1]] for i in range(3)]
        expected = minkowski_linf(groups)
        assert a.metrics["linf"] == pytest.approx(expected, rel=1e-9, abs=1e-12)
        seen += a.force_closure
    assert seen > 3


def test_raw_wrenches_equal_contacts():
    a = grasp2d.check(contacts=[(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4), (4.112, -0.9384)])
    b = grasp2d.check(wrenches=a.wrenches)
    assert (a.force_closure, a.quality, a.uncertain) == (b.force_closure, b.quality, b.uncertain)


def test_check_input_errors_name_the_field():
    with pytest.raises(Grasp2dError, match=r"^wrenches\[0\]"):
        grasp2d.check(wrenches=[[1.0, 0.0]])
    with pytest.raises(Grasp2dError, match=r"^wrenches"):
        grasp2d.check(wrenches=[[1.0, 0.0, 0.0]], contacts=[(0.0, 0.0)])
    with pytest.raises(Grasp2dError, match=r"^mu"):
        grasp2d.check(wrenches=[[1.0, 0.0, 0.0]], mu=0.3)
    with pytest.raises(Grasp2dError, match=r"^metrics\[0\]"):
        grasp2d.check(wrenches=[[1.0, 0.0, 0.0]], metrics=["l3"])
    with pytest.raises(Grasp2dError, match=r"^task_wrench"):
        grasp2d.check(wrenches=[[1.0, 0.0, 0.0]], metrics=["task"])


@pytest.mark.parametrize("k", [4, 8, 16])
def test_check_batch_equals_check(k: int):
    w = random_grasps(10 + k, 30, k)
    # Thin grasps too: the decision is exact there as well.
    w[::3, :, 2] *= 1e-13
    out = grasp2d.check_batch(w, metrics=["volume", "isotropy"])
    assert set(out) == {"force_closure", "quality", "uncertain", "volume", "isotropy"}
    for i, row in enumerate(w):
        a = grasp2d.check(wrenches=row, metrics=["volume", "isotropy"])
        assert out["force_closure"][i] == a.force_closure
        assert out["quality"][i] == a.quality
        assert out["uncertain"][i] == a.uncertain
        assert out["volume"][i] == a.metrics["volume"]
        assert out["isotropy"][i] == a.metrics["isotropy"]
    assert out["force_closure"].dtype == bool and out["quality"].dtype == np.float64


@pytest.mark.parametrize("k", [4, 5, 8, 16, 33])
def test_check_batch_without_metrics_reads_every_layout_alike(k: int):
    # Without metrics, C-contiguous rows are read in place by the threads; other layouts
    # are copied. Both equal check per row, on random, thin and flat grasps (the fast path
    # and the general one; 33 wrenches are beyond the small hull).
    w = random_grasps(40 + k, 90, k)
    w[1::3, :, 2] *= 1e-13
    w[2::9, :, 2] = 0.0
    w[5::9] = w[5::9].round(0)  # lattice sets: exact zeros and coplanar faces
    out = grasp2d.check_batch(w)
    fortran = grasp2d.check_batch(np.asfortranarray(w))
    strided = grasp2d.check_batch(np.repeat(w, 2, axis=1)[:, ::2])
    for i, row in enumerate(w):
        a = grasp2d.check(wrenches=row)
        for got in (out, fortran, strided):
            assert got["force_closure"][i] == a.force_closure, i
            assert got["quality"][i] == a.quality, i
            assert got["uncertain"][i] == a.uncertain, i


def test_check_batch_names_a_non_finite_entry_first():
    # Past the first block of rows read in place (32 768): a non-finite entry anywhere is
    # the error, even after a row that fails (a component above the magnitude limit); that
    # row's error when all are finite. No partial answer.
    w = random_grasps(7, 40_000, 4)
    w[39_000, 3, 0] = np.inf
    with pytest.raises(Grasp2dError, match=r"^wrenches\[39000, 3, 0\]: must be finite"):
        grasp2d.check_batch(w)
    w[1_000, 1, 1] = 1e13
    with pytest.raises(Grasp2dError, match=r"^wrenches\[39000, 3, 0\]: must be finite"):
        grasp2d.check_batch(w)
    w[39_000, 3, 0] = 0.5
    with pytest.raises(Grasp2dError, match=r"^row 1000: wrenches\[1\]\[1\]"):
        grasp2d.check_batch(w)
    w[1_000, 1, 1] = 0.5
    out = grasp2d.check_batch(w)
    assert out["quality"].shape == (40_000,)


def test_check_batch_errors_name_the_argument():
    w = random_grasps(5, 3, 4)
    w[2, 1, 2] = np.nan
    with pytest.raises(Grasp2dError, match=r"^wrenches\[2, 1, 2\]: must be finite"):
        grasp2d.check_batch(w)
    with pytest.raises(Grasp2dError, match=r"^wrenches: must have shape \(n, k, 3\)"):
        grasp2d.check_batch(np.zeros((3, 4)))
    with pytest.raises(Grasp2dError, match=r"^metrics\[1\]"):
        grasp2d.check_batch(random_grasps(5, 2, 4), metrics=["l1", "nope"])
    with pytest.raises(Grasp2dError, match=r"^task_wrench"):
        grasp2d.check_batch(random_grasps(5, 2, 4), metrics=["task"])
    out = grasp2d.check_batch(
        random_grasps(5, 2, 4), metrics=["task"], task_wrench=[0.0, -1.0, 0.0]
    )
    assert out["task"].shape == (2,)
