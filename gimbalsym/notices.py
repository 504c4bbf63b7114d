"""One-line notices: what gimbalsym tells a user about its caches, parts and results.

Library code raises every notice through :func:`notice` as a :mod:`warnings` warning of a
:class:`~gimbalsym.errors.GimbalsymWarning` category (so API users can filter or record
them); the command line prints each as one line ``gimbalsym <command>: note: <text>``
(:func:`gimbalsym.cli._notice.as_notes`).
"""

from __future__ import annotations

import warnings

from .errors import GimbalsymWarning

__all__ = ["notice", "one_line"]


def one_line(message: object) -> str:
    """``message`` on one line, without a leading ``gimbalsym:`` (the CLI adds its own)."""
    text = " ".join(str(message).split())
    return text[len("gimbalsym:"):].lstrip() if text.startswith("gimbalsym:") else text


def notice(message: str, category: type[Warning] = GimbalsymWarning, *,
           stacklevel: int = 2) -> None:
    """Warn ``message`` (one line) as ``category`` from the caller's caller's frame."""
    warnings.warn(one_line(message), category, stacklevel=stacklevel + 1)
