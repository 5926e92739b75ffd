"""The ``grasp2d`` command line.

``grasp2d fourth-finger FILE``, ``grasp2d regions FILE`` and ``grasp2d check FILE`` read one
JSON document (FILE, or ``-`` for standard input) and print the JSON answer; a document that
is an array of problems gives an array of answers; ``--plot FILE`` (fourth-finger, regions,
check on a polygon, polygon, synthesize)
also draws it with :mod:`grasp2d.plot`. ``grasp2d demo`` solves the worked examples of the
papers, compares them with the printed values and writes a report with their figures.
``grasp2d catalog INPUT --out DIR`` asks one document of many parts on Dask (its arguments and
run live in :mod:`grasp2d._catalog.cli`; docs/catalog.md).

Exit status: 0 on success; 2 for bad input (unreadable file, malformed JSON, invalid
fields), bad usage or an output that cannot be written (standard output closed or full, an
unwritable ``--plot`` or ``--out``), with a one-line ``grasp2d: error: <field>: <problem>`` on
stderr and nothing on stdout; 1 for a failure that is grasp2d's fault (a short message, no
traceback); 141 (128 + SIGPIPE, as a shell reports a tool killed by SIGPIPE) when the reader
of standard output goes away (``| head``), quietly; 130 on Ctrl-C (during the final write,
once the answer is whole: never half an answer). Error lines are printable:
control characters are escaped and a line is cut to :data:`MAX_ERROR_CHARS` characters.
"""

from __future__ import annotations

import argparse
import codecs
import contextlib
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from typing import NoReturn

from grasp2d import _cli_flags, _core
from grasp2d._core import MAX_DOCUMENT_BYTES, Grasp2dError, SolverError
from grasp2d._messages import MAX_ERROR_CHARS as MAX_ERROR_CHARS  # re-exported: cli.MAX_ERROR_CHARS
from grasp2d._messages import InputError, OutputError, printable

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_BAD_INPUT = 2
EXIT_BROKEN_PIPE = 128 + 13  # SIGPIPE
EXIT_INTERRUPTED = 130


# The commands that take a JSON document, with their one-line help.
DOCUMENT_COMMANDS = {
    "fourth-finger": "optimal position of a fourth frictionless finger (paper 000)",
    "regions": "maximal force-closure independent regions of friction contacts (paper 001)",
    "check": "force-closure test and Ferrari-Canny quality of a grasp",
    "polygon": "import and clean a polygon (array, WKT, GeoJSON, or an SVG/DXF/WKT/GeoJSON "
    "file): its edges, normals, centre of mass and area",
    "synthesize": "the certified best grasp of a polygon: 2-4 fingers, with or without friction",
}


# The commands with a figure (``--plot FILE``, drawn by grasp2d.plot).
PLOT_COMMANDS = ("fourth-finger", "regions", "check", "polygon", "synthesize")


class ArgumentParser(argparse.ArgumentParser):
    """argparse with grasp2d's one-line errors: ``grasp2d: error: <field>: <problem>``, exit 2."""

    def error(self, message: str) -> NoReturn:
        # argparse says "argument --plot: expected one argument" or "the following arguments
        # are required: FILE"; the first names its field, the other is about the usage.
        head, sep, rest = message.partition(": ")
        if head.startswith("argument ") and sep:
            message = f"{head.removeprefix('argument ')}: {rest}"
        else:
            message = f"usage: {message}"
        _error(f"{message} (see {self.prog} --help)")
        raise SystemExit(EXIT_BAD_INPUT)


def read_document(path: str) -> str:
    """The text of FILE (``-`` = standard input), at most MAX_DOCUMENT_BYTES, as UTF-8.

    A leading UTF-8 byte order mark is skipped (byte offsets in errors still count it).
    """
    label = "<stdin>" if path == "-" else path
    try:
        if path == "-":
            stdin = getattr(sys.stdin, "buffer", None)
            if stdin is None:  # closed (`<&-`): Python sets sys.stdin to None
                raise InputError(f"{label}: cannot read: standard input is closed")
            data = stdin.read(MAX_DOCUMENT_BYTES + 1)
        else:
            with open(path, "rb") as f:
                data = f.read(MAX_DOCUMENT_BYTES + 1)
    except (OSError, ValueError) as e:  # ValueError: a closed file object
        raise InputError(f"{label}: cannot read: {getattr(e, 'strerror', None) or e}") from None
    if len(data) > MAX_DOCUMENT_BYTES:
        raise InputError(f"{label}: is larger than the limit of {MAX_DOCUMENT_BYTES} bytes")
    skip = len(codecs.BOM_UTF8) if data.startswith(codecs.BOM_UTF8) else 0
    try:
        return data[skip:].decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{label}: is not UTF-8 text (byte {e.start + skip})") from None


def run_document(args: argparse.Namespace) -> int:
    """``grasp2d COMMAND FILE``: the answer of the Rust front end, printed as it comes."""
    # With "polygon": {"file": PATH} read (grasp2d.io.files), a geometry file or a saved
    # polygon answer as the document and the flags over its fields (grasp2d._cli_flags).
    try:
        text = _cli_flags.document_text(args, read_document)
    except _cli_flags.FlagError as e:
        raise InputError(str(e)) from None
    if getattr(args, "plot", None) is not None:
        # One solve for the answer and the figures, drawn before the answer is printed: a
        # plot that cannot be written is bad input, with nothing on stdout.
        from grasp2d import plot

        answer = plot.solve_and_plot(args.command, text, args.plot)
    elif args.command == "synthesize":
        answer = _synthesize_with_bar(text)
    else:
        answer = _core.run(args.command, text)
    write_stdout(answer)
    return EXIT_OK


def _synthesize_with_bar(text: str) -> str:
    """``synthesize`` with the search's bar on stderr (lower, upper, gap, boxes, seconds),
    only when stderr is a terminal and the search runs over a second; stdout is the same."""
    if not sys.stderr.isatty():
        return _core.run("synthesize", text)
    from grasp2d._progress import SearchBar, adapter

    bar = SearchBar(sys.stderr)
    try:
        return _core.run("synthesize", text, adapter(bar))
    finally:
        bar.close()


def run_demo(args: argparse.Namespace) -> int:
    """``grasp2d demo``: the worked examples of the papers beside their printed values."""
    from grasp2d import demo

    return demo.main(out=args.out, write=write_stdout, force=args.force)


def write_stdout(text: str) -> None:
    """Print ``text`` (with a final newline) in one write, as UTF-8 whatever the locale.

    JSON is UTF-8 by definition, and the demo's table uses τ, ∞ and ✓; an ASCII or Latin-1
    locale must not turn them into an encoding error. A closed or failing standard output
    (``>&-``, ``> /dev/full``) raises :class:`OutputError`; a reader that went away
    (``| head``) raises :class:`BrokenPipeError`.

    Ctrl-C during the write is held until the answer is whole (see :func:`_held_interrupt`),
    so an interrupted command never leaves half a JSON document behind.
    """
    if not text.endswith("\n"):
        text += "\n"
    if sys.stdout is None:
        raise OutputError("<stdout>: cannot write: standard output is closed")
    with _held_interrupt():
        _write_all(text)


def _write_all(text: str) -> None:
    """The write of :func:`write_stdout`, whole or an error."""
    try:
        buffer = getattr(sys.stdout, "buffer", None)
        if buffer is None:  # a text-only stream, e.g. io.StringIO
            sys.stdout.write(text)
            sys.stdout.flush()
            return
        sys.stdout.flush()
        # A binary stream may take only part of a large write (it does when the reader of
        # a pipe goes away mid-way: the rest would be dropped silently); write it all, so
        # that a reader gone away is the BrokenPipeError of the next write.
        data = memoryview(_utf8(text))
        while data:
            written = buffer.write(data)
            if not written:
                raise OSError(f"wrote nothing of the last {len(data)} bytes")
            data = data[written:]
        buffer.flush()
    except BrokenPipeError:
        raise
    except (OSError, ValueError) as e:  # ValueError: a closed file object
        _discard_stdout()
        reason = getattr(e, "strerror", None) or e
        raise OutputError(f"<stdout>: cannot write: {reason}") from None


@contextlib.contextmanager
def _held_interrupt() -> Iterator[None]:
    """Hold a Ctrl-C that arrives inside the block until the block ends, then raise it.

    The answer is complete before it is written, so the only way to leave a partial one is
    an interrupt during the write (a large answer to a slow reader). The first SIGINT is
    recorded and the write goes on (an interrupted ``write`` is retried, PEP 475); once it
    is whole, :class:`KeyboardInterrupt` is raised, so the command still ends with 130. A
    second SIGINT raises at once: the user insists (e.g. the reader stopped reading), and a
    partial answer is then what they asked for. Outside the main thread (where Python runs
    signal handlers) nothing changes.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []

    def hold(signum: int, frame: object) -> None:
        if received:
            raise KeyboardInterrupt
        received.append(signum)

    previous = signal.getsignal(signal.SIGINT)
    if previous is None:  # installed outside Python: leave it alone
        yield
        return
    signal.signal(signal.SIGINT, hold)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
    if received:
        raise KeyboardInterrupt


def _discard_stdout() -> None:
    """Point standard output at /dev/null, so that Python's final flush of what is left in
    its buffer cannot fail again (and print a traceback) at exit."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass


def build_parser() -> argparse.ArgumentParser:
    """The argument parser; each subcommand sets ``handler``."""
    parser = ArgumentParser(
        prog="grasp2d",
        description="Force-closure grasps of planar polygons (Cornellà & Suárez). "
        "JSON in, JSON out; see the README for the document formats.",
    )
    parser.add_argument("--version", action="version", version=f"grasp2d {_core.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, help_text in DOCUMENT_COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument(
            "file",
            metavar="FILE",
            help="JSON document, or - for standard input"
            + (
                "; or a geometry file (.svg, .dxf, .wkt, .geojson, an image) standing for "
                '{"polygon": {"file": FILE}}, or a saved `grasp2d polygon` answer'
                if name in _cli_flags.GEOMETRY_COMMANDS
                else ""
            ),
        )
        if name in PLOT_COMMANDS:
            p.add_argument(
                "--plot",
                metavar="FILE",
                help="also draw the answer into FILE (.png or .svg); an array of problems "
                "gives one file per problem, FILE-1.png, FILE-2.png, … (zero-padded to the "
                "width of the count: FILE-01.png … FILE-12.png); nothing is written unless "
                "every figure is",
            )
        _cli_flags.add_flags(p, name)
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
        "(DIR/paper000_examples.json) into DIR, which must be new or empty unless --force; "
        "default: a new temporary directory",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="write into --out DIR even if it is not empty (overwriting the demo's files)",
    )
    p.set_defaults(handler=run_demo)
    from grasp2d._catalog import cli as catalog_cli  # argparse only: Dask loads when it runs

    catalog_cli.add_parser(sub)
    return parser


def _error(message: str) -> None:
    """One line on stderr, whatever the message holds, in UTF-8 like the answers (nothing
    when standard error is closed or failing: there is nowhere left to say it)."""
    line = f"grasp2d: error: {printable(message)}\n"
    if sys.stderr is None:
        return
    try:
        buffer = getattr(sys.stderr, "buffer", None)
        if buffer is None:
            sys.stderr.write(line)
        else:
            sys.stderr.flush()
            buffer.write(_utf8(line))
        sys.stderr.flush()
    except (OSError, ValueError):
        pass


def _utf8(text: str) -> bytes:
    """UTF-8 bytes; a file name undecodable in the locale gets its own bytes back."""
    try:
        return text.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        return text.encode("utf-8", "backslashreplace")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit status."""
    if sys.stderr is None:
        # Standard error closed (`2>&-`): errors, warnings and the progress bar have nowhere to
        # go, but the answer does; every later write to stderr goes nowhere instead of failing.
        sys.stderr = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115 (for the process)
    parser = build_parser()
    args = parser.parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        if sys.stdout is None:  # closed (`>&-`): say so before any work or file is written
            raise OutputError("<stdout>: cannot write: standard output is closed")
        return handler(args)
    except (Grasp2dError, InputError, OutputError) as e:
        _error(str(e))
        return EXIT_BAD_INPUT
    except SolverError as e:
        _error(f"{e} (please report this with the input)")
        return EXIT_FAILURE
    except BrokenPipeError:
        # The reader went away (e.g. `| head`): end quietly with the status of a tool killed
        # by SIGPIPE, and don't let Python's final flush complain at exit.
        _discard_stdout()
        return EXIT_BROKEN_PIPE
    except KeyboardInterrupt:
        # Ctrl-C: one line, no traceback (the catalog says its own and returns 130).
        _error("interrupted")
        return EXIT_INTERRUPTED
    except (SystemExit, GeneratorExit):
        raise
    except BaseException as e:  # a bug in grasp2d: short message, no traceback
        # BaseException too: a Rust panic reaches Python as pyo3's PanicException, which
        # derives from BaseException.
        _error(f"internal error: {type(e).__name__}: {e} (please report this)")
        return EXIT_FAILURE


if __name__ == "__main__":
    sys.exit(main())
