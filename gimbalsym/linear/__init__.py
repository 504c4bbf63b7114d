"""Linearisation, frequency response and Floquet stability of the catalogue models.

- :mod:`.linearise` - state-space ``A, B, C, D`` (and output Hessians for the
  quadratic power outputs) about an operating point; modal analysis; the
  cos-coupling of the natural frequencies to a static tilt (thesis eq. 5.17);
- :mod:`.frequency_response` - pendulum angle and mean PTO power per unit base
  acceleration versus frequency and heading, and for a base-motion spectrum;
- :mod:`.floquet` - periodic steady states by shooting with CVODES sensitivities,
  monodromy matrix and Floquet multipliers;
- ship-coupled models (issue 9 section 4): :mod:`.ship_modes` (coupled modes, each at
  its own hydrodynamic frequency), :mod:`.ship_response` (linear response to regular
  waves); the PTO design on them is one floor up (:mod:`gimbalsym.pto.ship_pto`,
  :mod:`gimbalsym.pto.ship_roll`).

Importing this package is light (numpy and casadi only; matplotlib inside the
plotting functions).
"""

from __future__ import annotations

from .floquet import PeriodicOrbit, harmonic_inputs, periodic_orbit
from .frequency_response import (
    FrequencyResponse,
    SpectralResponse,
    ValidityComparison,
    compare_nonlinear,
    frequency_response,
    harmonic_input_phasor,
    plot_validity,
    spectral_response,
)
from .linearise import (
    LinearModel,
    Modes,
    TiltSweep,
    linearise,
    modes,
    plot_tilt_sweep,
    tilt_sweep,
)
from .ship_modes import ShipModes, harvester_mass_sweep, ship_modes
from .ship_response import SecondOrderShip, ShipWaveResponse, ship_second_order, wave_response

__all__ = [
    "FrequencyResponse",
    "LinearModel",
    "Modes",
    "PeriodicOrbit",
    "SecondOrderShip",
    "ShipModes",
    "ShipWaveResponse",
    "SpectralResponse",
    "TiltSweep",
    "ValidityComparison",
    "compare_nonlinear",
    "frequency_response",
    "harmonic_input_phasor",
    "harmonic_inputs",
    "harvester_mass_sweep",
    "linearise",
    "modes",
    "periodic_orbit",
    "plot_tilt_sweep",
    "plot_validity",
    "ship_modes",
    "ship_second_order",
    "spectral_response",
    "tilt_sweep",
    "wave_response",
]
