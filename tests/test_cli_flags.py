"""The user's path in one command (issue 20, item 4): a geometry file as the document, a saved
``grasp2d polygon`` answer given back, and flags over the document's fields."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import grasp2d
from grasp2d import cli

BRACKET = (
    '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 H 60 V 10 H 10 V 40 H 0 Z"/></svg>'
)


def run_main(capsys, *args: str) -> tuple:
    code: object
    try:
        code = cli.main(list(args))
    except SystemExit as e:  # argparse's own errors (one line, exit 2)
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def answer(capsys, *args: str) -> dict:
    code, out, err = run_main(capsys, *args)
    assert code == 0, err
    a = json.loads(out)
    return a


def same_grasp(a: dict, b: dict) -> None:
    for key in ("quality", "upper_bound", "certified", "contacts", "wrenches"):
        assert a[key] == b[key], key


@pytest.fixture
def bracket(tmp_path: Path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bracket.svg").write_text(BRACKET)
    return tmp_path / "bracket.svg"


def test_a_geometry_file_with_flags_is_the_document(capsys, bracket):
    direct = answer(capsys, "synthesize", str(bracket), "--fingers", "3", "--mu", "0.4")
    doc = {"polygon": {"file": "bracket.svg"}, "fingers": 3, "mu": 0.4}
    (bracket.parent / "doc.json").write_text(json.dumps(doc))
    same_grasp(direct, answer(capsys, "synthesize", "doc.json"))
    assert direct["certified"] and len(direct["contacts"]) == 3
    # The same through the Python API, with the file read by load_polygon.
    api = grasp2d.synthesize(grasp2d.load_polygon(str(bracket)), fingers=3, mu=0.4)
    assert api.quality == direct["quality"]


def test_flags_override_the_documents_fields(capsys, bracket):
    doc = {"polygon": {"file": "bracket.svg"}, "fingers": 2, "mu": 0.1, "top": 2}
    (bracket.parent / "doc.json").write_text(json.dumps(doc))
    over = answer(capsys, "synthesize", "doc.json", "--mu", "0.5", "--top", "1")
    plain = answer(capsys, "synthesize", str(bracket), "--fingers", "2", "--mu", "0.5")
    same_grasp(over, plain)
    assert len(over["grasps"]) == 1
    # Every problem of an array gets the flag.
    (bracket.parent / "many.json").write_text(json.dumps([doc, {**doc, "fingers": 3}]))
    both = answer(capsys, "synthesize", "many.json", "--mu", "0.5", "--top", "1")
    assert [len(a["contacts"]) for a in both] == [2, 3]
    same_grasp(both[0], plain)
    # The boolean flags and the others reach the search.
    reach = answer(capsys, "synthesize", str(bracket), "--mu", "0.5", "--fingers", "2",
                   "--reachable-only", "--margin", "1", "--time-limit", "5")
    assert all(c["reachable"] for c in reach["contacts"])
    regions = answer(capsys, "synthesize", str(bracket), "--objective", "regions",
                     "--mu", "0.3", "--fingers", "3")
    assert regions["objective"] == "regions" and regions["min_length"] > 0


def test_a_saved_polygon_answer_is_a_polygon(capsys, bracket):
    code, out, _ = run_main(capsys, "polygon", str(bracket))
    assert code == 0
    (bracket.parent / "edges.json").write_text(out)
    back = answer(capsys, "synthesize", "edges.json", "--fingers", "3", "--mu", "0.4")
    same_grasp(back, answer(capsys, "synthesize", str(bracket), "--fingers", "3", "--mu", "0.4"))
    # Without a flag too, and in Python (the answer as the polygon keeps its edge numbers).
    doc = {"polygon": json.loads(out), "fingers": 3, "mu": 0.4}
    (bracket.parent / "doc.json").write_text(json.dumps(doc))
    same_grasp(answer(capsys, "synthesize", "doc.json"), back)
    api = grasp2d.synthesize(json.loads(out), fingers=3, mu=0.4)
    assert api.quality == back["quality"]
    assert [c.edge for c in api.contacts] == [c["edge"] for c in back["contacts"]]


def test_simplify_in_synthesize(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    bumpy = [[0, 0], [0.5, -0.01], [1, 0], [1, 1], [0, 1]]
    (tmp_path / "bumpy.json").write_text(json.dumps({"polygon": bumpy, "fingers": 3, "mu": 0.3}))
    a = answer(capsys, "synthesize", "bumpy.json", "--simplify", "0.02")
    b = grasp2d.synthesize([[0, 0], [1, 0], [1, 1], [0, 1]], fingers=3, mu=0.3)
    c = grasp2d.synthesize(bumpy, fingers=3, mu=0.3, simplify=0.02)
    assert a["quality"] == b.quality == c.quality
    assert a["contacts"] == [dict(k) for k in b.contacts]


def test_image_flags(capsys, tmp_path, monkeypatch):
    from PIL import Image

    monkeypatch.chdir(tmp_path)
    m = np.full((60, 90), 255, np.uint8)
    m[10:50, 10:80] = 0  # a dark rectangle on white paper
    m[10:30, 40:80] = 255
    Image.fromarray(m).save(tmp_path / "part.png")
    inverted = answer(capsys, "polygon", "part.png", "--invert")
    assert inverted["area"] == 2000.0
    (tmp_path / "doc.json").write_text(json.dumps({"polygon": {"file": "part.png"}}))
    assert answer(capsys, "polygon", "doc.json", "--invert")["area"] == 2000.0
    s = answer(capsys, "synthesize", "part.png", "--invert", "--fingers", "2", "--mu", "0.5",
               "--min-hole", "2", "--threshold", "0.5", "--curve-tolerance", "1")
    assert s["certified"]


@pytest.mark.parametrize(
    ("args", "field"),
    [
        (["synthesize", "bracket.svg", "--fingers", "x"], "--fingers: must be an integer"),
        (["synthesize", "bracket.svg", "--fingers", "7"], "fingers: must be an integer from 2"),
        (["synthesize", "bracket.svg", "--mu", "-1"], "mu"),
        (["synthesize", "bracket.svg", "--lambda", "big"], "--lambda: must be a number or"),
        (["synthesize", "bracket.svg", "--objective", "speed"], "objective"),
        (["synthesize", "bracket.svg", "--invert"], "--invert: applies to image masks"),
        (["synthesize", "missing.svg"], "polygon.file: cannot read missing.svg"),
        (["synthesize", "square.json", "--curve-tolerance", "1"], "--curve-tolerance: applies"),
        (["synthesize", "broken.json", "--mu", "0.3"], "document"),
        (["check", "square.json", "--mu", "0.3"], "--mu"),
    ],
)
def test_bad_flags_are_one_line_errors(capsys, bracket, args, field):
    (bracket.parent / "square.json").write_text('{"polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}')
    (bracket.parent / "broken.json").write_text('{"polygon": [[0, 0], [1, 0], [1, 1]],')
    code, out, err = run_main(capsys, *args)
    assert code == 2 and out == "", err
    assert len(err.splitlines()) == 1 and field in err, err


def test_plain_documents_are_unchanged(capsys, tmp_path, monkeypatch):
    """Without a flag a JSON document is the text the front end reads, byte for byte."""
    from grasp2d import _cli_flags

    monkeypatch.chdir(tmp_path)
    text = '{"polygon": [[0,0],[1,0],[1,1],[0,1]],  "fingers": 4}'
    (tmp_path / "d.json").write_text(text)
    args = cli.build_parser().parse_args(["synthesize", "d.json"])
    assert _cli_flags.document_text(args, cli.read_document) == text
