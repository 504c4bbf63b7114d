"""NLP solvers cached on disk, keyed by the problem they solve.

Building a CasADi ``nlpsol`` computes the Jacobian of the constraints and the Hessian
of the Lagrangian symbolically.  For the PTO collocation NLP (``full_gimbal``: 650
unknowns, 2,402 constraints) that takes ~1.3 s, most of it the constraint Jacobian:
the design and slack columns are dense, so CasADi's one-directional colouring needs
~125 forward sweeps instead of the 12 reverse sweeps of the states alone.  The built
solver serialises (``Function.save``, ~38 MB) and loads back in less than half that
time, with bit-identical iterates.

Key and integrity
-----------------
The key is the SHA-256 of the CasADi version, the plugin name, the options and the
serialised NLP itself (``x, p -> f, g``): any change of the model, the discretisation,
the constraints or the options is a different entry, never a stale one.  Entries carry
the ``.sha256`` sidecar of :mod:`gimbalsym.numeric.compile` (written first, atomically);
one whose bytes do not match it, or that CasADi cannot load, is deleted and rebuilt with
a one-line :class:`~gimbalsym.errors.CompileCacheWarning`.  An unusable cache directory
is never fatal: the solver is built in memory.  Only solvers that took longer than
:data:`MIN_BUILD_S` to build are stored (a small NLP builds faster than it loads), and at
most :data:`MAX_ENTRIES` of them (least recently used go first).

Size
----
A serialised solver is its whole SX graph (the NLP, its Jacobian and the Hessian of the
Lagrangian).  ``full_gimbal`` (40 intervals): 38 MB, stored as it is (loading it takes
less than decompressing it would).  ``ship_full_gimbal`` (10 states): 646 MB, which a
cache must not hold; the graph's text compresses ~8x (zlib level 1, measured 38 MB ->
5.0 MB), so an entry over :data:`COMPRESS_ABOVE_BYTES` is stored compressed
(``.casadi.zlib``) and one still over :data:`MAX_ENTRY_BYTES` is not stored at all.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import time
import zlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import casadi as ca

from ..errors import CompileCacheWarning
from ..files import atomic_write, atomic_write_text
from ..notices import notice
from ..paths import cache_dir as default_cache_dir
from .compile import file_sha256, sidecar, usable_dir, verify_object

__all__ = ["COMPRESS_ABOVE_BYTES", "MAX_ENTRIES", "MAX_ENTRY_BYTES", "MIN_BUILD_S",
           "cached_nlpsol", "nlpsol_key"]

MAX_ENTRIES = 8
"""Solvers kept in the cache (each ~40 MB for the PTO NLP of ``full_gimbal``)."""

COMPRESS_ABOVE_BYTES = 64_000_000
"""Serialised solvers larger than this [bytes] are stored zlib-compressed."""

MAX_ENTRY_BYTES = 128_000_000
"""Entries larger than this [bytes] after compression are not stored (built each run)."""

_ZSUFFIX = ".zlib"

MIN_BUILD_S = 0.3
"""Build time [s] above which a solver is stored (loading takes ~40 % of building)."""

_SUBDIR = "nlpsol"


def nlpsol_key(plugin: str, nlp: Mapping[str, Any], options: Mapping[str, Any]) -> str:
    """Cache key of ``ca.nlpsol(name, plugin, nlp, options)``: the SHA-256 (24 hex digits)
    of the CasADi version, ``plugin``, ``options`` and the serialised NLP."""
    oracle = ca.Function("nlp", [nlp["x"], nlp["p"]], [nlp["f"], nlp["g"]])
    h = hashlib.sha256()
    h.update(f"casadi {ca.__version__} {plugin}\n".encode())
    h.update(json.dumps(dict(options), sort_keys=True, default=repr).encode())
    h.update(oracle.serialize().encode("utf-8", "surrogateescape"))
    return h.hexdigest()[:24]


def _prune(root: Path, keep: Path) -> None:
    """Delete all but the :data:`MAX_ENTRIES` most recently used entries."""
    entries = sorted([*root.glob("*.casadi"), *root.glob(f"*.casadi{_ZSUFFIX}")],
                     key=lambda p: p.stat().st_mtime, reverse=True)
    for old in [p for p in entries if p != keep][MAX_ENTRIES - 1:]:
        for f in (old, sidecar(old)):
            f.unlink(missing_ok=True)


def _compressed(path: Path) -> Path:
    return path.with_name(path.name + _ZSUFFIX)


def _read(path: Path) -> ca.Function:
    """A stored solver: ``Function.save``'s file, or its zlib-compressed serialisation."""
    if path.name.endswith(_ZSUFFIX):
        text = zlib.decompress(path.read_bytes()).decode("utf-8", "surrogateescape")
        return ca.Function.deserialize(text)
    if not path.exists():  # CasADi says RuntimeError for a missing file
        raise FileNotFoundError(path)
    return ca.Function.load(str(path))


def _load(path: Path) -> ca.Function | None:
    if not path.exists() and not sidecar(path).exists():
        path = _compressed(path)
    if verify_object(path):
        try:
            solver = _read(path)
        except FileNotFoundError:  # evicted by another process since it was verified: a miss
            return None
        except (RuntimeError, zlib.error):
            reason = "cannot be loaded by this CasADi"
        else:
            # most recently used; another process may have evicted it since it was read
            # (the solver in hand is intact: verified and deserialised)
            with contextlib.suppress(FileNotFoundError):
                os.utime(path)
            return solver
    elif sidecar(path).exists():
        reason = "fails its integrity check (truncated or modified)"
    elif path.exists():
        reason = "has no stored hash (interrupted write)"
    else:
        return None
    notice(f"gimbalsym: cached NLP solver {path} {reason}; rebuilding it",
           CompileCacheWarning, stacklevel=4)
    for f in (path, sidecar(path)):
        f.unlink(missing_ok=True)
    return None


def cached_nlpsol(name: str, plugin: str, nlp: Mapping[str, Any],
                  options: Mapping[str, Any], *, cache_dir: str | os.PathLike | None = None,
                  min_build_s: float | None = None) -> ca.Function:
    """``ca.nlpsol(name, plugin, nlp, options)``, loaded from the cache when built before.

    Parameters
    ----------
    name, plugin
        Solver name and CasADi plugin (``"ipopt"``).
    nlp
        SX problem ``{"x", "p", "f", "g"}``.
    options
        Solver options (part of the key).
    cache_dir
        Cache root (default :func:`gimbalsym.paths.cache_dir`); entries go to its
        ``nlpsol`` sub-directory.
    min_build_s
        Store the solver only if building it took longer than this [s] (default
        :data:`MIN_BUILD_S`).

    Returns
    -------
    casadi.Function
        The solver, the same as a freshly built one.
    """
    root = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    root = root / _SUBDIR
    path = root / f"{name}_{nlpsol_key(plugin, nlp, options)}.casadi"
    solver = _load(path)
    if solver is not None:
        return solver
    t0 = time.perf_counter()
    solver = ca.nlpsol(name, plugin, dict(nlp), dict(options))
    slow = time.perf_counter() - t0 > (MIN_BUILD_S if min_build_s is None else min_build_s)
    if slow and usable_dir(root) is None:
        try:
            stored = _store(solver, path)
            if stored is not None:
                _prune(root, stored)
        except (OSError, RuntimeError, MemoryError):
            pass  # a full disk or a racing writer: the solver in memory serves this run
    return solver


def _store(solver: ca.Function, path: Path) -> Path | None:
    """Write ``solver`` to ``path`` (or compressed beside it, or not at all: see Size);
    the file written, or ``None``."""
    text = solver.serialize()
    if len(text) <= COMPRESS_ABOVE_BYTES:
        target, data = path, None
    else:
        target = _compressed(path)
        data = zlib.compress(text.encode("utf-8", "surrogateescape"), 1)
        if len(data) > MAX_ENTRY_BYTES:
            return None
    del text

    def write(tmp: Path) -> None:
        if data is None:
            solver.save(str(tmp))
        else:
            tmp.write_bytes(data)
        atomic_write_text(sidecar(target), file_sha256(tmp) + "\n")  # sidecar first

    atomic_write(target, write)
    return target
