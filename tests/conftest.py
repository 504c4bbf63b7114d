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
    from gimbalsym.simulation.executor import local_cluster

    with local_cluster(2) as c, distributed.Client(c) as client:
        yield c, client


@pytest.fixture(scope="module")
def on_cluster(cluster):
    """:class:`ExecutorSettings` pointing at :func:`cluster`'s scheduler."""
    from gimbalsym.simulation.executor import ExecutorSettings

    return ExecutorSettings(scheduler=cluster[0].scheduler_address)
