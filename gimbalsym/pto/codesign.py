"""Co-design of pendulum length, mass and PTO damping for a frequency band (Section 7.3).

The natural frequency of a pendulum is set by its length (eq. D.11,
``omega_n^2 = m g l / I``; for a point mass ``l = g / omega_n^2``, Figure 7.4(a)), and
on board the swing must fit inside the ship: the thesis bounds the pendulum length by
half the ship beam, ``l <= B / 2`` (Figure 7.6).  :func:`codesign` chooses the length
``l_p``, mass ``m_p`` (bounded) and PTO damping of the ``driven_pendulum`` model (or
any one-joint model with ``l_p``, ``m_p``, ``I_p``) maximising the mean harvested power
averaged over several operating points spanning a target frequency band, with the
inertia tied to the design by ``I_p = m_p l_p^2 + I_hub`` (``I_hub``: the prototype's
inertia about its own CG, kept fixed).

:func:`length_to_beam_limit` gives the Figure 7.6 relation: a ship whose waterline
length is a fraction ``r`` of the deep-water wavelength at frequency ``f`` and whose
beam is twice the required pendulum length has ``L/B <= r pi`` (about 3 for ``r = 1``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..constants import G
from ..errors import InputError
from ..numeric.model import NumericModel
from ..validation import check_number, collect
from .limits import Limits
from .problem import PTOProblem
from .result import PTOOptimum
from .scenario import Scenario


def required_length(frequency_hz: float | np.ndarray, *, g: float = G) -> np.ndarray:
    """Point-mass pendulum length ``g / (2 pi f)^2`` [m] for natural frequency ``f`` [Hz]."""
    f = np.asarray(frequency_hz, dtype=float)
    for v in f.ravel():
        check_number("frequency_hz", v, "Hz", lower=0.0, lower_inclusive=False)
    return g / (2 * np.pi * f) ** 2


def length_to_beam_limit(frequency_hz: float | np.ndarray, *, waterline_fraction: float = 1.0,
                         g: float = G) -> np.ndarray:
    """Maximum ship length-to-beam ratio allowing a pendulum of the required length.

    The pendulum length is at most half the beam (Section 7.3), the waterline length
    ``L = r lambda(f)`` with the deep-water wavelength ``lambda = g / (2 pi f^2)``.

    Parameters
    ----------
    frequency_hz
        Target (encounter) frequency [Hz].
    waterline_fraction
        ``r = L_WL / lambda`` [-] (> 0).
    g
        Gravity [m/s^2].
    """
    check_number("waterline_fraction", waterline_fraction, "-", lower=0.0,
                 lower_inclusive=False)
    f = np.asarray(frequency_hz, dtype=float)
    wavelength = g / (2 * np.pi * f**2)
    return waterline_fraction * wavelength / (2 * required_length(f, g=g))


@dataclass(frozen=True)
class CoDesign:
    """Result of :func:`codesign`.

    Attributes
    ----------
    length
        Pendulum length ``l_p`` [m].
    mass
        Pendulum mass ``m_p`` [kg].
    inertia
        Inertia about the pivot ``I_p`` [kg m^2].
    damping
        PTO damping [N m s/rad].
    natural_frequency_hz
        Small-angle natural frequency of the design [Hz].
    power
        Band-averaged mean PTO power [W].
    band_powers
        Mean power at each band frequency [W].
    band_hz
        The band frequencies [Hz].
    max_length
        Length bound (half the beam) [m].
    optimum
        The underlying :class:`~gimbalsym.pto.optimise.PTOOptimum`.
    """

    length: float
    mass: float
    inertia: float
    damping: float
    natural_frequency_hz: float
    power: float
    band_powers: tuple[float, ...]
    band_hz: tuple[float, ...]
    max_length: float
    optimum: PTOOptimum

    @property
    def length_active(self) -> bool:
        """The half-beam length bound is active."""
        return self.length >= self.max_length * (1 - 1e-4)


def codesign(
    model: NumericModel,
    *,
    band_hz: Sequence[float],
    amplitude: float,
    beam: float,
    mass_bounds: tuple[float, float] = (0.5, 2.5),
    min_length: float = 0.05,
    parameters: Mapping[str, float] | None = None,
    limits: Limits | None = None,
    n_intervals: int = 30,
    initial: Mapping[str, float] | None = None,
) -> CoDesign:
    """Length, mass and PTO damping maximising the band-averaged mean power.

    Parameters
    ----------
    model
        One-joint model with parameters ``l_p``, ``m_p``, ``I_p``, ``c_pto_theta_p``
        (``driven_pendulum``).
    band_hz
        Frequencies [Hz] of the target band, equally weighted.
    amplitude
        Base displacement amplitude ``X_o`` [m] at every band frequency.
    beam
        Ship beam ``B`` [m]; the length is bounded by ``B / 2``.
    mass_bounds
        ``(lower, upper)`` pendulum mass [kg].
    min_length
        Lower length bound [m].
    parameters
        Fixed parameter overrides.
    limits
        Swing-angle / generator limits (``None``: :func:`~.limits.resolve_limits`).
    n_intervals
        Collocation intervals per period.
    initial
        Initial design (``l_p``, ``m_p``, ``c_pto_theta_p``).
    """
    need = ("l_p", "m_p", "I_p", "c_pto_theta_p")
    miss = [n for n in need if n not in model.parameters]
    if miss:
        raise InputError(f"codesign needs a model with parameters {need}; {model.name!r} "
                         f"lacks {miss}")
    with collect() as v:
        beam = v.number("beam", beam, "m", lower=0.0, lower_inclusive=False)
        m_lo, m_hi = (v.number(f"mass_bounds[{i}]", b, "kg", lower=0.0, lower_inclusive=False)
                      for i, b in enumerate(mass_bounds))
        if beam is not None:
            min_length = v.number("min_length", min_length, "m", lower=0.0,
                                  upper=beam / 2, lower_inclusive=False, upper_inclusive=False)
        if m_lo is not None and m_hi is not None and m_lo > m_hi:
            v.fail(f"mass_bounds = ({m_lo:g}, {m_hi:g}) kg: need lower <= upper")
        band = tuple(v.number("band_hz", f, "Hz", lower=0.0, lower_inclusive=False)
                     for f in band_hz)
        if not band:
            v.fail("band_hz must name at least one frequency [Hz]")
    lmax = beam / 2
    d = model.parameter_dict(model.parameter_vector(dict(parameters or {})))
    i_hub = d["I_p"] - d["m_p"] * d["l_p"] ** 2
    if i_hub < 0:
        raise InputError(f"I_p < m_p l_p^2 in the base parameters (I_hub = {i_hub:.3g})")

    def derived(pd):
        return {"I_p": pd["m_p"] * pd["l_p"] ** 2 + i_hub}

    prob = PTOProblem(model, parameters=parameters, pto="linear", limits=limits,
                      n_intervals=n_intervals, n_scenarios=len(band),
                      extra_design={"l_p": (min_length, lmax), "m_p": (m_lo, m_hi)},
                      derived=derived)
    fc = float(np.mean(band))
    init = {"l_p": float(np.clip(required_length(fc), min_length, lmax)),
            "m_p": 0.5 * (m_lo + m_hi), "c_pto_theta_p": 0.1} | dict(initial or {})
    res = prob.solve([Scenario(frequency_hz=f, amplitude=amplitude) for f in band],
                     initial=init)
    pd = model.parameter_dict(np.array(res.parameters))
    wn = math.sqrt(pd["m_p"] * pd["g"] * pd["l_p"] / (pd["I_p"] + pd["J_gen"] * pd["N_gear"] ** 2
                                                          * pd["n_gen_theta_p"]))
    return CoDesign(
        length=pd["l_p"], mass=pd["m_p"], inertia=pd["I_p"], damping=pd["c_pto_theta_p"],
        natural_frequency_hz=wn / (2 * math.pi), power=res.power,
        band_powers=tuple(mp["objective"] for mp in res.mean_powers), band_hz=band,
        max_length=lmax, optimum=res,
    )
