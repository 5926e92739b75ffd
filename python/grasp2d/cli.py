"""The ``grasp2d`` command line.

``grasp2d fourth-finger FILE``, ``grasp2d regions FILE`` and ``grasp2d check FILE`` read one
JSON document (FILE, or ``-`` for standard input) and print the JSON answer; a document that
is an array of problems gives an array of answers; ``--plot FILE`` (fourth-finger, regions)
also draws it with :mod:`grasp2d.plot`. ``grasp2d demo`` solves the worked examples of the
papers, compares them with the printed values and writes a report with their figures.

Exit status: 0 on success; 2 for bad input (unreadable file, malformed JSON, invalid
fields) or bad usage, with a one-line ``grasp2d: error: <field>: <problem>`` on stderr and
nothing on stdout; 1 for a failure that is grasp2d's fault (a short message, no traceback).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence

from grasp2d import _core
from grasp2d._core import MAX_DOCUMENT_BYTES, Grasp2dError, SolverError

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_BAD_INPUT = 2

# The commands that take a JSON document, with their one-line help.
DOCUMENT_COMMANDS = {
    "fourth-finger": "optimal position of a fourth frictionless finger (paper 000)",
    "regions": "maximal force-closure independent regions of friction contacts (paper 001)",
    "check": "force-closure test and Ferrari-Canny quality of a grasp",
}


# The commands with a figure (``--plot FILE``, drawn by grasp2d.plot).
PLOT_COMMANDS = ("fourth-finger", "regions")


class InputError(Exception):
    """Bad input found by the CLI itself (e.g. an unreadable file); message is 'field: problem'."""


def read_document(path: str) -> str:
    """The text of FILE (``-`` = standard input), at most MAX_DOCUMENT_BYTES, as UTF-8."""
    label = "<stdin>" if path == "-" else path
    try:
        if path == "-":
            data = sys.stdin.buffer.read(MAX_DOCUMENT_BYTES + 1)
        else:
            with open(path, "rb") as f:
                data = f.read(MAX_DOCUMENT_BYTES + 1)
    except OSError as e:
        raise InputError(f"{label}: cannot read: {e.strerror or e}") from None
    if len(data) > MAX_DOCUMENT_BYTES:
        raise InputError(f"{label}: is larger than the limit of {MAX_DOCUMENT_BYTES} bytes")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{label}: is not UTF-8 text (byte {e.start})") from None


def run_document(args: argparse.Namespace) -> int:
    """``grasp2d COMMAND FILE``: the answer of the Rust front end, printed as it comes."""
    text = read_document(args.file)
    if getattr(args, "plot", None):
        # One solve for the answer and the figures, drawn before the answer is printed: a
        # plot that cannot be written is bad input, with nothing on stdout.
        from grasp2d import plot

        answer = plot.solve_and_plot(args.command, text, args.plot)
    else:
        answer = _core.run(args.command, text)
    write_stdout(answer)
    return EXIT_OK


def run_demo(args: argparse.Namespace) -> int:
    """``grasp2d demo``: the worked examples of the papers beside their printed values."""
    from grasp2d import demo

    return demo.main(out=args.out, write=write_stdout)


def write_stdout(text: str) -> None:
    """Print ``text`` (with a final newline) in one write, as UTF-8 whatever the locale.

    JSON is UTF-8 by definition, and the demo's table uses τ, ∞ and ✓; an ASCII or Latin-1
    locale must not turn them into an encoding error.
    """
    if not text.endswith("\n"):
        text += "\n"
    buffer = getattr(sys.stdout, "buffer", None)
    if buffer is None:  # a text-only stream, e.g. io.StringIO
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    sys.stdout.flush()
    buffer.write(_utf8(text))
    buffer.flush()


def build_parser() -> argparse.ArgumentParser:
    """The argument parser; each subcommand sets ``handler``."""
    parser = argparse.ArgumentParser(
        prog="grasp2d",
        description="Force-closure grasps of planar polygons (Cornellà & Suárez). "
        "JSON in, JSON out; see the README for the document formats.",
    )
    parser.add_argument("--version", action="version", version=f"grasp2d {_core.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, help_text in DOCUMENT_COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument("file", metavar="FILE", help="JSON document, or - for standard input")
        if name in PLOT_COMMANDS:
            p.add_argument(
                "--plot",
                metavar="FILE",
                help="also draw the answer into FILE (.png or .svg); an array of problems "
                "gives one file per problem, FILE-1.png, FILE-2.png, …",
            )
        p.set_defaults(handler=run_document)
    p = sub.add_parser(
        "demo",
        help="solve the worked examples of the papers and compare with the printed values",
        description="Solve the five worked examples of paper 000 and print them beside the "
        "paper's values (each checked to ±0.001), check paper 001's example, and write a "
        "self-contained HTML report of all of them with their figures.",
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        help="write the report (DIR/report.html, its figures as PNG and SVG) and the values "
        "(DIR/paper000_examples.json) into DIR; default: a new temporary directory",
    )
    p.set_defaults(handler=run_demo)
    return parser


def _error(message: str) -> None:
    """One line on stderr, whatever the message holds, in UTF-8 like the answers."""
    line = f"grasp2d: error: {' '.join(message.split())}\n"
    buffer = getattr(sys.stderr, "buffer", None)
    if buffer is None:
        sys.stderr.write(line)
    else:
        sys.stderr.flush()
        buffer.write(_utf8(line))
    sys.stderr.flush()


def _utf8(text: str) -> bytes:
    """UTF-8 bytes; a file name undecodable in the locale gets its own bytes back."""
    try:
        return text.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        return text.encode("utf-8", "backslashreplace")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except (Grasp2dError, InputError) as e:
        _error(str(e))
        return EXIT_BAD_INPUT
    except SolverError as e:
        _error(f"{e} (please report this with the input)")
        return EXIT_FAILURE
    except BrokenPipeError:
        # The reader went away (e.g. `| head`); don't let Python complain at exit.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_FAILURE
    except KeyboardInterrupt:
        return 130
    except (SystemExit, GeneratorExit):
        raise
    except BaseException as e:  # a bug in grasp2d: short message, no traceback
        # BaseException too: a Rust panic reaches Python as pyo3's PanicException, which
        # derives from BaseException.
        _error(f"internal error: {type(e).__name__}: {e} (please report this)")
        return EXIT_FAILURE


if __name__ == "__main__":
    sys.exit(main())
