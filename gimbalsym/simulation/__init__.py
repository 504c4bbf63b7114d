"""Time-domain simulation of the catalogue models (thesis Sections 5.4-5.6).

One concept per module:

- :mod:`gimbalsym.excitation` (one floor below) - prescribed excitations (harmonic
  base motion, eqs 5.28-5.31; sampled time series); re-exported here;
- :mod:`.system` - a model with locked coordinates, excitation mapping and energy
  quadratures, as one CasADi right-hand side;
- :mod:`.integrators` - fixed-step RK4 (``mapaccum``, batched with ``map``) and
  adaptive CVODES;
- :mod:`.results` - labelled time histories (xarray) and steady-state measures;
- :mod:`.audit` - energy audit of a run;
- :mod:`.campaign` - the Table 5.2 experiment matrix (resumable, atomic files);
- :mod:`.plots` - figures like 5.17-5.37 (RMS), 5.43-5.45 (power) and time histories;
- :mod:`.decay` - free-decay identification of viscous / Coulomb damping (5.23-5.27);
- :mod:`.compare` - gimbal_2dof vs full_gimbal over the coupled cases.

See ``docs/simulation.md``.

Importing this package is light: xarray, matplotlib and tqdm are imported inside
the functions that need them.
"""

from __future__ import annotations

from ..excitation import (
    PIVOT_CHANNELS,
    Excitation,
    HarmonicExcitation,
    SampledExcitation,
    ZeroExcitation,
)
from .integrators import (
    DEFAULT_FIXED_STEP,
    THESIS_STEP,
    IntegrationError,
    Simulation,
    simulate,
    simulate_batch,
)
from .system import System

CHANNELS = PIVOT_CHANNELS
"""The nine pivot channels (alias of :data:`gimbalsym.excitation.PIVOT_CHANNELS`)."""

__all__ = [
    "CHANNELS",
    "DEFAULT_FIXED_STEP",
    "THESIS_STEP",
    "Excitation",
    "HarmonicExcitation",
    "IntegrationError",
    "SampledExcitation",
    "Simulation",
    "System",
    "ZeroExcitation",
    "simulate",
    "simulate_batch",
]
