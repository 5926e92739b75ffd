"""Command-line flags over a document's fields, and a geometry file as the document.

``grasp2d synthesize part.svg --fingers 3 --mu 0.4`` is the document
``{"polygon": {"file": "part.svg"}, "fingers": 3, "mu": 0.4}``: a geometry file stands for a
document whose polygon it is (``synthesize`` and ``polygon``), the answer of ``grasp2d
polygon`` saved as JSON stands for ``{"polygon": <answer>}``, and each flag sets its field
in every problem of the document, over the document's own value. The import flags
(``--simplify``, ``--curve-tolerance``, ``--invert``, ``--threshold``, ``--min-hole``) go to
the polygon's cleaning and to its ``{"file": …}`` reading. Without a flag, a JSON document is
read as before, byte for byte; and the file readers (and numpy with them) are imported only
when a document has a file to read, so a small command starts fast.
"""

from __future__ import annotations

import argparse
import json
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

#: The commands whose document is a polygon and nothing else required: a geometry file may
#: be given in place of the document.
GEOMETRY_COMMANDS = ("polygon", "synthesize")

#: The commands whose documents have a polygon (the import flags apply to them).
POLYGON_COMMANDS = ("fourth-finger", "regions", "check", "polygon", "synthesize")


@dataclass(frozen=True)
class Flag:
    """A flag setting a document field: ``--name`` (dest ``dest``) to ``key``."""

    name: str
    key: str
    type: Callable[[str], Any] | None
    help: str
    metavar: str = ""
    # Where the value goes: the problem itself, or its polygon's {"file": …} spec.
    in_file: bool = False
    # Only for image masks (.png, …).
    image: bool = False


def _lambda(text: str) -> float | str:
    if text == "auto":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number or 'auto', got {text!r}") from None


def _positive_int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None


def _finger(text: str) -> dict:
    try:
        return {"radius": float(text)}
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None


SYNTHESIZE_FLAGS = (
    Flag("--fingers", "fingers", _positive_int, "number of fingers, 2-4", "N"),
    Flag("--mu", "mu", float, "Coulomb friction coefficient (0: frictionless)", "MU"),
    Flag("--margin", "margin", float, "keep every contact this far from its edge's ends", "M"),
    Flag("--tolerance", "tolerance", float, "relative optimality gap to certify", "GAP"),
    Flag("--top", "top", _positive_int, "report the best grasps on this many edge sets", "K"),
    Flag("--time-limit", "time_limit", float, "stop after this many seconds", "SECONDS"),
    Flag("--objective", "objective", str, "quality (default) or regions (paper 001)", "NAME"),
    Flag("--lambda", "lambda", _lambda, "the metric factor: a number or auto (1/r_max)", "L"),
    Flag("--reachable-only", "reachable_only", None, "search only reachable contacts"),
    Flag("--certify-top", "certify_top", None, "certify every one of the top grasps"),
    Flag("--finger-radius", "finger", _finger, "round fingertips of radius R: only contacts "
         "such a disc reaches", "R"),
)

IMPORT_FLAGS = (
    Flag("--simplify", "simplify", float, "drop the outline's vertices within TOL of it "
         "(Douglas-Peucker)", "TOL"),
    Flag("--curve-tolerance", "tolerance", float, "flatten a file's curves to within TOL, "
         "or simplify an image's traced contour to TOL pixels", "TOL", in_file=True),
    Flag("--invert", "invert", None, "image masks: the object is the dark pixels",
         in_file=True, image=True),
    Flag("--threshold", "threshold", float, "image masks: the grey level (0-1) above which "
         "a pixel is foreground", "LEVEL", in_file=True, image=True),
    Flag("--min-hole", "min_hole", _positive_int, "image masks: fill holes of fewer pixels",
         "PIXELS", in_file=True, image=True),
)


def flags_of(command: str) -> tuple[Flag, ...]:
    """The document flags of ``command``."""
    own = SYNTHESIZE_FLAGS if command == "synthesize" else ()
    return own + (IMPORT_FLAGS if command in POLYGON_COMMANDS else ())


def add_flags(parser: argparse.ArgumentParser, command: str) -> None:
    """Add ``command``'s document flags to its subparser."""
    flags = flags_of(command)
    if not flags:
        return
    group = parser.add_argument_group(
        "document fields", "each sets its field in every problem of the document, over the "
        "document's own value"
    )
    for f in flags:
        dest = "flag_" + f.key + ("_file" if f.in_file else "")
        if f.type is None:
            group.add_argument(f.name, dest=dest, action="store_const", const=True,
                               default=None, help=f.help)
        else:
            group.add_argument(f.name, dest=dest, type=f.type, default=None,
                               metavar=f.metavar, help=f"{f.help} ({f.key})")


def _given(args: argparse.Namespace) -> list[tuple[Flag, Any]]:
    out = []
    for f in flags_of(args.command):
        value = getattr(args, "flag_" + f.key + ("_file" if f.in_file else ""), None)
        if value is not None:
            out.append((f, value))
    return out


def is_polygon_answer(doc: Any) -> bool:
    """Whether ``doc`` is the answer of ``grasp2d polygon`` (given back as a document)."""
    return isinstance(doc, Mapping) and {"polygon", "edges", "vertex_map"} <= set(doc)


class FlagError(Exception):
    """A flag that does not fit the document; the message is 'field: problem'."""


def _apply(problem: Any, given: list[tuple[Flag, Any]], where: str) -> Any:
    if not isinstance(problem, Mapping):
        return problem  # the JSON front end names what is wrong with it
    out = dict(problem)
    for f, value in given:
        if not f.in_file:
            out[f.key] = value
            continue
        poly = out.get("polygon")
        if not (isinstance(poly, Mapping) and "file" in poly):
            raise FlagError(
                f"{f.name}: applies to a polygon read from a file; {where}polygon is not "
                '{"file": …}'
            )
        from grasp2d.io import IMAGE_TYPES

        ext = os.path.splitext(str(poly["file"]))[1].lower()
        if f.image and ext not in IMAGE_TYPES:
            raise FlagError(
                f"{f.name}: applies to image masks ({', '.join(IMAGE_TYPES)}); "
                f"{where}polygon.file is {ext or 'without extension'}"
            )
        out["polygon"] = {**poly, f.key: value}
    return out


def _is_geometry(command: str, path: str) -> bool:
    """Whether FILE is a geometry file standing for the document (not a JSON document)."""
    ext = os.path.splitext(path)[1].lower()
    if command not in GEOMETRY_COMMANDS or path == "-" or ext in ("", ".json"):
        return False
    from grasp2d.io import GEOMETRY_FILES

    return ext in GEOMETRY_FILES


def _resolved(text: str, base: str | None) -> str:
    """``text`` with its ``{"file": …}`` polygons read (itself when it has none)."""
    if '"file"' not in text:
        return text
    from grasp2d.io.files import resolve_text

    return resolve_text(text, base)


def document_text(args: argparse.Namespace, read_document: Callable[[str], str]) -> str:
    """The JSON text the command line runs for ``grasp2d COMMAND FILE [flags]``."""
    path: str = args.file
    given = _given(args)
    geometry = _is_geometry(args.command, path)
    if geometry and not given and args.command == "polygon":
        from grasp2d.io.files import cli_text

        return cli_text(args.command, path, read_document)
    base = None if path == "-" else os.path.dirname(path)
    doc: Any
    if geometry:
        doc = {"polygon": {"file": os.path.basename(path)}}
    else:
        text = read_document(path)
        if not given and '"vertex_map"' not in text:
            return _resolved(text, base)
        try:
            doc = json.loads(text.lstrip("\ufeff"), object_pairs_hook=_strict_pairs)
        except (ValueError, RecursionError):
            # Not JSON as the front end reads it: it reports the problem, flags or not.
            return text
        if is_polygon_answer(doc):
            doc = {"polygon": doc}
        elif not given:
            return _resolved(text, base)
    if isinstance(doc, list):
        doc = [_apply(p, given, f"[{i}].") for i, p in enumerate(doc)]
    else:
        doc = _apply(doc, given, "")
    text = json.dumps(doc, allow_nan=False)
    return _resolved(text, base)


def _strict_pairs(pairs: list[tuple[str, Any]]) -> dict:
    d = dict(pairs)
    if len(d) != len(pairs):
        raise ValueError("duplicate key")  # the JSON front end names it
    return d
