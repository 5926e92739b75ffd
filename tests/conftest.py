"""Shared fixtures: a fixed-seed hypothesis profile, the paper's examples, CLI runners."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

from grasp2d.demo import example_problems

# Fixed seeds everywhere: the same examples on every run and in CI.
settings.register_profile(
    "grasp2d",
    derandomize=True,
    deadline=None,
    max_examples=60,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("grasp2d")

# The console script installed beside this interpreter (the venv's bin/).
GRASP2D = Path(sys.executable).with_name("grasp2d")


def run_script(*args: str, stdin: bytes | None = None) -> subprocess.CompletedProcess:
    """Run the installed `grasp2d` console script."""
    return subprocess.run(
        [str(GRASP2D), *args], input=stdin, capture_output=True, timeout=120, check=False
    )


def paper_problems() -> list:
    """(example, wrench-level document) for the five examples of paper 000."""
    return example_problems()


def batch_arrays(problems: list) -> tuple:
    """The (alpha, tau, tau4_range) arrays of wrench-level documents."""
    alpha = np.array(
        [[f["alpha"] for f in d["fingers"]] + [d["fourth"]["alpha"]] for d in problems]
    )
    tau = np.array([[f["tau"] for f in d["fingers"]] for d in problems])
    rng = np.array([[d["fourth"]["tau_min"], d["fourth"]["tau_max"]] for d in problems])
    return alpha, tau, rng


@pytest.fixture
def paper_document(tmp_path: Path) -> Path:
    """Example 'case 3' of paper 000 as a fourth-finger document on disk."""
    path = tmp_path / "case3.json"
    path.write_text(json.dumps(paper_problems()[2][1]))
    return path
