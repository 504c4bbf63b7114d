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
* ``autopilot`` - :class:`~gimbalsym.ship.restoring.Autopilot` (PD rudder, rate-limited
  servo): needs yaw free and a rudder coordinate ``delta_r``, which the catalogue models
  do not have, so the run uses the six-DOF model composed with it
  (:func:`autopilot_spec`; :mod:`.ship_autopilot` builds it once into the cache), no
  horizontal springs or dampers.

Under way with surge free the calm-water resistance at the service speed is balanced by
the thrust (:class:`~gimbalsym.ship.restoring.ThrustBalance` of the Holtrop-Mennen hull of
the Queen Mary model, in the tank's fresh water).
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..files import atomic_write_text
from ..hydro.dof_sets import ALL_DOFS, DOFS, check_dofs
from ..paths import cache_dir
from ..provenance import source_hash
from ..ship import restoring as _restoring_module
from ..ship.resistance import FRESH_WATER, queen_mary_model_hull
from ..ship.restoring import Mooring, ThrustBalance, TowPost

__all__ = ["ALL_DOFS", "AUTOPILOT_MODELS", "HORIZONTAL", "RESTORINGS", "SIX_DOF",
           "autopilot_reference", "autopilot_spec", "base_catalogue", "check_dof_set",
           "locked_dofs", "restoring_parameters"]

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

AUTOPILOT_MODELS: Mapping[str, str] = {"ship_6dof": "ship_6dof_autopilot",
                                      "ship_full_gimbal_6dof": "ship_full_gimbal_6dof_autopilot"}
"""Six-DOF catalogue model -> the name of its composed form with the autopilot."""

_AUTOPILOT_DIR = "ship_autopilot"
_AUTOPILOT_FILE = '''"""{name}: {base} with the course-keeping autopilot (written by gimbalsym;
gimbalsym.simulation.ship_autopilot, its stamp below; rewritten when its sources change).

{stamp}
"""

from gimbalsym.simulation.ship_autopilot import definition


def define():
    return definition({base!r})
'''


def _autopilot_stamp(base: str) -> str:
    """What the composed model is made of: the derivations' stamps and the restoring and
    composition code (its user-model hash covers this file only)."""
    here = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for path in (Path(_restoring_module.__file__), here / "ship_autopilot.py",
                 here.parent / "composition.py"):
        h.update(path.read_bytes())
    lines = [f"source-sha256 {n}: {source_hash(n)}" for n in dict.fromkeys((base, "ship_6dof"))]
    return "\n".join([*lines, f"restoring and composition sha256: {h.hexdigest()}"])


def autopilot_reference(base: str) -> str:
    """The model reference ``<cache>/ship_autopilot/<name>.py:define`` of ``base`` with the
    autopilot; its definition file is (re)written when its sources' stamp changed (the
    artefact next to it is then stale: ``gimbalsym regenerate`` the reference, or let
    :func:`.ship_autopilot.ensure_autopilot_model` do it)."""
    name = AUTOPILOT_MODELS[base]
    path = cache_dir() / _AUTOPILOT_DIR / f"{name}.py"
    text = _AUTOPILOT_FILE.format(name=name, base=base, stamp=_autopilot_stamp(base))
    try:
        current = path.read_text(encoding="utf-8")
    except OSError:
        current = None
    if current != text:
        atomic_write_text(path, text)
    return f"{path}:define"


def base_catalogue(catalogue: str) -> str:
    """The catalogue model a run's model is: itself, or the base of an autopilot model."""
    stem = Path(catalogue.rpartition(":")[0]).stem if ":" in catalogue else catalogue
    return next((b for b, n in AUTOPILOT_MODELS.items() if n == stem), catalogue)


def autopilot_spec(spec: Any, restoring: str) -> Any:
    """``spec`` (a :class:`~.ship_configs.RunSpec`) running the autopilot model of its
    six-DOF model under ``restoring = 'autopilot'``; ``spec`` itself otherwise."""
    if restoring != "autopilot" or spec.catalogue not in AUTOPILOT_MODELS:
        return spec
    return replace(spec, catalogue=autopilot_reference(spec.catalogue))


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
                         f"(the six-DOF models {', '.join(AUTOPILOT_MODELS)} run with it)")
    out: dict[str, float] = {}
    if restoring in ("tow-post", "mooring"):
        out |= (TowPost() if restoring == "tow-post" else Mooring()).springs()
    elif restoring == "autopilot":  # the rudder holds yaw; no springs or dampers
        out |= Mooring(surge_stiffness=0.0, sway_stiffness=0.0, yaw_stiffness=0.0,
                       surge_damping=0.0, sway_damping=0.0, yaw_damping=0.0).springs()
    if speed != 0.0 and "surge" in dofs:
        if ship not in _HULLS:
            raise InputError(f"ship = {ship!r} has no hull form for the resistance that "
                             f"balances the thrust under way with surge free; valid ships "
                             f"{sorted(_HULLS)}, or leave surge out of the DOF set")
        out |= ThrustBalance.from_holtrop(_HULLS[ship](), speed,
                                          water=FRESH_WATER).parameters()
    return out
