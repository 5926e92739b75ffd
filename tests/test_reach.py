"""Issue 10, reachability through the Python API and the command line: contacts say whether a
finger along the normal reaches them (checked against a ray test written here with shapely), and
``regions(reachable_only=True)`` keeps every region on reachable contacts."""

from __future__ import annotations

import json

import numpy as np
import pytest
from shapely.geometry import LineString
from shapely.geometry import Polygon as ShapelyPolygon

import grasp2d
from conftest import run_script

# A "G": a C opening to the right with a bar rising from its lower arm into the cavity.
G = [[0, 0], [5, 0], [5, 2.2], [3.5, 2.2], [3.5, 1.8], [4.2, 1.8], [4.2, 1], [1, 1], [1, 4],
     [5, 4], [5, 5], [0, 5]]


def ray_free(vertices, point, normal) -> bool:
    """Independent ray test: the open ray from ``point`` along the outward ``normal`` meets
    the polygon's boundary only at ``point`` itself."""
    poly = ShapelyPolygon(vertices)
    p = np.asarray(point, dtype=float)
    far = p + 100.0 * np.asarray(normal)
    hit = LineString([p + 1e-9 * np.asarray(normal), far]).intersection(poly.exterior)
    return hit.is_empty


def test_contacts_of_a_g_against_a_ray_test():
    rng = np.random.default_rng(3)
    a = grasp2d.polygon(G)
    seen = set()
    for _ in range(200):
        e = int(rng.integers(len(G)))
        t = float(rng.uniform(0.02, 0.98))
        c = grasp2d.check(polygon=G, contacts=[(e, t)])
        contact = c.contacts[0]
        normal = -np.array(a.edges[e].normal)  # the answer's normal is inward
        assert contact.reachable == ray_free(G, contact.point, normal), (e, t)
        seen.add(contact.reachable)
    assert seen == {True, False}


def test_regions_reachable_only_through_python_and_the_cli(tmp_path):
    # The cavity's back wall (edge 7, x = 1) is partly behind the bar (y ∈ [1, 2.2]).
    edges = [7, 0, 11, 9]
    a = grasp2d.regions(polygon=G, edges=edges, mu=0.4)
    b = grasp2d.regions(polygon=G, edges=edges, mu=0.4, reachable_only=True)
    assert "reachable_ranges" not in a.to_dict()
    lo, hi = b.reachable_t[0]
    assert 0 < lo < hi <= 1
    for g in b.to_dict()["grasps"]:
        for k, (p, q) in enumerate(g["points"]):
            # Inside the part it was held to, and reachable inside (its ends may be grazed).
            t0, t1 = sorted(g["t"][k])
            r0, r1 = b.reachable_t[k]
            assert r0 - 1e-12 <= t0 <= t1 <= r1 + 1e-12
            if t1 - t0 > 1e-9:
                mid = (np.asarray(p) + np.asarray(q)) / 2
                c = grasp2d.check(polygon=G, contacts=[{"point": mid.tolist()}])
                assert c.contacts[0].reachable, (k, mid)
    assert (b.best.min_length if b.best else 0) <= a.best.min_length + 1e-12
    path = tmp_path / "g.json"
    path.write_text(json.dumps({"polygon": G, "edges": edges, "mu": 0.4, "reachable_only": True}))
    r = run_script("regions", str(path))
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == b.to_dict()
    with pytest.raises(grasp2d.Grasp2dError, match=r"^reachable_only: only applies with polygon"):
        grasp2d.regions(contacts=[(0, 0, 1)], reachable_only=True)


def test_regions_margin_is_the_ranges_shrunk():
    contacts = [(1.570, -0.603, 2.196, 0.331), (4.112, -2.463, -0.160, 0.083),
                (4.957, 0.032, 1.204, 0.278)]
    m = 0.1
    a = grasp2d.regions(mu=0.3, contacts=contacts, margin=m)
    b = grasp2d.regions(mu=0.3, contacts=[(t, lo + m, hi - m, tt) for t, lo, hi, tt in contacts])
    assert a.to_dict() == b.to_dict()
    with pytest.raises(grasp2d.Grasp2dError, match=r"^margin: 0.6 leaves no room on contact 3"):
        grasp2d.regions(mu=0.3, contacts=contacts, margin=0.6)
    sq = [[0, 0], [2, 0], [2, 1], [0, 1]]
    r = grasp2d.regions(polygon=sq, edges=[0, 2], mu=0.5, margin=0.2)
    for g in r.to_dict()["grasps"]:
        for t0, t1 in g["t"]:
            assert min(t0, t1) >= 0.1 - 1e-12 and max(t0, t1) <= 0.9 + 1e-12
