"""One harmonic operating point of the PTO design: an excitation and its weight.

The base motion itself (thesis eqs. 5.28-5.31, its validation and the degree/radian
conversion) is :class:`~gimbalsym.excitation.HarmonicExcitation`; a :class:`Scenario`
adds only the weight of the point in a scenario-averaged objective.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..excitation import HarmonicExcitation
from ..validation import check_number

__all__ = ["Scenario", "as_scenario"]


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One harmonic operating point (thesis eqs. 5.28-5.31) with a weight.

    Either give the motion (``frequency_hz``, ``amplitude``, ``heading_deg``,
    ``vertical_amplitude``) or build one from an excitation with :meth:`of`.

    Attributes
    ----------
    frequency_hz
        Excitation frequency [Hz] (> 0).
    amplitude
        Horizontal base displacement amplitude ``X_o`` [m] (>= 0).
    heading_deg
        Direction ``mu`` of the base motion in the pivot's x-y plane [deg].
    vertical_amplitude
        Vertical amplitude ``Z_o`` [m] (>= 0).
    weight
        Weight in the scenario-averaged objective [-] (> 0).
    excitation
        The :class:`~gimbalsym.excitation.HarmonicExcitation` (built from the above).
    """

    frequency_hz: float
    amplitude: float
    heading_deg: float = 0.0
    vertical_amplitude: float = 0.0
    weight: float = 1.0
    excitation: HarmonicExcitation = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        errors = []
        try:  # the excitation validates the motion (the one place)
            exc = HarmonicExcitation(amplitude=self.amplitude, frequency_hz=self.frequency_hz,
                                     heading_deg=self.heading_deg,
                                     vertical_amplitude=self.vertical_amplitude)
        except InputError as err:
            errors.append(str(err))
        try:
            object.__setattr__(self, "weight", check_number(
                "weight", self.weight, "-", lower=0.0, lower_inclusive=False))
        except InputError as err:
            errors.append(str(err))
        if errors:
            raise InputError("; ".join(errors))
        object.__setattr__(self, "excitation", exc)
        for name in ("frequency_hz", "amplitude", "heading_deg", "vertical_amplitude"):
            object.__setattr__(self, name, getattr(exc, name))

    @classmethod
    def of(cls, excitation: HarmonicExcitation, *, weight: float = 1.0) -> Scenario:
        """The operating point of a harmonic excitation (phases must be zero: the NLP's
        time origin is the phase of ``sin(W t)``)."""
        if not isinstance(excitation, HarmonicExcitation):
            raise InputError(f"the PTO NLP needs a HarmonicExcitation (a periodic steady "
                             f"state), got {type(excitation).__name__}")
        if excitation.phase != 0.0 or excitation.vertical_phase != 0.0:
            raise InputError("the PTO NLP takes excitations with phase = vertical_phase = 0 "
                             f"rad, got {excitation.phase:g}, {excitation.vertical_phase:g}")
        return cls(frequency_hz=excitation.frequency_hz, amplitude=excitation.amplitude,
                   heading_deg=excitation.heading_deg,
                   vertical_amplitude=excitation.vertical_amplitude, weight=weight)

    @property
    def omega(self) -> float:
        """Angular frequency [rad/s]."""
        return self.excitation.omega

    @property
    def heading(self) -> float:
        """Direction ``mu`` [rad]."""
        return self.excitation.heading_rad

    @property
    def period(self) -> float:
        """Excitation period [s]."""
        return self.excitation.period_s

    @property
    def theta(self) -> np.ndarray:
        """The excitation's family parameter vector (see ``HarmonicExcitation.theta``)."""
        return self.excitation.theta


def as_scenario(point: Scenario | HarmonicExcitation) -> Scenario:
    """A :class:`Scenario` from a scenario or a harmonic excitation (weight 1)."""
    return point if isinstance(point, Scenario) else Scenario.of(point)
