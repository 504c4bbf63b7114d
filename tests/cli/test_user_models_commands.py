"""Every command that takes a model takes a user model (issue 20, "done when").

Four models the catalogue does not have, each written in its own file the documented way
and run through the CLI as ``--model file.py:FUNCTION`` - plus the double pendulum of
docs/own_models.md for the resume rules:

- ``cart``: a PyDy-style 3-link pendulum on a cart whose position ``x_c`` is prescribed
  and follows the pivot's x (a declared base-motion role), PTO ``b_gen`` on the first
  joint (a free name), viscous damping on the others;
- ``gimbal``: two rigid bodies on a two-axis joint (outer body about x by ``alpha``,
  inner about the outer's y by ``beta``), a PTO on each axis (``b_outer``, ``b_inner``);
- ``compound``: a double compound pendulum (two rigid links), PTO ``k_gen`` on the upper
  joint;
- ``ship``: a bob on a roll hinge with a PTO composed on the catalogue ship
  (``compose(catalogue_ship("ship_3dof"), [Mount(...)])``).

Checks are physics: runs are trusted and their energy audits close, the harvested power
is the PTO's ``b <qdot^2>`` (>= 0), a base motion along x leaves the x-axis joint of the
two-axis gimbal at rest, the linear frequency-domain power equals a small-amplitude
simulation's, the optimiser's optimum is what a simulation at it harvests; a sweep on two
Dask workers equals the in-process one bit for bit; an edited model file never resumes
from an old run's parts.
"""

from __future__ import annotations

import json
import re
import textwrap
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from gimbalsym.cli import main
from tests.conftest import bob_ship_source

ROOT = Path(__file__).resolve().parents[2]

HEADER = '''\
import sympy as sp

import gimbalsym
from gimbalsym.roles import BaseInput, ModelRoles
from gimbalsym.specs import SignalSpec, nonnegative, positive
from gimbalsym.symbolic import (Frame, LinearPTO, PointMass, RigidBody, ViscousDamping,
                                build_model, inertia_tensor, pivot_inputs)

t = sp.Symbol("t", real=True)
G = positive("g", "m/s^2", "gravitational acceleration", 9.81)
'''

MODELS = {
    "cart": HEADER + '''
N = 3


def define():
    q = [sp.Function(f"q{i}", real=True)(t) for i in range(N)]
    xc = sp.Function("x_c", real=True)(t)
    m = sp.symbols(f"m0:{N}", real=True)
    l = sp.symbols(f"l0:{N}", real=True)
    g, b_gen = sp.symbols("g b_gen", real=True)
    d = sp.symbols(f"d1:{N}", real=True)
    frame, bodies = Frame.translating((xc, 0, 0), t), []
    for i in range(N):  # each link's angle relative to the one above (PyDy's n-link)
        frame = frame.rotated("y", -q[i], f"link{i}")
        bodies.append(PointMass(f"bob{i}", m[i], frame, (0, 0, -l[i])))
        frame = frame.translated((0, 0, -l[i]))
    L = sum(b.kinetic_energy() - b.potential_energy(g) for b in bodies)
    forces = [LinearPTO(q[0], b_gen)] + [ViscousDamping(q[i], d[i - 1]) for i in range(1, N)]
    eom = gimbalsym.derive(L, q, forces=forces, inputs=[xc])
    specs = {"g": G, "b_gen": nonnegative("b_gen", "N*m*s/rad", "PTO damping", 0.05)}
    for i in range(N):
        specs[f"m{i}"] = positive(f"m{i}", "kg", f"bob {i}", 0.4)
        specs[f"l{i}"] = positive(f"l{i}", "m", f"link {i}", 0.25)
    for i in range(1, N):
        specs[f"d{i}"] = nonnegative(f"d{i}", "N*m*s/rad", f"joint {i} damping", 0.005)
    inputs = {n: SignalSpec(n, u, "cart motion") for n, u in
              (("x_c", "m"), ("x_c_dot", "m/s"), ("x_c_ddot", "m/s^2"))}
    return build_model(name="cart_3link", description="3-link pendulum on a cart",
                       eom=eom, parameters=specs, inputs=inputs, forces=forces,
                       roles=ModelRoles(base=(BaseInput("x_c", channel="X_p"),)))
''',
    "gimbal": HEADER + '''

def define():
    alpha, beta = (sp.Function(n, real=True)(t) for n in ("alpha", "beta"))
    X, Y = (sp.Function(n, real=True)(t) for n in ("X_p", "Y_p"))
    mo, mi, lo, li, Io, Ii, g, bo, bi = sp.symbols(
        "m_o m_i l_o l_i I_o I_i g b_outer b_inner", real=True)
    outer = Frame.translating((X, Y, 0), t).rotated("x", alpha, "outer")
    inner = outer.rotated("y", -beta, "inner")
    bodies = [RigidBody("outer", mo, outer, (0, 0, -lo), inertia_tensor(Io, Io, Io)),
              RigidBody("inner", mi, inner, (0, 0, -li), inertia_tensor(Ii, Ii, Ii))]
    L = sum(b.kinetic_energy() - b.potential_energy(g) for b in bodies)
    forces = [LinearPTO(alpha, bo), LinearPTO(beta, bi)]
    eom = gimbalsym.derive(L, [alpha, beta], forces=forces, inputs=[X, Y])
    specs = {"g": G,
             "m_o": positive("m_o", "kg", "outer body", 0.3),
             "m_i": positive("m_i", "kg", "inner body", 1.0),
             "l_o": positive("l_o", "m", "outer CG below the pivot", 0.05),
             "l_i": positive("l_i", "m", "inner CG below the pivot", 0.3),
             "I_o": positive("I_o", "kg*m^2", "outer body inertia about its CG", 0.002),
             "I_i": positive("I_i", "kg*m^2", "inner body inertia about its CG", 0.01),
             "b_outer": nonnegative("b_outer", "N*m*s/rad", "outer PTO damping", 0.1),
             "b_inner": nonnegative("b_inner", "N*m*s/rad", "inner PTO damping", 0.1)}
    return build_model(name="two_axis_bodies", description="two bodies on a 2-axis joint",
                       eom=eom, parameters=specs, inputs=pivot_inputs(("X_p", "Y_p")),
                       forces=forces)
''',
    "compound": HEADER + '''

def define():
    a1, a2 = (sp.Function(n, real=True)(t) for n in ("a1", "a2"))
    X = sp.Function("X_p", real=True)(t)
    m1, m2, l1, c1, c2, J1, J2, g, k = sp.symbols("m1 m2 l1 c1 c2 J1 J2 g k_gen", real=True)
    top = Frame.translating((X, 0, 0), t).rotated("y", -a1, "top")
    low = top.translated((0, 0, -l1)).rotated("y", -a2, "low")
    bodies = [RigidBody("upper", m1, top, (0, 0, -c1), inertia_tensor(J1, J1, J1)),
              RigidBody("lower", m2, low, (0, 0, -c2), inertia_tensor(J2, J2, J2))]
    L = sum(b.kinetic_energy() - b.potential_energy(g) for b in bodies)
    forces = [LinearPTO(a1, k)]
    eom = gimbalsym.derive(L, [a1, a2], forces=forces, inputs=[X])
    specs = {"g": G,
             "m1": positive("m1", "kg", "upper link", 1.0),
             "m2": positive("m2", "kg", "lower link", 0.5),
             "l1": positive("l1", "m", "upper link length", 0.3),
             "c1": positive("c1", "m", "upper CG", 0.15),
             "c2": positive("c2", "m", "lower CG", 0.1),
             "J1": positive("J1", "kg*m^2", "upper inertia about its CG", 0.0075),
             "J2": positive("J2", "kg*m^2", "lower inertia about its CG", 0.0017),
             "k_gen": nonnegative("k_gen", "N*m*s/rad", "PTO damping", 0.05)}
    return build_model(name="double_compound_pto", description="double compound pendulum",
                       eom=eom, parameters=specs, inputs=pivot_inputs(("X_p",)), forces=forces)
''',
    "ship": bob_ship_source("x", "roll"),
}

# the wave grid of the ship runs: two frequencies, one heading, short runs (analytic
# hydrodynamics, CasADi VM: no BEM, no C build)
SHIP_ARGS = ["--wave-heading-deg", "165", "--duration-s", "20", "--window-s", "10",
             "--hydro-source", "analytic", "--vm", "--no-progress", "--json"]


def run(argv: list[str], capsys) -> tuple[int, str, str]:
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("own_models")
    out = {}
    for name, text in MODELS.items():
        out[name] = folder / f"{name}.py"
        out[name].write_text(text, encoding="utf-8")
    return out


def _json(argv: list[str], capsys) -> dict:
    code, out, err = run(argv, capsys)
    assert code == 0, err
    return json.loads(out)


# -- base-driven models: simulate, sweep, optimise-pto -------------------------------------
def test_cart_simulate_is_trusted_and_its_pto_power_is_b_qdot2(files, capsys):
    doc = _json(["simulate", "--model", str(files["cart"]), "--freq-hz", "0.9",
                 "--duration-s", "30", "--json", "--no-progress"], capsys)
    assert doc["model"] == "cart_3link" and doc["trusted"]
    assert doc["energy_audit"]["closes"] and doc["energy_audit"]["missing"] == []
    assert doc["energy_audit"]["relative_closure"] < 1e-6
    ss = doc["steady_state"]
    assert ss["rms_q0_deg"] > 0.5  # the cart's motion along the pivot's x drives it
    assert ss["mean_P_pto_w"] > 0.0
    assert ss["mean_P_pto_w"] == pytest.approx(0.05 * ss["rms_q0_dot_rad_s"] ** 2, rel=2e-3)


def test_cart_sweep_reads_the_base_role_and_the_free_pto_name(files, tmp_path, capsys):
    doc = _json(["sweep", "--model", str(files["cart"]), "--freq-hz", "0.8", "1.0",
                 "--base-angle-deg", "0", "60", "--duration-s", "30", "--out", str(tmp_path),
                 "--no-plots", "--no-progress", "--json"], capsys)
    assert doc["case"] == "user" and doc["model"] == "cart_3link"
    assert doc["untrusted_runs"] == 0 and doc["max_energy_closure"] < 1e-6
    ds = xr.open_dataset(tmp_path / "user_cart_3link.nc")
    p = ds["mean_P_pto"].values
    assert np.all(p >= 0.0)
    # the cart follows the pivot's x, X_o cos(mu): at mu = 60 deg a quarter of the power
    # (small motion: the linear scaling, to its 0.4 % nonlinearity)
    assert np.all(p > 0.0)
    np.testing.assert_allclose(p[:, 1] / p[:, 0], 0.25, rtol=1e-2)


@pytest.fixture(scope="module")
def gimbal_in_process(files, tmp_path_factory):
    out = tmp_path_factory.mktemp("gimbal_here")
    code = main(["sweep", "--model", f"{files['gimbal']}:define", "--freq-hz", "0.8", "0.9",
                 "--base-angle-deg", "0", "45", "--duration-s", "30", "--out", str(out),
                 "--no-progress", "--json"])
    assert code == 0
    return out


def test_two_axis_sweep_is_trusted_and_a_base_motion_along_x_leaves_the_x_axis_still(
        gimbal_in_process, capsys):
    capsys.readouterr()
    ds = xr.open_dataset(gimbal_in_process / "user_two_axis_bodies.nc")
    assert int(ds["trusted"].min()) == 1 and float(ds["energy_closure"].max()) < 1e-6
    assert ds.attrs["free"] == "alpha,beta" and ds.attrs["case"] == "user"
    # mu = 0: the pivot moves along x, in the plane of the inner joint (about y); the outer
    # joint (about x) is not excited at all
    mu0 = ds.sel(heading=0.0)
    assert np.all(mu0["rms_beta"].values > 0.01)
    assert np.all(mu0["rms_alpha"].values < 1e-9 * mu0["rms_beta"].values)
    mu45 = ds.sel(heading=45.0)
    assert np.all(mu45["rms_alpha"].values > 0.001)
    for q, b in (("alpha", 0.1), ("beta", 0.1)):  # each PTO harvests b <qdot^2>
        np.testing.assert_allclose(mu45[f"mean_P_pto_{q}"].values,
                                   b * mu45[f"rms_{q}_dot"].values ** 2, rtol=3e-3)
    assert sorted(p.name for p in gimbal_in_process.iterdir()) == [
        "user_two_axis_bodies.nc", "user_two_axis_bodies_history.png",
        "user_two_axis_bodies_power.png", "user_two_axis_bodies_rms.png"]


def test_two_axis_sweep_on_two_dask_workers_equals_in_process_bit_for_bit(
        files, gimbal_in_process, tmp_path, capsys, on_cluster):
    # on_cluster: the LocalCluster `--workers 2` starts (2 worker processes; conftest.py),
    # started once for this module's Dask runs
    code, _, err = run(["sweep", "--model", f"{files['gimbal']}:define", "--freq-hz", "0.8",
                        "0.9", "--base-angle-deg", "0", "45", "--duration-s", "30", "--out",
                        str(tmp_path), "--no-plots", "--no-progress", "--json",
                        "--scheduler", on_cluster.scheduler], capsys)
    assert code == 0, err
    here = xr.open_dataset(gimbal_in_process / "user_two_axis_bodies.nc")
    there = xr.open_dataset(tmp_path / "user_two_axis_bodies.nc")
    assert set(here.data_vars) == set(there.data_vars)
    for name in here.data_vars:
        assert np.array_equal(here[name].values, there[name].values), name
    assert here.attrs["model_reference"] == there.attrs["model_reference"]


def _linear_power(ref: str, f: float, amplitude: float, damping: str, value: float) -> float:
    import gimbalsym
    from gimbalsym.linear.frequency_response import frequency_response

    fr = frequency_response(gimbalsym.load_model(ref), frequency_hz=[f],
                            parameters={damping: value})
    return float(fr.scaled(amplitude)[1]["P_pto"][0, 0])


def test_compound_small_motion_power_equals_the_frequency_domain(files, capsys):
    ref = f"{files['compound']}:define"
    doc = _json(["simulate", "--model", ref, "--freq-hz", "1.0", "--amplitude-m", "0.0005",
                 "--duration-s", "60", "--json", "--no-progress"], capsys)
    assert doc["trusted"] and doc["energy_audit"]["relative_closure"] < 1e-6
    simulated = doc["steady_state"]["mean_P_pto_w"]
    linear = _linear_power(ref, 1.0, 0.0005, "k_gen", 0.05)
    assert simulated > 0.0 and simulated == pytest.approx(linear, rel=5e-3)


def test_compound_optimum_is_what_a_simulation_at_it_harvests(files, capsys):
    ref = f"{files['compound']}:define"
    doc = _json(["optimise-pto", "--model", ref, "--freq-hz", "1.0", "--base-angle-deg", "0",
                 "--json", "--no-progress"], capsys)
    assert doc["model"] == "double_compound_pto" and doc["trusted"]
    k_opt, power = doc["design"]["k_gen"], doc["power_w"]
    assert k_opt > 0.0 and power > 0.0
    sim = _json(["simulate", "--model", ref, "--freq-hz", "1.0", "--duration-s", "60",
                 "--set", f"k_gen={k_opt!r}", "--json", "--no-progress"], capsys)
    assert sim["trusted"]
    assert sim["steady_state"]["mean_P_pto_w"] == pytest.approx(power, rel=3e-3)
    # the optimum beats its neighbours (the optimiser's claim, checked by simulation)
    for k in (0.5 * k_opt, 2.0 * k_opt):
        other = _json(["simulate", "--model", ref, "--freq-hz", "1.0", "--duration-s", "60",
                       "--set", f"k_gen={k!r}", "--json", "--no-progress"], capsys)
        assert other["steady_state"]["mean_P_pto_w"] < sim["steady_state"]["mean_P_pto_w"]


# -- the model composed on the catalogue ship: ship-simulate, ship-sweep -------------------
def test_ship_simulate_of_a_composed_model_closes_its_audit(files, tmp_path, capsys):
    doc = _json(["ship-simulate", "--model", str(files["ship"]), "--config", "free",
                 "--freq-hz", "0.8", "--out", str(tmp_path), *SHIP_ARGS], capsys)
    assert doc["model"] == "roll_bob_ship" and doc["coupling"] == "two-way"
    assert doc["trusted"] and doc["pto_reading"] == "model"
    m = doc["measures"]
    assert m["energy_closure"] < 1e-5 and m["wave_work_j"] > 0.0
    assert m["a_rms_deg"] > 0.1  # the ship's roll swings the hinge
    assert m["mean_P_pto_w"] > 0.0
    assert m["mean_P_pto_w"] == pytest.approx(0.05 * m["rms_a_dot_rad_s"] ** 2, rel=5e-3)
    assert [p.name for p in tmp_path.iterdir()] == [
        "ship_simulate_roll_bob_ship_free_0.8Hz_165deg.nc"]


def test_ship_sweep_runs_a_composed_model_free_and_locked(files, tmp_path, capsys,
                                                         on_cluster):
    doc = _json(["ship-sweep", "--model", str(files["ship"]), "--freq-hz", "0.7", "0.9",
                 "--out", str(tmp_path), *SHIP_ARGS], capsys)
    runs = {r["config"]: r for r in doc["runs"]}
    assert sorted(runs) == ["free", "locked"] and doc["untrusted"] == {}
    free, locked = runs["free"], runs["locked"]
    assert all(r["model"] == "roll_bob_ship" for r in runs.values())
    assert np.all(np.array(free["mean_P_pto_w"]) > 0.0)
    assert np.all(np.array(locked["rms_a_rad"]) == 0.0)  # locked: it neither swings
    assert np.all(np.array(locked["mean_P_pto_w"]) == 0.0)  # nor harvests
    assert max(max(row) for row in free["energy_closure"]) < 1e-5
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "ch6_roll_bob_ship_free.nc", "ch6_roll_bob_ship_locked.nc"]
    # on two Dask workers (they load the model from its file's artefact): the same numbers
    there = _json(["ship-sweep", "--model", str(files["ship"]), "--config", "free",
                   "--freq-hz", "0.7", "0.9", "--scheduler", on_cluster.scheduler,
                   *SHIP_ARGS], capsys)
    assert there["runs"] == [free]


def test_ship_commands_name_what_a_base_driven_model_lacks(files, capsys):
    code, out, err = run(["ship-simulate", "--model", str(files["compound"]), "--config",
                          "free", "--freq-hz", "0.8", *SHIP_ARGS], capsys)
    assert code == 2 and out == "" and "Traceback" not in err
    line = err.strip().splitlines()[-1]
    assert "not a ship-coupled model" in line and "z_s, phi_s, theta_s" in line
    code, _, err = run(["ship-simulate", "--model", str(files["ship"]), "--config", "pto",
                        "--freq-hz", "0.8", *SHIP_ARGS], capsys)
    assert code == 2 and "free, locked" in err.strip().splitlines()[-1]
    code, _, err = run(["sweep", "--model", str(files["ship"]), "--freq-hz", "0.8"], capsys)
    assert code == 2 and "ship-sweep" in err.strip().splitlines()[-1]
    code, _, err = run(["simulate", "--model", str(files["ship"]), "--freq-hz", "0.8"], capsys)
    line = err.strip().splitlines()[-1]
    assert code == 2 and f"ship-simulate --model {files['ship']}:define --config free" in line


def test_an_entry_point_is_shipped_to_workers_as_its_module_file(tmp_path, monkeypatch):
    """Dask workers need neither the distribution nor the package on their path."""
    from gimbalsym.user_models import portable_reference, resolve_model

    pkg = tmp_path / "my_ship_models"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("", encoding="utf-8")
    (pkg / "boats.py").write_text(MODELS["ship"], encoding="utf-8")
    info = tmp_path / "my_ship_models-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: my_ship_models\n"
                                   "Version: 1.0\n", encoding="utf-8")
    (info / "entry_points.txt").write_text(
        "[gimbalsym.models]\nroll_bob_ship = my_ship_models.boats:define\n", encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    ref = portable_reference("roll_bob_ship")
    assert ref == f"{(pkg / 'boats.py').resolve()}:define"
    here, there = resolve_model("roll_bob_ship"), resolve_model(ref)
    assert there.module is None  # loaded from the file, nothing imported
    assert (here.key, here.artefact_dir, here.sources()) == \
        (there.key, there.artefact_dir, there.sources())
    assert portable_reference("full_gimbal") == "full_gimbal"


# -- resume: an edited model file never mixes with an old run's parts ----------------------
def _harvester_source(m2: float, comment: str = "") -> str:
    src = re.search(r"```python\n(.*?)```",
                    (ROOT / "docs" / "own_models.md").read_text(encoding="utf-8"),
                    flags=re.S).group(1)
    return comment + src.replace('"lower mass", 0.5)', f'"lower mass", {m2!r})')


@pytest.mark.parametrize("edit", ["parameter", "comment"])
def test_an_edited_model_file_never_resumes_from_old_parts(edit, tmp_path, capsys):
    from gimbalsym.errors import SweepPartWarning
    from gimbalsym.simulation.campaign import CampaignSettings, run_campaign

    path = tmp_path / "harvester.py"
    path.write_text(_harvester_source(0.5), encoding="utf-8")
    ref = f"{path}:define"
    assert main(["regenerate", ref]) == 0
    s = CampaignSettings(frequencies_hz=(0.7, 0.8), headings_deg=(0.0,), duration=30.0)
    out = tmp_path / "out"

    def stop(f):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(None, ref, settings=s, out_dir=out, progress=False, on_block=stop)
    assert len(list(out.glob(".*.parts/*/*.nc"))) == 1  # one frequency finished
    new = _harvester_source(0.75) if edit == "parameter" else \
        _harvester_source(0.5, textwrap.dedent("""\
            # the same model, one comment more: the same generated code
            """))
    path.write_text(new, encoding="utf-8")
    code, _, err = run(["sweep", "--model", ref, "--freq-hz", "0.7", "0.8",
                        "--base-angle-deg", "0", "--duration-s", "30"], capsys)
    assert code == 3 and "is stale" in err  # never run on the old artefact
    assert main(["regenerate", ref]) == 0
    computed: list[float] = []
    with pytest.warns(SweepPartWarning):
        ds = run_campaign(None, ref, settings=s, out_dir=out, progress=False,
                          on_block=computed.append)
    assert sorted(computed) == [0.7, 0.8]  # nothing resumed from the old file's parts
    fresh = run_campaign(None, ref, settings=s, progress=False)
    for name in ("rms_theta_1", "rms_theta_2", "mean_P_pto", "energy_closure"):
        assert np.array_equal(ds[name].values, fresh[name].values), name


def test_an_edited_ship_model_is_recomputed_not_loaded_from_the_old_result(tmp_path, capsys):
    path = tmp_path / "boat.py"
    path.write_text(MODELS["ship"], encoding="utf-8")
    argv = ["ship-sweep", "--model", str(path), "--config", "free", "--freq-hz", "0.9",
            "--out", str(tmp_path / "out"), *SHIP_ARGS]
    (before,) = _json(argv, capsys)["runs"]
    path.write_text(MODELS["ship"].replace('"PTO damping", 0.05)', '"PTO damping", 0.1)'),
                    encoding="utf-8")
    assert run(["regenerate", str(path)], capsys)[0] == 0
    (after,) = _json(argv, capsys)["runs"]
    p0, p1 = before["mean_P_pto_w"][0][0], after["mean_P_pto_w"][0][0]
    # twice the damping: another result (its file was not reused), and still b <a_dot^2>
    assert p1 != p0 and p1 > 0.0
