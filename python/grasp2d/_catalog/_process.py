"""The part's process: every part of a catalog runs in a child process of its worker, one at a
time, so that a part can be stopped — past its time limit, past the memory its worker may use
— without stopping the worker or the rest of its batch.

The core releases the GIL but cannot be interrupted from Python: a thread running a search
that does not end can only end with its process. So each worker (each of its threads) keeps
one child, ``python -m grasp2d._catalog._process``, started on its first part and again after
one was stopped; the worker sends it the part (pickled, over a pipe), waits for the row at most
the part's wall time while watching the child's memory (psutil, a dependency of Dask's
``distributed``), and kills it when either is passed: the part is then a status-1 row saying
which limit, and the next part gets a fresh child. A child that dies by itself (a crash) is a
status-1 row too. The child dies with its worker (``PR_SET_PDEATHSIG`` on Linux; elsewhere it
ends when its pipe closes).
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Mapping
from typing import Any

from grasp2d._catalog._constants import FAILURE

#: Seconds a synthesize part may run past its search's ``time_limit`` (reading and tracing
#: its file, simplifying, the certificate's last step) before it is stopped, and the share of
#: the limit added to them.
GRACE_SECONDS, GRACE_SHARE = 5.0, 0.1

#: How often the worker looks at its child's memory while it waits (seconds).
WATCH_SECONDS = 0.05

TIME_ERROR = "time_limit: the part was still running after {:g} s, its limit ({}), and was stopped"
MEMORY_ERROR = (
    "memory: the part used {:.0f} MB, past the {:.0f} MB its worker's memory limit allows a "
    "part (--memory-limit), and was stopped"
)
DIED_ERROR = "worker: the part's process died ({}) (please report this with the input)"

_HEADER = 8
READY = b"R"


def _dumps(value: Any) -> bytes:
    """Pickled for the child: by cloudpickle (a dependency of Dask) when there, so that a
    runner that came to the worker by value (a lambda, a function of ``__main__``) goes on to
    the child as it came; plain pickle reads it back."""
    try:
        import cloudpickle  # type: ignore[import-untyped]  # (no stubs)
    except ImportError:
        return pickle.dumps(value)
    return cloudpickle.dumps(value)


def _frame(data: bytes) -> bytes:
    return len(data).to_bytes(_HEADER, "little") + data


def wall(
    command: str, template: Mapping, part: Any, time_limit: float | None
) -> tuple[float | None, str]:
    """The seconds ``part`` may run, and what they are. Synthesize searches stop themselves at
    their document's ``time_limit`` (the part's own, else the template's, else the catalog's)
    with their best grasp: they get that limit plus a grace. Every other command gets the
    catalog's ``time_limit`` itself. None: no limit."""
    if time_limit is None:
        return None, ""
    if command != "synthesize":
        return float(time_limit), "--time-limit"
    own: Any = None
    if part.kind == "document" and isinstance(part.value, Mapping):
        own = part.value.get("time_limit")
    if own is None:
        own = template.get("time_limit")
    limit = own if isinstance(own, (int, float)) and not isinstance(own, bool) else time_limit
    limit = max(0.0, float(limit))
    return (
        limit * (1 + GRACE_SHARE) + GRACE_SECONDS,
        f"the search's time_limit {limit:g} s and {GRACE_SHARE:.0%} + {GRACE_SECONDS:g} s",
    )


class PartProcess:
    """One child process that runs parts one at a time (see the module's doc)."""

    def __init__(self) -> None:
        self.proc: subprocess.Popen | None = None

    def _start(self) -> subprocess.Popen:
        # The worker's own import path (a test's or a script's folder too), so that the child
        # can unpickle the runner as the worker did.
        path = os.pathsep.join(p for p in sys.path if p)
        env = dict(os.environ, PYTHONPATH=path)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "grasp2d._catalog._process"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            env=env,
        )
        # Its start-up (Python, grasp2d) is not the first part's time: wait for its ready byte.
        assert self.proc.stdout is not None
        if self.proc.stdout.read(1) != READY:
            code = self.proc.wait()
            raise RuntimeError(f"the part's process did not start (exit status {code})")
        return self.proc

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.kill()
            self.proc.wait()
            for pipe in (self.proc.stdin, self.proc.stdout):
                if pipe is not None:
                    pipe.close()
            self.proc = None

    def run(
        self,
        runner: Callable[..., dict],
        part: Any,
        kwargs: Mapping[str, Any],
        seconds: float | None,
        what: str,
        memory: int | None,
    ) -> dict:
        """The row of ``runner(part, **kwargs)`` run in the child, or the row of its stop."""
        proc = self.proc if self.proc is not None and self.proc.poll() is None else self._start()
        assert proc.stdin is not None and proc.stdout is not None
        start = time.monotonic()
        try:
            proc.stdin.write(_frame(_dumps((runner, part, dict(kwargs)))))
            proc.stdin.flush()
        except BrokenPipeError:
            return self._died(part, start)
        fd = proc.stdout.fileno()
        data = bytearray()
        watch = _Memory(proc.pid) if memory else None
        while True:
            left = None if seconds is None else start + seconds - time.monotonic()
            if left is not None and left <= 0:
                self.stop()
                return _stopped(part, start, TIME_ERROR.format(seconds, what))
            ready, _, _ = select.select([fd], [], [], min(WATCH_SECONDS, left or WATCH_SECONDS))
            if ready:
                chunk = os.read(fd, 1 << 20)
                if not chunk:
                    return self._died(part, start)
                data += chunk
                if len(data) >= _HEADER:
                    n = int.from_bytes(data[:_HEADER], "little")
                    if len(data) >= _HEADER + n:
                        return pickle.loads(bytes(data[_HEADER : _HEADER + n]))
            if watch is not None and memory is not None:
                used = watch.rss()
                if used > memory:
                    self.stop()
                    return _stopped(part, start, MEMORY_ERROR.format(used / 1e6, memory / 1e6))

    def _died(self, part: Any, start: float) -> dict:
        assert self.proc is not None
        code = self.proc.wait()
        self.stop()
        how = f"signal {-code}" if code < 0 else f"exit status {code}"
        return _stopped(part, start, DIED_ERROR.format(how))


class _Memory:
    """The resident memory of the child (0 when psutil is missing or the child is gone)."""

    def __init__(self, pid: int):
        try:
            import psutil  # type: ignore[import-untyped]  # (no stubs; a dask dependency)

            self.proc: Any = psutil.Process(pid)
        except Exception:  # no psutil, or the child already gone: nothing to watch
            self.proc = None

    def rss(self) -> int:
        if self.proc is None:
            return 0
        try:
            return int(self.proc.memory_info().rss)
        except Exception:  # the child ended meanwhile: its read tells
            return 0


def _stopped(part: Any, start: float, error: str) -> dict:
    return {
        "id": part.id,
        "status": FAILURE,
        "error": error,
        "seconds": time.monotonic() - start,
    }


_local = threading.local()


def worker_memory_limit() -> int | None:
    """The memory a part's process may use: the memory limit of the Dask worker this runs on
    (bytes) shared by its threads (each has a child), None outside one or unlimited."""
    try:
        from distributed import get_worker

        worker = get_worker()
        limit = worker.memory_manager.memory_limit
        threads = max(1, int(worker.state.nthreads))
    except Exception:  # not on a worker (ValueError), or another distributed: no limit known
        return None
    return int(limit) // threads if limit else None


def run_batch(
    parts: list,
    runner: Callable[..., dict],
    command: str,
    template: Mapping,
    time_limit: float | None,
    simplify: float | None,
) -> list[dict]:
    """The Dask task: the rows of ``parts``, each run in this thread's child process within
    its wall time (:func:`wall`) and the worker's memory limit."""
    process = getattr(_local, "process", None)
    if process is None:
        process = _local.process = PartProcess()
    memory = worker_memory_limit()
    kwargs = dict(command=command, template=template, time_limit=time_limit, simplify=simplify)
    rows = []
    for part in parts:
        seconds, what = wall(command, template, part, time_limit)
        rows.append(process.run(runner, part, kwargs, seconds, what, memory))
    return rows


def _serve() -> None:
    """The child: read a part, write its row, until the pipe closes."""
    if sys.platform.startswith("linux"):
        import contextlib
        import ctypes

        with contextlib.suppress(OSError, AttributeError):  # die with the worker
            ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG = 1
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the worker decides; a Ctrl-C is its
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # anything printed goes to stderr, never into the rows' pipe
    inp = sys.stdin.buffer
    import grasp2d._catalog._run  # noqa: F401 (what run_part needs, before the first part)

    out.write(READY)
    out.flush()
    while True:
        header = inp.read(_HEADER)
        if len(header) < _HEADER:
            return
        runner, part, kwargs = pickle.loads(inp.read(int.from_bytes(header, "little")))
        out.write(_frame(pickle.dumps(runner(part, **kwargs))))
        out.flush()


if __name__ == "__main__":
    _serve()
