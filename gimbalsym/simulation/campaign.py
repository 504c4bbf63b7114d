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
call per frequency) through the one campaign engine of the experiment commands
(:mod:`gimbalsym.runner.campaign_engine`, :func:`campaign_of` describes the case's
campaign): it writes each finished frequency atomically to a parts directory,
and resumes from there after an interruption; the final netCDF file is written
atomically and the parts are removed.  The parts are keyed by everything that determines
them (settings including the PTO mode, case, model content hash, parameters, gimbalsym
and CasADi versions; see :mod:`gimbalsym.runner.store` for the integrity checks, the output lock and
the free-space check), and a thesis-mode run writes its own file
``<case>_<model>_thesis.nc``: runs of different modes never resume into each other.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi
import numpy as np
import xarray as xr

from ..errors import InputError
from ..excitation import HarmonicExcitation
from ..experiment import AMPLITUDE_M, FREQUENCIES_HZ, HEADINGS_DEG
from ..numeric.loader import source_stamp
from ..provenance import __version__
from ..runner import campaign_engine as engine
from ..runner.executor import ExecutorSettings
from ..runner.store import record_key
from ..user_models import portable_reference
from ..validation import collect
from .audit import audit
from .cases import (  # noqa: F401 - part of the campaign interface
    CASES,
    MODELS,
    PTO_MODES,
    USER_CASE,
    Case,
    case_system,
    check_model_name,
    check_pto_mode,
    get_case,
    is_user_model,
    model_label,
    sweep_case,
    user_case,
)
from .integrators import (
    DEFAULT_REFINE,
    DEFAULT_SUBSTEPS,
    THESIS_STEP,
    check_step,
    simulate_batch,
)
from .results import STEADY_WINDOW, steady_state
from .steps import WorkLimits, check_substeps
from .system import System
from .thesis_pto import thesis_power, thesis_power_factor  # noqa: F401 - public here too
from .trust import dataset_summary

AMPLITUDE = AMPLITUDE_M
"""Table 5.2 base amplitude ``X_o`` [m] (:data:`gimbalsym.experiment.AMPLITUDE_M`)."""

DURATION = 60.0
"""Default simulated time per run [s] (the last 30 s are averaged)."""

def _sequence(v, name: str, values) -> tuple:
    """``values`` as a non-empty tuple (a failure recorded in ``v`` otherwise)."""
    if isinstance(values, str | bytes) or not hasattr(values, "__iter__"):
        v.fail(f"{name} must be a non-empty sequence of numbers, got {values!r}")
        return ()
    out = tuple(values)
    if not out:
        v.fail(f"{name} must not be empty")
    return out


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
    accuracy_sample
        Runs per frequency (the most vigorous) whose RK4 error is estimated by step
        doubling (:mod:`.trust`; one batched run of them at twice the sub-steps);
        ``None`` (default): every run - a run near a bifurcation can be far off while the
        most vigorous one is converged (gimbal_2dof A3 at 0.9 Hz: mu = 45 deg 1.2 % off
        at the default step, the most vigorous run 7e-6); ``0`` skips the estimate.
    refine
        Doublings of ``substeps`` allowed at a frequency whose sampled estimate fails
        (the whole frequency re-run, its sampled runs reported at the finer step;
        :func:`~.integrators.simulate_batch`); ``0`` keeps the step as given.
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
    accuracy_sample: int | None = field(default=None, kw_only=True)
    refine: int = field(default=DEFAULT_REFINE, kw_only=True)

    def __post_init__(self) -> None:
        with collect() as v:  # every problem at once, in the validator's format
            freqs = tuple(v.number(f"frequencies_hz[{i}]", f, "Hz", lower=0.0,
                                   lower_inclusive=False)
                          for i, f in enumerate(_sequence(v, "frequencies_hz",
                                                          self.frequencies_hz)))
            heads = tuple(v.number(f"headings_deg[{i}]", h, "deg")
                          for i, h in enumerate(_sequence(v, "headings_deg",
                                                          self.headings_deg)))
            amp = v.number("amplitude", self.amplitude, "m", lower=0.0)
            win = v.number("window", self.window, "s", lower=0.0, lower_inclusive=False)
            dur = v.number("duration", self.duration, "s", lower=0.0, lower_inclusive=False)
            v.number("dt", self.dt, "s", lower=0.0, lower_inclusive=False)
            v.integer("n_threads", self.n_threads, lower=1)
            sample = len(heads) if self.accuracy_sample is None else v.integer(
                "accuracy_sample", self.accuracy_sample, lower=0, upper=max(len(heads), 1))
            v.integer("refine", self.refine, lower=0, upper=10)
            for check, value in ((check_pto_mode, self.pto_mode),
                                 (check_substeps, self.substeps)):
                try:
                    check(value)
                except ValueError as exc:
                    v.fail(str(exc))
        if not dur >= win:
            raise InputError(f"duration = {dur:g} s is shorter than the {win:g} s averaging "
                             f"window; valid range [{win:g}, inf) s")
        check_step(self.dt, [HarmonicExcitation(amplitude=amp, frequency_hz=f) for f in freqs])
        object.__setattr__(self, "frequencies_hz", freqs)
        object.__setattr__(self, "headings_deg", heads)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "duration", dur)
        object.__setattr__(self, "window", win)
        object.__setattr__(self, "dt", float(self.dt))
        object.__setattr__(self, "substeps", int(self.substeps))
        object.__setattr__(self, "accuracy_sample", int(sample))
        object.__setattr__(self, "n_threads", int(self.n_threads))

    def as_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


    def record(self, case: str, model: str, parameters: dict[str, float] | None = None, *,
               model_hash: str = "") -> dict[str, Any]:
        """Everything that determines a run's numbers (the resume key's content).

        Settings (without ``n_threads``, which does not change the numbers), case, model
        name and content hash (:attr:`NumericModel.content_hash`: changes with
        ``gimbalsym regenerate``), parameters and the gimbalsym and CasADi versions.
        """
        rec = self.as_dict() | {"case": case, "model": model, "parameters": parameters or {},
                                "model_sha256": model_hash, "gimbalsym": __version__,
                                "casadi": casadi.__version__, "part_format": PART_FORMAT}
        rec.pop("n_threads")
        return rec

    def key(self, case: str, model: str, parameters: dict[str, float] | None = None, *,
            model_hash: str = "") -> str:
        """Hash of :meth:`record`: identifies the finished parts of a run."""
        return record_key(self.record(case, model, parameters, model_hash=model_hash))


PART_FORMAT = 3
"""Layout version of sweep parts (part of the resume key)."""

PLOT_SUFFIXES: tuple[str, ...] = ("_rms.png", "_power.png", "_history.png")
"""Suffixes of the plot files written beside a result ``<stem>.nc`` by ``gimbalsym sweep``."""


_MEASURE_UNITS = {"rms_": "rad", "peak_": "rad", "avg_peak_": "rad", "mean_P": "W"}


def _measure_unit(name: str) -> str:
    if name.endswith("_dot"):
        return "rad/s"
    for k, u in _MEASURE_UNITS.items():
        if name.startswith(k):
            return u
    return ""


def _frequency_block(system: System, params: dict[str, float], case: Case, model_name: str,
                     f_hz: float, s: CampaignSettings,
                     limits: WorkLimits | None = None) -> Any:
    """Dataset of all headings at one frequency."""
    p = system.parameter_vector(params)
    excs = [HarmonicExcitation(amplitude=s.amplitude, frequency_hz=f_hz, heading_deg=mu)
            for mu in s.headings_deg]
    sims = simulate_batch(system, excs, duration=s.duration, parameters=p, dt=s.dt,
                          substeps=s.substeps, n_threads=s.n_threads,
                          accuracy_sample=s.accuracy_sample, nonfinite="flag",
                          limits=limits, accuracy_window=s.window, refine=s.refine)
    with np.errstate(all="ignore"):  # a diverged run's measures are NaN (missing)
        measures = [steady_state(sim, window=s.window) for sim in sims]
        if case.pto and s.pto_mode == "thesis":
            measures = [mm | thesis_power(sim, window=s.window)
                        for mm, sim in zip(measures, sims)]
        audits = [audit(sim) for sim in sims]
    m = system.model
    data: dict[str, Any] = {}
    for key in measures[0]:
        data[key] = (("heading",), np.array([mm[key] for mm in measures]),
                     {"units": _measure_unit(key)})
    data["energy_closure"] = (("heading",), np.array([a.relative_closure for a in audits]),
                              {"units": "-", "long_name": "relative energy-audit residual"})
    data["base_work"] = (("heading",), np.array([a.base_work for a in audits]), {"units": "J"})
    data["trusted"] = (("heading",), np.array([sim.trusted for sim in sims], dtype=np.int8),
                       {"units": "-", "long_name": "1: the run passed every check of "
                        "gimbalsym.simulation.trust; 0: see failure"})
    data["failure"] = (("heading",), np.array(["; ".join(sim.reasons) for sim in sims],
                                              dtype=object),
                       {"long_name": "why the run cannot be trusted (empty if trusted)"})
    data["substeps_used"] = ((), int(min(sim.settings["substeps"] for sim in sims)), {
        "units": "-", "long_name": "RK4 sub-steps per output step of this frequency's runs "
        "(above the setting where the step adapted; the sampled runs at twice that)"})
    est = [sim.error_estimate for sim in sims if sim.error_estimate is not None]
    data["accuracy_estimate"] = ((), float(max(est)) if est else 0.0, {
        "units": "-", "long_name": f"largest RK4 step-doubling error estimate of the "
        f"{s.accuracy_sample} most vigorous run(s) at this frequency (0: none sampled)"})
    for i, name in enumerate(m.states):
        unit = "rad/s" if name.endswith("_dot") else "rad"
        with np.errstate(over="ignore"):  # only a failed (flagged) run exceeds float32
            hist = np.stack([sim.x[:, i] for sim in sims]).astype(np.float32)
        data[name] = (("heading", "time"), hist, {"units": unit})
    ds = xr.Dataset(data, coords={"heading": ("heading", np.array(s.headings_deg),
                                              {"units": "deg"}),
                                  "time": ("time", sims[0].t, {"units": "s"})})
    return ds.expand_dims(frequency=[f_hz])


def _pto_model(case: Case, mode: str) -> str:
    if case.user:
        return ("the model's own PTO elements (its roles); power mean_P_pto (and mean_P_elec "
                "of its generators)" if case.pto else "no PTO (the model declares none)")
    if not case.pto:
        return "no PTO units (without-PTO Table 5.1 values)"
    if mode == "connected":
        return ("with-PTO Table 5.1 values; one generator per axis shorted through R_t "
                "(n_gen = 1, R_load = 0), back-EMF torque in the dynamics; power mean_P_elec")
    return ("with-PTO Table 5.1 Coulomb torques only (n_gen = 0, generator torque not fed "
            "back, as the thesis); power mean_P_thesis = mean (k_e N qd)^2 / R_t computed "
            "from the speed (eqs 5.18-5.19), not extracted from the dynamics")


def result_path(out_dir: str | Path, case: Case | str, model: str,
                pto_mode: str = "connected") -> Path:
    """``<out_dir>/<case>_<model>.nc`` (``..._thesis.nc`` for ``pto_mode="thesis"``); a
    user model's ``<out_dir>/user_<its name>.nc``."""
    suffix = "" if check_pto_mode(pto_mode) == "connected" else f"_{pto_mode}"
    name = case.name if isinstance(case, Case) else get_case(case).name
    return Path(out_dir) / f"{name}_{model_label(model)}{suffix}.nc"


def part_record(case: Case, model: str, s: CampaignSettings, params: Mapping[str, float],
                system: System) -> dict[str, Any]:
    """The resume key's content of a campaign (:meth:`CampaignSettings.record`), with a
    user model's source hash: the hash of its file (and the files it imports) that its
    artefact is stamped with, so that an edited model file - even an edit that leaves
    the generated code as it was - never resumes from an old run's parts."""
    rec = s.record(case.name, model, dict(params), model_hash=system.model.content_hash)
    if is_user_model(model):
        rec["model_source_sha256"] = source_stamp(model)
        rec["coordinates"] = list(case.coordinates)
    return rec


def run_campaign(
    case: Case | str | None,
    model: str,
    *,
    settings: CampaignSettings | None = None,
    out_dir: str | Path | None = None,
    progress: bool = True,
    on_block: Callable[[float], None] | None = None,
    parameters: Mapping[str, float] | None = None,
    limits: WorkLimits | None = None,
    executor: ExecutorSettings | None = None,
) -> Any:
    """Run one Table 5.2 case on one model over the frequency x heading matrix.

    Parameters
    ----------
    case
        ``"A1"`` ... ``"B3"``; ``None`` (or :data:`~.cases.USER_CASE`) for a user model,
        which is swept as it is defined (:func:`~.cases.user_case`).
    model
        ``"gimbal_2dof"``, ``"full_gimbal"`` or ``"driven_pendulum"`` (locked cases only),
        or a user model reference (``path/to/file.py:FUNCTION``, an entry-point name;
        its artefact must exist).
    settings
        :class:`CampaignSettings` (default: Table 5.2, 60 s, converged RK4).
    out_dir
        Write :func:`result_path` (``<out_dir>/<case>_<model>.nc``, ``..._thesis.nc`` in
        thesis PTO mode; atomic, fsync'ed) and resume from finished frequencies in
        ``<out_dir>/.<file stem>.parts/<key>/``.  The key covers everything that
        determines the numbers (:meth:`CampaignSettings.record`: settings, PTO mode,
        case, model content hash, parameters, gimbalsym and CasADi versions); parts of
        another key, damaged parts (checksum) and unreadable parts are recomputed with
        a one-line :class:`~gimbalsym.errors.SweepPartWarning`.  The result is locked
        while the sweep runs (a second sweep into it raises
        :class:`~gimbalsym.errors.OutputLockedError`); temporaries left by a killed run
        are removed; :class:`~gimbalsym.errors.InsufficientSpaceError` is raised before
        a write the disk cannot take (finished parts are kept).  ``None``: in memory
        only.
    progress
        Show a tqdm progress bar (one tick per frequency).
    on_block
        Called with each finished frequency [Hz] (tests use it to interrupt).
    parameters
        Model-parameter overrides [SI] on top of the case's values (part of the parts key).
    limits
        :class:`~.steps.WorkLimits` of each frequency's batch (default
        :data:`~.steps.DEFAULT_LIMITS`; not part of the parts key: it changes no result).
    executor
        Run the frequencies on a Dask cluster (:mod:`~runner.executor`; default: here).  The
        parts, their keys and the result are the same on every scheduler.

    Returns
    -------
    xarray.Dataset
        Steady-state measures on ``(frequency, heading)``, energy-audit closure and the
        state time histories (float32) on ``(frequency, heading, time)``.  In thesis PTO
        mode the B cases add ``mean_P_thesis_<q>`` and ``mean_P_thesis`` [W];
        ``attrs["pto_mode"]`` records the mode.
    """

    case = case if isinstance(case, Case) else sweep_case(case, model)
    s = settings or CampaignSettings()
    system, params = case_system(case, model, pto_mode=s.pto_mode)
    params = params | dict(parameters or {})
    final = None if out_dir is None else result_path(out_dir, case, model, s.pto_mode)
    return engine.run_campaign(campaign_of(case, model, s, params, system, limits),
                               final=final, progress=progress, on_value=on_block,
                               executor=executor)


def campaign_of(case: Case, model: str, s: CampaignSettings, params: dict[str, float],
                system: System, limits: WorkLimits | None = None) -> engine.Campaign:
    """The :class:`~gimbalsym.runner.campaign_engine.Campaign` of one case on one model:
    a part per frequency, all headings in one batched call (here every part reuses
    ``system`` and its compiled integrator; on a Dask cluster a worker rebuilds it from
    the model's portable reference)."""
    label = f"{case.name} {model_label(model)}" + (
        "" if s.pto_mode == "connected" else f" ({s.pto_mode})")
    return engine.Campaign(
        label=label, axis="frequency", values=s.frequencies_hz,
        whole=(("heading", s.headings_deg),),
        work=lambda g: (_frequency_block, (system, params, case, model, g[0], s, limits)),
        remote_work=lambda g: (_campaign_part, (case, portable_reference(model), g[0], s,
                                                params, limits, system.model.content_hash)),
        assemble=lambda blocks: _merge(blocks, case, model, s, params),
        record=lambda: part_record(case, model, s, params, system),
        beside=PLOT_SUFFIXES)


def _campaign_part(case: Case, model: str, f_hz: float, s: CampaignSettings,
                   params: dict[str, float], limits: WorkLimits | None,
                   model_hash: str = "") -> Any:
    """One frequency's block, rebuilt from picklable arguments (a Dask task).

    ``params`` are the run's full parameters (case values and overrides): the task must
    compute exactly what the parts key says.  ``model`` is a reference the worker loads
    itself (a catalogue name, or a user model's file reference: its artefact beside the
    file, checked against the file as everywhere); ``model_hash`` is the artefact content
    hash the client ran with, so a worker that finds another artefact (the file
    regenerated meanwhile) refuses instead of mixing two models in one result.
    """
    system, _ = case_system(case, model, pto_mode=s.pto_mode)
    if model_hash and system.model.content_hash != model_hash:
        raise InputError(f"model {model!r} changed while the sweep ran (its artefact is "
                         f"not the one the sweep started with); run the sweep again")
    return _frequency_block(system, params, case, model, f_hz, s, limits)


def _merge(blocks: list[Any], case: Case, model: str, s: CampaignSettings,
           params: dict[str, float]) -> Any:
    ds = xr.concat(blocks, dim="frequency")
    ds["frequency"].attrs["units"] = "Hz"
    ds.attrs.update({
        "case": case.name, "case_description": case.description,
        "model": model_label(model), "model_reference": model,
        "locked": case.locked or "", "free": ",".join(case.free), "pto": int(case.pto),
        "pto_mode": s.pto_mode, "pto_model": _pto_model(case, s.pto_mode),
        "settings": json.dumps(s.as_dict()), "parameters": json.dumps(params),
        "integrator": f"RK4, output step {s.dt:g} s, internal step {s.dt / s.substeps:g} s",
        "source": "gimbalsym.simulation.campaign ("
                  + ("a user model" if case.user else "thesis Table 5.2") + ")",
        "n_untrusted": int((ds["trusted"] == 0).sum()),
        "trust_summary": dataset_summary(ds),
    })
    return ds

