"""``grasp2d catalog`` and :func:`grasp2d.catalog`: one question (a template document) over
many parts — a folder or glob of outline files, a JSON Lines file of documents, a
(Geo)Parquet table — spread over the cores of this machine or a Dask cluster, one row per part,
written as it finishes and resumed after an interruption (docs/catalog.md).

* :mod:`._parts`: INPUT to parts (ids, where each polygon comes from);
* :mod:`._run`: one part on a worker: its document, ``_core.run``, its row (never raises);
* :mod:`._process`: the Dask task, a batch of parts, each run in the worker's child process,
  stopped past its time limit or the worker's memory limit (a status-1 row);
* :mod:`._store`: the folder of Parquet part files, what is done, resuming;
* :mod:`.cli`: the subcommand's arguments; :mod:`.report`: the HTML page of a catalog.

Dask (``distributed``), pandas and pyarrow are the ``grasp2d[catalog]`` extra, imported only
when a catalog runs. The local default is a ``distributed.LocalCluster`` of one-thread worker
processes, one per core: the core releases the GIL, so threads would run as fast, but only a
process boundary bounds a part's memory (the worker's memory limit, enforced by its nanny) and
survives a part that crashes its worker (the task is retried on another worker, and reported
as a row if it kills every one); it is also the very code path of a remote cluster.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from grasp2d._catalog._parts import Part
    from grasp2d._catalog._store import Store

# Nothing else of the catalog's modules at import (``import grasp2d`` and the command line's
# start-up stay as they were): they load when a catalog runs.
from grasp2d._catalog._constants import BAD_INPUT, COMMANDS, DEFAULT_TIME_LIMIT, FAILURE, OK

__all__ = ["BAD_INPUT", "COMMANDS", "DEFAULT_TIME_LIMIT", "FAILURE", "OK", "catalog"]

#: Rows per part file, and the longest wait before finished rows are written.
PARTITION_ROWS = 1000
FLUSH_SECONDS = 10.0

#: The default batching of parts into Dask tasks (:func:`default_batch`).
BATCH_MAX, TASKS_PER_WORKER = 16, 8

EXTRA = "pip install 'grasp2d[catalog]'"


class CatalogError(ValueError):
    """Bad arguments of a catalog (``field: problem``); the CLI's exit 2."""


def _need_extra() -> None:
    missing = []
    for module in ("distributed", "pandas", "pyarrow"):
        try:
            __import__(module)
        except ImportError:
            missing.append(module)
    if missing:
        raise CatalogError(
            f"catalog: needs the optional dependencies {', '.join(missing)}: {EXTRA}"
        )


def _template(doc: Any) -> dict:
    if doc is None:
        return {}
    if isinstance(doc, (str, os.PathLike)):
        path = os.fspath(doc)
        try:
            with open(path, encoding="utf-8-sig") as f:
                text = f.read()
        except OSError as e:
            raise CatalogError(f"--doc: cannot read {path}: {e.strerror or e}") from None
        try:
            doc = json.loads(text)
        except ValueError as e:
            raise CatalogError(f"--doc: {path}: is not valid JSON ({e})") from None
        if isinstance(doc, dict):
            # Files named in the template are relative to it, as for `grasp2d COMMAND FILE`.
            from grasp2d.io import files as _polygon_io

            doc = _polygon_io.resolve_problem(doc, "", os.path.dirname(os.path.abspath(path)))
    if not isinstance(doc, Mapping):
        raise CatalogError(f"--doc: must be one JSON object (a problem), got {type(doc).__name__}")
    return dict(doc)


@contextlib.contextmanager
def _client(
    client: Any, scheduler: str | None, workers: int | None, memory_limit: Any
) -> Iterator[Any]:
    """The Dask client to run on: the one given, one connected to ``scheduler``, or a
    LocalCluster of ``workers`` one-thread processes (all cores by default), closed after."""
    if client is not None:
        yield client
        return
    import logging

    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            c = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError, ValueError) as e:
            raise CatalogError(f"--scheduler: cannot connect to {scheduler}: {e}") from None
        try:
            yield c
        finally:
            c.close()
        return
    with _workers_ignore_ctrl_c():
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            memory_limit=memory_limit,
            dashboard_address="127.0.0.1:0",  # None still binds 8787 for the HTTP routes
            silence_logs=logging.CRITICAL,
        )
    c = Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


@contextlib.contextmanager
def _workers_ignore_ctrl_c() -> Iterator[None]:
    """SIGINT ignored while the local workers start: processes inherit an ignored signal, so
    a terminal's Ctrl-C (sent to the whole process group) reaches only this process, which
    writes what finished and closes the cluster, instead of every worker printing its
    KeyboardInterrupt. (A worker restarted later by its nanny does not inherit it.)"""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.getsignal(signal.SIGINT)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous if previous is not None else signal.SIG_DFL)


class _Progress:
    """The bar on stderr (tqdm, on a terminal only): parts done of all, failed, rate, ETA."""

    def __init__(self, total: int, done: int, show: bool | None):
        from tqdm import tqdm

        show = sys.stderr.isatty() if show is None else show
        self.failed = 0
        # The size once, from shutil: a terminal that reports 0 × 0 (a pty without a size)
        # gets 80 × 24, where tqdm's own reading would hide the bar.
        size = shutil.get_terminal_size()
        self.bar = tqdm(
            total=total,
            initial=done,
            unit="part",
            desc="grasp2d catalog",
            disable=not show,
            file=sys.stderr,
            ncols=size.columns,
            nrows=size.lines,
        )
        self.bar.set_postfix_str("failed 0")

    def update(self, row: Mapping) -> None:
        if row["status"] != OK:
            self.failed += 1
            self.bar.set_postfix_str(f"failed {self.failed}", refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def _died(part: Part, error: BaseException | None, tries: Any) -> dict:
    from grasp2d._catalog._run import WORKER_DIED

    if error is None:
        reason = "its worker was lost"
    else:
        reason = " ".join(str(error).split())[:300] or type(error).__name__
    return {
        "id": part.id,
        "status": FAILURE,
        "error": WORKER_DIED.format(reason, tries),
        "seconds": None,
    }


def catalog(
    parts: Any,
    doc: Any = None,
    *,
    command: str = "synthesize",
    out: str | os.PathLike | None = None,
    client: Any = None,
    scheduler: str | None = None,
    workers: int | None = None,
    memory_limit: Any = "auto",
    time_limit: float | None = DEFAULT_TIME_LIMIT,
    simplify: float | None = None,
    geometry: str | None = None,
    id: str | None = None,
    partition_rows: int = PARTITION_ROWS,
    batch: int | None = None,
    progress: bool | None = None,
    summary: Callable[[str], Any] | None = None,
    runner: Callable[..., dict] | None = None,
) -> Any:
    """Ask one question of many parts; one row per part, as a pandas DataFrame.

    ``parts``: a folder or glob of outline files (every format of :func:`grasp2d.polygon`),
    a ``.jsonl`` file of documents, a ``.parquet`` table or a pandas/GeoPandas DataFrame with
    a ``geometry`` column (WKB, WKT or geometry objects; ``geometry=`` names another, ``id=``
    the column of ids), a mapping ``{id: polygon}`` or a sequence of polygons.
    ``doc``: the template document (a dict or a JSON file), the part's polygon put in as its
    ``polygon``; by default ``{}``: ``command``'s defaults. ``command``: ``"synthesize"``
    (default), ``"check"``, ``"regions"``, ``"fourth-finger"`` or ``"polygon"``.

    Columns: ``id``, ``status`` (0, 1 or 2 as the command line's exit), ``error`` (its one-line
    message, after ``grasp2d: error:``), ``seconds``, the answer's main fields (synthesize:
    ``quality``, ``upper_bound``, ``gap``, ``certified``, ``timed_out``, ``reason``, ``edges``,
    ``contacts`` as JSON text, …), and ``document`` and ``answer``, the JSON texts run and
    answered (the answer of ``grasp2d COMMAND`` on that document, byte for byte).

    Runs on ``client`` (a ``distributed.Client``), else on the cluster at ``scheduler``,
    else on a local cluster of ``workers`` processes (all cores), each bounded by
    ``memory_limit`` (Dask's: ``"auto"`` shares the memory, ``"2GB"``, …), ``batch`` parts a
    task (default :func:`default_batch`). Each part runs in a child process of its worker,
    stopped (a status-1 row) past its worker's memory limit or its time: ``time_limit``
    seconds, or for synthesize, whose document gets ``time_limit`` when it has none and whose
    search stops itself there, that limit plus a grace. ``simplify`` = tol replaces each
    polygon by ``grasp2d polygon``'s with ``"simplify": tol`` first. With ``out`` (a folder,
    e.g. ``"R.parquet"``) the rows are written as they finish, ``partition_rows`` a file, and a
    run with the same ``out`` computes only the parts with no row yet. ``progress``: a bar on
    stderr (default: when it is a terminal). ``summary`` is called with the closing line.
    ``runner`` is the per-part function (default :func:`grasp2d._catalog._run.run_part`).
    """
    from grasp2d._catalog._parts import PartsError, parts_of
    from grasp2d._catalog._run import columns, run_part
    from grasp2d._catalog._store import Store, StoreError

    if command not in COMMANDS:
        raise CatalogError(f"--command: must be one of {', '.join(COMMANDS)}, got {command!r}")
    for name, n in (
        ("--partition-rows", partition_rows),
        ("--workers", workers),
        ("--batch", batch),
    ):
        if n is not None and (isinstance(n, bool) or not isinstance(n, int) or n < 1):
            raise CatalogError(f"{name}: must be a positive integer, got {n!r}")
    for name, v in (("--time-limit", time_limit), ("--simplify", simplify)):
        if v is not None and (
            isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0 or v == float("inf")
        ):
            raise CatalogError(f"{name}: must be a positive number, got {v!r}")
    _need_extra()
    import pandas as pd

    if isinstance(memory_limit, str) and memory_limit != "auto":
        from dask.utils import parse_bytes

        try:
            parse_bytes(memory_limit)
        except ValueError:
            raise CatalogError(
                f"--memory-limit: must be bytes as Dask reads them (2GB, 500MiB) or auto, "
                f"got {memory_limit!r}"
            ) from None

    template = _template(doc)
    try:
        all_parts = parts_of(parts, geometry, id)
    except PartsError as e:
        raise CatalogError(str(e)) from None
    cols = columns(command)
    question = {
        "command": command,
        "document": template,
        "time_limit": time_limit,
        "simplify": simplify,
    }
    try:
        store = Store(os.fspath(out), question, cols) if out is not None else None
        done = store.ids() if store is not None else set()
    except StoreError as e:
        raise CatalogError(str(e)) from None
    todo = [p for p in all_parts if p.id not in done]
    rows: list[dict] = []
    counts = {OK: 0, FAILURE: 0, BAD_INPUT: 0}
    if todo:
        _compute(
            todo,
            rows,
            store,
            counts,
            len(all_parts),
            len(all_parts) - len(todo),
            client,
            scheduler,
            workers,
            memory_limit,
            partition_rows,
            batch,
            progress,
            runner or run_part,
            dict(command=command, template=template, time_limit=time_limit, simplify=simplify),
        )
    table = store.read() if store is not None else pd.DataFrame(rows, columns=[c for c, _ in cols])
    order = {p.id: i for i, p in enumerate(all_parts)}
    table = table[table["id"].isin(order)]
    table = table.iloc[table["id"].map(order).argsort()].reset_index(drop=True)
    if summary is not None:
        summary(_summary(table, len(todo), out))
    return table


def _compute(
    todo: list[Part],
    rows: list[dict],
    store: Store | None,
    counts: dict,
    total: int,
    earlier: int,
    client: Any,
    scheduler: str | None,
    workers: int | None,
    memory_limit: Any,
    partition_rows: int,
    batch: int | None,
    progress: bool | None,
    runner: Callable[..., dict],
    kwargs: dict,
) -> None:
    """Run ``todo`` on the cluster, rows into ``rows`` and the store as they finish."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    from grasp2d._catalog._process import run_batch

    pending: list[dict] = []
    last = time.monotonic()

    def flush() -> None:
        nonlocal last
        if store is not None:
            store.write(pending)
        pending.clear()
        last = time.monotonic()

    bar = _Progress(total, earlier, progress)
    with _client(client, scheduler, workers, memory_limit) as c:
        tries = c.run_on_scheduler(_allowed_failures)
        size = batch or default_batch(len(todo), len(c.scheduler_info().get("workers", {})))
        batches = [todo[i : i + size] for i in range(0, len(todo), size)]
        stamp = f"{os.getpid()}-{time.time_ns()}"
        futures = c.map(
            run_batch,
            batches,
            key=[f"grasp2d-parts-{stamp}-{i}" for i in range(len(batches))],
            pure=False,
            runner=runner,
            **kwargs,
        )
        batch_of = {f.key: b for f, b in zip(futures, batches, strict=True)}

        def take(f: Any, alone: bool) -> list[Part]:
            """Take the rows of a finished batch; the parts to run again alone when its worker
            died (Dask blames every task of a dead worker, not only the one that killed it, and
            no row of the batch came back); a part that died alone too is a row."""
            if f.status == "finished":
                new = f.result()
            else:
                error = f.exception()
                # A future of a dead worker's task can also come back with no exception
                # (distributed 2026.11 under load: status not "finished", exception None, seen
                # in CI), which is the death again, not the part's nor the cluster's fault.
                if error is not None and not isinstance(error, KilledWorker):
                    # Not the part's doing (its runner never raises): the cluster's.
                    where = "a worker" if scheduler or client else "a local worker"
                    raise CatalogError(
                        f"--scheduler: {where} could not run part {batch_of[f.key][0].id!r}: "
                        f"{type(error).__name__}: {error} (every worker needs "
                        "grasp2d[catalog], the same version as here)"
                    ) from None
                if not alone:
                    f.release()
                    return batch_of[f.key]
                new = [_died(p, error, 2 * tries) for p in batch_of[f.key]]
            f.release()
            for row in new:
                rows.append(row)
                pending.append(row)
                counts[row["status"]] = counts.get(row["status"], 0) + 1
                bar.update(row)
            if len(pending) >= partition_rows or time.monotonic() - last >= FLUSH_SECONDS:
                flush()
            return []

        try:
            killed = [p for f in as_completed(futures) for p in take(f, False)]
            for k, p in enumerate(killed):
                key = f"grasp2d-alone-{stamp}-{k}"
                futures = [c.submit(run_batch, [p], key=key, pure=False, runner=runner, **kwargs)]
                batch_of[futures[0].key] = [p]
                take(_wait(futures[0]), True)
        finally:
            # Ctrl-C, a lost scheduler, or the end: what finished is written either way.
            bar.close()
            flush()
            c.cancel([f for f in futures if not f.done()])


def default_batch(parts: int, workers: int) -> int:
    """Parts per task when ``batch`` is not given: enough tasks for every worker to get
    :data:`TASKS_PER_WORKER` of them (the last ones balance the load), at most
    :data:`BATCH_MAX` parts a task (what a worker that dies takes with it)."""
    return max(1, min(BATCH_MAX, parts // (max(1, workers) * TASKS_PER_WORKER)))


def _wait(future: Any) -> Any:
    """``future`` once it is done (finished or failed)."""
    from distributed import wait

    wait([future])
    return future


def _allowed_failures(dask_scheduler: Any = None) -> int:
    """How many times the scheduler tries a task whose worker dies (run on the scheduler)."""
    return int(dask_scheduler.allowed_failures) + 1 if dask_scheduler is not None else 1


def _summary(table: Any, computed: int, out: Any) -> str:
    n = len(table)
    status = table["status"]
    ok, bad, failed = (
        int((status == OK).sum()),
        int((status == BAD_INPUT).sum()),
        int((status == FAILURE).sum()),
    )
    line = f"catalog: {n} parts ({computed} computed now, {n - computed} earlier): {ok} answered"
    if "certified" in table.columns:
        line += f" ({int((table['certified'] == True).sum())} certified)"  # noqa: E712 (nullable)
    # Parts the run's bounds stopped are status 1 too, but not grasp2d's failures: said apart.
    errors = table.loc[status == FAILURE, "error"].fillna("")
    stopped = [
        (int(errors.str.startswith(prefix).sum()), what)
        for prefix, what in (("time_limit:", "time"), ("memory:", "memory"))
    ]
    line += f", {bad + failed} failed ({bad} bad input, "
    line += f"{failed - sum(n for n, _ in stopped)} grasp2d failures"
    line += "".join(f", {n} stopped by the {what} limit" for n, what in stopped if n) + ")"
    return line + (f"; rows in {os.fspath(out)}" if out is not None else "")
