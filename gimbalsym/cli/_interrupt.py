"""Ctrl-C: one line, exit 130, no traceback, no partial files.

A KeyboardInterrupt raised while CasADi's SWIG layer converts arguments surfaces as an
unrelated exception (``NotImplementedError: Wrong number or type of arguments ...``,
``SystemError: ... returned a result with an exception set``), and a swallowed one lets a
sweep run on.  So the SIGINT handler records the request before raising: the command's
top level treats *any* exception after a request as the interrupt, and long loops call
:func:`check` between CasADi calls to stop at the next safe point.  Further SIGINTs are
ignored while the cleanup (removing temporary files) runs, and an interrupt that lands in
a callback Python cannot propagate from (a weakref or ``__del__`` during garbage
collection: "Exception ignored in ...") is dropped silently, since the request is
recorded and acted on at the next check.
"""

from __future__ import annotations

import signal
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

_requested = False


def requested() -> bool:
    """Whether SIGINT arrived since :func:`handling` started."""
    return _requested


def _handler(signum: int, frame: Any) -> None:
    global _requested
    if _requested:
        return  # second Ctrl-C: let the first one's cleanup finish
    _requested = True
    raise KeyboardInterrupt


def check(*_: Any) -> None:
    """Raise KeyboardInterrupt if SIGINT arrived (call it between CasADi calls)."""
    if _requested:
        raise KeyboardInterrupt


@contextmanager
def handling(*, ignore_after: bool = False) -> Iterator[None]:
    """Install the SIGINT handler for the duration of a command (main thread only).

    ``ignore_after``: ignore SIGINT afterwards instead of restoring the previous handler
    (a process that is about to exit)."""
    global _requested
    _requested = False
    try:
        previous = signal.signal(signal.SIGINT, _handler)
    except ValueError:  # not the main thread (e.g. called from a worker): leave as is
        yield
        return
    hook = sys.unraisablehook

    def _quiet(unraisable: Any) -> None:
        if _requested and isinstance(unraisable.exc_value, KeyboardInterrupt):
            return
        hook(unraisable)

    sys.unraisablehook = _quiet
    try:
        yield
    finally:
        sys.unraisablehook = hook
        signal.signal(signal.SIGINT, signal.SIG_IGN if ignore_after else previous)
