"""Durable file writes, in one place: atomic replacement with fsync, and a free-space check.

Every file gimbalsym writes — sweep parts and results, generated artefacts, the hydro
cache, compiled objects and their hash sidecars, plots — goes through :func:`atomic_write`,
so an interrupted or crashed run never leaves a partial file under a final name.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

from .errors import InsufficientSpaceError

__all__ = ["atomic_write", "atomic_write_text", "check_free_space", "fsync_dir",
           "SPACE_MARGIN", "SPACE_RESERVE"]

SPACE_MARGIN = 1.25
"""Free space required as a multiple of the estimated file size [-]."""

SPACE_RESERVE = 16 * 2**20
"""Free space kept in reserve beyond the margin [bytes]."""


def fsync_dir(directory: str | os.PathLike) -> None:
    """Flush a directory entry (after a rename), where the platform allows it."""
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:  # e.g. platforms without directory handles
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def atomic_write(path: str | os.PathLike, writer: Callable[[Path], None]) -> Path:
    """Write a file atomically: ``writer(tmp_path)`` then ``os.replace`` onto ``path``.

    An interrupted write leaves no partial file at ``path``: the temporary file
    ``.<name>.<random>.tmp`` is removed (or, after SIGKILL, left for the next run's clean-up).
    The bytes are fsync'ed before the rename and the directory after it, so a crash never
    leaves a renamed but empty file.  The file gets the usual permissions (umask applied).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    tmp_path = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    try:
        writer(tmp_path)
        os.chmod(tmp_path, 0o666 & ~umask)
        with open(tmp_path, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp_path, path)
    except BaseException:
        tmp_path.unlink(missing_ok=True)
        raise
    fsync_dir(path.parent)
    return path


def atomic_write_text(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
    """:func:`atomic_write` of a text file (``\\n`` line ends on every platform)."""
    def write(p: Path) -> None:
        with open(p, "w", encoding=encoding, newline="\n") as fh:
            fh.write(text)

    return atomic_write(path, write)


def check_free_space(directory: str | os.PathLike, nbytes: int, what: str) -> None:
    """Raise :class:`InsufficientSpaceError` unless ``directory`` can take ``nbytes``.

    Requires ``SPACE_MARGIN * nbytes + SPACE_RESERVE`` free bytes, so a write never
    reaches a full disk (where the HDF5 library may crash instead of failing cleanly).
    """
    d = Path(directory)
    while not d.exists() and d != d.parent:
        d = d.parent
    free = shutil.disk_usage(d).free
    need = int(SPACE_MARGIN * nbytes) + SPACE_RESERVE
    if free < need:
        raise InsufficientSpaceError(
            f"not enough free disk space in {directory} to write {what}: needs about "
            f"{need / 2**20:.1f} MiB, {free / 2**20:.1f} MiB free; free some space and run "
            f"again (finished results are kept and resumed)")
