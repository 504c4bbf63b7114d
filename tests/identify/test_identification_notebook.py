"""notebooks/identification.ipynb runs top to bottom (quick settings; executed once per run by
``executed_notebooks`` of conftest.py, as the docs site reads it): the thesis prototype's
friction recovered from a synthetic rig record, a wrong model and an inseparable pair
refused."""

from __future__ import annotations

import re

from tests.package.test_notebooks import run_notebook


def test_identification_notebook_runs(executed_notebooks):
    text, workdir = run_notebook(executed_notebooks, "identification")
    assert "trusted: True" in text
    rows = re.findall(r"^(\w+)\s+\S+\s+\S+\s+\[\S+, \S+\] (yes|NO)$", text, flags=re.M)
    assert len(rows) == 5 and all(v == "yes" for _, v in rows), rows
    assert "wrong friction model, trusted: False" in text and "not white" in text
    assert "c_visc_theta_p and c_pto_theta_p cannot be separated" in text
    assert (workdir / "residuals_fit.png").is_file()
