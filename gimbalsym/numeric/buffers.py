"""Evaluate CasADi functions on numpy buffers (no ``DM`` conversion of large arrays).

``Function.__call__`` on numpy arrays converts every input to a ``DM`` and every output
back (``DM.full``): for a run's sampled signals (tens of channels x thousands of
samples) the conversion costs about as much as the compiled evaluation.  Here the
numpy memory is handed to the function directly (``Function.buffer``).
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca
import numpy as np

from ..errors import IntegrationError

__all__ = ["call_buffered", "call_into", "call_numpy"]


def _evaluate(f: ca.Function, args: Sequence[np.ndarray], outs: Sequence[np.ndarray]) -> None:
    keep = [np.ascontiguousarray(np.asarray(a, dtype=float).ravel(order="F")) for a in args]
    fb, evaluate = f.buffer()
    for i, a in enumerate(keep):
        if a.size != f.nnz_in(i):
            raise ValueError(f"input {f.name_in(i)} of {f.name()} needs {f.nnz_in(i)} values, "
                             f"got {a.size}")
        fb.set_arg(i, memoryview(a))
    for i, o in enumerate(outs):
        fb.set_res(i, memoryview(o))
    evaluate()
    if fb.ret() != 0:
        raise IntegrationError(f"evaluation of {f.name()} failed (return code {fb.ret()})")


def call_buffered(f: ca.Function, args: Sequence[np.ndarray], n_out: int) -> np.ndarray:
    """Evaluate ``f`` on numpy inputs into a flat numpy output (no DM conversion).

    Inputs are passed as their column-major nonzeros (all dense); the first output's
    ``n_out`` nonzeros are returned (column-major).
    """
    if n_out != f.nnz_out(0):
        raise ValueError(f"output of {f.name()} has {f.nnz_out(0)} values, expected {n_out}")
    out = np.zeros(n_out)
    _evaluate(f, args, [out])
    return out


def call_into(f: ca.Function, args: Sequence[np.ndarray], out: np.ndarray) -> None:
    """Evaluate ``f`` on numpy inputs, its first output written into ``out`` (a
    C-contiguous float array of ``f.nnz_out(0)`` values, filled column-major)."""
    if out.size != f.nnz_out(0) or out.dtype != np.float64 or not out.flags.c_contiguous:
        raise ValueError(f"output of {f.name()} needs a contiguous float array of "
                         f"{f.nnz_out(0)} values, got {out.size} ({out.dtype})")
    _evaluate(f, args, [out.reshape(-1)])


def call_numpy(f: ca.Function, args: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Every output of ``f`` (dense outputs) as a ``(size1, size2)`` numpy array.

    An input given with fewer columns than ``f`` expects is not broadcast here: pass
    every input at its full size (``np.tile`` a parameter column).
    """
    for i in range(f.n_out()):
        if not f.sparsity_out(i).is_dense():
            raise ValueError(f"output {f.name_out(i)} of {f.name()} is not dense")
    flat = [np.zeros(f.nnz_out(i)) for i in range(f.n_out())]
    _evaluate(f, args, flat)
    return [o.reshape(f.size1_out(i), f.size2_out(i), order="F") for i, o in enumerate(flat)]
