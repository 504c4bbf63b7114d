r"""Parametric ship hull matched to waterline length, beam, draft and block coefficient.

Hull form
---------
The wetted hull is a *power-law* generalisation of the Wigley hull.  In the body frame
(x forward, y to port, z up, origin on the calm-water plane at midships on the centreline)
the half-breadth of the hull is

.. math::

    y(x, z) = \frac{B}{2}\left[1 - \left|\frac{2x}{L}\right|^{p}\right]
                         \left[1 - \left|\frac{z}{T}\right|^{q}\right],
    \qquad |x| \le L/2,\ -T \le z \le 0,

with waterline length :math:`L`, waterline beam :math:`B` and draft :math:`T`.  The
exponent :math:`p` shapes the waterline and :math:`q` the sections (:math:`p = q = 2` is the
Wigley hull).  Because the form is a product, the displaced volume factorises exactly,

.. math::

    \nabla = 2\int\!\!\int y\,\mathrm{d}x\,\mathrm{d}z = L B T\,\frac{p}{p+1}\,\frac{q}{q+1},
    \qquad C_B = C_{WP}\,C_M,\quad C_{WP} = C_P = \frac{p}{p+1},\quad C_M = \frac{q}{q+1},

so the exponents follow in closed form from the block coefficient :math:`C_B` and a chosen
midship-section coefficient :math:`C_M` (default :math:`C_M = \sqrt{C_B}`, i.e. :math:`p = q`):

.. math::

    q = \frac{C_M}{1 - C_M}, \qquad p = \frac{C_B/C_M}{1 - C_B/C_M}.

:math:`C_B = 1` (or :math:`C_M = 1`, :math:`C_M = C_B`) gives an infinite exponent: a box
(or a wall-sided / constant-waterline) hull, which is meshed exactly.  The form is
port-starboard *and* fore-aft symmetric, so LCB is at midships; the mesh therefore carries
both reflection symmetries, which Capytaine exploits.

Closed-form hydrostatics of the analytic form (used by the tests):

* waterplane area :math:`A_{WP} = C_{WP} L B`;
* centre of buoyancy :math:`z_B = -T\,(q+1)/(2(q+2))` (below the waterline);
* transverse waterplane inertia :math:`I_T = \tfrac{1}{12} B^3 L\,J_3(p)`,
  :math:`J_3(p) = 1 - \tfrac{3}{p+1} + \tfrac{3}{2p+1} - \tfrac{1}{3p+1}`;
* longitudinal waterplane inertia
  :math:`I_L = \tfrac{1}{4} B L^3\left(\tfrac13 - \tfrac{1}{p+3}\right)`.

The panel mesh is :mod:`gimbalsym.hydro.mesh`; Capytaine conversions are
:mod:`gimbalsym.hydro.adapters`.  Only numpy is needed here.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..validation import check_number, collect

__all__ = ["HULL_FORM_VERSION", "HullForm"]

#: Bumped whenever the geometry or the meshing algorithm changes, so that cached BEM results
#: computed with an older hull are never reused (it is part of the cache key).
HULL_FORM_VERSION = 1


def _exponent(coefficient: float) -> float:
    """Exponent e with e/(e+1) = coefficient (inf for coefficient == 1)."""
    if coefficient >= 1.0:
        return math.inf
    return coefficient / (1.0 - coefficient)


@dataclass(frozen=True, kw_only=True)
class HullForm:
    """Power-law (generalised Wigley) hull matched to L, B, T and C_B.

    See the module docstring for the formula.

    Parameters
    ----------
    length : float
        Waterline length L, m (> 0).
    beam : float
        Waterline beam B, m (> 0).
    draft : float
        Draft T, m (> 0).
    block_coefficient : float
        Block coefficient C_B = volume / (L B T), dimensionless, in (0, 1].
    midship_coefficient : float or None
        Midship-section coefficient C_M, dimensionless, in [C_B, 1].  ``None`` (default) uses
        C_M = sqrt(C_B), i.e. equal waterline and section exponents.

    Raises
    ------
    ValueError
        If a dimension is not finite and positive, C_B is outside (0, 1] or C_M outside
        [C_B, 1].
    """

    length: float
    beam: float
    draft: float
    block_coefficient: float
    midship_coefficient: float | None = None

    def __post_init__(self) -> None:
        with collect() as v:
            for name in ("length", "beam", "draft"):
                object.__setattr__(self, name, v.number(name, getattr(self, name), "m",
                                                        lower=0.0, lower_inclusive=False))
            cb = v.number("block_coefficient", self.block_coefficient, "-", lower=0.0,
                          upper=1.0, lower_inclusive=False)
        object.__setattr__(self, "block_coefficient", cb)
        if self.midship_coefficient is not None:
            cm = check_number("midship_coefficient", self.midship_coefficient, "-", lower=cb,
                              upper=1.0)
            object.__setattr__(self, "midship_coefficient", cm)
        if min(self.waterline_exponent, self.section_exponent) < 1.0:
            warnings.warn(
                f"Hull exponents p={self.waterline_exponent:.3g}, q={self.section_exponent:.3g}"
                " < 1 give a cusped (non-convex) hull form; C_B this low is unusual for a ship.",
                UserWarning,
                stacklevel=3,
            )

    # -- form coefficients -------------------------------------------------------------
    @property
    def section_coefficient(self) -> float:
        """Midship-section coefficient C_M actually used, dimensionless."""
        if self.midship_coefficient is None:
            return math.sqrt(self.block_coefficient)
        return self.midship_coefficient

    @property
    def waterplane_coefficient(self) -> float:
        """Waterplane coefficient C_WP = C_B / C_M (= prismatic coefficient), dimensionless."""
        return min(1.0, self.block_coefficient / self.section_coefficient)

    @property
    def waterline_exponent(self) -> float:
        """Waterline exponent p, dimensionless (inf for a parallel-sided waterline)."""
        return _exponent(self.waterplane_coefficient)

    @property
    def section_exponent(self) -> float:
        """Section exponent q, dimensionless (inf for box-shaped sections)."""
        return _exponent(self.section_coefficient)

    # -- analytic hydrostatics -----------------------------------------------------------
    @property
    def displaced_volume(self) -> float:
        """Displaced volume C_B L B T, m^3."""
        return self.block_coefficient * self.length * self.beam * self.draft

    @property
    def waterplane_area(self) -> float:
        """Waterplane area C_WP L B, m^2."""
        return self.waterplane_coefficient * self.length * self.beam

    @property
    def centre_of_buoyancy_z(self) -> float:
        """Vertical centre of buoyancy z_B, m, relative to the waterline (negative below)."""
        q = self.section_exponent
        factor = 0.5 if math.isinf(q) else (q + 1.0) / (2.0 * (q + 2.0))
        return -self.draft * factor

    @property
    def transverse_metacentric_radius(self) -> float:
        """Transverse metacentric radius BM_T = I_T / volume, m."""
        p = self.waterline_exponent
        j3 = 1.0 - 3.0 / (p + 1.0) + 3.0 / (2.0 * p + 1.0) - 1.0 / (3.0 * p + 1.0)
        i_t = self.beam**3 * self.length * j3 / 12.0
        return i_t / self.displaced_volume

    @property
    def longitudinal_metacentric_radius(self) -> float:
        """Longitudinal metacentric radius BM_L = I_L / volume, m."""
        p = self.waterline_exponent
        i_l = self.beam * self.length**3 * (1.0 / 3.0 - 1.0 / (p + 3.0)) / 4.0
        return i_l / self.displaced_volume

    def transverse_metacentric_height(self, *, vcg: float) -> float:
        """Transverse metacentric height GM_T = KB + BM_T - KG, m.

        Parameters
        ----------
        vcg : float
            Vertical centre of gravity KG above the keel (baseline), m.
        """
        kb = self.draft + self.centre_of_buoyancy_z
        return kb + self.transverse_metacentric_radius - float(vcg)

    def half_breadth(self, x: np.ndarray | float, z: np.ndarray | float) -> np.ndarray:
        """Half-breadth y(x, z) of the analytic form, m.

        Parameters
        ----------
        x : array_like
            Longitudinal position from midships, m (positive forward), |x| <= L/2.
        z : array_like
            Vertical position from the waterline, m (positive up), -T <= z <= 0.

        Returns
        -------
        numpy.ndarray
            Half-breadth, m (0 outside the hull's (x, z) profile).
        """
        u = np.abs(np.asarray(x, dtype=float)) / (0.5 * self.length)
        w = np.abs(np.minimum(np.asarray(z, dtype=float), 0.0)) / self.draft
        return (
            0.5 * self.beam * _shape(u, self.waterline_exponent) * _shape(w, self.section_exponent)
        )


def _shape(u: np.ndarray, e: float) -> np.ndarray:
    """1 - u**e on [0, 1] (the limiting step for e = inf), 0 outside."""
    u = np.asarray(u, dtype=float)
    if math.isinf(e):
        out = np.where(u < 1.0, 1.0, 0.0)
    else:
        out = 1.0 - np.clip(u, 0.0, 1.0) ** e
    return np.where(u <= 1.0, out, 0.0)
