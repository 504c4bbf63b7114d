"""The thesis's coupled ship + 2-DOF gimballed pendulum, Section 6.1 (eqs 6.1-6.15).

Coordinates ``z_s, phi_s, theta_s`` (ship heave, roll, pitch about its CG; x_b forward,
y_b port, z_b up, roll positive starboard-down, pitch positive bow-down, Journee & Massie)
and ``theta_p, phi_p`` (the gimbal_2dof pendulum planes, relative to the ship).  Inputs:
the wave excitation ``F3`` [N], ``F4``, ``F5`` [N*m] (eqs 6.1-6.3 right-hand sides).

* Ship rows, eqs 6.1-6.3: linear, per-coordinate Lagrangians (the couplings a35 != a53
  admit no single one) with the radiation damping as generalised forces.
* Pendulum rows, eqs 5.15-5.16 fed with the pivot excitation 6.6-6.14: the plane
  Lagrangians of ``gimbal_2dof`` with the pivot displacement of a point fixed in the
  ship, plus gravity's component in the tilted ship frame (the ``-g theta`` of 6.8 and
  ``+g phi`` of 6.11, a potential ``-m g_b . r_rel``).  Pivot vertical motion is
  ``z_s - x_pp theta_s + y_pp phi_s`` (6.12-6.14 print ``- y_pp phi``: docs/ERRATA.md).
* Feedback, eqs 6.4-6.5: ``F_H``, ``F_V`` are the force each plane pendulum exerts on the
  ship, i.e. minus the Euler-Lagrange residual of its plane Lagrangian in the pivot
  coordinate (X_p or Y_p, and Z_p), evaluated with the effective pivot accelerations
  6.8/6.11/6.14 (so in ship axes, gravity included).  6.4 is the y_b moment of those
  forces at the pendulum's mass point; the x_b moment is ``y F_V - z F_H``, the negative
  of the printed 6.5 (docs/ERRATA.md).  The value at the rest state (the harvester's
  static weight, already in the displacement of Table 6.1) is removed so that the ship
  floats level at rest.  Heave gets no feedback (as printed 6.1), nor do the joint
  torques (assumption 3 of Section 6.1.2).  See docs/ship_coupled.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from gimbalsym.constants import G as GRAVITY_VALUE
from gimbalsym.prototype import plane
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.roll import (
    roll_added_inertia,
    roll_damping_coefficient,
    roll_restoring_coefficient,
)
from gimbalsym.specs import ParameterSpec, SignalSpec, nonnegative, positive
from gimbalsym.symbolic import Constraint, Output, Singularity, build_model, derive

from ._common import GRAVITY, coordinate, g, joint_elements, symbol, t
from .gimbal_2dof import plane_lagrangian

NAME = "ship_gimbal_2dof"
SHIP = "hms_queen_mary_model"
#: Table 6.1 pivot position from the ship's CG [m].
PIVOT = {"x_pp": -0.141, "y_pp": 0.0, "z_pp": 0.414}
#: Wave frequency of the default hydrodynamic coefficients [rad/s] (pendulum resonance).
DEFAULT_OMEGA = 2.0 * np.pi * 0.9


@dataclass(frozen=True)
class RawForce:
    """A generalised force given as an expression (radiation damping, wave excitation)."""

    coordinate: sp.Expr
    expression: sp.Expr

    def generalised_force(self, time: sp.Symbol) -> sp.Expr:
        return self.expression

    def kinetic_energy(self, time: sp.Symbol) -> sp.Expr:
        return sp.S.Zero


def default_hydrodynamics(omega: float = DEFAULT_OMEGA) -> dict[str, float]:
    """Default a/b/c of the Queen Mary model (closed forms of the analytic source).

    Heave/pitch from the displacement-equivalent box strips of
    :mod:`gimbalsym.ship.analytic` at ``omega`` [rad/s]; roll from Appendix B.2 with
    Table 6.3's damping ratio (``b44 = 2 xi sqrt(c44 (I44 + a44))``).  Runs set the values
    at their own wave frequency (:mod:`gimbalsym.hydro.coefficients`).
    """
    ship = get_ship(SHIP)
    rho, L, d, V, G = ship.rho, ship.length_wl, ship.draft, ship.volume, GRAVITY_VALUE
    be = V / (L * d)
    k = omega**2 / G
    amp = 2.0 * np.sin(k * be / 2.0) * np.exp(-k * d)
    a33 = rho * np.pi * be**2 / 8.0 * L
    b33 = rho * G**2 * amp**2 / omega**3 * L
    lever = L**2 / 12.0
    values = {
        "a33": a33, "a35": 0.0, "a53": 0.0, "a44": roll_added_inertia(ship), "a55": lever * a33,
        "b33": b33, "b35": 0.0, "b53": 0.0, "b44": roll_damping_coefficient(ship),
        "b55": lever * b33,
        "c33": rho * G * L * be, "c35": 0.0, "c53": 0.0,
        "c44": roll_restoring_coefficient(ship),
        "c55": rho * G * (L**3 * be / 12.0 + V * (d / 2.0 - ship.vcg)),
    }
    return {k: float(v) for k, v in values.items()}


def _ship_specs() -> dict[str, ParameterSpec]:
    ship = get_ship(SHIP)
    hydro = default_hydrodynamics()
    specs = {
        "m_ship": positive("m_ship", "kg", "ship displacement mass rho*V (Table 6.1)", ship.mass),
        "I44": positive("I44", "kg*m^2", "ship roll inertia m k44^2 (Table 6.2)", ship.ixx),
        "I55": positive("I55", "kg*m^2", "ship pitch inertia m k55^2 (Table 6.2)", ship.iyy),
    }
    units = {"a": ("kg", "kg*m", "kg*m^2"), "b": ("kg/s", "kg*m/s", "kg*m^2/s"),
             "c": ("N/m", "N", "N*m/rad")}
    what = {"a": "added mass", "b": "radiation damping", "c": "hydrostatic restoring"}
    for kind, (u_lin, u_cpl, u_rot) in units.items():
        for ij, unit in (("33", u_lin), ("35", u_cpl), ("53", u_cpl), ("44", u_rot),
                         ("55", u_rot)):
            name = f"{kind}{ij}"
            desc = f"{what[kind]} {ij}"
            if ij in ("35", "53"):
                specs[name] = ParameterSpec(name, unit, desc + " (heave-pitch coupling)",
                                            hydro[name])
            elif kind == "a" or kind == "b":
                specs[name] = nonnegative(name, unit, desc, hydro[name])
            else:
                specs[name] = positive(name, unit, desc, hydro[name])
    specs["b44"] = nonnegative("b44", "kg*m^2/s",
                               "roll damping incl. viscous (Table 6.3, xi44 = 0.063)",
                               hydro["b44"])
    for n, axis in (("x_pp", "x_b"), ("y_pp", "y_b"), ("z_pp", "z_b")):
        specs[n] = ParameterSpec(n, "m", f"pendulum pivot from the ship's CG along {axis} "
                                 "(Table 6.1)", PIVOT[n])
    return specs


def wave_inputs() -> dict[str, SignalSpec]:
    """Input specs of the wave excitation (eqs 6.1-6.3 right-hand sides)."""
    return {
        "F3": SignalSpec("F3", "N", "wave excitation heave force"),
        "F4": SignalSpec("F4", "N*m", "wave excitation roll moment about the ship's CG"),
        "F5": SignalSpec("F5", "N*m", "wave excitation pitch moment about the ship's CG"),
    }


def pivot_reaction(T, V, horizontal, vertical, effective):
    """Force (F_H, F_V) a plane pendulum exerts on the ship at its pivot, in ship axes.

    Minus the Euler-Lagrange residual of the plane Lagrangian ``T - V`` in the pivot
    coordinates, then the pivot motion replaced by ``effective`` (a mapping of the
    pivot functions and their derivatives, highest derivative first).
    """
    L = T - V
    out = []
    for w in (horizontal, vertical):
        residual = sp.diff(sp.diff(L, w.diff(t)), t) - sp.diff(L, w)
        for old, new in effective:
            residual = residual.subs(old, new)
        out.append(-sp.expand(residual))
    return tuple(out)


def define():
    z, phs, ths = coordinate("z_s"), coordinate("phi_s"), coordinate("theta_s")
    theta, phi = coordinate("theta_p"), coordinate("phi_p")
    X, Y, Z = coordinate("X_p"), coordinate("Y_p"), coordinate("Z_p")
    p = {n: symbol(n) for n in _ship_specs()}
    F3, F4, F5 = (symbol(n) for n in ("F3", "F4", "F5"))
    x_pp, y_pp, z_pp = p["x_pp"], p["y_pp"], p["z_pp"]
    m_t, l_t, I_t = symbol("m_theta_p"), symbol("l_theta_p"), symbol("I_theta_p")
    m_f, l_f, I_f = symbol("m_phi_p"), symbol("l_phi_p"), symbol("I_phi_p")

    # Pivot motion of a point fixed in the ship (6.6, 6.9, 6.12 with +y_pp phi) and the
    # effective accelerations in ship axes (6.8, 6.11, 6.14).
    Xs, Ys, Zs = z_pp * ths, -z_pp * phs, z - x_pp * ths + y_pp * phs
    effective = [
        (X.diff(t, 2), z_pp * ths.diff(t, 2) - g * ths), (X.diff(t), Xs.diff(t)), (X, Xs),
        (Y.diff(t, 2), -z_pp * phs.diff(t, 2) + g * phs), (Y.diff(t), Ys.diff(t)), (Y, Ys),
        (Z.diff(t, 2), Zs.diff(t, 2)), (Z.diff(t), Zs.diff(t)), (Z, Zs),
    ]

    # Pendulum planes (gimbal_2dof), with the abstract pivot for the reactions ...
    T_t, V_t = plane_lagrangian(theta, phi, m_t, l_t, I_t, X, Z)
    T_f, V_f = plane_lagrangian(phi, theta, m_f, l_f, I_f, Y, Z)
    FH_t, FV_t = pivot_reaction(T_t, V_t, X, Z, effective)
    FH_f, FV_f = pivot_reaction(T_f, V_f, Y, Z, effective)
    # ... and on the ship, with gravity's x_b/y_b components g*theta_s, -g*phi_s.
    on_ship = [(X, Xs), (Y, Ys), (Z, Zs)]
    T_t, V_t, T_f, V_f = (e.subs(on_ship).doit() for e in (T_t, V_t, T_f, V_f))
    V_t += -m_t * g * ths * l_t * sp.cos(phi) * sp.sin(theta)
    V_f += m_f * g * phs * l_f * sp.cos(theta) * sp.sin(phi)

    # Feedback moments: 6.4 (pitch) as printed; roll = -(printed 6.5) = y F_V - z F_H.
    F_theta = (FH_t * (z_pp - l_t * sp.cos(phi) * sp.cos(theta))
               - FV_t * (x_pp + l_t * sp.cos(phi) * sp.sin(theta)))
    F_phi = (FV_f * (y_pp + l_f * sp.cos(theta) * sp.sin(phi))
             - FH_f * (z_pp - l_f * sp.cos(theta) * sp.cos(phi)))
    rest = {e: 0 for q in (z, phs, ths, theta, phi) for e in (q.diff(t, 2), q.diff(t), q)}
    F_theta = sp.expand(F_theta - F_theta.subs(rest))
    F_phi = sp.expand(F_phi - F_phi.subs(rest))

    # Ship rows 6.1-6.3 (per-coordinate Lagrangians + damping/excitation forces).
    zd, phd, thd = z.diff(t), phs.diff(t), ths.diff(t)
    half = sp.Rational(1, 2)
    L_z = (half * (p["m_ship"] + p["a33"]) * zd**2 + p["a35"] * zd * thd
           - half * p["c33"] * z**2 - p["c35"] * z * ths)
    L_phi = half * (p["I44"] + p["a44"]) * phd**2 - half * p["c44"] * phs**2
    L_theta = (half * (p["I55"] + p["a55"]) * thd**2 + p["a53"] * zd * thd
               - half * p["c55"] * ths**2 - p["c53"] * z * ths)
    raw = [
        RawForce(z, -p["b33"] * zd - p["b35"] * thd + F3),
        RawForce(phs, -p["b44"] * phd + F4 + F_phi),
        RawForce(ths, -p["b53"] * zd - p["b55"] * thd + F5 + F_theta),
    ]

    f_t, s_t = joint_elements(theta, "theta_p", plane=plane("theta_p", pto=False))
    f_f, s_f = joint_elements(phi, "phi_p", plane=plane("phi_p", pto=False))
    T_ship = (half * (p["m_ship"] + p["a33"]) * zd**2 + half * (p["I44"] + p["a44"]) * phd**2
              + half * (p["I55"] + p["a55"]) * thd**2 + half * (p["a35"] + p["a53"]) * zd * thd)
    V_ship = (half * p["c33"] * z**2 + half * p["c44"] * phs**2 + half * p["c55"] * ths**2
              + half * (p["c35"] + p["c53"]) * z * ths)
    eom = derive(
        {z: L_z, phs: L_phi, ths: L_theta, theta: T_t - V_t, phi: T_f - V_f},
        [z, phs, ths, theta, phi],
        forces=[*raw, *f_t, *f_f],
        inputs=[F3, F4, F5],
        kinetic_energy=T_ship + T_t + T_f,
        potential_energy=V_ship + V_t + V_f,
    )
    specs = _ship_specs() | s_t | s_f | GRAVITY
    for lab, (m, l, I) in {"theta_p": (m_t, l_t, I_t), "phi_p": (m_f, l_f, I_f)}.items():
        d = plane(lab, pto=False)
        specs[m.name] = positive(m.name, "kg", f"pendulum mass of the {lab}-plane", d.mass)
        specs[l.name] = positive(l.name, "m", f"pivot-to-CG length of the {lab}-plane", d.length)
        specs[I.name] = positive(I.name, "kg*m^2",
                                 f"moment of inertia about the {lab} pivot", d.inertia)
    th, ph = eom.coordinates[3:]
    P_wave = eom.plain(F3 * zd + F4 * phd + F5 * thd)
    P_rad = eom.plain(p["b33"] * zd**2 + (p["b35"] + p["b53"]) * zd * thd
                      + p["b44"] * phd**2 + p["b55"] * thd**2)
    outputs = [
        Output(SignalSpec("P_wave", "W", "power of the wave excitation on the ship"), P_wave),
        Output(SignalSpec("P_radiation", "W",
                          "power dissipated by radiation and viscous roll damping"), P_rad),
        # the energy audit's "base": the net power the water delivers
        Output(SignalSpec("P_base", "W", "net power delivered by the water "
                          "(P_wave - P_radiation)"), sp.expand(P_wave - P_rad)),
    ]
    return build_model(
        name=NAME,
        description="thesis coupled ship (heave, roll, pitch) + 2-DOF gimballed pendulum "
        "(6.1-6.15 with 5.15-5.16)",
        eom=eom, parameters=specs, inputs=wave_inputs(), forces=f_t + f_f, outputs=outputs,
        references="6.1-6.15, 5.15-5.16",
        constraints=[
            Constraint("I_theta_p >= m_theta_p*l_theta_p**2 (parallel-axis theorem)",
                       I_t - m_t * l_t**2),
            Constraint("I_phi_p >= m_phi_p*l_phi_p**2 (parallel-axis theorem)",
                       I_f - m_f * l_f**2),
        ],
        singularities=[
            Singularity("cos(phi_p) = 0: the theta_p equation (5.15) is singular", sp.cos(ph)),
            Singularity("cos(theta_p) = 0: the phi_p equation (5.16) is singular", sp.cos(th)),
        ],
        notes=(
            "Per-coordinate Lagrangians (thesis Section 6.1): no energy theorem.",
            "Feedback = moments of the pendulum's pivot forces at its mass point (6.4-6.5), "
            "static weight removed; no heave feedback, no joint-torque reaction.",
        ),
    )
