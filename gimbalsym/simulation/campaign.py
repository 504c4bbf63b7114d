"""The Chapter 5 experiment matrix (Table 5.2): cases A1-A3, B1-B3 over frequency x heading.

=====  =========  =========  =========================
case   theta_p    phi_p      damping
=====  =========  =========  =========================
A1     free       locked     without PTO (Table 5.1)
A2     locked     free       without PTO
A3     free       free       without PTO
B1     free       locked     with PTO units (see the PTO modes)
B2     locked     free       with PTO units
B3     free       free       with PTO units
=====  =========  =========  =========================

"With PTO" uses the with-PTO Table 5.1 values and one of two PTO modes
(:data:`PTO_MODES`, ``CampaignSettings(pto_mode=...)``):

``"connected"`` (default, energy-consistent)
    one generator per axis (``n_gen = 1``) shorted through its 1.84 ohm terminal
    resistance (``R_load = 0``, eqs 5.18-5.19); its back-EMF torque acts on the pendulum
    (a viscous damping ``(k_e N)^2 / (eta R_t) = 0.67 N*m*s/rad`` per axis) and the
    generated power ``mean_P_elec_<q>`` is extracted from the motion.
``"thesis"`` (what the thesis evidently simulated)
    the with-PTO Table 5.1 Coulomb torques only (``n_gen = 0``: the generator torque is
    not fed back) and the generated power computed afterwards from the speed,
    ``mean_P_thesis_<q>`` = mean over the averaging window of
    ``(k_e N qd)^2 / R_t`` (``V = n u / k_n``, ``P = V^2 / R_t``, eqs 5.18-5.19), with
    ``k_e = 60 / (2 pi k_n)`` and ``k_n``, ``N_gear``, ``R_t`` from the model parameters.
    This power is never extracted from the dynamics (see ``docs/comparison.md``,
    "B cases: how the thesis treated the PTO", and ``docs/errata/simulation.md``).

Excitation: ``X_o = 0.01 m``, ``Omega = 0.7 ... 1.3 Hz``,
``mu = 0, 15, ..., 90 deg`` (eqs 5.28-5.31).  The 1-DOF cases run on ``gimbal_2dof``
and ``full_gimbal`` with the other axis locked, or on ``driven_pendulum`` with the
plane's ``m, l, I, tau_c`` (the phi_p plane's excitation ``Y_p`` drives its ``X_p``).

:func:`run_campaign` runs a case one frequency at a time (one batched, compiled RK4
call per frequency), writes each finished frequency atomically to a parts directory,
and resumes from there after an interruption; the final netCDF file is written
atomically and the parts are removed.  The parts are keyed by the settings (including the
PTO mode), case, model and parameters, and a thesis-mode run writes its own file
``<case>_<model>_thesis.nc``: runs of different modes never resume into each other.
"""

from __future__ import annotations

import hashlib
import json
import math
import shutil
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..excitation import HarmonicExcitation
from ..prototype import full_gimbal_parameters, gimbal_2dof_parameters, plane
from .audit import audit
from .integrators import DEFAULT_SUBSTEPS, THESIS_STEP, check_step, simulate_batch
from .results import STEADY_WINDOW, _mean, _window, load_netcdf, save_netcdf, steady_state
from .system import System, plane_channel_map

FREQUENCIES_HZ: tuple[float, ...] = (0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.3)
"""Table 5.2 excitation frequencies [Hz]."""

HEADINGS_DEG: tuple[float, ...] = (0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0)
"""Table 5.2 heading angles [deg]."""

AMPLITUDE = 0.01
"""Table 5.2 base amplitude ``X_o`` [m]."""

DURATION = 60.0
"""Default simulated time per run [s] (the last 30 s are averaged)."""

MODELS: tuple[str, ...] = ("gimbal_2dof", "full_gimbal", "driven_pendulum")

PTO_MODES: tuple[str, ...] = ("connected", "thesis")
"""PTO modes of the B cases: generators in the dynamics, or the thesis's post-hoc power."""


def check_pto_mode(mode: str) -> str:
    """Validate a PTO mode (``ValueError`` naming the valid modes)."""
    if mode not in PTO_MODES:
        raise ValueError(f"unknown pto_mode {mode!r}; valid modes are {', '.join(PTO_MODES)}")
    return mode


def thesis_power_factor(parameters: Mapping[str, float]) -> float:
    """``(k_e N)^2 / R_t`` [W*s^2/rad^2] of eqs 5.18-5.19 (``P = factor * qd^2``).

    ``V = n u / k_n`` with ``n = 60 qd / (2 pi)`` [rpm] and ``u = N`` gives
    ``V = k_e N qd`` with ``k_e = 60 / (2 pi k_n)``; ``P = V^2 / R_t``.  ``parameters``
    is a model parameter mapping with ``k_n`` [rpm/V], ``N_gear`` [-] and ``R_t`` [ohm].
    """
    k_e = 60.0 / (2.0 * math.pi * float(parameters["k_n"]))
    return (k_e * float(parameters["N_gear"])) ** 2 / float(parameters["R_t"])


def thesis_power(sim, *, window: float = STEADY_WINDOW) -> dict[str, float]:
    """The thesis's post-hoc generated power of a run (eqs 5.18-5.19).

    Returns ``mean_P_thesis_<q>`` per coordinate and the total ``mean_P_thesis`` [W]:
    the mean over the last ``window`` seconds of ``(k_e N qd)^2 / R_t`` computed from the
    simulated speed, with ``k_n``, ``N_gear``, ``R_t`` from the run's parameters.  It is
    *not* an energy flow of the simulated dynamics unless the generator torque is in
    them (``pto_mode="connected"``, where it equals ``mean_P_elec_<q>``).
    """
    m = sim.system.model
    factor = thesis_power_factor(m.parameter_dict(sim.p))
    sel = _window(sim.t, window)
    t = sim.t[sel]
    out: dict[str, float] = {}
    for i, c in enumerate(m.coordinates):
        qd = sim.x[sel, m.n_q + i]
        out[f"mean_P_thesis_{c}"] = _mean(t, factor * qd * qd)
    out["mean_P_thesis"] = float(sum(out[f"mean_P_thesis_{c}"] for c in m.coordinates))
    return out


@dataclass(frozen=True)
class Case:
    """One row of Table 5.2.

    Attributes
    ----------
    name
        ``"A1"`` ... ``"B3"``.
    pto
        With PTO units (with-PTO Table 5.1 values; generators as set by the PTO mode).
    locked
        Locked coordinate (``"phi_p"``, ``"theta_p"``) or ``None`` (coupled).
    """

    name: str
    pto: bool
    locked: str | None

    @property
    def free(self) -> tuple[str, ...]:
        return tuple(c for c in ("theta_p", "phi_p") if c != self.locked)

    @property
    def description(self) -> str:
        dof = "coupled 2-DOF" if self.locked is None else f"1-DOF ({self.free[0]} free)"
        return f"case {self.name}: {dof}, {'with' if self.pto else 'without'} PTO units"


CASES: dict[str, Case] = {
    "A1": Case("A1", False, "phi_p"), "A2": Case("A2", False, "theta_p"),
    "A3": Case("A3", False, None),
    "B1": Case("B1", True, "phi_p"), "B2": Case("B2", True, "theta_p"),
    "B3": Case("B3", True, None),
}


def get_case(name: str) -> Case:
    """Table 5.2 case by name (``ValueError`` naming the valid cases)."""
    key = str(name).upper()
    if key not in CASES:
        raise ValueError(f"unknown case {name!r}; valid cases are {', '.join(CASES)}")
    return CASES[key]


def check_model_name(model: str) -> str:
    if model not in MODELS:
        raise ValueError(f"unknown model {model!r} for the Table 5.2 matrix; valid models are "
                         f"{', '.join(MODELS)}")
    return model


def case_system(case: Case | str, model_name: str, *, energy: bool = True,
                pto_mode: str = "connected") -> tuple[System, dict[str, float]]:
    """The :class:`System` and parameter overrides of a Table 5.2 case on a model.

    ``pto_mode`` (B cases): ``"connected"`` - one generator per axis shorted through its
    terminal resistance (``n_gen = 1``, ``R_load = 0``); ``"thesis"`` - no generator in
    the dynamics (``n_gen = 0``), the with-PTO Coulomb torques only.
    """
    import gimbalsym

    case = get_case(case) if isinstance(case, str) else case
    check_model_name(model_name)
    n_gen = 1.0 if check_pto_mode(pto_mode) == "connected" else 0.0
    model = gimbalsym.load_model(model_name)
    if model_name == "driven_pendulum":
        if case.locked is None:
            raise ValueError(f"driven_pendulum is 1-DOF: it runs the locked cases A1, A2, B1, "
                             f"B2, not {case.name}")
        free = case.free[0]
        d = plane(free, pto=case.pto)
        params = {"m_p": d.mass, "l_p": d.length, "I_p": d.inertia,
                  "tau_c_theta_p": d.coulomb_torque}
        if case.pto:
            params |= {"n_gen_theta_p": n_gen, "R_load_theta_p": 0.0}
        cmap = plane_channel_map("x" if free == "theta_p" else "y")
        return System(model, channel_map=cmap, energy=energy), params
    base = (gimbal_2dof_parameters if model_name == "gimbal_2dof" else full_gimbal_parameters)
    params = dict(base(pto=case.pto))
    if case.pto:
        params |= {"n_gen_theta_p": n_gen, "n_gen_phi_p": n_gen,
                   "R_load_theta_p": 0.0, "R_load_phi_p": 0.0}
    locked = () if case.locked is None else (case.locked,)
    return System(model, locked=locked, energy=energy), params


@dataclass(frozen=True)
class CampaignSettings:
    """Settings of a campaign run (all keyword-only, SI units).

    Attributes
    ----------
    frequencies_hz
        Excitation frequencies [Hz] (> 0).
    headings_deg
        Heading angles [deg].
    amplitude
        Base amplitude ``X_o`` [m] (>= 0).
    duration
        Simulated time per run [s] (>= the averaging window).
    dt
        Output step [s] (at least 10 steps per period).
    substeps
        RK4 steps per output step (1 = the thesis's RK4 at ``dt``).
    window
        Steady-state averaging window [s] (the last 30 s).
    n_threads
        Threads of the batched evaluation.
    pto_mode
        B cases: ``"connected"`` (generators in the dynamics, default) or ``"thesis"``
        (Coulomb friction only, post-hoc power ``mean_P_thesis_<q>``); see
        :data:`PTO_MODES`.
    """

    frequencies_hz: tuple[float, ...] = field(default=FREQUENCIES_HZ, kw_only=True)
    headings_deg: tuple[float, ...] = field(default=HEADINGS_DEG, kw_only=True)
    amplitude: float = field(default=AMPLITUDE, kw_only=True)
    duration: float = field(default=DURATION, kw_only=True)
    dt: float = field(default=THESIS_STEP, kw_only=True)
    substeps: int = field(default=DEFAULT_SUBSTEPS, kw_only=True)
    window: float = field(default=STEADY_WINDOW, kw_only=True)
    n_threads: int = field(default=2, kw_only=True)
    pto_mode: str = field(default="connected", kw_only=True)

    def __post_init__(self) -> None:
        freqs = tuple(float(f) for f in self.frequencies_hz)
        if not freqs:
            raise ValueError("frequencies_hz must not be empty")
        for f in freqs:
            if not (math.isfinite(f) and f > 0):
                raise ValueError(f"frequency {f!r} Hz is out of range; valid range (0, inf) Hz")
        heads = tuple(float(h) for h in self.headings_deg)
        if not heads or not all(math.isfinite(h) for h in heads):
            raise ValueError("headings_deg must be a non-empty list of finite angles [deg]")
        amp = float(self.amplitude)
        if not (math.isfinite(amp) and amp >= 0):
            raise ValueError(f"amplitude = {self.amplitude!r} m is out of range; valid range "
                             f"[0, inf) m")
        dur, win = float(self.duration), float(self.window)
        if not (math.isfinite(win) and win > 0):
            raise ValueError(f"window = {self.window!r} s is out of range; valid range (0, inf) s")
        if not (math.isfinite(dur) and dur >= win):
            raise ValueError(f"duration = {self.duration!r} s is shorter than the {win:g} s "
                             f"averaging window; valid range [{win:g}, inf) s")
        check_step(self.dt, [HarmonicExcitation(amplitude=amp, frequency_hz=f) for f in freqs])
        if int(self.substeps) != self.substeps or self.substeps < 1:
            raise ValueError(f"substeps = {self.substeps!r} is out of range; valid range 1, 2, ...")
        if int(self.n_threads) < 1:
            raise ValueError(f"n_threads = {self.n_threads!r}; valid range 1, 2, ...")
        check_pto_mode(self.pto_mode)
        object.__setattr__(self, "frequencies_hz", freqs)
        object.__setattr__(self, "headings_deg", heads)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "duration", dur)
        object.__setattr__(self, "window", win)
        object.__setattr__(self, "dt", float(self.dt))
        object.__setattr__(self, "substeps", int(self.substeps))
        object.__setattr__(self, "n_threads", int(self.n_threads))

    def as_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}

    def key(self, case: str, model: str, parameters: dict[str, float] | None = None) -> str:
        """Hash identifying finished parts of a run (settings, case, model, parameters)."""
        rec = self.as_dict() | {"case": case, "model": model, "parameters": parameters or {}}
        rec.pop("n_threads")
        if rec["pto_mode"] == "connected":
            rec.pop("pto_mode")  # hashes of parts written before the modes existed stay valid
        return hashlib.sha256(json.dumps(rec, sort_keys=True).encode()).hexdigest()[:12]


_MEASURE_UNITS = {"rms_": "rad", "peak_": "rad", "avg_peak_": "rad", "mean_P": "W"}


def _measure_unit(name: str) -> str:
    if name.endswith("_dot"):
        return "rad/s"
    for k, u in _MEASURE_UNITS.items():
        if name.startswith(k):
            return u
    return ""


def _frequency_block(system: System, params: dict[str, float], case: Case, model_name: str,
                     f_hz: float, s: CampaignSettings) -> Any:
    """Dataset of all headings at one frequency."""
    import xarray as xr

    p = system.parameter_vector(params)
    excs = [HarmonicExcitation(amplitude=s.amplitude, frequency_hz=f_hz, heading_deg=mu)
            for mu in s.headings_deg]
    sims = simulate_batch(system, excs, duration=s.duration, parameters=p, dt=s.dt,
                          substeps=s.substeps, n_threads=s.n_threads)
    measures = [steady_state(sim, window=s.window) for sim in sims]
    if case.pto and s.pto_mode == "thesis":
        measures = [mm | thesis_power(sim, window=s.window) for mm, sim in zip(measures, sims)]
    audits = [audit(sim) for sim in sims]
    m = system.model
    data: dict[str, Any] = {}
    for key in measures[0]:
        data[key] = (("heading",), np.array([mm[key] for mm in measures]),
                     {"units": _measure_unit(key)})
    data["energy_closure"] = (("heading",), np.array([a.relative_closure for a in audits]),
                              {"units": "-", "long_name": "relative energy-audit residual"})
    data["base_work"] = (("heading",), np.array([a.base_work for a in audits]), {"units": "J"})
    for i, name in enumerate(m.states):
        unit = "rad/s" if name.endswith("_dot") else "rad"
        data[name] = (("heading", "time"),
                      np.stack([sim.x[:, i] for sim in sims]).astype(np.float32),
                      {"units": unit})
    ds = xr.Dataset(data, coords={"heading": ("heading", np.array(s.headings_deg),
                                              {"units": "deg"}),
                                  "time": ("time", sims[0].t, {"units": "s"})})
    return ds.expand_dims(frequency=[f_hz])


def _pto_model(case: Case, mode: str) -> str:
    if not case.pto:
        return "no PTO units (without-PTO Table 5.1 values)"
    if mode == "connected":
        return ("with-PTO Table 5.1 values; one generator per axis shorted through R_t "
                "(n_gen = 1, R_load = 0), back-EMF torque in the dynamics; power mean_P_elec")
    return ("with-PTO Table 5.1 Coulomb torques only (n_gen = 0, generator torque not fed "
            "back, as the thesis); power mean_P_thesis = mean (k_e N qd)^2 / R_t computed "
            "from the speed (eqs 5.18-5.19), not extracted from the dynamics")


def result_path(out_dir: str | Path, case: str, model: str, pto_mode: str = "connected"
                ) -> Path:
    """``<out_dir>/<case>_<model>.nc`` (``..._thesis.nc`` for ``pto_mode="thesis"``)."""
    suffix = "" if check_pto_mode(pto_mode) == "connected" else f"_{pto_mode}"
    return Path(out_dir) / f"{get_case(case).name}_{model}{suffix}.nc"


def run_campaign(
    case: Case | str,
    model: str,
    *,
    settings: CampaignSettings | None = None,
    out_dir: str | Path | None = None,
    progress: bool = True,
    on_block: Callable[[float], None] | None = None,
) -> Any:
    """Run one Table 5.2 case on one model over the frequency x heading matrix.

    Parameters
    ----------
    case
        ``"A1"`` ... ``"B3"``.
    model
        ``"gimbal_2dof"``, ``"full_gimbal"`` or ``"driven_pendulum"`` (locked cases only).
    settings
        :class:`CampaignSettings` (default: Table 5.2, 60 s, converged RK4).
    out_dir
        Write :func:`result_path` (``<out_dir>/<case>_<model>.nc``, ``..._thesis.nc`` in
        thesis PTO mode; atomic) and resume from finished frequencies of the same
        settings, PTO mode, case and parameters in ``<out_dir>/.<file stem>.parts/``;
        ``None``: in memory only.
    progress
        Show a tqdm progress bar (one tick per frequency).
    on_block
        Called with each finished frequency [Hz] (tests use it to interrupt).

    Returns
    -------
    xarray.Dataset
        Steady-state measures on ``(frequency, heading)``, energy-audit closure and the
        state time histories (float32) on ``(frequency, heading, time)``.  In thesis PTO
        mode the B cases add ``mean_P_thesis_<q>`` and ``mean_P_thesis`` [W];
        ``attrs["pto_mode"]`` records the mode.
    """
    import xarray as xr

    case = get_case(case) if isinstance(case, str) else case
    check_model_name(model)
    s = settings or CampaignSettings()
    system, params = case_system(case, model, pto_mode=s.pto_mode)
    parts_dir = final = None
    if out_dir is not None:
        final = result_path(out_dir, case.name, model, s.pto_mode)
        parts_dir = final.parent / f".{final.stem}.parts" / s.key(case.name, model, params)
        parts_dir.mkdir(parents=True, exist_ok=True)
    blocks: list[Any] = []
    iterator: Sequence[float] | Any = s.frequencies_hz
    bar = None
    if progress:
        from tqdm.auto import tqdm

        desc = f"{case.name} {model}" + ("" if s.pto_mode == "connected" else f" ({s.pto_mode})")
        bar = tqdm(total=len(s.frequencies_hz), desc=desc, unit="freq")
    try:
        for f_hz in iterator:
            part = None if parts_dir is None else parts_dir / f"f_{f_hz:.6g}.nc"
            if part is not None and part.is_file():
                blocks.append(load_netcdf(part))
            else:
                block = _frequency_block(system, params, case, model, f_hz, s)
                if part is not None:
                    save_netcdf(block, part)
                blocks.append(block)
            if bar is not None:
                bar.update(1)
            if on_block is not None:
                on_block(f_hz)
    finally:
        if bar is not None:
            bar.close()
    ds = xr.concat(blocks, dim="frequency")
    ds["frequency"].attrs["units"] = "Hz"
    ds.attrs.update({
        "case": case.name, "case_description": case.description, "model": model,
        "locked": case.locked or "", "free": ",".join(case.free), "pto": int(case.pto),
        "pto_mode": s.pto_mode, "pto_model": _pto_model(case, s.pto_mode),
        "settings": json.dumps(s.as_dict()), "parameters": json.dumps(params),
        "integrator": f"RK4, output step {s.dt:g} s, internal step {s.dt / s.substeps:g} s",
        "source": "gimbalsym.simulation.campaign (thesis Table 5.2)",
    })
    if final is not None:
        save_netcdf(ds, final)
        shutil.rmtree(final.parent / f".{final.stem}.parts", ignore_errors=True)
    return ds
