"""Capytaine's mesh-resolution warnings of a BEM run as one line of gimbalsym's own.

Capytaine checks every batch it solves and logs a three-line warning when the largest panel's
radius exceeds an eighth of a wavelength.  :mod:`gimbalsym.hydro.bem` solves one batch per
wave frequency, so a cold BEM over 1-12 rad/s printed that warning once per frequency above
about 10 rad/s (panel 0.12 m; the known limit of the harvest's data,
:data:`gimbalsym.harvest.hydro_source.BEM_OMEGA_MAX`).  :func:`quiet_mesh_resolution` drops
those records while a batch is solved (here or on a Dask worker) and
:func:`mesh_resolution_note` states the same check once for the whole frequency set.  Capytaine's
other warnings (water depth, irregular frequencies) pass unchanged.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator, Sequence
from typing import Any

__all__ = ["CAPYTAINE_CHECKS_LOGGER", "mesh_resolution_note", "quiet_mesh_resolution"]

CAPYTAINE_CHECKS_LOGGER = "capytaine.bem.problems_checks"
"""The logger of Capytaine's pre-solve checks."""

_PREFIX = "Mesh resolution for"


class _DropMeshResolution(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        return not str(record.msg).startswith(_PREFIX)


@contextlib.contextmanager
def quiet_mesh_resolution() -> Iterator[None]:
    """Drop Capytaine's per-batch mesh-resolution warnings inside the block."""
    logger = logging.getLogger(CAPYTAINE_CHECKS_LOGGER)
    drop = _DropMeshResolution()
    logger.addFilter(drop)
    try:
        yield
    finally:
        logger.removeFilter(drop)


def mesh_resolution_note(problems: Sequence[Any]) -> str | None:
    """One line for the problems whose wavelength the mesh may not resolve (Capytaine's test).

    Parameters
    ----------
    problems : sequence of capytaine problems
        The run's radiation and diffraction problems.

    Returns
    -------
    str or None
        The note, or ``None`` when every wavelength is at least 8 panel radii.
    """
    risky = [pb for pb in problems if 0.0 < pb.wavelength < pb.body.minimal_computable_wavelength]
    if not risky:
        return None
    omega = sorted({float(pb.omega) for pb in risky})
    n_all = len({float(pb.omega) for pb in problems})
    radius = max(float(pb.body.mesh_including_lid.faces_radiuses.max()) for pb in risky)
    shortest = min(pb.wavelength for pb in risky)
    return (f"mesh resolution: the largest panel radius {radius:.3f} m exceeds wavelength/8 "
            f"(down to {shortest / 8:.3f} m) at {len(omega)} of {n_all} wave frequencies, "
            f"omega {omega[0]:g}-{omega[-1]:g} rad/s (Capytaine's check)")
