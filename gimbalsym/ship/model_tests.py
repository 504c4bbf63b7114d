"""Model-test helpers of thesis Section 6.2: swing tests and roll decay tests.

* Compound-pendulum ("swing") test, Eqs. 6.16-6.19: the model hangs from a pivot at a
  distance ``h`` above its centre of gravity and swings with period ``T``; then

  .. math:: k_{ii} = \\sqrt{\\frac{g h T_{*,ii}^2}{4\\pi^2} - h^2}.

  Erratum: Eq. 6.16 prints the inertia of the swinging rig as ``I = m k_ii^2``; the
  pendulum swings about the pivot, so Eq. 6.18 needs ``I = m (k_ii^2 + h^2)`` (parallel-axis
  theorem), which is what gives Eq. 6.19 and Table 6.2.

* Free-decay test, Eq. 5.23: ``xi = ln(slope)/pi`` where ``slope`` is the ratio of the
  magnitudes of *successive* peaks (half a period apart, alternating sign).  It is the
  small-damping form of the exact ``xi = delta/sqrt(pi^2 + delta^2)``, ``delta = ln(slope)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..constants import G
from ..errors import InputError
from ..validation import check_array, check_number, check_positive


def radius_of_gyration_from_swing(
    *, period: float, pivot_distance: float, g: float = G
) -> float:
    """Radius of gyration about the centre of gravity from a swing test (Eq. 6.19).

    Parameters
    ----------
    period
        Measured swing period ``T_*`` [s].
    pivot_distance
        Distance ``h`` from the centre of gravity to the pivot [m].
    g
        Gravitational acceleration [m/s^2].

    Returns
    -------
    float
        ``k = sqrt(g h T^2 / (4 pi^2) - h^2)`` [m].

    Raises
    ------
    ValueError
        If the period is not longer than that of a point mass at ``h``,
        ``2 pi sqrt(h/g)`` (no real radius of gyration).
    """
    t = check_positive("period", period, "s")
    h = check_positive("pivot_distance", pivot_distance, "m")
    gg = check_positive("g", g, "m/s^2")
    k2 = gg * h * t**2 / (4.0 * np.pi**2) - h**2
    if k2 <= 0.0:
        tmin = 2.0 * np.pi * np.sqrt(h / gg)
        raise InputError(
            f"period = {t:g} s is out of range; valid range ({tmin:.6g}, inf) s for "
            f"pivot_distance = {h:g} m (a point mass swings with 2*pi*sqrt(h/g))"
        )
    return float(np.sqrt(k2))


def swing_period(*, radius_of_gyration: float, pivot_distance: float, g: float = G) -> float:
    """Swing period of the compound-pendulum rig, inverse of Eq. 6.19 [s].

    Parameters
    ----------
    radius_of_gyration
        ``k_ii`` about the centre of gravity [m].
    pivot_distance
        ``h`` [m].
    g
        Gravitational acceleration [m/s^2].
    """
    k = check_positive("radius_of_gyration", radius_of_gyration, "m")
    h = check_positive("pivot_distance", pivot_distance, "m")
    gg = check_positive("g", g, "m/s^2")
    return float(2.0 * np.pi * np.sqrt((k**2 + h**2) / (gg * h)))


def moment_of_inertia_from_swing(
    *, mass: float, period: float, pivot_distance: float, g: float = G
) -> float:
    """Moment of inertia about the centre of gravity ``m k^2`` from a swing test [kg m^2].

    Parameters
    ----------
    mass
        Mass of the swinging model ``m`` [kg].
    period, pivot_distance, g
        As for :func:`radius_of_gyration_from_swing`.
    """
    k = radius_of_gyration_from_swing(period=period, pivot_distance=pivot_distance, g=g)
    return check_positive("mass", mass, "kg") * k**2


def damping_ratio_from_decay(slope: float, *, exact: bool = False) -> float:
    """Non-dimensional damping from the decay slope (Eq. 5.23).

    Parameters
    ----------
    slope
        Ratio ``|x_n| / |x_{n+1}|`` of successive peak magnitudes (half a period apart),
        > 1 for a decaying motion [-].
    exact
        If false (default, as the thesis) ``xi = ln(slope)/pi``; if true the exact
        viscous result ``xi = delta / sqrt(pi^2 + delta^2)`` with ``delta = ln(slope)``.

    Returns
    -------
    float
        Damping ratio ``xi`` [-].
    """
    s = check_number("slope", slope, "-", lower=1.0, lower_inclusive=False)  # decaying
    delta = float(np.log(s))
    if exact:
        return delta / float(np.sqrt(np.pi**2 + delta**2))
    return delta / float(np.pi)


def decay_slope(peaks: ArrayLike) -> float:
    """Average ratio of successive peak magnitudes of a free-decay record [-].

    Parameters
    ----------
    peaks
        Successive extrema of the decay (alternating sign, or their magnitudes) [rad or m],
        at least two, all non-zero.

    Returns
    -------
    float
        Geometric mean of ``|x_n| / |x_{n+1}|`` (the exponential-envelope fit).
    """
    p = np.abs(check_array("peaks", np.ravel(peaks)))
    if p.size < 2:
        raise InputError(f"peaks must hold at least 2 successive extrema, got {p.size}")
    if np.any(p <= 0.0):
        raise InputError("peaks must be non-zero (successive extrema of a decay)")
    return float(np.exp(np.mean(np.log(p[:-1] / p[1:]))))
