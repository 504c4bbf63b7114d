"""Ship responses: conventions, the RAO container and the thesis transfer functions.

The public face of four small modules, one concept each:

* :mod:`gimbalsym.waves.headings` (one floor below) -- thesis heading ``mu`` <-> Capytaine
  wave direction ``beta = -mu``;
* :mod:`.raos` -- the RAO container (Capytaine's conventions), DOF labels, port-starboard
  mirror;
* :mod:`.interpolation` -- :func:`raos_at`, linear in frequency, periodic in direction;
* :mod:`.transfer` -- the thesis transfer functions (Eqs. 3.45-3.50).

File import and export are :mod:`.rao_io`.
"""

from __future__ import annotations

from ..waves.headings import heading_to_wave_direction, unique_directions, wave_direction_to_heading
from .interpolation import raos_at
from .raos import (
    DOF_NAMES,
    MIRROR_SIGN,
    RAO_DIMS,
    ROTATIONS,
    TRANSLATIONS,
    canonical_dof,
    combine_raos,
    make_raos,
    mirror_raos,
    validate_raos,
)
from .transfer import raos_from_transfer_functions, transfer_functions

__all__ = [
    "DOF_NAMES",
    "MIRROR_SIGN",
    "RAO_DIMS",
    "ROTATIONS",
    "TRANSLATIONS",
    "canonical_dof",
    "combine_raos",
    "heading_to_wave_direction",
    "make_raos",
    "mirror_raos",
    "raos_at",
    "raos_from_transfer_functions",
    "transfer_functions",
    "unique_directions",
    "validate_raos",
    "wave_direction_to_heading",
]
