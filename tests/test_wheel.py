"""The wheel of ``make wheel`` installs and runs where there is no Rust toolchain.

``make install`` (and so ``make test``) builds the wheel into ``dist/`` and installs it; here
it is installed again into a fresh virtual environment, with cargo and rustc taken off PATH,
and the console script of that environment solves an example. The wheel is abi3 (one file for
CPython >= 3.10) and carries both licence texts, as the sdist does.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "dist"
LICENCES = ("LICENSE-MIT", "LICENSE-APACHE")

# Example 3 of paper 000 at its optimum: frictionless, force-closure, Q = 0.167.
CHECK = {
    "contacts": [
        {"theta": 0.0, "tau": 0.2},
        {"theta": 2.774, "tau": 1.0},
        {"theta": 1.5708, "tau": 0.4},
        {"theta": 4.112, "tau": -0.9384},
    ]
}


def only(pattern: str) -> Path:
    found = sorted(DIST.glob(pattern))
    if not found:
        pytest.skip(f"no {pattern} in dist/: run `make wheel` (make install and make test do)")
    assert len(found) == 1, f"dist/ holds more than one {pattern}: {found}"
    return found[0]


def without_rust(path: str) -> str:
    """PATH without the directories that hold cargo, rustc or rustup."""
    tools = ("cargo", "rustc", "rustup")
    kept = [
        d for d in path.split(os.pathsep) if d and not any(shutil.which(t, path=d) for t in tools)
    ]
    return os.pathsep.join(kept)


def test_the_wheel_is_abi3_and_carries_the_licences():
    wheel = only("grasp2d-*.whl")
    assert "-cp310-abi3-" in wheel.name
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        for licence in LICENCES:
            member = f"grasp2d-{wheel.name.split('-')[1]}.dist-info/licenses/{licence}"
            assert member in names
            assert z.read(member) == (ROOT / licence).read_bytes()
        metadata = z.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert "License-Expression: MIT OR Apache-2.0" in metadata
    assert any(n.startswith("grasp2d/_core.") and n.endswith(".so") for n in names)
    assert "grasp2d/_core.pyi" in names and "grasp2d/py.typed" in names


def test_the_sdist_carries_the_licences_and_the_sources():
    sdist = only("grasp2d-*.tar.gz")
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for licence in LICENCES:
        assert licence in names
    assert {"pyproject.toml", "Cargo.toml", "Cargo.lock", "crates/grasp2d/src/lib.rs"} <= names
    assert "python/grasp2d/cli.py" in names


def test_the_wheel_runs_in_a_fresh_venv_without_rust(tmp_path: Path):
    wheel = only("grasp2d-*.whl")
    env_dir = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(env_dir)], check=True)
    python = env_dir / "bin" / "python"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "--disable-pip-version-check",
            "--python",
            str(python),
            "install",
            "--quiet",
            "--no-deps",
            "--no-index",
            str(wheel),
        ],
        check=True,
    )
    path = without_rust(os.environ["PATH"])
    for tool in ("cargo", "rustc"):
        assert shutil.which(tool, path=path) is None
    env = {k: v for k, v in os.environ.items() if not k.startswith(("CARGO", "RUST", "PYTHON"))}
    env["PATH"] = f"{env_dir / 'bin'}{os.pathsep}{path}"
    doc = tmp_path / "check.json"
    doc.write_text(json.dumps(CHECK), encoding="utf-8")

    # No dependency installed at all: `check` needs neither numpy nor matplotlib.
    r = subprocess.run(
        ["grasp2d", "check", str(doc)],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    answer = json.loads(r.stdout)
    assert answer["force_closure"] is True
    assert answer["quality"] == pytest.approx(0.1673, abs=1e-3)
    where = subprocess.run(
        [str(python), "-c", "import grasp2d; print(grasp2d.__file__)"],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert Path(where).resolve().is_relative_to(env_dir.resolve())

    # With the dependencies (numpy, matplotlib, tqdm) of this test environment behind the
    # fresh one (a .pth file appends them after its own site-packages, so grasp2d is still
    # the wheel's): a figure, which uses the compiled module and numpy together.
    site = Path(
        sysconfig.get_paths(vars={"base": str(env_dir), "platbase": str(env_dir)})["purelib"]
    )
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n", encoding="utf-8")
    figure = tmp_path / "check.png"
    # Two antipodal friction contacts on a 2 x 1 rectangle (bottom and top, both at x = 0.5).
    poly = {
        "polygon": [[0, 0], [2, 0], [2, 1], [0, 1]],
        "contacts": [{"edge": 0, "t": 0.25}, {"edge": 2, "t": 0.75}],
        "mu": 0.5,
    }
    doc.write_text(json.dumps(poly), encoding="utf-8")
    r = subprocess.run(
        ["grasp2d", "check", str(doc), "--plot", str(figure)],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["force_closure"] is True
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
