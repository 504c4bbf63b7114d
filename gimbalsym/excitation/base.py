"""The :class:`Excitation` interface and the pivot at rest.

An excitation produces its :attr:`~Excitation.channels` both numerically (vectorised
over time, :meth:`Excitation.values`) and as a CasADi expression of time
(:meth:`Excitation.expression`) for use inside integrator graphs.  The expression is
written in terms of a numeric *family parameter* vector :attr:`Excitation.theta`, so
one compiled integrator serves every member of a family (e.g. all harmonic
excitations of a frequency/heading sweep).  New families (wave forces, ship motion)
subclass :class:`Excitation` with their own channel set.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Hashable, Mapping
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError
from .channels import CHANNEL_UNITS, PIVOT_CHANNELS

__all__ = ["Excitation", "ZeroExcitation", "as_times", "direction_rad"]


def direction_rad(heading_deg: Any) -> Any:
    """Base-motion direction ``mu`` [deg] -> [rad]: the package's one conversion."""
    return np.deg2rad(heading_deg)


def as_times(t: Any) -> np.ndarray:
    """Times [s] as a finite 1-D float array (a scalar becomes one sample)."""
    arr = np.atleast_1d(np.asarray(t, dtype=float))
    if arr.ndim != 1:
        raise InputError(f"time must be a scalar or 1-D array [s], got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError("time values must be finite [s]")
    return arr


class Excitation(ABC):
    """Prescribed excitation of a model: named channels as functions of time.

    Subclasses set :attr:`channels` (default: the nine pivot channels) and implement
    :meth:`values` (numpy, vectorised over time) and :meth:`expression` (CasADi, in
    terms of the family parameter vector ``theta``).  They may override
    :attr:`theta`, :attr:`family`, :attr:`max_frequency_hz`, :attr:`period_s`,
    :meth:`expression_grid` and :meth:`record`.
    """

    channels: tuple[str, ...] = PIVOT_CHANNELS
    """Channel names, in the order of :meth:`values` columns and :meth:`expression` rows."""

    @property
    def channel_units(self) -> Mapping[str, str]:
        """SI unit of each channel (pivot channels: m, m/s, m/s^2)."""
        return {c: CHANNEL_UNITS.get(c, "") for c in self.channels}

    @property
    def theta(self) -> np.ndarray:
        """Family parameter vector fed to :meth:`expression` (empty by default)."""
        return np.zeros(0)

    @property
    def family(self) -> Hashable:
        """Key identifying the symbolic form; equal keys share :meth:`expression`."""
        return (type(self).__name__, id(self))

    @property
    def max_frequency_hz(self) -> float | None:
        """Highest frequency of the excitation [Hz] (for time-step checks), if known."""
        return None

    @property
    def period_s(self) -> float | None:
        """Period [s] of a periodic excitation (``None`` if not periodic)."""
        return None

    @abstractmethod
    def values(self, t: Any) -> np.ndarray:
        """Channel values at times ``t`` [s]: array ``(len(t), len(channels))``, SI units."""

    @abstractmethod
    def expression(self, t: Any, theta: Any) -> Any:
        """CasADi column (``len(channels)`` x 1) of the channels at symbolic time ``t`` [s].

        ``theta`` is a symbolic (or numeric) vector of the length of :attr:`theta`.
        """

    def expression_grid(self, t: Any, theta: Any, step: float, n: int) -> list[Any]:
        """CasADi channels at ``t + k * step`` for ``k = 0 ... n`` (used by fixed-step RK4).

        Subclasses may override it with a cheaper equivalent (the harmonic excitation
        rotates one sine/cosine pair instead of evaluating ``2 (n + 1)`` of them).
        """
        return [self.expression(t + k * step, theta) for k in range(n + 1)]

    def __call__(self, t: Any) -> np.ndarray:
        return self.values(t)

    def function(self) -> ca.Function:
        """``casadi.Function (t, theta) -> u`` of this excitation's family."""
        t = ca.SX.sym("t")
        th = ca.SX.sym("theta", self.theta.size)
        return ca.Function("excitation", [t, th], [self.expression(t, th)],
                           ["t", "theta"], ["u"])

    def record(self) -> dict[str, Any]:
        """JSON-able description; :func:`~.records.excitation_from_record` rebuilds it
        for the families that define ``record_kind`` and ``from_record``."""
        return {"kind": type(self).__name__}


@dataclass(frozen=True)
class ZeroExcitation(Excitation):
    """No excitation: every channel zero (free decay, fixed-pivot tests).

    Parameters
    ----------
    channels
        Channel names (default the nine pivot channels); give a model's own channel
        set to keep its inputs at rest explicitly.
    """

    channels: tuple[str, ...] = field(default=PIVOT_CHANNELS, kw_only=True)
    record_kind = "zero"

    def __post_init__(self) -> None:
        chans = tuple(self.channels)
        if not chans or not all(isinstance(c, str) and c for c in chans) \
                or len(set(chans)) != len(chans):
            raise InputError(f"channels must be distinct non-empty names, got {self.channels!r}")
        object.__setattr__(self, "channels", chans)

    @property
    def family(self) -> Hashable:
        return ("zero", self.channels)

    @property
    def max_frequency_hz(self) -> float | None:
        return 0.0

    def values(self, t: Any) -> np.ndarray:
        return np.zeros((as_times(t).size, len(self.channels)))

    def expression(self, t: Any, theta: Any) -> Any:
        return ca.vertcat(*([0 * t] * len(self.channels)))

    def record(self) -> dict[str, Any]:
        rec: dict[str, Any] = {"kind": self.record_kind}
        if self.channels != PIVOT_CHANNELS:
            rec["channels"] = list(self.channels)
        return rec

    @classmethod
    def from_record(cls, record: Mapping[str, Any]) -> ZeroExcitation:
        """Rebuild from :meth:`record`."""
        return cls(channels=tuple(record.get("channels", PIVOT_CHANNELS)))
