"""notebooks/irregular_seas.ipynb runs top to bottom (quick settings)."""

from __future__ import annotations

from test_notebooks import ROOT, run_notebook


def test_irregular_seas_notebook_runs(tmp_path, monkeypatch):
    text = run_notebook(ROOT / "notebooks" / "irregular_seas.ipynb", tmp_path, monkeypatch)
    assert "power matrix:" in text and "route harvest:" in text
    assert "x 4" in text and "nonlinear" in text
