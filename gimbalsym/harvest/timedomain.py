"""Nonlinear time-domain harvest in an irregular sea through the Cummins model.

The ship-coupled model is composed with the radiation memory of its hydrodynamic data
(:func:`~gimbalsym.simulation.cummins.cummins_model`: ``A∞`` in the mass matrix, the
memory states in the state vector, only the viscous roll damping instantaneous) and
driven by the BEM per-frequency sum of the wave forces
(:func:`~gimbalsym.excitation.irregular_waves.irregular_wave_forces`) of seeded
random-phase seas.  Each seed's run averages the PTO power over exactly one repeat period
``2 pi / d omega`` of its sea after a transient
(:func:`~gimbalsym.simulation.irregular_power.mean_harvested_power` with
``one_period=True``): over it the cross terms of a linear response cancel, so the *linear*
model's time mean is the discrete spectral sum ``sum_k a_k^2 P_1(omega_k)`` for every
seed and the spread over seeds comes from the nonlinearity alone.

The linear counterpart on the same ship is :func:`cummins_transfer`: the composed model
(memory states included) linearised about rest, ``P_1 = Re(Z^H H_y Z) / 4`` as in
:mod:`.transfer`.  It differs from the data's frequency-by-frequency transfer function
(:func:`~gimbalsym.harvest.transfer.power_transfer`) by the realisation's fit error,
which :meth:`RadiationMemory.report` states (large for data that are not
Kramers-Kronig consistent, such as the analytic strip coefficients).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np
import xarray as xr

from ..errors import InputError
from ..excitation.irregular_waves import discretise_sea, excitation_table, variance_outside
from ..excitation.waves import WAVE_FORCE_CHANNELS
from ..hydro.memory import radiation_memory
from ..numeric.loader import load_model
from ..roles import model_roles
from ..simulation.cummins import WAVE_INPUTS, cummins_model
from ..simulation.irregular_power import seed_excitations, window_powers
from ..simulation.memory_underway import underway_memory
from ..simulation.system import System
from ..validation import check_integer, collect
from ..waves.encounter import encounter_frequency
from .matrix import sea_state_density
from .transfer import PowerTransfer, default_pto, harvester_defaults

__all__ = ["TimeDomainSettings", "cells_block", "check_whole_steps", "cummins_parameters",
           "cummins_transfer", "harvest_memory", "memory_inputs", "sea_of_cell"]


_TRANSFER_CHUNK = 1024
"""Frequencies per batched solve of :func:`cummins_transfer`."""


def check_whole_steps(name: str, value: float, dt: float) -> None:
    """One-line ``InputError`` unless ``value`` [s] is a whole number of steps ``dt`` [s]."""
    n = value / dt
    if abs(n - round(n)) > 1e-9 * max(1.0, n):
        raise InputError(f"{name} = {value:g} s is not a whole number of output steps "
                         f"dt_s = {dt:g} s; valid values k * {dt:g} s")


@dataclass(frozen=True)
class TimeDomainSettings:
    """How each cell is simulated (keyword-only).

    Attributes
    ----------
    seeds
        Integer seeds of the random phases (>= 2, distinct): one run each.
    duration_s
        Averaging window [s] = the repeat period of every seed's sea (components on
        ``k 2 pi / duration_s``).
    transient_s
        Discarded start [s] (on the same periodic forces).
    dt_s, substeps
        RK4 output step [s] and steps per output step (default 0.02 s x 2: the step
        study of docs/harvest.md, ``benchmarks/step_study_time_domain.py``).
    coulomb
        Keep the joints' Coulomb friction (default: dropped, as in the linear model, so
        that the difference to the linear matrix is the geometric nonlinearity).
    level
        Confidence level of the interval over seeds [-].
    """

    seeds: tuple[int, ...] = field(kw_only=True)
    duration_s: float = field(kw_only=True)
    transient_s: float = field(kw_only=True)
    dt_s: float = field(default=0.02, kw_only=True)
    substeps: int = field(default=2, kw_only=True)
    coulomb: bool = field(default=False, kw_only=True)
    level: float = field(default=0.95, kw_only=True)

    def __post_init__(self) -> None:
        seeds = tuple(check_integer("seed", s, lower=0) for s in self.seeds)
        if len(seeds) < 2 or len(set(seeds)) != len(seeds):
            raise InputError(f"seeds: at least 2 distinct integer seeds are needed for a "
                             f"confidence interval, got {list(self.seeds)}")
        with collect() as v:
            v.number("duration_s", self.duration_s, "s", lower=0.0, lower_inclusive=False,
                     upper=1e6)
            v.number("transient_s", self.transient_s, "s", lower=0.0, upper=1e6)
            v.number("dt_s", self.dt_s, "s", lower=0.0, lower_inclusive=False, upper=1.0)
            v.integer("substeps", self.substeps, lower=1, upper=50)
            v.number("level", self.level, "-", lower=0.0, upper=1.0, lower_inclusive=False,
                     upper_inclusive=False)
        if not isinstance(self.coulomb, bool):
            raise InputError(f"coulomb = {self.coulomb!r} must be True or False")
        check_whole_steps("duration_s", self.duration_s, self.dt_s)
        check_whole_steps("transient_s", self.transient_s, self.dt_s)
        object.__setattr__(self, "seeds", seeds)
        for name in ("duration_s", "transient_s", "dt_s", "level"):
            object.__setattr__(self, name, float(getattr(self, name)))
        object.__setattr__(self, "substeps", int(self.substeps))


def harvest_memory(hydrodynamics: Any) -> Any:
    """The radiation memory of ``hydrodynamics`` for the harvest.

    The data's roll damping at its lowest frequency is taken as viscous (instantaneous;
    for the analytic source it is all of it, Table 6.3's damping ratio), the rest of the
    damping as radiation (:func:`~gimbalsym.hydro.memory.radiation_memory` defaults).
    Under way (``hydrodynamics.speed > 0``) the memory with the forward-speed terms
    (:func:`~gimbalsym.simulation.memory_underway.underway_memory`, as ``sea-simulate``).
    """

    viscous = [0.0, float(hydrodynamics.damping[0, 1, 1]), 0.0]
    if float(hydrodynamics.speed) != 0.0:
        return underway_memory(hydrodynamics, viscous_damping=viscous)
    return radiation_memory(hydrodynamics, viscous_damping=viscous)


def memory_inputs(memory: Any) -> dict[str, Any]:
    """What determines ``memory`` (its fit inputs, and under way the speed [m/s]): part of
    the resume key, never a hash of fitted floats."""
    inner = getattr(memory, "memory", None)  # an UnderwayMemory wraps the zero-speed one
    if inner is None:
        return dict(memory.inputs)
    return dict(inner.inputs) | {"speed_m_s": repr(float(memory.speed))}


def cummins_parameters(model: Any, parameters: Mapping[str, float], coulomb: bool, *,
                       defaults: Mapping[str, float] | None = None) -> dict[str, float]:
    """``defaults`` (default :func:`~.transfer.default_pto`; a run of a named model:
    :func:`~.transfer.harvester_defaults`) + ``parameters`` for a Cummins model (its
    Coulomb torques, ``tau_c_*``, = 0 unless ``coulomb``); names the memory fixes
    (``a_ij``, radiation ``b_ij``) are refused."""
    base = default_pto(model) if defaults is None else dict(defaults)
    pv = base | {k: float(v) for k, v in parameters.items()}
    bad = sorted(k for k in pv if k not in model.parameters)
    if bad:
        raise InputError(f"parameter {bad[0]} is not a parameter of {model.name} (the "
                         "radiation memory fixes the added mass and radiation damping)")
    if not coulomb:
        pv |= {n: 0.0 for f in model_roles(model).friction if f.kind == "coulomb"
               for n in f.parameters}
    return pv


def sea_of_cell(spectrum: Any, duration_s: float, seed: int = 0) -> Any:
    """The equal-spacing sea of one cell: components on ``k 2 pi / duration_s``."""

    return discretise_sea(spectrum, seed=seed, duration=duration_s,
                          domega=2.0 * math.pi / duration_s)


def cummins_transfer(model_name: str, memory: Any, *, omega: Sequence[float],
                     heading_deg: Sequence[float], parameters: Mapping[str, float]
                     ) -> PowerTransfer:
    """Linear ``P_1`` [W/m^2] of the Cummins model (memory states included) about rest.

    The linear counterpart of :func:`cells_block` on the same (realised) ship: the
    Coulomb torques are dropped; excitation per metre from the memory's data at the wave
    frequency ``omega``.  Under way (the data's ``speed`` U > 0) the response is at the
    signed encounter frequency ``omega - k U cos mu`` of each wave (a following wave the
    ship overtakes: the same real force, ``e^{i omega_e t}`` with ``omega_e < 0``).
    """


    model = cummins_model(load_model(model_name), memory)
    p = model.parameter_vector(cummins_parameters(
        model, parameters, False, defaults=harvester_defaults(model_name)))
    x, u = ca.SX.sym("x", model.n_x), ca.SX.sym("u", model.n_u)
    y = model.output(x, u, p)[model.outputs.index("P_pto")]
    fn = ca.Function("lin", [x, u], [model.jac_x(x, u, p), model.jac_u(x, u, p),
                                     ca.hessian(y, ca.vertcat(x, u))[0]])
    A, B, H = (np.asarray(m) for m in fn(np.zeros(model.n_x), np.zeros(model.n_u)))
    col = [WAVE_FORCE_CHANNELS.index(n) for n in model.inputs]
    w = np.asarray(omega, dtype=float)
    h = np.asarray(heading_deg, dtype=float)
    hydro = memory.hydrodynamics
    out = np.empty((w.size, h.size))
    eye = np.eye(model.n_x)
    for s in range(0, w.size, _TRANSFER_CHUNK):  # frequencies batched (bounded memory)
        ws = w[s:s + _TRANSFER_CHUNK]
        U = np.stack([excitation_table(hydro, ws, float(hj))[:, col] for hj in h], axis=2)
        if float(hydro.speed) == 0.0:
            X = np.linalg.solve(1j * ws[:, None, None] * eye - A, B @ U)
        else:  # one encounter frequency per wave and heading
            we = np.stack([encounter_frequency(ws, speed=float(hydro.speed),
                                               heading_deg=float(hj) % 360.0, signed=True)
                           for hj in h], axis=1)
            X = np.stack([np.linalg.solve(1j * we[:, j, None, None] * eye - A,
                                          B @ U[:, :, j, None])[..., 0]
                          for j in range(h.size)], axis=2)
        Z = np.concatenate([X, U], axis=1)
        out[s:s + ws.size] = 0.25 * np.einsum("wih,ij,wjh->wh", Z.conj(), H, Z).real
    for a in (w, h, out):
        a.setflags(write=False)
    return PowerTransfer(model_name=model.name, output="P_pto", omega=w, heading_deg=h,
                         power=out)


def cells_block(model_name: str, memory: Any,
                cells: Sequence[tuple[float, float, float]], settings: TimeDomainSettings,
                parameters: Mapping[str, float], period_kind: str, spectrum: str) -> Any:
    """Per-seed mean PTO power [W] of ``(H_s [m], period [s], heading [deg])`` cells as an
    xarray Dataset on ``cell`` x ``seed``.

    A top-level function of picklable arguments (one part of
    :func:`~gimbalsym.harvest.nonlinear_matrix.time_domain_cells`; runs on Dask workers
    too).  The runs of all the cells' seeds are one batch
    (:func:`~gimbalsym.simulation.irregular_power.window_powers`: SIMD groups of
    :data:`~gimbalsym.numeric.simd.LANES` runs across cells, each run's numbers
    independent of its group).  A sea with no variance inside the data's frequency range
    drives no forces: its power is 0 W (``variance_outside`` = 1; the caller warns).
    """


    hydro = memory.hydrodynamics
    n_seeds = len(settings.seeds)
    outside = np.zeros(len(cells))
    excs: list[Any] = []
    driven: list[int] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the caller warns from variance_outside
        for c, (hs, period, heading) in enumerate(cells):
            _, spec = sea_state_density(np.ones(1), hs, period, period_kind=period_kind,
                                        spectrum=spectrum)
            outside[c] = variance_outside(sea_of_cell(spec, settings.duration_s), hydro)
            if outside[c] < 1.0:
                driven.append(c)
                excs += seed_excitations(hydro, spec, heading_deg=heading,
                                         seeds=settings.seeds, span=settings.duration_s,
                                         domega=2.0 * math.pi / settings.duration_s)
    per = np.zeros((len(cells), n_seeds))
    if driven:
        model = cummins_model(load_model(model_name), memory)
        system = System(model, channels=WAVE_INPUTS, energy=True)
        p = system.parameter_vector(cummins_parameters(
            model, parameters, settings.coulomb, defaults=harvester_defaults(model_name)))
        per[driven] = window_powers(system, excs, duration=settings.duration_s,
                                    transient=settings.transient_s, dt=settings.dt_s,
                                    substeps=settings.substeps,
                                    parameters=p).reshape(len(driven), n_seeds)
    return xr.Dataset(
        {"power_per_seed": (("cell", "seed"), per, {"units": "W"}),
         "variance_outside": (("cell",), outside, {"units": "-"})},
        coords={"hs": ("cell", [float(c[0]) for c in cells]),
                "period": ("cell", [float(c[1]) for c in cells]),
                "heading": ("cell", [float(c[2]) for c in cells]),
                "seed": ("seed", np.array(settings.seeds, dtype=np.int64))})
