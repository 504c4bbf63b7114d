"""Fixed-step RK4 with the excitation tabulated at the stage times (long irregular runs).

:func:`~gimbalsym.simulation.integrators.simulate_batch` inlines the excitation as a
CasADi expression and hands its family vector ``theta`` to every output step; an
irregular sea of thousands of components (equal spacing over a long run) makes that
graph and that copy prohibitive.  Here the channels are evaluated once with numpy
(vectorised, :meth:`Excitation.values`) at every RK4 stage time ``t_n + k h / 2`` and
passed to the mapaccum'd step as data: the same RK4 arithmetic, exact inputs at the
stage times (no interpolation), cost independent of the number of components.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca
import numpy as np

from ..errors import InputError
from ..excitation import Excitation
from .integrators import _parameter_matrix, call_buffered
from .rk4_step import folded_rhs, rk4_substeps
from .steps import _n_steps, _positive, _raise_if_nonfinite, check_step
from .system import System
from .trajectory import Simulation

__all__ = ["simulate_tabulated"]

_CACHE: dict = {}


def _step_function(system: System, substeps: int, h: float, compiled: bool) -> ca.Function:
    """``(z, vec(U), p) -> z1``: one output step, compiled once per system and step size."""
    key = (id(system), substeps, h, compiled)
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is system:
        return hit[1]
    n_z, n_c, n_p = system.n_z, len(system.channels), system.model.n_p
    z = ca.MX.sym("z", n_z)
    U = ca.MX.sym("U", n_c * (2 * substeps + 1))
    p = ca.MX.sym("p", n_p)
    rhs = folded_rhs(system)
    Um = ca.reshape(U, n_c, 2 * substeps + 1)
    z1 = rk4_substeps(lambda zz, k: rhs(zz, Um[:, k], p), z, h, substeps)
    step = ca.Function("step", [z, U, p], [z1])
    if compiled:
        from ..numeric.compile import compile_functions

        step = compile_functions({"step": step}, f"tab_{system.model.name}")[0]["step"]
    if len(_CACHE) > 16:
        _CACHE.clear()
    _CACHE[key] = (system, step)
    return step


def _run_function(system: System, substeps: int, h: float, n_steps: int, compiled: bool
                  ) -> ca.Function:
    """``(z0, U, p) -> Z``: the (compiled) step mapaccum'd over ``n_steps`` (no new C)."""
    step = _step_function(system, substeps, h, compiled)
    n_z, n_u, n_p = system.n_z, step.size1_in(1), system.model.n_p
    zm, pm = ca.MX.sym("z", n_z), ca.MX.sym("p", n_p)
    Um = ca.MX.sym("U", n_u, n_steps)
    Z = step.mapaccum("accum", n_steps)(zm, Um, ca.repmat(pm, 1, n_steps))
    return ca.Function("run_tab", [zm, Um, pm], [Z])


def simulate_tabulated(system: System, excitations: Sequence[Excitation] | Excitation, *,
                       duration: float, dt: float = 0.05, substeps: int = 5,
                       parameters=None, x0: Sequence[float] | None = None,
                       compiled: bool = True) -> list[Simulation]:
    """RK4 runs (one per excitation) with the channels tabulated at the stage times.

    Parameters
    ----------
    system
        The model (any :class:`~.system.System`, e.g. of a Cummins model).
    excitations
        One excitation per run (any family; evaluated with numpy).
    duration, dt, substeps
        Simulated time [s], output step [s], RK4 steps per output step.
    parameters
        One parameter vector (or mapping) for all runs, or one per run.
    x0
        Initial model state (default at rest).
    compiled
        Compile the run function to C (cached).
    """
    excs = [excitations] if isinstance(excitations, Excitation) else list(excitations)
    if not excs:
        raise InputError("simulate_tabulated needs at least one excitation")
    for e in excs:
        system.check_excitation(e)
    duration = _positive("duration", duration, "s")
    dt = check_step(dt, excs)
    if int(substeps) != substeps or substeps < 1:
        raise InputError(f"substeps = {substeps!r} is out of range; valid range 1, 2, 3, ...")
    substeps = int(substeps)
    n_steps = _n_steps(duration, dt)
    h = dt / substeps
    P = _parameter_matrix(system, parameters, len(excs))
    z0 = system.initial_state(x0)
    run = _run_function(system, substeps, h, n_steps, bool(compiled))
    # stage times: t_n + k h/2, k = 0 .. 2 substeps, for every output step n
    ts = (np.arange(n_steps)[:, None] * dt + np.arange(2 * substeps + 1)[None, :] * 0.5 * h)
    t = np.arange(n_steps + 1) * dt
    sims = []
    for r, exc in enumerate(excs):
        if hasattr(exc, "values_on_grid"):  # stage times are multiples of h / 2
            grid = exc.values_on_grid(0.0, 0.5 * h, 2 * substeps * n_steps + 1)
            idx = np.rint(ts / (0.5 * h)).astype(np.int64)
            vals = grid[idx]
        else:
            vals = exc.values(ts.ravel()).reshape(n_steps, 2 * substeps + 1, -1)
        U = np.transpose(vals, (2, 1, 0)).reshape(-1, n_steps, order="F")
        flat = call_buffered(run, [z0, U, P[:, r]], system.n_z * n_steps)
        z = np.concatenate([z0[None, :], flat.reshape(n_steps, system.n_z)], axis=0)
        _raise_if_nonfinite(system, exc, t, z, P[:, r], f"tabulated RK4 run {r}")
        sims.append(Simulation(system, exc, t, z, P[:, r].copy(), "rk4",
                               {"dt": dt, "substeps": substeps, "internal_step": h,
                                "compiled": bool(compiled), "inputs": "tabulated"}))
    return sims
