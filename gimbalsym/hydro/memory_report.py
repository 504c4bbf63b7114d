"""Reports of a radiation memory's fit: per pair, per passive block, the one-line notice.

The JSON-able dictionaries of :meth:`~gimbalsym.hydro.memory.RadiationMemory.report` and
the :class:`~gimbalsym.errors.PassivityCorrectionWarning` line naming the pairs / blocks
:func:`~gimbalsym.hydro.memory.radiation_memory` made passive.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any

from ..errors import PassivityCorrectionWarning
from .passivity_matrix import MatrixPassivityResult

__all__ = ["block_name", "matrix_report", "notice_corrections", "pair_report"]

_NUMBERS = "345"  # heave, roll, pitch (Journee & Massie numbers)


def block_name(dofs: tuple[int, ...], numbers: str = _NUMBERS) -> str:
    """``"35"`` for the heave-pitch block, ``"4"`` for roll alone."""
    return "".join(numbers[d] for d in dofs)


def matrix_report(m: MatrixPassivityResult) -> dict[str, object]:
    return {"corrected": m.corrected, "margin_before": m.margin_before,
            "margin_after": m.margin_after, "asymptote_margin_before": m.asymptote_before,
            "asymptote_margin_after": m.asymptote_after, "worst_omega_rad_s": m.worst_omega,
            "relative_change_of_c": m.relative_change,
            "fit_residual_before": m.residual_before, "fit_residual_after": m.residual_after,
            "relative_change_of_fit": m.fit_change,
            "rounds": m.rounds}


def pair_report(p: Any) -> dict[str, object]:  # p: memory.PairMemory (no import circle)
    out: dict[str, object] = {
        "order": p.order, "kernel_fit_error": p.realisation.fit_error,
        "damping_error": p.damping_error, "added_mass_error": p.added_mass_error,
        "kramers_kronig_error": p.kramers_kronig_error, "added_mass_inf": p.added_mass_inf,
        "added_mass_inf_source": p.added_mass_inf_source,
        "added_mass_inf_fitted": p.added_mass_inf_fitted,
        "added_mass_inf_fitted_minus_used_relative":
            (p.added_mass_inf_fitted - p.added_mass_inf) / max(abs(p.added_mass_inf), 1e-300),
        "unconstrained_damping_error": p.unconstrained_damping_error,
        "unconstrained_added_mass_error": p.unconstrained_added_mass_error,
        "unconstrained_kernel_error": p.unconstrained_kernel_error}
    if p.passivity is not None:
        out["passivity"] = {"corrected": p.passivity.corrected,
                            "margin_before": p.passivity.margin_before,
                            "margin_after": p.passivity.margin_after,
                            "worst_omega_rad_s": p.passivity.worst_omega,
                            "relative_change_of_c": p.passivity.relative_change}
    return out


def _share(x: float) -> str:
    """A signed fraction as a percentage, or in e-notation when it rounds to 0.00 %."""
    return f"{x:+.2%}" if abs(x) >= 5e-5 else f"{x:+.1e}"


def notice_corrections(pairs: Sequence[Any],
                        matrix: tuple[MatrixPassivityResult, ...]) -> None:
    """One line naming the pairs / blocks whose realisation was made passive."""
    done = [p for p in pairs if p.passivity is not None and p.passivity.corrected]
    fixed = [m for m in matrix if m.corrected]
    if not done and not fixed:
        return
    parts = [f"{p.name} (min B {p.passivity.margin_before:+.2%} of peak at "
             f"{p.passivity.worst_omega:.3g} rad/s; fit error B {p.unconstrained_damping_error:.2%}"
             f" -> {p.damping_error:.2%}, A {p.unconstrained_added_mass_error:.2%} -> "
             f"{p.added_mass_error:.2%})" for p in done if p.passivity is not None]
    numbers = pairs[0].numbers if pairs else _NUMBERS
    parts += [f"matrix {block_name(m.dofs, numbers)} (min eigenvalue {_share(m.margin_before)} -> "
              f"{_share(m.margin_after)} of peak, at {m.worst_omega:.3g} rad/s; fit residual "
              f"{m.residual_before:.2%} -> {m.residual_after:.2%})" for m in fixed]
    warnings.warn("radiation memory made passive: " + "; ".join(parts),
                  PassivityCorrectionWarning, stacklevel=3)
