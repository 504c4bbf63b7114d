"""The thesis's post-hoc generated power of the B cases (eqs 5.18-5.19).

The thesis computed the generator power from the simulated speed afterwards,
``P = (k_e N qd)^2 / R_t``, without feeding the generator torque back into the
dynamics (``pto_mode="thesis"`` of :mod:`.campaign`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from .results import _from, _mean, _window, steady_window

__all__ = ["thesis_power", "thesis_power_factor"]


def thesis_power_factor(parameters: Mapping[str, float]) -> float:
    """``(k_e N)^2 / R_t`` [W*s^2/rad^2] of eqs 5.18-5.19 (``P = factor * qd^2``).

    ``V = n u / k_n`` with ``n = 60 qd / (2 pi)`` [rpm] and ``u = N`` gives
    ``V = k_e N qd`` with ``k_e = 60 / (2 pi k_n)``; ``P = V^2 / R_t``.  ``parameters``
    is a model parameter mapping with ``k_n`` [rpm/V], ``N_gear`` [-] and ``R_t`` [ohm].
    """
    k_e = 60.0 / (2.0 * math.pi * float(parameters["k_n"]))
    return (k_e * float(parameters["N_gear"])) ** 2 / float(parameters["R_t"])


def thesis_power(sim, *, window: float | None = None) -> dict[str, float]:
    """The thesis's post-hoc generated power of a run (eqs 5.18-5.19).

    Returns ``mean_P_thesis_<q>`` per coordinate and the total ``mean_P_thesis`` [W]:
    the mean over the last ``window`` seconds (default: the whole excitation periods of
    :func:`~.results.steady_window`, as :func:`~.results.steady_state`) of
    ``(k_e N qd)^2 / R_t`` computed from the simulated speed, with ``k_n``, ``N_gear``,
    ``R_t`` from the run's parameters.  It is
    *not* an energy flow of the simulated dynamics unless the generator torque is in
    them (``pto_mode="connected"``, where it equals ``mean_P_elec_<q>``).
    """
    m = sim.system.model
    factor = thesis_power_factor(m.parameter_dict(sim.p))
    window = steady_window(sim) if window is None else window
    _window(sim.t, window)  # checks the run covers it
    t0 = float(sim.t[-1]) - float(window)
    out: dict[str, float] = {}
    for i, c in enumerate(m.coordinates):
        qd = sim.x[:, m.n_q + i]
        out[f"mean_P_thesis_{c}"] = _mean(*_from(sim.t, factor * qd * qd, t0))
    out["mean_P_thesis"] = float(sum(out[f"mean_P_thesis_{c}"] for c in m.coordinates))
    return out
