"""Coupled natural frequencies and modes of the ship-coupled models (issue 9, section 4).

The ship rows of ``ship_3dof``, ``ship_gimbal_2dof`` and ``ship_full_gimbal`` carry the
hydrodynamic added mass and radiation damping of *one* frequency.  A mode of the
coupled system is therefore computed at its own frequency by a fixed-point iteration::

    f_k  ->  a(2 pi f_k), b(2 pi f_k) from ShipHydrodynamics.at  ->  linearise  ->  f_k'

with the mode followed from one iterate to the next by its shape (modal assurance
criterion), until ``|f_k' - f_k| < tol_hz``.  Without hydrodynamic data the model's
parameters (the Table 6.1-6.3 defaults) are used as they are.

Each mode is labelled by the one rule of :func:`gimbalsym.numeric.modal.mode_labels`
(also used by ``gimbalsym show`` and :meth:`LinearModel.modes`): the coordinate carrying
most of its kinetic energy ``|Re(conj(v_i) (M_s v)_i)|`` (``M_s`` the symmetric part of
the mass matrix at rest) - a unit-consistent measure, unlike the largest mode-shape
entry, which would call the roll mode of the full model a "phi_p" mode (the pendulum
hangs nearly still in space while the ship rolls under it, so ``phi_p ~ 1.1 phi_s``).
The frequencies are ``|lambda| / 2 pi`` of the damped linearisation (radiation and
viscous damping included): the modal ``omega_n`` of each eigenvalue, not the undamped
``sqrt(eig(M^-1 K))`` (see :class:`~gimbalsym.linear.linearise.Modes`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ConvergenceError, InputError
from ..numeric.modal import energy_fractions
from ..numeric.model import NumericModel
from ..validation import check_choice, check_integer, check_number
from .linearise import LinearModel, linearise

__all__ = ["HARVESTER_MASS_PARAMETERS", "PENDULUM_COORDINATES", "SHIP_COORDINATES",
           "ShipModes", "harvester_mass_sweep", "ship_linearisation", "ship_modes"]

#: Ship coordinates of the coupled models (ship_contract order).
SHIP_COORDINATES: tuple[str, str, str] = ("z_s", "phi_s", "theta_s")
#: Pendulum joint coordinates (relative to the ship).
PENDULUM_COORDINATES: tuple[str, str] = ("theta_p", "phi_p")
#: Mass-like parameters of the moving harvester bodies, per model (scaled together by
#: :func:`harvester_mass_sweep`: the pendulum's own frequencies stay put).
HARVESTER_MASS_PARAMETERS: dict[str, tuple[str, ...]] = {
    "ship_full_gimbal": ("m_pend", "m_outer", "Ixx_pend", "Iyy_pend", "Izz_pend",
                         "Ixy_pend", "Ixz_pend", "Iyz_pend", "Ixx_outer", "Iyy_outer",
                         "Izz_outer", "Ixy_outer", "Ixz_outer", "Iyz_outer"),
    "ship_gimbal_2dof": ("m_theta_p", "m_phi_p", "I_theta_p", "I_phi_p"),
}
CONFIGURATIONS: tuple[str, str] = ("free", "locked")


def _readonly(a: Any, dtype: Any = float) -> np.ndarray:
    arr = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


def _check_ship_model(model: Any) -> NumericModel:
    if not isinstance(model, NumericModel):
        raise InputError(f"model must be a loaded catalogue model, got {type(model).__name__}")
    missing = [c for c in SHIP_COORDINATES if c not in model.coordinates]
    if missing:
        raise InputError(f"model {model.name!r} is not ship-coupled: it lacks the ship "
                         f"coordinates {missing}; valid models have {SHIP_COORDINATES}")
    return model


def _check_hydro(hydrodynamics: Any) -> None:
    from ..hydro.coefficients import ShipHydrodynamics

    if not isinstance(hydrodynamics, ShipHydrodynamics):
        raise InputError(f"hydrodynamics must be a ShipHydrodynamics, got "
                         f"{type(hydrodynamics).__name__}")


def hydro_parameters(hydrodynamics: Any, frequency_hz: float) -> dict[str, float]:
    """``a33 ... c55``, ``m_ship``, ``I44``, ``I55`` of ``hydrodynamics`` at ``frequency_hz``.

    The heading does not enter the radiation coefficients; the first heading is used.

    Raises
    ------
    InputError
        The frequency lies outside the data (the message names the valid range).
    """
    _check_hydro(hydrodynamics)
    p = hydrodynamics.at(2.0 * math.pi * frequency_hz, float(hydrodynamics.heading_deg[0]))
    return {**p.parameters, **p.inertia_parameters}


def ship_linearisation(model: NumericModel, *, configuration: str = "free",
                       parameters: Mapping[str, float] | None = None) -> LinearModel:
    """Linearisation about the floating rest state (Coulomb friction dropped).

    Parameters
    ----------
    model
        ``ship_3dof``, ``ship_gimbal_2dof`` or ``ship_full_gimbal`` (or a user model with
        the ship coordinates).
    configuration
        ``"free"`` (pendulum joints free; for ``ship_3dof`` the bare hull) or ``"locked"``
        (the joints held at rest: the harvester a rigid mass).
    parameters
        Parameter overrides [SI units of the model's parameter specs].
    """
    _check_ship_model(model)
    check_choice("configuration", configuration, CONFIGURATIONS)
    hold = tuple(c for c in PENDULUM_COORDINATES if c in model.coordinates) \
        if configuration == "locked" else ()
    return linearise(model, parameters=dict(parameters or {}), hold=hold)


def _mac(a: np.ndarray, b: np.ndarray) -> float:
    return float(abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real))


@dataclass(frozen=True)
class ShipModes:
    """Coupled modes of a ship-coupled model, each at its own hydrodynamic frequency.

    Attributes
    ----------
    model_name
        Model name.
    configuration
        ``"free"`` or ``"locked"`` (see :func:`ship_linearisation`).
    coordinates
        Free coordinates (rows of ``mode_shapes`` and ``energy_fractions``).
    labels
        Per mode, the coordinate carrying most of its kinetic energy
        (:func:`~gimbalsym.numeric.modal.mode_labels`).
    natural_frequencies_hz
        ``|lambda| / 2 pi`` of the damped linearisation [Hz] (each mode's ``omega_n``;
        the undamped natural frequency only without damping), ascending.
    damped_frequencies_hz
        ``Im(lambda) / 2 pi`` [Hz].
    damping_ratios
        ``-Re(lambda) / |lambda|`` [-].
    mode_shapes
        Complex coordinate shapes (columns; m and rad; largest entry 1).
    energy_fractions
        Kinetic-energy share of each coordinate per mode [-] (columns sum to 1).
    hydro_frequency_hz
        Frequency at which the mode's added mass and damping were taken [Hz] (NaN when
        no hydrodynamic data were given).
    iterations
        Fixed-point iterations per mode (0 without hydrodynamic data).
    """

    model_name: str
    configuration: str
    coordinates: tuple[str, ...]
    labels: tuple[str, ...]
    natural_frequencies_hz: np.ndarray
    damped_frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    mode_shapes: np.ndarray
    energy_fractions: np.ndarray
    hydro_frequency_hz: np.ndarray
    iterations: tuple[int, ...]

    def index(self, label: str) -> int:
        """Index of the (lowest) mode labelled ``label``."""
        if label not in self.labels:
            raise InputError(f"no mode labelled {label!r}; labels are {self.labels}")
        return self.labels.index(label)

    def frequency(self, label: str) -> float:
        """Natural frequency [Hz] of the mode labelled ``label``."""
        return float(self.natural_frequencies_hz[self.index(label)])

    def ratio(self, of: str, to: str, label: str) -> complex:
        """Mode-shape ratio ``v[of] / v[to]`` of mode ``label`` [m/rad or rad/rad]."""
        v = self.mode_shapes[:, self.index(label)]
        return complex(v[self.coordinates.index(of)] / v[self.coordinates.index(to)])

    def as_dict(self) -> dict[str, Any]:
        """JSON-able summary: per mode label, frequency [Hz], damping ratio, energy shares."""
        return {"model": self.model_name, "configuration": self.configuration,
                "modes": [{"label": lab, "freq_hz": float(f), "damping_ratio": float(z),
                           "hydro_freq_hz": None if np.isnan(h) else float(h),
                           "energy_fraction": {c: float(e) for c, e in
                                               zip(self.coordinates, self.energy_fractions[:, k],
                                                   strict=True)}}
                          for k, (lab, f, z, h) in enumerate(zip(
                              self.labels, self.natural_frequencies_hz, self.damping_ratios,
                              self.hydro_frequency_hz, strict=True))]}


def _modal(model: NumericModel, lin: LinearModel):
    m = lin.modes()
    return m, energy_fractions(lin.mass_matrix, np.asarray(m.mode_shapes))


def ship_modes(
    model: NumericModel,
    *,
    hydrodynamics: Any = None,
    configuration: str = "free",
    parameters: Mapping[str, float] | None = None,
    tol_hz: float = 1e-7,
    max_iterations: int = 50,
) -> ShipModes:
    """Coupled natural frequencies and modes, the hydrodynamics at each mode's own frequency.

    Parameters
    ----------
    model
        A ship-coupled model (``ship_3dof``, ``ship_gimbal_2dof``, ``ship_full_gimbal``).
    hydrodynamics
        A :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`: ``a(omega)``,
        ``b(omega)``, ``C`` and ``m_ship, I44, I55`` of the data, iterated to each mode's
        frequency.  ``None``: the model's parameters as they are (one linearisation).
    configuration
        ``"free"`` or ``"locked"`` (pendulum joints held at rest).
    parameters
        Parameter overrides; they win over the hydrodynamic data (an overridden ``a44``
        stays fixed).
    tol_hz
        Convergence tolerance of the fixed point [Hz] (> 0).
    max_iterations
        Iteration limit per mode (>= 1).

    Raises
    ------
    InputError
        Bad arguments, or a mode whose frequency leaves the hydrodynamic data.
    gimbalsym.errors.ConvergenceError
        A mode's fixed point did not converge within ``max_iterations``.
    """
    _check_ship_model(model)
    check_choice("configuration", configuration, CONFIGURATIONS)
    tol = check_number("tol_hz", tol_hz, "Hz", lower=0.0, lower_inclusive=False)
    nmax = check_integer("max_iterations", max_iterations, lower=1)
    over = dict(parameters or {})
    if hydrodynamics is None:
        lin = ship_linearisation(model, configuration=configuration, parameters=over)
        m, e = _modal(model, lin)
        n = len(m.natural_frequencies_hz)
        return _result(model, configuration, lin, [m] * n, [e] * n, list(range(n)),
                       [math.nan] * n, [0] * n)
    _check_hydro(hydrodynamics)

    def at(f_hz: float, label: str) -> tuple[LinearModel, Any, np.ndarray]:
        try:
            hp = hydro_parameters(hydrodynamics, f_hz)
        except InputError as err:
            raise InputError(f"the {label} mode of {model.name!r} at {f_hz:.4g} Hz is outside "
                             f"the hydrodynamic data: {err}") from None
        lin = ship_linearisation(model, configuration=configuration, parameters=hp | over)
        return (lin, *_modal(model, lin))

    # start: every mode with the data at the middle of the frequency grid
    w = np.asarray(hydrodynamics.omega)
    f_mid = float(np.sqrt(w[0] * w[-1])) / (2.0 * math.pi)
    lin0, m0, e0 = at(f_mid, "starting")
    n = len(m0.natural_frequencies_hz)
    mods, fracs, picks, f_used, its = [], [], [], [], []
    lin = lin0
    for k in range(n):
        shape = np.asarray(m0.mode_shapes[:, k])
        f = float(m0.natural_frequencies_hz[k])
        label = m0.dominant[k]
        it = 0
        while True:
            it += 1
            f_at = f
            lin, m, e = at(f_at, label)
            macs = [_mac(shape, np.asarray(m.mode_shapes[:, j])) for j in range(n)]
            j = int(np.argmax(macs))
            f_new = float(m.natural_frequencies_hz[j])
            shape = np.asarray(m.mode_shapes[:, j])
            step, f = abs(f_new - f), f_new
            if step < tol:
                break
            if it >= nmax:
                raise ConvergenceError(
                    f"the {label} mode of {model.name!r}: the added-mass fixed point did not "
                    f"converge in max_iterations = {nmax} (last step {step:.3g} Hz)")
        mods.append(m)
        fracs.append(e)
        picks.append(j)
        f_used.append(f_at)
        its.append(it)
    return _result(model, configuration, lin, mods, fracs, picks, f_used, its)


def _result(model, configuration, lin, mods, fracs, picks, f_used, its) -> ShipModes:
    cols = [np.asarray(m.mode_shapes[:, j]) for m, j in zip(mods, picks, strict=True)]
    e = np.stack([fr[:, j] for fr, j in zip(fracs, picks, strict=True)], axis=1)
    fn = np.array([m.natural_frequencies_hz[j] for m, j in zip(mods, picks, strict=True)])
    fd = np.array([m.damped_frequencies_hz[j] for m, j in zip(mods, picks, strict=True)])
    z = np.array([m.damping_ratios[j] for m, j in zip(mods, picks, strict=True)])
    order = np.argsort(fn, kind="stable")
    coords = lin.coordinates
    dominant = [m.dominant[j] for m, j in zip(mods, picks, strict=True)]
    labels = tuple(dominant[k] for k in order)
    return ShipModes(
        model_name=model.name, configuration=configuration, coordinates=coords, labels=labels,
        natural_frequencies_hz=_readonly(fn[order]), damped_frequencies_hz=_readonly(fd[order]),
        damping_ratios=_readonly(z[order]),
        mode_shapes=_readonly(np.stack(cols, axis=1)[:, order], complex),
        energy_fractions=_readonly(e[:, order]),
        hydro_frequency_hz=_readonly(np.asarray(f_used, dtype=float)[order]),
        iterations=tuple(int(its[k]) for k in order),
    )


def harvester_mass_sweep(
    model: NumericModel,
    *,
    scale: Sequence[float],
    hydrodynamics: Any = None,
    parameters: Mapping[str, float] | None = None,
) -> list[ShipModes]:
    """Coupled modes with the moving harvester's masses and inertias scaled by ``scale``.

    All mass-like parameters of the pendulum bodies (:data:`HARVESTER_MASS_PARAMETERS`)
    are multiplied by the same factor, so the pendulum's own fixed-base frequencies stay
    put and only its coupling to the ship changes.  The ship's measured totals
    (``m_ship``, ``I44``, ``I55``, ``c..``) stay fixed: in ``ship_full_gimbal`` the hull
    is the complete ship minus the moving bodies.

    Parameters
    ----------
    model
        ``ship_gimbal_2dof`` or ``ship_full_gimbal``.
    scale
        Factors [-] (> 0; use e.g. 1e-6 for a nearly massless harvester).
    hydrodynamics, parameters
        As :func:`ship_modes`.
    """
    _check_ship_model(model)
    names = HARVESTER_MASS_PARAMETERS.get(model.name)
    if names is None:
        raise InputError(f"model {model.name!r} has no known harvester parameters; valid "
                         f"models {sorted(HARVESTER_MASS_PARAMETERS)}")
    base = model.parameter_dict(model.parameter_vector(dict(parameters or {})))
    out = []
    for s in scale:
        f = check_number("scale", s, "-", lower=0.0, lower_inclusive=False)
        over = dict(parameters or {}) | {k: base[k] * f for k in names}
        out.append(ship_modes(model, hydrodynamics=hydrodynamics, parameters=over))
    return out
