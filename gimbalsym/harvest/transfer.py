"""Linear power transfer function of a ship-coupled harvester in regular waves.

The coupled model (``ship_3dof`` + pendulum: ``ship_gimbal_2dof``, ``ship_full_gimbal``)
is linearised about rest at every wave frequency ``omega`` with the hydrodynamic
coefficients of that frequency (:meth:`ShipHydrodynamics.at`: ``a_ij, b_ij, c_ij`` and
the ship's inertia), and driven by the wave-force phasors ``F_j(omega, mu)`` per metre
of wave amplitude (thesis convention ``F_j(t) = zeta_a Re(F_j e^{i omega t})``).  The
period-mean power of a quadratic output (``P_pto = sum c_pto qd^2``) in a regular wave
of amplitude ``zeta_a`` is ``zeta_a^2 P_1(omega, mu)``, with

    P_1 = Re(Z^H H_y Z) / 4,   Z = [X; U],   X = (i omega I - A)^{-1} B U,

``H_y`` the output Hessian of :class:`~gimbalsym.linear.linearise.LinearModel`.  The
linear matrices do not depend on the heading (only ``U`` does), so one linearisation
per frequency serves every heading.  Under way (``hydrodynamics.speed = U > 0``) the ship
oscillates at the encounter frequency ``omega_e(omega, mu)`` (eq. 3.28), so each
(wave frequency, heading) pair is linearised with the coefficients at its ``omega_e`` and
driven at ``omega_e`` by the force ``F(omega, mu)`` of its wave; ``P_1`` stays keyed by the
wave frequency (NaN where ``omega_e`` lies outside the data: that wave's variance is
reported as not counted).  It is the one linear path,
:func:`gimbalsym.linear.frequency_response.frequency_response` with the wave forces
(:class:`~gimbalsym.linear.phasors.WaveForces`) and the coefficients of each frequency
(solved in second-order form, :func:`gimbalsym.linear.second_order.solve`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np
import xarray as xr

from ..errors import InputError
from ..excitation.waves import WAVE_FORCE_CHANNELS
from ..linear.frequency_response import frequency_response
from ..linear.phasors import WaveForces
from ..numeric.loader import load_model
from ..roles import model_roles
from ..ship.catalogue import get_ship
from ..ship.hydrodynamics import from_analytic
from ..simulation.cases import model_label
from ..simulation.ship_configs import ship_model_problem
from ..user_models import is_user_model
from ..validation import check_array, check_number, collect
from ..waves.encounter import encounter_frequency

__all__ = ["DEFAULT_PTO", "SHIP_MODELS", "PowerTransfer", "check_underway_cover",
           "default_hydrodynamics", "harvester_defaults", "model_attrs", "power_transfer",
           "ship_coupled",
           "transfer_block"]

#: Catalogue models driven by the wave forces that carry a harvester.
SHIP_MODELS: tuple[str, ...] = ("ship_gimbal_2dof", "ship_full_gimbal")


#: PTO setting used unless overridden: a linear damper per axis [N*m*s/rad], the
#: back-EMF damping of the Chapter 5 "connected" generator (one unit shorted through
#: R_t, ``(k_e N)^2 / (eta R_t)`` = 0.67 N*m*s/rad); the ship models' own default is 0.
DEFAULT_PTO_DAMPING = 0.67


def default_pto(model: Any) -> dict[str, float]:
    """:data:`DEFAULT_PTO_DAMPING` on every PTO damping of ``model`` (from its roles)."""
    return {j.damping: DEFAULT_PTO_DAMPING for j in model_roles(model).pto
            if j.damping is not None}


#: :func:`default_pto` of the ship models (both have PTOs on ``theta_p`` and ``phi_p``).
DEFAULT_PTO: Mapping[str, float] = MappingProxyType({"c_pto_theta_p": DEFAULT_PTO_DAMPING,
                                                     "c_pto_phi_p": DEFAULT_PTO_DAMPING})


def harvester_defaults(model_name: str) -> dict[str, float]:
    """The harvester setting every harvest of ``model_name`` starts from (its overrides go
    on top): :func:`default_pto` of a catalogue model; nothing for a user model, which
    runs as its author defined it (its own parameter defaults: no thesis-prototype PTO
    setting on a user's hardware unless asked)."""
    return {} if is_user_model(model_name) else default_pto(load_model(model_name))


def model_attrs(model_name: str) -> dict[str, str]:
    """The model attributes of a harvest result: ``model``, the name it is filed and
    titled under (a user model's own name, not its file path:
    :func:`~gimbalsym.simulation.cases.model_label`), and for a user model its reference
    ``model_reference`` (the file a worker or a reader loads it from)."""
    label = model_label(model_name)
    return {"model": label} | ({"model_reference": model_name} if label != model_name else {})


def ship_coupled(model_name: str) -> str:
    """``model_name`` if the ship's wave forces act on it: a catalogue ship model
    (:data:`SHIP_MODELS`) or a user model composed on the catalogue ship
    (:func:`~gimbalsym.simulation.ship_configs.ship_model_problem`).

    Raises
    ------
    InputError
        One line: an unknown name (naming the valid ones), or what a user model lacks
        (a base-driven one: that it is driven through pivot inputs).
    """
    if not is_user_model(model_name):
        if model_name in SHIP_MODELS:
            return model_name
        raise InputError(f"model = {model_name!r} is not valid; choose one of "
                         f"{', '.join(map(repr, SHIP_MODELS))} or a user model "
                         f"path/to/file.py:FUNCTION composed on the catalogue ship")
    m = load_model(model_name)
    problem = ship_model_problem(m)
    if problem is None:
        return model_name
    how = (" (it is driven through pivot inputs, not by the waves: `gimbalsym sea-simulate` "
           "carries it one-way on the bare hull)") if model_roles(m).base else ""
    raise InputError(f"model {m.name!r} ({model_name}) is not a ship-coupled model{how}: it "
                     f"lacks {problem}; a harvest needs the ship's wave forces acting on the "
                     f"harvester: compose it on the catalogue ship (gimbalsym.symbolic."
                     f"compose(catalogue_ship('ship_3dof'), [Mount(...)]), "
                     f"docs/composition.md)")


def default_hydrodynamics(*, omega_min: float = 0.5, omega_max: float = 25.0,
                          n_omega: int = 100) -> Any:
    """Analytic hydrodynamics of ``hms_queen_mary_model`` (all headings, 15 deg steps).

    Parameters
    ----------
    omega_min, omega_max
        Frequency range [rad/s].
    n_omega
        Number of frequencies.
    """

    with collect() as v:
        lo = v.number("omega_min", omega_min, "rad/s", lower=0.0, lower_inclusive=False)
        hi = v.number("omega_max", omega_max, "rad/s", lower=0.0, lower_inclusive=False,
                      upper=1e3)
        n = v.integer("n_omega", n_omega, lower=2, upper=100000)
    if not hi > lo:
        raise InputError(f"omega_max = {hi:g} rad/s must exceed omega_min = {lo:g} rad/s")
    return from_analytic(get_ship("hms_queen_mary_model"), omega=np.linspace(lo, hi, n),
                         heading_deg=np.arange(0.0, 361.0, 15.0))


def _readonly(a: Any) -> np.ndarray:
    arr = np.array(a)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class PowerTransfer:
    """Mean power per square metre of regular-wave amplitude, ``P_1(omega, mu)``.

    Attributes
    ----------
    model_name
        Catalogue model.
    output
        Power output (``"P_pto"``).
    omega
        Wave frequencies [rad/s], shape ``(n_w,)``, increasing.
    heading_deg
        Ship headings relative to the waves [deg] (180 = head seas), shape ``(n_h,)``.
    power
        ``P_1`` [W/m^2], shape ``(n_w, n_h)``; NaN where the encounter frequency of the
        wave lies outside the hydrodynamic data (under way only).
    speed
        Ship speed ``U`` [m/s] (0: at rest).
    """

    model_name: str
    output: str
    omega: np.ndarray
    heading_deg: np.ndarray
    power: np.ndarray
    speed: float = 0.0

    def covered(self) -> np.ndarray:
        """``(n_w, n_h)`` mask of the waves whose encounter frequency the data cover."""
        return np.isfinite(self.power)

    def weights(self) -> np.ndarray:
        """Trapezoidal quadrature weights on :attr:`omega` [rad/s]."""
        w = self.omega
        d = np.diff(w)
        q = np.zeros_like(w)
        q[:-1] += d / 2
        q[1:] += d / 2
        return q

    def expected_power(self, density: np.ndarray) -> np.ndarray:
        """``E[P] = int 2 S(omega) P_1(omega, mu) d omega`` [W] per heading.

        Parameters
        ----------
        density
            One-sided wave spectrum ``S(omega)`` [m^2 s/rad] on :attr:`omega`, shape
            ``(..., n_w)``.

        Returns
        -------
        numpy.ndarray
            Shape ``(..., n_h)``.
        """
        s = np.asarray(density, dtype=float)
        p = self.power if self.speed == 0.0 else np.where(self.covered(), self.power, 0.0)
        return np.einsum("...w,w,wh->...h", 2.0 * s, self.weights(), p)

    def uncovered_variance(self, density: np.ndarray) -> np.ndarray:
        """Variance [m^2] (trapezoidal, on :attr:`omega`) of the waves not covered, per
        heading, shape ``(..., n_h)`` (0 at rest)."""
        s = np.asarray(density, dtype=float)
        return np.einsum("...w,w,wh->...h", s, self.weights(), (~self.covered()).astype(float))


def transfer_block(model_name: str, hydrodynamics: Any, omega: Sequence[float],
                   heading_deg: Sequence[float], parameters: Mapping[str, float],
                   output: str = "P_pto") -> Any:
    """``P_1`` on ``omega x heading`` as an xarray Dataset (one part of a sweep).

    A top-level function of picklable arguments: it runs on Dask workers too.
    """

    model = load_model(model_name)
    if output not in model.outputs:
        raise InputError(f"output = {output!r} is not an output of {model_name}; valid: "
                         f"{', '.join(o for o in model.outputs if o.startswith('P_'))}")
    missing = [c for c in WAVE_FORCE_CHANNELS if c not in model.inputs]
    if missing:
        raise InputError(f"model = {model_name!r} is not driven by the wave forces "
                         f"{WAVE_FORCE_CHANNELS}; valid: {', '.join(SHIP_MODELS)} or a user "
                         f"model composed on the catalogue ship")
    w = np.asarray(omega, dtype=float)
    h = np.asarray(heading_deg, dtype=float)
    if hydrodynamics.speed != 0.0:
        out = _underway_block(model, hydrodynamics, w, h, parameters, output)
    else:
        waves = WaveForces(hydrodynamics)
        # the one linear path; the data's coefficients win over ``parameters`` here
        fr = frequency_response(model, frequency_hz=w / (2.0 * np.pi), heading_deg=h,
                                excitation=waves, outputs=(output,),
                                parameters_at=lambda f: dict(parameters) | waves.parameters_at(f))
        out = np.asarray(fr.mean_power[output])
    return xr.Dataset(
        {"power_transfer": (("omega", "heading"), out,
                            {"units": "W/m^2", "long_name": f"mean {output} per square "
                             "metre of regular-wave amplitude (linear, about rest)"})},
        coords={"omega": ("omega", w, {"units": "rad/s", "long_name": "wave frequency"}),
                "heading": ("heading", h, {"units": "deg"})},
        attrs={"speed_m_s": float(hydrodynamics.speed)})


@dataclass(frozen=True)
class _WaveComponent:
    """The force phasors of one wave, met at its encounter frequency (one frequency and
    heading of :func:`~gimbalsym.linear.frequency_response.frequency_response`)."""

    force: np.ndarray
    channels: tuple[str, ...] = WAVE_FORCE_CHANNELS
    unit: str = "m"

    def phasors(self, frequency_hz: Any, heading_deg: Any) -> np.ndarray:
        return self.force.reshape(1, 1, -1)


def _underway_block(model: Any, hydro: Any, w: np.ndarray, h: np.ndarray,
                    parameters: Mapping[str, float], output: str) -> np.ndarray:
    """``P_1(omega, mu)`` under way: each wave at its own encounter frequency; NaN where
    the data do not cover that frequency (or it is 0: no oscillation, no power)."""
    out = np.full((w.size, h.size), np.nan)
    for j, mu in enumerate(h):
        for i, om in enumerate(w):
            try:
                p = hydro.at(float(om), float(mu))
            except InputError:
                continue  # encounter frequency outside the data: not counted, reported
            if not p.omega_e > 0.0:
                continue
            coeffs = {**p.parameters, **p.inertia_parameters}
            fr = frequency_response(model, frequency_hz=p.omega_e / (2.0 * np.pi),
                                    heading_deg=float(mu), excitation=_WaveComponent(
                                        np.asarray(p.excitation, dtype=complex)),
                                    outputs=(output,),
                                    parameters_at=lambda f, c=coeffs: dict(parameters) | c)
            out[i, j] = float(np.asarray(fr.mean_power[output]).ravel()[0])
    return out


def power_transfer(model_name: str, hydrodynamics: Any, *, omega: Sequence[float] | None = None,
                   heading_deg: Sequence[float] = (180.0,),
                   parameters: Mapping[str, float] | None = None,
                   output: str = "P_pto") -> PowerTransfer:
    """:class:`PowerTransfer` of a ship-coupled model (in this process).

    Parameters
    ----------
    model_name
        ``"ship_gimbal_2dof"``, ``"ship_full_gimbal"`` or a user model composed on the
        catalogue ship (:func:`ship_coupled`).
    hydrodynamics
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (sets the ship's
        ``a, b, c`` coefficients and inertia at each frequency; its ``speed`` is the
        ship's: under way each wave is met at its encounter frequency).
    omega
        Wave frequencies [rad/s] inside the data (default: the data's grid).
    heading_deg
        Headings [deg].
    parameters
        Overrides of the harvester's parameters on top of :func:`harvester_defaults`
        (the ship's come from the data).
    output
        Power output to average.
    """
    w = hydrodynamics.omega if omega is None else omega
    w = check_array("omega", w, "rad/s", lower=0.0, lower_inclusive=False)
    if w.ndim != 1 or w.size < 2 or np.any(np.diff(w) <= 0):
        raise InputError("omega must be an increasing grid of at least 2 frequencies [rad/s]")
    h = check_array("wave_heading_deg", np.atleast_1d(heading_deg), "deg")

    pv = harvester_defaults(model_name) | dict(parameters or {})
    if hydrodynamics.speed != 0.0:
        check_underway_cover(hydrodynamics, w, h.ravel())
    ds = transfer_block(model_name, hydrodynamics, w, h.ravel(), pv, output)
    return from_dataset(ds, model_name, output)


def check_underway_cover(hydro: Any, omega: np.ndarray, heading_deg: np.ndarray
                         ) -> tuple[str, ...]:
    """Before any work under way: the wave frequencies and headings inside the data, and
    at every heading at least one wave met at a covered encounter frequency (else a
    one-line :class:`InputError` naming the heading and the covered range).  Returns the
    names of the ship's coefficients (they come from the data)."""
    w0, w1 = float(hydro.omega[0]), float(hydro.omega[-1])
    h0, h1 = float(hydro.heading_deg[0]), float(hydro.heading_deg[-1])
    for om in (omega[0], omega[-1]):  # the excitation's grid of wave frequencies
        check_number("omega", float(om), "rad/s", lower=w0 - 1e-9 * w1, upper=w1 * (1 + 1e-9))
    for mu in heading_deg:
        check_number("wave_heading_deg", float(mu), "deg", lower=h0 - 1e-9, upper=h1 + 1e-9)
    names: tuple[str, ...] = ()
    for mu in heading_deg:
        for om in omega:
            try:
                names = tuple(hydro.at(float(om), float(mu)).parameters)
                break
            except InputError:
                continue
        else:
            we = encounter_frequency(np.asarray(omega), speed=hydro.speed,
                                     heading_deg=float(mu) % 360.0)
            raise InputError(
                f"heading {float(mu):g} deg at speed {hydro.speed:g} m/s: no wave of "
                f"{float(omega[0]):g}-{float(omega[-1]):g} rad/s is met inside the data "
                f"(encounter frequencies {float(we.min()):.4g}-{float(we.max()):.4g} rad/s; "
                f"valid range [{float(hydro.omega[0]):g}, {float(hydro.omega[-1]):g}] rad/s)")
    return names


def from_dataset(ds: Any, model_name: str, output: str) -> PowerTransfer:
    """A :class:`PowerTransfer` from (merged) :func:`transfer_block` datasets."""
    return PowerTransfer(model_name=model_name, output=output,
                         omega=_readonly(ds["omega"].values),
                         heading_deg=_readonly(ds["heading"].values),
                         power=_readonly(ds["power_transfer"].values),
                         speed=float(ds.attrs.get("speed_m_s", 0.0)))
