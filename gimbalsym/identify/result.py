"""`FitResult`: estimates, their uncertainty, identifiability and the trust verdict."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np

from .uncertainty import (
    Identifiability,
    Whiteness,
    covariance,
    identifiability,
    interval95,
    step_left,
    whiteness,
)

STEP_TOL = 0.01
"""A fit has converged when the Gauss-Newton step left is below this many standard
errors (and IPOPT stopped at an optimal or acceptable point)."""

_STOPPED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")

__all__ = ["FitResult", "assemble"]


@dataclass(frozen=True)
class FitResult:
    """The outcome of :func:`gimbalsym.identify.fit`.

    Attributes
    ----------
    model
        Name of the fitted model.
    fitted
        The estimated parameters, in the order asked.
    estimates
        Name -> estimate [SI] of the fitted parameters.
    standard_errors
        Name -> Gauss-Newton standard error [SI] (``inf`` for an unidentifiable one).
    intervals
        Name -> 95 % confidence interval ``(low, high)`` [SI] (``(-inf, inf)`` for an
        unidentifiable one: it is reported, not split arbitrarily).
    covariance
        Covariance of the fitted parameters [SI^2] (order of :attr:`fitted`).
    initial_states
        Per record, the initial state ``[q, qd]`` (estimated or as given).
    noise
        Per record, channel -> noise standard deviation used as weight [channel unit].
    residual_variance
        ``s^2``: weighted residual sum of squares over its degrees of freedom [-] (about 1
        when the weights are the true noise levels).
    identifiability
        Rank, condition and the undetermined parameter combinations.
    whiteness
        Ljung-Box test of every residual channel.
    converged, status, iterations
        Converged: IPOPT stopped at an optimal or acceptable point and the Gauss-Newton
        step left is below :data:`STEP_TOL` standard errors; IPOPT's status and count.
    step_left
        That step, in standard errors [-].
    trusted, reasons
        ``True`` when converged, identifiable and white; else the reasons it is not.
    residuals
        Per record, ``model - measured`` of its measured channels (rows, in the order of
        ``record.measured``) at every sample [channel units].
    """

    model: str
    fitted: tuple[str, ...]
    estimates: Mapping[str, float]
    standard_errors: Mapping[str, float]
    intervals: Mapping[str, tuple[float, float]]
    covariance: np.ndarray
    initial_states: tuple[np.ndarray, ...]
    noise: tuple[Mapping[str, float], ...]
    residual_variance: float
    identifiability: Identifiability
    whiteness: tuple[Whiteness, ...]
    converged: bool
    status: str
    iterations: int
    trusted: bool
    reasons: tuple[str, ...]
    residuals: tuple[np.ndarray, ...] = ()
    step_left: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (infinite bounds as ``None``)."""
        def num(x: float) -> float | None:
            return float(x) if math.isfinite(x) else None

        return {
            "model": self.model,
            "parameters": {n: {"estimate": self.estimates[n],
                               "standard_error": num(self.standard_errors[n]),
                               "ci95": [num(v) for v in self.intervals[n]]}
                           for n in self.fitted},
            "initial_states": [list(map(float, x)) for x in self.initial_states],
            "noise": [dict(m) for m in self.noise],
            "residual_variance": self.residual_variance,
            "fisher_rank": self.identifiability.rank,
            "fisher_size": self.identifiability.size,
            "fisher_condition": num(self.identifiability.condition),
            "unidentifiable": [c.describe() for c in self.identifiability.combinations],
            "whiteness": [{"record": w.record, "channel": w.channel, "p_value": w.p_value,
                           "lags": w.lags, "white": w.white} for w in self.whiteness],
            "converged": self.converged, "status": self.status,
            "iterations": self.iterations, "step_left": num(self.step_left),
            "trusted": self.trusted,
            "reasons": list(self.reasons),
        }


def assemble(*, model: Any, records: Sequence[Any], measured: Sequence[tuple[str, ...]],
             fit_names: tuple[str, ...], scale: np.ndarray, p0: np.ndarray,
             idx: Sequence[int], theta: np.ndarray, x0: Sequence[np.ndarray],
             x0_known: Sequence[Any], J: np.ndarray, residuals: np.ndarray,
             sigma: Sequence[np.ndarray], stats: Mapping[str, Any]) -> FitResult:
    """A :class:`FitResult` from the optimum ``theta`` (parameters over ``scale``), the
    initial states and the weighted single-shooting residuals ``residuals`` and their
    Jacobian ``J`` (columns: ``theta``, then the estimated initial states)."""
    k = len(fit_names)
    names = list(fit_names) + [f"{rec.source}:{s}(0)" for rec, known in zip(records, x0_known)
                               if known is None for s in model.states]
    est = {n: float(theta[j] * scale[j]) for j, n in enumerate(fit_names)}
    # null directions in d ln p at the estimate (d p / scale where the estimate is 0)
    rel = np.ones(J.shape[1])
    rel[:k] = [abs(est[n]) / scale[j] if est[n] != 0 else 1.0
               for j, n in enumerate(fit_names)]
    ident = identifiability(J, names, rel)
    C, s2 = covariance(J, residuals)
    Cp = C[:k, :k] * np.outer(scale, scale)
    bad = set(ident.unidentifiable)
    std = {n: (math.inf if n in bad else float(math.sqrt(max(Cp[j, j], 0.0))))
           for j, n in enumerate(fit_names)}
    ci = {n: ((-math.inf, math.inf) if n in bad else interval95(est[n], std[n]))
          for n in fit_names}
    series, raw, off = [], [], 0
    for rec, chans, sig in zip(records, measured, sigma):
        n = len(chans) * rec.time.size
        block = residuals[off:off + n].reshape(len(chans), rec.time.size, order="F")
        off += n
        raw.append(_readonly(block * np.asarray(sig)[:, None]))
        series += [(rec.source, c, block[i]) for i, c in enumerate(chans)]
    white = whiteness(series)
    left = step_left(J, residuals, C)
    status = str(stats.get("return_status"))
    converged = status in _STOPPED and left < STEP_TOL
    reasons = []
    if not converged:
        reasons.append(f"the optimiser did not converge ({status}; the Gauss-Newton step "
                       f"left is {left:.2g} standard errors, valid below {STEP_TOL})")
    reasons += [c.describe() for c in ident.combinations]
    reasons += [f"residuals of {w.channel} in {w.record} are not white (Ljung-Box p = "
                f"{w.p_value:.2g} over {w.lags} lags)" for w in white if not w.white]
    return FitResult(
        model=model.name, fitted=fit_names, estimates=MappingProxyType(est),
        standard_errors=MappingProxyType(std), intervals=MappingProxyType(ci),
        covariance=_readonly(Cp), initial_states=tuple(_readonly(np.asarray(x, float))
                                                       for x in x0),
        noise=tuple(MappingProxyType(dict(zip(ch, map(float, s))))
                    for ch, s in zip(measured, sigma)),
        residual_variance=s2, identifiability=ident, whiteness=white, converged=converged,
        status=status, iterations=int(stats.get("iter_count", 0)),
        trusted=not reasons, reasons=tuple(reasons), residuals=tuple(raw), step_left=left)


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a
