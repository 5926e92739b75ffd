"""Bad input reported as it should be (issue 8, items 8–10): printable, bounded error text;
Grasp2dError (naming the argument) instead of Python's own errors; duplicate keys, a byte
order mark, ``demo --out`` into a user's directory, a margin of half the edge."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

import grasp2d
from conftest import batch_arrays, paper_problems, run_script
from grasp2d import _core, cli

CASE3 = paper_problems()[2][1]
FINGERS = [(f["alpha"], f["tau"]) for f in CASE3["fingers"]]
FOURTH = (CASE3["fourth"]["alpha"], CASE3["fourth"]["tau_min"], CASE3["fourth"]["tau_max"])
ALPHA, TAU, RANGE = batch_arrays([CASE3])


def error_line(r) -> str:
    assert r.returncode == 2 and r.stdout == b"", r.stderr
    lines = r.stderr.split(b"\n")
    assert len(lines) == 2 and lines[1] == b"", r.stderr
    return lines[0].decode()


# --- item 8: error text is escaped and cut ------------------------------------------------


def test_control_characters_in_a_key_do_not_reach_the_terminal():
    doc = b'{"\\u001b[2J\\u001b]0;pwned\\u0007\\u0000x": 1}'
    r = run_script("check", "-", stdin=doc)
    line = error_line(r)
    assert not any(ord(c) < 0x20 or 0x7F <= ord(c) < 0xA0 for c in line), ascii(line)
    escaped = "\\u001b[2J\\u001b]0;pwned\\u0007\\u0000x"
    assert line.startswith(f"grasp2d: error: {escaped}: unknown field")
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("check", doc.decode())
    assert "\x1b" not in str(e.value) and "\x00" not in str(e.value)
    assert e.value.field.startswith("\\u001b[2J")


def test_bidirectional_controls_are_escaped():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("check", '{"a\u202eb": 1}')
    assert str(e.value).startswith("a\\u202eb: unknown field")


def test_a_huge_value_gives_a_short_error_line(tmp_path: Path):
    # A 26 MB document gave a 22.9 MB error line (the whole array, echoed).
    doc = tmp_path / "huge.json"
    doc.write_text(
        json.dumps({"polygon": [[0, 0], [1, 0], list(range(3_000_000))], "contacts": []})
    )
    assert doc.stat().st_size > 20_000_000
    line = error_line(run_script("check", str(doc)))
    assert line.startswith("grasp2d: error: polygon[2]: must be a point [x, y], got [0,1,2,")
    assert line.endswith("…") and len(line) < 200


def test_a_huge_key_is_cut():
    key = "k" * 1_000_000
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("check", json.dumps({key: 1}))
    assert str(e.value).startswith("k" * 64 + "…: unknown field")
    assert len(str(e.value)) < 300
    # Inside a path, and through the Python document builder.
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.run("fourth-finger", [{**CASE3, "fourth": {**CASE3["fourth"], key: 1}}])
    assert str(e.value).startswith("[0].fourth." + "k" * 64 + "…: unknown field")


def test_the_cli_escapes_and_cuts_what_it_prints_itself(tmp_path: Path):
    name = "\x1b[31mred" + "x" * 5000 + ".json"
    r = run_script("check", str(tmp_path / name))
    line = error_line(r)
    assert "\x1b" not in line and "\\u001b[31mred" in line
    # Cut after MAX_ERROR_CHARS characters of the message (an escape adds 5 to that).
    assert len(line) <= len("grasp2d: error: ") + cli.MAX_ERROR_CHARS + 5 + 1
    assert cli.printable("a\x07b\x00c\u2066d\n e") == "a\\u0007b\\u0000c\\u2066d e"
    assert cli.printable("x" * 10, limit=4) == "xxxx…"


# --- item 9: Python's own errors become Grasp2dError naming the argument -------------------


def self_containing() -> list:
    x: list = []
    x.append(x)
    return x


def deep(n: int) -> list:
    out: list = []
    inner = out
    for _ in range(n):
        inner.append([])
        inner = inner[0]
    return out


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: grasp2d.regions(polygon=deep(100_000), edges=[0]), "polygon" + "[0]" * 99),
        (lambda: grasp2d.check(contacts=[(0, 1)], polygon=self_containing()), "polygon[0]"),
        (lambda: grasp2d.run("check", {"contacts": [], "x": {"y": self_containing()}}), "x.y[0]"),
        (lambda: grasp2d.run("check", {"contacts": [], "convention": "\ud800"}), "convention"),
        (lambda: grasp2d.run("check", {"a\udcff": 1}), "a\\udcff"),
        (lambda: grasp2d.run("check", '{"a\ud800": 1}'), "document"),
        (lambda: grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, lambda_=10**400), "lambda"),
        (lambda: grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, margin=10**400), "margin"),
        (lambda: grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, lambda_=10**30), "lambda"),
        (lambda: _core.run("check", 5), "document"),  # type: ignore[arg-type]
        (lambda: _core.run(None, "{}"), "command"),  # type: ignore[arg-type]
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE, lambda_=10**400), "lambda_"),
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE, margin=10**400), "margin"),
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE, lambda_="1.5"), "lambda_"),  # type: ignore[arg-type]
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE, lambda_=True), "lambda_"),
        (lambda: _core.fourth_finger_batch(ALPHA, TAU, RANGE, 10**400), "lambda_"),
        (lambda: _core.fourth_finger_batch(ALPHA, TAU, RANGE, 1.0, "0"), "margin"),  # type: ignore[arg-type]
        (lambda: grasp2d.fourth_finger_batch([[10**400, 0, 0, 0]], TAU, RANGE), "alpha"),
        (lambda: grasp2d.fourth_finger_batch(ALPHA + 1j, TAU, RANGE), "alpha"),
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU > 0, RANGE), "tau"),
        (lambda: grasp2d.fourth_finger_batch(ALPHA, TAU.astype(str), RANGE), "tau"),
        (
            lambda: grasp2d.fourth_finger_batch(
                ALPHA, TAU, np.array([["2020-01-01", "2020-01-02"]], dtype="datetime64[D]")
            ),
            "tau4_range",
        ),
        (
            lambda: grasp2d.fourth_finger_batch(
                np.ma.masked_array(ALPHA, mask=[[True, False, False, False]]), TAU, RANGE
            ),
            "alpha",
        ),
        (lambda: grasp2d.fourth_finger_batch(self_containing(), TAU, RANGE), "alpha"),
        (lambda: grasp2d.fourth_finger_batch([[0, 1, 2, "3"]], TAU, RANGE), "alpha"),
    ],
)
def test_python_errors_become_grasp2d_error_naming_the_argument(call, field: str):
    with pytest.raises(grasp2d.Grasp2dError) as e:
        call()
    assert e.value.field == field, str(e.value)
    assert str(e.value).startswith(f"{field}: ")
    str(e.value).encode("utf-8")  # printable: no lone surrogate in the message


def test_real_numbers_of_every_kind_are_still_accepted():
    expect = grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE).tau_opt
    for alpha in (ALPHA.astype(np.float32).astype(np.float64), ALPHA.tolist()):
        assert np.allclose(grasp2d.fourth_finger_batch(alpha, TAU, RANGE).tau_opt, expect)
    ints = grasp2d.fourth_finger_batch([[0, 3, 1, 4]], [[0, 1, 0]], [[-2, 0]])
    assert ints.tau_opt.shape == (1,)
    out = _core.fourth_finger_batch(ALPHA, TAU, RANGE, np.float32(1.0), np.int64(0))
    assert np.allclose(out["tau_opt"], expect)
    r = grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, lambda_=np.float64(1), margin=0)
    assert round(r.tau_opt, 3) == -0.938


# --- item 10: duplicate keys, BOM, demo --out, margin of half the edge --------------------


def test_duplicate_keys_are_refused_with_their_path():
    text = json.dumps(CASE3)[:-1] + ', "lambda": 1, "lambda": 5}'
    r = run_script("fourth-finger", "-", stdin=text.encode())
    assert error_line(r).startswith("grasp2d: error: lambda: is a duplicate key")
    arr = '[{}, {"fourth": {"alpha": 1, "tau_min": 0, "tau_min": 1}}]'
    with pytest.raises(grasp2d.Grasp2dError, match=r"^\[1\]\.fourth\.tau_min: is a duplicate key"):
        grasp2d.run("fourth-finger", arr)


def test_a_leading_byte_order_mark_is_skipped(tmp_path: Path):
    plain = run_script("fourth-finger", "-", stdin=json.dumps(CASE3).encode())
    assert plain.returncode == 0
    bom = b"\xef\xbb\xbf" + json.dumps(CASE3).encode()
    r = run_script("fourth-finger", "-", stdin=bom)
    assert r.returncode == 0, r.stderr
    assert r.stdout == plain.stdout
    (tmp_path / "bom.json").write_bytes(bom)
    r = run_script("fourth-finger", str(tmp_path / "bom.json"), "--plot", str(tmp_path / "p.png"))
    assert r.returncode == 0, r.stderr
    assert r.stdout == plain.stdout and (tmp_path / "p.png").exists()
    answer = grasp2d.run("fourth-finger", "\ufeff" + json.dumps(CASE3))
    assert not isinstance(answer, list) and answer.case == 3
    # Only a leading one; and a bad byte after it is still counted from the file's start.
    r = run_script("fourth-finger", "-", stdin=b"\xef\xbb\xbf{\xff}")
    assert error_line(r) == "grasp2d: error: <stdin>: is not UTF-8 text (byte 4)"


def test_demo_refuses_a_non_empty_out_directory_unless_forced(tmp_path: Path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "report.html").write_text("the user's own report")
    r = run_script("demo", "--out", str(out))
    assert error_line(r).startswith(f"grasp2d: error: --out: {out} is not empty")
    assert (out / "report.html").read_text() == "the user's own report"
    assert sorted(p.name for p in out.iterdir()) == ["report.html"]
    r = run_script("demo", "--out", str(out), "--force")
    assert r.returncode == 0, r.stderr
    assert (out / "report.html").read_text() != "the user's own report"
    assert error_line(run_script("demo", "--out", "")).startswith("grasp2d: error: --out: is empty")


def test_margin_of_half_the_edge_is_refused():
    length = FOURTH[2] - FOURTH[1]
    with pytest.raises(grasp2d.Grasp2dError, match=r"^margin: .* leaves no room"):
        grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, margin=length / 2)
    # In a batch the refused row is its own answer (issue 11): status 2 and the reason.
    b = grasp2d.fourth_finger_batch(ALPHA, TAU, RANGE, margin=length / 2)
    assert b.status.tolist() == [2] * len(b.status)
    assert all(re.match(r"^margin: .* leaves no room", r) for r in b.reason)
    r = grasp2d.fourth_finger(fingers=FINGERS, fourth=FOURTH, margin=length / 2 * 0.999)
    assert r.quality >= 0
