"""The output step of an irregular sea met under way (``sea-simulate``, ``power-matrix``
and ``harvest --time-domain``): one check, imported at start-up (its heavy imports are
local, run only when it is called)."""

from __future__ import annotations

import argparse
import math

from ..errors import InputError
from ._options import irregular_step

__all__ = ["check_irregular_step"]


def check_irregular_step(args: argparse.Namespace, *, speed: float, heading_deg: float
                         ) -> None:
    """Under way an irregular sea's components inside the data (up to ``--omega-max``) are
    met up to a higher encounter frequency (head seas): the output step must resolve it,
    before any work (one line naming ``--dt-s`` and what to lower)."""
    import numpy as np

    from ..constants import G
    from ..harvest.hydro_source import harvest_omega
    from ..simulation.ship_settings import resolve_hydro_source
    from ..simulation.steps import MIN_STEPS_PER_PERIOD
    from ..waves.encounter import encounter_frequency

    if speed == 0.0:
        return
    w = harvest_omega(resolve_hydro_source(args.hydro_source), omega_min=args.omega_min,
                      omega_max=args.omega_max, n_omega=args.n_omega)
    a = speed * math.cos(math.radians(heading_deg)) / G  # omega_e = omega - a omega^2
    grid = [w[0], w[-1]] + ([1.0 / (2.0 * a)] if a > 0 and w[0] < 1 / (2 * a) < w[-1] else [])
    we = float(np.max(encounter_frequency(np.array(grid), speed=speed,
                                          heading_deg=float(heading_deg) % 360.0)))
    dt, _ = irregular_step(args)
    limit = 2.0 * math.pi / (MIN_STEPS_PER_PERIOD * we)
    if dt > limit * (1 + 1e-12):
        raise InputError(f"--dt-s {dt:g} s is too coarse under way: the sea's components up "
                         f"to {w[-1]:g} rad/s are met up to {we:.4g} rad/s "
                         f"(speed {speed:g} m/s, heading {heading_deg:g} deg); valid range "
                         f"(0, {limit:.4g}] s ({MIN_STEPS_PER_PERIOD} steps per period), or a "
                         f"lower --omega-max")
