"""A script that starts local Dask workers must do so under ``if __name__ == "__main__":``.

Dask's nannies start each worker with multiprocessing's *spawn* method, which re-imports the
main script in the new process.  Run at the script's top level, the cluster start would run
again in every worker; Python then fails in each of them with a page of tracebacks
("An attempt has been made to start a new process before the current process has finished
its bootstrapping phase", "Nanny failed to start").  :func:`require_main_guard` finds that
case before any process is spawned, from the main script's source, and raises one line.
"""

from __future__ import annotations

import ast
import sys
from types import FrameType

from ..errors import SchedulerError

__all__ = ["require_main_guard", "unguarded_main_line"]


def _is_main_test(node: ast.expr) -> bool:
    """``__name__ == "__main__"`` (either order)."""
    if not (isinstance(node, ast.Compare) and len(node.ops) == 1
            and isinstance(node.ops[0], ast.Eq)):
        return False
    sides = [node.left, node.comparators[0]]
    return (any(isinstance(s, ast.Name) and s.id == "__name__" for s in sides)
            and any(isinstance(s, ast.Constant) and s.value == "__main__" for s in sides))


def _guarded(body: list[ast.stmt], line: int) -> bool:
    """Whether ``line`` lies in the body of a main guard among ``body`` (or nested in one)."""
    for stmt in body:
        if not stmt.lineno <= line <= (stmt.end_lineno or stmt.lineno):
            continue
        if isinstance(stmt, ast.If) and _is_main_test(stmt.test):
            return any(s.lineno <= line <= (s.end_lineno or s.lineno) for s in stmt.body)
        inner = [getattr(stmt, k, []) for k in ("body", "orelse", "finalbody", "handlers")]
        return any(_guarded(b, line) for b in inner if isinstance(b, list) and b
                   and isinstance(b[0], (ast.stmt, ast.excepthandler)))
    return False


def _module_frame(main_globals: dict) -> FrameType | None:
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_name == "<module>" and frame.f_globals is main_globals:
            return frame
        frame = frame.f_back
    return None


def unguarded_main_line() -> int | None:
    """Line of the main script's running top-level statement if it is outside a main guard.

    Returns
    -------
    int or None
        The line number, or ``None`` when the call does not come from a script's top
        level (an interactive session, a notebook, ``python -c``, a function called from
        under the guard) or the script cannot be read.
    """
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    if main is None or not isinstance(path, str) or not path.endswith(".py"):
        return None
    spec = getattr(main, "__spec__", None)
    if spec is not None and (spec.name == "__main__" or spec.name.endswith(".__main__")):
        return None  # `python -m package`: spawn does not re-run a package's __main__
    frame = _module_frame(vars(main))
    if frame is None:
        return None
    try:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read(), filename=path)
    except (OSError, SyntaxError, ValueError):
        return None
    line = frame.f_lineno
    return None if _guarded(tree.body, line) else line


def require_main_guard() -> None:
    """Raise :class:`~gimbalsym.errors.SchedulerError` when local workers would re-run the script.

    Raises
    ------
    SchedulerError
        The main script starts the local cluster from its top level, outside
        ``if __name__ == "__main__":``.
    """
    line = unguarded_main_line()
    if line is not None:
        path = getattr(sys.modules["__main__"], "__file__", "?")
        raise SchedulerError(
            f"{path}:{line} starts local Dask workers (ExecutorSettings(workers=N)) outside "
            "`if __name__ == \"__main__\":`; each worker re-imports the script, so put the "
            "script's code under that guard (docs/scale_out.md)")
