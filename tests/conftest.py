"""Shared fixtures and helpers of the gimbalsym test suite."""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent


def loss_free(model, **overrides) -> np.ndarray:
    """Parameter vector with every damping, friction, PTO and generator switched off."""
    zero = {n: 0.0 for n in model.parameters
            if n.startswith(("c_visc_", "tau_c_", "c_pto_", "n_gen_"))}
    return model.parameter_vector(zero | overrides)


def integrate(model, x0, p, t_grid, *, u=None, rtol=1e-13, atol=1e-13) -> np.ndarray:
    """CVODES (Adams, non-stiff) solution on ``t_grid`` with constant inputs ``u``; (n_t, n_x)."""
    x = ca.SX.sym("x", model.n_x)
    pp = ca.SX.sym("p", model.n_p)
    u = np.zeros(model.n_u) if u is None else np.asarray(u, float)
    dae = {"x": x, "p": pp, "ode": model.ode(x, u, pp)}
    F = ca.integrator("F", "cvodes", dae, float(t_grid[0]), list(t_grid[1:]),
                      {"abstol": atol, "reltol": rtol, "max_num_steps": 10**8,
                        "linear_multistep_method": "adams",
                        "nonlinear_solver_iteration": "functional"})
    xs = np.asarray(F(x0=x0, p=p)["xf"]).T
    return np.vstack([np.asarray(x0, float), xs])


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


# -- a real Dask cluster (tests/test_dask_*.py) ------------------------------------------
@pytest.fixture(scope="module")
def cluster():
    """The ``LocalCluster`` ``--workers 2`` starts (``executor.local_cluster``: 2 worker
    processes, one thread each) and a client."""
    distributed = pytest.importorskip("distributed")
    from gimbalsym.runner.executor import local_cluster

    with local_cluster(2) as c, distributed.Client(c) as client:
        yield c, client


@pytest.fixture(scope="module")
def on_cluster(cluster):
    """:class:`ExecutorSettings` pointing at :func:`cluster`'s scheduler."""
    from gimbalsym.runner.executor import ExecutorSettings

    return ExecutorSettings(scheduler=cluster[0].scheduler_address)


#: Frequencies of the coarse-panel Capytaine data shared by the hydro tests [rad/s]
#: (the coarse mesh's irregular frequencies start near 14 rad/s).
COARSE_OMEGA = np.arange(0.5, 12.001, 0.5)
COARSE_HEADINGS = (150.0, 180.0)


@pytest.fixture(scope="session")
def coarse_hydro(tmp_path_factory):
    """Capytaine on the HMS Queen Mary model, panel 0.12 m, A_inf solved (cached per session)."""
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_capytaine

    cache = tmp_path_factory.getbasetemp() / "bem_cummins"
    cache.mkdir(exist_ok=True)
    return from_capytaine(get_ship("hms_queen_mary_model"), omega=COARSE_OMEGA,
                          heading_deg=list(COARSE_HEADINGS), panel_size=0.12, cache_dir=cache)


@pytest.fixture
def bem_runs(monkeypatch):
    """The BEM problems ``bem._compute`` is asked to solve, in order (the real computation
    still runs): a count of the runs a cache did not serve."""
    from gimbalsym.hydro import bem

    calls = []
    real = bem._compute

    def wrapper(problem, progress=None, executor=None):
        calls.append(problem)
        return real(problem, progress, executor)

    monkeypatch.setattr(bem, "_compute", wrapper)
    return calls
