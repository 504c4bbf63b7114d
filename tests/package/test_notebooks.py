"""The notebooks are committed without outputs and run top to bottom (short settings)."""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def run_notebook(executed: Path, stem: str) -> tuple[str, Path]:
    """The text output of notebook ``stem`` run top to bottom with the quick settings, and
    its working directory (``executed_notebooks`` of conftest.py runs each once for the
    suite, the documentation build's way)."""
    nb = nbformat.read(executed / "notebooks" / f"{stem}.ipynb", as_version=4)
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.outputs)
    return text, executed / f"run-{stem}"


def test_all_notebooks_exist():
    assert {p.stem for p in NOTEBOOKS} == {
        "chapter4_ship_power", "chapter5_gimbal_experiments", "chapter6_ship_coupled",
        "pto_design", "irregular_seas", "your_own_model", "optimal_control",
        "ship_under_way", "identification"}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert not cell.outputs and cell.execution_count is None


@pytest.mark.slow
def test_chapter4_notebook_runs(executed_notebooks):
    text, workdir = run_notebook(executed_notebooks, "chapter4_ship_power")
    figures = sorted(p.name for p in workdir.glob("fig_4_*.png"))
    assert len(figures) == 7, figures
    assert "R^-3.5" in text and "mu =  90.0 deg" in text


def test_chapter5_notebook_runs(executed_notebooks):
    text, _ = run_notebook(executed_notebooks, "chapter5_gimbal_experiments")
    assert "coulomb tau_c" in text


def test_chapter5_notebook_defaults_to_the_full_table_5_2_settings(monkeypatch):
    """Without GIMBALSYM_NOTEBOOK_QUICK (a reader, the documentation site) it runs Table 5.2
    in full; the short settings are the tests' choice only."""
    from gimbalsym.simulation import campaign as cp

    nb = nbformat.read(ROOT / "notebooks" / "chapter5_gimbal_experiments.ipynb", as_version=4)
    settings = next(c.source for c in nb.cells if c.cell_type == "code" and "QUICK" in c.source)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    for env, full in ((None, True), ("1", False)):
        if env is None:
            monkeypatch.delenv("GIMBALSYM_NOTEBOOK_QUICK", raising=False)
        else:
            monkeypatch.setenv("GIMBALSYM_NOTEBOOK_QUICK", env)
        ns: dict = {}
        exec(compile(settings, "chapter5 settings cell", "exec"), ns)
        assert ns["QUICK"] is not full
        assert (ns["DURATION"], tuple(ns["FREQS"]), tuple(ns["HEADS"])) == (
            (60.0, tuple(cp.FREQUENCIES_HZ), tuple(cp.HEADINGS_DEG)) if full
            else (30.0, (0.8, 0.9, 1.2), (0.0, 45.0, 90.0)))
    report = next(c.source for c in nb.cells if "report_markdown(cmp)" in c.source)
    assert "report_markdown(cmp)[" not in report  # the whole report, never a slice


def test_optimal_control_notebook_runs(executed_notebooks):
    text, _ = run_notebook(executed_notebooks, "optimal_control")
    assert "complex-conjugate bound" in text and "free, reactive" in text
    assert "of the non-causal optimum" in text


def test_pto_design_notebook_runs(executed_notebooks):
    text, _ = run_notebook(executed_notebooks, "pto_design")
    assert "complex conjugate: P_max" in text
    assert "periodic orbit:" in text and "Figure 7.6" in text


def test_chapter6_notebook_runs(executed_notebooks):
    text, _ = run_notebook(executed_notebooks, "chapter6_ship_coupled")
    assert "hydrodynamics: analytic" in text and "free / bare" in text
    assert "mean power at 0.9 Hz" in text and "mean_P_thesis" in text


def _numbers(pattern: str, text: str) -> list[float]:
    return [float(x) for x in re.findall(pattern, text)]


def test_your_own_model_notebook_runs(executed_notebooks):
    """The tutorial's user model (a double pendulum on a moving deck, PTO at the upper joint)
    through every tool: its printed physics, not just that it ran."""
    text, tmp_path = run_notebook(executed_notebooks, "your_own_model")
    # derivation equals sympy.physics.mechanics.LagrangesMethod symbolically
    assert "symbolically identical: True" in text
    # undamped: energy conserved to the integrator's accuracy
    (drift,) = _numbers(r"max \|E - E0\| = \S+ J = (\S+) of the", text)
    assert drift < 1e-8
    # every run trusted, every audit closing
    assert "UNTRUSTED" not in text and "does NOT close" not in text
    assert text.count("trusted; energy audit closes") == 3
    assert re.search(r"damping sweep: (\d+) runs, \1 trusted", text)
    # linearisation = the analytic double pendulum
    rel = _numbers(r"mode theta_\d: linearise \S+ Hz, analytic \S+ Hz, relative difference (\S+)",
                   text)
    assert len(rel) == 2 and max(rel) < 1e-6
    # the optimum: stable, verified by shooting, harvested by a simulation at that damping
    m = re.search(r"optimum: b_gen = (\S+) N m s/rad, mean P_pto (\S+) mW; Solve_Succeeded, "
                  r"stability stable, verified by shooting (\S+) mW; untrusted: no", text)
    assert m, "the optimum is not stable, verified and trusted"
    b_opt, p_opt, p_shoot = map(float, m.groups())
    assert abs(p_shoot - p_opt) < 1e-4 * p_opt
    m = re.search(r"simulation at b_gen = \S+: mean P_pto (\S+) mW, optimiser \S+ mW, "
                  r"relative difference (\S+)", text)
    assert m
    p_sim, rel_sim = map(float, m.groups())
    assert rel_sim < 1e-3 and abs(p_sim - p_opt) < 1e-3 * p_opt
    assert "= 1 x the optimum" in text  # the damping sweep peaks at the optimiser's damping
    m = re.search(r"neighbours (\S+) and (\S+) of it", text)
    assert m and max(map(float, m.groups())) < 1.0
    # the command line on the notebook's own file: all exit 0, the same physics
    assert text.count("-> exit 0") == 3
    analytic = _numbers(r"mode theta_\d: linearise \S+ Hz, analytic (\S+) Hz", text)
    shown = _numbers(r"- theta_\d: (\S+) Hz", text)  # `gimbalsym show`, 5 decimals
    assert len(shown) == 2 and max(abs(a - b) for a, b in zip(shown, analytic)) <= 5e-6
    (p_cli,) = _numbers(r"total mean P_pto (\S+) mW", text)  # `gimbalsym simulate`
    assert abs(p_cli - p_sim) < 1e-5 * p_sim
    (b_cli,) = _numbers(r"damping theta_1: (\S+) N m s/rad", text)
    assert abs(b_cli - b_opt) < 1e-4 * b_opt
    assert "periodic orbit: stable" in text
    # explicit limits, and both routes say which applied (a user model gets none by default)
    assert text.count("limits as given: swing 45 deg") == 2
    assert (tmp_path / "generated" / "harvester.define.py").is_file()
    figures = sorted(p.name for p in tmp_path.glob("your_own_model_*.png"))
    assert figures == ["your_own_model_free_swing.png", "your_own_model_power_vs_damping.png",
                       "your_own_model_time_history.png"], figures


def test_ship_under_way_notebook_runs(executed_notebooks):
    """The harvest-at-speed notebook: its figures and the physics it prints (at rest the
    port-starboard and head-following symmetry; beam seas independent of speed)."""
    text, workdir = run_notebook(executed_notebooks, "ship_under_way")
    assert {p.name for p in workdir.glob("fig_underway_*.png")} == {
        "fig_underway_transfer.png", "fig_underway_map.png", "fig_underway_tuning.png"}
    rows = {v: _numbers(r"(\S+) mW", line) for v, line in
            re.findall(r"^(\d) kn: (0 deg .*)$", text, flags=re.M)}
    at_rest, fast = rows["0"], rows["3"]
    assert at_rest[0] == pytest.approx(at_rest[4], rel=1e-2)  # 0 deg = 180 deg at rest
    assert at_rest[1] == pytest.approx(at_rest[3], rel=1e-2)  # 45 deg = 135 deg at rest
    assert fast[2] == pytest.approx(at_rest[2], rel=2e-2)  # beam seas: omega_e = omega
    assert fast[4] > at_rest[4] and fast[0] < at_rest[0]  # head seas gain, following lose
    assert "V_full [kn]" in text
