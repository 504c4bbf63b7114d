"""The catalogue's ships as rigid bodies that harvesters can be put on (composition).

:func:`catalogue_ship` gives a catalogue ship model's hull, hydrodynamics and wave inputs
as :class:`~gimbalsym.symbolic.compose.ShipParts` for
:func:`~gimbalsym.symbolic.compose.compose`.  It lives here, not in ``symbolic``, because it
reads the ship's particulars (the symbolic engine depends on no domain package).
"""

from __future__ import annotations

from types import SimpleNamespace

import sympy as sp

from ..constants import G
from ..errors import InputError
from ..paths import import_derivation
from ..specs import positive
from ..symbolic.bodies import RigidBody, inertia_tensor
from ..symbolic.compose import ShipParts
from .catalogue import get_ship

SHIPS = ("ship_3dof",)


def catalogue_ship(name: str = "ship_3dof") -> ShipParts:
    """The rigid ship of a catalogue ship model, for :func:`~gimbalsym.symbolic.compose.compose`.

    ``ship_3dof``: heave ``z_s``, roll ``phi_s``, pitch ``theta_s`` of the complete ship's
    CG O (its mass, inertia and hydrostatics with the harvesters locked at rest), added
    mass, buoyancy, radiation damping and the wave inputs ``F3, F4, F5``, as in
    ``ship_full_gimbal``.  Pivots may lie from the keel up to half a ship length above O,
    within the overall length and beam.
    """
    if name not in SHIPS:
        raise InputError(f"unknown ship model {name!r}; available: {', '.join(SHIPS)}")
    mod = import_derivation(name)
    q = mod.ship_coordinates()
    frame = mod.ship_frame(q)
    m_ship, g = sp.Symbol("m_ship", real=True), sp.Symbol("g", real=True)
    inertia = inertia_tensor(*(sp.Symbol(n, real=True) for n in ("I44", "I55", "I66")))
    T_add, V_b, hydro, P_wave, P_hull = mod.hydrodynamics(q, m_ship, g)
    # the outputs in time functions: compose maps them to the model's plain symbols
    outputs = mod.power_outputs(SimpleNamespace(plain=lambda e: e), P_wave, P_hull,
                                joints=True)
    particulars = get_ship("hms_queen_mary_model")  # the ship of ship_defaults()
    L, B = particulars.length_overall, particulars.beam
    return ShipParts(
        name=name, coordinates=tuple(q), frame=frame,
        bodies=(RigidBody("complete_ship", m_ship, frame, (0, 0, 0), inertia),),
        parameters=mod.ship_specs(mod.ship_defaults())
        | {"g": positive("g", "m/s^2", "gravitational acceleration", G)},
        inputs=tuple(sp.Symbol(n, real=True) for n in mod.WAVE_INPUTS),
        input_specs=mod.wave_inputs(), forces=tuple(hydro), kinetic_energy=T_add,
        potential_energy=V_b, outputs=tuple(outputs), constraints=tuple(mod.ship_constraints()),
        extent=((-L / 2, L / 2), (-B / 2, B / 2), (-particulars.vcg, L / 2)), gravity=g)
