"""Co-design of pendulum length, mass and PTO damping for a frequency band (Section 7.3).

The natural frequency of a pendulum is set by its length (eq. D.11,
``omega_n^2 = m g l / I``; for a point mass ``l = g / omega_n^2``, Figure 7.4(a)), and
on board the swing must fit inside the ship: the thesis bounds the pendulum length by
half the ship beam, ``l <= B / 2`` (Figure 7.6).  :func:`codesign` chooses the length
``l_p``, mass ``m_p`` (bounded) and PTO damping of the ``driven_pendulum`` model (or
any model with a PTO joint whose length, mass and inertia parameters are named by a
:class:`PendulumParameters`) maximising the mean harvested power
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
from ..linear.linearise import linearise
from ..numeric.model import NumericModel
from ..validation import check_number, collect
from .design import default_axes, pto_parameter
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


@dataclass(frozen=True, kw_only=True)
class PendulumParameters:
    """Which model parameters are the pendulum's length, mass and pivot inertia.

    Attributes
    ----------
    length, mass, inertia
        Parameter names of the length [m], mass [kg] and inertia about the pivot
        [kg m^2] (the catalogue's ``l_p``, ``m_p``, ``I_p`` by default).
    joint
        The PTO joint (default: the model's only joint with a PTO damping role).
    """

    length: str = "l_p"
    mass: str = "m_p"
    inertia: str = "I_p"
    joint: str | None = None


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
    design: PendulumParameters = PendulumParameters(),
) -> CoDesign:
    """Length, mass and PTO damping maximising the band-averaged mean power.

    Parameters
    ----------
    model
        A model with a PTO joint (a PTO damping role) and the length, mass and inertia
        parameters named by ``design`` (``driven_pendulum``: ``l_p``, ``m_p``, ``I_p``).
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
        Initial design (length, mass and PTO damping parameter -> value).
    design
        The parameters that are the pendulum's length, mass and inertia, and its PTO joint.
    """
    axes = default_axes(model) if design.joint is None else (design.joint,)
    if len(axes) != 1:
        raise InputError(f"codesign needs one PTO joint; model {model.name!r} has PTO "
                         f"dampings on {axes}: choose one with design=PendulumParameters("
                         f"joint=...)")
    joint = axes[0]
    damping = pto_parameter(model, "damping", joint)
    L, m, inertia = design.length, design.mass, design.inertia
    need = (L, m, inertia)
    miss = [n for n in need if n not in model.parameters]
    if miss:
        raise InputError(f"codesign needs the length, mass and inertia parameters {need}; "
                         f"{model.name!r} lacks {miss} (name them with design=...)")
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
    i_hub = d[inertia] - d[m] * d[L] ** 2
    if i_hub < 0:
        raise InputError(f"{inertia} < {m} {L}^2 in the base parameters (I_hub = {i_hub:.3g})")

    def derived(pd):
        return {inertia: pd[m] * pd[L] ** 2 + i_hub}

    prob = PTOProblem(model, parameters=parameters, pto="linear", limits=limits,
                      n_intervals=n_intervals, n_scenarios=len(band), axes=(joint,),
                      extra_design={L: (min_length, lmax), m: (m_lo, m_hi)},
                      derived=derived)
    fc = float(np.mean(band))
    init = {L: float(np.clip(required_length(fc), min_length, lmax)),
            m: 0.5 * (m_lo + m_hi), damping: 0.1} | dict(initial or {})
    res = prob.solve([Scenario(frequency_hz=f, amplitude=amplitude) for f in band],
                     initial=init)
    pvec = np.array(res.parameters)
    pd = model.parameter_dict(pvec)
    # small-angle natural frequency of the joint (others held): sqrt(K / M), with every
    # inertia the joint carries (e.g. a generator rotor through its gearhead)
    lin = linearise(model, parameters=pvec,
                    hold=tuple(c for c in model.coordinates if c != joint), outputs=())
    wn = math.sqrt(float(lin.stiffness[0, 0]))
    return CoDesign(
        length=pd[L], mass=pd[m], inertia=pd[inertia], damping=pd[damping],
        natural_frequency_hz=wn / (2 * math.pi), power=res.power,
        band_powers=tuple(mp["objective"] for mp in res.mean_powers), band_hz=band,
        max_length=lmax, optimum=res,
    )
