"""The command line imports only what a command needs, and ``import grasp2d`` is the same API.

The functions of the package live in modules that import numpy; ``grasp2d/__init__.py`` loads
them on first use (PEP 562), and ``grasp2d.cli`` imports the file readers, numpy and
matplotlib only for a document with a ``"file"`` polygon, for ``polygon`` and for figures.
Each case runs in a fresh interpreter, so that what it imported is all its own.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

HEAVY = (
    "numpy",
    "matplotlib",
    "tqdm",
    "shapely",
    "grasp2d.api",
    "grasp2d.synthesis",
    "grasp2d.io.files",
)

CHECK = {"contacts": [[0.0, 0.2], [2.774, 1.0], [1.5708, 0.4], [4.112, -0.9384]]}


def imported_after(code: str) -> dict:
    """Run ``code`` in a new interpreter; which of HEAVY it imported, and what it printed."""
    probe = (
        "import io, sys, contextlib\n"
        "out = io.StringIO()\n"
        "with contextlib.redirect_stdout(out):\n"
        + "".join(f"    {line}\n" for line in code.splitlines())
        + f"flags = [m in sys.modules for m in {list(HEAVY)!r}]\n"
        + f"print(repr(({list(HEAVY)!r}, flags, out.getvalue())))"
    )
    r = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=60, check=True
    )
    names, flags, printed = eval(r.stdout.strip().splitlines()[-1])  # our own repr
    return {"imported": {n for n, f in zip(names, flags, strict=True) if f}, "out": printed}


def test_a_small_check_imports_no_numpy(tmp_path: Path):
    doc = tmp_path / "check.json"
    doc.write_text(json.dumps({"contacts": [{"theta": t, "tau": u} for t, u in CHECK["contacts"]]}))
    r = imported_after(f"from grasp2d.cli import main\nassert main(['check', {str(doc)!r}]) == 0")
    assert r["imported"] == set()
    assert json.loads(r["out"])["force_closure"] is True


def test_a_file_polygon_still_reads_its_file(tmp_path: Path):
    (tmp_path / "square.wkt").write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    doc = tmp_path / "doc.json"
    doc.write_text(json.dumps({"polygon": {"file": "square.wkt"}}))
    r = imported_after(f"from grasp2d.cli import main\nassert main(['polygon', {str(doc)!r}]) == 0")
    assert "grasp2d.io.files" in r["imported"]
    assert json.loads(r["out"])["area"] == 1.0
    doc.write_text(json.dumps({"polygon": {"file": "square.wkt"}, "edges": [0, 1, 2, 3]}))
    r = imported_after(f"from grasp2d.cli import main\nassert main(['regions', {str(doc)!r}]) == 0")
    assert json.loads(r["out"])["best"] is not None


def test_import_grasp2d_is_light_until_a_function_is_used():
    assert imported_after("import grasp2d")["imported"] == set()
    r = imported_after(
        "import grasp2d\nprint(grasp2d.check(contacts="
        + repr(CHECK["contacts"])
        + ").force_closure)"
    )
    assert "numpy" in r["imported"] and r["out"].strip() == "True"


def test_the_lazy_names_are_the_modules_objects():
    import grasp2d
    from grasp2d import api, batch, polygon_batch

    for name in grasp2d.__all__:
        value = getattr(grasp2d, name)
        for module in (api, batch, polygon_batch):
            if name in vars(module):
                assert value is vars(module)[name], name
    assert set(grasp2d.__all__) <= set(dir(grasp2d))
    namespace: dict = {}
    exec("from grasp2d import *", namespace)
    assert set(grasp2d.__all__) <= set(namespace)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        _ = grasp2d.nope
