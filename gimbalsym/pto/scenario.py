"""One harmonic operating point of the PTO design (thesis eqs. 5.28-5.31)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..validation import collect

__all__ = ["Scenario"]


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One harmonic operating point (thesis eqs. 5.28-5.31).

    Attributes
    ----------
    frequency_hz
        Excitation frequency [Hz] (> 0).
    amplitude
        Horizontal base displacement amplitude ``X_o`` [m] (>= 0).
    heading_deg
        Direction ``mu`` of the base motion in the pivot's x-y plane [deg], in
        [-360, 360].
    vertical_amplitude
        Vertical amplitude ``Z_o`` [m] (>= 0).
    weight
        Weight in the scenario-averaged objective [-] (> 0).
    """

    frequency_hz: float
    amplitude: float
    heading_deg: float = 0.0
    vertical_amplitude: float = 0.0
    weight: float = 1.0

    def __post_init__(self) -> None:
        with collect() as v:
            values = {
                "frequency_hz": v.number("frequency_hz", self.frequency_hz, "Hz", lower=0.0,
                                         lower_inclusive=False),
                "amplitude": v.number("amplitude", self.amplitude, "m", lower=0.0),
                "heading_deg": v.number("heading_deg", self.heading_deg, "deg", lower=-360.0,
                                        upper=360.0),
                "vertical_amplitude": v.number("vertical_amplitude", self.vertical_amplitude,
                                               "m", lower=0.0),
                "weight": v.number("weight", self.weight, "-", lower=0.0,
                                   lower_inclusive=False),
            }
        for name, value in values.items():
            object.__setattr__(self, name, value)

    @property
    def omega(self) -> float:
        """Angular frequency [rad/s]."""
        return 2 * math.pi * self.frequency_hz

    @property
    def heading(self) -> float:
        """Direction ``mu`` [rad]."""
        return math.radians(self.heading_deg)

    @property
    def period(self) -> float:
        """Excitation period [s]."""
        return 1.0 / self.frequency_hz
