"""The ship's DOF set and horizontal restoring of a Chapter 6 run (issue 19 §2).

The thesis's ship is held by a tow post in surge, sway and yaw (Section 6.2.4): the
heave-roll-pitch DOF set, today's three-DOF models.  A run whose
:class:`~.ship_settings.ShipCampaignSettings` free the ship in more DOFs runs the
one-Lagrangian six-DOF model (``ship_full_gimbal_6dof``, bare ``ship_6dof``) with the DOFs
outside the set locked (the rigid post; locked, the six-DOF models are the three-DOF ones
to 1e-12, ``tests/symbolic/test_ship_6dof.py``) and the chosen horizontal restoring set
by its parameters (:mod:`gimbalsym.ship.restoring`):

* ``tow-post`` - :class:`~gimbalsym.ship.restoring.TowPost` (the thesis's post as stiff
  springs 0.25 m forward of the CG);
* ``mooring`` - :class:`~gimbalsym.ship.restoring.Mooring` (soft springs and dampers);
* ``autopilot`` - needs a rudder coordinate, which the catalogue models do not have:
  refused in one line naming how to compose one (docs/ship_6dof.md).

Under way with surge free the calm-water resistance at the service speed is balanced by
the thrust (:class:`~gimbalsym.ship.restoring.ThrustBalance` of the Holtrop-Mennen hull of
the Queen Mary model, in the tank's fresh water).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..errors import InputError
from ..hydro.dof_sets import ALL_DOFS, DOFS, check_dofs
from ..ship.resistance import FRESH_WATER, queen_mary_model_hull
from ..ship.restoring import Mooring, ThrustBalance, TowPost

__all__ = ["HORIZONTAL", "RESTORINGS", "SIX_DOF", "check_dof_set", "locked_dofs",
           "restoring_parameters"]

RESTORINGS: tuple[str, ...] = ("tow-post", "mooring", "autopilot")
"""Horizontal restoring of a ship free in surge, sway or yaw: the thesis's tow post
(default; with the heave-roll-pitch DOF set it is the rigid post that removes surge, sway
and yaw), a soft mooring, or a course-keeping autopilot."""

#: Coordinates of the horizontal DOFs of the six-DOF models.
HORIZONTAL: Mapping[str, str] = {"surge": "x_s", "sway": "y_s", "yaw": "psi_s"}

SIX_DOF: Mapping[str, str] = {"ship_full_gimbal": "ship_full_gimbal_6dof"}
"""The three-DOF model of the Chapter 6 grid -> its six-DOF model (one Lagrangian).  The
thesis's coupled model ``ship_gimbal_2dof`` is not extended (its pendulum moments leave out
the horizontal pivot forces, docs/ship_6dof.md), nor are the one-way models (the bare
hull's heave-roll-pitch RAO) or user models composed on ``ship_3dof``."""

#: Ships whose hull form the resistance (thrust balance) is known for.
_HULLS = {"hms_queen_mary_model": queen_mary_model_hull}


def check_dof_set(dofs: Any, restoring: str) -> tuple[str, ...]:
    """``dofs`` in matrix order if it is a ship DOF set that ``restoring`` suits; one-line
    ``InputError`` otherwise."""
    d = check_dofs(dofs)
    if not set(DOFS) <= set(d):
        raise InputError(f"dofs = {','.join(d)} is not a ship DOF set; valid sets contain "
                         f"heave, roll and pitch (the hydrostatics), e.g. {','.join(DOFS)} "
                         f"or {','.join(ALL_DOFS)}")
    if restoring not in RESTORINGS:
        raise InputError(f"restoring = {restoring!r} is not valid; valid {RESTORINGS}")
    if restoring != "tow-post" and d == DOFS:
        raise InputError(f"restoring = {restoring!r} needs surge, sway or yaw in the DOF set; "
                         f"with {','.join(DOFS)} the thesis's tow post holds the ship "
                         f"(valid: tow-post)")
    if restoring == "autopilot" and "yaw" not in d:
        raise InputError(f"restoring = 'autopilot' keeps the course: it needs yaw in the DOF "
                         f"set, got {','.join(d)}")
    return d


def locked_dofs(model: Any, dofs: tuple[str, ...]) -> tuple[str, ...]:
    """Coordinates of ``model`` (a numeric model) of the horizontal DOFs outside ``dofs``.

    A six-DOF model runs on six-DOF data (:func:`~.ship_settings.hydrodynamics` gives
    them for a set beyond heave, roll, pitch); with the heave-roll-pitch set it is its
    three-DOF model, which is what runs (one-line ``InputError`` naming it).
    """
    if dofs == DOFS and any(q in model.coordinates for q in HORIZONTAL.values()):
        three = {v: k for k, v in SIX_DOF.items()}.get(model.name, "ship_3dof")
        raise InputError(f"model {model.name!r} is the ship free in six DOFs; with dofs "
                         f"{','.join(DOFS)} run {three!r} (the same model, surge, sway and "
                         f"yaw locked), or give dofs beyond heave, roll, pitch")
    return tuple(q for d, q in HORIZONTAL.items() if d not in dofs and q in model.coordinates)


def restoring_parameters(model: Any, *, dofs: tuple[str, ...], restoring: str,
                         speed: float, ship: str) -> dict[str, float]:
    """Parameters of the horizontal restoring of a six-DOF ``model`` (none for a model
    without surge, sway and yaw)."""
    if not any(q in model.coordinates for q in HORIZONTAL.values()):
        return {}
    if restoring == "autopilot" and "delta_r" not in model.coordinates:
        raise InputError(f"restoring = 'autopilot' needs a rudder coordinate delta_r, which "
                         f"model {model.name!r} has not; valid for it: tow-post, mooring "
                         f"(an autopilot ship: compose catalogue_ship('ship_6dof', "
                         f"restoring=(Autopilot(), ...)), docs/ship_6dof.md)")
    out: dict[str, float] = {}
    if restoring in ("tow-post", "mooring"):
        out |= (TowPost() if restoring == "tow-post" else Mooring()).springs()
    if speed != 0.0 and "surge" in dofs:
        if ship not in _HULLS:
            raise InputError(f"ship = {ship!r} has no hull form for the resistance that "
                             f"balances the thrust under way with surge free; valid ships "
                             f"{sorted(_HULLS)}, or leave surge out of the DOF set")
        out |= ThrustBalance.from_holtrop(_HULLS[ship](), speed,
                                          water=FRESH_WATER).parameters()
    return out
