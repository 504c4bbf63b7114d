"""User models on the CLI: ``--model file.py:FUNCTION`` and the ``gimbalsym.models`` entry points.

The model is the double pendulum harvester of docs/own_models.md, its file copied from the
page into the test's own folder; its checks
are physics: the small-angle frequencies equal the analytic double pendulum's, a run's
energy audit closes and its mean PTO power is ``c <theta_dot^2>``, and the optimiser's
optimum is the power a simulation at that damping harvests.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from gimbalsym.cli import main

ROOT = Path(__file__).resolve().parents[2]
# the model file exactly as the docs page shows it (its first python block)
MODEL_SOURCE = re.search(r"```python\n(.*?)```",
                         (ROOT / "docs" / "own_models.md").read_text(encoding="utf-8"),
                         flags=re.S).group(1)
M2_DEFAULT = '"lower mass", 0.5)'
M1, L1, L2, G = 1.0, 0.3, 0.2, 9.81


def write_model(folder: Path, *, m2: float = 0.5, name: str = "harvester.py") -> Path:
    path = folder / name
    assert MODEL_SOURCE.count(M2_DEFAULT) == 1
    path.write_text(MODEL_SOURCE.replace(M2_DEFAULT, f'"lower mass", {m2!r})'),
                    encoding="utf-8")
    return path


def analytic_frequencies_hz(m2: float, l2: float = L2) -> np.ndarray:
    """Small-angle modes of the double pendulum: M q'' + K q = 0 about the hanging rest."""
    mass = np.array([[(M1 + m2) * L1**2, m2 * L1 * l2], [m2 * L1 * l2, m2 * l2**2]])
    stiffness = np.diag([(M1 + m2) * G * L1, m2 * G * l2])
    w2 = np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real
    return np.sort(np.sqrt(w2)) / (2 * np.pi)


def run(argv: list[str], capsys) -> tuple[int, str, str]:
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def model_file(tmp_path_factory) -> Path:
    """One model file for the commands that only read it (derived once, on first use)."""
    return write_model(tmp_path_factory.mktemp("user_model"))


def test_show_derives_on_first_use_and_gives_the_analytic_frequencies(model_file, capsys):
    ref = f"{model_file}:define_double_pendulum"
    artefact = model_file.parent / "generated" / "harvester.define_double_pendulum.py"
    assert not artefact.exists()
    code, out, err = run(["show", ref, "--json"], capsys)
    assert code == 0, err
    assert "first use of model" in err and artefact.is_file()
    assert (model_file.parent / "generated" / "harvester.define_double_pendulum.md").is_file()
    doc = json.loads(out)
    assert doc["model"] == "double_pendulum_pto"
    assert doc["coordinates"] == ["theta_1", "theta_2"]
    hz = sorted(f["freq_hz"] for f in doc["natural_frequencies_hz"])
    np.testing.assert_allclose(hz, analytic_frequencies_hz(0.5), rtol=1e-9)
    # second use: read from the artefact, nothing derived
    code, _, err = run(["show", ref, "--no-frequencies"], capsys)
    assert code == 0 and "first use" not in err


def test_regenerate_writes_the_users_generated_folder_or_out(model_file, tmp_path, capsys):
    from gimbalsym.paths import generated_dir

    package = sorted(p.name for p in generated_dir().iterdir())
    ref = str(model_file)  # no :FUNCTION -> define()
    code, out, err = run(["regenerate", ref, "--json"], capsys)
    assert code == 0, err
    (row,) = json.loads(out)["models"]
    artefact = model_file.parent / "generated" / "harvester.define.py"
    assert row["model"] == "double_pendulum_pto" and Path(row["artefact"]) == artefact
    header = artefact.read_text(encoding="utf-8").splitlines()[1]
    assert f"gimbalsym regenerate {model_file.resolve()}:define" in header
    code, out, err = run(["regenerate", ref, "--out", str(tmp_path / "elsewhere"), "--json"],
                         capsys)
    assert code == 0, err
    assert (tmp_path / "elsewhere" / "harvester.define.py").is_file()
    assert sorted(p.name for p in generated_dir().iterdir()) == package  # package untouched


def test_simulate_a_user_model_is_trusted_and_its_pto_power_is_c_qdot2(model_file, capsys):
    code, out, err = run(["simulate", "--model", f"{model_file}:define_double_pendulum",
                          "--freq-hz", "0.8", "--duration-s", "30", "--json",
                          "--no-progress"], capsys)
    assert code == 0, err
    doc = json.loads(out)
    assert doc["model"] == "double_pendulum_pto" and doc["trusted"]
    assert doc["energy_audit"]["closes"] and doc["energy_audit"]["relative_closure"] < 1e-6
    ss = doc["steady_state"]
    assert ss["rms_theta_1_deg"] > 1.0  # driven near its 0.79 Hz mode: it moves
    assert ss["mean_P_pto_w"] == pytest.approx(0.05 * ss["rms_theta_1_dot_rad_s"] ** 2,
                                               rel=2e-3)


def test_optimise_pto_optimum_is_what_a_simulation_at_it_harvests(model_file, capsys):
    ref = f"{model_file}:define_double_pendulum"
    code, out, err = run(["optimise-pto", "--model", ref, "--freq-hz", "0.8",
                          "--base-angle-deg", "0", "--json", "--no-progress"], capsys)
    assert code == 0, err
    doc = json.loads(out)
    assert doc["model"] == "double_pendulum_pto" and doc["trusted"]
    c_opt, power = doc["design"]["c_pto_theta_1"], doc["power_w"]
    assert 0.0 < c_opt and power > 0.0
    code, out, err = run(["simulate", "--model", ref, "--freq-hz", "0.8", "--duration-s",
                          "60", "--set", f"c_pto_theta_1={c_opt!r}", "--json",
                          "--no-progress"], capsys)
    assert code == 0, err
    assert json.loads(out)["steady_state"]["mean_P_pto_w"] == pytest.approx(power, rel=2e-3)


def test_an_edited_model_file_makes_its_artefact_stale(tmp_path, capsys):
    path = write_model(tmp_path)
    ref = f"{path}:define_double_pendulum"
    assert run(["show", ref, "--no-frequencies"], capsys)[0] == 0
    write_model(tmp_path, m2=0.75)
    code, out, err = run(["simulate", "--model", ref, "--freq-hz", "0.8"], capsys)
    assert code == 3 and out == ""
    (line,) = err.strip().splitlines()
    assert "is stale" in line and f"gimbalsym regenerate {path.resolve()}:" in line
    assert run(["regenerate", ref], capsys)[0] == 0
    code, out, err = run(["show", ref, "--json"], capsys)
    assert code == 0, err
    hz = sorted(f["freq_hz"] for f in json.loads(out)["natural_frequencies_hz"])
    np.testing.assert_allclose(hz, analytic_frequencies_hz(0.75), rtol=1e-9)


def test_an_edited_file_next_to_it_that_it_imports_makes_it_stale(tmp_path, capsys):
    """``import links`` of a ``links.py`` beside the model file is part of its stamp, and a
    regenerate in the same process derives from the edited file, not a cached module."""
    source = MODEL_SOURCE.replace('"lower link length", 0.2)', '"lower link length", links.L2)')
    assert source != MODEL_SOURCE
    path = tmp_path / "linked.py"
    path.write_text("import links\n" + source, encoding="utf-8")
    (tmp_path / "links.py").write_text("L2 = 0.2\n", encoding="utf-8")
    ref = f"{path}:define"
    code, out, err = run(["show", ref, "--json"], capsys)
    assert code == 0, err
    hz = sorted(f["freq_hz"] for f in json.loads(out)["natural_frequencies_hz"])
    np.testing.assert_allclose(hz, analytic_frequencies_hz(0.5, 0.2), rtol=1e-9)
    (tmp_path / "links.py").write_text("L2 = 0.25\n", encoding="utf-8")
    code, _, err = run(["show", ref], capsys)
    assert code == 3 and "is stale" in err
    assert run(["regenerate", ref], capsys)[0] == 0
    code, out, err = run(["show", ref, "--json"], capsys)
    assert code == 0, err
    hz = sorted(f["freq_hz"] for f in json.loads(out)["natural_frequencies_hz"])
    np.testing.assert_allclose(hz, analytic_frequencies_hz(0.5, 0.25), rtol=1e-9)


BAD_FILES = {
    "syntax": ("def define(:\n    pass\n", "define", "syntax error at line 1"),
    "no_function": ("def other():\n    return 1\n", "define", "no function 'define'"),
    "wrong_type": ("def define():\n    return 42\n", "define",
                   "returned int, not a ModelDefinition"),
    "raises": ("def define():\n    raise RuntimeError('no such body')\n", "define",
               "define() raised RuntimeError: no such body"),
    "import": ("import not_a_module_xyz\n", "define", "failed to import"),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_a_bad_model_file_is_one_line_exit_2(case, tmp_path, capsys):
    text, function, message = BAD_FILES[case]
    path = tmp_path / f"bad_{case}.py"
    path.write_text(text, encoding="utf-8")
    code, out, err = run(["simulate", "--model", f"{path}:{function}", "--freq-hz", "0.8"],
                         capsys)
    assert code == 2 and out == ""
    *status, line = err.strip().splitlines()  # the first-use status line, then the error
    assert all("first use of model" in s for s in status)
    assert "error: " in line and message in line and path.name in line
    assert "Traceback" not in err
    assert not (tmp_path / "generated").exists()  # nothing written for a bad model


def test_a_missing_file_or_bad_function_name_is_one_line_exit_2(tmp_path, capsys):
    for ref, message in ((f"{tmp_path}/nowhere.py:define", "not found"),
                         (f"{write_model(tmp_path)}:not-a-name", "is not a function name")):
        code, _, err = run(["show", ref], capsys)
        assert code == 2
        (line,) = err.strip().splitlines()
        assert message in line and ref.rpartition("/")[2].split(":")[0] in line


def test_power_matrix_refuses_a_base_driven_model_file_naming_why(model_file, capsys):
    # power-matrix takes user models composed on the catalogue ship; this double
    # pendulum is driven through pivot inputs (tests/cli/test_user_models_harvest.py)
    code, out, err = run(["power-matrix", "--model", str(model_file), "--no-progress"],
                         capsys)
    assert code == 2 and out == "" and "Traceback" not in err
    line = err.strip().splitlines()[-1]
    assert "not a ship-coupled model" in line and "driven through pivot inputs" in line
    assert "z_s, phi_s, theta_s" in line and "compose" in line


def test_sweep_of_a_user_model_takes_no_table_5_2_case(model_file, capsys):
    code, _, err = run(["sweep", "--case", "A1", "--model", str(model_file)], capsys)
    assert code == 2
    line = err.strip().splitlines()[-1]
    assert "Table 5.2 case" in line and "as it is defined" in line


def _install_entry_point(site: Path, package: str) -> None:
    """A tiny installed distribution registering ``my_double_pendulum`` (dist-info only)."""
    (site / package).mkdir(parents=True)
    (site / package / "__init__.py").write_text("", encoding="utf-8")
    write_model(site / package, name="models.py")
    info = site / f"{package}-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {package}\nVersion: 1.0\n",
                                   encoding="utf-8")
    (info / "entry_points.txt").write_text(
        f"[gimbalsym.models]\nmy_double_pendulum = {package}.models:define_double_pendulum\n",
        encoding="utf-8")


def test_an_entry_point_model_is_listed_and_usable(tmp_path, monkeypatch, capsys):
    package = "gimbalsym_test_harvesters"
    _install_entry_point(tmp_path, package)
    monkeypatch.syspath_prepend(str(tmp_path))
    try:
        code, out, _ = run(["models", "--json"], capsys)
        assert code == 0
        rows = {m["name"]: m for m in json.loads(out)["models"]}
        assert rows["full_gimbal"]["origin"] == "catalogue"
        assert rows["my_double_pendulum"]["origin"] == f"entry point of {package} 1.0"
        code, out, err = run(["show", "my_double_pendulum", "--json"], capsys)
        assert code == 0, err
        assert (tmp_path / package / "generated" / "models.define_double_pendulum.py").is_file()
        hz = sorted(f["freq_hz"] for f in json.loads(out)["natural_frequencies_hz"])
        np.testing.assert_allclose(hz, analytic_frequencies_hz(0.5), rtol=1e-9)
        code, out, err = run(["simulate", "--model", "my_double_pendulum", "--freq-hz", "0.8",
                              "--duration-s", "30", "--json", "--no-progress"], capsys)
        assert code == 0 and json.loads(out)["trusted"], err
    finally:
        for name in [m for m in sys.modules if m.startswith(package)]:
            del sys.modules[name]


def test_a_process_reports_a_broken_model_file_in_one_line(tmp_path):
    path = tmp_path / "broken.py"
    path.write_text(textwrap.dedent("""\
        def define():
            return build_model(name='x'
        """), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "gimbalsym", "show", f"{path}:define"],
                          capture_output=True, text=True, env=dict(os.environ), timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    status, line = proc.stderr.strip().splitlines()
    assert "first use of model" in status and "Traceback" not in proc.stderr
    assert line.startswith("gimbalsym show: error: model file ") and "syntax error" in line
    assert "broken.py" in line


def test_loading_a_user_model_needs_no_sympy(model_file, capsys):
    ref = f"{model_file}:define_double_pendulum"
    assert run(["regenerate", ref], capsys)[0] == 0
    code = (f"import sys, gimbalsym; m = gimbalsym.load_model({ref!r}); "
            "assert m.name == 'double_pendulum_pto', m.name; "
            "assert 'sympy' not in sys.modules, 'sympy imported'")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
