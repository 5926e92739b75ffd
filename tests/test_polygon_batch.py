"""Polygon-level batches (issue 11): each row against the scalar call on the same polygon,
contacts as (edge, t) and as points, per-row λ and margin, refused rows with their status."""

from __future__ import annotations

from typing import Any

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
    p = grasp2d.fourth_finger_polygon_batch(
        OBJECT, points=s + 0.5 * (e - s), fourth_edge=[5], lambda_=1.0
    )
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
    t = np.array([[0.3, 0.6, 0.7, 0.7]])
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    out = grasp2d.check_polygon_batch(square, edge, t)
    pairs = list(zip(edge[0].tolist(), t[0].tolist(), strict=True))
    one = grasp2d.check(polygon=square.tolist(), contacts=pairs)
    assert out["quality"][0] == pytest.approx(one.quality, rel=1e-12)
    scaled = grasp2d.check_polygon_batch(square * 1e3, edge, t)
    assert scaled["quality"][0] == pytest.approx(out["quality"][0], rel=1e-9)
    fixed = grasp2d.check_polygon_batch(square, edge, t, lambda_=1.0)
    assert fixed["quality"][0] != pytest.approx(out["quality"][0], rel=1e-6)
    b = grasp2d.fourth_finger_polygon_batch(square * 1e3, edge[:, :3], t[:, :3], fourth_edge=[3])
    c = grasp2d.fourth_finger_polygon_batch(square, edge[:, :3], t[:, :3], fourth_edge=[3])
    assert b.t[0] == pytest.approx(c.t[0], rel=1e-9, abs=1e-12)
    assert b.quality[0] == pytest.approx(c.quality[0], rel=1e-9)


# A plate with two holes, a square and a triangle (issue 10): edges 0-3 the exterior, 4-7 the
# square hole, 8-10 the triangle; the holes as drawn, one clockwise and one counter-clockwise.
PLATE: dict[str, Any] = {
    "exterior": [[0, 0], [6, 0], [6, 4], [0, 4]],
    "holes": [[[1, 1], [1, 3], [3, 3], [3, 1]], [[4, 1], [5, 1], [4.5, 3]]],
}


def plate_forms() -> dict[str, object]:
    """The plate as every form the documents take: the dict, a shapely Polygon with
    interiors, WKT and GeoJSON (the same rings, so the same edge numbers)."""
    shapely = pytest.importorskip("shapely")
    poly = shapely.Polygon(PLATE["exterior"], PLATE["holes"])
    return {
        "dict": PLATE,
        "shapely": poly,
        "wkt": shapely.to_wkt(poly),
        "geojson": {"type": "Polygon", "coordinates": [
            [*PLATE["exterior"], PLATE["exterior"][0]], *([*h, h[0]] for h in PLATE["holes"])
        ]},
    }


@pytest.mark.parametrize("form", ["dict", "shapely", "wkt", "geojson"])
def test_check_rows_on_a_polygon_with_holes_equal_the_scalar_check(form: str):
    """Contacts on every ring (internal grasps among them), μ per row: each row is the scalar
    check of the same document; every form of the plate gives the same answers."""
    polygon = plate_forms()[form]
    assert len(grasp2d.load_polygon(polygon).edges) == 11
    rng = np.random.default_rng(10)
    n, k = 80, 3
    edge = rng.integers(0, 11, size=(n, k))
    edge[:20] = rng.integers(4, 11, size=(20, k))  # only the holes' edges
    t = rng.uniform(0.0, 1.0, size=(n, k))
    mu = rng.uniform(0.0, 0.8, size=n)
    mu[::7] = 0.0
    lam = rng.uniform(0.3, 2.0, size=n)
    out = grasp2d.check_polygon_batch(polygon, edge, t, mu=mu, lambda_=lam)
    assert (out["status"] == 0).all()
    for i in range(n):
        pairs = list(zip(edge[i].tolist(), t[i].tolist(), strict=True))
        a = grasp2d.check(polygon=polygon, contacts=pairs, mu=float(mu[i]), lambda_=float(lam[i]))
        assert out["force_closure"][i] == a.force_closure, i
        assert close(out["quality"][i], a.quality), (i, out["quality"][i], a.quality)
        assert out["uncertain"][i] == a.uncertain, i
    assert 0 < out["force_closure"][:20].sum() < 20  # internal grasps, some force-closure
    same = grasp2d.check_polygon_batch(PLATE, edge, t, mu=mu, lambda_=lam)
    assert np.array_equal(same["quality"], out["quality"])


def test_points_on_the_holes_are_the_same_contacts():
    rng = np.random.default_rng(11)
    edge = rng.integers(4, 11, size=(30, 3))
    t = rng.uniform(0.05, 0.95, size=(30, 3))
    geo = grasp2d._core.polygon_edges(
        np.array(PLATE["exterior"], float), None, [np.array(h, float) for h in PLATE["holes"]]
    )
    assert geo["ring"].tolist() == [0] * 4 + [1] * 4 + [2] * 3
    s, e = geo["starts"][edge], geo["ends"][edge]
    a = grasp2d.check_polygon_batch(PLATE, edge, t, mu=0.3)
    b = grasp2d.check_polygon_batch(PLATE, points=s + t[..., None] * (e - s), mu=0.3)
    assert (a["status"] == 0).all() and (b["status"] == 0).all()
    assert (a["force_closure"] == b["force_closure"]).all()
    assert np.allclose(a["quality"], b["quality"], rtol=1e-9, atol=1e-12)


def test_mu_per_row_equals_one_mu_and_bad_rows_are_named():
    edge, t = random_contacts(12, 3, seed=12)
    one = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=0.4)
    per = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=np.full(12, 0.4))
    assert np.array_equal(one["quality"], per["quality"])
    assert np.array_equal(one["force_closure"], per["force_closure"])
    mu = np.full(12, 0.4)
    mu[2], mu[5], mu[7] = -0.1, np.nan, np.inf
    out = grasp2d.check_polygon_batch(OBJECT, edge, t, mu=mu)
    assert out["status"].tolist() == [0, 0, 2, 0, 0, 2, 0, 2, 0, 0, 0, 0]
    assert out["reason"][2].startswith("mu[2]: must be non-negative")
    assert out["reason"][5].startswith("mu[5]: ") and out["reason"][7].startswith("mu[7]: ")
    keep = np.array([0, 1, 3, 4, 6, 8, 9, 10, 11])
    assert np.array_equal(out["quality"][keep], one["quality"][keep])
    with pytest.raises(Grasp2dError, match=r"^mu: must be a number or have shape \(12,\)"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, mu=[0.1, 0.2])
    with pytest.raises(Grasp2dError, match=r"^mu: "):
        grasp2d.check_polygon_batch(OBJECT, edge, t, mu=np.full(12, True))
    with pytest.raises(Grasp2dError, match=r"^mu: "):
        grasp2d.check_polygon_batch(OBJECT, edge, t, mu="0.3")
    with pytest.raises(Grasp2dError, match=r"^mu: must be a finite number"):
        grasp2d.check_polygon_batch(OBJECT, edge, t, mu=float("nan"))


def test_fourth_finger_rows_on_a_polygon_with_holes_equal_the_scalar_call():
    shapely = pytest.importorskip("shapely")
    polygon = shapely.Polygon(PLATE["exterior"], PLATE["holes"])
    rng = np.random.default_rng(13)
    n = 40
    edge = np.array([rng.choice(11, size=3, replace=False) for _ in range(n)])
    edge[:10] = [rng.choice(np.arange(4, 11), size=3, replace=False) for _ in range(10)]
    t = rng.uniform(0.05, 0.95, size=(n, 3))
    fourth = rng.integers(0, 11, size=n)
    fourth[:10] = rng.integers(4, 11, size=10)
    margin = np.where(np.arange(n) % 4 == 0, 0.05, 0.0)
    b = grasp2d.fourth_finger_polygon_batch(polygon, edge, t, fourth_edge=fourth, margin=margin)
    for i in range(n):
        a = grasp2d.fourth_finger(
            polygon=polygon,
            fingers=list(zip(edge[i].tolist(), t[i].tolist(), strict=True)),
            fourth_edge=int(fourth[i]),
            margin=float(margin[i]),
        )
        assert b.status[i] in (0, 1) and b.feasible[i] == a.feasible and b.case[i] == a.case, i
        assert close(b.quality[i], a.quality), i
        if a.feasible:
            assert close(b.tau_opt[i], a.tau_opt) and close(b.t[i], a.t), i
            assert np.allclose(b.point[i], a.point, rtol=1e-12), i
    assert b.feasible.sum() > 3 and b.feasible[:10].sum() >= 1


def test_bad_holes_are_refused_by_name():
    """A hole outside the exterior, crossing it or too small to be a ring: the error of the
    documents, naming the hole; an edge index past the last hole's edge refuses its row."""
    ext = PLATE["exterior"]
    with pytest.raises(Grasp2dError, match=r"^polygon\.holes\[0\]: lies outside"):
        grasp2d.check_polygon_batch(
            {"exterior": ext, "holes": [[[10, 1], [11, 1], [11, 2]]]}, [[0, 1, 2]], [[0.5] * 3]
        )
    with pytest.raises(Grasp2dError, match=r"^polygon\.holes\[0\]: crosses or touches"):
        grasp2d.fourth_finger_polygon_batch(
            {"exterior": ext, "holes": [[[5, 1], [7, 1], [7, 2]]]},
            [[0, 1, 2]],
            [[0.5] * 3],
            fourth_edge=[3],
        )
    with pytest.raises(Grasp2dError, match=r"^polygon\.holes\[0\]"):
        grasp2d.check_polygon_batch(
            {"exterior": ext, "holes": [[[1, 1], [2, 1]]]}, [[0, 1, 2]], [[0.5] * 3]
        )
    out = grasp2d.check_polygon_batch(PLATE, [[0, 1, 11], [8, 9, 10]], [[0.5] * 3] * 2, mu=0.5)
    assert out["status"].tolist() == [2, 0]
    assert out["reason"][0].startswith("edge[0, 2]: edge index 11 is out of range")
