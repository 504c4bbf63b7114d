"""Linear response of the ship-coupled models to regular waves (issue 9, section 4).

At each wave frequency the model is linearised about the floating rest state with the
hydrodynamic coefficients of that frequency (``ShipHydrodynamics.at``) and written in
second-order form::

    M q'' + D q' + K q = E u,     u = (F3, F4, F5) = Re(zeta_a F e^{i omega t}),

``K = -M dq''/dq``, ``D = -M dq''/dq'``, ``E = M dq''/du`` (``M`` the mass matrix at rest).
The response per metre of wave amplitude is ``Q = Z^{-1} E F`` with the impedance
``Z(omega) = -omega^2 M + i omega D + K`` (thesis phase convention, ``x(t) = Re(zeta_a Q
e^{i omega t})``: for the bare hull ``Q`` is ``ShipHydrodynamics.rao``).  A linear PTO
``c_pto_j`` on joint ``j`` is the damping ``D_jj`` it adds; its mean power is
``P_j = c_j omega^2 |zeta_a Q_j|^2 / 2``.  Because ``c`` enters only ``D``, the PTO
design (:mod:`gimbalsym.pto.ship_pto`) works on one linearisation per frequency.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import InputError
from ..excitation import InputMap
from ..numeric.model import NumericModel
from ..roles import model_roles
from ..validation import check_array, check_number
from .ship_modes import (
    PENDULUM_COORDINATES,
    _check_hydro,
    _check_ship_model,
    hydro_parameters,
    ship_linearisation,
)

__all__ = ["SecondOrderShip", "ShipWaveResponse", "ship_second_order", "wave_response"]

_WAVE_CHANNELS = ("F3", "F4", "F5")


def _readonly(a: Any, dtype: Any = float) -> np.ndarray:
    arr = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class SecondOrderShip:
    """``M q'' + D q' + K q = E u`` of a ship-coupled model at one wave frequency.

    Attributes
    ----------
    model_name
        Model name.
    configuration
        ``"free"`` or ``"locked"``.
    frequency_hz
        The frequency whose hydrodynamic coefficients are in the matrices [Hz].
    coordinates
        Free coordinates (``q``).
    M, D, K
        Mass [kg, kg m, kg m^2], damping [.../s] and stiffness matrices (SI, per coordinate).
    E
        Input matrix onto the wave forces ``(F3, F4, F5)`` [-, 1/m].
    pto_damping
        Joint -> its linear PTO damping ``c_pto`` already in ``D`` [N m s/rad].
    """

    model_name: str
    configuration: str
    frequency_hz: float
    coordinates: tuple[str, ...]
    M: np.ndarray
    D: np.ndarray
    K: np.ndarray
    E: np.ndarray
    pto_damping: Mapping[str, float]

    @property
    def omega(self) -> float:
        """Angular frequency [rad/s]."""
        return 2.0 * math.pi * self.frequency_hz

    @property
    def joints(self) -> tuple[str, ...]:
        """Free pendulum joints."""
        return tuple(c for c in PENDULUM_COORDINATES if c in self.coordinates)

    def impedance(self, extra_damping: Mapping[str, float] | None = None) -> np.ndarray:
        """``Z = -omega^2 M + i omega D + K`` with ``extra_damping`` [N m s/rad] per joint."""
        w = self.omega
        D = np.array(self.D, dtype=float)
        for j, c in (extra_damping or {}).items():
            D[self.coordinates.index(j), self.coordinates.index(j)] += c
        return -(w**2) * self.M + 1j * w * D + self.K

    def response(self, forces: np.ndarray, extra_damping: Mapping[str, float] | None = None
                 ) -> np.ndarray:
        """Coordinate phasors ``Q`` for wave-force phasors ``forces`` (``(..., 3)``)."""
        rhs = np.einsum("ij,...j->...i", self.E, np.asarray(forces, dtype=complex))
        Z = self.impedance(extra_damping)
        return np.linalg.solve(Z, rhs.reshape(-1, rhs.shape[-1]).T).T.reshape(rhs.shape)

    def pto_power(self, Q: np.ndarray, damping: Mapping[str, float] | None = None
                  ) -> dict[str, np.ndarray]:
        """Mean PTO power ``c omega^2 |Q_j|^2 / 2`` per joint [W] (``Q`` in rad)."""
        c = dict(self.pto_damping) if damping is None else dict(damping)
        w2 = self.omega**2
        return {j: 0.5 * c.get(j, 0.0) * w2 * np.abs(Q[..., self.coordinates.index(j)]) ** 2
                for j in self.joints}


def ship_second_order(
    model: NumericModel,
    *,
    hydrodynamics: Any,
    frequency_hz: float,
    configuration: str = "free",
    parameters: Mapping[str, float] | None = None,
) -> SecondOrderShip:
    """Second-order linear model with the hydrodynamic coefficients of ``frequency_hz``.

    Parameters
    ----------
    model
        ``ship_3dof``, ``ship_gimbal_2dof`` or ``ship_full_gimbal``.
    hydrodynamics
        :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (a, b, c and the ship's
        inertia at the frequency).
    frequency_hz
        Wave frequency [Hz] (inside the data).
    configuration
        ``"free"`` or ``"locked"`` (pendulum joints held at rest).
    parameters
        Overrides, applied over the hydrodynamic data (e.g. ``c_pto_phi_p``).
    """
    _check_ship_model(model)
    _check_hydro(hydrodynamics)
    f = check_number("frequency_hz", frequency_hz, "Hz", lower=0.0, lower_inclusive=False)
    values = hydro_parameters(hydrodynamics, f) | dict(parameters or {})
    lin = ship_linearisation(model, configuration=configuration, parameters=values)
    n = lin.n_q
    Mfull = np.asarray(model.mass_matrix(np.asarray(lin.x0), np.asarray(lin.u0),
                                         lin.parameters), dtype=float)
    idx = list(lin.free_index)
    M = Mfull[np.ix_(idx, idx)]
    imap = InputMap(lin.inputs, _WAVE_CHANNELS)
    imap.require_driven(f"model {model.name!r}")
    S = imap.selection()  # inputs x channels
    pd = model.parameter_dict(lin.parameters)
    names = {j.coordinate: j.damping for j in model_roles(model).pto if j.damping is not None}
    pto = {j: float(pd[names[j]]) if j in names else 0.0 for j in PENDULUM_COORDINATES
           if j in lin.coordinates}
    return SecondOrderShip(
        model_name=model.name, configuration=configuration, frequency_hz=f,
        coordinates=lin.coordinates, M=_readonly(M), D=_readonly(-M @ lin.A[n:, n:]),
        K=_readonly(-M @ lin.A[n:, :n]), E=_readonly(M @ lin.B[n:] @ S),
        pto_damping=MappingProxyType(pto))


@dataclass(frozen=True)
class ShipWaveResponse:
    """Linear response to regular waves, per metre of wave amplitude.

    Attributes
    ----------
    model_name, configuration
        Model and ``"free"``/``"locked"``.
    frequency_hz
        Wave frequencies [Hz], shape ``(n_f,)``.
    heading_deg
        Ship headings relative to the waves [deg] (180 = head seas), shape ``(n_h,)``.
    coordinates
        Free coordinates.
    motion
        Complex phasors per metre of wave amplitude [m/m, rad/m], shape ``(n_f, n_h, n_q)``
        (thesis convention: ``x(t) = Re(zeta_a Q e^{i omega t})``, phase relative to the
        wave elevation at the ship's origin).
    pto_power
        Joint -> mean PTO power per square metre of wave amplitude [W/m^2], ``(n_f, n_h)``.
    pto_damping
        Joint -> PTO damping used [N m s/rad].
    """

    model_name: str
    configuration: str
    frequency_hz: np.ndarray
    heading_deg: np.ndarray
    coordinates: tuple[str, ...]
    motion: np.ndarray
    pto_power: Mapping[str, np.ndarray]
    pto_damping: Mapping[str, float]

    def rao(self, coordinate: str) -> np.ndarray:
        """Complex phasor of ``coordinate`` per metre of wave amplitude, ``(n_f, n_h)``."""
        if coordinate not in self.coordinates:
            raise InputError(f"coordinate {coordinate!r} is not free here; free coordinates "
                             f"are {self.coordinates}")
        return self.motion[..., self.coordinates.index(coordinate)]

    def amplitude(self, coordinate: str, wave_amplitude: float) -> np.ndarray:
        """Amplitude of ``coordinate`` [m or rad] for ``wave_amplitude`` [m]."""
        za = check_number("wave_amplitude_m", wave_amplitude, "m", lower=0.0)
        return za * np.abs(self.rao(coordinate))

    def power(self, wave_amplitude: float) -> np.ndarray:
        """Total mean PTO power [W] for ``wave_amplitude`` [m], ``(n_f, n_h)``."""
        za = check_number("wave_amplitude_m", wave_amplitude, "m", lower=0.0)
        total = np.zeros((self.frequency_hz.size, self.heading_deg.size))
        for v in self.pto_power.values():
            total = total + v
        return za**2 * total


def wave_response(
    model: NumericModel,
    *,
    hydrodynamics: Any,
    frequency_hz: Sequence[float] | np.ndarray | float,
    heading_deg: Sequence[float] | np.ndarray | float,
    configuration: str = "free",
    parameters: Mapping[str, float] | None = None,
) -> ShipWaveResponse:
    """Ship RAOs with the harvester, pendulum response and PTO power in regular waves.

    Parameters
    ----------
    model
        ``ship_3dof``, ``ship_gimbal_2dof`` or ``ship_full_gimbal``.
    hydrodynamics
        The ship's :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`.
    frequency_hz
        Wave frequencies [Hz] (inside the data; no extrapolation).
    heading_deg
        Headings [deg] (inside the data).
    configuration
        ``"free"`` or ``"locked"``.
    parameters
        Parameter overrides (e.g. ``c_pto_theta_p``, ``c_pto_phi_p`` [N m s/rad]).
    """
    _check_ship_model(model)
    _check_hydro(hydrodynamics)
    f = check_array("frequency_hz", np.atleast_1d(frequency_hz), "Hz", lower=0.0,
                    lower_inclusive=False).ravel()
    h = check_array("wave_heading_deg", np.atleast_1d(heading_deg), "deg").ravel()
    motion, power, pto = [], {}, {}
    for i, fi in enumerate(f):
        so = ship_second_order(model, hydrodynamics=hydrodynamics, frequency_hz=float(fi),
                               configuration=configuration, parameters=parameters)
        F = np.array([hydrodynamics.at(so.omega, float(hj)).excitation for hj in h])
        Q = so.response(F)
        motion.append(Q)
        for j, p in so.pto_power(Q).items():
            power.setdefault(j, np.zeros((f.size, h.size)))[i] = p
        pto = dict(so.pto_damping)
    return ShipWaveResponse(
        model_name=model.name, configuration=configuration, frequency_hz=_readonly(f),
        heading_deg=_readonly(h), coordinates=so.coordinates,
        motion=_readonly(np.array(motion), complex),
        pto_power=MappingProxyType({k: _readonly(v) for k, v in power.items()}),
        pto_damping=MappingProxyType(pto))
