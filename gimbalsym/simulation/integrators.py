"""Time integration: fixed-step RK4 (CasADi ``mapaccum``, batched ``map``) and CVODES.

Fixed step
    One RK4 step of the :class:`~.system.System` right-hand side with the excitation
    inlined as a CasADi expression; ``substeps`` steps of ``dt / substeps`` are unrolled
    into one SX output step and the sampled trajectory (every ``dt``) is a
    ``Function.mapaccum`` of it - no Python loop over time.  Many runs (different excitations of one
    family and/or parameters) are evaluated by ``Function.map(n, "thread", n_threads)``
    over a C-compiled run function (cached on disk).
Adaptive
    ``casadi.integrator("cvodes")`` (BDF, Newton) with user tolerances, output on the
    same grid.

Coulomb friction ``tau_c tanh(qd / w)`` with the default width ``w = 1e-3 rad/s`` is
stiff (``d(qdd)/d(qd) ~ tau_c / (w I) ~ 550 1/s``): the thesis's RK4 at 0.01 s is at its
stability limit: over the full_gimbal Table 5.2 matrix 37.5 % of its runs have an RMS
error above 0.1 % (worst 18 %) against CVODES (rtol 1e-10).  :data:`DEFAULT_SUBSTEPS`
(the converged default, RK4 at ``THESIS_STEP / DEFAULT_SUBSTEPS = 0.001 s``) gives
<= 0.034 % on every run (0.002 s does not: 0.25 %); see ``docs/simulation.md`` and
``benchmarks/bench_campaign.py``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from ..errors import GimbalsymError
from ..excitation import Excitation
from .system import QUADRATURES, System

THESIS_STEP = 0.01
"""Time step of the thesis's RK4 (Section 5.3.1) [s]."""

DEFAULT_SUBSTEPS = 10
"""RK4 sub-steps per output step of the converged default (0.001 s)."""

DEFAULT_FIXED_STEP = THESIS_STEP / DEFAULT_SUBSTEPS
"""Internal RK4 step of the converged default [s]."""

MIN_STEPS_PER_PERIOD = 10
"""Coarsest accepted output step: this many steps per excitation period."""


class IntegrationError(GimbalsymError, RuntimeError):
    """A time integration failed (non-finite state or solver failure)."""


@dataclass(frozen=True, eq=False)
class Simulation:
    """One simulated run: the sampled augmented state and how it was obtained.

    Attributes
    ----------
    system
        The simulated :class:`~.system.System`.
    excitation
        The pivot motion.
    t
        Sample times [s], shape ``(n_t,)``.
    z
        Augmented state ``[x, W_base, W_friction, W_pto, W_elec]`` at ``t``,
        shape ``(n_t, n_z)`` (angles rad, rates rad/s, energies J).
    p
        Model parameter vector.
    method
        ``"rk4"`` or ``"cvodes"``.
    settings
        Integrator settings (step, substeps, tolerances).
    """

    system: System
    excitation: Excitation
    t: np.ndarray
    z: np.ndarray
    p: np.ndarray
    method: str
    settings: Mapping[str, Any] = field(default_factory=dict)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("t", "z", "p"):
            arr = np.array(getattr(self, name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def x(self) -> np.ndarray:
        """Model state ``[q, qd]`` at :attr:`t`, shape ``(n_t, n_x)``."""
        return self.z[:, : self.system.n_x]

    @property
    def work(self) -> dict[str, np.ndarray]:
        """Running energy integrals [J]: base work, friction, PTO and electrical energy.

        Integrated with the state when ``system.energy`` (exact to the integration
        accuracy); otherwise the cumulative trapezoidal integral of the sampled powers.
        """
        nx = self.system.n_x
        if self.system.energy:
            return {k: self.z[:, nx + i] for i, k in enumerate(QUADRATURES)}
        sig = self.signals()
        out = {}
        for k, pname in zip(QUADRATURES, ("P_base", "P_friction", "P_pto", "P_elec")):
            pw = np.asarray(sig[pname], dtype=float).ravel()
            inc = 0.5 * (pw[1:] + pw[:-1]) * np.diff(self.t)
            out[k] = np.concatenate([[0.0], np.cumsum(inc)])
        return out

    @property
    def energy_exact(self) -> bool:
        """Whether :attr:`work` was integrated with the state."""
        return bool(self.system.energy)

    def signals(self) -> dict[str, np.ndarray]:
        """Outputs, energies and inputs evaluated along the trajectory (vectorised, cached)."""
        if "signals" in self._cache:
            return self._cache["signals"]
        chans = self.excitation.values(self.t).T
        f = self.system.outputs.map(self.t.size)
        y, T, V, u = (np.asarray(a) for a in f(self.z.T, chans, self.p))
        m = self.system.model
        out = {name: y[i] for i, name in enumerate(m.outputs)}
        out |= {"kinetic": T.ravel(), "potential": V.ravel()}
        out |= {name: u[i] for i, name in enumerate(m.inputs)}
        for arr in out.values():
            arr.setflags(write=False)
        self._cache["signals"] = out
        return out

    def to_dataset(self):
        """Labelled :class:`xarray.Dataset` of this run (see :mod:`.results`)."""
        from .results import to_dataset

        return to_dataset(self)


# -- validation -------------------------------------------------------------------------
def _positive(name: str, value: float, unit: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number [{unit}], got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} = {v!r} {unit} is out of range; valid range (0, inf) {unit}")
    return v


def check_step(dt: float, excitation: Excitation | Sequence[Excitation]) -> float:
    """Validate an output step ``dt`` [s] against the excitation period(s)."""
    dt = _positive("dt", dt, "s")
    excs = [excitation] if isinstance(excitation, Excitation) else list(excitation)
    fmax = max((e.max_frequency_hz or 0.0) for e in excs) if excs else 0.0
    if fmax > 0:
        limit = 1.0 / (MIN_STEPS_PER_PERIOD * fmax)
        if dt > limit * (1 + 1e-12):
            raise ValueError(
                f"dt = {dt:g} s is too coarse for excitation frequency {fmax:g} Hz; valid range "
                f"(0, {limit:g}] s (at least {MIN_STEPS_PER_PERIOD} steps per period)")
    return dt


def _n_steps(duration: float, dt: float) -> int:
    n = round(duration / dt)
    if n < 1 or abs(n * dt - duration) > 1e-9 * max(1.0, duration):
        raise ValueError(f"duration = {duration:g} s must be a positive whole multiple of "
                         f"dt = {dt:g} s")
    return int(n)


def _state_text(system: System, x: np.ndarray) -> str:
    return "{" + ", ".join(f"{n}: {float(v):.6g}" for n, v in zip(system.model.states, x)) + "}"


def _diagnosis(system: System, excitation: Excitation, t: float, x: np.ndarray,
               p: np.ndarray) -> str:
    """The model's singularity message at a state, or a step/width hint."""
    from ..errors import ModelEvaluationError

    u = system.selection() @ excitation.values([t])[0]
    try:
        system.model.check_state(x, u, p)
    except ModelEvaluationError as exc:
        return f" ({exc})"
    return "; reduce the step or widen friction_width"


def _raise_if_nonfinite(system: System, excitation: Excitation, t: np.ndarray, z: np.ndarray,
                        p: np.ndarray, label: str) -> None:
    bad = ~np.all(np.isfinite(z), axis=1)
    if np.any(bad):
        k = int(np.argmax(bad))
        j = max(k - 1, 0)
        last = z[j, : system.n_x]
        raise IntegrationError(
            f"{label}: {system.name} became non-finite at t = {t[k]:.6g} s; last finite state "
            f"at t = {t[j]:.6g} s: {_state_text(system, last)}"
            f"{_diagnosis(system, excitation, float(t[j]), last, p)}")


# -- fixed-step RK4 -----------------------------------------------------------------------
_RUN_CACHE: dict[tuple, tuple] = {}
_MAP_CACHE: dict[tuple, ca.Function] = {}


def _rk4_run_function(system: System, excitation: Excitation, dt: float, substeps: int,
                      n_steps: int, compiled: bool, p_fixed: np.ndarray | None) -> ca.Function:
    """Cached ``(z0, tgrid, theta, p) -> Z`` (n_z x n_steps) for an excitation family.

    With ``p_fixed`` the parameters are folded into the graph as constants (zero
    products vanish; ~3x fewer operations) and the ``p`` input is ignored.
    """
    pkey = None if p_fixed is None else np.asarray(p_fixed, dtype=float).tobytes()
    key = (id(system), excitation.family, excitation.theta.size, dt, substeps, n_steps,
           compiled, pkey)
    hit = _RUN_CACHE.get(key)
    if hit is not None and hit[0] is system:
        return hit[1]
    run = _build_rk4_run(system, excitation, dt, substeps, n_steps, p_fixed)
    if compiled:
        from ..numeric.compile import compile_functions

        run = compile_functions({"run": run}, f"sim_{system.model.name}")[0]["run"]
    if len(_RUN_CACHE) > 32:
        _RUN_CACHE.clear()
        _MAP_CACHE.clear()
    _RUN_CACHE[key] = (system, run)
    return run


def _mapped(run: ca.Function, n_runs: int, n_threads: int) -> ca.Function:
    key = (id(run), n_runs, n_threads)
    f = _MAP_CACHE.get(key)
    if f is None:
        f = run.map(n_runs, "thread", n_threads)
        _MAP_CACHE[key] = f
    return f


def _build_rk4_run(system: System, excitation: Excitation, dt: float, substeps: int,
                   n_steps: int, p_fixed: np.ndarray | None) -> ca.Function:
    """``(z0, tgrid, theta, p) -> Z`` (n_z x n_steps): outer mapaccum of RK4 steps."""
    n_z, n_p, n_th = system.n_z, system.model.n_p, excitation.theta.size
    z = ca.SX.sym("z", n_z)
    t = ca.SX.sym("t")
    th = ca.SX.sym("theta", n_th)
    p = ca.SX.sym("p", n_p)
    p_used = p if p_fixed is None else ca.DM(np.asarray(p_fixed, dtype=float))
    rhs = system.rhs

    h = dt / substeps
    # excitation at every RK4 stage time t + k h / 2 of the output step
    U = excitation.expression_grid(t, th, 0.5 * h, 2 * substeps)

    def f(zz, k):
        return rhs(zz, U[k], p_used)

    # the sub-steps are unrolled in SX (one flat expression graph per output step: no
    # call overhead, common subexpressions shared, the compiler sees straight-line code)
    zk = z
    for j in range(substeps):
        k1 = f(zk, 2 * j)
        k2 = f(zk + 0.5 * h * k1, 2 * j + 1)
        k3 = f(zk + 0.5 * h * k2, 2 * j + 1)
        k4 = f(zk + h * k3, 2 * j + 2)
        zk = zk + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
    zm = ca.MX.sym("z", n_z)
    thm, pm = ca.MX.sym("theta", n_th), ca.MX.sym("p", n_p)
    tg = ca.MX.sym("tgrid", 1, n_steps)
    if p_fixed is None:
        step = ca.Function("step", [z, t, th, p], [zk], ["z", "t", "theta", "p"], ["z1"])
        Z = step.mapaccum("accum", n_steps)(zm, tg, ca.repmat(thm, 1, n_steps),
                                            ca.repmat(pm, 1, n_steps))
    else:  # folded parameters: no per-step parameter copies
        step = ca.Function("step", [z, t, th], [zk], ["z", "t", "theta"], ["z1"])
        Z = step.mapaccum("accum", n_steps)(zm, tg, ca.repmat(thm, 1, n_steps))
    return ca.Function("run", [zm, tg, thm, pm], [Z], ["z0", "tgrid", "theta", "p"], ["Z"])


def call_buffered(f: ca.Function, args: Sequence[np.ndarray], n_out: int) -> np.ndarray:
    """Evaluate ``f`` on numpy inputs into a flat numpy output (no DM conversion).

    Inputs are passed as their column-major nonzeros (all dense); the first output's
    ``n_out`` nonzeros are returned (column-major).
    """
    keep = [np.ascontiguousarray(np.asarray(a, dtype=float).ravel(order="F")) for a in args]
    out = np.zeros(n_out)
    fb, evaluate = f.buffer()
    for i, a in enumerate(keep):
        if a.size != f.nnz_in(i):
            raise ValueError(f"input {f.name_in(i)} of {f.name()} needs {f.nnz_in(i)} values, "
                             f"got {a.size}")
        fb.set_arg(i, memoryview(a))
    if out.size != f.nnz_out(0):
        raise ValueError(f"output of {f.name()} has {f.nnz_out(0)} values, expected {n_out}")
    fb.set_res(0, memoryview(out))
    evaluate()
    if fb.ret() != 0:
        raise IntegrationError(f"evaluation of {f.name()} failed (return code {fb.ret()})")
    return out


def _thetas(excitations: Sequence[Excitation]) -> np.ndarray:
    fam = {e.family for e in excitations}
    if len(fam) != 1:
        raise ValueError(f"a batch needs excitations of one family, got {sorted(map(str, fam))}")
    if excitations[0].theta.size == 0:
        return np.zeros((0, len(excitations)))
    return np.stack([e.theta for e in excitations], axis=1)


def simulate_batch(
    system: System,
    excitations: Sequence[Excitation],
    *,
    duration: float,
    parameters: np.ndarray | Sequence[np.ndarray] | None = None,
    x0: Sequence[float] | None = None,
    dt: float = THESIS_STEP,
    substeps: int = DEFAULT_SUBSTEPS,
    n_threads: int = 2,
    compiled: bool = True,
    fold_parameters: bool = True,
) -> list[Simulation]:
    """Fixed-step RK4 of many runs at once (no Python loop over time or runs).

    Parameters
    ----------
    system
        The model to simulate.
    excitations
        One excitation per run, all of one family (e.g. :class:`HarmonicExcitation`).
    duration
        Simulated time [s] (a whole multiple of ``dt``).
    parameters
        One parameter vector for all runs, or one per run (default: model defaults).
    x0
        Initial model state (default: at rest).
    dt
        Output step [s] (default: the thesis's 0.01 s).
    substeps
        RK4 steps per output step (internal step ``dt / substeps``); ``1`` reproduces the
        thesis's RK4 at ``dt``.
    n_threads
        Threads of ``Function.map``.
    compiled
        Compile the run function to C (cached); ``False`` runs on the CasADi VM.
    fold_parameters
        When all runs share one parameter vector, fold it into the graph as constants
        (about 3x fewer operations; one compilation per parameter set).

    Raises
    ------
    ValueError
        Bad duration, step or parameters.
    IntegrationError
        A run became non-finite (names the run, time and state).
    """
    excitations = list(excitations)
    if not excitations:
        raise ValueError("simulate_batch needs at least one excitation")
    duration = _positive("duration", duration, "s")
    dt = check_step(dt, excitations)
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps = {substeps!r} is out of range; valid range 1, 2, 3, ...")
    substeps = int(substeps)
    n_steps = _n_steps(duration, dt)
    n_runs = len(excitations)
    if parameters is None:
        P = np.tile(system.parameter_vector()[:, None], (1, n_runs))
    else:
        arr = np.asarray(parameters, dtype=float)
        if arr.ndim == 1:
            arr = np.tile(arr[:, None], (1, n_runs))
        else:
            arr = arr.T
        if arr.shape != (system.model.n_p, n_runs):
            raise ValueError(f"parameters must be one vector of {system.model.n_p} entries or "
                             f"one per run ({n_runs}), got shape {np.shape(parameters)}")
        P = arr
    z0 = system.initial_state(x0)
    thetas = _thetas(excitations)
    shared = bool(np.all(P == P[:, :1]))
    run = _rk4_run_function(system, excitations[0], dt, substeps, n_steps, bool(compiled),
                            P[:, 0] if (fold_parameters and shared) else None)
    tgrid = np.arange(n_steps) * dt
    Z0 = np.tile(z0[:, None], (1, n_runs))
    f = run if n_runs == 1 else _mapped(run, n_runs, int(n_threads))
    flat = call_buffered(f, [Z0, np.tile(tgrid, n_runs), thetas, P],
                         system.n_z * n_steps * n_runs)
    out = flat.reshape(n_runs, n_steps, system.n_z)  # column-major (n_z, n_runs * n_steps)
    t = np.arange(n_steps + 1) * dt
    settings = {"dt": dt, "substeps": substeps, "internal_step": dt / substeps,
                "compiled": bool(compiled)}
    sims = []
    for r, exc in enumerate(excitations):
        z = np.concatenate([z0[None, :], out[r]], axis=0)
        _raise_if_nonfinite(system, exc, t, z, P[:, r], f"RK4 run {r}")
        sims.append(Simulation(system, exc, t, z, P[:, r].copy(), "rk4", settings))
    return sims


# -- adaptive CVODES ---------------------------------------------------------------------
def _cvodes(system: System, excitation: Excitation, *, duration: float, p: np.ndarray,
            x0, dt: float, rtol: float, atol: float, max_steps: int, chunk: float
            ) -> Simulation:
    rhs_t = system.rhs_of_time(excitation)
    z = ca.SX.sym("z", system.n_z)
    tau = ca.SX.sym("t")
    th = ca.SX.sym("theta", excitation.theta.size)
    pp = ca.SX.sym("p", system.model.n_p)
    t_off = ca.SX.sym("t_off")
    ode = rhs_t(z, tau + t_off, th, pp)
    n_steps = _n_steps(duration, dt)
    per_chunk = max(1, min(n_steps, round(chunk / dt)))
    grid = np.arange(1, per_chunk + 1) * dt
    opts = {"reltol": rtol, "abstol": atol, "max_num_steps": int(max_steps)}
    dae = {"x": z, "t": tau, "p": ca.vertcat(th, pp, t_off), "ode": ode}
    F = ca.integrator("F", "cvodes", dae, 0.0, grid, opts)
    zk = system.initial_state(x0)
    zs = [zk[None, :]]
    done = 0
    theta = excitation.theta
    while done < n_steps:
        k = min(per_chunk, n_steps - done)
        t0 = done * dt
        try:
            res = F(x0=zk, p=np.concatenate([theta, p, [t0]]))
        except RuntimeError as exc:
            msg = " ".join(str(exc).split())
            code = re.search(r'CVode returned "([^"]+)"', msg)
            at = f"CVode returned {code.group(1)}" if code else msg[-300:]
            # locate the failing output step: re-integrate the chunk one step at a time
            F1 = ca.integrator("F1", "cvodes", dae, 0.0, [dt], opts)
            t_ok, z_ok = t0, zk
            for j in range(k):
                try:
                    z_next = np.asarray(F1(x0=z_ok, p=np.concatenate(
                        [theta, p, [t0 + j * dt]]))["xf"]).ravel()
                except RuntimeError:
                    break
                t_ok, z_ok = t0 + (j + 1) * dt, z_next
            x_k = z_ok[: system.n_x]
            raise IntegrationError(
                f"CVODES failed for {system.name} between t = {t_ok:.6g} s and "
                f"t = {t_ok + dt:.6g} s, from state {_state_text(system, x_k)}: {at.strip()}"
                f"{_diagnosis(system, excitation, t_ok, x_k, p)}") from None
        block = np.asarray(res["xf"]).T[:k]
        zs.append(block)
        zk = block[-1]
        done += k
    t = np.arange(n_steps + 1) * dt
    zz = np.concatenate(zs, axis=0)
    _raise_if_nonfinite(system, excitation, t, zz, p, "CVODES")
    return Simulation(system, excitation, t, zz, p, "cvodes",
                      {"dt": dt, "rtol": rtol, "atol": atol, "max_steps": max_steps})


def simulate(
    system: System,
    excitation: Excitation,
    *,
    duration: float,
    parameters: np.ndarray | Mapping[str, float] | None = None,
    x0: Sequence[float] | None = None,
    method: str = "rk4",
    dt: float = THESIS_STEP,
    substeps: int = DEFAULT_SUBSTEPS,
    rtol: float = 1e-8,
    atol: float = 1e-10,
    max_steps: int = 1_000_000,
    compiled: bool = False,
) -> Simulation:
    """Simulate one run.

    Parameters
    ----------
    system
        The model (see :class:`~.system.System`).
    excitation
        Pivot motion.
    duration
        Simulated time [s].
    parameters
        Parameter vector or ``{name: value}`` overrides of the model defaults.
    x0
        Initial model state ``[q, qd]`` [rad, rad/s] (default: at rest).
    method
        ``"rk4"`` (fixed step, ``dt / substeps``) or ``"cvodes"`` (adaptive BDF).
    dt
        Output sampling step [s].
    substeps
        RK4 steps per output step (``"rk4"`` only).
    rtol, atol
        CVODES relative/absolute tolerances (``"cvodes"`` only).
    max_steps
        CVODES step limit per output chunk.
    compiled
        Compile the RK4 run function to C.
    """
    if isinstance(parameters, Mapping):
        p = system.parameter_vector(parameters)
    elif parameters is None:
        p = system.parameter_vector()
    else:
        p = np.asarray(parameters, dtype=float).ravel()
        if p.size != system.model.n_p:
            raise ValueError(f"parameter vector must have {system.model.n_p} entries, "
                             f"got {p.size}")
    duration = _positive("duration", duration, "s")
    dt = check_step(dt, excitation)
    if method == "rk4":
        return simulate_batch(system, [excitation], duration=duration, parameters=p, x0=x0,
                              dt=dt, substeps=substeps, compiled=compiled)[0]
    if method == "cvodes":
        rtol = _positive("rtol", rtol, "-")
        atol = _positive("atol", atol, "-")
        return _cvodes(system, excitation, duration=duration, p=p, x0=x0, dt=dt, rtol=rtol,
                       atol=atol, max_steps=max_steps, chunk=10.0)
    raise ValueError(f"method must be 'rk4' or 'cvodes', got {method!r}")
