"""``--plot`` solves the document once, and prints exactly the answer it prints without it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from conftest import paper_problems, run_script
from grasp2d import _core, cli
from grasp2d.plot import _files

OCTAGON = _core.paper_object().tolist()
GEOMETRIC = {
    "polygon": OCTAGON,
    "center_of_mass": [0, 0],
    "fingers": [{"edge": 0, "t": 0.5}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
    "fourth_edge": 5,
}
WRENCH_LEVEL = [doc for _, doc in paper_problems()]
REGIONS = {"mu": 0.5, "polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "edges": [0, 2]}
INFEASIBLE = {
    "fingers": [{"alpha": 0.0, "tau": 0.0}, {"alpha": 0.1, "tau": 0.0}, {"alpha": 0.2, "tau": 0}],
    "fourth": {"alpha": 0.3, "tau_min": 0.0, "tau_max": 1.0},
}

DOCUMENTS = {
    "geometric": ("fourth-finger", json.dumps(GEOMETRIC, indent=1)),
    "wrench-level array": ("fourth-finger", json.dumps(WRENCH_LEVEL)),
    "with its own samples": ("fourth-finger", json.dumps({**WRENCH_LEVEL[0], "samples": 7})),
    "mixed array": (
        "fourth-finger",
        json.dumps([{**WRENCH_LEVEL[1], "samples": 5}, INFEASIBLE, WRENCH_LEVEL[2]]),
    ),
    "regions array": ("regions", json.dumps([REGIONS, REGIONS])),
}


@pytest.mark.parametrize("name", list(DOCUMENTS))
def test_the_printed_answer_is_the_one_without_plot(tmp_path: Path, name: str):
    command, text = DOCUMENTS[name]
    answer = _core.run(command, text)
    assert _files.solve_and_plot(command, text, str(tmp_path / "f.png")) == answer
    path = tmp_path / "doc.json"
    path.write_text(text)
    plain = run_script(command, str(path))
    plotted = run_script(command, str(path), "--plot", str(tmp_path / "g.svg"))
    assert plain.returncode == plotted.returncode == 0, plotted.stderr
    assert plotted.stdout == plain.stdout


def test_plot_solves_once(tmp_path: Path, monkeypatch, capsys):
    calls = []
    run = _core.run

    def counted(command: str, text: str) -> str:
        calls.append(command)
        return run(command, text)

    monkeypatch.setattr(_core, "run", counted)
    path = tmp_path / "doc.json"
    path.write_text(json.dumps(WRENCH_LEVEL))
    assert cli.main(["fourth-finger", str(path), "--plot", str(tmp_path / "p.png")]) == 0
    assert calls == ["fourth-finger"]
    assert len(json.loads(capsys.readouterr().out)) == len(WRENCH_LEVEL)
    assert len(list(tmp_path.glob("p-*.png"))) == len(WRENCH_LEVEL)


def test_errors_are_those_of_the_document(tmp_path: Path):
    bad = json.dumps({**WRENCH_LEVEL[0], "lambda": -1})
    path = tmp_path / "bad.json"
    path.write_text(bad)
    plain = run_script("fourth-finger", str(path))
    plotted = run_script("fourth-finger", str(path), "--plot", str(tmp_path / "b.png"))
    assert plain.returncode == plotted.returncode == 2
    assert plotted.stderr == plain.stderr and plotted.stdout == b""
    assert not (tmp_path / "b.png").exists()


def test_problem_starts_skip_strings():
    text = ' [{"a": "x{[\\"y"}, 3, {"b": {"c": 1}}]'
    assert [text[k] for k in _files._object_starts(text)] == ["{", "{"]
    assert _files._object_starts(text) == [2, 22]
    assert _files._object_starts("  {}") == [2]
    assert _files._object_starts("3") is None
