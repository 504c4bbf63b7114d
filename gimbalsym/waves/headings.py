r"""Heading conventions: the thesis heading ``mu`` and Capytaine's wave direction ``beta``.

The thesis heading ``mu`` [deg] is the angle of the ship's heading measured from the
direction of wave propagation (Section 3.1; Figs. 3.1, 3.6): 0 deg following waves,
90 deg beam waves, 180 deg head waves.  Its wave elevation in the ship frame
(x forward, y to port, z up), Eq. 3.29, is
``zeta = zeta_a sin(omega_e t - k x cos(mu) + k y sin(mu))``, i.e. the waves propagate
along ``(cos mu, -sin mu)``.  Hence

.. math:: \beta = -\mu \pmod{2\pi},\qquad \mu = -\beta \pmod{360^\circ}.

``mu = 90 deg`` is therefore ``beta = 270 deg``: waves travelling towards starboard.  For
the port-starboard symmetric hulls of the thesis the *amplitudes* at ``mu`` and
``-mu`` are equal (only the signs of sway, roll and yaw differ), so every power result
is independent of this choice.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..validation import check_array

__all__ = ["heading_to_wave_direction", "unique_directions", "wave_direction_to_heading"]

TWO_PI = 2.0 * np.pi


def heading_to_wave_direction(heading_deg: ArrayLike) -> NDArray[np.float64]:
    """Thesis heading ``mu`` [deg] -> Capytaine wave direction ``beta = -mu`` in [0, 2 pi) [rad]."""
    mu = check_array("heading_deg", heading_deg, "deg", any_shape=True)
    beta = np.mod(-np.deg2rad(mu), TWO_PI)
    return np.where(np.isclose(beta, TWO_PI, rtol=0.0, atol=1e-12), 0.0, beta)


def wave_direction_to_heading(wave_direction: ArrayLike) -> NDArray[np.float64]:
    """Capytaine wave direction ``beta`` [rad] -> thesis heading ``mu = -beta`` in [0, 360) deg."""
    beta = check_array("wave_direction", wave_direction, "rad", any_shape=True)
    mu = np.mod(-np.rad2deg(beta), 360.0)
    return np.where(np.isclose(mu, 360.0, rtol=0.0, atol=1e-9), 0.0, mu)


def unique_directions(wave_direction: ArrayLike, *, atol: float = 1e-9) -> NDArray[np.float64]:
    """Sorted distinct wave directions in [0, 2 pi) [rad]; 0 and 2 pi coincide (tolerance atol)."""
    beta = np.mod(check_array("wave_direction", np.ravel(wave_direction), "rad"), TWO_PI)
    beta = np.where(np.isclose(beta, TWO_PI, rtol=0.0, atol=atol), 0.0, np.sort(beta))
    beta = np.sort(beta)
    keep = np.concatenate([[True], np.diff(beta) > atol])
    return beta[keep]
