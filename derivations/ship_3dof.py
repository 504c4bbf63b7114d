"""Bare hull in heave, roll and pitch: a rigid body with linear hydrodynamics (thesis 6.1-6.3).

Axes (Journee & Massie; thesis Fig 6.1): ship axes x_b forward, y_b port, z_b up, origin
O at the centre of gravity of the complete ship at rest.  Coordinates ``z_s`` heave of O
[m, +up], ``phi_s`` roll [rad, right-handed about x_b: starboard down], ``theta_s`` pitch
[rad, right-handed about y_b: bow down].  Ship orientation ``R = R_x(phi_s) R_y(theta_s)``.

One Lagrangian ``L = T - V`` with

- the rigid body: ``T_rb`` of mass ``m_ship`` and principal inertias ``I44, I55, I66``
  about O (exact rigid-body kinematics; linearised, ``M = diag(m, I44, I55)``);
- the hydrodynamic added mass as kinetic energy, ``T_add = 1/2 qd^T A_s qd`` with the
  symmetric part ``A_s`` of the 3x3 heave-roll-pitch block (so the added mass sits in
  the generalised mass matrix: no algebraic loop);
- gravity ``m_ship g z_s`` and the hydrostatic (buoyancy) potential
  ``V_b = -m_ship g z_s + 1/2 q^T C_s q``: the buoyancy of the displaced volume at rest
  balances the weight, and ``C`` about the CG of the complete ship is pure buoyancy
  moment (the weight acting at O has no moment about O), so the weight is counted once.

Non-conservative generalised forces (not from the Lagrangian): radiation + viscous
damping ``-B qd``, the antisymmetric parts ``-A_a qdd`` and ``-C_a q`` (zero at zero
forward speed: A and C are symmetric there; kept so that any ``a35 != a53`` or
``c35 != c53`` enters exactly as in eqs 6.1-6.3), and the wave excitation inputs
``F3, F4, F5``.  Linearised about rest these are eqs 6.1-6.3 without the feedback
moments.

Sway and yaw would be added as two more coordinates (a translation ``y_s`` of the frame
and a rotation ``psi_s`` in front of ``R_x``), the 6x6 A, B, C blocks (a24, a26, a46 ...)
and excitations F2, F6; port-starboard symmetry is what decouples them from
heave-pitch, not from roll.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from gimbalsym.constants import G
from gimbalsym.specs import ParameterSpec, SignalSpec, nonnegative, positive
from gimbalsym.symbolic import Constraint, Output, build_model, derive
from gimbalsym.symbolic.bodies import Frame, RigidBody, inertia_tensor
from gimbalsym.symbolic.forces import ForceElement

from ._common import coordinate, symbol, t

NAME = "ship_3dof"
SHIP_COORDINATES = ("z_s", "phi_s", "theta_s")
WAVE_INPUTS = ("F3", "F4", "F5")
_DOF = ("3", "4", "5")  # heave, roll, pitch (Journee & Massie numbering)
_COUPLED = (("3", "5"), ("5", "3"))  # port-starboard symmetry: roll is uncoupled


@dataclass(frozen=True)
class HydrodynamicForce(ForceElement):
    """A hydrodynamic generalised force on one ship coordinate (radiation, wave ...).

    ``force`` [N or N*m] is an arbitrary expression of the coordinates, speeds and
    accelerations (functions of time) and of the wave inputs.
    """

    force: sp.Expr = sp.S.Zero

    def generalised_force(self, time):
        return self.force


def ship_defaults() -> dict[str, float]:
    """Defaults: the thesis's HMS Queen Mary model (Tables 6.1-6.3) in fresh water.

    Hydrostatics: ``c44 = rho g V GM_T`` (Table 6.1), ``c33 = rho g A_WP`` and
    ``c55 = rho g V GM_L`` of the analytic hull matched to Table 6.1's L, B, T, C_B
    (fore-aft symmetric, so ``c35 = c53 = 0``).  Added mass and radiation damping are
    hand-set placeholders of the right size (``a33 = m``, ``a44 = 0.25 I44`` as the
    thesis's roll estimate, ``a55 = I55``, heave/pitch damping ratio 0.2); the roll
    damping is Table 6.3's ``b44 = 2 xi44 sqrt(c44 (I44 + a44))``.  Set the frequency
    dependent values per run (``ShipHydrodynamics.at``).
    """
    from gimbalsym.hydro.hull import HullForm
    from gimbalsym.ship.catalogue import get_ship

    ship = get_ship("hms_queen_mary_model")
    hull = HullForm(length=ship.length_wl, beam=ship.beam, draft=ship.draft,
                    block_coefficient=ship.block_coefficient)
    rho_g = ship.rho * G
    vol = ship.volume
    z_b = ship.draft + hull.centre_of_buoyancy_z  # KB [m] above the baseline
    gm_l = hull.longitudinal_metacentric_radius + z_b - ship.vcg
    m, i44, i55, i66 = ship.mass, ship.ixx, ship.iyy, ship.izz
    c33, c44, c55 = rho_g * hull.waterplane_area, rho_g * vol * ship.gm_t, rho_g * vol * gm_l
    a33, a44, a55 = m, ship.roll_added_inertia_ratio * i44, i55
    zeta = 0.2
    return {
        "m_ship": m, "I44": i44, "I55": i55, "I66": i66,
        "a33": a33, "a35": 0.0, "a53": 0.0, "a44": a44, "a55": a55,
        "b33": 2 * zeta * math.sqrt(c33 * (m + a33)), "b35": 0.0, "b53": 0.0,
        "b44": 2 * ship.roll_damping_ratio * math.sqrt(c44 * (i44 + a44)),
        "b55": 2 * zeta * math.sqrt(c55 * (i55 + a55)),
        "c33": c33, "c35": 0.0, "c53": 0.0, "c44": c44, "c55": c55,
    }


def ship_specs(defaults: dict[str, float]) -> dict[str, ParameterSpec]:
    """Parameter specs of the ship particulars and hydrodynamic coefficients."""
    d = defaults
    specs = {
        "m_ship": positive("m_ship", "kg", "mass of the complete ship (harvester included), "
                           "= rho * displaced volume", d["m_ship"]),
        "I44": positive("I44", "kg*m^2", "roll inertia of the complete ship about its CG",
                        d["I44"]),
        "I55": positive("I55", "kg*m^2", "pitch inertia of the complete ship about its CG",
                        d["I55"]),
        "I66": positive("I66", "kg*m^2", "yaw inertia of the complete ship about its CG "
                        "(enters at second order only)", d["I66"]),
    }
    units = {"a": ("kg", "kg*m", "kg*m^2"), "b": ("kg/s", "kg*m/s", "kg*m^2/s"),
             "c": ("N/m", "N", "N*m/rad")}
    what = {"a": "added mass", "b": "radiation (+ viscous) damping", "c": "hydrostatic restoring"}
    for k in "abc":
        for i in _DOF:
            n = f"{k}{i}{i}"
            u = units[k][0] if i == "3" else units[k][2]
            desc = f"{what[k]} {i}{i}" + (" (buoyancy only about the CG)" if k == "c" else "")
            if k == "c" and i == "3":
                specs[n] = positive(n, u, desc, d[n])
            elif k == "c":
                # a negative metacentric height is a (capsizing) physical ship
                specs[n] = ParameterSpec(n, u, desc, d[n])
            else:
                specs[n] = nonnegative(n, u, desc, d[n])
        for i, j in _COUPLED:
            n = f"{k}{i}{j}"
            specs[n] = ParameterSpec(n, units[k][1], f"{what[k]} coupling {i}{j}", d[n])
    return specs


def ship_coordinates():
    """``(z_s, phi_s, theta_s)`` as functions of time."""
    return tuple(coordinate(n) for n in SHIP_COORDINATES)


def ship_frame(q) -> Frame:
    """Ship axes at the CG of the complete ship: heave, then roll, then pitch."""
    z, phi, theta = q
    return (Frame.translating((0, 0, z), t, "ship_cg")
            .rotated("x", phi, "ship_rolled").rotated("y", theta, "ship"))


def coefficient_matrix(kind: str) -> sp.Matrix:
    """3x3 heave-roll-pitch matrix of symbols ``a``, ``b`` or ``c`` (roll uncoupled)."""
    M = sp.zeros(3, 3)
    for r, i in enumerate(_DOF):
        M[r, r] = symbol(f"{kind}{i}{i}")
    for i, j in _COUPLED:
        M[_DOF.index(i), _DOF.index(j)] = symbol(f"{kind}{i}{j}")
    return M


def hydrodynamics(q, m_ship, g):
    """Added-mass energy, buoyancy potential and hydrodynamic force elements of the hull.

    Returns ``(T_add, V_buoyancy, elements, P_wave, P_hull)``: the elements carry
    ``-B qd - A_a qdd - C_a q + F`` (A_a, C_a antisymmetric parts); ``P_wave`` [W] is the
    work rate of the wave excitation and ``P_hull`` [W] the power absorbed by the other
    non-conservative hydrodynamic terms.
    """
    qv = sp.Matrix(q)
    qd, qdd = qv.diff(t), qv.diff(t, 2)
    A, B, C = (coefficient_matrix(k) for k in "abc")
    As, Aa = (A + A.T) / 2, (A - A.T) / 2
    Cs, Ca = (C + C.T) / 2, (C - C.T) / 2
    T_add = sp.expand((qd.T * As * qd)[0] / 2)
    V_b = sp.expand(-m_ship * g * q[0] + (qv.T * Cs * qv)[0] / 2)
    loss = -(B * qd + Aa * qdd + Ca * qv)
    F = sp.Matrix([symbol(n) for n in WAVE_INPUTS])
    elements = [HydrodynamicForce(q[i], sp.expand(loss[i] + F[i])) for i in range(3)]
    P_wave = (F.T * qd)[0]
    P_hull = sp.expand(-(loss.T * qd)[0])
    return T_add, V_b, elements, P_wave, P_hull


def wave_inputs() -> dict[str, SignalSpec]:
    return {
        "F3": SignalSpec("F3", "N", "wave excitation heave force"),
        "F4": SignalSpec("F4", "N*m", "wave excitation roll moment about the ship's CG"),
        "F5": SignalSpec("F5", "N*m", "wave excitation pitch moment about the ship's CG"),
    }


def power_outputs(eom, P_wave, P_hull, *, joints: bool) -> list[Output]:
    """Wave and hull-damping powers; ``P_base`` = net power from the water (audit input)."""
    pw, ph = eom.plain(P_wave), eom.plain(P_hull)
    outs = [
        Output(SignalSpec("P_wave", "W", "work rate of the wave excitation F3, F4, F5"), pw),
        Output(SignalSpec("P_hull", "W", "power absorbed by radiation and viscous hull "
                          "damping (and any non-symmetric A, C part)"), ph),
        Output(SignalSpec("P_base", "W", "net power from the water: P_wave - P_hull "
                          "(the 'base' of the energy audit)"), sp.expand(pw - ph)),
    ]
    if not joints:  # the energy audit of the simulation layer expects these
        for n, desc in (("P_friction", "joint friction"), ("P_pto", "PTO"),
                        ("P_elec", "electrical")):
            outs.append(Output(SignalSpec(n, "W", f"{desc} power (bare hull: none)"), sp.S.Zero))
    return outs


def ship_constraints() -> list[Constraint]:
    """Positive-definite rigid + added mass (heave-pitch block) and a realisable inertia."""
    m, I44, I55, I66 = (symbol(n) for n in ("m_ship", "I44", "I55", "I66"))
    a33, a35, a53, a44, a55 = (symbol(n) for n in ("a33", "a35", "a53", "a44", "a55"))
    a_c = (a35 + a53) / 2
    return [
        Constraint("heave mass m_ship + a33 >= 0", m + a33),
        Constraint("roll inertia I44 + a44 >= 0", I44 + a44),
        Constraint("heave-pitch mass block positive definite: "
                   "(m+a33)(I55+a55) - ((a35+a53)/2)^2 >= 0",
                   (m + a33) * (I55 + a55) - a_c**2),
        Constraint("ship inertia triangle inequality I44 + I55 >= I66", I44 + I55 - I66),
        Constraint("ship inertia triangle inequality I55 + I66 >= I44", I55 + I66 - I44),
        Constraint("ship inertia triangle inequality I44 + I66 >= I55", I44 + I66 - I55),
    ]


def define():
    q = ship_coordinates()
    frame = ship_frame(q)
    m_ship, g = symbol("m_ship"), symbol("g")
    I = inertia_tensor(*(symbol(n) for n in ("I44", "I55", "I66")))
    hull = RigidBody("ship", m_ship, frame, (0, 0, 0), I)
    T_add, V_b, hydro, P_wave, P_hull = hydrodynamics(q, m_ship, g)
    T = hull.kinetic_energy() + T_add
    V = sp.expand(hull.potential_energy(g) + V_b)  # = 1/2 q^T C_s q: g cancels
    eom = derive(T - V, list(q), forces=hydro, inputs=[symbol(n) for n in WAVE_INPUTS])
    specs = ship_specs(ship_defaults())  # g cancels from V (no spec: it is no parameter)
    return build_model(
        name=NAME,
        description="bare hull in heave, roll and pitch with linear hydrodynamics",
        eom=eom, parameters=specs, inputs=wave_inputs(),
        outputs=power_outputs(eom, P_wave, P_hull, joints=False),
        constraints=ship_constraints(),
        references="thesis eqs 6.1-6.3 (no feedback moments), 3.30-3.44; exact rigid-body "
                   "kinematics, linear hydrodynamics",
        notes=("Linearised about rest the equations are thesis eqs 6.1-6.3 without feedback.",
               "A and C enter through T and V by their symmetric parts; the antisymmetric "
               "parts (zero at zero speed) act as generalised forces."),
    )
