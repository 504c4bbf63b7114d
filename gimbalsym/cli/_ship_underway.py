"""The ship under way on the ship commands: speed, DOF set and horizontal restoring.

``ship-simulate``, ``ship-sweep``, ``ship-power`` and ``sea-simulate`` take
``--speed-kn V`` | ``--speed-m-s U`` (:func:`._ship_options.add_speed`, the one
definition ``power-matrix`` and ``harvest`` use), ``--dofs LIST`` and ``--restoring
NAME`` (docs/cli.md).  :func:`check_underway` is the one cross-option rule, before any
work: a speed inside the trusted Froude range of the hydrodynamic source
(:func:`.power_matrix.check_speeds`), a DOF set the model takes, a restoring the DOF set
needs, and the library's own refusals (six DOFs under way, until the sway-yaw speed
terms exist) passed through in one line.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from typing import Any

from ..errors import InputError
from ._encounter_step import check_irregular_step  # noqa: F401 - sea-simulate's
from ._ship_options import add_speed, speed_from_args, speed_option
from .power_matrix import check_speeds

__all__ = ["RESTORINGS", "add_underway", "campaign_model", "check_underway",
           "dofs_from_args", "underway_attrs"]

# The library's names, spelled here so that ``--help`` imports neither the simulation nor
# the hydro package (tests/cli/test_ship_underway_cli.py checks they agree):
#: :data:`gimbalsym.simulation.ship_settings.RESTORINGS`.
RESTORINGS = ("tow-post", "mooring", "autopilot")
#: :data:`gimbalsym.hydro.dof_sets.DOFS` and :data:`~gimbalsym.hydro.dof_sets.ALL_DOFS`.
DOFS = ("heave", "roll", "pitch")
ALL_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")

#: Models whose six-DOF one-Lagrangian form exists
#: (:data:`gimbalsym.simulation.ship_dofs.SIX_DOF`; checked by the same test).
SIX_DOF = {"ship_full_gimbal": "ship_full_gimbal_6dof"}


def add_underway(parser: argparse.ArgumentParser, *, six_dof: bool) -> None:
    """``--speed-kn``/``--speed-m-s``, ``--dofs`` and ``--restoring`` (``six_dof``: the
    command runs the six-DOF ship, so say which models take more than three DOFs)."""
    add_speed(parser, profile=False)
    which = ("ship_full_gimbal (and its bare/locked runs) takes any set containing "
             "heave, roll and pitch, e.g. " + ",".join(ALL_DOFS) + "; the other models "
             "heave,roll,pitch only" if six_dof else "this command runs heave,roll,pitch "
             "only")
    parser.add_argument("--dofs", default=",".join(DOFS), metavar="LIST",
                        help=f"ship degrees of freedom, comma-separated names of "
                             f"{','.join(ALL_DOFS)} (default {','.join(DOFS)}: the thesis's "
                             f"tow post holds surge, sway and yaw); {which}")
    restoring = ("horizontal restoring of surge, sway, yaw in --dofs: tow-post (default, "
                 "the thesis's post 0.25 m forward of the CG as stiff springs k11_r = k22_r "
                 "= 5e4 N/m, k66_r = 1e4 N m/rad), mooring (soft springs 20 N/m, 5 N m/rad "
                 "and dampers), autopilot (yaw free: a PD rudder, rate-limited; the model composed "
                 "with it is built once into the cache); their parameters "
                 "with --set k11_r=... (docs/ship_6dof.md)" if six_dof else
                 "horizontal restoring: tow-post only here (default: the thesis's post holds "
                 "surge, sway and yaw of the heave-roll-pitch ship); recorded in the output")
    parser.add_argument("--restoring", choices=RESTORINGS, default="tow-post", help=restoring)


def dofs_from_args(args: argparse.Namespace) -> tuple[str, ...]:
    """The ``--dofs`` set in matrix order (one-line error naming the value)."""
    from ..hydro.dof_sets import check_dofs

    text = str(getattr(args, "dofs", ",".join(DOFS)))
    names = tuple(d.strip() for d in text.split(",") if d.strip())
    try:
        return check_dofs(names)
    except InputError:
        raise InputError(f"--dofs {text!r} is not a DOF set; give distinct names of "
                         f"{','.join(ALL_DOFS)}, comma-separated") from None


def _valid_sets(model: str) -> str:
    three = ",".join(DOFS)
    if model in SIX_DOF:
        return (f"{three}, or any set of {','.join(ALL_DOFS)} containing heave, roll and "
                f"pitch (e.g. {','.join(ALL_DOFS)})")
    return f"{three} only"


def campaign_model(model: str, dofs: tuple[str, ...]) -> str:
    """The library model of ``model`` in DOF set ``dofs`` (the six-DOF form beyond the
    three; :func:`check_underway` has refused the models without one)."""
    return model if dofs == DOFS else SIX_DOF[model]


def check_underway(args: argparse.Namespace, *, models: Sequence[str], six_dof: bool = True,
                   froude: bool = True, length_ratio: float = 1.0
                   ) -> tuple[float, tuple[str, ...], str]:
    """``(speed [m/s], DOF set, restoring)`` of the options, or a one-line ``InputError``.

    ``models``: the ``--model`` values the DOF set must suit (the three-DOF set only for
    every model but :data:`SIX_DOF`'s; ``six_dof=False``: for every model, the command
    runs heave-roll-pitch only).  The speed's Froude number must be inside the
    ``--hydro-source``'s trusted range (``froude=False``: the command checks its own
    source's), and the library's hydrodynamics must take the DOF set at that speed (its
    own refusal, passed through).  ``length_ratio`` R: the speed given is the full-size
    ship's, the model runs at ``U / sqrt(R)`` (Froude scaling), which is returned.
    """
    from ..ship.catalogue import get_ship
    from ..ship.hydrodynamics import from_analytic
    from ..simulation.ship_dofs import check_dof_set

    speed = speed_from_args(args) / math.sqrt(length_ratio)
    dofs = dofs_from_args(args)
    restoring = str(getattr(args, "restoring", "tow-post"))
    for m in models:
        if dofs != DOFS and (m not in SIX_DOF or not six_dof):
            valid = _valid_sets(m) if six_dof else (
                f"{','.join(DOFS)} only (this command's ship is heave-roll-pitch)")
            raise InputError(f"--dofs {','.join(dofs)} is not a DOF set of {m} here; valid "
                             f"sets: {valid}")
    for option, value, rest in (("--dofs", ",".join(dofs), "tow-post"),
                                ("--restoring", restoring, restoring)):
        try:
            check_dof_set(dofs, rest)
        except InputError as exc:
            raise InputError(f"{option} {value}: {exc}") from None
    if speed != 0.0 and froude:
        check_speeds(args, [speed])
    if speed != 0.0 and dofs != DOFS:
        try:  # the library's rule for the DOF set under way (its data, either source)
            from_analytic(get_ship(args.ship).replace(speed=speed), omega=[1.0],
                          heading_deg=[180.0], dofs=dofs)
        except InputError as exc:
            raise InputError(f"--dofs {','.join(dofs)} with {speed_option(args)}: "
                             f"{' '.join(str(exc).split())}") from None
    return speed, dofs, restoring


def check_encounter(args: argparse.Namespace, *, speed: float, frequencies_hz: Any,
                    headings_deg: Any, window_s: float) -> None:
    """Every regular wave met inside the ``--hydro-source``'s frequency range and at least
    once per period of the steady-state window (one line naming the wave)."""
    from ..harvest.hydro_source import ANALYTIC_OMEGA_MAX, BEM_OMEGA_MAX
    from ..simulation.ship_settings import resolve_hydro_source
    from ..waves.encounter import encounter_frequency

    if speed == 0.0:
        return
    source = resolve_hydro_source(args.hydro_source)
    top = BEM_OMEGA_MAX if source == "capytaine" else ANALYTIC_OMEGA_MAX
    low = 2.0 * math.pi / window_s
    for f in frequencies_hz:
        for h in headings_deg:
            we = float(encounter_frequency(2.0 * math.pi * f, speed=speed,
                                           heading_deg=float(h) % 360.0))
            where = (f"the {f:g} Hz wave at --wave-heading-deg {h:g} is met at encounter "
                     f"frequency {we:.4g} rad/s ({speed_option(args)})")
            if we > top:
                raise InputError(f"{where}, outside the {source} data; valid range "
                                 f"(0, {top:g}] rad/s")
            if we < low:
                raise InputError(f"{where}, less than one period in the {window_s:g} s "
                                 f"steady-state window; valid range [{low:.4g}, {top:g}] "
                                 f"rad/s")


def underway_attrs(speed: float, dofs: tuple[str, ...], restoring: str) -> dict[str, Any]:
    """The attributes every output file records: speed [m/s], DOF set, restoring."""
    return {"speed_m_s": float(speed), "dofs": ",".join(dofs),
            "restoring": restoring if dofs != DOFS else f"{restoring} (rigid: {','.join(DOFS)})"}
