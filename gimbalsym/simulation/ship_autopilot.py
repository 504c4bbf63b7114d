"""The six-DOF ship models with a course-keeping autopilot, composed and generated once.

``--restoring autopilot`` needs a rudder coordinate ``delta_r``, which the catalogue's
six-DOF models (a mooring and a thrust balance) do not have.  The library composes it
(:class:`~gimbalsym.ship.restoring.Autopilot` in
:func:`~gimbalsym.composition.catalogue_ship`, derivations/ship_6dof.py): this module
builds that model for ``ship_6dof`` and ``ship_full_gimbal_6dof`` with all six DOFs (the
run locks those outside its set), the restoring ``(Mooring(0, ...), ThrustBalance(),
Autopilot())`` - every horizontal spring and damper at zero (``--set k22_r=...`` adds
one), the thrust balance under way, the autopilot's defaults - and writes it as a user
model in the cache (:func:`.ship_dofs.autopilot_reference`), derived and generated at the
first use and whenever its sources change (its stamp covers them).

Imports sympy: the command line loads it only to build a missing or stale artefact.
"""

from __future__ import annotations

from typing import Any

from ..composition import catalogue_ship
from ..errors import MissingArtefactError, StaleArtefactError
from ..numeric.loader import read_artefact
from ..paths import import_derivation
from ..ship.restoring import Autopilot, Mooring, ThrustBalance
from ..user_artefacts import regenerate_user
from ..user_models import resolve_model
from .ship_dofs import ALL_DOFS, AUTOPILOT_MODELS, autopilot_reference

__all__ = ["AUTOPILOT_RESTORING", "definition", "ensure_autopilot_model"]

AUTOPILOT_RESTORING = (Mooring(surge_stiffness=0.0, sway_stiffness=0.0, yaw_stiffness=0.0,
                               surge_damping=0.0, sway_damping=0.0, yaw_damping=0.0),
                       ThrustBalance(), Autopilot())
"""The composed models' restoring: no horizontal springs or dampers (their parameters stay,
at zero), the thrust balance, the course-keeping autopilot."""


def definition(base: str) -> Any:
    """The :class:`~gimbalsym.symbolic.ModelDefinition` of ``base`` with the autopilot
    (``base`` one of :data:`.ship_dofs.AUTOPILOT_MODELS`)."""
    name = AUTOPILOT_MODELS[base]
    if base == "ship_6dof":
        return import_derivation("ship_6dof").define(ALL_DOFS, AUTOPILOT_RESTORING, name=name)
    ship = catalogue_ship("ship_6dof", dofs=ALL_DOFS, restoring=AUTOPILOT_RESTORING)
    return import_derivation("ship_full_gimbal_6dof").compose_on(ship, name=name)


def ensure_autopilot_model(base: str) -> str:
    """The model reference of ``base`` with the autopilot, its artefact derived and
    generated if missing or stale (about a minute; then cached, loaded as any model)."""
    ref = autopilot_reference(base)
    try:
        read_artefact(ref)
    except (MissingArtefactError, StaleArtefactError):
        regenerate_user(resolve_model(ref))
    return ref
