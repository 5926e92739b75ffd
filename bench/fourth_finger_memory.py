"""Memory of grasp2d.fourth_finger_batch: resident growth for n problems against the output size.

Issue 11: "a 10⁶-problem batch grew resident memory by 308 MiB for 48 MiB of output". The
script builds n random problems (the inputs are counted apart), then measures, around the one
call, the growth of the peak resident set (``ru_maxrss``, what the kernel charges the process,
Rust's allocations included) and, with ``tracemalloc``, what Python allocated and what the
answer holds (its arrays' ``nbytes`` and the ``reason`` list). It prints the figures per
problem and the machine. Not a test: run it by hand, in a fresh process (the peak is
monotone, so one measurement per process),

    .venv/bin/python bench/fourth_finger_memory.py [--n 1000000]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
import tracemalloc

import numpy as np

import grasp2d
from machine import cpu_name

MiB = 1024 * 1024



def peak_rss() -> int:
    """Peak resident set of this process in bytes (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def current_rss() -> int:
    with open("/proc/self/statm", encoding="ascii") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000, help="problems in the batch")
    parser.add_argument(
        "--refused", action="store_true", help="make row 0 a refused one (unordered range)"
    )
    args = parser.parse_args()
    n = args.n
    rng = np.random.default_rng(11)
    alpha = rng.uniform(0.0, 2 * np.pi, size=(n, 4))
    tau = rng.uniform(-2.0, 2.0, size=(n, 3))
    lo = rng.uniform(-3.0, 2.5, size=n)
    tau4_range = np.column_stack([lo, lo + rng.uniform(0.05, 3.0, size=n)])
    if args.refused:
        tau4_range[0] = [1.0, 0.0]
    inputs = alpha.nbytes + tau.nbytes + tau4_range.nbytes
    grasp2d.fourth_finger_batch(alpha[:10], tau[:10], tau4_range[:10])  # load, warm up

    tracemalloc.start()
    rss0, peak0 = current_rss(), peak_rss()
    t0 = time.perf_counter()
    out = grasp2d.fourth_finger_batch(alpha, tau, tau4_range, lambda_=0.5)
    elapsed = time.perf_counter() - t0
    rss1, peak1 = current_rss(), peak_rss()
    _, py_peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()

    fields = [getattr(out, name) for name in out.__dataclass_fields__]
    arrays = sum(v.nbytes for v in fields if v.dtype != object)
    reasons = out.reason
    reason_list = (reasons.nbytes if reasons.dtype == object else 0) + sum(
        sys.getsizeof(r) for r in reasons if r
    )  # empty strings are one shared object
    answer = arrays + reason_list
    print(f"machine: {cpu_name()}, {os.cpu_count()} logical cores, Python {sys.version.split()[0]}")
    print(f"problems: {n}, inputs {inputs / MiB:.1f} MiB (not counted), {elapsed:.2f} s")
    print(f"answer: arrays {arrays / MiB:.1f} MiB + reason list {reason_list / MiB:.1f} MiB"
          f" = {answer / MiB:.1f} MiB ({answer / n:.0f} B/problem)")
    print(f"resident after the call: +{(rss1 - rss0) / MiB:.1f} MiB"
          f" ({(rss1 - rss0) / n:.0f} B/problem)")
    print(f"peak resident during the call: +{(peak1 - max(peak0, rss0)) / MiB:.1f} MiB"
          f" above the resident set before it ({(peak1 - max(peak0, rss0)) / n:.0f} B/problem)")
    print(f"Python allocations (tracemalloc) peak: {py_peak / MiB:.1f} MiB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
