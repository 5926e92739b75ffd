"""What every figure shares: colours, units, number formatting, reading an answer, new
Axes and the combined figures' grid."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from matplotlib.axes import Axes
from matplotlib.figure import Figure

TAU_UNIT = "length units of the object"
WRENCH_UNIT = "wrench-space distance"

# One colour per finger / face / contact, the same in every figure.
COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")
FEASIBLE = "0.15"  # the papers' "dark segment"


def _get(answer: Any, key: str, default: Any = None) -> Any:
    """A field of an Answer or a dict, as plain data."""
    if answer is None:
        return default
    try:
        value = answer[key]
    except (KeyError, TypeError):
        return default
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, list):
        return [x.to_dict() if hasattr(x, "to_dict") else x for x in value]
    return value


def _require(answer: Any, key: str, hint: str) -> Any:
    value = _get(answer, key)
    if value is None:
        raise ValueError(f"{key}: the answer has no {key!r}; {hint}")
    return value


def _new_axes(
    ax: Axes | None, projection: str | None = None, size: tuple[float, float] = (6.4, 4.8)
) -> Axes:
    if ax is not None:
        return ax
    fig = Figure(figsize=size, layout="constrained")
    return fig.add_subplot(projection=projection)


def _fmt(x: float | None, digits: int = 3) -> str:
    if x is None:
        return "∞"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0  # no "−0.000"
    return f"{x:.{digits}f}".replace("-", "−")


def _interval(lo: float | None, hi: float | None) -> str:
    return f"[{_fmt(-math.inf if lo is None else lo)}, {_fmt(math.inf if hi is None else hi)}]"


def _style_3d(ax: Axes, labels: Sequence[str]) -> None:
    """Few ticks, small tick labels and axis labels clear of them, on a 3D Axes."""
    from matplotlib.ticker import MaxNLocator

    for axis, label in zip((ax.xaxis, ax.yaxis, ax.zaxis), labels, strict=True):
        axis.set_major_locator(MaxNLocator(4))
        axis.set_label_text(label, fontsize=8)
        axis.labelpad = 0
    ax.tick_params(labelsize=6, pad=0)


def _grid(n: int, cols: int, size: tuple) -> tuple[Figure, int, int]:
    """A figure for n panels of ``size`` inches in rows of ``cols``, with fixed margins in
    inches (a layout engine would double the drawing time)."""
    cols = min(n, cols)
    rows = math.ceil(n / cols)
    top, bottom, left, right = 0.75, 0.55, 0.75, 0.25
    width, height = size[0] * cols, size[1] * rows + top
    fig = Figure(figsize=(width, height))
    fig.subplots_adjust(
        left=left / width,
        right=1 - right / width,
        bottom=bottom / height,
        top=1 - top / height,
        wspace=0.28,
        hspace=0.4,
    )
    return fig, rows, cols


def _suptitle(fig: Figure, text: str) -> None:
    fig.suptitle(text, fontsize=12, y=1 - 0.15 / fig.get_figheight(), va="top")
