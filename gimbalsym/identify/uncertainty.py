"""Uncertainty and identifiability of a least-squares fit from its residual Jacobian.

At the optimum of ``min 1/2 |r(theta)|^2`` (weighted residuals ``r``, ``n`` of them, ``k``
estimated quantities) the Gauss-Newton covariance is ``C = s^2 (J^T J)^-1`` with
``s^2 = |r|^2 / (n - k)`` and ``J = dr/dtheta``; ``J^T J / s^2`` is the Fisher
information.  Its rank and condition are judged scale-free, on the Jacobian with unit
columns; a singular value below :data:`RANK_RTOL` of the largest marks a direction the
data do not determine, reported in relative units (``d ln p``) and named by parameter
(two parameters that enter only as a product give ``(1, -1) / sqrt 2``).

Whiteness: the Ljung-Box portmanteau test on each residual channel, ``Q = n (n + 2)
sum_{k=1..h} rho_k^2 / (n - k)`` against chi-square with ``h`` degrees of freedom,
``h = min(20, n // 10)``, at significance :data:`WHITENESS_ALPHA` split (Bonferroni)
over the channels tested.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.special import gammaincc  # chi2.sf without importing scipy.stats

__all__ = ["RANK_RTOL", "WHITENESS_ALPHA", "Combination", "Identifiability", "Whiteness",
           "covariance", "gauss_newton_step", "identifiability", "ljung_box", "step_left"]

RANK_RTOL = 1e-6
"""Singular values of the unit-column Jacobian below this fraction of the largest count as
zero (a Fisher-information condition above 1e12)."""

WHITENESS_ALPHA = 0.01
"""Family-wise significance of the whiteness test (residuals flagged not white below)."""

_Z95 = 1.959963984540054  # two-sided 95 % normal quantile


@dataclass(frozen=True)
class Combination:
    """A direction in parameter space the data cannot determine.

    Attributes
    ----------
    weights
        ``(name, weight)`` pairs with ``|weight| > 0.05``, in relative units
        ``d p / |p|`` (``d ln p``) at the estimate (initial states and parameters
        estimated as 0: absolute units), unit norm.
    singular_value
        Its singular value relative to the largest [-].
    """

    weights: tuple[tuple[str, float], ...]
    singular_value: float

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.weights)

    def describe(self) -> str:
        terms = " ".join(f"{w:+.3f}*d{n}" for n, w in self.weights)
        return (f"{' and '.join(self.names)} cannot be separated by the data (direction "
                f"{terms} in relative units; singular value {self.singular_value:.1e})")


@dataclass(frozen=True)
class Identifiability:
    """Rank and condition of the Fisher information and its null directions."""

    rank: int
    size: int
    condition: float
    combinations: tuple[Combination, ...]

    @property
    def unidentifiable(self) -> tuple[str, ...]:
        return tuple(sorted({n for c in self.combinations for n in c.names}))


@dataclass(frozen=True)
class Whiteness:
    """Ljung-Box test of one residual channel of one record."""

    record: str
    channel: str
    statistic: float
    lags: int
    p_value: float
    white: bool


def identifiability(J: np.ndarray, names: Sequence[str], scales: np.ndarray
                    ) -> Identifiability:
    """Rank, condition and null directions of ``J`` (columns: ``names``, in the units
    ``d theta``; ``scales`` converts to relative units ``d theta * scale``)."""
    Jr = np.asarray(J, dtype=float) * np.asarray(scales, dtype=float)
    norms = np.linalg.norm(Jr, axis=0)
    zero = norms == 0.0
    Jn = Jr / np.where(zero, 1.0, norms)
    # all right-singular vectors, without the (n x n) left ones of a tall Jacobian
    sv, vt = np.linalg.svd(Jn, full_matrices=Jn.shape[0] < Jn.shape[1])[1:]
    sv = np.concatenate([sv, np.zeros(len(names) - sv.size)])
    smax = sv[0] if sv.size and sv[0] > 0 else 1.0
    small = sv <= RANK_RTOL * smax
    rank = int(np.sum(~small))
    combos = []
    for k in np.flatnonzero(small):
        v = vt[k] / np.where(zero, 1.0, norms)  # back to relative units
        v = v / np.linalg.norm(v)
        v = v * np.sign(v[np.argmax(np.abs(v))])
        combos.append(Combination(tuple((n, float(w)) for n, w in zip(names, v)
                                        if abs(w) > 0.05), float(sv[k] / smax)))
    smin = sv[-1] if sv.size else 0.0
    cond = float((smax / smin) ** 2) if smin > 0 else math.inf
    return Identifiability(rank, len(names), cond, tuple(combos))


def covariance(J: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, float]:
    """Gauss-Newton covariance ``s^2 (J^T J)^+`` and ``s^2`` (pseudo-inverse, so a
    rank-deficient ``J`` still gives the covariance of the determined directions)."""
    n, k = J.shape
    s2 = float(r @ r) / max(n - k, 1)
    u, sv, vt = np.linalg.svd(J, full_matrices=False)
    keep = sv > RANK_RTOL * (sv[0] if sv.size else 1.0)
    inv = (vt[keep].T / sv[keep] ** 2) @ vt[keep]
    return s2 * inv, s2


def gauss_newton_step(J: np.ndarray, r: np.ndarray) -> np.ndarray:
    """The least-squares step ``-J^+ r`` (the undetermined directions left out)."""
    u, sv, vt = np.linalg.svd(J, full_matrices=False)
    keep = sv > RANK_RTOL * (sv[0] if sv.size else 1.0)
    return -(vt[keep].T / sv[keep]) @ (u[:, keep].T @ r)


def step_left(J: np.ndarray, r: np.ndarray, C: np.ndarray) -> float:
    """The Gauss-Newton step ``-(J^T J)^+ J^T r`` still left at a point, in standard
    errors (the largest over the columns with a finite, nonzero one) [-]: a converged
    least-squares fit has moved to well within its own uncertainty (< 0.01)."""
    step = gauss_newton_step(J, r)
    se = np.sqrt(np.clip(np.diag(C), 0.0, None))
    ok = se > 0
    return float(np.max(np.abs(step[ok]) / se[ok])) if np.any(ok) else 0.0


def interval95(value: float, std: float) -> tuple[float, float]:
    """Two-sided 95 % confidence interval ``value -+ 1.96 std`` (normal, large ``n``)."""
    return value - _Z95 * std, value + _Z95 * std


def ljung_box(residuals: np.ndarray, *, lags: int | None = None) -> tuple[float, int, float]:
    """Ljung-Box statistic ``Q``, its lags ``h`` and p-value for one residual series."""

    e = np.asarray(residuals, dtype=float).ravel()
    n = e.size
    h = lags if lags is not None else max(1, min(20, n // 10))
    e = e - e.mean()
    den = float(e @ e)
    if den == 0.0:
        return 0.0, h, 1.0
    rho = np.array([float(e[k:] @ e[:-k]) / den for k in range(1, h + 1)])
    q = float(n * (n + 2) * np.sum(rho**2 / (n - np.arange(1, h + 1))))
    return q, h, float(gammaincc(h / 2.0, q / 2.0))


def whiteness(series: Sequence[tuple[str, str, np.ndarray]]) -> tuple[Whiteness, ...]:
    """Ljung-Box tests of ``(record, channel, residuals)``, Bonferroni over the channels."""
    alpha = WHITENESS_ALPHA / max(len(series), 1)
    out = []
    for rec, chan, e in series:
        q, h, pv = ljung_box(e)
        out.append(Whiteness(rec, chan, q, h, pv, pv >= alpha))
    return tuple(out)
