"""The command line's streams and usage (issue 8, item 7): closed or full streams, a reader
that goes away, all-or-nothing ``--plot``, and one-line usage errors."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

import grasp2d
from conftest import GRASP2D, paper_problems, run_script
from grasp2d import cli
from grasp2d.plot import _files

SQUARE = {"mu": 0.5, "polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "edges": [0, 2]}


def one_error_line(r: subprocess.CompletedProcess, start: str) -> str:
    """The single stderr line of a failed run, which starts with ``start``."""
    lines = r.stderr.decode().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(start), r.stderr
    assert "Traceback" not in lines[0]
    return lines[0]


def shell(command: str, cwd: Path) -> subprocess.CompletedProcess:
    """Run ``command`` in bash (for its redirections), with the console script as $G."""
    return subprocess.run(
        ["bash", "-c", command],
        cwd=cwd,
        env=dict(os.environ, G=str(GRASP2D)),
        capture_output=True,
        timeout=120,
        check=False,
    )


def test_closed_stdin_is_bad_input(tmp_path: Path):
    r = shell('"$G" check - <&-', tmp_path)
    assert r.returncode == 2 and r.stdout == b""
    one_error_line(r, "grasp2d: error: <stdin>: cannot read")


def test_closed_stdout_is_an_output_error_not_a_bug(tmp_path: Path):
    (tmp_path / "d.json").write_text(json.dumps(SQUARE))
    r = shell('"$G" regions d.json >&-', tmp_path)
    assert r.returncode == cli.EXIT_BAD_INPUT == 2
    line = one_error_line(r, "grasp2d: error: <stdout>: cannot write")
    assert "please report" not in line and "internal error" not in line


def test_closed_stderr_still_answers(tmp_path: Path):
    """`2>&-`: the answer is printed and the status kept; errors go nowhere, quietly."""
    (tmp_path / "d.json").write_text(json.dumps({"polygon": SQUARE["polygon"], "fingers": 3}))
    r = shell('"$G" synthesize d.json 2>&-', tmp_path)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["reason"]
    r = shell('"$G" synthesize missing.json 2>&-', tmp_path)
    assert r.returncode == 2 and r.stdout == b""


def test_a_plot_without_a_search_warns_of_nothing(tmp_path: Path):
    """Three frictionless fingers: an answer without a trace, drawn without a warning."""
    (tmp_path / "d.json").write_text(json.dumps({"polygon": SQUARE["polygon"], "fingers": 3}))
    r = shell('"$G" synthesize d.json --plot f.png', tmp_path)
    assert r.returncode == 0 and r.stderr == b"", r.stderr
    assert (tmp_path / "f.png").stat().st_size > 0


def test_full_stdout_is_an_output_error_not_a_bug(tmp_path: Path):
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    (tmp_path / "d.json").write_text(json.dumps(SQUARE))
    r = shell('"$G" regions d.json > /dev/full', tmp_path)
    assert r.returncode == 2
    line = one_error_line(r, "grasp2d: error: <stdout>: cannot write: ")
    assert "No space left on device" in line
    # The demo's table goes the same way.
    r = shell(f'"$G" demo --out "{tmp_path / "demo"}" > /dev/full', tmp_path)
    assert r.returncode == 2
    one_error_line(r, "grasp2d: error: <stdout>: cannot write")


def test_a_reader_gone_away_ends_quietly_with_141(tmp_path: Path):
    # An answer of some MB, far above a pipe's buffer: the reader (`| head -c 10`) goes
    # away mid-way. Python writes only part of it and returned as if done (exit 0).
    (tmp_path / "big.json").write_text(json.dumps([SQUARE] * 3000))
    proc = subprocess.Popen(
        [str(GRASP2D), "regions", str(tmp_path / "big.json")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout is not None and proc.stderr is not None
    assert len(proc.stdout.read(10)) == 10
    proc.stdout.close()
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == cli.EXIT_BROKEN_PIPE == 141
    assert err == b""
    r = shell('"$G" regions big.json | head -c 10 > /dev/null; echo "${PIPESTATUS[0]}"', tmp_path)
    assert r.stdout.decode().split() == ["141"] and r.stderr == b""


def test_write_stdout_writes_everything_a_short_write_leaves(monkeypatch):
    class Trickle:
        """A binary stream that takes at most 7 bytes per write."""

        def __init__(self) -> None:
            self.data = b""

        def write(self, b: bytes) -> int:
            self.data += bytes(b[:7])
            return min(7, len(b))

        def flush(self) -> None:
            pass

    class Out:
        buffer = Trickle()

        def flush(self) -> None:
            pass

    out = Out()
    monkeypatch.setattr("sys.stdout", out)
    cli.write_stdout("τ" * 100)
    assert out.buffer.data == ("τ" * 100 + "\n").encode()


def test_plot_array_failing_at_problem_k_writes_nothing(tmp_path: Path):
    doc = tmp_path / "three.json"
    doc.write_text(json.dumps([SQUARE, SQUARE, SQUARE]))
    (tmp_path / "p-2.png").mkdir()  # problem 2's file cannot be written
    r = run_script("regions", str(doc), "--plot", str(tmp_path / "p.png"))
    assert r.returncode == 2 and r.stdout == b""
    one_error_line(r, "grasp2d: error: --plot: cannot write")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p-2.png", "three.json"]


def test_plot_failing_while_drawing_problem_k_leaves_no_file(tmp_path: Path, monkeypatch):
    figure = _files.FIGURES["regions"]
    drawn = []

    def fails_third(problem, answer):
        drawn.append(problem)
        if len(drawn) == 3:
            raise grasp2d.Grasp2dError("[2]: cannot be drawn")
        return figure(problem, answer)

    monkeypatch.setitem(_files.FIGURES, "regions", fails_third)
    (tmp_path / "p-1.png").write_bytes(b"the user's own file")
    with pytest.raises(grasp2d.Grasp2dError):
        _files.save_plots("regions", [SQUARE] * 4, str(tmp_path / "p.png"))
    assert len(drawn) == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p-1.png"]  # no temporary left
    assert (tmp_path / "p-1.png").read_bytes() == b"the user's own file"


def test_plot_files_are_numbered_as_the_readme_says(tmp_path: Path):
    # README (Pictures): FILE-1.png, FILE-2.png, … zero-padded to the width of the count.
    paths = _files.save_plots("regions", [SQUARE] * 2, str(tmp_path / "p.svg"))
    assert [Path(p).name for p in paths] == ["p-1.svg", "p-2.svg"]
    assert [_files._numbered("p.png", k, 12) for k in (0, 9, 11)] == [
        "p-01.png",
        "p-10.png",
        "p-12.png",
    ]
    readme = (Path(__file__).parent.parent / "README.md").read_text()
    assert "`FILE-01.png` … `FILE-12.png`" in readme


@pytest.mark.parametrize("command", ["regions", "fourth-finger"])
def test_empty_plot_name_is_an_error(tmp_path: Path, command: str):
    doc = tmp_path / "d.json"
    doc.write_text(json.dumps(SQUARE if command == "regions" else paper_problems()[2][1]))
    r = run_script(command, str(doc), "--plot", "")
    assert r.returncode == 2 and r.stdout == b""
    one_error_line(r, "grasp2d: error: --plot: is empty")


@pytest.mark.parametrize(
    ("args", "start"),
    [
        ((), "grasp2d: error: usage: the following arguments are required: COMMAND"),
        (("no-such-command",), "grasp2d: error: COMMAND: invalid choice: 'no-such-command'"),
        (("check",), "grasp2d: error: usage: the following arguments are required: FILE"),
        (("regions", "x.json", "--plot"), "grasp2d: error: --plot: expected one argument"),
        (("check", "x.json", "--bogus"), "grasp2d: error: usage: unrecognized arguments"),
        (("demo", "--force=3"), "grasp2d: error: --force: ignored explicit argument"),
    ],
)
def test_usage_errors_are_one_line(args: tuple, start: str):
    r = run_script(*args)
    assert r.returncode == 2 and r.stdout == b""
    line = one_error_line(r, start)
    assert line.endswith("--help)")


def test_help_and_version_still_print_on_stdout():
    for args in (("--help",), ("check", "--help"), ("--version",)):
        r = run_script(*args)
        assert r.returncode == 0 and r.stderr == b"" and r.stdout
