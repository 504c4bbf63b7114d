"""Notices on the command line: every warning as one line ``<prog>: note: <text>``.

Library code warns (:func:`gimbalsym.notices.notice`); :func:`as_notes` prints each such
warning, from any module, as one line on stderr instead of Python's two-line
``file:line: Category: text`` form, and commands that collect notices for their JSON
print them with :func:`note`.
"""

from __future__ import annotations

import contextlib
import sys
import warnings
from collections.abc import Iterator
from typing import Any

from ..notices import one_line

__all__ = ["as_notes", "note", "one_line"]


def note(prog: str, message: object) -> None:
    """Print ``<prog>: note: <message>`` (one line) on stderr."""
    print(f"{prog}: note: {one_line(message)}", file=sys.stderr)


@contextlib.contextmanager
def as_notes(prog: str) -> Iterator[None]:
    """Show every warning raised inside as one :func:`note` line (restored on exit),
    each distinct text once: a fallback that every compiled function of a run takes (a
    ``noexec`` cache) is one line, however often ``catch_warnings`` blocks inside reset
    Python's own once-per-location registry."""
    shown: set[str] = set()

    def show(message: Any, category: Any, filename: str, lineno: int, file: Any = None,
             line: Any = None) -> None:
        text = one_line(message)
        if text not in shown:
            shown.add(text)
            note(prog, text)

    with warnings.catch_warnings():
        warnings.showwarning = show
        yield
