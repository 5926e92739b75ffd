"""One part of a catalog, where it runs (a Dask worker): its document (the template with
the part's polygon), the answer of ``_core.run`` — the same call, on the same text, as
``grasp2d COMMAND FILE`` — and the row of the table.

A part never raises: bad input is a row with status 2 and the one-line message the command
line prints after ``grasp2d: error:``; a failure that is grasp2d's fault is status 1 with the
CLI's message. Only a worker that dies (a crash, the memory limit) loses a part's row, and
the driver writes that row itself (status 1, :data:`WORKER_DIED`).
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Mapping
from typing import Any

from grasp2d import _core
from grasp2d._catalog._constants import BAD_INPUT, DEFAULT_TIME_LIMIT, FAILURE, OK
from grasp2d._catalog._parts import Part
from grasp2d._core import Grasp2dError, SolverError
from grasp2d.io import files as _polygon_io

#: The error of a part whose worker died every time it was tried (with the others, then alone).
WORKER_DIED = "worker: the Dask worker running this part died ({}); the part was tried {} times"

#: Keys of a file polygon's options that a template's ``polygon`` may set for every file.
FILE_OPTIONS = {"tolerance", "threshold", "invert", "min_hole"}

# A row's own columns, then the answer's main fields by command (name, arrow type, getter).
Getter = Callable[[Mapping], Any]


def _json(v: Any) -> str | None:
    return None if v is None else json.dumps(v, separators=(",", ":"))


def _contacts(a: Mapping) -> str | None:
    cs = a.get("contacts")
    if not cs:
        return None
    return _json([{k: c[k] for k in ("edge", "t", "point") if k in c} for c in cs])


def _edges(a: Mapping) -> str | None:
    if "edges" in a:
        return _json(a["edges"])
    cs = a.get("contacts")
    return _json([c["edge"] for c in cs]) if cs else None


def _best(key: str) -> Getter:
    return lambda a: (a.get("best") or {}).get(key)


def _key(key: str) -> Getter:
    return lambda a: a.get(key)


FIELDS: dict[str, list[tuple[str, str, Getter]]] = {
    "synthesize": [
        ("quality", "float64", _key("quality")),
        ("upper_bound", "float64", _key("upper_bound")),
        ("gap", "float64", _key("gap")),
        ("certified", "bool", _key("certified")),
        ("timed_out", "bool", _key("timed_out")),
        ("reason", "string", _key("reason")),
        ("edges", "string", _edges),
        ("contacts", "string", _contacts),
        ("min_length", "float64", _key("min_length")),
        ("lambda", "float64", _key("lambda")),
        ("boxes", "int64", lambda a: (a.get("stats") or {}).get("boxes")),
    ],
    "check": [
        ("force_closure", "bool", _key("force_closure")),
        ("quality", "float64", _key("quality")),
        ("uncertain", "bool", _key("uncertain")),
        ("rank", "int64", _key("rank")),
        ("lambda", "float64", _key("lambda")),
    ],
    "regions": [
        ("min_length", "float64", _best("min_length")),
        ("grasp", "string", lambda a: _json(_best("grasp")(a))),
        ("grasps", "int64", lambda a: len(a.get("grasps") or [])),
        ("reason", "string", _key("reason")),
    ],
    "fourth-finger": [
        ("tau_opt", "float64", _key("tau_opt")),
        ("quality", "float64", _key("quality")),
        ("case", "int64", _key("case")),
        ("feasible", "bool", _key("feasible")),
        ("reason", "string", _key("reason")),
    ],
    "polygon": [
        ("area", "float64", _key("area")),
        ("vertices", "int64", lambda a: len(a.get("polygon") or [])),
        ("holes", "int64", lambda a: len(a.get("holes") or [])),
        ("r_max", "float64", _key("r_max")),
    ],
}


#: Every row's own columns, before the answer's fields; ``document`` and ``answer`` (the
#: JSON texts run and answered) after them.
HEAD = [("id", "string"), ("status", "int8"), ("error", "string"), ("seconds", "float64")]
TAIL = [("document", "string"), ("answer", "string")]


def columns(command: str) -> list[tuple[str, str]]:
    """The table's columns for ``command``: (name, arrow type name)."""
    return [*HEAD, *((n, t) for n, t, _ in FIELDS[command]), *TAIL]


def _polygon(template: Mapping, part: Part) -> Any:
    """The part's ``polygon`` value (a file's options may come from the template's)."""
    if part.kind == "file":
        options = template.get("polygon")
        extra = (
            dict(options) if isinstance(options, Mapping) and set(options) <= FILE_OPTIONS else {}
        )
        return {"file": part.value, **extra}
    if part.kind == "wkb":
        shapely = _polygon_io._need("shapely", "geometry", "WKB geometries")
        try:
            geom = shapely.from_wkb(part.value)
        except Exception as e:  # shapely raises GEOSException on bad bytes
            raise _polygon_io._invalid("geometry", f"is not readable WKB ({e})") from None
        return _polygon_io.geo_value(geom, "geometry")
    return part.value


def document(
    command: str, template: Mapping, part: Part, time_limit: float | None, simplify: float | None
) -> dict:
    """The part's document as it is run: the template, the part's polygon (or its whole
    document over the template), its files read; ``time_limit`` for synthesize when the
    document has none; the polygon simplified first when ``simplify`` is given."""
    if part.kind == "error":
        field, _, reason = str(part.value).partition(": ")
        raise _polygon_io._invalid(field, reason)
    if part.kind == "document":
        doc = {**template, **part.value}
    else:
        doc = {**template, "polygon": _polygon(template, part)}
    if command == "synthesize" and time_limit is not None and "time_limit" not in doc:
        doc["time_limit"] = time_limit
    doc = dict(_polygon_io.resolve_problem(doc, "", part.base))
    if simplify is not None and "polygon" in doc:
        clean = json.loads(
            _core.run("polygon", json.dumps({"polygon": doc["polygon"], "simplify": simplify}))
        )
        holes = clean["holes"]
        doc["polygon"] = (
            {"exterior": clean["polygon"], "holes": holes} if holes else clean["polygon"]
        )
    return doc


def run_part(
    part: Part,
    command: str,
    template: Mapping,
    time_limit: float | None = DEFAULT_TIME_LIMIT,
    simplify: float | None = None,
) -> dict:
    """The row of ``part``: ``id``, ``status``, ``error``, ``seconds``, the answer's main
    fields (:data:`FIELDS`), ``document`` and ``answer`` (JSON texts). Never raises."""
    from grasp2d._messages import printable

    start = time.perf_counter()
    row: dict[str, Any] = {"id": part.id, "status": OK, "error": None}
    text = None
    try:
        text = _dumps(document(command, template, part, time_limit, simplify))
        answer_text = _core.run(command, text)
    except Grasp2dError as e:
        return _failed(row, BAD_INPUT, printable(str(e)), start, text)
    except SolverError as e:
        return _failed(
            row, FAILURE, printable(f"{e} (please report this with the input)"), start, text
        )
    except Exception as e:  # a bug in grasp2d: the CLI's message, the catalog goes on
        message = f"internal error: {type(e).__name__}: {e} (please report this)"
        return _failed(row, FAILURE, printable(message), start, text)
    answer = json.loads(answer_text)
    row["seconds"] = time.perf_counter() - start
    for name, _, get in FIELDS[command]:
        value = get(answer)
        row[name] = None if isinstance(value, float) and not math.isfinite(value) else value
    row["document"], row["answer"] = text, answer_text
    return row


def _dumps(doc: Mapping) -> str:
    """The document's JSON text; a NaN or infinity (from a table or a Python value, never
    from JSON) is bad input, as the JSON front end says of one it reads."""
    try:
        return json.dumps(doc, allow_nan=False)
    except ValueError:
        raise _polygon_io._invalid("polygon", "must hold finite numbers, got nan or inf") from None
    except TypeError as e:
        raise _polygon_io._invalid("polygon", f"is not a JSON value ({e})") from None


def _failed(row: dict, status: int, error: str, start: float, text: str | None) -> dict:
    row.update(status=status, error=error, seconds=time.perf_counter() - start, document=text)
    return row
