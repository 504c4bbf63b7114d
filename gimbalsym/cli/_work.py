"""The CLI's work and memory limits (docs/cli.md, "Work limits"): refused before any work
unless ``--allow-large-runs`` is given.  Re-exported by :mod:`._options`."""

from __future__ import annotations

import argparse
import math
from typing import Any

from ..errors import InputError

MAX_SUBSTEPS = 1000
"""Largest ``--substeps`` accepted (10 is converged; 1000 is already 100x the work)."""

MAX_STEPS = 50_000_000
"""Largest number of RK4 steps (all runs together) a command starts without complaint."""

MAX_SAMPLES = 500_000
"""Largest number of output samples (all runs together) a command keeps without complaint."""

BYTES_PER_SAMPLE = 4.6e3
"""Measured peak memory per output sample of a simulate run [bytes] (full_gimbal, 1e6
samples: 4.5 GB), which the integrators' estimate undercounts."""


def check_work(steps: float, samples: float = 0.0, *, allow: bool = False) -> None:
    """Refuse, before starting, more than :data:`MAX_STEPS` integration steps or
    :data:`MAX_SAMPLES` output samples (all runs together) unless ``allow`` is true
    (``--allow-large-runs``)."""
    if allow:
        return
    fix = "or pass --allow-large-runs to lift this limit"
    if not steps <= MAX_STEPS:
        raise InputError(f"the requested runs need {steps:.3g} integration steps; the limit "
                         f"is {MAX_STEPS:.3g} (shorten --duration-s or use fewer --substeps, "
                         f"frequencies or angles, {fix})")
    if not samples <= MAX_SAMPLES:
        raise InputError(f"the requested runs keep {samples:.3g} output samples (about "
                         f"{samples * BYTES_PER_SAMPLE / 2**30:.2g} GiB of memory); the limit "
                         f"is {MAX_SAMPLES:.3g} (shorten --duration-s or raise --dt-s, {fix})")


def add_allow_large(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--allow-large-runs", action="store_true",
                        help=f"lift the work limits ({MAX_STEPS:.3g} integration steps, "
                             f"{MAX_SAMPLES:.3g} output samples held at once): for deliberate "
                             "long or finely sampled runs")


def work_limits(allow: bool) -> Any:
    """The integrators' :class:`~gimbalsym.simulation.steps.WorkLimits` for the CLI: their
    refusals name ``--allow-large-runs``, which lifts the step and memory limits."""
    from ..simulation.steps import WorkLimits

    hint = "pass --allow-large-runs to override"
    if allow:
        return WorkLimits(max_substeps=MAX_SUBSTEPS, max_memory_bytes=math.inf,
                          max_steps=math.inf, hint=hint)
    return WorkLimits(hint=hint)
