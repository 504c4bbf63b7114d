"""RK4 runs batched across runs in SIMD lanes: CasADi SX instruction list -> C -> ctypes.

CasADi's ``Function.map`` calls the scalar generated function once per run, so a
batch of runs costs ``n_runs`` times the scalar operation count.  Here every SX
instruction of the right-hand side and of the excitation grid is printed as a loop
over :data:`LANES` runs held side by side (structure of arrays: ``w[i*NB + k]`` is
work entry ``i`` of lane ``k``), which gcc ``-O3`` turns into one vector instruction
(AVX2: 4 doubles).  The RK4 stages and the output-step loop are written out in C
around them, with the same operations in the same order as :mod:`..simulation.rk4_step`
(no fused multiply-add: ``-ffp-contract=off``).  sin, cos and tanh call the scalar libm
once per lane (the vector variants of libmvec are used by gcc only under
``-ffast-math``); sqrt is the exactly rounded vector instruction.  The arithmetic is
therefore IEEE-identical to the compiled scalar CasADi code (tested bit for bit in
``tests/test_simd.py``; the documented tolerance is 1e-12 relative).

Steps: :func:`print_function` (printer: one SX function -> C) -> :func:`rk4_source`
(writer: the run kernel) -> :func:`build_kernel` (compiler: cached by content hash in
the compiled-code cache with an integrity sidecar, :func:`..numeric.compile.cached_object`;
``None`` with a one-line notice when there is no compiler or the cache is unusable, and
the caller runs the scalar path).
"""

from __future__ import annotations

import ctypes
import os
import tempfile
import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from ..errors import CompileCacheWarning, InputError
from ..paths import cache_dir as default_cache_dir
from .compile import cached_object, find_compiler

__all__ = ["LANES", "SimdKernel", "build_kernel", "print_function", "rk4_source"]

LANES = 4
"""Runs per SIMD group (AVX2: 4 doubles per vector register)."""

FLAGS = ("-O3", "-march=native", "-ffp-contract=off", "-fno-math-errno", "-shared", "-fPIC")
"""Compiler flags: vectorise for this CPU, never fuse ``a*b + c`` (bit-identical to the
scalar code), no ``errno`` so ``sqrt`` vectorises (its value is unchanged)."""

_BINARY = {ca.OP_ADD: "{0} + {1}", ca.OP_SUB: "{0} - {1}", ca.OP_MUL: "{0} * {1}",
           ca.OP_DIV: "{0} / {1}", ca.OP_POW: "pow({0}, {1})",
           ca.OP_CONSTPOW: "pow({0}, {1})", ca.OP_FMIN: "fmin({0}, {1})",
           ca.OP_FMAX: "fmax({0}, {1})", ca.OP_ATAN2: "atan2({0}, {1})",
           ca.OP_LT: "({0} < {1})", ca.OP_LE: "({0} <= {1})", ca.OP_EQ: "({0} == {1})",
           ca.OP_NE: "({0} != {1})", ca.OP_IF_ELSE_ZERO: "({0} ? {1} : 0.0)",
           ca.OP_COPYSIGN: "copysign({0}, {1})"}
_UNARY = {ca.OP_ASSIGN: "{0}", ca.OP_NEG: "-{0}", ca.OP_SQ: "{0} * {0}",
          ca.OP_TWICE: "2.0 * {0}", ca.OP_INV: "1.0 / {0}", ca.OP_SQRT: "sqrt({0})",
          ca.OP_FABS: "fabs({0})", ca.OP_SIN: "sin({0})", ca.OP_COS: "cos({0})",
          ca.OP_TAN: "tan({0})", ca.OP_TANH: "tanh({0})", ca.OP_EXP: "exp({0})",
          ca.OP_LOG: "log({0})", ca.OP_ATAN: "atan({0})", ca.OP_ASIN: "asin({0})",
          ca.OP_ACOS: "acos({0})", ca.OP_SINH: "sinh({0})", ca.OP_COSH: "cosh({0})",
          ca.OP_FLOOR: "floor({0})", ca.OP_CEIL: "ceil({0})",
          ca.OP_SIGN: "(({0}) > 0 ? 1.0 : (({0}) < 0 ? -1.0 : ({0})))",
          ca.OP_NOT: "(!({0}))"}


def print_function(f: ca.Function, name: str) -> str:
    """C of ``static void name(const double **arg, double *res0, double *w)``: the SX
    function ``f`` (one output) on :data:`LANES` runs side by side.

    ``arg[i]`` points at input ``i`` as ``[nnz][LANES]`` (run ``k`` of entry ``j`` at
    ``j*LANES + k``), ``res0`` at the output likewise, ``w`` at ``f.sz_w() * LANES``
    doubles of work.  Raises :class:`InputError` for an MX function or an SX operation
    without a C form here (the caller then keeps the scalar path).
    """
    if not f.is_a("SXFunction"):
        raise InputError(f"function {f.name()!r} is not an SX function; expand it first")
    if f.n_out() != 1:
        raise InputError(f"function {f.name()!r} has {f.n_out()} outputs; one is supported")
    lines = [f"static void {name}(const double **arg, double *restrict res0, "
             "double *restrict w) {", "  int k;"]
    loop = "  for (k = 0; k < NB; ++k) "
    for i in range(f.n_instructions()):
        op, ins, out = f.instruction_id(i), f.instruction_input(i), f.instruction_output(i)
        if op == ca.OP_INPUT:
            lines.append(f"{loop}w[{out[0]}*NB+k] = arg[{ins[0]}][{ins[1]}*NB+k];")
        elif op == ca.OP_OUTPUT:
            lines.append(f"{loop}res0[{out[1]}*NB+k] = w[{ins[0]}*NB+k];")
        elif op == ca.OP_CONST:
            lines.append(f"{loop}w[{out[0]}*NB+k] = {float(f.instruction_constant(i)).hex()};")
        elif op in _BINARY or op in _UNARY:
            form = _BINARY.get(op) or _UNARY[op]
            args = [f"w[{a}*NB+k]" for a in ins[:2 if op in _BINARY else 1]]
            lines.append(f"{loop}w[{out[0]}*NB+k] = {form.format(*args)};")
        else:
            raise InputError(f"SX operation {op} of {f.name()!r} has no batched C form")
    lines.append("}")
    return "\n".join(lines)


def rk4_source(rhs: ca.Function, grid: ca.Function, h: float, substeps: int) -> str:
    """C of the run kernel ``gimbalsym_simd_run`` (see :class:`SimdKernel`).

    ``rhs`` is ``(z, channels, p) -> zdot`` and ``grid`` ``(t, theta) -> U`` (channels x
    ``2 substeps + 1`` stage times), both SX; ``h`` [s] is the RK4 step.  The stage and
    update arithmetic is that of :func:`..simulation.rk4_step.rk4_substeps`.
    """
    n_z, n_ch = rhs.nnz_in(0), rhs.nnz_in(1)
    if grid.nnz_out(0) != n_ch * (2 * substeps + 1):
        raise InputError(f"excitation grid gives {grid.nnz_out(0)} values, expected "
                         f"{n_ch} channels x {2 * substeps + 1} stage times")
    half, full, sixth = (float(v).hex() for v in (0.5 * h, h, h / 6.0))
    return f"""/* generated by gimbalsym.numeric.simd - do not edit */
#include <math.h>
#include <string.h>
#define NB {LANES}
#define NZ {n_z}
#define NCH {n_ch}
{print_function(rhs, "rhs")}
{print_function(grid, "grid")}
static void stage(const double *z, const double *k, double c, double *out) {{
  int i;
  for (i = 0; i < NZ * NB; ++i) out[i] = z[i] + c * k[i];
}}
int gimbalsym_simd_run(long n_steps, const double *tgrid, const double *theta,
                       const double *p, const double *z0, double *out, long stride) {{
  double z[NZ * NB], zs[NZ * NB], k1[NZ * NB], k2[NZ * NB], k3[NZ * NB], k4[NZ * NB];
  double t[NB], U[NCH * {2 * substeps + 1} * NB];
  double wr[{max(rhs.sz_w(), 1)} * NB], wg[{max(grid.sz_w(), 1)} * NB];
  const double *a[3];
  long s, i, k, j;
  memcpy(z, z0, sizeof z);
  for (s = 0; s < n_steps; ++s) {{
    for (k = 0; k < NB; ++k) t[k] = tgrid[s];
    a[0] = t; a[1] = theta;
    grid(a, U, wg);
    a[2] = p;
    for (j = 0; j < {substeps}; ++j) {{
      a[0] = z; a[1] = U + (2 * j) * NCH * NB; rhs(a, k1, wr);
      stage(z, k1, {half}, zs);
      a[0] = zs; a[1] = U + (2 * j + 1) * NCH * NB; rhs(a, k2, wr);
      stage(z, k2, {half}, zs);
      rhs(a, k3, wr);
      stage(z, k3, {full}, zs);
      a[1] = U + (2 * j + 2) * NCH * NB; rhs(a, k4, wr);
      for (i = 0; i < NZ * NB; ++i)
        z[i] = z[i] + {sixth} * (((k1[i] + 2.0 * k2[i]) + 2.0 * k3[i]) + k4[i]);
    }}
    for (k = 0; k < NB; ++k)
      for (i = 0; i < NZ; ++i) out[k * stride + s * NZ + i] = z[i * NB + k];
  }}
  return 0;
}}
"""


@dataclass(frozen=True)
class SimdKernel:
    """A loaded run kernel: :data:`LANES` runs of one model per call.

    Attributes
    ----------
    path
        The cached shared object.
    n_z, n_theta, n_p
        State, excitation-parameter and model-parameter sizes.
    """

    path: Path
    n_z: int
    n_theta: int
    n_p: int

    def run(self, z0: np.ndarray, tgrid: np.ndarray, thetas: np.ndarray, P: np.ndarray,
            n_threads: int = 1) -> np.ndarray:
        """States ``(n_runs, n_steps, n_z)`` after each output step at ``tgrid`` [s].

        ``z0`` is ``(n_z, n_runs)``, ``thetas`` ``(n_theta, n_runs)``, ``P`` ``(n_p,
        n_runs)``; the runs are padded to whole groups of :data:`LANES` (the last run
        repeated) and the groups shared by ``n_threads`` threads (ctypes releases the GIL).
        """
        n_runs = z0.shape[1]
        n_groups = -(-n_runs // LANES)
        pad = np.minimum(np.arange(n_groups * LANES), n_runs - 1)
        tg = np.ascontiguousarray(tgrid, dtype=float)
        n_steps = tg.size
        out = np.empty((n_groups * LANES, n_steps, self.n_z))
        fn = ctypes.CDLL(str(self.path)).gimbalsym_simd_run
        fn.restype = ctypes.c_int
        ptr = ctypes.POINTER(ctypes.c_double)

        def soa(a: np.ndarray, g: int) -> np.ndarray:
            return np.ascontiguousarray(a[:, pad[g * LANES:(g + 1) * LANES]], dtype=float)

        def group(g: int) -> None:
            th, p, z = soa(thetas, g), soa(P, g), soa(z0, g)
            if th.size == 0:
                th = np.zeros(LANES)
            fn(ctypes.c_long(n_steps), tg.ctypes.data_as(ptr), th.ctypes.data_as(ptr),
               p.ctypes.data_as(ptr), z.ctypes.data_as(ptr),
               out[g * LANES:].ctypes.data_as(ptr), ctypes.c_long(n_steps * self.n_z))

        with ThreadPoolExecutor(max(1, min(int(n_threads), n_groups))) as pool:
            list(pool.map(group, range(n_groups)))
        return out[:n_runs]


def _cpu_flags() -> str:
    """The CPU's feature flags (part of the cache key: the object is ``-march=native``)."""
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as fh:
            return next((line for line in fh if line.startswith("flags")), "")
    except OSError:
        return ""


def build_kernel(rhs: ca.Function, grid: ca.Function, h: float, substeps: int, name: str,
                 *, cache_dir: str | os.PathLike[str] | None = None) -> SimdKernel | None:
    """The compiled, cached kernel of :func:`rk4_source`, or ``None`` (with a one-line
    :class:`CompileCacheWarning`) when it cannot be built: no compiler, an unusable
    cache, a failed compilation or an operation without a batched C form."""
    cc = find_compiler()
    if cc is None:
        warnings.warn(f"gimbalsym: no C compiler found; {name!r} runs the scalar path",
                      CompileCacheWarning, stacklevel=2)
        return None
    try:
        source = rk4_source(rhs, grid, h, substeps)
    except InputError as exc:
        warnings.warn(f"gimbalsym: {exc}; {name!r} runs the scalar path",
                      CompileCacheWarning, stacklevel=2)
        return None
    root = Path(cache_dir) if cache_dir else default_cache_dir() / "compiled"
    cname = f"gimbalsym_simd_{name}"
    with tempfile.TemporaryDirectory() as tmp:
        c_path = Path(tmp) / f"{cname}.c"
        c_path.write_text(source, encoding="ascii")
        so, why = cached_object(cc, c_path, cname, FLAGS, root, key_extra=_cpu_flags())
    if so is None:
        warnings.warn(f"gimbalsym: {why}; {name!r} runs the scalar path",
                      CompileCacheWarning, stacklevel=2)
        return None
    return SimdKernel(so, int(rhs.nnz_in(0)), int(grid.nnz_in(1)), int(rhs.nnz_in(2)))
