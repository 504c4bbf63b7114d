"""Six-DOF hydrodynamic data: ``ShipHydrodynamics(dofs=...)``, the analytic surge/sway/yaw
source, Capytaine in six DOFs, the wave forces of a six-DOF model.

The heave-roll-pitch block of the six-DOF data is the three-DOF data (analytic: exactly;
Capytaine: the radiation problems of a DOF do not depend on which other DOFs are solved);
a port-starboard symmetric hull in head seas has no sway, roll or yaw excitation; the
analytic sway/yaw damping rests on Newman's relation, checked on heave against the strip
damping it must reproduce.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from gimbalsym.errors import InputError
from gimbalsym.excitation.waves import RegularWaveForces
from gimbalsym.hydro.coefficients import (
    ALL_DOFS,
    DOFS,
    ShipHydrodynamics,
    csv_columns,
    from_point,
)
from gimbalsym.hydro.hydro_tables import from_csv
from gimbalsym.hydro.memory import memory_pairs, radiation_memory
from gimbalsym.ship.analytic import equivalent_box_breadth
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.horizontal import box_froude_krylov, haskind_damping, lamb_k1
from gimbalsym.ship.hydrodynamics import from_analytic, from_capytaine

SHIP = get_ship("hms_queen_mary_model")
W = 2 * np.pi * np.array([0.5, 0.7, 0.9, 1.1])
HEADINGS = [90.0, 135.0, 180.0]
HRP = [ALL_DOFS.index(d) for d in DOFS]


@pytest.fixture(scope="module")
def six():
    return from_analytic(SHIP, omega=W, heading_deg=HEADINGS, dofs=ALL_DOFS)


def test_the_heave_roll_pitch_block_of_six_dof_analytic_data_is_the_three_dof_data(six):
    three = from_analytic(SHIP, omega=W, heading_deg=HEADINGS)
    ix = np.ix_(HRP, HRP)
    np.testing.assert_array_equal(six.added_mass[:, HRP][:, :, HRP], three.added_mass)
    np.testing.assert_array_equal(six.damping[:, HRP][:, :, HRP], three.damping)
    np.testing.assert_array_equal(six.restoring[ix], three.restoring)
    np.testing.assert_array_equal(six.inertia[ix], three.inertia)
    np.testing.assert_array_equal(six.excitation[:, :, HRP], three.excitation)
    p6, p3 = six.at(W[1], 135.0), three.at(W[1], 135.0)
    assert {k: v for k, v in p6.parameters.items() if k in p3.parameters} == p3.parameters
    assert six.dofs == ALL_DOFS and six.excitation.shape == (W.size, 3, 6)


def test_symmetric_hull_excitation_head_and_beam_seas(six):
    F = np.abs(six.excitation)
    head, beam = HEADINGS.index(180.0), HEADINGS.index(90.0)
    lat = [ALL_DOFS.index(d) for d in ("sway", "roll", "yaw")]
    lon = [ALL_DOFS.index(d) for d in ("surge", "heave", "pitch")]
    scale = F.max()
    assert F[:, head][:, lat].max() < 1e-12 * scale  # head seas: no lateral excitation
    assert F[:, head][:, lon].min() > 1e-3 * scale
    surge, yaw, sway = (ALL_DOFS.index(d) for d in ("surge", "yaw", "sway"))
    assert F[:, beam, surge].max() < 1e-12 * scale  # beam seas on a fore-aft symmetric box
    assert F[:, beam, yaw].max() < 1e-12 * scale
    assert F[:, beam, sway].min() > 1e-2 * scale
    oblique = HEADINGS.index(135.0)
    assert F[:, oblique, yaw].min() > 1e-4 * scale  # quartering: yaw is excited


def test_newman_relation_reproduces_the_strip_heave_damping():
    """Haskind/Newman on the box's Froude-Krylov heave force vs the strip b33 of the
    analytic source: two routes to one radiation damping (slender-body limit)."""
    from scipy import special

    be, L, d, g = equivalent_box_breadth(SHIP), SHIP.length_wl, SHIP.draft, 9.81
    k = W**2 / g

    def f3(beta):
        kk, cb, sb = k[:, None], np.cos(beta)[None, :], np.sin(beta)[None, :]
        return (SHIP.rho * g * np.exp(-kk * d) * L * be * special.spherical_jn(0, kk * L * cb / 2)
                * special.spherical_jn(0, kk * be * sb / 2))

    b33 = haskind_damping(f3, omega=W, rho=SHIP.rho, g=g)
    strip = from_analytic(SHIP, omega=W, heading_deg=[180.0]).damping[:, 0, 0]
    # the 3-D relation has the end effects the 2-D strips lack: a few per cent (5.5 % max)
    np.testing.assert_allclose(b33, strip, rtol=0.08)


def test_froude_krylov_box_long_wave_limits():
    """Long waves: sway force -> -i rho g T L b k sin(beta) ... the hydrostatic pressure
    gradient times the volume, i.e. -i k rho g V sin(beta) (and surge with cos)."""
    L, b, T, rho, g = 2.0, 0.3, 0.1, 1000.0, 9.81
    k = np.array([1e-4])
    beta = np.array([0.3, 1.1])
    f = box_froude_krylov(length=L, breadth=b, draft=T, k=k, beta=beta, rho=rho, g=g)
    V = L * b * T
    np.testing.assert_allclose(f["1"][0], -1j * k[0] * rho * g * V * np.cos(beta), rtol=1e-3)
    np.testing.assert_allclose(f["2"][0], -1j * k[0] * rho * g * V * np.sin(beta), rtol=1e-3)


def test_lamb_k1_of_a_sphere_is_one_half_and_slender_spheroids_tend_to_zero():
    # V is the half body: the double body of semi-axes L/2, b; a sphere when b = L/2
    a = 1.0
    half_sphere = 2 * np.pi * a**3 / 3
    assert lamb_k1(2 * a * (1 + 1e-6), half_sphere) == pytest.approx(0.5, rel=1e-4)
    assert lamb_k1(10.0, 0.05) < 0.02


def test_six_dof_tables_and_points_round_trip(six, tmp_path):
    path = six.to_csv(tmp_path / "six.csv")
    back = from_csv(path)
    assert back.dofs == ALL_DOFS
    p, q = six.at(W[2], 135.0), back.at(W[2], 135.0)
    assert p.parameters == pytest.approx(q.parameters, rel=1e-15)
    np.testing.assert_allclose(p.excitation, q.excitation, rtol=1e-15)
    assert "F6_re" in csv_columns(ALL_DOFS) and "F1_re" not in csv_columns(DOFS)
    pt = from_point(p)
    assert pt.dofs == ALL_DOFS and pt.at(W[2], 135.0).parameters == p.parameters


def test_wave_forces_of_six_dof_data_drive_F1_to_F6(six):
    waves = RegularWaveForces(hydrodynamics=six, frequency_hz=0.8, heading_deg=135.0,
                              wave_amplitude=0.01)
    assert waves.channels == ("F1", "F2", "F3", "F4", "F5", "F6")
    assert waves.channel_units["F6"] == "N*m" and waves.channel_units["F2"] == "N"
    again = RegularWaveForces.from_record(waves.record())
    np.testing.assert_allclose(again.phasor_vector(), waves.phasor_vector(), rtol=1e-15)
    three = RegularWaveForces(hydrodynamics=from_analytic(SHIP, omega=W, heading_deg=HEADINGS),
                              frequency_hz=0.8, heading_deg=135.0, wave_amplitude=0.01)
    assert three.channels == ("F3", "F4", "F5") and "dofs" not in three.record()


@pytest.mark.parametrize("dofs, words", [
    (("heave", "drift"), ["'drift'", "distinct names"]),
    ((), ["dofs", "not valid"]),
    (("roll", "heave"), ["matrix order"]),
])
def test_bad_dofs_and_shapes(six, dofs, words):
    with pytest.raises(InputError) as err:
        ShipHydrodynamics(omega=W, heading_deg=HEADINGS, added_mass=six.added_mass,
                          damping=six.damping, restoring=six.restoring, inertia=six.inertia,
                          excitation=six.excitation, dofs=dofs)
    assert all(w in str(err.value) for w in words), str(err.value)
    with pytest.raises(InputError, match=r"shape \(4, 3, 3\)"):
        ShipHydrodynamics(omega=W, heading_deg=HEADINGS, added_mass=six.added_mass,
                          damping=six.damping, restoring=six.restoring, inertia=six.inertia,
                          excitation=six.excitation)


def test_capytaine_needs_roll_among_its_dofs():
    with pytest.raises(InputError, match="must contain roll"):
        from_capytaine(SHIP, omega=W, heading_deg=[180.0], dofs=("heave", "pitch"))


def test_capytaine_six_dof_heave_roll_pitch_block_is_the_three_dof_solve(tmp_path):
    pytest.importorskip("capytaine")
    w = 2 * np.pi * np.array([0.9])
    kw = dict(omega=w, heading_deg=[135.0], panel_size=0.12, cache_dir=tmp_path)
    six = from_capytaine(SHIP, dofs=ALL_DOFS, **kw)
    three = from_capytaine(SHIP, **kw)
    ix = np.ix_(HRP, HRP)
    scale = np.abs(three.added_mass).max()
    np.testing.assert_allclose(six.added_mass[0][ix], three.added_mass[0], rtol=1e-6,
                               atol=1e-9 * scale)
    np.testing.assert_allclose(six.excitation[0, 0, HRP], three.excitation[0, 0], rtol=1e-6)
    # the symmetric hull: no surge-heave-pitch / sway-roll-yaw coupling in the added mass
    lon = [ALL_DOFS.index(d) for d in ("surge", "heave", "pitch")]
    lat = [ALL_DOFS.index(d) for d in ("sway", "roll", "yaw")]
    A = six.added_mass[0]
    assert np.abs(A[np.ix_(lon, lat)]).max() < 1e-6 * np.abs(A).max()
    # the analytic sway added mass is the right size (plate strips vs panels)
    a22 = from_analytic(SHIP, omega=w, heading_deg=[135.0], dofs=ALL_DOFS).added_mass[0, 1, 1]
    assert 0.3 < a22 / A[1, 1] < 3.0


def test_the_radiation_memory_of_six_dof_data_at_rest():
    # every pair of the symmetric hull that has damping gets memory; the heave-roll-pitch
    # block is the three-DOF memory's (same sampling); the memory forces are six-vectors
    w = np.linspace(1.0, 16.0, 31)
    fit = {"dt": np.pi / 64, "t_max": 20.0}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the passivity-correction notice
        six = radiation_memory(from_analytic(SHIP, omega=w, heading_deg=[90.0],
                                             dofs=ALL_DOFS), **fit)
        three = radiation_memory(from_analytic(SHIP, omega=w, heading_deg=[90.0]), **fit)
    assert {p.name for p in six.pairs} == {"11", "22", "33", "44", "55", "66"}
    assert set(six.neglected) == {"13", "15", "24", "26", "31", "35", "42", "46", "51",
                                  "53", "62", "64"}  # the strips' couplings are zero
    assert len(memory_pairs(ALL_DOFS)) == 18 and six.matrices()[2].shape[0] == 6
    K6, K3 = six.frequency_response(w), three.frequency_response(w)
    np.testing.assert_array_equal(K6[:, HRP][:, :, HRP], K3)
    assert six.stable and six.passivity_margin() >= 0.0
    with pytest.raises(InputError, match="viscous_damping must be 6 or 6x6"):
        radiation_memory(from_analytic(SHIP, omega=w, heading_deg=[90.0], dofs=ALL_DOFS),
                         viscous_damping=[0.0, 1.0, 0.0])
