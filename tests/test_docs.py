"""The manual's own pages stay true: their examples run, and the site's generated pages hold.

On the pages written for the site (getting started, the tutorial, the papers' worked examples,
the reference), every ``sh`` block followed by a ``text`` block is run in a fresh directory
with the package's console script on PATH and must print that text (numbers to 1e-9, as
tests/test_readme.py compares), and every ``pycon`` block runs as a doctest from the repository
root. The README's own examples are tests/test_readme.py's; the explanation pages (synthesis,
metrics, …) quote benchmark runs and are not run here. ``make docs`` builds the site with
``--strict``, which fails on a broken internal link or anchor.
"""

from __future__ import annotations

import doctest
import importlib.util
import itertools
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from test_readme import same_text

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
PAGES = [
    "index.md",
    "tutorial.md",
    "examples/paper000.md",
    "examples/paper001.md",
    "reference/schemas.md",
    "reference/python.md",
    "reference/rust.md",
]
FENCE = re.compile(r"^```(\w*)\n(.*?)^```\n", re.S | re.M)


def blocks(page: str) -> list[tuple[str, str]]:
    return [(m.group(1), m.group(2)) for m in FENCE.finditer((DOCS / page).read_text("utf-8"))]


def shell_examples() -> list:
    out = []
    for page in PAGES:
        for (lang, body), (next_lang, expected) in itertools.pairwise(blocks(page)):
            if lang == "sh" and next_lang == "text":
                out.append(pytest.param(body, expected, id=f"{page}:{body.splitlines()[0][:30]}"))
    return out


def test_the_pages_have_examples():
    assert len(shell_examples()) >= 8
    assert sum(lang == "pycon" for page in PAGES for lang, _ in blocks(page)) >= 8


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


@pytest.mark.parametrize("page", [p for p in PAGES if any(k == "pycon" for k, _ in blocks(p))])
def test_python_examples(page: str, monkeypatch):
    monkeypatch.chdir(ROOT)
    text = "\n".join(body for lang, body in blocks(page) if lang == "pycon")
    test = doctest.DocTestParser().get_doctest(text, {}, page, str(DOCS / page), 0)
    assert test.examples
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.failures == 0


def test_every_page_in_the_navigation_exists():
    nav = (ROOT / "mkdocs.yml").read_text("utf-8")
    written = {p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")}
    generated = {"guide.md", "gallery.md", "reference/cli.md", "changelog.md", "contributing.md"}
    listed = set(re.findall(r":\s+(\S+\.md)\s*$", nav, re.M))
    assert listed <= written | generated
    assert generated <= listed


def test_the_generated_pages():
    pytest.importorskip("mkdocs")  # the `docs` extra; `make docs` installs it
    spec = importlib.util.spec_from_file_location("grasp2d_docs_hooks", DOCS / "hooks.py")
    assert spec is not None and spec.loader is not None
    hooks = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hooks)
    from grasp2d.cli import build_parser

    cli = hooks.cli_reference()
    for name in hooks._subcommands(build_parser()):
        assert f"## grasp2d {name}\n" in cli
        assert f"usage: grasp2d {name} " in cli
    guide = hooks.guide()
    assert "](docs/" not in guide and "## Quick start" in guide
    # A page of docs/ the nav does not name gets an entry under "More" (docs/hooks.py).
    nav = [{"Home": "index.md"}, {"Tutorial": ["tutorial.md"]}]
    more = dict((rel, title) for title, rel in hooks.unlisted_pages(nav))
    assert "index.md" not in more and "tutorial.md" not in more
    assert more["architecture.md"] == "Architecture"  # its first heading
    assert set(more) | {"index.md", "tutorial.md"} == {
        p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")
    }
    tables = hooks.schema_tables()
    for command in hooks.COMMANDS:
        assert f"\n## {command}\n" in f"\n{tables}"
