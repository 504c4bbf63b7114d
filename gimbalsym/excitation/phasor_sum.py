"""The one sum-of-components excitation: ``s_c(t) = sum_k Re(S_ck e^{i (w_k t + p_k)})``.

Every irregular-sea channel (wave forces, the bare hull's pivot motion, sampled records
met under way) is a :class:`PhasorSum` of its components; the family's CasADi expression
is shared by members with the same channels and number of components.
"""

from __future__ import annotations

import math
from collections.abc import Hashable
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from ..errors import InputError
from ..validation import check_integer, check_number
from .base import Excitation, as_times
from .periodic_grid import periodic_sum_on_grid

__all__ = ["PhasorSum"]


class PhasorSum(Excitation):
    """Channels ``s_c(t) = sum_k Re(S_ck e^{i (w_k t + p_k)})`` (``S`` complex, c x n).

    Family parameter vector ``theta = [Re S (row-major), Im S, w, p]``; members with the
    same channels and number of components share one CasADi expression.
    """

    def __init__(self, *, channels: tuple[str, ...], phasors: Any, omega: Any, phase: Any,
                 units: dict[str, str] | None = None, period_s: float | None = None) -> None:
        S = np.atleast_2d(np.asarray(phasors, dtype=complex))
        w = np.asarray(omega, dtype=float).ravel()
        p = np.asarray(phase, dtype=float).ravel()
        if S.shape != (len(channels), w.size) or p.shape != w.shape or w.size == 0:
            raise InputError(f"phasors must be (channels {len(channels)}, components "
                             f"{w.size}) with one phase per component; got {S.shape}, "
                             f"{p.size} phases")
        if not (np.all(np.isfinite(S)) and np.all(np.isfinite(w)) and np.all(w > 0.0)):
            raise InputError("phasors must be finite and omega finite and > 0 rad/s")
        self.channels = tuple(channels)
        self._S, self._w, self._p = S, w, p
        self._units = dict(units or {})
        self._period = period_s

    @property
    def channel_units(self) -> dict[str, str]:
        return {c: self._units.get(c, "") for c in self.channels}

    @property
    def n_components(self) -> int:
        return int(self._w.size)

    @property
    def omega(self) -> NDArray[np.float64]:
        return self._w

    @property
    def phasors(self) -> NDArray[np.complex128]:
        return self._S

    @property
    def theta(self) -> np.ndarray:
        return np.concatenate([self._S.real.ravel(), self._S.imag.ravel(), self._w, self._p])

    @property
    def family(self) -> Hashable:
        return ("phasor_sum", self.channels, self.n_components)

    @property
    def max_frequency_hz(self) -> float:
        return float(self._w.max()) / (2.0 * math.pi)

    @property
    def period_s(self) -> float | None:
        return self._period

    def _split(self, theta: Any):
        c, n = len(self.channels), self.n_components
        re = [theta[k * n:(k + 1) * n] for k in range(c)]
        im = [theta[(c + k) * n:(c + k + 1) * n] for k in range(c)]
        return re, im, theta[2 * c * n:(2 * c + 1) * n], theta[(2 * c + 1) * n:]

    def values(self, t: Any) -> np.ndarray:
        tt = as_times(t)
        out = np.empty((tt.size, len(self.channels)))
        chunk = max(1, 2_000_000 // self.n_components)
        for s in range(0, tt.size, chunk):
            e = np.exp(1j * (np.outer(tt[s:s + chunk], self._w) + self._p))
            out[s:s + chunk] = (e @ self._S.T).real
        return out

    def values_on_grid(self, t0: float, step: float, n: int) -> np.ndarray:
        """Channels at ``t0 + j step``, ``j = 0 .. n-1`` (``(n, channels)``).

        One inverse FFT per channel when the sum repeats (equal-spacing seas, see
        :func:`periodic_sum_on_grid`); else (e.g. a sea met under way) blocks of ``m``
        times ``t0 + (a m + b) step`` with ``e^{iw t} = e^{iw (t0 + a m step)} e^{iw b
        step}``: two exact exponentials per value (no accumulated rotation), ``~sqrt(n)``
        complex exponentials per component instead of ``n``; equal to :meth:`values`
        to a few ulp.
        """
        step = check_number("step", step, "s", lower=0.0, lower_inclusive=False)
        n = check_integer("n", n, lower=1)
        grid = periodic_sum_on_grid(self._S, self._p, self._w, self._period, t0, step, n)
        return self._blocked(float(t0), step, n) if grid is None else grid

    def _blocked(self, t0: float, step: float, n: int) -> np.ndarray:
        m = max(1, min(n, int(math.sqrt(n)), 2_000_000 // self.n_components))
        inner = np.exp(1j * np.outer(step * np.arange(m), self._w))  # e^{iw b step}
        out = np.empty((n, len(self.channels)))
        for a in range(0, n, m):
            k = min(m, n - a)
            head = np.exp(1j * (self._w * (t0 + a * step) + self._p))
            out[a:a + k] = ((inner[:k] * head[None, :]) @ self._S.T).real
        return out

    def _sum(self, re, im, c, s):
        return ca.vertcat(*[ca.dot(a, c) - ca.dot(b, s) for a, b in zip(re, im, strict=True)])

    def expression(self, t: Any, theta: Any) -> Any:
        th = ca.DM(theta) if isinstance(theta, np.ndarray) else theta
        re, im, w, p = self._split(th)
        return self._sum(re, im, ca.cos(w * t + p), ca.sin(w * t + p))

    def expression_grid(self, t: Any, theta: Any, step: float, n: int) -> list[Any]:
        """Channels at ``t + k step`` rotating one (cos, sin) vector: no trig per step."""
        re, im, w, p = self._split(theta)
        cd, sd = ca.cos(w * step), ca.sin(w * step)
        c, s = ca.cos(w * t + p), ca.sin(w * t + p)
        out = []
        for _k in range(n + 1):
            out.append(self._sum(re, im, c, s))
            c, s = c * cd - s * sd, s * cd + c * sd
        return out

    def __repr__(self) -> str:
        return (f"PhasorSum(channels={self.channels}, {self.n_components} components, "
                f"{self._w.min():.4g}..{self._w.max():.4g} rad/s)")
