"""The work a document or a batch may ask for, and Ctrl-C (issue 8, items 4 and 5).

Reproducers of the issue: a 16.6 KB document of 100 problems with ``"samples": 100000``
(aborted asking for 2 GB), ``regions`` at the contact limit (aborted at 3.8 GB),
``fourth_finger_batch`` with arrays that cannot be allocated (killed the interpreter instead
of raising MemoryError), and Ctrl-C, which waited for the Rust work (exit 130 only 90 s after
SIGINT).

No assertion on performance. The interrupt tests have one liveness bound: the work stops
within ``INTERRUPT_BOUND`` seconds of the signal (it polls between problems, grasps and
batch chunks, each well under a second; uninterrupted, the same work takes over 30 s).
"""

from __future__ import annotations

import _thread
import json
import math
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import grasp2d
from grasp2d import Grasp2dError, _core

#: Seconds within which an interrupted run must end (a liveness bound, not a timing).
INTERRUPT_BOUND = 10.0

GRASP2D = Path(sys.executable).with_name("grasp2d")

CASE3 = {
    "fingers": [
        {"alpha": 0.0, "tau": 0.2},
        {"alpha": 2.774, "tau": 1.0},
        {"alpha": 1.5708, "tau": 0.4},
    ],
    "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160},
}


def spread(n: int, mu: float | None = None) -> dict:
    """``n`` contacts with evenly spread normals: about C(n, 4)/2 non-redundant grasps."""
    contacts = []
    for i in range(n):
        c = {"theta": 2 * math.pi * i / n + 0.01, "tau_min": -1 + 0.01 * i, "tau_max": 0.5}
        if mu is not None:
            c["tau_t"] = 0.1
        contacts.append(c)
    return {"contacts": contacts} | ({"mu": mu} if mu is not None else {})


#: A regions document of several seconds (about 7 s on a 2-core EPYC) with a small answer: 2000
#: problems of 64 contacts whose normals lie in one half-plane, so each is the O(N^3)
#: decomposition and "no grasp". (Since the closed-form box solve, spread(18) problems are
#: solved in milliseconds and their answers, ~3.5 MB each, dominate: an interrupt would land in
#: the final write.)
# Long work for the Ctrl-C tests: several seconds, far longer than their delays (0.5 s, 1 s),
# so the interrupt comes during the work and not during the final write (where it is held
# until the answer is whole). 6000 regions problems of 64 contacts (about 22 MB of JSON);
# and a synthesize of a regular 100-gon, which runs to the box limit (tens of seconds).
LONG_REGIONS = [
    {
        "contacts": [
            {"theta": 3.0 * i / 64, "tau_min": -1 + 0.01 * i, "tau_max": 0.5} for i in range(64)
        ]
    }
] * 6000
LONG_SYNTHESIZE = {
    "polygon": [
        [math.cos(2 * math.pi * k / 100), math.sin(2 * math.pi * k / 100)] for k in range(100)
    ]
}


def test_samples_over_a_document_are_refused_naming_the_limit():
    doc = [dict(CASE3, samples=100_000)] * 100
    with pytest.raises(Grasp2dError) as e:
        grasp2d.run("fourth-finger", doc)
    assert e.value.field == "[10].samples"
    assert "MAX_DOCUMENT_SAMPLES" in e.value.reason and "1000000" in e.value.reason


@pytest.mark.parametrize(("n", "mu"), [(64, None), (64, 0.3), (24, 0.3)])
def test_regions_at_the_contact_limit_are_refused_by_their_grasp_count(n, mu):
    with pytest.raises(Grasp2dError) as e:
        grasp2d.run("regions", spread(n, mu))
    assert e.value.field == "contacts"
    assert "MAX_GRASPS" in e.value.reason and "10000" in e.value.reason


def test_a_batch_that_cannot_be_allocated_raises_memory_error():
    # Zero-stride views: 2**40 rows take no memory in numpy, but the answer's arrays would
    # take 8 TB each (the input is only read a chunk at a time).
    n = 2**40
    alpha = np.broadcast_to(np.array([[0.0, 2.774, 1.570, 4.112]]), (n, 4))
    tau = np.broadcast_to(np.array([[0.2, 1.0, 0.4]]), (n, 3))
    rng = np.broadcast_to(np.array([[-2.463, -0.160]]), (n, 2))
    with pytest.raises(MemoryError, match="tau_opt: cannot allocate 1099511627776 rows"):
        grasp2d.fourth_finger_batch(alpha, tau, rng)
    # The interpreter is still there, and a normal batch works.
    b = grasp2d.fourth_finger_batch(alpha[:3], tau[:3], rng[:3])
    assert np.round(b.tau_opt, 3).tolist() == [-0.938] * 3


def interrupt_after(seconds: float) -> threading.Timer:
    """SIGINT's effect in this process (KeyboardInterrupt in the main thread) after a delay."""
    timer = threading.Timer(seconds, _thread.interrupt_main)
    timer.start()
    return timer


@pytest.mark.parametrize(
    ("command", "doc"), [("regions", LONG_REGIONS), ("synthesize", LONG_SYNTHESIZE)]
)
def test_run_is_interrupted_by_ctrl_c(command: str, doc: object):
    text = json.dumps(doc)
    timer = interrupt_after(0.5)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            _core.run(command, text)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 0.5 + INTERRUPT_BOUND
    # The module is usable afterwards.
    assert json.loads(_core.run("fourth-finger", json.dumps(CASE3)))["case"] == 3


def test_batch_is_interrupted_by_ctrl_c():
    # About 4 s on two cores at 2.6 M problems/s; the outputs are reserved up front, and
    # only the rows written before the interrupt touch memory.
    n = 10_000_000
    alpha = np.broadcast_to(np.array([[0.0, 2.774, 1.570, 4.112]]), (n, 4))
    tau = np.broadcast_to(np.array([[0.2, 1.0, 0.4]]), (n, 3))
    rng = np.broadcast_to(np.array([[-2.463, -0.160]]), (n, 2))
    timer = interrupt_after(0.5)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            grasp2d.fourth_finger_batch(alpha, tau, rng)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 0.5 + INTERRUPT_BOUND


@pytest.mark.parametrize(
    ("command", "body"), [("regions", LONG_REGIONS), ("synthesize", LONG_SYNTHESIZE)]
)
def test_cli_ends_with_130_soon_after_sigint(tmp_path: Path, command: str, body: object):
    doc = tmp_path / "long.json"
    doc.write_text(json.dumps(body))
    proc = subprocess.Popen(
        [str(GRASP2D), command, str(doc)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    time.sleep(1.0)
    assert proc.poll() is None, "the document should take longer than a second"
    proc.send_signal(signal.SIGINT)
    try:
        stdout, stderr = proc.communicate(timeout=INTERRUPT_BOUND)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"no exit within {INTERRUPT_BOUND} s of SIGINT")
    assert proc.returncode == 130, stderr
    assert stdout == b""
    assert stderr == b"grasp2d: error: interrupted\n"  # one line, no traceback


def test_cli_ctrl_c_while_a_large_mask_is_traced(tmp_path: Path):
    # A 4000 × 4000 disc (the largest image accepted) takes seconds to label and trace;
    # Ctrl-C then stops it within the bound with one line (issue 21: 28-35 s and a traceback).
    pytest.importorskip("skimage")
    from PIL import Image

    y, x = np.ogrid[:4000, :4000]
    disc = ((x - 1999.5) ** 2 + (y - 1999.5) ** 2 < 1600.0**2).astype(np.uint8) * 255
    Image.fromarray(disc).save(tmp_path / "disc.png")
    proc = subprocess.Popen(
        [str(GRASP2D), "polygon", str(tmp_path / "disc.png")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    time.sleep(0.5)  # main() runs by then (its imports are inside the handler of Ctrl-C)
    if proc.poll() is not None:
        pytest.skip("the mask was traced within 0.5 s on this machine: nothing to interrupt")
    proc.send_signal(signal.SIGINT)
    try:
        stdout, stderr = proc.communicate(timeout=INTERRUPT_BOUND)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"no exit within {INTERRUPT_BOUND} s of SIGINT")
    assert proc.returncode == 130, stderr
    # Nothing, or (a Ctrl-C during the final write) the whole answer.
    assert stdout == b"" or json.loads(stdout)["area"] > 0
    assert stderr == b"grasp2d: error: interrupted\n"


def _writing_a_big_answer(tmp_path: Path, n: int, lobes: float) -> subprocess.Popen:
    """`grasp2d polygon` of an n-vertex outline (radius 1 + lobes·cos 7θ), once the first byte
    of its answer has arrived: the CLI is then inside the final write, blocked on this reader."""
    angles = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    radius = 1.0 + lobes * np.cos(7.0 * angles)
    ring = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)]).tolist()
    doc = tmp_path / "big.json"
    doc.write_text(json.dumps({"polygon": ring}))
    proc = subprocess.Popen(
        [str(GRASP2D), "polygon", str(doc)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        bufsize=0,  # read(1) takes one byte from the pipe, not a buffer's worth
    )
    assert proc.stdout is not None
    assert proc.stdout.read(1) == b"{"  # the write has begun
    return proc


def test_ctrl_c_during_the_final_write_leaves_a_whole_answer(tmp_path: Path):
    # A `polygon` answer of a 20 000-vertex outline is several MB: far more than a pipe
    # holds, so once its first bytes arrive the CLI is inside the final write, blocked on
    # this reader. A Ctrl-C then must not cut the JSON; the exit status still says 130.
    n = 20_000
    proc = _writing_a_big_answer(tmp_path, n, lobes=0.3)
    first = b"{"
    proc.send_signal(signal.SIGINT)
    time.sleep(0.2)  # let the handler run while the write is still blocked on the pipe
    try:
        rest, stderr = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail("the CLI did not finish its write after SIGINT")
    answer = json.loads(first + rest)
    assert len(answer["edges"]) == n
    assert proc.returncode == 130, stderr
    assert b"Traceback" not in stderr


def test_a_second_ctrl_c_during_the_final_write_stops_at_once(tmp_path: Path):
    # The reader stopped reading: the first Ctrl-C is held, the second ends the command.
    proc = _writing_a_big_answer(tmp_path, 20_000, lobes=0.0)
    proc.send_signal(signal.SIGINT)
    time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=INTERRUPT_BOUND)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"no exit within {INTERRUPT_BOUND} s of the second SIGINT")
    assert proc.returncode == 130
    proc.communicate()
