"""Issue 24: ``grasp2d catalog`` / :func:`grasp2d.catalog` over a folder, JSON Lines and tables.

Every row is compared with the answer of the single document for that part, run here through
the command line's own entry point (``grasp2d.cli.main``, the code of ``grasp2d COMMAND FILE``):
the same exit status, the same error line, the same JSON answer (but for the search's seconds).
The catalog runs on its local default (a LocalCluster of worker processes), on a real
``dask scheduler`` with two ``dask worker`` processes on 127.0.0.1, and is interrupted (Ctrl-C,
kill -9) and resumed.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import ezdxf
import numpy as np
import pytest
from PIL import Image

pd = pytest.importorskip("pandas")
pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

import grasp2d  # noqa: E402
from grasp2d import cli  # noqa: E402
from grasp2d._catalog import CatalogError  # noqa: E402
from grasp2d._catalog._process import DIED_ERROR, TIME_ERROR, wall  # noqa: E402
from grasp2d._catalog._run import WORKER_DIED, run_part  # noqa: E402

BIN = Path(sys.executable).parent


def _star(n: int, r: float = 0.3, phase: float = 0.0) -> list[list[float]]:
    """A star-shaped 2n-gon (simple, not convex): radii alternating 1 and 1 + r."""
    return [
        [
            (1 + r * (k % 2)) * math.cos(phase + math.pi * k / n),
            (1 + r * (k % 2)) * math.sin(phase + math.pi * k / n),
        ]
        for k in range(2 * n)
    ]


def _wkt(vertices) -> str:
    ring = [*vertices, vertices[0]]
    return "POLYGON ((" + ", ".join(f"{x!r} {y!r}" for x, y in ring) + "))"


def _svg(vertices) -> str:
    d = " ".join(f"{'M' if i == 0 else 'L'} {x!r} {y!r}" for i, (x, y) in enumerate(vertices))
    return f'<svg xmlns="http://www.w3.org/2000/svg"><path d="{d} Z"/></svg>\n'


def corpus(folder: Path) -> Path:
    """Good parts in every file format, and bad ones: a broken SVG, a self-crossing polygon,
    an unreadable image, an outline past synthesize's edge limit, an unknown kind of JSON."""
    folder.mkdir(exist_ok=True)
    (folder / "square.wkt").write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))\n")
    (folder / "house.geojson").write_text(
        json.dumps(
            {"type": "Polygon", "coordinates": [[[0, 0], [2, 0], [2, 1], [1, 1.8], [0, 1], [0, 0]]]}
        )
    )
    (folder / "sub").mkdir(exist_ok=True)
    (folder / "sub" / "star.svg").write_text(_svg(_star(5, 0.3)))
    doc = ezdxf.new()
    doc.modelspace().add_lwpolyline([(0, 0), (4, 0), (4, 1), (1, 1), (1, 3), (0, 3)], close=True)
    doc.saveas(folder / "ell.dxf")
    rows, cols = np.mgrid[0:60, 0:90]
    mask = ((cols - 40) / 30.0) ** 2 + ((rows - 30) / 18.0) ** 2 <= 1
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8), mode="L").save(folder / "ellipse.png")
    (folder / "broken.svg").write_text("<svg")
    (folder / "bow.wkt").write_text("POLYGON ((0 0, 1 1, 1 0, 0 1, 0 0))")
    (folder / "garbage.png").write_bytes(b"not an image")
    (folder / "many.wkt").write_text(_wkt(_star(60, 0.05)))  # 120 edges: no edge wall
    (folder / "feature.json").write_text('{"type": "Point", "coordinates": [0, 0]}')
    return folder


def single(command: str, document: dict, folder: Path, capsys) -> tuple[int, str, str]:
    """The command line on one document written into ``folder``: (status, stdout, stderr)."""
    path = folder / ".single.json"
    path.write_text(json.dumps(document))
    capsys.readouterr()
    status = cli.main([command, str(path)])
    out, err = capsys.readouterr()
    return status, out, err


def timeless(answer: dict) -> dict:
    """An answer without the seconds of the search (its stats and the trace's first column)."""
    a = json.loads(json.dumps(answer))
    if isinstance(a.get("stats"), dict):
        a["stats"].pop("seconds", None)
    if isinstance(a.get("trace"), list):
        a["trace"] = [row[1:] for row in a["trace"]]
    return a


def assert_rows_are_single_answers(
    table, command: str, documents: dict, folder: Path, capsys
) -> None:
    """Each row against the command line on that part's own document."""
    assert sorted(table["id"]) == sorted(documents)
    for row in table.itertuples(index=False):
        status, out, err = single(command, documents[row.id], folder, capsys)
        assert row.status == status, (row.id, row.error, err)
        if status == 0:
            answer = json.loads(row.answer)
            assert timeless(answer) == timeless(json.loads(out)), row.id
            assert pd.isna(row.error)
            if command == "synthesize":
                assert row.quality == answer["quality"] and row.certified == answer["certified"]
                assert row.upper_bound == answer["upper_bound"]
                assert json.loads(row.contacts) == [
                    {k: c[k] for k in ("edge", "t", "point")} for c in answer["contacts"]
                ]
        else:
            assert out == ""
            assert err == f"grasp2d: error: {row.error}\n", row.id


def folder_documents(folder: Path, template: dict | None = None) -> dict:
    """The single document of each outline file of the corpus (as the catalog builds it: the
    template, the file as ``polygon``, the catalog's default time limit)."""
    docs = {}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and not path.name.startswith("."):
            rel = path.relative_to(folder).as_posix()
            docs[rel] = {**(template or {}), "polygon": {"file": rel}, "time_limit": 60.0}
    return docs


@pytest.fixture(scope="module")
def parts(tmp_path_factory) -> Path:
    return corpus(tmp_path_factory.mktemp("catalog") / "parts")


@pytest.fixture(scope="module")
def local(parts) -> object:
    """The catalog of the corpus on the local default (two worker processes), three parts a
    task: every comparison with the single documents below runs on batched rows."""
    return grasp2d.catalog(str(parts), workers=2, batch=3)


def test_every_row_is_the_single_document_answer(parts, local, capsys):
    assert_rows_are_single_answers(local, "synthesize", folder_documents(parts), parts, capsys)
    by_id = local.set_index("id")
    # Every kind of part is there: answers and bad inputs, with the errors the CLI prints.
    assert (
        by_id.loc[["square.wkt", "house.geojson", "sub/star.svg", "ell.dxf", "many.wkt"], "status"]
        == 0
    ).all()
    assert by_id.loc["square.wkt", "certified"]
    assert by_id.loc["square.wkt", "quality"] == pytest.approx(0.408248, abs=1e-6)
    for bad in ("broken.svg", "bow.wkt", "garbage.png", "feature.json"):
        assert by_id.loc[bad, "status"] == 2, bad
    assert "is not simple" in by_id.loc["bow.wkt", "error"]
    assert by_id.loc["many.wkt", "certified"]
    assert list(local.columns[:4]) == ["id", "status", "error", "seconds"]
    assert (local["seconds"] >= 0).all()


def test_check_with_a_template_and_simplify(parts, capsys, tmp_path):
    """Another command and a template of the user: the same comparison."""
    template = {
        "contacts": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 2, "t": 0.5}],
        "mu": 0.4,
    }
    path = tmp_path / "t.json"
    path.write_text(json.dumps(template))
    table = grasp2d.catalog(str(parts / "*.wkt"), str(path), command="check", workers=1)
    docs = {
        str(parts / n): {**template, "polygon": {"file": str(parts / n)}}
        for n in ("bow.wkt", "many.wkt", "square.wkt")
    }
    assert_rows_are_single_answers(table, "check", docs, parts, capsys)
    assert table.set_index("id").loc[str(parts / "square.wkt"), "force_closure"]
    # simplify: the polygon of `grasp2d polygon` with "simplify" first, then the question.
    t = grasp2d.catalog([_star(60, 0.05)], simplify=0.1, workers=1)
    assert t.status[0] == 0
    clean = grasp2d.polygon(_star(60, 0.05), simplify=0.1).polygon
    assert json.loads(t.document[0])["polygon"] == clean
    expected = grasp2d.synthesize(clean, time_limit=60.0).to_dict()
    assert timeless(json.loads(t.answer[0])) == timeless(expected)


def test_jsonl_and_tables(tmp_path, capsys):
    shapely = pytest.importorskip("shapely")
    lines = [
        json.dumps(
            {"id": "sq", "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]], "fingers": 3, "mu": 0.5}
        ),
        "{not json",
        "[1, 2]",
        json.dumps({"polygon": {"file": "tri.wkt"}}),
        "",
        json.dumps({"polygon": [[0, 0], [1, 0]]}),
    ]
    (tmp_path / "tri.wkt").write_text("POLYGON ((0 0, 2 0, 0 1, 0 0))")
    (tmp_path / "docs.jsonl").write_text("\n".join(lines) + "\n")
    template = {"margin": 0.05}
    table = grasp2d.catalog(str(tmp_path / "docs.jsonl"), template, workers=1)
    assert list(table["id"]) == ["sq", "line 2", "line 3", "line 4", "line 6"]
    docs = {
        "sq": {
            "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]],
            "fingers": 3,
            "mu": 0.5,
            "margin": 0.05,
        },
        "line 4": {"polygon": {"file": "tri.wkt"}, "margin": 0.05},
        "line 6": {"polygon": [[0, 0], [1, 0]], "margin": 0.05},
    }
    for d in docs.values():
        d["time_limit"] = 60.0
    assert_rows_are_single_answers(table[table.id.isin(docs)], "synthesize", docs, tmp_path, capsys)
    by_id = table.set_index("id")
    assert (
        by_id.loc["line 2", "status"] == 2 and "is not valid JSON" in by_id.loc["line 2", "error"]
    )
    assert by_id.loc["line 3", "error"].startswith("line 3: must be a JSON object")
    # A (Geo)Parquet table: WKB as GeoParquet stores it, WKT, a missing and a broken geometry.
    geoms = [shapely.Polygon([(0, 0), (2, 0), (2, 1), (0, 1)]), shapely.box(0, 0, 1, 3)]
    frame = pd.DataFrame(
        {
            "name": ["a", "b", "c", "d", "e"],
            "geometry": [
                shapely.to_wkb(geoms[0]),
                shapely.to_wkt(geoms[1]),
                None,
                b"\x01\x02",
                "POLYGON ((0 0",
            ],
        }
    )
    frame.to_parquet(tmp_path / "t.parquet")
    t = grasp2d.catalog(str(tmp_path / "t.parquet"), id="name", workers=1)
    assert list(t["status"]) == [0, 0, 2, 2, 2]
    docs = {
        "a": {"polygon": geoms[0].__geo_interface__},
        "b": {"polygon": shapely.to_wkt(geoms[1])},
        "e": {"polygon": "POLYGON ((0 0"},
    }
    docs = {k: {**json.loads(json.dumps(v)), "time_limit": 60.0} for k, v in docs.items()}
    assert_rows_are_single_answers(t[t.id.isin(docs)], "synthesize", docs, tmp_path, capsys)
    assert t.error[2] == "geometry: is missing" and t.error[3].startswith(
        "geometry: is not readable WKB"
    )
    # A plain sequence of polygons, and objects with __geo_interface__.
    s = grasp2d.catalog([geoms[0], [[0, 0], [1, 0], [1, 1], [0, 1]]], workers=1)
    assert list(s["id"]) == ["0", "1"] and s.quality[1] == pytest.approx(0.408248, abs=1e-6)


def test_resume_reads_and_does_nothing_new(parts, local, tmp_path):
    out = tmp_path / "R.parquet"
    first = grasp2d.catalog(str(parts), out=out, partition_rows=3, workers=1)
    files = sorted(p.name for p in out.iterdir())
    assert files == [
        "_catalog.json",
        "part-00000.parquet",
        "part-00001.parquet",
        "part-00002.parquet",
        "part-00003.parquet",
    ]
    assert_same_rows(first, local)
    stamps = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    lines: list[str] = []

    def runner(*args, **kwargs):  # pragma: no cover: must not run
        raise AssertionError("a finished catalog computed a part again")

    again = grasp2d.catalog(
        str(parts), out=out, partition_rows=3, summary=lines.append, runner=runner
    )
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == stamps
    assert lines == [
        "catalog: 10 parts (0 computed now, 10 earlier): 6 answered (6 certified), "
        f"4 failed (4 bad input, 0 grasp2d failures); rows in {out}"
    ]
    pd.testing.assert_frame_equal(again, first)
    # pandas reads the folder as one table.
    assert sorted(pd.read_parquet(out)["id"]) == sorted(first["id"])
    # Another question into the same folder is refused, not mixed in.
    with pytest.raises(CatalogError, match="holds a catalog of another question"):
        grasp2d.catalog(str(parts), out=out, command="polygon")


def assert_same_rows(a, b) -> None:
    """The same rows (by id), the seconds apart."""
    a = a.set_index("id").sort_index()
    b = b.set_index("id").sort_index()
    assert list(a.index) == list(b.index)
    for (i, x), (_, y) in zip(a.iterrows(), b.iterrows(), strict=True):
        for col in a.columns:
            if col in ("seconds",):
                continue
            if col == "answer" and isinstance(x[col], str):
                assert timeless(json.loads(x[col])) == timeless(json.loads(y[col])), i
            else:
                assert (pd.isna(x[col]) and pd.isna(y[col])) or x[col] == y[col], (i, col)


# --- interrupted runs --------------------------------------------------------------------


def slow_parts(folder: Path, n: int = 12) -> Path:
    """Parts of about a tenth of a second each (48- to 92-gons), so that a run can be stopped."""
    folder.mkdir()
    for k in range(n):
        (folder / f"p{k:02d}.wkt").write_text(_wkt(_star(24 + 2 * k, 0.2, phase=0.1 * k)))
    return folder


def _start(args: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [str(BIN / "grasp2d"), *args],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def _wait_for_files(out: Path, count: int, proc: subprocess.Popen, timeout: float = 60) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if out.is_dir() and len(list(out.glob("part-*.parquet"))) >= count:
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError("no part file written in time")


@contextlib.contextmanager
def _session(proc: subprocess.Popen) -> Iterator[subprocess.Popen]:
    """The process and whatever it started, ended with it."""
    try:
        yield proc
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)


def test_interrupted_runs_complete_on_rerun(tmp_path, capsys):
    folder = slow_parts(tmp_path / "slow")
    out = tmp_path / "R.parquet"
    # Two parts a task: a run stopped mid-batch loses the batch's rows (computed again on the
    # re-run), never keeps half of it, never writes a row twice.
    args = [
        "catalog",
        *(str(folder), "--out", str(out), "--workers", "1", "--partition-rows", "1"),
        *("--batch", "2"),
    ]
    # Ctrl-C: exit 130, the finished rows readable, the message says how to go on.
    with _session(_start(args, tmp_path)) as proc:
        _wait_for_files(out, 2, proc)
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole group
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 130, err
    assert "interrupted; the finished rows are in" in err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err  # workers quiet
    after_ctrl_c = pd.read_parquet(out)
    assert 2 <= len(after_ctrl_c) < 12 and (after_ctrl_c.status == 0).all()
    # kill -9 of the whole run, later on: what was written stays.
    with _session(_start(args, tmp_path)) as proc:
        _wait_for_files(out, len(list(out.glob("part-*.parquet"))) + 1, proc)
        os.killpg(proc.pid, signal.SIGKILL)
    killed = pd.read_parquet(out)
    assert len(after_ctrl_c) < len(killed) < 12
    assert set(after_ctrl_c.id) <= set(killed.id)
    # The re-run computes the rest, and only the rest.
    r = subprocess.run(
        [str(BIN / "grasp2d"), *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert r.returncode == 0 and r.stdout == "", r.stderr
    assert f"({12 - len(killed)} computed now, {len(killed)} earlier)" in r.stderr
    full = pd.read_parquet(out)
    assert sorted(full.id) == [f"p{k:02d}.wkt" for k in range(12)] and (full.status == 0).all()
    assert len(after_ctrl_c) % 2 == 0 and len(killed) % 2 == 0  # whole batches only
    # Every row, whichever run wrote it, is the single document's answer.
    docs = {p.name: {"polygon": {"file": p.name}, "time_limit": 60.0} for p in folder.iterdir()}
    assert_rows_are_single_answers(full, "synthesize", docs, folder, capsys)


# --- a real scheduler and two workers ----------------------------------------------------


@pytest.fixture(scope="module")
def cluster(tmp_path_factory) -> Iterator[str]:
    """``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1 (random free ports),
    ended with the module; the scheduler tries a task twice when its worker dies
    (allowed-failures 1), and a worker that dies is restarted by its nanny."""
    logs = tmp_path_factory.mktemp("dask")
    # This folder on the path: the workers import kill_worker_on_crash from this module.
    path = os.pathsep.join(filter(None, [str(Path(__file__).parent), os.environ.get("PYTHONPATH")]))
    env = dict(os.environ, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="1", PYTHONPATH=path)
    procs = []

    def start(name: str, *args: str) -> Path:
        log = open(logs / f"{name}.log", "w")  # noqa: SIM115 (closed with the process)
        procs.append(
            (
                subprocess.Popen(
                    [str(BIN / "dask"), *args],
                    stdout=log,
                    stderr=log,
                    env=env,
                    start_new_session=True,
                ),
                log,
            )
        )
        return logs / f"{name}.log"

    # Port 0 everywhere: the system picks free ports (no race with other processes); the
    # scheduler's is read from its log.
    scheduler_log = start(
        "scheduler", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard"
    )
    address = None
    end = time.monotonic() + 60
    while address is None and time.monotonic() < end and procs[0][0].poll() is None:
        found = re.search(r"Scheduler at:\s+(tcp://127\.0\.0\.1:\d+)", scheduler_log.read_text())
        if found:
            address = found.group(1)
        time.sleep(0.1)
    assert address, scheduler_log.read_text()
    for k in range(2):
        start(
            f"worker{k}",
            "worker",
            address,
            "--host",
            "127.0.0.1",
            "--nworkers",
            "1",
            "--nthreads",
            "1",
            "--memory-limit",
            "1GB",
            "--no-dashboard",
        )
    try:
        from distributed import Client

        with Client(address, timeout="60s") as c:
            c.wait_for_workers(2, timeout=90)
        yield address
    finally:
        for p, _ in procs:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, signal.SIGTERM)
        for p, log in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=20)
            log.close()


def test_on_a_real_scheduler_and_two_workers(parts, local, cluster, tmp_path, capsys):
    out = tmp_path / "R.parquet"
    r = subprocess.run(
        [
            str(BIN / "grasp2d"),
            "catalog",
            str(parts),
            "--out",
            str(out),
            "--scheduler",
            cluster,
            "--partition-rows",
            "4",
            "--report",
            str(tmp_path / "r.html"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert r.returncode == 0 and r.stdout == "", r.stderr
    assert r.stderr.startswith("grasp2d: catalog: 10 parts (10 computed now, 0 earlier)")
    remote = pd.read_parquet(out)
    assert_same_rows(remote, local)
    assert_rows_are_single_answers(remote, "synthesize", folder_documents(parts), parts, capsys)
    page = (tmp_path / "r.html").read_text(encoding="utf-8")
    assert "grasp2d catalog: 10 parts" in page and page.count("<img ") == 7
    # The Python API on a client of the user's: the same rows again, from both workers.
    from distributed import Client

    with Client(cluster) as c:
        again = grasp2d.catalog(str(parts), client=c)
        ran_on = c.run(os.getpid)
        assert c.status == "running"  # the catalog leaves the user's client open
    assert len(ran_on) == 2
    assert_same_rows(again, local)


def kill_worker_on_crash(part, *args, **kwargs):
    """The per-part function of the test below (run in the part's process, a child of the
    worker): the part named crash.wkt kills its worker."""
    if part.id == "crash.wkt":
        os.kill(os.getppid(), signal.SIGKILL)
        time.sleep(60)
    return run_part(part, *args, **kwargs)


def test_a_part_that_kills_its_worker_is_retried_and_reported(cluster, tmp_path):
    folder = tmp_path / "parts"
    folder.mkdir()
    # Dask counts a death against every task on that worker: a part that shared it with the
    # crash is tried again alone, and answered. Three parts a task: the crash's batch
    # (a, b, crash) brings no row back, and a and b are run again alone.
    names = ["a.wkt", "b.wkt", "crash.wkt", "d.wkt", "e.wkt", "f.wkt"]
    for name in names:
        (folder / name).write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    table = grasp2d.catalog(
        str(folder),
        scheduler=cluster,
        runner=kill_worker_on_crash,
        out=tmp_path / "R.parquet",
        batch=3,
    )
    by_id = table.set_index("id")
    assert list(by_id.loc[[n for n in names if n != "crash.wkt"], "status"]) == [0] * 5
    assert by_id.loc["crash.wkt", "status"] == 1
    error = by_id.loc["crash.wkt", "error"]
    assert error.startswith(WORKER_DIED.split("(")[0]) and error.endswith("tried 4 times")
    assert sorted(pd.read_parquet(tmp_path / "R.parquet").id) == names  # each row once


# --- the command line --------------------------------------------------------------------


def test_cli_bad_arguments_are_one_line_and_exit_2(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    (tmp_path / "t.txt").write_text("[1]")
    (tmp_path / "sq.wkt").write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    out = str(tmp_path / "R")
    cases = [
        ([str(tmp_path / "nowhere"), "--out", out], "INPUT: "),
        ([str(tmp_path / "empty"), "--out", out], "holds no outline file"),
        (
            [str(tmp_path), "--doc", str(tmp_path / "t.txt"), "--out", out],
            "--doc: must be one JSON object",
        ),
        (
            [str(tmp_path), "--out", out, "--time-limit", "0"],
            "--time-limit: must be a positive number",
        ),
        ([str(tmp_path), "--out", out, "--workers", "0"], "--workers: must be a positive integer"),
        ([str(tmp_path), "--out", out, "--batch", "0"], "--batch: must be a positive integer"),
        ([str(tmp_path), "--out", out, "--memory-limit", "2XB"], "--memory-limit: must be bytes"),
    ]
    for args, message in cases:
        capsys.readouterr()
        assert cli.main(["catalog", *args]) == 2
        out, err = capsys.readouterr()
        assert out == "" and err.count("\n") == 1 and err.startswith("grasp2d: error: ")
        assert message in err, err
    assert not (tmp_path / "R").exists()
    # --out that is a folder of something else is refused, and left alone.
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    assert cli.main(["catalog", str(tmp_path), "--out", str(tmp_path / "mine")]) == 2
    assert "is a folder that is not a catalog" in capsys.readouterr().err
    assert os.listdir(tmp_path / "mine") == ["notes.txt"]


def test_report_page(local, parts, tmp_path):
    """--report: the distributions, the best and worst parts' figures, the failed parts."""
    from grasp2d._catalog.report import SHOWN, write_report

    path = write_report(local, tmp_path / "r.html")
    page = Path(path).read_text(encoding="utf-8")
    answered = local[local.status == 0].sort_values("quality")
    assert page.count("<img ") == 1 + 2 * min(SHOWN, len(answered))
    best, worst = page.index("<h2>Best"), page.index("<h2>Worst")
    assert answered.id.iloc[-1] in page[best:worst] and answered.id.iloc[0] in page[worst:]
    for row in local[local.status != 0].itertuples():
        assert row.id in page[page.index("Failed parts") :]
    assert "6 (100.0 % of answered)" in page


def test_the_commands_have_their_columns_and_the_cli_loads_no_dask():
    from grasp2d._catalog import COMMANDS
    from grasp2d._catalog._run import FIELDS

    assert tuple(FIELDS) == COMMANDS
    code = (
        "import sys, grasp2d.cli; grasp2d.cli.build_parser(); "
        "heavy = ('dask', 'distributed', 'pandas', 'pyarrow'); "
        "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy "
        "or m.startswith('grasp2d._catalog.')))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "['grasp2d._catalog._constants', 'grasp2d._catalog.cli']"


def hog_memory(part, *args, **kwargs):
    """The per-part function of the test below (in the part's process): the part named hog.wkt
    takes 400 MB."""
    if part.id == "hog.wkt":
        hog = np.ones(50_000_000)
        time.sleep(20)
        return {"id": part.id, "status": 0, "error": f"not stopped ({hog.nbytes} bytes)"}
    return run_part(part, *args, **kwargs)


def test_a_part_over_the_worker_memory_limit_is_stopped_and_reported(tmp_path):
    """The local workers' memory limit holds for the part's process: past it the worker
    stops it, and the part is a status-1 row while the others of its batch are answered."""
    for name in ("a.wkt", "hog.wkt", "b.wkt"):
        (tmp_path / name).write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    table = grasp2d.catalog(
        str(tmp_path), workers=1, memory_limit="250MB", runner=hog_memory, batch=3
    )
    by_id = table.set_index("id")
    assert list(by_id.loc[["a.wkt", "b.wkt"], "status"]) == [0, 0]
    assert by_id.loc["hog.wkt", "status"] == 1
    error = by_id.loc["hog.wkt", "error"]
    assert re.fullmatch(
        r"memory: the part used \d+ MB, past the 250 MB its worker's memory limit allows a "
        r"part \(--memory-limit\), and was stopped",
        error,
    ), error
    assert by_id.loc["hog.wkt", "seconds"] < 20  # stopped, not waited for (it sleeps 20 s)


def die_on_crash(part, *args, **kwargs):
    """The per-part function of the test below: the part named crash.wkt ends its process."""
    if part.id == "crash.wkt":
        os._exit(3)
    return run_part(part, *args, **kwargs)


def test_a_runner_given_by_value_reaches_the_part_process():
    """A lambda (pickled by value) as the per-part function: cloudpickle carries it on."""
    table = grasp2d.catalog(
        [[[0, 0], [1, 0], [1, 1], [0, 1]]],
        workers=1,
        runner=lambda part, **kw: {**run_part(part, **kw), "error": f"pid {os.getpid()}"},
    )
    assert table.status[0] == 0 and table.error[0] != f"pid {os.getpid()}"


def test_a_part_whose_process_dies_is_a_row_and_its_batch_goes_on(tmp_path):
    for name in ("a.wkt", "crash.wkt", "b.wkt"):
        (tmp_path / name).write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    table = grasp2d.catalog(str(tmp_path), workers=1, runner=die_on_crash, batch=3)
    by_id = table.set_index("id")
    assert list(by_id.loc[["a.wkt", "b.wkt"], "status"]) == [0, 0]
    assert by_id.loc["crash.wkt", "status"] == 1
    assert by_id.loc["crash.wkt", "error"] == DIED_ERROR.format("exit status 3")


def test_every_command_is_stopped_at_its_time_limit(tmp_path, capsys):
    """A part that really takes seconds (``polygon`` on a 200 000-vertex outline) and a limit
    far below: a status-1 row naming the limit; the parts beside it, in its batch, answered
    as their single documents. No time is asserted but that it was stopped before its end."""
    (tmp_path / "big.wkt").write_text(_wkt(_star(100_000, 0.05)))
    (tmp_path / "a.wkt").write_text("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))")
    (tmp_path / "b.wkt").write_text(_wkt(_star(5, 0.3)))
    lines: list[str] = []
    table = grasp2d.catalog(
        str(tmp_path),
        command="polygon",
        time_limit=0.5,
        workers=1,
        batch=3,
        summary=lines.append,
    )
    assert lines == [
        "catalog: 3 parts (3 computed now, 0 earlier): 2 answered, 1 failed (0 bad input, "
        "0 grasp2d failures, 1 stopped by the time limit)"
    ]
    by_id = table.set_index("id")
    assert by_id.loc["big.wkt", "status"] == 1
    assert by_id.loc["big.wkt", "error"] == TIME_ERROR.format(0.5, "--time-limit")
    assert pd.isna(by_id.loc["big.wkt", "answer"])
    docs = {n: {"polygon": {"file": n}} for n in ("a.wkt", "b.wkt")}
    assert_rows_are_single_answers(table[table.id != "big.wkt"], "polygon", docs, tmp_path, capsys)


def test_the_wall_of_a_part():
    """The seconds a part may run: the catalog's limit for every command; for synthesize the
    search's own time_limit (the part's, else the template's, else the catalog's) + 10 % + 5 s."""
    from grasp2d._catalog._parts import Part

    doc = Part("d", "document", {"time_limit": 20})
    plain = Part("p", "polygon", [[0, 0], [1, 0], [0, 1]])
    assert wall("check", {}, plain, 3.0) == (3.0, "--time-limit")
    assert wall("polygon", {"time_limit": 9}, doc, 3.0)[0] == 3.0
    assert wall("synthesize", {}, plain, 3.0)[0] == pytest.approx(3.3 + 5)
    assert wall("synthesize", {"time_limit": 10}, plain, 3.0)[0] == pytest.approx(11 + 5)
    assert wall("synthesize", {"time_limit": 10}, doc, 3.0)[0] == pytest.approx(22 + 5)
    assert wall("synthesize", {"time_limit": "x"}, plain, 3.0)[0] == pytest.approx(8.3)
    assert wall("synthesize", {}, plain, None) == (None, "")


# --- GeoPandas and the progress bar -----------------------------------------------------


def test_geopandas_frames_and_the_geoparquet_they_write(tmp_path, capsys):
    """A GeoDataFrame (its geometry column under another name) as ``parts``, and the
    GeoParquet file GeoPandas writes of it as INPUT: the same rows, each the single document's
    answer; a missing and a self-crossing geometry are status-2 rows."""
    gpd = pytest.importorskip("geopandas")
    shapely = pytest.importorskip("shapely")
    ring = shapely.Polygon([(0, 0), (4, 0), (4, 3), (0, 3)], [[(1, 1), (2, 1), (2, 2), (1, 2)]])
    geoms = [
        shapely.Polygon(_star(5, 0.3)),
        shapely.box(0, 0, 1, 3),
        ring,
        shapely.Polygon([(0, 0), (1, 1), (1, 0), (0, 1)]),
        None,
    ]
    names = ["star", "box", "ring", "bow", "none"]
    frame = gpd.GeoDataFrame({"name": names, "shape": geoms}, geometry="shape")
    assert frame.geometry.name == "shape"
    table = grasp2d.catalog(frame, id="name", workers=1)
    frame.to_parquet(tmp_path / "g.parquet")
    from_file = grasp2d.catalog(str(tmp_path / "g.parquet"), id="name", workers=1)
    assert list(table.id) == names and list(from_file.id) == names
    assert list(table.status) == [0, 0, 0, 2, 2]
    assert_same_rows(from_file, table)
    docs = {
        n: {"polygon": json.loads(json.dumps(g.__geo_interface__)), "time_limit": 60.0}
        for n, g in zip(names, geoms, strict=True)
        if g is not None
    }
    ok = table[table.id != "none"]
    assert_rows_are_single_answers(ok, "synthesize", docs, tmp_path, capsys)
    assert table.error[4] == "shape: is missing"
    assert len(json.loads(table.document[2])["polygon"]["coordinates"]) == 2  # with its hole


def test_the_progress_bar_is_on_stderr_and_only_on_a_terminal(capsys):
    parts = [[[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0], [1, 1], [1, 0], [0, 1]]]
    grasp2d.catalog(parts, workers=1, progress=True)
    out, err = capsys.readouterr()
    assert out == ""
    # Parts done of all, the rate, the time left (after <), the failed parts.
    bar = err.replace("\r", "\n").strip().splitlines()[-1]
    assert re.search(
        r"^grasp2d catalog: 100%.* 2/2 \[\d\d:\d\d<\d\d:\d\d, +[\d.]+(part/s|s/part), failed 1\]$",
        bar,
    ), bar
    # Captured (no terminal): no bar by default.
    grasp2d.catalog(parts, workers=1)
    assert capsys.readouterr() == ("", "")


def test_the_python_example_of_the_docs_runs(tmp_path, monkeypatch):
    """docs/catalog.md's Python example, as written, on the corpus in ./parts/."""
    text = (Path(__file__).resolve().parents[1] / "docs" / "catalog.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S)
    assert code
    corpus(tmp_path / "parts")
    monkeypatch.chdir(tmp_path)
    scope: dict = {}
    exec(code.group(1), scope)
    table = scope["table"]
    assert len(table) == 10 and (table.status == 0).sum() == 6
    assert json.loads(table.document[0])["margin"] == 0.02
    assert sorted(pd.read_parquet(tmp_path / "R.parquet").id) == sorted(table.id)


def test_a_worker_of_two_threads_shares_its_memory_limit_between_their_parts():
    from distributed import Client, LocalCluster

    from grasp2d._catalog._process import worker_memory_limit

    assert worker_memory_limit() is None  # not on a worker
    with (
        LocalCluster(
            n_workers=1, threads_per_worker=2, memory_limit="500MB", dashboard_address=":0"
        ) as cluster,
        Client(cluster) as c,
    ):
        assert c.submit(worker_memory_limit, pure=False).result() == 250_000_000
        # And a catalog on it: each thread's own part process.
        table = grasp2d.catalog([_star(5), _star(6), _star(7), _star(8)], client=c, batch=1)
        assert list(table.status) == [0, 0, 0, 0]
