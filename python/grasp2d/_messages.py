"""The command line's error lines and the exceptions that make them, apart from the parser, so
that every module writing such a line (the CLI, the catalog's rows) shares one rule without
importing the command line."""

from __future__ import annotations

#: Longest error message printed, in characters (the JSON front end already cuts each key
#: and value it quotes to 64 characters); a longer one ends in ``…``.
MAX_ERROR_CHARS = 1000


class InputError(Exception):
    """Bad input found by the CLI itself (e.g. an unreadable file); message is 'field: problem'."""


class OutputError(Exception):
    """An output that cannot be written (standard output closed or full); 'field: problem'."""


# Characters that must not reach a terminal raw: the C0 and C1 controls and DEL (escape
# sequences, BEL, NUL) and the bidirectional controls (which reorder what is shown).
_UNSAFE = {
    *range(0x00, 0x20),
    *range(0x7F, 0xA0),
    0x200E,
    0x200F,
    *range(0x202A, 0x202F),
    *range(0x2066, 0x206A),
}


def printable(text: str, limit: int = MAX_ERROR_CHARS) -> str:
    """``text`` on one line and safe to print: runs of whitespace become one space, the
    other control characters are escaped as in JSON (``\\u001b``), and it is cut after
    ``limit`` characters with ``…``."""
    text = " ".join(text[: 4 * limit].split())
    out = "".join(f"\\u{ord(c):04x}" if ord(c) in _UNSAFE else c for c in text[:limit])
    return out + "…" if len(text) > limit else out
