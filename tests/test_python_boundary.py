"""The direct path of the Python API (``_core.solve``: the document as Python values into the
JSON front end, the answer back as Python objects) equals the JSON text path (``json.loads(
_core.run(command, json.dumps(doc)))``) bit for bit, and refuses what it refuses with the
same message (issue 25, item 3).

Bit for bit: both answers are compared by their ``json.dumps``, which tells -0.0 from 0.0
and 1 from 1.0 and writes every float's shortest round-trip decimal. The documents: the
papers' worked examples of every command, arrays of problems, and random documents (fixed
seeds) made by changing the examples' values, keys and shapes, most of them invalid, so
that the errors are compared too.
"""

from __future__ import annotations

import copy
import json
import math
import random
from typing import Any

import numpy as np
import pytest

import grasp2d
from conftest import paper_problems
from grasp2d import Grasp2dError, _core, api
from grasp2d._document import dumps

SQUARE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
PAPER_REGIONS = {
    "mu": 0.3,
    "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278},
    ],
}
L_SHAPE = [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]


def examples() -> list[tuple[str, Any]]:
    """(command, document) of every command, the papers' examples first."""
    out: list[tuple[str, Any]] = [("fourth-finger", doc) for _, doc in paper_problems()]
    out += [
        ("fourth-finger", {**paper_problems()[2][1], "samples": 7, "lambda": 2.0}),
        (
            "fourth-finger",
            {
                "polygon": grasp2d.paper_object().tolist(),
                "fingers": [{"edge": 0, "t": 0.3}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
                "fourth_edge": 5,
            },
        ),
        ("regions", PAPER_REGIONS),
        ("regions", {**PAPER_REGIONS, "convention": "exact", "margin": 0.01}),
        ("regions", {"polygon": L_SHAPE, "edges": [0, 2, 4, 5], "mu": 0.2}),
        ("regions", {"polygon": L_SHAPE, "edges": [0, 3, 5], "reachable_only": True}),
        (
            "check",
            {
                "contacts": [
                    {"theta": 0.0, "tau": 0.2},
                    {"theta": 2.774, "tau": 1.0},
                    {"theta": 1.5708, "tau": 0.4},
                    {"theta": 4.112, "tau": -0.9384},
                ],
                "metrics": ["l1", "volume", "isotropy"],
            },
        ),
        ("check", {"wrenches": [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]}),
        (
            "check",
            {
                "polygon": SQUARE,
                "mu": 0.5,
                "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}],
            },
        ),
        (
            "check",
            {
                "polygon": SQUARE,
                "mu": 0.5,
                "jaw": {"angle": 0.0, "offset": 0.3},
                "gripper": {"type": "parallel-jaw", "max_opening": 2},
            },
        ),
        ("polygon", {"polygon": [[0, 0], [2, 0], [4, 0], [4, 3], [0, 3], [0, 0]]}),
        ("polygon", {"polygon": "POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1))"}),
        ("polygon", {"polygon": {"exterior": L_SHAPE, "holes": []}, "simplify": 0.1}),
        ("polygon", {"polygon": L_SHAPE, "center_of_mass": [0.5, 0.5]}),
        ("synthesize", {"polygon": SQUARE, "fingers": 3, "mu": 0.3}),
        ("synthesize", {"polygon": SQUARE, "fingers": 2, "mu": 0.5, "objective": "min_mu"}),
    ]
    return out


def via_text(command: str, doc: Any) -> Any:
    """The JSON text path, as the API ran before: the outcome (the answer or the error)."""
    try:
        return json.loads(_core.run(command, dumps(doc)))
    except Grasp2dError as e:
        return ("error", type(e).__name__, str(e), e.field, e.reason)


def direct(command: str, doc: Any) -> Any:
    """The API's path now (``_core.solve``, the text only for what it leaves): the outcome."""
    try:
        return api._solve(command, doc)
    except Grasp2dError as e:
        return ("error", type(e).__name__, str(e), e.field, e.reason)


def timeless(outcome: Any) -> str:
    """``json.dumps`` of the outcome without a synthesis's clock readings."""
    if isinstance(outcome, dict):
        outcome = {k: v for k, v in outcome.items() if k != "trace"}
        if isinstance(outcome.get("stats"), dict):
            outcome["stats"] = {k: v for k, v in outcome["stats"].items() if k != "seconds"}
    if isinstance(outcome, list):
        return json.dumps([json.loads(timeless(o)) for o in outcome])
    return json.dumps(outcome)


@pytest.mark.parametrize(("command", "doc"), examples())
def test_the_examples_are_answered_bit_for_bit_as_through_json(command: str, doc: Any):
    assert _core.solve(command, doc) is not NotImplemented
    assert timeless(direct(command, doc)) == timeless(via_text(command, doc))
    # The JSON text through solve gives the same objects too.
    assert timeless(_core.solve(command, json.dumps(doc))) == timeless(via_text(command, doc))


def test_arrays_of_problems_as_through_json():
    for command in _core.COMMANDS:
        docs = [d for c, d in examples() if c == command][:4]
        assert timeless(direct(command, docs)) == timeless(via_text(command, docs))
        broken = [*docs, {"nonsense": 1}]
        out = direct(command, broken)
        assert out == via_text(command, broken)
        assert out[2].startswith(f"[{len(docs)}].")
    assert direct("regions", []) == via_text("regions", [])
    # The fourth-finger samples of the whole array are counted before anything is solved.
    many = [{**paper_problems()[2][1], "samples": 600_000}] * 20
    assert direct("fourth-finger", many) == via_text("fourth-finger", many)
    assert "samples" in direct("fourth-finger", many)[2]


def test_an_unknown_command_is_refused_alike():
    assert direct("nope", {}) == via_text("nope", {})
    assert direct("nope", [{}]) == via_text("nope", [{}])


# --- random documents ------------------------------------------------------------------

ODD = [
    0,
    -0.0,
    1,
    -1,
    2.5,
    1e308,
    -1e308,
    5e-324,
    2**63 - 1,
    2**63,
    2**64 - 1,
    -(2**63),
    True,
    False,
    None,
    "",
    "x",
    "auto",
    "paper",
    "exact",
    "é\u001b\u202e",
    [],
    [0],
    [1.0, 2.0],
    [[0, 0], [1, 0]],
    {},
    {"a": 1},
    {"file": 1},
]
KEYS = ["mu", "lambda", "margin", "samples", "convention", "edges", "fingers", "x", "tau_mni"]


def mutate(doc: Any, rnd: random.Random, depth: int = 0) -> Any:
    """The document with one value, key or shape changed somewhere (random but seeded)."""
    if isinstance(doc, dict) and doc and rnd.random() < 0.8:
        key = rnd.choice(list(doc))
        roll = rnd.random()
        out = dict(doc)
        if roll < 0.15:
            del out[key]
        elif roll < 0.25:
            out[rnd.choice(KEYS)] = rnd.choice(ODD)
        elif roll < 0.55 or depth > 4:
            out[key] = copy.deepcopy(rnd.choice(ODD))
        else:
            out[key] = mutate(doc[key], rnd, depth + 1)
        return out
    if isinstance(doc, list) and doc and rnd.random() < 0.8:
        i = rnd.randrange(len(doc))
        items = list(doc)
        roll = rnd.random()
        if roll < 0.15:
            del items[i]
        elif roll < 0.25:
            items.append(copy.deepcopy(items[i]))
        elif roll < 0.45:
            items[i] = copy.deepcopy(rnd.choice(ODD))
        else:
            items[i] = mutate(doc[i], rnd, depth + 1)
        return items
    if isinstance(doc, float) and rnd.random() < 0.7:
        return doc * rnd.choice([-1.0, 0.5, 2.0, 1e6, 1e-6]) + rnd.uniform(-1, 1)
    return copy.deepcopy(rnd.choice(ODD))


@pytest.mark.parametrize("seed", range(4))
def test_random_documents_give_the_same_answer_or_error(seed: int):
    rnd = random.Random(seed)
    cases = [(c, d) for c, d in examples() if c != "synthesize"]
    taken = 0
    for _ in range(150):
        command, doc = rnd.choice(cases)
        for _ in range(rnd.randint(1, 3)):
            doc = mutate(doc, rnd)
        if rnd.random() < 0.1:
            doc = [doc, mutate(doc, rnd)]
        if isinstance(doc, str) or "samples" in json.dumps(doc):
            # A str is the JSON text itself, for both.
            continue  # a mutated count of samples can ask for minutes of work
        assert timeless(direct(command, doc)) == timeless(via_text(command, doc)), (command, doc)
        try:
            taken += _core.solve(command, doc) is not NotImplemented
        except Grasp2dError:
            taken += 1  # refused by the front end, on the direct path
    assert taken > 100  # most went the direct way


# --- what the direct path leaves to the JSON text --------------------------------------


@pytest.mark.parametrize(
    "doc",
    [
        {"contacts": [{"theta": math.nan, "tau": 0.0}]},
        {"contacts": [{"theta": math.inf, "tau": 0.0}]},
        {"contacts": [{"theta": np.float32(1.0), "tau": np.int64(2)}]},
        {"contacts": [{"theta": "\ud800", "tau": 0.0}]},
        {"contacts": [{1: 0.0}]},
        {"contacts": [{"theta": 2**70, "tau": 0.0}]},
        {"contacts": np.array([[0.0, math.nan]])},
        {"polygon": {"file": "missing.svg"}, "contacts": []},
    ],
)
def test_values_json_cannot_hold_go_the_text_path(doc: dict):
    assert _core.solve("check", doc) is NotImplemented


def test_the_api_names_the_field_as_before():
    with pytest.raises(Grasp2dError) as e:
        grasp2d.fourth_finger(
            fingers=[(0.0, 0.2), (math.nan, 1.0), (1.57, 0.4)], fourth=(4.1, -2.4, -0.1)
        )
    assert str(e.value) == "fingers[1].alpha: must be a finite number, got nan"
    with pytest.raises(Grasp2dError) as e:
        grasp2d.regions(contacts=[(1.57, -0.6, 2.2, 0.3)] * 3, mu=-1)
    assert str(e.value).startswith("mu: ")
    with pytest.raises(Grasp2dError) as e:
        grasp2d.run("check", {"contacts": [{"theta": 0, "tau": 0, "tua_t": 1}]})
    assert str(e.value).startswith("contacts[0].tua_t: unknown field")
    deep: list = []
    for _ in range(120):
        deep = [deep]
    with pytest.raises(Grasp2dError, match="nested more than 100 levels"):
        grasp2d.run("check", {"wrenches": deep})
    loop: list = []
    loop.append(loop)
    with pytest.raises(Grasp2dError, match="contains itself"):
        grasp2d.run("check", {"wrenches": loop})


def test_numpy_values_are_read_as_their_tolist():
    rng = np.random.default_rng(5)
    ring = 100.0 * np.array(L_SHAPE, dtype=float) + rng.normal(0, 1.0, (6, 2))
    for polygon in (
        ring,
        ring.astype(np.int64),
        ring[::-1],
        ring.T.copy().T,
        np.asfortranarray(ring),
    ):
        doc = {"polygon": polygon}
        assert json.dumps(_core.solve("polygon", doc)) == json.dumps(
            json.loads(_core.run("polygon", dumps(doc)))
        )
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    for w in (cube, cube.astype(np.int64), cube[:, ::-1]):
        assert _core.solve("check", {"wrenches": w}) == json.loads(
            _core.run("check", dumps({"wrenches": w}))
        )
    flags = {"polygon": L_SHAPE, "edges": np.array([0, 3, 5]), "reachable_only": np.bool_(True)}
    assert _core.solve("regions", flags) is NotImplemented  # a numpy scalar
    assert grasp2d.run("regions", flags) == grasp2d.run(
        "regions", {**flags, "edges": [0, 3, 5], "reachable_only": True}
    )


def test_a_polygon_file_is_still_read(tmp_path):
    path = tmp_path / "part.wkt"
    path.write_text("POLYGON ((0 0, 2 0, 2 1, 0 1, 0 0))")
    a = grasp2d.polygon({"file": str(path)})
    assert a.area == 2.0


def test_a_large_answer_is_the_same_and_leaves_the_collector_as_it_was():
    import gc

    contacts = [
        {
            "theta": 2 * math.pi * k / 12 + 0.1 * math.sin(k),
            "tau_min": -1.0 + 0.1 * k,
            "tau_max": 0.5 + 0.1 * k,
        }
        for k in range(12)
    ]
    doc = {"contacts": contacts}  # 315 grasps: beyond the collector's pause threshold
    assert timeless(direct("regions", doc)) == timeless(via_text("regions", doc))
    assert gc.isenabled()
    gc.disable()
    try:
        assert _core.solve("regions", doc)["grasps"]
        assert not gc.isenabled()
    finally:
        gc.enable()
