"""Salvesen-Tuck-Faltinsen speed terms in six DOFs (issue 19 §1): sway-roll-yaw.

* U = 0 is today's data exactly; the terms vanish linearly (couplings) and
  quadratically (A66, B66) as U -> 0.
* Timman-Newman: ``A_jk(U) = A_kj(-U)``, ``B_jk(U) = B_kj(-U)`` for symmetric zero-speed
  data with every coupling of a port-starboard symmetric hull (``a24 != 0`` included).
* The lateral terms are the vertical ones mirrored (yaw moves a station by ``+xi psi``,
  pitch by ``-xi theta``); surge has none (strip theory).
* The symmetric part of the damping only grows (``ΔB66, ΔB55 >= 0``; the couplings are
  gyroscopic), so passive zero-speed data stay passive under way.
* The heave-roll-pitch block of six-DOF data under way is the three-DOF data under way, bit
  for bit; six-DOF data under way are built (the refusal is gone), a yaw speed term
  without the sway data is refused.
* Against Capytaine's forward speed (slow, cached BEM): the antisymmetric sway-yaw damping
  ``B26 - B62`` is ``-2 U A22`` within 30 % with the same sign (measured 17-25 %), as
  Capytaine's heave-pitch ``B35 - B53`` is STF's ``2 U A33`` (docs/under_way.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gimbalsym.errors import InputError
from gimbalsym.hydro.coefficients import ALL_DOFS, DOFS
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic, from_capytaine
from gimbalsym.ship.stf import stf_coefficients, stf_increments

SHIP = get_ship("hms_queen_mary_model")
U = 0.2 * math.sqrt(9.81 * SHIP.length_wl)
W = np.linspace(2.0, 12.0, 11)
HEADINGS = [0.0, 90.0, 135.0, 180.0]
HRP = [ALL_DOFS.index(d) for d in DOFS]
SU, SW, HE, RO, PI, YA = range(6)


def _symmetric_hull_data(seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Random symmetric zero-speed 6x6 data with the couplings of a port-starboard
    symmetric hull (surge-heave-pitch, sway-roll-yaw), positive definite damping."""
    rng = np.random.default_rng(seed)
    mask = np.zeros((6, 6), bool)
    for g in ((SU, HE, PI), (SW, RO, YA)):
        mask[np.ix_(g, g)] = True
    out = []
    for _ in range(2):
        x = rng.normal(size=(W.size, 6, 6))
        m = np.einsum("nij,nkj->nik", x, x) + 6 * np.eye(6)
        out.append(np.where(mask, m, 0.0))
    return out[0], out[1]


def test_speed_zero_is_todays_data_and_the_terms_vanish_as_u_goes_to_zero():
    rest = from_analytic(SHIP, omega=W, heading_deg=HEADINGS, dofs=ALL_DOFS)
    zero = from_analytic(SHIP.replace(speed=0.0), omega=W, heading_deg=HEADINGS, dofs=ALL_DOFS)
    np.testing.assert_array_equal(zero.added_mass, rest.added_mass)
    np.testing.assert_array_equal(zero.damping, rest.damping)
    A0, B0 = _symmetric_hull_data()
    A, B = stf_coefficients(A0, B0, omega_e=W, speed=0.0, dofs=ALL_DOFS)
    np.testing.assert_array_equal(A, A0)
    np.testing.assert_array_equal(B, B0)
    # linear couplings, quadratic diagonal: ΔX(u)/u and ΔX66(u)/u^2 do not depend on u
    d1 = stf_increments(A0, B0, omega_e=W, speed=1e-3, dofs=ALL_DOFS)
    d2 = stf_increments(A0, B0, omega_e=W, speed=1e-6, dofs=ALL_DOFS)
    for x1, x2 in zip(d1, d2):
        off = np.ones((6, 6), bool)
        off[np.diag_indices(6)] = False
        np.testing.assert_allclose(x1[:, off] / 1e-3, x2[:, off] / 1e-6, rtol=1e-9)
        np.testing.assert_allclose(x1[:, YA, YA] / 1e-6, x2[:, YA, YA] / 1e-12, rtol=1e-9)
        assert np.max(np.abs(x2)) < 1e-4 * np.max(np.abs(A0))


def test_timman_newman_symmetry_in_six_dofs():
    A0, B0 = _symmetric_hull_data()
    A, B = stf_coefficients(A0, B0, omega_e=W, speed=U, dofs=ALL_DOFS)
    Am, Bm = stf_coefficients(A0, B0, omega_e=W, speed=-U, dofs=ALL_DOFS)
    np.testing.assert_allclose(A, np.swapaxes(Am, 1, 2), rtol=0, atol=1e-12 * np.abs(A).max())
    np.testing.assert_allclose(B, np.swapaxes(Bm, 1, 2), rtol=0, atol=1e-12 * np.abs(B).max())
    # and the published differences (STF Table 1 without transom terms)
    r = U / W**2
    np.testing.assert_allclose(A[:, SW, YA] - A[:, YA, SW], 2 * r * B0[:, SW, SW], rtol=1e-12)
    np.testing.assert_allclose(B[:, SW, YA] - B[:, YA, SW], -2 * U * A0[:, SW, SW],
                               rtol=1e-12)
    np.testing.assert_allclose(A[:, RO, YA] - A[:, YA, RO], 2 * r * B0[:, SW, RO], rtol=1e-12)
    np.testing.assert_allclose(B[:, RO, YA] - B[:, YA, RO], -2 * U * A0[:, SW, RO], rtol=1e-12)
    np.testing.assert_allclose(A[:, YA, YA] - A0[:, YA, YA], U * r * A0[:, SW, SW], rtol=1e-12)
    np.testing.assert_allclose(B[:, YA, YA] - B0[:, YA, YA], U * r * B0[:, SW, SW], rtol=1e-12)


def test_lateral_terms_mirror_the_vertical_ones_and_surge_has_none():
    A0, B0 = _symmetric_hull_data()
    dA, dB = stf_increments(A0, B0, omega_e=W, speed=U, dofs=ALL_DOFS)
    # swap the roles: heave <- sway, pitch <- yaw, U -> -U
    perm = [SU, HE, SW, RO, YA, PI]
    P0, Q0 = A0[:, perm][:, :, perm], B0[:, perm][:, :, perm]
    mA, mB = stf_increments(P0, Q0, omega_e=W, speed=-U, dofs=ALL_DOFS)
    for big, mirror in ((dA, mA), (dB, mB)):
        for (i, j), (k, m) in (((SW, YA), (HE, PI)), ((YA, SW), (PI, HE)), ((YA, YA), (PI, PI))):
            np.testing.assert_allclose(big[:, i, j], mirror[:, k, m], rtol=1e-12)
        # unchanged by the speed: surge row and column, sway, heave, roll and their couplings
        for i, j in ((SU, SU), (SU, HE), (HE, SU), (SU, PI), (PI, SU), (SW, SW), (SW, RO),
                     (RO, SW), (RO, RO), (HE, HE)):
            assert np.all(big[:, i, j] == 0.0)


def test_speed_keeps_passive_damping_passive():
    A0, B0 = _symmetric_hull_data()
    _, B = stf_coefficients(A0, B0, omega_e=W, speed=U, dofs=ALL_DOFS)
    sym0 = 0.5 * (B0 + np.swapaxes(B0, 1, 2))
    sym = 0.5 * (B + np.swapaxes(B, 1, 2))
    # symmetric increment = diag(..., U^2/ω² B33 at 55, U^2/ω² B22 at 66) >= 0
    assert np.all(np.linalg.eigvalsh(sym - sym0) >= -1e-12 * np.abs(B0).max())
    assert np.min(np.linalg.eigvalsh(sym)) >= np.min(np.linalg.eigvalsh(sym0)) - 1e-9


def test_six_dof_data_under_way_and_its_heave_roll_pitch_block():
    moving = SHIP.replace(speed=U)
    six = from_analytic(moving, omega=W, heading_deg=HEADINGS, dofs=ALL_DOFS)
    three = from_analytic(moving, omega=W, heading_deg=HEADINGS)
    assert six.speed == U and six.source == "analytic+stf"
    np.testing.assert_array_equal(six.added_mass[:, HRP][:, :, HRP], three.added_mass)
    np.testing.assert_array_equal(six.damping[:, HRP][:, :, HRP], three.damping)
    np.testing.assert_array_equal(six.excitation[:, :, HRP], three.excitation)
    rest = from_analytic(SHIP, omega=W, heading_deg=HEADINGS, dofs=ALL_DOFS)
    r = U / W**2
    np.testing.assert_allclose(six.added_mass[:, SW, YA] - rest.added_mass[:, SW, YA],
                               r * rest.damping[:, SW, SW], rtol=1e-12)
    np.testing.assert_array_equal(six.excitation, rest.excitation)  # Froude-Krylov
    # a yaw-only lateral set still gets the yaw terms of the (restrained) sway strips
    part = from_analytic(moving, omega=W, heading_deg=HEADINGS,
                         dofs=("heave", "roll", "pitch", "yaw"))
    np.testing.assert_array_equal(part.added_mass[:, 3, 3], six.added_mass[:, YA, YA])
    p = six.at(4.0, 135.0)
    assert p.omega_e > 4.0 and p.parameters["a26"] == -p.parameters["a62"] != 0.0
    with pytest.raises(InputError, match="yaw speed terms need the sway") as e:
        stf_increments(part.added_mass, part.damping, omega_e=W, speed=U,
                       dofs=("heave", "roll", "pitch", "yaw"))
    assert "\n" not in str(e.value)


@pytest.fixture(scope="module")
def bem(tmp_path_factory):
    pytest.importorskip("capytaine")
    cache = tmp_path_factory.mktemp("stf6_cache")
    w = np.array([3.0, 6.0])
    kw = dict(omega=w, heading_deg=[90.0], panel_size=0.2, cache_dir=cache, dofs=ALL_DOFS)
    return (w, from_capytaine(SHIP, **kw),
            from_capytaine(SHIP.replace(speed=U), speed_terms="capytaine", **kw),
            from_capytaine(SHIP.replace(speed=U), speed_terms="stf", **kw))


@pytest.mark.slow
def test_capytaine_forward_speed_antisymmetric_sway_yaw_damping_is_stfs(bem):
    w, rest, capy, stf = bem
    assert capy.dofs == ALL_DOFS and stf.source.startswith("capytaine+stf")
    want = -2 * U * rest.added_mass[:, SW, SW]  # STF: B26 - B62 = -2 U A22
    for h in (capy, stf):
        got = h.damping[:, SW, YA] - h.damping[:, YA, SW]
        assert np.all(np.sign(got) == np.sign(want))
        np.testing.assert_allclose(got, want, rtol=0.3)  # measured 0.83, 0.84 of STF's
    # neither changes sway, roll or their coupling (no m-term on sway or roll)
    for i, j in ((SW, SW), (SW, RO), (RO, SW), (RO, RO)):
        for x, x0 in ((capy.added_mass, rest.added_mass), (capy.damping, rest.damping)):
            np.testing.assert_allclose(x[:, i, j], x0[:, i, j], rtol=0,
                                       atol=1e-12 * np.abs(x0[:, i, j]).max())
