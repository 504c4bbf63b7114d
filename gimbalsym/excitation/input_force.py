"""Harmonic input forces: ``u(t) = F_o sin(Omega t + phase)`` on named model inputs.

A model driven by a force or torque input (an
:class:`~gimbalsym.symbolic.forces.InputForce`) is excited by this family: one channel
per driven input, named as the input (so :class:`~.channels.InputMap` maps it without a
``channel_map``), with its phasor for the linear analysis.  The force's work ``u qd``
is part of the model's ``P_base`` output, so a force-driven run's energy audit closes.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Mapping
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError
from ..validation import collect
from .base import Excitation, as_times

__all__ = ["HarmonicForce"]

_FIELDS = ("inputs", "amplitude", "frequency_hz", "phase")


@dataclass(frozen=True)
class HarmonicForce(Excitation):
    """Harmonic force (or torque) ``F_o sin(Omega t + phase)`` on model inputs.

    Parameters
    ----------
    inputs
        Names of the driven inputs (the excitation's channels); one name or several
        (each driven by the same force).
    amplitude
        Force amplitude ``F_o`` [N, or N m for a torque] (>= 0).
    frequency_hz
        Frequency ``Omega / (2 pi)`` [Hz] (> 0).
    phase
        Phase [rad].
    """

    inputs: tuple[str, ...] | str = field(kw_only=True)
    amplitude: float = field(kw_only=True)
    frequency_hz: float = field(kw_only=True)
    phase: float = field(default=0.0, kw_only=True)

    record_kind = "harmonic_force"

    def __post_init__(self) -> None:
        names = (self.inputs,) if isinstance(self.inputs, str) else tuple(self.inputs)
        if not names or not all(isinstance(n, str) and n for n in names) \
                or len(set(names)) != len(names):
            raise InputError(f"inputs = {self.inputs!r}: need distinct non-empty input names")
        with collect() as v:
            amp = v.number("amplitude", self.amplitude, "N", lower=0.0)
            f = v.number("frequency_hz", self.frequency_hz, "Hz", lower=0.0,
                         lower_inclusive=False)
            ph = v.number("phase", self.phase, "rad")
        object.__setattr__(self, "inputs", names)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "frequency_hz", f)
        object.__setattr__(self, "phase", ph)

    @property
    def channels(self) -> tuple[str, ...]:  # type: ignore[override]
        return self.inputs  # type: ignore[return-value]

    @property
    def channel_units(self) -> Mapping[str, str]:
        return {c: "N or N*m" for c in self.channels}

    @property
    def omega(self) -> float:
        """Angular frequency ``Omega`` [rad/s]."""
        return 2.0 * math.pi * self.frequency_hz

    @property
    def period_s(self) -> float:
        return 1.0 / self.frequency_hz

    @property
    def max_frequency_hz(self) -> float:
        return self.frequency_hz

    @property
    def theta(self) -> np.ndarray:
        return np.array([self.amplitude, self.omega, self.phase], dtype=float)

    @property
    def family(self) -> Hashable:
        return ("harmonic_force", self.channels)

    def values(self, t: Any) -> np.ndarray:
        tt = as_times(t)
        a, w, ph = self.theta
        col = a * np.sin(w * tt + ph)
        return np.repeat(col[:, None], len(self.channels), axis=1)

    def expression(self, t: Any, theta: Any) -> Any:
        col = theta[0] * ca.sin(theta[1] * t + theta[2])
        return ca.vertcat(*([col] * len(self.channels)))

    def phasor_vector(self) -> np.ndarray:
        """Complex amplitude of every channel, ``u(t) = Re(U e^{i Omega t})``:
        ``F_o sin(Omega t + phase) = Re(-i F_o e^{i phase} e^{i Omega t})``."""
        return np.full(len(self.channels), -1j * self.amplitude * np.exp(1j * self.phase))

    def record(self) -> dict[str, Any]:
        return {"kind": self.record_kind, "inputs": list(self.channels),
                "amplitude": self.amplitude, "frequency_hz": self.frequency_hz,
                "phase": self.phase}

    @classmethod
    def from_record(cls, record: Mapping[str, Any]) -> HarmonicForce:
        """Rebuild from :meth:`record` (unknown keys are refused)."""
        extra = sorted(set(record) - set(_FIELDS) - {"kind"})
        if extra:
            raise InputError(f"harmonic force record has unknown keys {extra}; valid keys "
                             f"{list(_FIELDS)}")
        return cls(**{k: (tuple(record[k]) if k == "inputs" else record[k])
                      for k in _FIELDS if k in record})
