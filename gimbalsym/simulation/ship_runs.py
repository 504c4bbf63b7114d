"""Batched runs of one Chapter 6 (model, configuration) over frequencies x headings.

Every run of a block goes through one compiled, mapped RK4 call
(:func:`~.integrators.simulate_batch`): the hydrodynamic coefficients of each frequency
are per-run parameters, the wave forces (or, one-way, the bare hull's RAO motion) are
one excitation family.  Measures of the last ``window`` seconds:

* ship motion (two-way): first-harmonic amplitudes ``amp_<q>`` [m, rad] and phases
  relative to the wave at the CG (at the encounter frequency when the data are under
  way), and the thesis's transfer functions
  ``tf_heave = Z_a / zeta_a`` [m/m], ``tf_roll = Phi_a / (k zeta_a)``,
  ``tf_pitch = Theta_a / (k zeta_a)`` [-] (``k = omega^2 / g``, deep water);
  one-way runs carry the bare hull's (their ship motion is the RAO);
* ``rms_<q>`` [rad] of every coordinate (Figs 6.20-6.25 for the pendulum);
* powers [W]: ``mean_P_elec`` (connected generator, extracted from the motion) and
  ``mean_P_thesis`` (eqs 5.18-5.19 read from the pendulum speeds, ``theta_p``/``phi_p``
  only) with their per-axis parts, ``mean_P_pto``, ``mean_P_friction``;
* the energy audit: ``wave_work``, ``hull_losses`` (radiation + viscous), ``joint_losses``,
  ``harvest``, ``delta_energy``, ``energy_residual`` [J] and ``energy_closure`` [-];
  under way (one-Lagrangian models) also ``hull_damping`` and ``speed_work`` [J], the
  dissipative and forward-speed parts of ``hull_losses`` (:mod:`.speed_audit`).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
import xarray as xr

from ..constants import G
from ..errors import IntegrationError
from ..excitation.channels import PIVOT_CHANNELS
from ..excitation.ship import ShipMotionExcitation
from ..excitation.waves import WAVE_FORCE_CHANNELS, RegularWaveForces
from ..numeric.loader import load_model
from .audit import audit
from .integrators import simulate_batch
from .results import _mean, _window, steady_state
from .ship_configs import PENDULUM, SHIP, RunSpec
from .ship_dofs import base_catalogue, locked_dofs, restoring_parameters
from .ship_settings import ShipCampaignSettings
from .speed_audit import speed_audit
from .system import System
from .thesis_pto import thesis_power_factor

__all__ = ["run_block", "spec_system"]

_DEG = {"z_s": False, "phi_s": True, "theta_s": True}


def spec_system(spec: RunSpec, *, energy: bool = True,
                dofs: tuple[str, ...] | None = None) -> System:
    """The :class:`System` of a run spec (wave-force channels, or pivot channels one-way).

    ``dofs``: the settings' DOF set; a six-DOF model's horizontal DOFs outside it are
    locked (:mod:`.ship_dofs`).

    One per (catalogue model, locks, coupling, energy) in a process: a System is
    immutable, and building its CasADi functions (~40 ms) once per frequency block was a
    tenth of a warm ``ship-sweep``; sharing it also shares its compiled-function caches.
    """
    # keyed on the loaded model (load_model's own cache is keyed on the artefact's stamp):
    # a regenerated artefact gets a new System
    model = load_model(spec.catalogue)
    extra = () if dofs is None else locked_dofs(model, dofs)
    return _system(model, (*extra, *spec.locked), bool(spec.one_way), bool(energy))


@functools.lru_cache(maxsize=32)
def _system(model: Any, locked: tuple[str, ...], one_way: bool, energy: bool) -> System:
    # the wave forces of the model's DOFs: F3-F5, or F1-F6 on a six-DOF ship
    channels = PIVOT_CHANNELS if one_way else (
        WAVE_FORCE_CHANNELS if len(model.inputs) == 3 else tuple(model.inputs))
    return System(model, locked=locked, channels=channels, energy=energy)


def _excitations(spec: RunSpec, hydro: Any, s: ShipCampaignSettings,
                 pairs: list[tuple[float, float]]) -> tuple[list[Any], list[dict[str, float]]]:
    excs, params = [], []
    pivot = dict(zip(("x_pp", "y_pp", "z_pp"), s.pivot, strict=True))
    restoring = restoring_parameters(load_model(spec.catalogue), dofs=s.dofs,
                                     restoring=s.restoring, speed=s.speed, ship=s.ship)
    for f, h in pairs:
        if spec.one_way:
            excs.append(ShipMotionExcitation.from_hydrodynamics(
                hydro, frequency_hz=f, heading_deg=h, wave_amplitude=s.wave_amplitude,
                pivot=s.pivot))
            params.append(dict(spec.parameters))
        else:
            e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=f, heading_deg=h,
                                  wave_amplitude=s.wave_amplitude)
            excs.append(e)
            # the catalogue's harvesters at the settings' pivot; a user model's mounts
            # at its own (the pivots are its parameters)
            extra = pivot if base_catalogue(spec.catalogue) in (
                "ship_gimbal_2dof", "ship_full_gimbal", "ship_full_gimbal_6dof") else {}
            params.append({**e.parameters, **extra, **restoring, **spec.parameters})
    return excs, params


def harmonics(t: np.ndarray, y: np.ndarray, omega: float) -> np.ndarray:
    """Complex amplitudes ``Y_j`` of every column ``y[:, j] ~ Re(Y_j e^{i omega t}) + c_j``.

    One least-squares solve with a right-hand side per column (the design matrix is
    shared); ``t`` [s] of shape ``(n,)``, ``y`` of shape ``(n, k)``, ``omega`` [rad/s].
    """
    A = np.column_stack([np.cos(omega * t), -np.sin(omega * t), np.ones_like(t)])
    c, *_ = np.linalg.lstsq(A, y, rcond=None)
    return c[0] + 1j * c[1]


def _ship_measures(sim: Any, spec: RunSpec, hydro: Any, f: float, h: float,
                   s: ShipCampaignSettings) -> dict[str, float]:
    w = 2 * math.pi * f
    k = w * w / G
    if spec.one_way:
        X = s.wave_amplitude * hydro.rao(omega=[w], heading_deg=[h])[0, 0]
    else:
        sel = _window(sim.t, s.window)
        m = sim.system.model
        cols = [m.coordinates.index(q) for q in SHIP]
        # the ship oscillates at the encounter frequency (= w at rest)
        we = w if hydro.speed == 0.0 else hydro.at(w, h).omega_e
        X = harmonics(sim.t[sel], sim.x[sel][:, cols], we)
    out: dict[str, float] = {}
    za = max(s.wave_amplitude, 1e-300)
    for q, x in zip(SHIP, X, strict=True):
        out[f"amp_{q}"] = float(abs(x))
        out[f"phase_{q}"] = float(np.degrees(np.angle(x))) if abs(x) > 0 else 0.0
    out["tf_heave"] = out["amp_z_s"] / za
    out["tf_roll"] = out["amp_phi_s"] / (k * za)
    out["tf_pitch"] = out["amp_theta_s"] / (k * za)
    return out


def _power_measures(sim: Any, spec: RunSpec, s: ShipCampaignSettings) -> dict[str, float]:
    m = sim.system.model
    sel = _window(sim.t, s.window)
    t = sim.t[sel]
    out: dict[str, float] = {}
    if spec.pto_reading in ("", "model"):  # the model's own P_pto/P_elec: steady_state
        return out
    factor = thesis_power_factor(m.parameter_dict(sim.p))
    total = 0.0
    for c in PENDULUM:  # the ship's coordinates carry no generator (campaign.thesis_power
        qd = sim.x[sel, m.n_q + m.coordinates.index(c)]  # would sum them too)
        out[f"mean_P_thesis_{c}"] = _mean(t, factor * qd * qd)
        total += out[f"mean_P_thesis_{c}"]
    out["mean_P_thesis"] = total
    return out


def _audit_measures(sim: Any) -> dict[str, float]:
    a = audit(sim)
    sig = sim.signals()
    t = sim.t

    def work(name: str) -> float:
        if name not in sig:
            return 0.0
        return float(np.trapezoid(np.asarray(sig[name], dtype=float).ravel(), t))

    hull = work("P_hull") if "P_hull" in sig else work("P_radiation")
    wave = work("P_wave") if "P_wave" in sig else a.base_work  # one-way: the pivot's work
    return {"wave_work": wave, "hull_losses": hull, "joint_losses": a.friction,
            "harvest": a.pto, "electrical": a.electrical, "delta_energy": a.delta_energy,
            "energy_residual": a.residual, "energy_closure": a.relative_closure}


def _speed_measures(sim: Any) -> dict[str, float]:
    """Under way: ``hull_damping`` (symmetric damping) and ``speed_work`` (antisymmetric
    added mass and restoring) [J], the two parts of ``hull_losses``
    (:mod:`.speed_audit`)."""

    a = speed_audit(sim)
    return {"hull_damping": a.damping, "speed_work": a.speed_work}


UNITS = {"amp_z_s": "m", "amp_phi_s": "rad", "amp_theta_s": "rad", "tf_heave": "m/m",
         "tf_roll": "-", "tf_pitch": "-", "energy_closure": "-", "accuracy_estimate": "-"}


def _unit(name: str) -> str:
    if name in UNITS:
        return UNITS[name]
    if name.startswith("phase_"):
        return "deg"
    if name.startswith("mean_P"):
        return "W"
    linear = any(q in name for q in ("x_s", "y_s", "z_s"))  # surge, sway, heave
    if name.endswith("_dot"):
        return "m/s" if linear else "rad/s"
    if name.startswith(("rms_", "peak_", "avg_peak_")):
        return "m" if linear else "rad"
    if name in ("wave_work", "hull_losses", "joint_losses", "harvest", "electrical",
                "delta_energy", "energy_residual", "hull_damping", "speed_work"):
        return "J"
    return ""


def _simulate(system: System, excs: list[Any], P: np.ndarray, s: ShipCampaignSettings,
              audited: bool, unfolded: tuple[str, ...] = (), block: int | None = None
              ) -> list[Any]:
    """One batched call; if a run diverges, every run alone (``None`` for the diverged).

    ``block``: runs per block (a frequency's headings), each block's numbers as its own
    call's bit for bit (:func:`~.integrators.simulate_batch`); if a run diverges, every
    block on its own as above.

    ``unfolded``: the per-frequency (hydrodynamic) parameters, inputs of the compiled
    code, so one kernel serves every frequency of a configuration (bit-identical to
    folding them: the same IEEE operations on the same values, checked on the whole
    default grid of both two-way models).

    A model without an energy theorem (``ship_gimbal_2dof``, the one-way runs: the audit
    cannot judge the integration) has its most vigorous run of the block step-doubled
    (:func:`.trust.measure_error`), an energy-consistent one is judged by its audit.
    """
    kw = {"duration": s.duration, "dt": s.dt, "substeps": s.substeps,
          "accuracy_sample": 0 if audited else 1, "accuracy_window": s.window,
          "refine": 0 if audited else s.refine,
          "n_threads": s.n_threads, "compiled": s.compiled, "vectorised": s.vectorised,
          # the configuration's parameters are folded, the hydrodynamic coefficients
          # of each frequency stay inputs: one ~1 s C build per configuration
          "fold_parameters": True, "unfolded": unfolded}
    try:
        return simulate_batch(system, excs, parameters=P, block=block, **kw)
    except IntegrationError:
        if block is not None and block < len(excs):
            return [sim for i in range(0, len(excs), block)
                    for sim in _simulate(system, excs[i:i + block], P[i:i + block], s,
                                         audited, unfolded)]
        out = []
        for e, p in zip(excs, P, strict=True):
            try:
                out.append(simulate_batch(system, [e], parameters=p, **kw)[0])
            except IntegrationError:
                out.append(None)
        return out


def run_block(spec: RunSpec, hydro: Any, s: ShipCampaignSettings,
              frequencies_hz: tuple[float, ...], *, histories: bool = True,
              separate: bool = False) -> Any:
    """Dataset of ``frequencies_hz`` x ``s.headings_deg`` (one batched RK4 call).

    ``separate``: every frequency's numbers are those of its block alone, bit for bit
    (its headings' runs sampled, refined and given vector math as one call of their
    own would), still in one batched call: a sweep's part, whatever its size.
    """
    system = spec_system(spec, dofs=s.dofs)
    pairs = [(f, h) for f in frequencies_hz for h in s.headings_deg]
    excs, params = _excitations(spec, hydro, s, pairs)
    P = np.array([system.parameter_vector(p) for p in params])
    audited = not spec.one_way and system.model.metadata.single_lagrangian
    unfolded = () if spec.one_way else tuple(excs[0].parameters)
    sims = _simulate(system, excs, P, s, audited, unfolded,
                     len(s.headings_deg) if separate else None)
    rows = []
    for (f, h), sim in zip(pairs, sims, strict=True):
        if sim is None:  # diverged: NaN measures, flagged
            rows.append({"diverged": 1.0})
            continue
        mm = steady_state(sim, window=s.window)
        mm = {k: v for k, v in mm.items() if not k.startswith("mean_P_base")}
        mm |= _ship_measures(sim, spec, hydro, f, h, s)
        mm |= _power_measures(sim, spec, s)
        mm |= _audit_measures(sim)
        if audited and hydro.speed != 0.0:  # the forward-speed terms' work, apart
            mm |= _speed_measures(sim)
        est = sim.error_estimate
        mm["accuracy_estimate"] = float(est) if est is not None else math.nan
        rows.append(mm | {"diverged": 0.0})
    keys = list(dict.fromkeys(k for r in rows for k in r))
    nf, nh = len(frequencies_hz), len(s.headings_deg)
    data: dict[str, Any] = {}
    for key in keys:
        arr = np.array([r.get(key, np.nan) for r in rows], dtype=float).reshape(nf, nh)
        data[key] = (("frequency", "heading"), arr, {"units": _unit(key)})
    t = np.arange(int(round(s.duration / s.dt)) + 1) * s.dt
    if histories:
        m = system.model
        for i, name in enumerate(m.states):
            unit = ("m/s" if name in ("x_s_dot", "y_s_dot", "z_s_dot") else
                    "m" if name in ("x_s", "y_s", "z_s") else
                    "rad/s" if name.endswith("_dot") else "rad")
            n_t = len(t)
            x = np.stack([sim.x[:, i] if sim is not None else np.full(n_t, np.nan)
                          for sim in sims]).astype(np.float32)
            data[name] = (("frequency", "heading", "time"), x.reshape(nf, nh, -1),
                          {"units": unit})
    coords = {"frequency": ("frequency", np.array(frequencies_hz), {"units": "Hz"}),
              "heading": ("heading", np.array(s.headings_deg), {"units": "deg"})}
    if histories:
        coords["time"] = ("time", t, {"units": "s"})
    return xr.Dataset(data, coords=coords)
