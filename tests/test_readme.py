"""The README stays true: its Quick start, its shell examples and its Python examples run."""

from __future__ import annotations

import doctest
import itertools
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```\n", re.S | re.M)
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def blocks() -> list:
    """(language, body) of every fenced block, in order."""
    return [(m.group(1), m.group(2)) for m in FENCE.finditer(README.read_text(encoding="utf-8"))]


def section(title: str) -> str:
    text = README.read_text(encoding="utf-8")
    start = text.index(f"\n## {title}\n")
    end = text.find("\n## ", start + 1)
    return text[start : end if end != -1 else None]


def test_quick_start_is_one_block_with_the_two_commands():
    text = README.read_text(encoding="utf-8")
    heading = re.search(r"^## .*Quick start.*$", text, re.M)
    assert heading
    rest = text[heading.end() :]
    body = rest[: rest.find("\n## ")]
    fenced = FENCE.findall(body)
    assert len(fenced) == 1
    assert fenced[0][1].split("\n")[:-1] == ["make demo", "make test"]


def shell_examples() -> list:
    """(command block, expected output block) for each shell example that runs grasp2d."""
    found = blocks()
    out = []
    for (lang, body), (_, expected) in itertools.pairwise(found):
        if lang == "sh" and re.search(r"^(\S.*\| )?grasp2d |\| grasp2d ", body, re.M):
            out.append((body, expected))
    return out


def same_text(actual: str, expected: str) -> bool:
    """Equal up to number formatting: numbers to 1e-9 (relative), the rest exactly."""
    if NUMBER.sub("#", actual).split() != NUMBER.sub("#", expected).split():
        return False
    a, e = NUMBER.findall(actual), NUMBER.findall(expected)
    return all(
        float(x) == pytest.approx(float(y), rel=1e-9, abs=1e-12) for x, y in zip(a, e, strict=True)
    )


@pytest.mark.parametrize(("script", "expected"), shell_examples())
def test_shell_example(tmp_path: Path, script: str, expected: str):
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    r = subprocess.run(
        ["bash", "-c", script],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    shown = r.stdout + r.stderr
    assert same_text(shown, expected), shown


def test_there_are_shell_examples():
    assert len(shell_examples()) >= 3


def test_python_examples():
    text = section("Python")
    parser = doctest.DocTestParser()
    test = parser.get_doctest(text, {}, "README.md#Python", str(README), 0)
    assert len(test.examples) >= 8
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.failures == 0
