"""The command line: answers on stdout, one-line errors on stderr, exit codes 0 / 1 / 2."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import grasp2d
from conftest import GRASP2D, paper_problems, run_script
from grasp2d import _core, cli
from strategies import json_values

COMMANDS = ["fourth-finger", "regions", "check"]


def run_main(capsys, *args: str) -> tuple:
    """cli.main in-process: (exit code, stdout, stderr)."""
    code = cli.main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def assert_bad_input(code: int, out: str, err: str, field: str | None = None) -> None:
    assert code == 2
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("grasp2d: error: "), err
    assert "Traceback" not in err
    if field is not None:
        assert lines[0].startswith(f"grasp2d: error: {field}"), err


# --- the console script itself ---------------------------------------------------------


def test_version_and_help():
    r = run_script("--version")
    assert r.returncode == 0
    assert r.stdout.decode().strip() == f"grasp2d {grasp2d.__version__}"
    r = run_script("--help")
    assert r.returncode == 0
    for command in [*COMMANDS, "demo"]:
        assert command in r.stdout.decode()


def test_usage_errors_exit_2():
    r = run_script()
    assert r.returncode == 2 and r.stdout == b""
    r = run_script("no-such-command")
    assert r.returncode == 2 and r.stdout == b""
    r = run_script("fourth-finger")  # FILE missing
    assert r.returncode == 2 and r.stdout == b""


def test_script_answers_a_file_and_stdin(paper_document: Path):
    by_file = run_script("fourth-finger", str(paper_document))
    assert by_file.returncode == 0, by_file.stderr
    assert by_file.stderr == b""
    answer = json.loads(by_file.stdout)
    assert answer["case"] == 3
    by_stdin = run_script("fourth-finger", "-", stdin=paper_document.read_bytes())
    assert by_stdin.returncode == 0
    assert by_stdin.stdout == by_file.stdout
    # Pretty-printed, as documented.
    assert by_file.stdout.decode().count("\n") > 5


@pytest.mark.parametrize(
    "stdin",
    [b"", b"{", b'{"fingers": [', b"[1, 2,", b"not json", b'{"a": NaN}', b"\xff\xfe{}"],
)
def test_script_bad_input_exit_2_nothing_on_stdout(stdin: bytes):
    r = run_script("fourth-finger", "-", stdin=stdin)
    assert_bad_input(r.returncode, r.stdout.decode(), r.stderr.decode())


@pytest.mark.parametrize("encoding", ["ascii", "latin-1"])
def test_output_is_utf8_whatever_the_locale(paper_document: Path, encoding: str, tmp_path: Path):
    env = dict(os.environ, PYTHONIOENCODING=encoding, LC_ALL="C", PYTHONUTF8="0")
    # --out in the test's folder: without it the demo writes a temporary folder it leaves for
    # the user to open, and every test run left two behind in /tmp.
    r = subprocess.run(
        [str(GRASP2D), "demo", "--out", str(tmp_path / "demo")],
        capture_output=True,
        timeout=120,
        check=False,
        env=env,
    )
    assert r.returncode == 0, r.stderr
    assert "✓" in r.stdout.decode("utf-8")
    r = subprocess.run(
        [str(GRASP2D), "fourth-finger", str(paper_document)],
        capture_output=True,
        timeout=120,
        check=False,
        env=env,
    )
    assert r.returncode == 0, r.stderr
    json.loads(r.stdout.decode("utf-8"))
    # Errors too: a file name that is not ASCII.
    r = subprocess.run(
        [str(GRASP2D), "check", str(paper_document.parent / "τ.json")],
        capture_output=True,
        timeout=120,
        check=False,
        env=env,
    )
    assert r.returncode == 2 and r.stdout == b""
    assert r.stderr.decode("utf-8").startswith("grasp2d: error: ")
    assert "τ.json" in r.stderr.decode("utf-8")


def test_script_missing_file(tmp_path: Path):
    r = run_script("check", str(tmp_path / "missing.json"))
    assert_bad_input(r.returncode, r.stdout.decode(), r.stderr.decode(), str(tmp_path))
    assert "No such file" in r.stderr.decode()


# --- cli.main in-process ---------------------------------------------------------------


@pytest.mark.parametrize("command", COMMANDS)
def test_every_proper_prefix_of_a_document_is_rejected(capsys, tmp_path: Path, command: str):
    text = json.dumps(paper_problems()[0][1])
    path = tmp_path / "doc.json"
    for cut in range(len(text)):
        path.write_text(text[:cut])
        code, out, err = run_main(capsys, command, str(path))
        assert_bad_input(code, out, err, "document")


def test_directory_and_non_utf8(capsys, tmp_path: Path):
    code, out, err = run_main(capsys, "regions", str(tmp_path))
    assert_bad_input(code, out, err, str(tmp_path))
    path = tmp_path / "latin1.json"
    path.write_bytes('{"mu": 0.3, "name": "é"}'.encode("latin-1"))
    code, out, err = run_main(capsys, "regions", str(path))
    assert_bad_input(code, out, err, str(path))
    assert "UTF-8" in err


def test_document_above_the_size_limit(capsys, tmp_path: Path):
    path = tmp_path / "big.json"
    path.write_bytes(b" " * (grasp2d.MAX_DOCUMENT_BYTES + 1))
    code, out, err = run_main(capsys, "check", str(path))
    assert_bad_input(code, out, err, str(path))
    assert str(grasp2d.MAX_DOCUMENT_BYTES) in err


def test_nan_token_is_rejected_by_the_rust_parser(capsys, tmp_path: Path):
    # Python's json writes NaN; JSON has no such token and the Rust parser rejects it.
    doc = paper_problems()[2][1]
    doc["fingers"][1]["tau"] = float("nan")
    path = tmp_path / "nan.json"
    path.write_text(json.dumps(doc))
    assert "NaN" in path.read_text()
    code, out, err = run_main(capsys, "fourth-finger", str(path))
    assert_bad_input(code, out, err, "document")
    assert "not valid JSON" in err


@pytest.mark.parametrize(
    ("mutate", "field"),
    [
        (lambda d: d.__setitem__("fingers", "three fingers"), "fingers"),
        (lambda d: d["fingers"][1].__setitem__("alpha", "east"), "fingers[1].alpha"),
        (lambda d: d["fingers"].pop(), "fingers"),
        (lambda d: d["fourth"].pop("tau_max"), "fourth"),
        (lambda d: d["fourth"].__setitem__("tau_min", [1.0]), "fourth.tau_min"),
        (lambda d: d.__setitem__("lambda", -1.0), "lambda"),
    ],
)
def test_invalid_fields_are_named(capsys, tmp_path: Path, mutate, field: str):
    doc = paper_problems()[2][1]
    mutate(doc)
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(doc))
    code, out, err = run_main(capsys, "fourth-finger", str(path))
    assert_bad_input(code, out, err, field)


def test_array_of_problems_gives_array_of_answers(capsys, tmp_path: Path):
    docs = [d for _, d in paper_problems()]
    path = tmp_path / "all.json"
    path.write_text(json.dumps(docs))
    code, out, err = run_main(capsys, "fourth-finger", str(path))
    assert code == 0, err
    answers = json.loads(out)
    assert isinstance(answers, list) and len(answers) == len(docs)
    singles = []
    for i, d in enumerate(docs):
        one = tmp_path / f"{i}.json"
        one.write_text(json.dumps(d))
        code, out, _ = run_main(capsys, "fourth-finger", str(one))
        assert code == 0
        singles.append(json.loads(out))
    assert answers == singles


def test_error_in_one_problem_of_an_array_names_its_index(capsys, tmp_path: Path):
    docs = [d for _, d in paper_problems()]
    docs[3]["fingers"][0]["alpha"] = None
    path = tmp_path / "all.json"
    path.write_text(json.dumps(docs))
    code, out, err = run_main(capsys, "fourth-finger", str(path))
    assert_bad_input(code, out, err, "[3].fingers[0].alpha")


def test_unknown_command_in_core_is_bad_input(capsys, tmp_path: Path, monkeypatch):
    # The parser only offers known commands; the core's own check still names the field.
    monkeypatch.setitem(cli.DOCUMENT_COMMANDS, "frobnicate", "not a command")
    path = tmp_path / "doc.json"
    path.write_text("{}")
    code, out, err = run_main(capsys, "frobnicate", str(path))
    assert_bad_input(code, out, err, "command")


class FakePanic(BaseException):
    """Stands for pyo3's PanicException (a BaseException) raised by a Rust panic."""


@pytest.mark.parametrize("error", [KeyError("oops"), FakePanic("index out of bounds")])
def test_a_bug_gives_a_short_message_and_exit_1(capsys, tmp_path: Path, monkeypatch, error):
    def broken(command: str, document: str) -> str:
        raise error

    monkeypatch.setattr(_core, "run", broken)
    path = tmp_path / "doc.json"
    path.write_text("{}")
    code, out, err = run_main(capsys, "check", str(path))
    assert code == 1
    assert out == ""
    assert err.startswith(f"grasp2d: error: internal error: {type(error).__name__}")
    assert "Traceback" not in err and len(err.splitlines()) == 1


def test_demo_runs_and_matches_the_paper(capsys, tmp_path: Path):
    code, out, err = run_main(capsys, "demo", "--out", str(tmp_path / "demo"))
    assert err == ""
    assert code == 0, out
    for ex, _ in paper_problems():
        assert ex["name"] in out
    assert "5 of 5 examples match the paper" in out
    assert "✗" not in out
    record = json.loads((tmp_path / "demo" / "paper000_examples.json").read_text())
    assert [r["name"] for r in record] == [ex["name"] for ex, _ in paper_problems()]
    assert all(all(r["matches"].values()) for r in record)


def test_demo_out_unwritable_is_bad_input(capsys, tmp_path: Path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, out, err = run_main(capsys, "demo", "--out", str(blocker / "sub"))
    assert_bad_input(code, out, err, "--out")


# --- any document: an answer or one named error, never a crash ----------------------------


def _document_near(doc: dict):
    """Documents that are valid ones with one field replaced by an arbitrary value."""
    keys = sorted(doc)
    return st.tuples(st.sampled_from(keys), json_values).map(lambda kv: {**doc, kv[0]: kv[1]})


@settings(max_examples=150)
@given(
    command=st.sampled_from(COMMANDS),
    doc=json_values | _document_near(paper_problems()[0][1]),
)
def test_any_document_gives_an_answer_or_a_named_error(command: str, doc, tmp_path_factory):
    path = tmp_path_factory.mktemp("doc") / "doc.json"
    path.write_text(json.dumps(doc))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main([command, str(path)])
    if code == 0:
        json.loads(out.getvalue())
        assert err.getvalue() == ""
    else:
        assert_bad_input(code, out.getvalue(), err.getvalue())


@settings(max_examples=100)
@given(data=st.binary(max_size=200))
def test_any_bytes_give_an_answer_or_a_named_error(data: bytes, tmp_path_factory):
    path = tmp_path_factory.mktemp("doc") / "doc.json"
    path.write_bytes(data)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(["fourth-finger", str(path)])
    if code != 0:
        assert_bad_input(code, out.getvalue(), err.getvalue())
