"""Optimal PTO damping over the nonlinear periodic steady state (CasADi + IPOPT).

One NLP per operating point (or one NLP over several *scenarios* sharing the design,
for a frequency band): the periodic response over one excitation period is
discretised by direct collocation (Legendre points, ``degree`` per interval,
``n_intervals`` intervals, time normalised by the period ``T = 2 pi / W``) with the
periodicity condition ``x(T) = x(0)``.  The excitation phase is fixed by the harmonic
base motion of thesis eqs. 5.28-5.31, so the periodic orbit is isolated.

Decision variables
------------------
``pto="linear"``
    the linear PTO damping ``c_pto_<q> >= 0`` [N m s/rad] of each axis;
``pto="generator"``
    the load resistance ``R_load_<q> >= 0`` [ohm] of the datasheet generator
    (``n_gen_<q>`` generators per joint, default 1; Maxon DCX22L + 44:1 gearhead);
``pto="reactive"``
    a free PTO torque history per axis (the complex-conjugate / reactive control
    upper bound of thesis Section 2.1.4);

plus optional extra model parameters (co-design: pendulum length, mass).

Objectives
----------
``"mechanical"`` the mean PTO (joint) power ``P_pto`` [W]; ``"electrical"`` the mean
power dissipated in the load resistors ``P_load`` [W] (generator only).

Constraints (each optional, see :class:`Limits`)
-------------------------------------------------
swing angle ``|q| <= max_angle``; generator speed ``N |qd| <= max_motor_speed``;
gearhead output torque ``|tau_pto| <= max_peak_torque`` (intermittent) and
``rms(tau_pto) <= max_rms_torque`` (continuous), on every PTO axis.

Coulomb friction enters in the model's smooth form ``tau_c tanh(qd / w)``; the NLP
uses ``friction_width`` ``w`` (default 0.05 rad/s, replacing the model's 1e-3 rad/s
which collocation cannot resolve).  Verification simulations must use the same
parameter vector (:attr:`PTOOptimum.parameters`).

If the constraints cannot be met, a feasibility problem minimising the constraint
violations (slack variables, scaled by each limit) is solved and the violated
constraints are reported by name and amount.

Modules: :mod:`.scenario` (operating point), :mod:`.limits` (limits, constraint
groups), :mod:`.design` (decision variables), :mod:`.transcription` (collocation NLP),
:mod:`.guess` (linear-response start), :mod:`.problem` (solve strategy),
:mod:`.postprocess` and :mod:`.result` (the optimum), :mod:`.shooting` (CVODES check).
This module is the one-call face, :func:`optimise_pto`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ..errors import InputError
from ..excitation import HarmonicExcitation
from ..numeric.model import NumericModel
from .design import OBJECTIVES, PTO_KINDS, DesignVariable
from .limits import DEFAULT_LIMITS, NO_LIMITS, Limits
from .problem import FRICTION_WIDTH_RANGE, PTOProblem
from .result import ConstraintReport, PTOOptimum
from .scenario import Scenario

__all__ = ["DEFAULT_LIMITS", "FRICTION_WIDTH_RANGE", "NO_LIMITS", "OBJECTIVES", "PTO_KINDS",
           "ConstraintReport", "DesignVariable", "Limits", "PTOOptimum", "PTOProblem",
           "Scenario", "optimise_pto"]


def optimise_pto(
    model: NumericModel,
    excitation: HarmonicExcitation | None = None,
    *,
    frequency_hz: float | None = None,
    amplitude: float | None = None,
    heading_deg: float = 0.0,
    vertical_amplitude: float = 0.0,
    parameters: Mapping[str, float] | None = None,
    pto: str = "linear",
    objective: str = "mechanical",
    axes: Sequence[str] | None = None,
    limits: Limits | None = None,
    n_intervals: int = 40,
    degree: int = 3,
    friction_width: float | None = 0.05,
    initial: Mapping[str, float] | None = None,
    verify: bool = True,
) -> PTOOptimum:
    """Optimal PTO for one harmonic operating point (builds a :class:`PTOProblem`).

    Parameters
    ----------
    model
        Catalogue model with pivot inputs.
    excitation
        The base motion, e.g. ``HarmonicExcitation(amplitude=0.01, frequency_hz=0.9,
        heading_deg=45)``; or give the next four instead.
    frequency_hz, amplitude, heading_deg, vertical_amplitude
        Excitation [Hz, m, deg, m] (thesis eqs. 5.28-5.31) when ``excitation`` is None.
    parameters
        Fixed parameter overrides.
    pto, objective, axes, limits, n_intervals, degree, friction_width
        See :class:`PTOProblem`.
    initial
        Initial design values.
    verify
        Re-simulate by shooting and classify Floquet stability.
    """
    if excitation is not None:
        if frequency_hz is not None or amplitude is not None:
            raise InputError("give either an excitation or frequency_hz/amplitude, not both")
        point = Scenario.of(excitation)
    elif frequency_hz is None or amplitude is None:
        raise InputError("optimise_pto needs an excitation or both frequency_hz [Hz] and "
                         "amplitude [m]")
    else:
        point = Scenario(frequency_hz=frequency_hz, amplitude=amplitude,
                         heading_deg=heading_deg, vertical_amplitude=vertical_amplitude)
    prob = PTOProblem(model, parameters=parameters, pto=pto, objective=objective, axes=axes,
                      limits=limits, n_intervals=n_intervals, degree=degree,
                      friction_width=friction_width)
    return prob.solve(point, initial=initial, verify=verify)
