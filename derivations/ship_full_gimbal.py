"""The ship and the two bodies of ``full_gimbal`` in ONE Lagrangian (beyond the thesis).

The ship is the rigid body of ``ship_3dof`` (heave ``z_s``, roll ``phi_s``, pitch
``theta_s`` of the complete ship's CG O, same hydrodynamics and wave inputs).  The
gimbal's pivot is fixed in the ship at ``(x_pp, y_pp, z_pp)`` from O (ship axes); the
outer body turns by ``phi_p`` about the ship's x axis through the pivot and the pendulum
by ``theta_p`` about the outer body's y axis (``R = R_ship R_x(phi_p) R_y(-theta_p)``, as
in ``full_gimbal``), so the joint angles, and the joint losses / PTOs / generators of
``derivations/_common.py`` acting on their rates, are relative to the ship.  The two
bodies are ``full_gimbal``'s general ones (mass, CG offset ``x, y, z`` and full inertia
tensor each, same names and defaults); the kinetic energies go to ``derive`` as a
``RigidBodyLagrangian``, whose body terms come from the body-axes kinematics (TMT
identity) - the expanded Lagrangian of these bodies on a rotating ship is several times
slower to differentiate.

Every weight once.  ``m_ship``, ``I44 .. I66`` and the hydrostatic ``C`` are those of the
complete ship *with the harvester locked at rest* (Table 6.1's 48.98 kg includes it; its
GM_T is that ship's), about its CG O.  The hull (everything rigid: hull, ballast, the
harvester's fixed frame) is written as that complete rigid ship minus the two harvester
bodies frozen at rest::

    T_hull = T(m_ship, diag(I44, I55, I66) at O) - sum_b T(b frozen on the ship)
    V_hull = m_ship g z_s                         - sum_b m_b g z(b frozen)

and the two real bodies are added with their exact kinematics and gravity.  Buoyancy is
``V_b = -m_ship g z_s + 1/2 q^T C_s q`` (displaced volume about O).  With the pendulum
locked at rest the frozen and the real bodies cancel identically and the model is
``ship_3dof``; when it swings, the shift of the system's CG, the gravity torques on the
tilted ship and the inertial coupling come out of the Lagrangian.

Note: the hydrodynamic building blocks are imported from ``ship_3dof``; regenerate both
models when that module changes (the source hash covers only this file and ``_*.py``).
"""

from __future__ import annotations

import sympy as sp

from gimbalsym.constants import G
from gimbalsym.prototype import full_gimbal_parameters, plane
from gimbalsym.specs import ParameterSpec, SignalSpec, nonnegative, positive
from gimbalsym.symbolic import Constraint, Output, RigidBodyLagrangian, build_model, derive
from gimbalsym.symbolic.bodies import RigidBody, inertia_tensor

from ._common import coordinate, joint_elements, relative_to_rest, symbol
from .full_gimbal import _COMPONENTS, _body_specs, _body_symbols, _realisability
from .ship_3dof import (
    WAVE_INPUTS,
    hydrodynamics,
    power_outputs,
    ship_constraints,
    ship_coordinates,
    ship_defaults,
    ship_frame,
    ship_specs,
    wave_inputs,
)

NAME = "ship_full_gimbal"
PIVOT = {"x_pp": -0.141, "y_pp": 0.0, "z_pp": 0.414}  # Table 6.1 [m]


def _pivot_specs() -> dict[str, ParameterSpec]:
    return {n: ParameterSpec(n, "m", f"pendulum pivot {n[0]}-position from the ship's CG "
                             f"(ship axes, Table 6.1)", v) for n, v in PIVOT.items()}


def _inertia_about(point_offset, mass, inertia_cg) -> sp.Matrix:
    """Inertia tensor about a point at ``-point_offset`` from the CG (parallel axes)."""
    r = sp.Matrix(point_offset)
    return sp.Matrix(inertia_cg) + mass * ((r.T * r)[0] * sp.eye(3) - r * r.T)


def _hull_constraints(bodies_at_rest) -> list[Constraint]:
    """The hull (complete ship minus the moving bodies) must be a physical body."""
    m_ship = symbol("m_ship")
    J = sp.diag(*(symbol(n) for n in ("I44", "I55", "I66")))
    m_h = m_ship
    first = sp.zeros(3, 1)
    for m, r, I in bodies_at_rest:
        J -= _inertia_about(r, m, I)
        m_h -= m
        first -= m * sp.Matrix(r)  # hull first moment about O = -(harvester's)
    S = (J.trace() / 2) * sp.eye(3) - J  # hull second moments about O
    out = [Constraint("hull mass m_ship - m_pend - m_outer > 0 (the harvester is part of "
                      "the complete ship's mass)", m_h)]
    for i, a in enumerate("xyz"):
        # second moment about the hull's own CG >= 0, times m_hull: m_h S_ii - first_i^2
        out.append(Constraint(f"hull second moment along {a} about its CG >= 0 (I44, I55, "
                              f"I66 must exceed the harvester's share)",
                              sp.expand(m_h * S[i, i] - first[i] ** 2)))
    return out


def define():
    q = ship_coordinates()
    theta, phi = coordinate("theta_p"), coordinate("phi_p")
    ship = ship_frame(q)
    m_ship, g = symbol("m_ship"), symbol("g")
    pivot = ship.translated([symbol(n) for n in PIVOT], "pivot")
    outer_frame = pivot.rotated("x", phi, "outer")
    pend_frame = outer_frame.rotated("y", -theta, "pendulum")

    m_p, cg_p, I_p = _body_symbols("pend")
    m_o, cg_o, I_o = _body_symbols("outer")
    Ip = inertia_tensor(*(I_p[c] for c in _COMPONENTS))
    Io = inertia_tensor(*(I_o[c] for c in _COMPONENTS))
    rigid_ship = RigidBody("complete_ship", m_ship, ship, (0, 0, 0),
                           inertia_tensor(*(symbol(n) for n in ("I44", "I55", "I66"))))
    bodies = [
        rigid_ship,
        RigidBody("pend_frozen", -m_p, pivot, cg_p, -Ip),
        RigidBody("outer_frozen", -m_o, pivot, cg_o, -Io),
        RigidBody("pendulum", m_p, pend_frame, cg_p, Ip),
        RigidBody("outer", m_o, outer_frame, cg_o, Io),
    ]
    T_add, V_b, hydro, P_wave, P_hull = hydrodynamics(q, m_ship, g)
    V_grav = sp.Add(*(b.potential_energy(g) for b in bodies))
    rest = {c: 0 for c in (*q, theta, phi)}
    V = relative_to_rest(V_grav + V_b, rest)

    f_t, s_t = joint_elements(theta, "theta_p", plane=plane("theta_p", pto=False))
    f_f, s_f = joint_elements(phi, "phi_p", plane=plane("phi_p", pto=False))
    coords = [*q, theta, phi]
    # One Lagrangian sum_b T_b + T_add - V; the bodies' share comes from their body-axes
    # kinematics (TMT identity), which keeps the general bodies cheap to derive.
    eom = derive(RigidBodyLagrangian(tuple(bodies), T_add - V), coords, forces=hydro + f_t + f_f,
                 inputs=[symbol(n) for n in WAVE_INPUTS])

    defaults = full_gimbal_parameters(pto=False)
    specs = (ship_specs(ship_defaults()) | _pivot_specs() | s_t | s_f
             | {"g": positive("g", "m/s^2", "gravitational acceleration", G)}
             | _body_specs("pend", "pendulum body", defaults, massless_ok=True)
             | _body_specs("outer", "outer gimbal body", defaults, massless_ok=True))
    # massless_ok for the pendulum too: m_pend = 0 is the bare-hull reduction
    specs["m_pend"] = nonnegative("m_pend", "kg", "mass of the pendulum body",
                                  defaults["m_pend"])

    pivot_rel = [symbol(n) for n in PIVOT]
    at_rest = [(m_p, [a + b for a, b in zip(pivot_rel, cg_p)], Ip),
               (m_o, [a + b for a, b in zip(pivot_rel, cg_o)], Io)]
    cg = [eom.plain(c) for c in bodies[3].cg_position()]
    # Shift of the system CG relative to where it sits in the ship with the pendulum at rest,
    # in ship axes [m]: sum_b m_b (r_b - r_b,rest) / m_ship.
    Rt = ship.rotation.T
    shift = (m_p * (Rt * (bodies[3].cg_position() - bodies[1].cg_position()))
             + m_o * (Rt * (bodies[4].cg_position() - bodies[2].cg_position()))) / m_ship
    outputs = [Output(SignalSpec(f"cg_{a}", "m", f"pendulum CG position along world {a}"), e)
               for a, e in zip("xyz", cg)]
    outputs += [Output(SignalSpec(f"cg_shift_{a}", "m", f"shift of the system CG along ship "
                                  f"axis {a} from its position at rest"),
                       sp.expand(eom.plain(e))) for a, e in zip("xyz", shift)]
    outputs += power_outputs(eom, P_wave, P_hull, joints=True)
    return build_model(
        name=NAME,
        description="ship rigid body + the two full_gimbal bodies in one Lagrangian, "
                    "wave-driven",
        eom=eom, parameters=specs, inputs=wave_inputs(), forces=f_t + f_f, outputs=outputs,
        constraints=(ship_constraints() + _hull_constraints(at_rest)
                     + _realisability("pendulum", I_p) + _realisability("outer body", I_o)),
        references="beyond the thesis (Chapter 6's coupled system from one Lagrangian; "
                   "ship eqs 6.1-6.3, pendulum as full_gimbal)",
        keep_parameters=[n for n in specs if n.endswith(("_pend", "_outer"))],
        notes=("m_ship, I44, I55, I66 and c33..c55 describe the complete ship with the "
               "harvester locked at rest; the hull is that ship minus the frozen bodies.",
               "Joint angles theta_p, phi_p are relative to the ship; joint losses and PTOs "
               "act on the relative rates."),
    )
