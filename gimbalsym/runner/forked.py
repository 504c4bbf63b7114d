"""Independent jobs each in its own forked child process, results back in order.

For work that cannot share a process's threads (matplotlib is not thread-safe) but needs
the parent's memory as it is: a forked child sees the parent's objects without pickling
them; only each job's (small) result or exception comes back through a pipe.

Interruption: a child whose parent dies gets SIGINT (Linux ``PR_SET_PDEATHSIG``), and an
interrupted or failing parent sends SIGINT to the children still running and waits for
them, so their atomic writes (:func:`gimbalsym.files.atomic_write`) remove their
temporaries and no child outlives the call.  Without ``fork`` (Windows, macOS' default
spawn is not used: it would pickle the inputs) the jobs run here, one after another.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["run_forked"]

#: Seconds a child gets to clean up after SIGINT before it is killed.
_GRACE_S = 5.0


def _die_with_parent() -> None:
    """SIGINT to this (child) process when its parent dies (Linux; elsewhere nothing)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGINT))  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def _child(job: Callable[[], Any], send: Any, parent: int) -> None:
    _die_with_parent()
    if os.getppid() != parent:  # the parent died before prctl took effect
        return
    try:
        outcome: tuple[bool, Any] = (True, job())
    except BaseException as exc:  # noqa: BLE001 - handed to the parent, re-raised there
        outcome = (False, exc)
    try:
        send.send(outcome)
    except Exception as exc:  # noqa: BLE001 - an unpicklable result or exception
        send.send((False, RuntimeError(f"{type(exc).__name__}: {exc}")))
    finally:
        send.close()


def run_forked(jobs: Sequence[Callable[[], Any]]) -> list[Any]:
    """Run every job in its own forked child at once; their results in ``jobs``' order.

    The first exception of a job (in order) is raised here after every child has ended;
    a child that dies without an answer raises :class:`ChildProcessError`.
    """
    import multiprocessing as mp

    if len(jobs) < 2 or "fork" not in mp.get_all_start_methods():
        return [job() for job in jobs]
    ctx = mp.get_context("fork")
    children = []
    try:
        for job in jobs:
            recv, send = ctx.Pipe(duplex=False)
            proc = ctx.Process(target=_child, args=(job, send, os.getpid()), daemon=True)
            proc.start()
            send.close()
            children.append((proc, recv))
        outcomes = []
        for proc, recv in children:
            try:
                outcomes.append(recv.recv())
            except EOFError:
                proc.join()
                outcomes.append((False, ChildProcessError(
                    f"a forked job ended without a result (exit code {proc.exitcode})")))
            finally:
                recv.close()
            proc.join()
    except BaseException:
        _stop(proc for proc, _ in children)
        raise
    for ok, value in outcomes:
        if not ok:
            raise value
    return [value for _, value in outcomes]


def _stop(procs: Any) -> None:
    """SIGINT every live child (they clean up their temporaries), then reap them."""
    procs = list(procs)
    for proc in procs:
        if proc.is_alive() and proc.pid is not None:
            try:
                os.kill(proc.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
    for proc in procs:
        proc.join(_GRACE_S)
        if proc.is_alive():
            proc.kill()
            proc.join()
