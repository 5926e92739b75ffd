"""A griffe extension (mkdocs.yml): grasp2d's docstrings, written for ``help()`` and doctest in
reST's habits, shown as Markdown in the API reference.

``code`` in double backquotes becomes `code`, the roles :func:`name`, :class:`name`,
:data:`name`, :mod:`name`, :meth:`name` and :attr:`name` become `name`, and each doctest
(lines from ``>>>`` to the next blank line) becomes a fenced ``pycon`` block, which Markdown
would otherwise read as nested quotes. The docstrings themselves stay as they are: the tests
run their examples with doctest.
"""

from __future__ import annotations

import re
from typing import Any

import griffe

ROLE = re.compile(r":(?:func|class|data|mod|meth|attr|exc):`~?([^`]+)`")
LITERAL = re.compile(r"``([^`]+)``")


def markdown(text: str) -> str:
    out: list[str] = []
    in_doctest = False
    for line in text.splitlines():
        stripped = line.lstrip()
        if not in_doctest and stripped.startswith(">>>"):
            if out and out[-1].strip():
                out.append("")
            out.append("```pycon")
            in_doctest = True
        elif in_doctest and not stripped:
            out.append("```")
            in_doctest = False
        if in_doctest:
            out.append(line)
        else:
            out.append(LITERAL.sub(r"`\1`", ROLE.sub(r"`\1`", line)))
    if in_doctest:
        out.append("```")
    return "\n".join(out)


class MarkdownDocstrings(griffe.Extension):
    def on_instance(self, *, obj: griffe.Object, **kwargs: Any) -> None:
        if obj.docstring is not None:
            obj.docstring.value = markdown(obj.docstring.value)
