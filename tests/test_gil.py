"""fourth_finger_batch and run release the GIL while the core works."""

from __future__ import annotations

import json
import threading
import time

import numpy as np

import grasp2d


def spin_while(work) -> tuple:
    """Run ``work`` in a thread; count loop iterations of this thread meanwhile.

    Returns (iterations during the work, iterations per second of a plain spin, seconds).
    """
    done = threading.Event()

    def target() -> None:
        try:
            work()
        finally:
            done.set()

    # The loop's own rate, for comparison.
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < 0.2:
        n += 1
    rate = n / (time.perf_counter() - start)

    thread = threading.Thread(target=target)
    n, start = 0, time.perf_counter()
    thread.start()
    while not done.is_set():
        n += 1
        time.perf_counter()  # the same work per iteration as the rate loop
    elapsed = time.perf_counter() - start
    thread.join()
    return n, rate, elapsed


def test_batch_releases_the_gil():
    rng = np.random.default_rng(7)
    n = 300_000
    alpha = rng.uniform(0, 2 * np.pi, (n, 4))
    tau = rng.uniform(-2, 2, (n, 3))
    lo = rng.uniform(-3, 2, n)
    tau4_range = np.column_stack([lo, lo + 1.0])
    count, rate, elapsed = spin_while(lambda: grasp2d.fourth_finger_batch(alpha, tau, tau4_range))
    # Holding the GIL for the whole batch would leave this thread (almost) no iterations;
    # released, it keeps running at a good part of its own rate.
    assert elapsed > 0.05
    assert count > 0.2 * rate * elapsed, (count, rate, elapsed)


def test_run_releases_the_gil():
    doc = {
        "fingers": [
            {"alpha": 0.0, "tau": 0.2},
            {"alpha": 2.774, "tau": 1.0},
            {"alpha": 1.5708, "tau": 0.4},
        ],
        "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.16},
    }
    text = json.dumps([doc] * 20_000)
    count, rate, elapsed = spin_while(lambda: grasp2d._core.run("fourth-finger", text))
    assert elapsed > 0.05
    assert count > 0.2 * rate * elapsed, (count, rate, elapsed)
