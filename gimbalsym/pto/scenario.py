"""One periodic operating point of the PTO design: an excitation and its weight.

Two excitation families drive the NLP (both periodic at one frequency):

* the pivot base motion of thesis eqs. 5.28-5.31,
  :class:`~gimbalsym.excitation.HarmonicExcitation` (models driven at the pivot:
  ``driven_pendulum``, ``gimbal_2dof``, ``full_gimbal``);
* the regular-wave forces ``F3, F4, F5`` on a ship (thesis eq. 3.36),
  :class:`~gimbalsym.excitation.waves.RegularWaveForces` (the ship-coupled models
  ``ship_gimbal_2dof``, ``ship_full_gimbal``), whose frequency-dependent added mass,
  radiation damping and hydrostatics are parameters of the model at that frequency.

The motion itself, its validation and its degree/radian conversion live in the
excitation; a :class:`Scenario` adds only the weight of the point in a scenario-averaged
objective and names the family.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import InputError
from ..excitation import HarmonicExcitation
from ..excitation.waves import WAVE_FORCE_CHANNELS, RegularWaveForces
from ..validation import check_number

__all__ = ["FAMILIES", "Scenario", "as_scenario", "excitation_family"]

#: Excitation families of the NLP: name -> (channels, length of ``theta``, CasADi
#: expression ``(t, theta) -> channels``).
FAMILIES: MappingProxyType[str, tuple[tuple[str, ...], int, Any]] = MappingProxyType({
    "harmonic": (HarmonicExcitation.channels, 6, HarmonicExcitation.family_expression),
    "waves": (WAVE_FORCE_CHANNELS, RegularWaveForces.family_size,
              RegularWaveForces.family_expression),
})


def excitation_family(model: Any) -> str:
    """``"waves"`` for a model driven by the wave forces ``F3-F5``, else ``"harmonic"``."""
    return "waves" if any(u in WAVE_FORCE_CHANNELS for u in model.inputs) else "harmonic"


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """One periodic operating point with a weight.

    Either give the base motion (``frequency_hz``, ``amplitude``, ``heading_deg``,
    ``vertical_amplitude``: thesis eqs. 5.28-5.31) or an ``excitation`` (a
    :class:`~gimbalsym.excitation.HarmonicExcitation` with zero phases or a
    :class:`~gimbalsym.excitation.waves.RegularWaveForces`); :meth:`of` does the latter.

    Attributes
    ----------
    frequency_hz
        Excitation (wave) frequency [Hz] (> 0).
    amplitude
        Base motion: horizontal displacement amplitude ``X_o`` [m]; waves: the wave
        amplitude ``zeta_a`` [m] (>= 0).
    heading_deg
        Base motion: direction ``mu`` in the pivot's x-y plane [deg]; waves: the ship's
        heading relative to the waves [deg] (180 = head seas).
    vertical_amplitude
        Vertical base amplitude ``Z_o`` [m] (>= 0; 0 for waves).
    weight
        Weight in the scenario-averaged objective [-] (> 0).
    excitation
        The excitation (built from the motion fields when not given).
    """

    frequency_hz: float | None = None
    amplitude: float | None = None
    heading_deg: float = 0.0
    vertical_amplitude: float = 0.0
    weight: float = 1.0
    excitation: HarmonicExcitation | RegularWaveForces | None = field(
        default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        errors = []
        exc = self.excitation
        if exc is None:
            if self.frequency_hz is None or self.amplitude is None:
                raise InputError("Scenario needs frequency_hz [Hz] and amplitude [m] (or "
                                 "excitation=HarmonicExcitation(...) / RegularWaveForces(...))")
            try:  # the excitation validates the motion (the one place)
                exc = HarmonicExcitation(amplitude=self.amplitude,
                                         frequency_hz=self.frequency_hz,
                                         heading_deg=self.heading_deg,
                                         vertical_amplitude=self.vertical_amplitude)
            except InputError as err:
                errors.append(str(err))
        elif self.frequency_hz is not None or self.amplitude is not None:
            raise InputError("Scenario takes either the motion (frequency_hz, amplitude, ...) "
                             "or excitation=..., not both")
        elif isinstance(exc, HarmonicExcitation):
            if exc.phase != 0.0 or exc.vertical_phase != 0.0:
                raise InputError("the PTO NLP takes excitations with phase = vertical_phase "
                                 f"= 0 rad, got {exc.phase:g}, {exc.vertical_phase:g}")
        elif not isinstance(exc, RegularWaveForces):
            raise InputError(f"the PTO NLP needs a HarmonicExcitation or RegularWaveForces "
                             f"(a periodic steady state), got {type(exc).__name__}")
        try:
            object.__setattr__(self, "weight", check_number(
                "weight", self.weight, "-", lower=0.0, lower_inclusive=False))
        except InputError as err:
            errors.append(str(err))
        if errors:
            raise InputError("; ".join(errors))
        object.__setattr__(self, "excitation", exc)
        if isinstance(exc, RegularWaveForces):
            fields = {"frequency_hz": exc.frequency_hz, "amplitude": exc.wave_amplitude,
                      "heading_deg": exc.heading_deg, "vertical_amplitude": 0.0}
        else:
            fields = {k: getattr(exc, k) for k in ("frequency_hz", "amplitude",
                                                   "heading_deg", "vertical_amplitude")}
        for name, value in fields.items():
            object.__setattr__(self, name, value)

    @classmethod
    def of(cls, excitation: HarmonicExcitation | RegularWaveForces, *,
           weight: float = 1.0) -> Scenario:
        """The operating point of an excitation (a harmonic one must have zero phases:
        the NLP's time origin is the phase of ``sin(W t)``)."""
        return cls(excitation=excitation, weight=weight)

    @property
    def family(self) -> str:
        """``"harmonic"`` (base motion) or ``"waves"`` (wave forces on a ship)."""
        return "waves" if isinstance(self.excitation, RegularWaveForces) else "harmonic"

    @property
    def model_parameters(self) -> dict[str, float]:
        """Model parameters that belong to the operating point: the added mass, radiation
        damping, hydrostatics and ship inertia at the wave frequency (waves; else none)."""
        exc = self.excitation
        return dict(exc.parameters) if isinstance(exc, RegularWaveForces) else {}

    def describe(self) -> str:
        """One line: the operating point with units."""
        if self.family == "waves":
            return (f"f={self.frequency_hz:g} Hz, zeta_a={self.amplitude:g} m, wave "
                    f"heading={self.heading_deg:g} deg")
        return f"f={self.frequency_hz:g} Hz, X_o={self.amplitude:g} m, mu={self.heading_deg:g} deg"

    @property
    def omega(self) -> float:
        """Angular frequency [rad/s]."""
        return self.excitation.omega

    @property
    def heading(self) -> float:
        """Direction ``mu`` of the base motion [rad] (harmonic only)."""
        if self.family == "waves":
            raise InputError("a wave scenario has a wave heading (heading_deg), not a base "
                             "direction mu")
        return self.excitation.heading_rad

    @property
    def period(self) -> float:
        """Excitation period [s]."""
        return self.excitation.period_s

    @property
    def theta(self) -> np.ndarray:
        """The excitation's family parameter vector (``HarmonicExcitation.theta`` or
        ``RegularWaveForces.theta``)."""
        return self.excitation.theta


def as_scenario(point: Scenario | HarmonicExcitation | RegularWaveForces) -> Scenario:
    """A :class:`Scenario` from a scenario or an excitation (weight 1)."""
    return point if isinstance(point, Scenario) else Scenario.of(point)
