"""The hydrodynamic coefficients of a ship from its particulars: closed forms or Capytaine.

Both give a :class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics` (heave-roll-pitch,
thesis phase convention; see :mod:`gimbalsym.hydro.coefficients`) of a
:class:`~.particulars.Ship` at its ``speed`` (0: at rest, as the thesis):

* :func:`from_analytic` -- the coefficients of the analytic RAO source
  (:mod:`.analytic`; roll from the hydrostatics of :mod:`.roll`), numpy and scipy only;
  under way with the Salvesen-Tuck-Faltinsen speed terms (:mod:`.stf`);
* :func:`from_capytaine` -- the panel method on the ship's parametric hull
  (:func:`gimbalsym.hydro.bem.solve_ship_raos`, cached), with roll restoring from the
  particulars and the Table 6.3 viscous roll damping (needs ``gimbalsym[hydro]``); under
  way with Capytaine's approximate forward speed
  (:func:`gimbalsym.hydro.bem_underway.solve_forward_speed`).

:func:`underway_hydrodynamics` builds either at several speeds
(:class:`~gimbalsym.hydro.underway.UnderwayHydrodynamics`, ``at(omega, heading, speed)``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from ..constants import G
from ..errors import InputError
from ..hydro.bem import solve_ship_raos
from ..hydro.bem_underway import solve_forward_speed
from ..hydro.coefficients import (
    ALL_DOFS,
    DOFS,
    ShipHydrodynamics,
    _grid,
    _headings,
    check_dofs,
    from_dataset,
    viscous_roll_damping,
)
from ..hydro.limits import solve_added_mass_inf
from ..hydro.problem import BEMProblem
from ..hydro.underway import UnderwayHydrodynamics
from ..validation import check_array, check_choice
from ..waves.headings import heading_to_wave_direction
from .horizontal import box_froude_krylov, haskind_damping, horizontal_coefficients
from .particulars import Ship
from .roll import roll_added_inertia, roll_restoring_coefficient
from .stf import STF_FROUDE_MAX, check_froude, stf_coefficients

__all__ = ["CAPYTAINE_FROUDE_MAX", "from_analytic", "from_capytaine", "underway_hydrodynamics"]

#: Highest Froude number ``U / sqrt(g L_WL)`` of the Capytaine forward-speed source
#: (docs/under_way.md: where it and strip theory agree, and the approximation's range).
CAPYTAINE_FROUDE_MAX = 0.3


def from_analytic(ship: Ship, *, omega: ArrayLike, heading_deg: ArrayLike,
                  g: float = G, dofs: Sequence[str] = DOFS) -> ShipHydrodynamics:
    """The coefficients of the analytic RAO source (:mod:`gimbalsym.ship.analytic`).

    Heave and pitch: displacement-equivalent box strips (Froude-Krylov excitation,
    Haskind damping, semicircle added mass), uncoupled at rest; roll: Appendix B.2 with
    ``a44 = roll_added_inertia_ratio I44``, total damping from the damping ratio and
    wave-slope excitation ``F4 = c44 k sin(mu)``.  At ``ship.speed = U > 0`` the grid
    ``omega`` is also the encounter frequency of the radiation coefficients, which get
    the Salvesen-Tuck-Faltinsen speed terms (:func:`gimbalsym.ship.stf.stf_coefficients`;
    Froude number at most :data:`~gimbalsym.ship.stf.STF_FROUDE_MAX`); the Froude-Krylov
    excitation does not depend on ``U``.
    Surge, sway and yaw (``dofs`` any subset of surge, sway, heave, roll, pitch, yaw;
    default heave, roll, pitch): the closed forms of :mod:`gimbalsym.ship.horizontal`
    (Lamb's spheroid surge added mass, flat-plate strips in sway and yaw, Froude-Krylov
    excitation of the same box with the long-wave diffraction factor, Newman's relation
    for the damping; no sway-roll coupling ``a24``); under way with the STF sway-yaw
    terms on them (computed on all six DOFs, so a yaw-only set still sees the sway
    strips; surge has none in strip theory).
    """
    if ship.speed != 0.0:
        check_froude(speed=ship.speed, length=ship.length_wl, limit=STF_FROUDE_MAX,
                     source="analytic (strip theory, STF)", g=g)
    w = _grid("omega", omega, "rad/s")
    h = _headings(heading_deg)
    beta = heading_to_wave_direction(h)
    rho, L, d, V = ship.rho, ship.length_wl, ship.draft, ship.volume
    be = V / (L * d)
    k = w**2 / g
    cb, sb = np.cos(beta)[None, :], np.sin(beta)[None, :]
    kk = k[:, None]
    att, tr = np.exp(-kk * d), special.spherical_jn(0, kk * be * sb / 2.0)
    half = kk * L * cb / 2.0
    f3 = rho * g * att * L * be * special.spherical_jn(0, half) * tr
    f5 = -1j * rho * g * att * be * (L**2 / 2.0) * special.spherical_jn(1, half) * tr
    x = kk * d
    z_moment = -(-np.expm1(-x) - x * np.exp(-x)) / kk**2
    z_area = d * (-np.expm1(-x) / x)
    f5 = f5 - 2j * np.sin(half) * rho * g * be * tr * (z_moment - (ship.vcg - d) * z_area)
    c44 = roll_restoring_coefficient(ship, g=g)
    f4 = 1j * kk * sb * c44 + 0 * f3
    # Capytaine-like e^{-i omega t} amplitudes above -> thesis convention (conjugate)
    F = np.conj(np.stack([f3, f4, f5], axis=-1))
    amp = 2.0 * np.sin(k * be / 2.0) * np.exp(-k * d)
    a33 = rho * np.pi * be**2 / 8.0 * L
    b33 = rho * g**2 * amp**2 / w**3 * L
    lever = L**2 / 12.0
    a44 = roll_added_inertia(ship)
    A, B = np.zeros((w.size, 3, 3)), np.zeros((w.size, 3, 3))
    A[:, 0, 0], A[:, 1, 1], A[:, 2, 2] = a33, a44, lever * a33
    B[:, 0, 0], B[:, 2, 2] = b33, lever * b33
    B[:, 1, 1] = viscous_roll_damping(c44=c44, i44=ship.ixx, a44=a44,
                                      ratio=ship.roll_damping_ratio)
    C = np.diag([rho * g * L * be, c44, rho * g * (L**3 * be / 12.0 + V * (d / 2.0 - ship.vcg))])
    M = np.diag([ship.mass, ship.ixx, ship.iyy])
    dof_set = check_dofs(dofs)
    source = "analytic+stf" if ship.speed else "analytic"
    if dof_set == DOFS:
        if ship.speed != 0.0:
            A, B = stf_coefficients(A, B, omega_e=w, speed=ship.speed)
        return ShipHydrodynamics(omega=w, heading_deg=h, added_mass=A, damping=B,
                                 restoring=C, inertia=M, excitation=F, source=source,
                                 speed=ship.speed)
    A6, B6, C6, M6, F6 = _with_horizontal(ship, w, beta, g, A, B, C, M, F, be)
    if ship.speed != 0.0:  # all six: the yaw terms read the sway strips even if sway is held
        A6, B6 = stf_coefficients(A6, B6, omega_e=w, speed=ship.speed, dofs=ALL_DOFS)
    keep = [ALL_DOFS.index(x) for x in dof_set]
    ix = np.ix_(keep, keep)
    return ShipHydrodynamics(omega=w, heading_deg=h, added_mass=A6[:, keep][:, :, keep],
                             damping=B6[:, keep][:, :, keep], restoring=C6[ix],
                             inertia=M6[ix], excitation=F6[:, :, keep], source=source,
                             dofs=dof_set, speed=ship.speed)


def _with_horizontal(ship, w, beta, g, A, B, C, M, F, be):
    """The heave-roll-pitch data of :func:`from_analytic` in the 6 x 6 frame, surge, sway
    and yaw from :mod:`gimbalsym.ship.horizontal` (the same displacement-equivalent box)."""
    rho, L, d = ship.rho, ship.length_wl, ship.draft
    hc = horizontal_coefficients(length=L, draft=d, volume=ship.volume,
                                 rho=rho, mass=ship.mass, izz=ship.izz)
    n = w.size
    hrp = [2, 3, 4]
    A6, B6 = np.zeros((n, 6, 6)), np.zeros((n, 6, 6))
    A6[:, 2:5, 2:5], B6[:, 2:5, 2:5] = A, B
    C6, M6 = np.zeros((6, 6)), np.diag([ship.mass, ship.mass, 0.0, 0.0, 0.0, ship.izz])
    C6[np.ix_(hrp, hrp)], M6[np.ix_(hrp, hrp)] = C, M
    for i, key in ((0, "a11"), (1, "a22"), (5, "a66")):
        A6[:, i, i] = hc[key]
    A6[:, 1, 3], A6[:, 3, 1] = hc["a24"], hc["a42"]  # zero: not estimated (module doc)
    k = w**2 / g

    # long-wave diffraction (G.I. Taylor): the fluid's acceleration also acts on the added
    # mass, F = (1 + a_jj / (rho V r_j^2)) F_FK (r_j^2 = 1, 1, L^2 / 12 in surge, sway, yaw)
    rv = rho * ship.volume
    gain = {"1": 1 + hc["a11"] / rv, "2": 1 + hc["a22"] / rv, "6": 1 + hc["a66"] / (rv * L**2 / 12)}

    def fk(bt):
        f = box_froude_krylov(length=L, breadth=be, draft=d, k=k, beta=bt, rho=rho, g=g)
        return {j: gain[j] * v for j, v in f.items()}

    for i, j in ((0, "1"), (1, "2"), (5, "6")):
        B6[:, i, i] = haskind_damping(lambda bt, j=j: fk(bt)[j], omega=w, rho=rho, g=g)
    f = fk(beta)
    F6 = np.zeros((n, beta.size, 6), dtype=complex)
    F6[:, :, 2:5] = F
    for i, j in ((0, "1"), (1, "2"), (5, "6")):
        F6[:, :, i] = np.conj(f[j])  # Capytaine-like amplitudes -> thesis convention
    return A6, B6, C6, M6, F6


def from_capytaine(ship: Ship, *, omega: ArrayLike, heading_deg: ArrayLike,
                   panel_size: float | None = None, cache_dir: str | Path | None = None,
                   roll_restoring: str = "particulars", speed_terms: str = "stf",
                   g: float = G, dofs: Sequence[str] = DOFS,
                   **kwargs: Any) -> ShipHydrodynamics:
    """Capytaine on the parametric hull of ``ship`` (cached), in ``dofs``.

    ``dofs``: any subset of surge, sway, heave, roll, pitch, yaw that contains roll
    (default heave, roll, pitch); the DOFs left out are restrained
    (``free_floating=False``), as the thesis's tow post does (Section 6.2.4) for surge,
    sway and yaw.  ``roll_restoring="particulars"`` (default) takes
    ``c44 = rho g V GM_T`` from the ship's particulars, as the thesis does for roll
    (Section 6.1.3: roll "estimation based on the ship's hydrostatic property"); the
    parametric hull of the Queen Mary model cannot reach its GM_T = 0.274 m at VCG = 0.112 m
    (its range is about [-0.014, 0.093] m).  ``"bem"`` keeps the panelled hull's value.
    The viscous roll damping ``2 xi44 sqrt(c44 (I44 + a44))`` (Table 6.3, ``xi44`` = the
    ship's ``roll_damping_ratio``) is added to the radiation damping at every frequency,
    with ``a44`` at the data frequency nearest the roll natural frequency.
    The infinite-frequency added mass is solved too (Capytaine at ``omega = inf``,
    :func:`gimbalsym.hydro.limits.solve_added_mass_inf`, cached) and kept as
    :attr:`ShipHydrodynamics.added_mass_inf`.

    At ``ship.speed = U > 0``, ``speed_terms="stf"`` (default) takes the zero-speed BEM
    coefficients at the encounter frequencies plus the Salvesen-Tuck-Faltinsen speed terms
    (:func:`gimbalsym.ship.stf.stf_coefficients`; Froude number at most
    :data:`~gimbalsym.ship.stf.STF_FROUDE_MAX`) and the zero-speed excitation (STF's
    diffraction speed term omitted): one zero-speed solve serves every speed, and the
    speed terms keep the Timman-Newman symmetry and a passive damping (docs/under_way.md).
    ``speed_terms="capytaine"`` (Froude number at most :data:`CAPYTAINE_FROUDE_MAX`):
    Capytaine's approximate forward speed
    (:func:`gimbalsym.hydro.bem_underway.solve_forward_speed`, cached with the speed),
    radiation at the grid as encounter frequencies, diffraction at the grid as wave
    frequencies; ``A∞`` is the zero-speed one (the speed terms of this approximation
    vanish as ``omega_e -> inf`` in ``A``, not in ``B``: ``B35 - B53 -> 2 U A33∞``; the
    same holds for the STF terms).
    """
    check_choice("roll_restoring", roll_restoring, ("particulars", "bem"))
    check_choice("speed_terms", speed_terms, ("capytaine", "stf"))
    stf = speed_terms == "stf"
    d = check_dofs(dofs)
    if "roll" not in d:
        raise InputError(f"dofs = {d!r} must contain roll (the roll restoring and viscous "
                         f"roll damping of from_capytaine act on it)")
    r = d.index("roll")
    if ship.speed != 0.0:
        check_froude(speed=ship.speed, length=ship.length_wl,
                     limit=STF_FROUDE_MAX if stf else CAPYTAINE_FROUDE_MAX, g=g,
                     source="Capytaine + STF" if stf else "Capytaine forward-speed")
    w = _grid("omega", omega, "rad/s")
    h = _headings(heading_deg)
    solver_options = {k: kwargs[k] for k in ("use_cache", "progress", "executor")
                      if k in kwargs}
    problem_options = dict(
        length=ship.length_wl, beam=ship.beam, draft=ship.draft,
        block_coefficient=ship.block_coefficient, vcg=ship.vcg, kxx=ship.kxx, kyy=ship.kyy,
        kzz=ship.kzz, omega=w, wave_direction=np.unique(heading_to_wave_direction(h)),
        panel_size=panel_size, rho=ship.rho, g=g, dofs=tuple(x.capitalize() for x in d),
        free_floating=False, **{k: v for k, v in kwargs.items() if k not in solver_options})
    if ship.speed == 0.0 or stf:
        ds = solve_ship_raos(cache_dir=cache_dir, **solver_options, **problem_options)
    else:
        ds = solve_forward_speed(BEMProblem(**problem_options), speed=ship.speed,
                                 cache_dir=cache_dir, **solver_options)
    a_inf = solve_added_mass_inf(BEMProblem(**problem_options), cache_dir=cache_dir,
                                 use_cache=solver_options.get("use_cache", True))
    hydro = replace(from_dataset(ds, heading_deg=h, dofs=d), added_mass_inf=a_inf,
                    speed=ship.speed)
    if stf and ship.speed != 0.0:
        A, B = stf_coefficients(hydro.added_mass, hydro.damping, omega_e=hydro.omega,
                                speed=ship.speed, dofs=d)
        hydro = replace(hydro, added_mass=A, damping=B, source="capytaine+stf")
    if roll_restoring == "particulars":
        C = np.array(hydro.restoring)
        C[r, r] = roll_restoring_coefficient(ship, g=g)
        hydro = replace(hydro, restoring=C, source=f"{hydro.source}+particulars_c44")
    c44, i44 = float(hydro.restoring[r, r]), float(hydro.inertia[r, r])
    a44 = hydro.added_mass[:, r, r]
    w_roll = np.sqrt(c44 / (i44 + a44))  # per data frequency
    k = int(np.argmin(np.abs(hydro.omega - w_roll)))
    b_v = viscous_roll_damping(c44=c44, i44=i44, a44=float(a44[k]),
                               ratio=ship.roll_damping_ratio)
    return hydro.with_viscous_roll_damping(b_v)


def underway_hydrodynamics(ship: Ship, *, speeds: ArrayLike, omega: ArrayLike,
                           heading_deg: ArrayLike, source: str = "analytic",
                           dofs: Sequence[str] = DOFS, **kwargs: Any
                           ) -> UnderwayHydrodynamics:
    """The ship's coefficients in ``dofs`` at each of ``speeds`` [m/s] (``source``
    ``"analytic"`` or ``"capytaine"``; ``kwargs`` to :func:`from_capytaine`), keyed by
    speed."""
    check_choice("source", source, ("analytic", "capytaine"))
    us = check_array("speeds", speeds, "m/s", lower=0.0, unique=True)
    if source == "analytic":
        if kwargs:
            raise InputError(f"unexpected options for the analytic source: {sorted(kwargs)}")
        return UnderwayHydrodynamics(tuple(
            from_analytic(ship.replace(speed=float(u)), omega=omega, heading_deg=heading_deg,
                          dofs=dofs) for u in us))
    return UnderwayHydrodynamics(tuple(
        from_capytaine(ship.replace(speed=float(u)), omega=omega, heading_deg=heading_deg,
                       dofs=dofs, **kwargs) for u in us))
