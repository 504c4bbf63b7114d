"""Analytic RAOs that need no BEM: Froude-Krylov box strips for heave/pitch, Appendix B.2 roll.

This is the default RAO source of the ship-power assessment ("analytic").  It follows the
Chapter 4 assumptions (Section 4.1: slender wall-sided monohull, deep water, Froude-Krylov
hypothesis, small harmonic motions) with closed forms instead of MAXSURF strip theory:

Heave and pitch (uncoupled)
    The hull is replaced by the *equivalent box* of the same length ``L = L_WL``, draft
    ``T`` and displacement, i.e. breadth ``B_e = C_B B_WL`` (as in the closed-form
    approach of Jensen, Mansour & Olsen 2004).  For each strip:

    * Froude-Krylov excitation: incident-wave pressure
      ``p = rho g zeta_a exp(k z) exp(i k (x cos(beta) + y sin(beta)))`` integrated over the
      flat bottom (``z = -T``, ``L x B_e``) and the end walls (``x = -/+ L/2``):
      ``F3 = rho g zeta_a e^{-kT} L B_e j0(k L cos(beta)/2) j0(k B_e sin(beta)/2)``,
      ``F5 = -i rho g zeta_a e^{-kT} B_e (L^2/2) j1(k L cos(beta)/2) j0(k B_e sin(beta)/2)``
      ``- 2 i sin(k L cos(beta)/2) rho g zeta_a B_e j0(k B_e sin(beta)/2)``
      ``x int_{-T}^0 (z - z_G) e^{kz} dz`` (``j0``, ``j1`` spherical Bessel functions), so
      that in long waves the ship follows the wave slope exactly;
    * sectional radiation damping from the 2-D Haskind relation with the same Froude-Krylov
      force, ``b'33 = rho g^2 A^2 / omega^3``, ``A = 2 sin(k B_e/2) e^{-kT}``;
    * sectional added mass of a semicircle of diameter ``B_e``, ``a'33 = rho pi B_e^2/8``;
    * restoring ``c33 = rho g L B_e``, ``c55 = rho g (L^3 B_e/12 + V (T/2 - KG))``;

    and ``a55, b55 = (L^2/12) (a33, b33)`` for the uniform strips.  Diffraction is
    neglected (Froude-Krylov hypothesis), so this is a coarse, screening-level model; use
    ``rao_source="bem"`` (Capytaine) for hull-specific results.

Roll
    Eqs. B.19-B.26 (:func:`gimbalsym.ship.roll.roll_rao`).

Forward speed: the excitation uses the wave number of the wave frequency ``omega`` and the
dynamics the encounter frequency ``omega_e = omega - k U cos(mu)`` (Eq. 3.27); the RAO
container stays indexed by wave frequency.  Only zero speed is used in the thesis.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from ..constants import G
from ..validation import check_array
from .particulars import Ship
from .responses import heading_to_wave_direction, make_raos, unique_directions
from .roll import natural_roll_frequency

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr

#: DOFs produced by :func:`analytic_raos`.
ANALYTIC_DOFS: tuple[str, ...] = ("Heave", "Roll", "Pitch")


def equivalent_box_breadth(ship: Ship) -> float:
    """Breadth ``B_e = V / (L_WL d) = C_B B_WL`` of the displacement-equivalent box [m]."""
    return ship.volume / (ship.length_wl * ship.draft)


def heave_natural_frequency(ship: Ship, *, g: float = G) -> float:
    """Undamped heave natural frequency of the equivalent box [rad/s]."""
    be = equivalent_box_breadth(ship)
    a33 = ship.rho * np.pi * be**2 / 8.0 * ship.length_wl
    c33 = ship.rho * g * ship.length_wl * be
    return float(np.sqrt(c33 / (ship.displacement + a33)))


def _clean(x: np.ndarray) -> np.ndarray:
    """Exact zeros for cos/sin of multiples of 90 deg (1e-16 round-off otherwise)."""
    return np.where(np.abs(x) < 1e-12, 0.0, x)


def _directions(heading_deg: ArrayLike | None, wave_direction: ArrayLike | None) -> np.ndarray:
    if (heading_deg is None) == (wave_direction is None):
        raise ValueError("give exactly one of heading_deg [deg] or wave_direction [rad]")
    if heading_deg is not None:
        beta = heading_to_wave_direction(heading_deg)
    else:
        beta = np.asarray(wave_direction, dtype=float)
    return unique_directions(beta)  # distinct directions only (0 and 360 deg coincide)


def analytic_raos(
    ship: Ship,
    *,
    omega: ArrayLike,
    heading_deg: ArrayLike | None = None,
    wave_direction: ArrayLike | None = None,
    g: float = G,
) -> xr.DataArray:
    """Heave, roll and pitch RAOs of ``ship`` from closed forms (module docstring).

    Parameters
    ----------
    ship
        The ship (its ``speed`` [m/s] sets the encounter frequency).
    omega
        Wave frequencies [rad/s], 1-D, > 0.
    heading_deg, wave_direction
        Thesis headings ``mu`` [deg] *or* Capytaine directions ``beta`` [rad] (exactly one);
        repeated directions (e.g. 0 and 360 deg) are computed once.
    g
        Gravitational acceleration [m/s^2].

    Returns
    -------
    xarray.DataArray
        RAO container (dims ``omega, wave_direction, radiating_dof``; Heave m/m, Roll and
        Pitch rad/m), ``attrs["source"] = "analytic"``.
    """
    w = check_array("omega", np.ravel(omega), "rad/s", lower=0.0, lower_inclusive=False)
    beta = _directions(heading_deg, wave_direction)
    rho, length, d = ship.rho, ship.length_wl, ship.draft
    be = equivalent_box_breadth(ship)

    k = (w**2 / g)[:, None]  # deep water, (omega, 1)
    cb, sb = _clean(np.cos(beta))[None, :], _clean(np.sin(beta))[None, :]
    # encounter frequency (Eq. 3.27; thesis heading cos(mu) = cos(beta))
    we = np.abs(w[:, None] - k * ship.speed * cb)
    we = np.where(we > 1e-12, we, 1e-12)

    # --- excitation (Froude-Krylov), per unit wave amplitude
    att = np.exp(-k * d)
    tr = special.spherical_jn(0, k * be * sb / 2.0)  # transverse interference
    half_phase = k * length * cb / 2.0
    # bottom pressure: heave force and its pitch moment -x F_z
    f3 = rho * g * att * length * be * special.spherical_jn(0, half_phase) * tr
    f5 = -1j * rho * g * att * be * (length**2 / 2.0) * special.spherical_jn(1, half_phase) * tr
    # end walls: horizontal force on x = -/+ L/2 times its lever (z - z_G), z_G = KG - d
    x = k * d
    series = x**2 / 2 - x**3 / 3 + x**4 / 8 - x**5 / 30
    z_moment = -np.where(x < 1e-3, series, -np.expm1(-x) - x * np.exp(-x)) / k**2  # int z e^kz
    z_area = d * np.where(x < 1e-12, 1.0, -np.expm1(-x) / np.where(x > 0, x, 1.0))  # int e^kz
    lever_int = z_moment - (ship.vcg - d) * z_area
    f5 = f5 - 2j * np.sin(half_phase) * rho * g * be * tr * lever_int

    # --- strip hydrodynamics at the encounter frequency
    ke = we**2 / g
    amp = 2.0 * np.sin(ke * be / 2.0) * np.exp(-ke * d)
    b33 = rho * g**2 * amp**2 / we**3 * length
    a33 = rho * np.pi * be**2 / 8.0 * length
    c33 = rho * g * length * be
    lever = length**2 / 12.0
    c55 = rho * g * (length**3 * be / 12.0 + ship.volume * (d / 2.0 - ship.vcg))
    if c55 <= 0.0:
        raise ValueError(f"equivalent box of {ship.name!r} has no pitch stiffness (c55 <= 0)")

    z3 = -(we**2) * (ship.displacement + a33) - 1j * we * b33 + c33
    z5 = -(we**2) * (ship.iyy + lever * a33) - 1j * we * lever * b33 + c55
    heave = f3 / z3
    pitch = f5 / z5

    # --- roll, Appendix B.2 (B.25 at the encounter frequency, excitation by the wave slope)
    r = we / natural_roll_frequency(ship, g=g)
    roll = 1j * k * sb / (1.0 - r**2 - 2j * ship.roll_damping_ratio * r)

    values = np.stack([heave, roll, pitch], axis=-1)
    return make_raos(
        values,
        omega=w,
        wave_direction=beta,
        dofs=ANALYTIC_DOFS,
        attrs={"source": "analytic", "ship": ship.name, "speed_m_s": ship.speed},
    )
