"""Polygon-level batches (issue 11): each row against the scalar call on the same polygon,
contacts as (edge, t) and as points, per-row λ and margin, refused rows with their status."""

from __future__ import annotations

import numpy as np
import pytest

import grasp2d
from grasp2d import Grasp2dError

OBJECT = grasp2d.paper_object()


def random_contacts(n: int, k: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.integers(0, len(OBJECT), size=(n, k)), rng.uniform(0.0, 1.0, size=(n, k))


def close(a: float, b: float) -> bool:
    return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))


@pytest.mark.parametrize(("k", "mu"), [(4, 0.0), (5, 0.0), (3, 0.3), (4, 0.5)])
def test_check_rows_equal_the_scalar_check(k: int, mu: float):
    edge, t = random_contacts(60, k, seed=k + int(10 * mu))
    lam = np.random.default_rng(1).uniform(0.3, 2.0, size=60)
    out = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=mu, lambda_=lam)
    assert (out["status"] == 0).all()
    for i in range(60):
        pairs = list(zip(edge[i].tolist(), t[i], strict=True))
        a = grasp2d.check(polygon=OBJECT, contacts=pairs, mu=mu, lambda_=lam[i])
        assert out["force_closure"][i] == a.force_closure, i
        assert close(out["quality"][i], a.quality), (i, out["quality"][i], a.quality)
        assert out["uncertain"][i] == a.uncertain, i
    assert 0 < out["force_closure"].sum() < 60 or mu > 0


def test_points_are_the_same_contacts():
    edge, t = random_contacts(40, 4, seed=3)
    geo = grasp2d._core.polygon_edges(OBJECT)
    starts, ends = geo["starts"], geo["ends"]
    points = starts[edge] + t[..., None] * (ends[edge] - starts[edge])
    a = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=0.2)
    b = grasp2d.check_polygon_batch(OBJECT, points=points, mu=0.2)
    assert (a["force_closure"] == b["force_closure"]).all()
    assert np.allclose(a["quality"], b["quality"], rtol=1e-9, atol=1e-12)
    far = points.copy()
    far[5, 2] += 1.0
    c = grasp2d.check_polygon_batch(OBJECT, points=far)
    assert c["status"][5] == 2 and c["reason"][5].startswith("points[5, 2]")
    assert (np.delete(c["status"], 5) == 0).all()


def test_refused_rows_get_a_status_and_the_others_are_answered():
    edge, t = random_contacts(6, 4, seed=4)
    edge[1, 2] = 8
    t[3, 0] = 1.5
    lam = np.ones(6)
    lam[4] = -1.0
    out = grasp2d.check_polygon_batch(OBJECT, edge, t, lambda_=lam)
    assert out["status"].tolist() == [0, 2, 0, 2, 2, 0]
    assert out["reason"][1].startswith("edge[1, 2]: edge index 8 is out of range")
    assert out["reason"][3].startswith("t[3, 0]: contact parameter must lie in [0, 1]")
    assert out["reason"][4].startswith("lambda_[4]: ")
    assert np.isnan(out["quality"][[1, 3, 4]]).all() and out["reason"][0] == ""
    good = grasp2d.check_polygon_batch(OBJECT, edge[[0, 2, 5]], t[[0, 2, 5]])
    assert (good["quality"] == out["quality"][[0, 2, 5]]).all()


def test_argument_errors_name_the_argument():
    edge, t = random_contacts(3, 4, seed=5)
    with pytest.raises(Grasp2dError, match=r"^points: give either edge and t"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, points=np.zeros((3, 4, 2)))
    with pytest.raises(Grasp2dError, match=r"^edge: must be an integer array"):
        grasp2d.check_polygon_batch(OBJECT, edge.astype(float), t)
    with pytest.raises(Grasp2dError, match=r"^t: must have the shape of edge"):
        grasp2d.check_polygon_batch(OBJECT, edge, t[:, :3])
    bad = t.copy()
    bad[0, 1] = np.nan
    out = grasp2d.check_polygon_batch(OBJECT, edge, bad)
    assert out["status"][0] == 2 and out["reason"][0].startswith("t[0, 1]: must be a finite number")
    with pytest.raises(Grasp2dError, match=r"^lambda_: must be a number or have shape \(3,\)"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, lambda_=[1.0, 2.0])
    with pytest.raises(Grasp2dError, match=r"^mu"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, mu=-1.0)
    with pytest.raises(Grasp2dError, match=r"^convention"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, convention="nope")
    with pytest.raises(Grasp2dError, match=r"^polygon"):
        grasp2d.check_polygon_batch([[0, 0], [1, 0]], edge, t)


def test_fourth_finger_rows_equal_the_scalar_call():
    rng = np.random.default_rng(6)
    n = 50
    edge = np.array([rng.choice(8, size=3, replace=False) for _ in range(n)])
    t = rng.uniform(0.05, 0.95, size=(n, 3))
    fourth = rng.integers(0, 8, size=n)
    lam = rng.uniform(0.5, 1.5, size=n)
    margin = np.where(np.arange(n) % 3 == 0, 0.02, 0.0)
    b = grasp2d.fourth_finger_polygon_batch(
        OBJECT, edge, t, fourth_edge=fourth, lambda_=lam, margin=margin
    )
    assert isinstance(b, grasp2d.PolygonBatchResult) and len(b) == n
    for i in range(n):
        try:
            a = grasp2d.fourth_finger(
                polygon=OBJECT,
                fingers=list(zip(edge[i].tolist(), t[i], strict=True)),
                fourth_edge=int(fourth[i]),
                lambda_=float(lam[i]),
                margin=float(margin[i]),
            )
        except Grasp2dError as e:
            assert b.status[i] == 2 and str(e).split(":")[0] in b.reason[i], (i, e)
            continue
        assert b.feasible[i] == a.feasible and b.case[i] == a.case, i
        assert close(b.quality[i], a.quality), i
        if a.feasible:
            assert close(b.tau_opt[i], a.tau_opt) and close(b.t[i], a.t), i
            assert np.allclose(b.point[i], a.point, rtol=1e-12), i
        else:
            assert np.isnan(b.t[i]) and np.isnan(b.point[i]).all()
    assert b.feasible.sum() > 5


def test_fourth_finger_refused_rows_and_points():
    edge = np.array([[0, 4, 6]] * 4)
    t = np.full((4, 3), 0.5)
    b = grasp2d.fourth_finger_polygon_batch(
        OBJECT, edge, t, fourth_edge=[5, 9, 5, 5], margin=[0.0, 0.0, 100.0, 0.0],
        lambda_=[1.0, 1.0, 1.0, 0.0],
    )
    assert b.status.tolist() == [0, 2, 2, 2]
    assert b.reason[1].startswith("fourth_edge[1]: edge index 9")
    assert b.reason[2].startswith("margin[2]: ") and b.reason[3].startswith("lambda_[3]: ")
    assert isinstance(b, grasp2d.PolygonBatchResult) and b.t.flags.writeable is False
    geo = grasp2d._core.polygon_edges(OBJECT)
    s, e = geo["starts"][edge[:1]], geo["ends"][edge[:1]]
    p = grasp2d.fourth_finger_polygon_batch(OBJECT, points=s + 0.5 * (e - s), fourth_edge=[5])
    assert isinstance(p, grasp2d.PolygonBatchResult)
    assert np.allclose(p.tau_opt, b.tau_opt[:1]) and np.allclose(p.point, b.point[:1])
    with pytest.raises(Grasp2dError, match=r"^edge: must have shape \(n, 3\)"):
        grasp2d.fourth_finger_polygon_batch(OBJECT, edge[:, :2], t[:, :2], fourth_edge=[5] * 4)
    with pytest.raises(Grasp2dError, match=r"^fourth_edge: must have shape \(4\)"):
        grasp2d.fourth_finger_polygon_batch(OBJECT, edge, t, fourth_edge=[5])


def test_lambda_defaults_to_the_documents_auto():
    """No ``lambda_``: 1/r_max of the cleaned polygon, as a document without "lambda" uses,
    so the batch and the scalar call agree, and a scaled copy has the same Q."""
    edge = np.array([[0, 2, 1, 3]])
    t = np.array([[0.3, 0.6, 0.3, 0.3]])
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    out = grasp2d.check_polygon_batch(square, edge, t)
    contacts = list(zip(edge[0].tolist(), t[0].tolist(), strict=True))
    one = grasp2d.check(polygon=square.tolist(), contacts=contacts)
    assert out["quality"][0] == pytest.approx(one.quality, rel=1e-12)
    scaled = grasp2d.check_polygon_batch(square * 1e3, edge, t)
    assert scaled["quality"][0] == pytest.approx(out["quality"][0], rel=1e-9)
    fixed = grasp2d.check_polygon_batch(square, edge, t, lambda_=1.0)
    assert fixed["quality"][0] != pytest.approx(out["quality"][0], rel=1e-6)
    b = grasp2d.fourth_finger_polygon_batch(square * 1e3, edge[:, :3], t[:, :3], fourth_edge=[3])
    c = grasp2d.fourth_finger_polygon_batch(square, edge[:, :3], t[:, :3], fourth_edge=[3])
    assert b.t[0] == pytest.approx(c.t[0], rel=1e-9, abs=1e-12)
    assert b.quality[0] == pytest.approx(c.quality[0], rel=1e-9)
