"""Froude scaling laws between geometrically similar ships (thesis Appendix C, Table C.1).

Two ships are compared through the dimension ratio (thesis Eq. 4.12)

.. math:: R = L_{WL,\\mathrm{reference}} / L_{WL,\\mathrm{target}},

so ``R > 1`` makes a smaller ship.  With equal water density and gravity every quantity
scales as ``R**(-e)`` with the exponent ``e`` of :data:`FROUDE_EXPONENTS` (a target
quantity equals the reference quantity times :func:`scale_factor`).

Erratum (see ``docs/errata/ship.md``): Table C.1 prints the linear spectral density
ordinate [m^2/(rad/s)] as scaling with ``1/(R*sqrt(R))``; a length squared (``R**-2``)
times a time (``R**-1/2``) gives ``1/(R**2*sqrt(R))``, which is what is used here.
"""

from __future__ import annotations

from types import MappingProxyType

from ..validation import check_positive

#: Exponent ``e`` with ``target = reference * R**(-e)`` for each quantity of Table C.1.
FROUDE_EXPONENTS = MappingProxyType(
    {
        "mass": 3.0,  # kg
        "length": 1.0,  # m
        "area": 2.0,  # m^2
        "volume": 3.0,  # m^3
        "time": 0.5,  # s
        "velocity": 0.5,  # m/s
        "acceleration": 0.0,  # m/s^2
        "angle": 0.0,  # rad
        "angular_velocity": -0.5,  # rad/s
        "angular_acceleration": -1.0,  # rad/s^2
        "frequency": -0.5,  # rad/s or Hz
        "force": 3.0,  # N
        "moment": 4.0,  # N*m
        "moment_of_inertia": 5.0,  # kg*m^2
        "power": 3.5,  # W = N*m/s
        "linear_spectral_density": 2.5,  # m^2/(rad/s)  (Table C.1 misprints 1.5)
        "angular_spectral_density": 0.5,  # rad^2/(rad/s)
        "dimensionless": 0.0,
    }
)


def scale_factor(quantity: str, ratio: float) -> float:
    """Factor that turns a reference-ship quantity into the scaled-ship one.

    Parameters
    ----------
    quantity
        One of the keys of :data:`FROUDE_EXPONENTS` (e.g. ``"length"``, ``"mass"``).
    ratio
        Dimension ratio ``R`` of Eq. 4.12 [-], ``R > 0``.

    Returns
    -------
    float
        ``R**(-e)`` [-].
    """
    r = check_positive("ratio", ratio)
    try:
        exponent = FROUDE_EXPONENTS[quantity]
    except KeyError:
        known = ", ".join(sorted(FROUDE_EXPONENTS))
        raise ValueError(f"unknown scaling quantity {quantity!r}; known: {known}") from None
    return r ** (-exponent)


def dimension_ratio(*, reference_length: float, target_length: float) -> float:
    """Dimension ratio ``R`` of Eq. 4.12.

    Parameters
    ----------
    reference_length
        Waterline length of the reference ship [m].
    target_length
        Waterline length of the target ship [m].

    Returns
    -------
    float
        ``R = reference_length / target_length`` [-].
    """
    return check_positive("reference_length", reference_length, "m") / check_positive(
        "target_length", target_length, "m"
    )
