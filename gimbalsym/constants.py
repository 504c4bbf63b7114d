"""Physical constants, defined once for the whole toolkit.

Plain numbers (no numpy, sympy or casadi) so that every layer, from the derivations to
the CLI, can import them without cost.
"""

from __future__ import annotations

G: float = 9.81
"""Gravitational acceleration [m/s^2] used by the thesis.

Table 5.1's natural frequencies reproduce to all printed digits with 9.81; the standard
9.80665 does not (docs/ERRATA.md)."""

G_STANDARD: float = 9.80665
"""Standard gravity [m/s^2] (ISO 80000-3), for users who want it explicitly."""

RHO_SEAWATER: float = 1025.0
"""Density of sea water [kg/m^3] (thesis Table 4.1: 28 028 000 kg / 27 344.078 m^3)."""

RHO_FRESHWATER: float = 1000.0
"""Density of fresh water [kg/m^3] (the towing-tank experiments of Chapter 6)."""

NU_SEAWATER_15C: float = 1.1883e-6
"""Kinematic viscosity of sea water at 15 degC [m^2/s] (ITTC 2011, as Holtrop & Mennen use)."""

NU_FRESHWATER_15C: float = 1.1386e-6
"""Kinematic viscosity of fresh water at 15 degC [m^2/s] (ITTC 2011; towing-tank models)."""

KNOT: float = 1852.0 / 3600.0
"""One knot [m/s]."""
