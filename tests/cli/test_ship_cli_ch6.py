"""``gimbalsym ship-simulate`` and ``gimbalsym ship-sweep`` (tiny runs on the CasADi VM)."""

from __future__ import annotations

import json

import pytest

from gimbalsym.cli import main

QUICK = ["--duration-s", "3", "--window-s", "1", "--hydro-source", "analytic", "--vm",
         "--no-progress"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("argv, message", [
    (["--model", "ship_6dof", "--config", "free", "--freq-hz", "0.9"],
     "model = 'ship_6dof' is not a Chapter 6 model; valid models are"),
    (["--model", "ship_full_gimbal", "--config", "rigid", "--freq-hz", "0.9"],
     "config = 'rigid' is not a Chapter 6 configuration; valid configurations are bare, "
     "locked, free, pto, pto_thesis"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "2.0"],
     "--freq-hz = 2 Hz is outside the hydrodynamic data; valid range [0.5, 1.2] Hz"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "0.9",
      "--wave-amplitude-m", "-0.1"],
     "--wave-amplitude-m = -0.1 m is out of range; valid range [0, 100] m"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "0.9",
      "--wave-heading-deg", "360"],  # any heading [0, 360) is solved for (issue 19)
     "--wave-heading-deg = 360 deg is out of range; valid range [0, 360) deg"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "0.9",
      "--pivot-m", "-0.141", "0", "2.5"],
     "z_pp = 2.5 m is outside the hull's bounding box of hms_queen_mary_model; valid range"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "0.9",
      "--ship", "titanic"], "ship = 'titanic' is not valid; choose one of"),
    (["--model", "ship_full_gimbal", "--config", "free", "--freq-hz", "0.9",
      "--set", "m_pend"], "--set 'm_pend' must be NAME=VALUE"),
])
def test_ship_simulate_bad_input_is_one_line_exit_2(capsys, argv, message):
    code, out, err = run(capsys, "ship-simulate", *argv, *QUICK)
    assert code == 2, err
    assert message in err and len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err and out == ""


def test_ship_sweep_bad_model_is_one_line_exit_2(capsys):
    code, _, err = run(capsys, "ship-sweep", "--model", "ship_full_gimbal", "bogus", *QUICK)
    assert code == 2 and "model = 'bogus' is not a Chapter 6 model" in err
    assert len(err.strip().splitlines()) == 1


def test_ship_simulate_json(capsys, tmp_path):
    code, out, err = run(capsys, "ship-simulate", "--model", "ship_full_gimbal", "--config",
                         "pto", "--freq-hz", "0.9", "--wave-heading-deg", "165", "--json",
                         *QUICK)
    assert code == 0, err
    doc = json.loads(out)
    m = doc["measures"]
    assert doc["hydro_source"] == "analytic" and doc["pto_reading"] == "connected"
    assert doc["trusted"] and m["energy_closure"] < 1e-6
    assert m["mean_P_elec_w"] > 0 and m["tf_heave_m_per_m"] > 0 and "phi_p_rms_deg" in m
    assert "written" not in doc and not list(tmp_path.iterdir())  # nothing without --out


def test_ship_simulate_out_writes_the_run(capsys, tmp_path):
    code, out, err = run(capsys, "ship-simulate", "--model", "ship_gimbal_2dof", "--config",
                         "pto_thesis", "--freq-hz", "0.8", "--wave-heading-deg", "150",
                         "--out", str(tmp_path), *QUICK)
    assert code == 0, err
    assert "mean_P_thesis" in out
    files = list(tmp_path.glob("ship_simulate_ship_gimbal_2dof_pto_thesis_0.8Hz_150deg.nc"))
    assert len(files) == 1


def test_ship_simulate_diverged_run_exits_1(capsys):
    # the thesis model without PTO in oblique seas at 0.9 Hz (analytic data): cos = 0
    code, _, err = run(capsys, "ship-simulate", "--model", "ship_gimbal_2dof", "--config",
                       "free", "--freq-hz", "0.9", "--wave-heading-deg", "150",
                       "--duration-s", "6", "--window-s", "3", "--hydro-source", "analytic",
                       "--vm", "--no-progress")
    assert code == 1 and "diverged at 0.9 Hz/150 deg" in err


def test_ship_gimbal_2dof_coarse_step_is_untrusted(capsys):
    """No energy audit for the thesis model: at 0.08 s x 1 its P_pto was 34 % off (3.20
    against 2.39 mW) with exit 0; the step-doubling estimate of its measures flags it,
    and the default step stays trusted with the same power to 1e-3."""
    argv = ["ship-simulate", "--model", "ship_gimbal_2dof", "--config", "pto", "--freq-hz",
            "1.2", "--json", "--no-progress"]
    code, out, err = run(capsys, *argv, "--dt-s", "0.08", "--substeps", "1")
    assert code == 1 and "estimated RK4 error" in err and len(err.splitlines()) == 1, err
    coarse = json.loads(out)
    assert not coarse["trusted"] and coarse["measures"]["accuracy_estimate"] > 0.3
    code, out, err = run(capsys, *argv)
    assert code == 0, err
    fine = json.loads(out)
    assert fine["trusted"] and fine["measures"]["accuracy_estimate"] < 1e-4
    ratio = coarse["measures"]["mean_P_pto_w"] / fine["measures"]["mean_P_pto_w"]
    assert ratio > 1.3  # the coarse run really is that wrong


def test_ship_sweep_writes_netcdf_and_plots_and_resumes(capsys, tmp_path):
    argv = ["ship-sweep", "--model", "ship_full_gimbal", "full_gimbal", "--config", "free",
            "pto_thesis", "--freq-hz", "0.8", "0.9", "--wave-heading-deg", "180", "150",
            "--out", str(tmp_path), "--json", *QUICK]
    code, out, err = run(capsys, *argv)
    assert code == 0, err
    doc = json.loads(out)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == sorted(["ch6_full_gimbal_free.nc", "ch6_full_gimbal_pto_thesis.nc",
                            "ch6_ship_full_gimbal_free.nc", "ch6_ship_full_gimbal_pto_thesis.nc",
                            "ch6_transfer.png", "ch6_pendulum_rms.png", "ch6_power.png",
                            "ch6_history.png"])
    assert len(doc["runs"]) == 4 and doc["untrusted"] == {}
    run1 = {(r["model"], r["config"]): r for r in doc["runs"]}
    p = run1[("ship_full_gimbal", "pto_thesis")]["mean_P_thesis_w"]
    assert len(p) == 2 and len(p[0]) == 2 and p[1][1] > 0
    # a second sweep of the same grid loads the finished results (same run key) instead of
    # recomputing them: same numbers, files untouched
    stamp = {p.name: p.stat().st_mtime_ns for p in tmp_path.glob("*.nc")}
    code, out2, err = run(capsys, *argv)
    assert code == 0 and json.loads(out2)["runs"] == doc["runs"]
    assert {p.name: p.stat().st_mtime_ns for p in tmp_path.glob("*.nc")} == stamp
    # ... and another setting recomputes (the key covers the settings)
    code, out3, err = run(capsys, *argv[:-len(QUICK)], *QUICK[:2], "--window-s", "2",
                          *QUICK[4:])
    assert code == 0 and json.loads(out3)["runs"] != doc["runs"]


def test_cli_names_agree_with_the_library_and_help_stays_light():
    import subprocess
    import sys

    from gimbalsym.cli import _ship_options as opt
    from gimbalsym.simulation import ship_configs, ship_settings

    assert opt.MODELS == ship_configs.MODELS
    assert opt.CONFIGURATIONS == ship_configs.CONFIGURATIONS
    assert opt.FREQUENCIES_HZ == ship_settings.FREQUENCIES_HZ
    assert opt.HEADINGS_DEG == ship_settings.HEADINGS_DEG
    assert opt.WAVE_AMPLITUDE == ship_settings.WAVE_AMPLITUDE
    assert opt.HYDRO_SOURCES == ship_settings.HYDRO_SOURCES
    code = ("import sys, gimbalsym.cli as c; c.build_parser(); "
            "print('casadi' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "False"


def test_ship_sweep_without_a_cluster_imports_no_dask_and_restores_it(tmp_path):
    # xarray imports dask (and dask.array its dependencies) on its first Dataset whenever dask
    # is installed; a run in this process uses none of it, so the command hides it while
    # it runs, and gives it back afterwards (an in-process caller can still use dask)
    import subprocess
    import sys

    argv = ["ship-sweep", "--model", "ship_full_gimbal", "--config", "pto", "--freq-hz",
            "0.9", "--wave-heading-deg", "150", "--out", str(tmp_path), "--no-plots",
            *QUICK]
    code = ("import sys, importlib.util; from gimbalsym.cli import main\n"
            f"assert main({argv!r}) == 0\n"
            "print('dask' in sys.modules, importlib.util.find_spec('dask') is not None)\n"
            "import dask.array\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[-1].split() == ["False", "True"]
    assert (tmp_path / "ch6_ship_full_gimbal_pto.nc").is_file()
