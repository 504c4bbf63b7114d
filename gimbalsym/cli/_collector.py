"""The cyclic garbage collector during one command: fewer, smaller collections.

A command imports ~130,000 long-lived objects (numpy, CasADi, xarray, pandas, matplotlib)
and then allocates in bursts (datasets, figures).  With CPython's default thresholds
the collector ran ~450 young and 3-4 full collections in a warm ``ship-sweep``, each full
one traversing every imported object (~75 ms of CPU): 0.3 s of CPU in all.  While a
command runs, the young generation is collected every :data:`YOUNG_THRESHOLD`
allocations instead of 700, and the objects alive once its options are checked (the
imported modules) are frozen out of the collections (:func:`gc.freeze`): they live as
long as the process.  Garbage is still collected, later and in fewer passes; nothing a
command computes depends on when.  The previous settings are restored afterwards, so an
in-process caller (the tests) keeps the interpreter's own.
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

__all__ = ["YOUNG_THRESHOLD", "command_collector", "freeze_imported"]

YOUNG_THRESHOLD = 50_000
"""Net container allocations between young-generation collections while a command runs
(CPython's default: 700)."""


@contextlib.contextmanager
def command_collector() -> Iterator[None]:
    """Collect with :data:`YOUNG_THRESHOLD` inside the block; restore the thresholds and
    unfreeze what :func:`freeze_imported` froze on leaving it."""
    old = gc.get_threshold()
    gc.set_threshold(YOUNG_THRESHOLD, *old[1:])
    try:
        yield
    finally:
        gc.set_threshold(*old)
        gc.unfreeze()


def freeze_imported() -> None:
    """Move every object alive now (the modules the command imported to check its
    options) out of the collector's generations for the rest of the command."""
    gc.freeze()
