r"""Forward-speed terms of strip theory: Salvesen, Tuck & Faltinsen (1970).

STF (Trans. SNAME 78, 250-287, Table 1 and Eqs. 25-30; no transom terms, the hulls here
end in a point) give the global coefficients of a ship at speed ``U`` from the
*zero-speed* strip integrals at the encounter frequency :math:`\omega_e`.  With
:math:`a'_{jk}, b'_{jk}` the sectional zero-speed coefficients, :math:`\xi` the station
(x forward), :math:`A^0_{33} = \int a'_{33}\,d\xi`, the zero-speed couplings
:math:`A^0_{35} = A^0_{53} = -\int \xi a'_{33}\,d\xi`, :math:`A^0_{55} = \int \xi^2
a'_{33}\,d\xi` (``B`` likewise), heave and pitch:

.. math::

    A_{33} &= A^0_{33}, \qquad B_{33} = B^0_{33},\\
    A_{35} &= A^0_{35} - \frac{U}{\omega_e^2} B^0_{33}, \qquad
    B_{35} = B^0_{35} + U A^0_{33},\\
    A_{53} &= A^0_{53} + \frac{U}{\omega_e^2} B^0_{33}, \qquad
    B_{53} = B^0_{53} - U A^0_{33},\\
    A_{55} &= A^0_{55} + \frac{U^2}{\omega_e^2} A^0_{33}, \qquad
    B_{55} = B^0_{55} + \frac{U^2}{\omega_e^2} B^0_{33}.

Sway, roll and yaw (STF Table 1, lateral part; :math:`A^0_{26} = A^0_{62} = +\int \xi
a'_{22}\,d\xi`, :math:`A^0_{46} = \int \xi a'_{42}\,d\xi`, :math:`A^0_{66} = \int \xi^2
a'_{22}\,d\xi`): the same structure with the opposite sign of the linear terms, because
a yaw angle moves a station sideways by :math:`+\xi\eta_6` where a pitch angle moves it
down by :math:`-\xi\eta_5` (the relative velocity :math:`(\partial_t - U\partial_\xi)`
of the section gains :math:`-U\eta_6` instead of :math:`+U\eta_5`):

.. math::

    A_{22} &= A^0_{22}, \quad A_{24} = A^0_{24}, \quad A_{44} = A^0_{44}
    \quad (B \text{ likewise}),\\
    A_{26} &= A^0_{26} + \frac{U}{\omega_e^2} B^0_{22}, \qquad
    B_{26} = B^0_{26} - U A^0_{22},\\
    A_{62} &= A^0_{62} - \frac{U}{\omega_e^2} B^0_{22}, \qquad
    B_{62} = B^0_{62} + U A^0_{22},\\
    A_{46} &= A^0_{46} + \frac{U}{\omega_e^2} B^0_{42}, \qquad
    B_{46} = B^0_{46} - U A^0_{42},\\
    A_{64} &= A^0_{64} - \frac{U}{\omega_e^2} B^0_{24}, \qquad
    B_{64} = B^0_{64} + U A^0_{24},\\
    A_{66} &= A^0_{66} + \frac{U^2}{\omega_e^2} A^0_{22}, \qquad
    B_{66} = B^0_{66} + \frac{U^2}{\omega_e^2} B^0_{22}.

Surge: strip theory gives no surge coefficients (a slender hull's surge force is of
higher order in the slenderness), so ``A11, A13, A15`` and their transposes (and ``B``)
keep their zero-speed values; so do heave-roll and roll-pitch (zero for a port-starboard
symmetric hull).

``A_jk`` is the force in ``j`` due to motion ``k`` (``2`` sway to port, ``3`` heave up,
``4`` roll, ``5`` pitch positive bow-down, ``6`` yaw bow to port: right-handed rotations
about x forward, y to port, z up, as the thesis and Capytaine), the ship moving towards
+x.  The speed terms are odd (couplings) or even (``A55``, ``B55``, ``A66``, ``B66``) in
``U`` and obey the Timman-Newman symmetry :math:`A_{jk}(U) = A_{kj}(-U)`,
:math:`B_{jk}(U) = B_{kj}(-U)` (given symmetric zero-speed data): the coupling speed
terms are antisymmetric, :math:`A_{35} - A_{53} = -2 U B^0_{33}/\omega_e^2`,
:math:`B_{35} - B_{53} = 2 U A^0_{33}`, :math:`A_{26} - A_{62} = +2 U B^0_{22}/\omega_e^2`,
:math:`B_{26} - B_{62} = -2 U A^0_{22}`, :math:`A_{46} - A_{64} = +2 U B^0_{24}/\omega_e^2`,
:math:`B_{46} - B_{64} = -2 U A^0_{24}`.  :func:`stf_increments` gives the terms alone;
they depend only on entries the speed leaves unchanged (``22, 24, 42, 33``), so the
zero-speed data are recovered exactly from data under way (``A0 = A - ΔA(A)``).

Roll: STF's ``A44``, ``B44`` have no speed term without a transom; the viscous roll
damping keeps its zero-speed value (its speed dependence, Ikeda's lift damping, is not
modelled).  Excitation: the Froude-Krylov force does not depend on ``U`` (the incident
pressure on the mean hull); STF's speed term multiplies the diffraction force, which the
analytic source neglects (:mod:`gimbalsym.ship.analytic`), so its excitation is the
zero-speed one.  Restoring: speed-independent (linear STF).

Trusted range: strip theory at speed assumes a slender hull, the high-frequency regime
and a moderate speed; :data:`STF_FROUDE_MAX` is the Froude number up to which this source
is used (:func:`check_froude` refuses more).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..constants import G
from ..errors import InputError
from ..validation import check_array, check_number

__all__ = ["STF_FROUDE_MAX", "check_froude", "froude_number", "stf_coefficients",
           "stf_increments"]

#: Highest Froude number ``U / sqrt(g L_WL)`` of the strip-theory forward-speed source.
STF_FROUDE_MAX = 0.4

_DOFS = ("heave", "roll", "pitch")  # the default matrix order (hydro.dof_sets.DOFS)


def froude_number(*, speed: float, length: float, g: float = G) -> float:
    """Froude number ``U / sqrt(g L)`` [-] of ``speed`` [m/s] on length ``length`` [m]."""
    u = check_number("speed", speed, "m/s", lower=0.0)
    L = check_number("length", length, "m", lower=0.0, lower_inclusive=False)
    return u / math.sqrt(check_number("g", g, "m/s^2", lower=0.0, lower_inclusive=False) * L)


def check_froude(*, speed: float, length: float, limit: float, source: str,
                 g: float = G) -> float:
    """The Froude number of ``speed`` [m/s], or an InputError above ``limit``."""
    fn = froude_number(speed=speed, length=length, g=g)
    if fn > limit:
        raise InputError(f"Froude number Fn = {fn:.4g} (speed = {speed:g} m/s, L_WL = "
                         f"{length:g} m) is out of range for the {source} source; valid "
                         f"range [0, {limit:g}] (speed <= {limit * math.sqrt(g * length):.4g}"
                         " m/s)")
    return fn


def stf_increments(added_mass: ArrayLike, damping: ArrayLike, *, omega_e: ArrayLike,
                   speed: float, dofs: Sequence[str] = _DOFS
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The speed terms ``(ΔA, ΔB)`` alone (module docstring), same shape as the data.

    Parameters
    ----------
    added_mass, damping
        ``(n, k, k)`` matrices in ``dofs`` at ``omega_e`` (rows force, columns motion) [SI];
        only the entries ``22, 24, 42, 33`` are read, which the speed does not change, so
        the data may be at rest or under way.
    omega_e
        Encounter frequencies [rad/s], ``(n,)``, > 0.
    speed
        Ship speed ``U`` [m/s]; any sign (negative: the Timman-Newman mirror).
    dofs
        The DOFs of the matrices, in matrix order (default heave, roll, pitch); the
        pitch terms need heave and pitch, the yaw terms sway and yaw (roll-yaw: roll too).
    """
    A0 = np.asarray(added_mass, dtype=float)
    B0 = np.asarray(damping, dtype=float)
    we = check_array("omega_e", omega_e, "rad/s", lower=0.0, lower_inclusive=False)
    d = tuple(dofs)
    k = len(d)
    if A0.shape != (we.size, k, k) or B0.shape != A0.shape:
        raise InputError(f"added_mass and damping must have shape {(we.size, k, k)} (dofs "
                         f"{d!r}), got {A0.shape} and {B0.shape}")
    u = check_number("speed", speed, "m/s")
    dA, dB = np.zeros_like(A0), np.zeros_like(B0)
    r = u / we**2
    # (source s, angle p, sign): pitch sees the heave strips with +U, yaw the sway ones
    # with -U (module docstring); roll couples to yaw through the sway strips (a24)
    for s, p, sign, extra in (("heave", "pitch", 1.0, ()), ("sway", "yaw", -1.0, ("roll",))):
        if p not in d:
            continue
        if s not in d and u != 0.0:
            raise InputError(f"dofs = {d!r} at speed = {u:g} m/s: the {p} speed terms need "
                             f"the {s} coefficients (STF); include {s!r} in the DOF set")
        if s not in d:
            continue
        i, j = d.index(s), d.index(p)
        for m in (s, *(x for x in extra if x in d)):
            n = d.index(m)
            # force in m due to the angle p (A_mp); the angle's moment due to m (A_pm)
            dA[:, n, j] -= sign * r * B0[:, n, i]
            dB[:, n, j] += sign * u * A0[:, n, i]
            dA[:, j, n] += sign * r * B0[:, i, n]
            dB[:, j, n] -= sign * u * A0[:, i, n]
        dA[:, j, j] += u * r * A0[:, i, i]
        dB[:, j, j] += u * r * B0[:, i, i]
    return dA, dB


def stf_coefficients(added_mass: ArrayLike, damping: ArrayLike, *, omega_e: ArrayLike,
                     speed: float, dofs: Sequence[str] = _DOFS
                     ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Coefficients at speed ``U`` from the zero-speed ones (module docstring).

    Parameters
    ----------
    added_mass, damping
        Zero-speed ``(n, k, k)`` matrices in ``dofs`` at ``omega_e`` [kg, kg*m, kg*m^2]
        and [kg/s, kg*m/s, kg*m^2/s] (rows force, columns motion).
    omega_e
        Encounter frequencies [rad/s], ``(n,)``, > 0.
    speed
        Ship speed ``U`` [m/s]; any sign (negative: the Timman-Newman mirror).
    dofs
        The DOFs of the matrices (default heave, roll, pitch; any subset of surge ... yaw
        in matrix order).

    Returns
    -------
    tuple of numpy.ndarray
        ``(A(U), B(U))``, new arrays; ``U = 0`` returns copies of the inputs.
    """
    A = np.array(added_mass, dtype=float)
    B = np.array(damping, dtype=float)
    dA, dB = stf_increments(A, B, omega_e=omega_e, speed=speed, dofs=dofs)
    if speed == 0.0:
        return A, B
    return A + dA, B + dB
