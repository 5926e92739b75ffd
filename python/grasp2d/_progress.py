"""The progress of a running ``synthesize`` search (docs/synthesis.md, "Progress"): the
core's record (Rust ``grasp2d::synthesis::progress``) read every ~50 ms by the bindings and
handed to a callback, and the one-line terminal bar of the command line built on it."""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import IO, Any, NamedTuple

from tqdm import tqdm


class SearchProgress(NamedTuple):
    """One reading of a running search: boxes evaluated, the best Q found (``lower``), the
    upper bound, their relative gap and the seconds since the search started. ``lower`` only
    rises and ``upper`` only falls; together they bracket the optimum."""

    boxes: int
    lower: float
    upper: float
    gap: float
    seconds: float


def adapter(
    callback: Callable[[SearchProgress], Any],
) -> Callable[[int, float, float, float], None]:
    """The core's four-argument callback (boxes, lower, upper, seconds) as a
    :class:`SearchProgress` for ``callback``."""

    def each(boxes: int, lower: float, upper: float, seconds: float) -> None:
        gap = (upper - lower) / upper if upper > 0 else 0.0
        callback(SearchProgress(boxes, lower, upper, gap, seconds))

    return each


def _line(p: SearchProgress) -> str:
    return (
        f"grasp2d synthesize: lower {p.lower:.6f}  upper {p.upper:.6f}  gap {p.gap:.2e}  "
        f"{p.boxes} boxes  {p.seconds:.1f} s"
    )


class SearchBar:
    """The terminal bar of a search: one status line on ``stream`` (stderr by default),
    shown only on a terminal and only once the search has run ``delay`` seconds, so short
    runs, pipes and logs stay clean. Call it with each :class:`SearchProgress`, then
    :meth:`close`."""

    def __init__(self, stream: IO[str] | None = None, delay: float = 1.0) -> None:
        stream = sys.stderr if stream is None else stream
        on_terminal = bool(getattr(stream, "isatty", lambda: False)())
        self.delay = delay
        self.bar: tqdm | None = None
        self.stream = stream if on_terminal else None

    def __call__(self, p: SearchProgress) -> None:
        if self.stream is None or p.seconds < self.delay:
            return
        if self.bar is None:
            self.bar = tqdm(file=self.stream, bar_format="{desc}", leave=True)
        self.bar.set_description_str(_line(p))

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None
