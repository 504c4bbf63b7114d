"""Status lines on stderr for commands without a per-part progress bar.

Sweeps tick a tqdm bar per part (:mod:`gimbalsym.runner.executor`); a single run or an
assessment has no parts to count, so it says what it is doing and, at the end, how long it
took.  Nothing is printed with ``--no-progress``; stdout (the results, or the ``--json``
document) is never touched.
"""

from __future__ import annotations

import sys
import time


class Status:
    """``gimbalsym COMMAND: text ...`` lines on stderr, and the elapsed time at the end.

    Parameters
    ----------
    command
        Sub-command name, the prefix of every line.
    enabled
        ``False`` (``--no-progress``) prints nothing.
    """

    def __init__(self, command: str, *, enabled: bool = True) -> None:
        self.command = command
        self.enabled = bool(enabled)
        self.start = time.perf_counter()

    def __call__(self, text: str) -> None:
        """Print one status line (the stage that starts now)."""
        if self.enabled:
            print(f"gimbalsym {self.command}: {text} ...", file=sys.stderr, flush=True)

    def done(self, text: str = "done") -> None:
        """Print the closing line with the wall time since the start [s]."""
        if self.enabled:
            print(f"gimbalsym {self.command}: {text} in {time.perf_counter() - self.start:.1f} s",
                  file=sys.stderr, flush=True)
