"""The progress of a synthesize search: the callback's readings bracket the answer and are
monotone, the terminal bar, and the command line's JSON is the same on a terminal (pty)."""

from __future__ import annotations

import fcntl
import io
import itertools
import json
import os
import pty
import struct
import subprocess
import sys
import termios

import numpy as np
import pytest

import grasp2d
from grasp2d._progress import SearchBar, SearchProgress


def star(n: int, inner: float = 0.55) -> list[list[float]]:
    k = n // 2
    a = np.arange(2 * k) * np.pi / k
    r = np.where(np.arange(2 * k) % 2 == 0, 1.0, inner)
    return np.c_[r * np.cos(a), r * np.sin(a)].tolist()


# A search of a few tenths of a second (about 10^5 boxes): several readings at 50 ms. (The
# 30-edge star certifies 10^-4 with four friction fingers in 0.02 s since the facet bound.)
LONG = {"polygon": star(64), "fingers": 4, "mu": 0.3, "margin": 0.02, "lambda": 1.0,
        "tolerance": 1e-4}


def _long(progress=None):
    return grasp2d.synthesize(LONG["polygon"], fingers=4, mu=0.3, margin=0.02, lambda_=1.0,
                              tolerance=1e-4, progress=progress)


def test_readings_are_monotone_and_bracket_the_answer():
    seen: list[SearchProgress] = []
    a = _long(progress=seen.append)
    assert a.certified
    assert seen, "a search of 10^5 boxes is read at least once"
    for p in seen:
        assert isinstance(p, SearchProgress)
        assert p.lower <= a.upper_bound + 1e-12
        assert p.upper >= a.quality - 1e-12
        assert 0 <= p.lower <= p.upper
        assert p.gap == pytest.approx((p.upper - p.lower) / p.upper)
        assert 0 < p.boxes <= a.stats["boxes"] + a.stats["nodes"]
    for before, after in itertools.pairwise(seen):
        assert after.lower >= before.lower
        assert after.upper <= before.upper
        assert after.boxes >= before.boxes
        assert after.seconds >= before.seconds
    # The same answer as without a callback (the search does not depend on its readers).
    b = _long()
    assert (b.quality, b.upper_bound, b.stats["boxes"]) == (
        a.quality, a.upper_bound, a.stats["boxes"])


def test_an_exception_in_the_callback_stops_the_search():
    def stop(p: SearchProgress) -> None:
        raise RuntimeError(f"stop at {p.boxes}")

    with pytest.raises(RuntimeError, match="stop at"):
        _long(progress=stop)


def test_no_search_no_reading():
    seen: list[SearchProgress] = []
    a = grasp2d.synthesize([[0, 0], [1, 0], [1, 1], [0, 1]], fingers=3, progress=seen.append)
    assert a.quality == 0 and seen == []


def test_bad_progress_is_refused():
    with pytest.raises(grasp2d.Grasp2dError) as e:
        grasp2d.synthesize([[0, 0], [1, 0], [1, 1], [0, 1]], progress=3)  # type: ignore[arg-type]
    assert e.value.field == "progress"


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_bar_shows_the_bounds_on_a_terminal_only():
    p = SearchProgress(boxes=1234, lower=0.5, upper=0.51, gap=0.01 / 0.51, seconds=2.0)
    shown = _Terminal()
    bar = SearchBar(shown, delay=1.0)
    bar(p._replace(seconds=0.5))  # before the delay: nothing
    assert shown.getvalue() == ""
    bar(p)
    bar.close()
    text = shown.getvalue()
    for part in ("lower 0.500000", "upper 0.510000", "gap 1.96e-02", "1234 boxes", "2.0 s"):
        assert part in text
    piped = io.StringIO()
    bar = SearchBar(piped, delay=0.0)
    bar(p)
    bar.close()
    assert piped.getvalue() == ""


def _steady(answer: dict) -> dict:
    """The answer without its clock readings (stats.seconds, the trace's seconds)."""
    answer = dict(answer)
    answer["stats"] = {k: v for k, v in answer["stats"].items() if k != "seconds"}
    answer["trace"] = [row[1:] for row in answer["trace"]]
    return answer


def test_cli_json_is_the_same_with_stderr_a_terminal(tmp_path):
    # About two seconds (a 100-edge star at 10^-5): the bar shows on a terminal.
    doc = dict(LONG, polygon=star(100), tolerance=1e-5)
    path = tmp_path / "star.json"
    path.write_text(json.dumps(doc))
    cmd = [sys.executable, "-m", "grasp2d", "synthesize", str(path)]
    piped = subprocess.run(cmd, capture_output=True, text=True, check=True)
    assert piped.stderr == ""
    leader, follower = pty.openpty()
    # A terminal 120 columns wide (a new pty is 0 x 0, and the bar fits its width).
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
    try:
        run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=follower, check=True)
        os.close(follower)
        follower = -1
        shown = b""
        while True:
            try:
                chunk = os.read(leader, 65536)
            except OSError:
                break
            if not chunk:
                break
            shown += chunk
    finally:
        if follower != -1:
            os.close(follower)
        os.close(leader)
    assert _steady(json.loads(run.stdout)) == _steady(json.loads(piped.stdout))
    assert b"{" not in shown  # nothing of the answer on the terminal
    text = shown.decode()
    if text.strip():  # the search took over a second on this machine
        assert "grasp2d synthesize: lower" in text and "boxes" in text
