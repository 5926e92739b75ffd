"""The machine a benchmark ran on, for the line each bench script prints first: a ratio is
only comparable with the CPU, the number of cores and the Python it was measured with."""

from __future__ import annotations

import os
import platform


def cpu_name() -> str:
    """The CPU's model name (Linux's /proc/cpuinfo), else what :mod:`platform` knows."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def describe() -> str:
    """``<CPU>, <n> logical cores, <OS> <arch>, Python <version>``."""
    return (
        f"{cpu_name()}, {os.cpu_count()} logical cores, {platform.system()} "
        f"{platform.machine()}, Python {platform.python_version()}"
    )
