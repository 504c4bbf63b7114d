"""The notebooks are committed without outputs and run top to bottom (short settings)."""

from __future__ import annotations

import os
from pathlib import Path

import nbclient
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def run_notebook(path: Path, workdir: Path, monkeypatch) -> str:
    """Execute ``path`` in ``workdir`` with the quick settings; return its text output."""
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("GIMBALSYM_NOTEBOOK_QUICK", "1")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                     resources={"metadata": {"path": str(workdir)}})
    client.execute()
    return "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.outputs)


def test_all_notebooks_exist():
    assert {p.stem for p in NOTEBOOKS} == {
        "chapter4_ship_power", "chapter5_gimbal_experiments", "chapter6_ship_coupled",
        "pto_design", "irregular_seas"}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            assert not cell.outputs and cell.execution_count is None


@pytest.mark.slow
def test_chapter4_notebook_runs(tmp_path, monkeypatch):
    text = run_notebook(ROOT / "notebooks" / "chapter4_ship_power.ipynb", tmp_path, monkeypatch)
    figures = sorted(p.name for p in tmp_path.glob("fig_4_*.png"))
    assert len(figures) == 7, figures
    assert "R^-3.5" in text and "mu =  90.0 deg" in text


def test_chapter5_notebook_runs(tmp_path, monkeypatch):
    text = run_notebook(ROOT / "notebooks" / "chapter5_gimbal_experiments.ipynb", tmp_path,
                        monkeypatch)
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


def test_pto_design_notebook_runs(tmp_path, monkeypatch):
    text = run_notebook(ROOT / "notebooks" / "pto_design.ipynb", tmp_path, monkeypatch)
    assert "complex conjugate: P_max" in text
    assert "periodic orbit:" in text and "Figure 7.6" in text


def test_chapter6_notebook_runs(tmp_path, monkeypatch):
    text = run_notebook(ROOT / "notebooks" / "chapter6_ship_coupled.ipynb", tmp_path,
                        monkeypatch)
    assert "hydrodynamics: analytic" in text and "free / bare" in text
    assert "mean power at 0.9 Hz" in text and "mean_P_thesis" in text
