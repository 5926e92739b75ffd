"""Writing the figures to files: ``save_plots`` (a document to PNG/SVG files), the
command line's ``--plot`` driver (:func:`solve_and_plot`: one solve for the answer and the
figures) and the progress bar of long runs (tqdm)."""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import sys
from collections.abc import Callable, Mapping, Sequence
from typing import IO, Any

from matplotlib.figure import Figure
from tqdm import tqdm

from grasp2d import _core
from grasp2d._answer import wrap
from grasp2d._document import dumps, invalid
from grasp2d.api import run
from grasp2d.plot.check import check_figure
from grasp2d.plot.paper000 import fourth_finger_figure
from grasp2d.plot.paper001 import regions_figure
from grasp2d.plot.polygon import polygon_figure
from grasp2d.plot.synthesis import synthesis_figure

#: Points of the D(τ4) curves the combined figures ask the solver for.
PROFILE_SAMPLES = 401

FIGURES: dict[str, Callable[[Mapping, Any], Figure]] = {
    "fourth-finger": fourth_finger_figure,
    "regions": regions_figure,
    "check": check_figure,
    "polygon": polygon_figure,
    "synthesize": synthesis_figure,
}

PLOT_FORMATS = (".png", ".svg")


def _numbered(path: str, k: int, n: int) -> str:
    """The file of problem ``k`` (from 0) of ``n``: ``plot.png`` → ``plot-1.png``, numbered
    from 1 and zero-padded to the width of ``n`` (``plot-01.png`` … ``plot-12.png``), so
    that the files sort in the order of the problems."""
    root, ext = os.path.splitext(path)
    return f"{root}-{k + 1:0{len(str(n))}d}{ext}"


def progress(total: int, label: str, stream: IO[str] | None = None, delay: float = 1.0) -> tqdm:
    """A one-line progress bar on stderr (``label [####......] done/total``), shown only
    once the work has run for ``delay`` s and only on a terminal (so pipes and logs stay
    clean); call ``update(1)`` per item and ``close()`` at the end."""
    stream = sys.stderr if stream is None else stream
    on_terminal = bool(getattr(stream, "isatty", lambda: False)())
    return tqdm(
        total=total,
        desc=label,
        file=stream,
        delay=delay,
        disable=total <= 1 or not on_terminal,
        ascii=".#",
        bar_format="{desc} [{bar:30}] {n_fmt}/{total_fmt}",
        leave=True,
    )


def _check_target(command: str, path: str) -> None:
    if command not in FIGURES:
        raise invalid("--plot", f"is not available for {command}")
    if path == "":
        raise invalid("--plot", "is empty; give a file name ending in .png or .svg")
    ext = os.path.splitext(path)[1].lower()
    if ext not in PLOT_FORMATS:
        raise invalid("--plot", f"{path}: the file name must end in .png or .svg")


def _temporary(path: str) -> str:
    """A new hidden file beside ``path`` (same directory, so a rename is atomic)."""
    head, name = os.path.split(path)
    ext = os.path.splitext(name)[1]
    for _ in range(100):
        tmp = os.path.join(head, f".{name}.{secrets.token_hex(4)}.tmp{ext}")
        try:
            with open(tmp, "xb"):
                return tmp
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name beside {path}")


def write_plots(
    command: str, problems: Sequence[Any], answers: Sequence[Any], path: str, numbered: bool
) -> list[str]:
    """Draw the figure of each (problem, answer) and write it: to ``path``, or with
    ``numbered`` (a document that is an array) to ``path`` numbered from 1 before the
    extension (see :func:`_numbered`). Returns the paths written; an unwritable file raises
    :class:`Grasp2dError`.

    All or nothing: every figure is drawn into a temporary file beside its target, and the
    files are renamed into place only once all of them are written; on any failure the
    temporary files are removed (and the targets left as they were)."""
    _check_target(command, path)
    paths = (
        [_numbered(path, k, len(problems)) for k in range(len(problems))] if numbered else [path]
    )
    for out in paths:  # a rename onto a directory would fail only after the others
        if os.path.isdir(out):
            raise invalid("--plot", f"cannot write {out}: is a directory")
    temporary: list[str] = []
    renamed: list[str] = []
    bar = progress(len(problems), f"grasp2d: plotting to {path}")
    try:
        for problem, answer, out in zip(problems, answers, paths, strict=True):
            fig = FIGURES[command](_plain_problem(command, problem, answer), answer)
            try:
                temporary.append(_temporary(out))
                fig.savefig(temporary[-1], dpi=100, format=os.path.splitext(out)[1][1:].lower())
            except OSError as e:
                raise invalid("--plot", f"cannot write {out}: {e.strerror or e}") from None
            bar.update(1)
        for tmp, out in zip(temporary, paths, strict=True):
            try:
                os.replace(tmp, out)
            except OSError as e:
                raise invalid("--plot", f"cannot write {out}: {e.strerror or e}") from None
            renamed.append(out)
    except BaseException:
        for leftover in [*temporary[len(renamed) :], *renamed]:
            with contextlib.suppress(OSError):
                os.unlink(leftover)
        raise
    finally:
        bar.close()
    return paths


def _plain_problem(command: str, problem: Any, answer: Any) -> Any:
    """The problem as the figures read it: its polygon as the cleaned vertex array (any form
    of ``polygon``: WKT, GeoJSON, a closed ring, collinear vertices; the edge numbers of the
    answer are the cleaned polygon's), ``{"exterior", "holes"}`` when it has holes, and, for
    fourth-finger, its fingers as the answer's ``{"edge", "t", "point"}`` (a finger may be
    given as a point)."""
    if command == "polygon" or not isinstance(problem, Mapping) or "polygon" not in problem:
        return problem
    plain = dict(problem)
    request = {"polygon": problem["polygon"]}
    if problem.get("simplify") is not None:
        request["simplify"] = problem["simplify"]
    cleaned = json.loads(_core.run("polygon", dumps(request)))
    holes = cleaned.get("holes") or []
    plain["polygon"] = (
        {"exterior": cleaned["polygon"], "holes": holes} if holes else cleaned["polygon"]
    )
    fingers = answer.get("fingers") if isinstance(answer, Mapping) else None
    if command == "fourth-finger" and fingers is not None:
        plain["fingers"] = [{"edge": f["edge"], "t": f["t"]} for f in fingers]
    return plain


def _with_samples(problems: list) -> list:
    return [
        {**p, "samples": p.get("samples", PROFILE_SAMPLES)} if isinstance(p, Mapping) else p
        for p in problems
    ]


def save_plots(command: str, document: str | Mapping | Sequence, path: str) -> list[str]:
    """Solve ``document`` with ``command`` and write its figure to ``path``.

    The format follows the extension (``.png`` or ``.svg``). A document that is an array
    of problems gives one file per problem, numbered from 1 before the extension and
    zero-padded to the width of the count (``plot.png`` → ``plot-1.png``, ``plot-2.png``, …;
    ``plot-01.png`` … ``plot-12.png`` for 12 problems); nothing is written unless all are.
    For ``fourth-finger`` the document is solved with ``"samples"`` (:data:`PROFILE_SAMPLES`
    unless it sets its own) to draw the D(τ4) curves. Returns the paths written. Bad input
    raises :class:`Grasp2dError`.
    """
    _check_target(command, path)
    doc = json.loads(document) if isinstance(document, str) else document
    many = isinstance(doc, list)
    problems = list(doc) if many else [doc]
    if command == "fourth-finger":
        problems = _with_samples(problems)
    answers = run(command, problems if many else problems[0])
    return write_plots(
        command, problems, answers if isinstance(answers, list) else [answers], path, many
    )


# --- the command line's --plot: one solve for the printed answer and the figures ---------


def _object_starts(text: str) -> list[int] | None:
    """Where the problems of a JSON document open: the offset of its ``{`` for one
    object, of each object element's ``{`` for an array; None for any other document."""
    i = len(text) - len(text.lstrip())
    if text[i : i + 1] == "{":
        return [i]
    if text[i : i + 1] != "[":
        return None
    starts, depth, in_string, escaped = [], 0, False, False
    for k in range(i, len(text)):
        ch = text[k]
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            if ch == "{" and depth == 1:
                starts.append(k)
            depth += 1
        elif ch in "]}":
            depth -= 1
    return starts


def _request_profiles(text: str) -> tuple[str, list[bool]] | None:
    """The fourth-finger document ``text`` with ``"samples"`` added to each problem that
    has none, inserted into the text itself (so every other number reaches the solver as
    written), and which problems got it; None when nothing needs adding or the document
    is not one the figures can use (the solver then reports on it as it is)."""
    try:
        doc = json.loads(text)
    except ValueError:
        return None
    problems = doc if isinstance(doc, list) else [doc]
    starts = _object_starts(text)
    if starts is None or len(starts) != len(problems):
        return None
    added = [isinstance(p, dict) and bool(p) and "samples" not in p for p in problems]
    if not any(added):
        return None
    pieces, last = [], 0
    for start, add in zip(starts, added, strict=True):
        if add:
            pieces += [text[last : start + 1], f'"samples": {PROFILE_SAMPLES}, ']
            last = start + 1
    pieces.append(text[last:])
    return "".join(pieces), added


def _drop_profiles(answer: str, dropped: list[bool], many: bool) -> str:
    """The pretty-printed ``answer`` without the ``"profile"`` of the problems in
    ``dropped``: the answer the document itself asks for, byte for byte."""
    indent = "    " if many else "  "
    lines = answer.split("\n")
    out: list[str] = []
    k = -1 if many else 0
    skipping = False
    for line in lines:
        if skipping:
            if line in (indent + "}", indent + "},"):
                skipping = False
                if line.endswith("}") and out[-1].endswith(","):
                    out[-1] = out[-1][:-1]  # the profile was the last key
            continue
        if many and line == "  {":
            k += 1
        if line == indent + '"profile": {' and 0 <= k < len(dropped) and dropped[k]:
            skipping = True
            continue
        out.append(line)
    return "\n".join(out)


def solve_and_plot(command: str, text: str, path: str) -> str:
    """``grasp2d COMMAND FILE --plot PATH``: solve the JSON document ``text`` once, write
    its figures (as :func:`save_plots`) and return the answer to print, the same text as
    ``_core.run(command, text)``.

    For ``fourth-finger`` the solver is asked for the D(τ4) curves (``"samples"``) of the
    problems without them, and their ``profile`` is left out of the returned answer. When
    that solve fails, the document as given is solved for its own error."""
    request = _request_profiles(text) if command == "fourth-finger" else None
    if request is None:
        answer = _core.run(command, text)
        dropped: list[bool] = []
    else:
        try:
            answer = _core.run(command, request[0])
        except (_core.Grasp2dError, _core.SolverError):
            _core.run(command, text)  # the document's own error, if it has one
            raise
        dropped = request[1]
    doc = json.loads(text)
    many = isinstance(doc, list)
    problems = doc if many else [doc]
    answers = wrap(json.loads(answer))
    write_plots(command, problems, answers if many else [answers], path, many)
    return _drop_profiles(answer, dropped, many) if any(dropped) else answer
