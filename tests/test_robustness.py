"""Robustness (issue 5): no document crashes grasp2d, answers never hold NaN or inf.

Random JSON values, mutations of valid documents (a field deleted, a value replaced by
anything, the text truncated) and oversized inputs go through the Rust front end, the
Python API and the command line. Each must give either a valid answer or a clear error
naming a field: exit 0 with JSON on stdout, or exit 2 with one line on stderr and nothing
on stdout — never a traceback.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import resource
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import grasp2d
from grasp2d import _core, cli
from strategies import json_values, keys, numbers

COMMANDS = ("fourth-finger", "regions", "check")

FOURTH = {
    "fingers": [
        {"alpha": 0.0, "tau": 0.2},
        {"alpha": 2.774, "tau": 1.0},
        {"alpha": 1.570, "tau": 0.4},
    ],
    "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160},
}
OCTAGON = grasp2d.paper_object().tolist()
VALID = {
    "fourth-finger": [
        FOURTH,
        {
            "polygon": OCTAGON,
            "center_of_mass": [0, 0],
            "fingers": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 4, "t": 0.5}],
            "fourth_edge": 5,
            "margin": 0.05,
            "samples": 5,
        },
    ],
    "regions": [
        {
            "mu": 0.3,
            "contacts": [
                {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
                {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
                {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278},
            ],
        },
        {"polygon": OCTAGON, "mu": 0.3, "edges": [6, 5, 1]},
    ],
    "check": [
        {
            "mu": 0.3,
            "contacts": [
                {"theta": 1.570, "tau": 0.1, "tau_t": 0.331},
                {"theta": 4.112, "tau": -1.0, "tau_t": 0.083},
                {"theta": 4.957, "tau": 0.5, "tau_t": 0.278},
            ],
        },
        {"polygon": OCTAGON, "contacts": [{"edge": i, "t": 0.3} for i in range(8)]},
    ],
}


def finite_everywhere(value) -> bool:
    """No NaN or infinity anywhere in a parsed answer."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(finite_everywhere(v) for v in value)
    if isinstance(value, dict):
        return all(finite_everywhere(v) for v in value.values())
    return True


def strict_loads(text: str):
    """json.loads that refuses the NaN/Infinity tokens Python would otherwise accept."""

    def refuse(token):
        raise AssertionError(f"non-finite token {token} in an answer")

    return json.loads(text, parse_constant=refuse)


def core_outcome(command: str, text: str) -> str:
    """'ok' or 'error' from the Rust front end; anything else fails the test."""
    try:
        answer = _core.run(command, text)
    except grasp2d.Grasp2dError as e:
        assert ": " in str(e), f"error without a field: {e}"
        return "error"
    parsed = strict_loads(answer)
    assert finite_everywhere(parsed), answer
    return "ok"


def mutate(doc, data) -> object:
    """One random edit deep inside a document: replace, delete or add a field."""
    doc = json.loads(json.dumps(doc))
    node = doc
    for _ in range(data.draw(st.integers(0, 3))):
        if isinstance(node, dict) and node:
            node = node[data.draw(st.sampled_from(sorted(node)))]
        elif isinstance(node, list) and node:
            node = node[data.draw(st.integers(0, len(node) - 1))]
    action = data.draw(st.sampled_from(["replace", "delete", "add"]))
    if isinstance(node, dict) and node:
        key = data.draw(st.sampled_from(sorted(node)))
        if action == "delete":
            del node[key]
        elif action == "replace":
            node[key] = data.draw(json_values)
        else:
            node[data.draw(keys)] = data.draw(json_values)
    elif isinstance(node, list) and node:
        i = data.draw(st.integers(0, len(node) - 1))
        if action == "delete":
            del node[i]
        elif action == "replace":
            node[i] = data.draw(json_values)
        else:
            node.append(data.draw(json_values))
    return doc


@pytest.mark.parametrize("command", COMMANDS)
@settings(max_examples=300)
@given(value=json_values)
def test_any_json_value_is_an_answer_or_a_named_error(command: str, value):
    core_outcome(command, json.dumps(value))


@pytest.mark.parametrize("command", COMMANDS)
@settings(max_examples=400)
@given(data=st.data())
def test_mutated_documents_are_answers_or_named_errors(command: str, data):
    doc = data.draw(st.sampled_from(VALID[command]))
    core_outcome(command, json.dumps(mutate(doc, data)))


@pytest.mark.parametrize("command", COMMANDS)
@settings(max_examples=200)
@given(data=st.data())
def test_truncated_and_garbled_text_is_a_named_error(command: str, data):
    text = json.dumps(data.draw(st.sampled_from(VALID[command])))
    cut = data.draw(st.integers(0, len(text) - 1))
    garbage = data.draw(st.text(max_size=3))
    assert core_outcome(command, text[:cut] + garbage) in ("ok", "error")
    assert core_outcome(command, text[:cut]) == "error"


@pytest.mark.parametrize("command", COMMANDS)
def test_valid_documents_give_finite_answers(command: str):
    for doc in VALID[command]:
        assert core_outcome(command, json.dumps(doc)) == "ok"


def cli_run(command: str, text: str) -> tuple[int, str, str]:
    """grasp2d COMMAND FILE in-process: (exit status, stdout, stderr)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "doc.json"
        path.write_text(text, encoding="utf-8")
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = cli.main([command, str(path)])
    return status, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("command", COMMANDS)
@settings(max_examples=100)
@given(data=st.data())
def test_cli_exit_codes_and_streams(command: str, data):
    doc = mutate(data.draw(st.sampled_from(VALID[command])), data)
    status, out, err = cli_run(command, json.dumps(doc))
    assert status in (0, 2), (status, err)
    if status == 0:
        assert err == ""
        assert finite_everywhere(strict_loads(out))
    else:
        assert out == "", "no partial output on bad input"
        assert err.startswith("grasp2d: error: ") and err.count("\n") == 1, err
        assert "Traceback" not in err


@settings(max_examples=150)
@given(
    fingers=st.lists(st.tuples(numbers, numbers), min_size=0, max_size=4),
    fourth=st.tuples(numbers, numbers, numbers),
    margin=numbers,
)
def test_python_api_raises_only_grasp2d_error(fingers, fourth, margin):
    try:
        answer = grasp2d.fourth_finger(fingers=fingers, fourth=fourth, margin=margin)
    except grasp2d.Grasp2dError:
        return
    assert finite_everywhere(answer.to_dict())


@pytest.mark.parametrize(
    ("command", "doc", "message"),
    [
        (
            "fourth-finger",
            {"fingers": [{"alpha": 0, "tau": 0}] * 100_000, "fourth": FOURTH["fourth"]},
            "fingers: needs exactly 3",
        ),
        (
            "regions",
            {"contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}] * 10_000},
            "contacts: has 10000 contacts, above the limit of 64",
        ),
        (
            "check",
            {"contacts": [{"theta": 0, "tau": 0}] * 5_000},
            "contacts: has 5000 contacts, above the limit of 1000",
        ),
        ("fourth-finger", [FOURTH] * 20_000 + [{"fingers": 1}], "[20000].fingers"),
    ],
)
def test_huge_arrays_are_refused_with_the_limit(command: str, doc, message: str):
    with pytest.raises(grasp2d.Grasp2dError, match=message.replace("[", r"\[").replace("]", r"\]")):
        _core.run(command, json.dumps(doc))


def test_large_array_of_problems_is_answered():
    answers = json.loads(_core.run("fourth-finger", json.dumps([FOURTH] * 20_000)))
    assert len(answers) == 20_000
    assert {round(a["tau_opt"], 3) for a in answers} == {-0.938}


@pytest.mark.skipif(sys.platform != "linux", reason="ru_maxrss is in KiB on Linux")
def test_batch_of_a_million_problems_stays_within_its_arrays():
    n = 1_000_000
    rng = np.random.default_rng(5)
    alpha = rng.uniform(0, 2 * np.pi, (n, 4))
    tau = rng.uniform(-2, 2, (n, 3))
    lo = rng.uniform(-3, 2, n)
    tau4 = np.column_stack([lo, lo + rng.uniform(0.05, 3, n)])
    inputs = alpha.nbytes + tau.nbytes + tau4.nbytes
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    result = grasp2d.fourth_finger_batch(alpha, tau, tau4)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    outputs = sum(
        getattr(result, f).nbytes for f in ("tau_opt", "quality", "case", "feasible", "q_f")
    )
    assert result.tau_opt.shape == (n,)
    assert np.isfinite(result.quality).all()
    assert np.isfinite(result.tau_opt[result.feasible]).all()
    # Peak growth: the result arrays plus at most one copy of the inputs, nothing per problem
    # beyond that (the Rust loop writes straight into preallocated arrays).
    growth = after - before
    assert growth < 2 * (inputs + outputs) + 64 * 2**20, (growth, inputs, outputs)


@pytest.mark.skipif(sys.platform != "linux", reason="ru_maxrss is in KiB on Linux")
def test_a_refused_row_does_not_widen_every_reason():
    # One long reason once made numpy's str array that wide for every row (160 MB for 10⁶).
    n = 400_000
    rng = np.random.default_rng(6)
    alpha = rng.uniform(0, 2 * np.pi, (n, 4))
    tau = rng.uniform(-2, 2, (n, 3))
    lo = rng.uniform(-3, 2, n)
    tau4 = np.column_stack([lo, lo + rng.uniform(0.05, 3, n)])
    tau4[7] = [1.0, 0.0]
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    result = grasp2d.fourth_finger_batch(alpha, tau, tau4)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    assert result.status[7] == 2 and result.reason[7].startswith("tau4_range[7]")
    assert result.reason.dtype == object and result.reason.nbytes == 8 * n
    assert result.reason[0] == "" and (result.status == 2).sum() == 1
    outputs = sum(
        getattr(result, f).nbytes for f in result.__dataclass_fields__ if f != "reason"
    )
    inputs = alpha.nbytes + tau.nbytes + tau4.nbytes
    assert after - before < inputs + outputs + 8 * n + 64 * 2**20, (after - before, outputs)
