"""Shared fixtures and helpers of the gimbalsym test suite.

The suite runs on every core (``-n auto --dist loadfile`` in pyproject.toml, pytest-xdist):
one test file is one unit of work, so a module fixture is built once, on one worker.
``python -m pytest -n 0`` runs it in one process.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

# One BLAS/OpenMP thread per test process, set before numpy is imported: the xdist workers
# and every subprocess a test starts inherit it, so N workers on N cores do not each start a
# thread per core.  No result depends on it (test_hydro_memory_physics compares thread counts).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from gimbalsym.cli import main  # noqa: E402
from gimbalsym.paths import cache_dir as user_cache_dir  # noqa: E402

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


def cli_in_process(capsys, *argv: str) -> subprocess.CompletedProcess:
    """``gimbalsym ARGV`` run in this process, as ``python -m gimbalsym`` would print it:
    its exit code, stdout and stderr, with any warning written to stderr under Python's
    default filters (not recorded by pytest), as a fresh interpreter shows it.  For tests
    of a command's output, not of the process boundary (start-up, signals, imports)."""
    capsys.readouterr()
    with warnings.catch_warnings():
        warnings.resetwarnings()
        for action, category in (("ignore", DeprecationWarning),
                                 ("ignore", PendingDeprecationWarning),
                                 ("ignore", ImportWarning), ("ignore", ResourceWarning)):
            warnings.filterwarnings(action, category=category)
        warnings.showwarning = lambda message, category, filename, lineno, file=None, \
            line=None: sys.stderr.write(warnings.formatwarning(message, category, filename,
                                                               lineno, line))
        try:
            code = main(list(argv))
        except SystemExit as exc:  # argparse usage errors
            code = exc.code
    cap = capsys.readouterr()
    return subprocess.CompletedProcess(["gimbalsym", *argv], code, cap.out, cap.err)


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


# -- running on several workers (pytest-xdist) ------------------------------------------
def pytest_collection_modifyitems(config, items):
    """On an xdist worker, the files holding a ``slow`` test first (stable otherwise): the
    longest units of work start first, so the workers finish together."""
    if not hasattr(config, "workerinput"):
        return
    slow = {item.path for item in items if item.get_closest_marker("slow")}
    items.sort(key=lambda item: item.path not in slow)


def shared_dir(tmp_path_factory, name: str) -> Path:
    """``name`` in the temporary root of this run, the same folder for every xdist worker
    (each worker's ``getbasetemp()`` is a sub-folder of it)."""
    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent
    d = root / name
    d.mkdir(exist_ok=True)
    return d


def seed_compiled_objects(cache: Path, *, index: bool = False) -> None:
    """Copy the run's compiled objects into the cache ``cache`` (its kernel index too
    with ``index=True``).

    A test that builds its own cache to see what a cold or damaged run does still prints
    and looks up every kernel when no index entry is copied, but an object the run has
    already built is found instead of recompiled: a minute of gcc on code the run has
    built is not what those tests prove (test_faults_compile and test_install compile
    cold)."""
    src = user_cache_dir() / "compiled"
    skip = (".*", "*.tmp") if index else (".*", "*.tmp", "index")
    if src.is_dir():
        shutil.copytree(src, cache / "compiled", dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns(*skip))


@contextlib.contextmanager
def exclusive(directory: Path):
    """Hold an exclusive lock on ``directory`` (a lock file in it) across processes."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock, each worker may compute its own copy
        yield
        return
    with open(directory / ".lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


# -- the notebooks, executed once (tests/package/test_notebooks.py, test_docs_site.py) -----
@pytest.fixture(scope="session")
def executed_notebooks(tmp_path_factory) -> Path:
    """Every notebook executed once for the run, by the documentation build's own code
    (``execute_all`` of docs/hooks/site.py: inline figures) with the short settings:
    ``DIR/notebooks/<name>.ipynb`` and each one's working directory ``DIR/run-<stem>/``.  One
    execution serves the notebook tests and the site.  It uses the run's compile cache, as the
    rest of the suite does (a cold cache is tested by test_faults_compile and test_install)."""
    import importlib.util
    import shutil

    d = shared_dir(tmp_path_factory, "executed_notebooks")
    with exclusive(d):  # the first worker executes, the others read its results
        if not (d / "done").is_file():
            for old in d.iterdir():  # an earlier attempt that failed
                if old.name != ".lock":
                    shutil.rmtree(old) if old.is_dir() else old.unlink()
            spec = importlib.util.spec_from_file_location("_docs_site_hook",
                                                          REPO / "docs" / "hooks" / "site.py")
            hook = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(hook)
            with pytest.MonkeyPatch.context() as mp:
                mp.setenv("GIMBALSYM_NOTEBOOK_QUICK", "1")
                hook.execute_all(sorted((REPO / "notebooks").glob("*.ipynb")), d)
            (d / "done").touch()
    return d


# -- a real Dask cluster (tests/runner/test_dask_*.py) ------------------------------------------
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
def coarse_hydro_cache(tmp_path_factory) -> Path:
    """The BEM cache of :func:`coarse_hydro`: one for the run, shared by the xdist workers."""
    return shared_dir(tmp_path_factory, "bem_cummins")


@pytest.fixture(scope="session")
def coarse_hydro(coarse_hydro_cache):
    """Capytaine on the HMS Queen Mary model, panel 0.12 m, A_inf solved (cached per run)."""
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_capytaine

    cache = coarse_hydro_cache
    with exclusive(cache):  # the first worker solves, the others read its cache
        return from_capytaine(get_ship("hms_queen_mary_model"), omega=COARSE_OMEGA,
                              heading_deg=list(COARSE_HEADINGS), panel_size=0.12,
                              cache_dir=cache)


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


#: A user's model file (text): a pendulum on a cart driven along x by the base role
#: ``X_p`` -- shared by the tests that write it to a file and run it from the CLI.
CART_1LINK_SOURCE = '''\
import sympy as sp

import gimbalsym
from gimbalsym.roles import BaseInput, ModelRoles
from gimbalsym.specs import SignalSpec, nonnegative, positive
from gimbalsym.symbolic import Frame, LinearPTO, PointMass, build_model

t = sp.Symbol("t", real=True)


def define():
    q = sp.Function("q0", real=True)(t)
    xc = sp.Function("x_c", real=True)(t)
    m, l, g, b = sp.symbols("m0 l0 g b_gen", real=True)
    frame = Frame.translating((xc, 0, 0), t).rotated("y", -q, "link0")
    bob = PointMass("bob0", m, frame, (0, 0, -l))
    L = bob.kinetic_energy() - bob.potential_energy(g)
    forces = [LinearPTO(q, b)]
    eom = gimbalsym.derive(L, [q], forces=forces, inputs=[xc])
    specs = {"g": positive("g", "m/s^2", "gravity", 9.81),
             "b_gen": nonnegative("b_gen", "N*m*s/rad", "PTO damping", 0.05),
             "m0": positive("m0", "kg", "bob", 0.4), "l0": positive("l0", "m", "link", 0.25)}
    inputs = {n: SignalSpec(n, u, "cart motion") for n, u in
              (("x_c", "m"), ("x_c_dot", "m/s"), ("x_c_ddot", "m/s^2"))}
    return build_model(name="cart_1link", description="pendulum on a cart",
                       eom=eom, parameters=specs, inputs=inputs, forces=forces,
                       roles=ModelRoles(base=(BaseInput("x_c", channel="X_p"),)))
'''


_BOB_SHIP_SOURCE = '''\
import sympy as sp

from gimbalsym.composition import catalogue_ship
from gimbalsym.specs import nonnegative, positive
from gimbalsym.symbolic import Harvester, HarvesterParts, LinearPTO, Mount, PointMass, compose


def bob_on_a_LABEL_hinge(pivot):
    a = sp.Function("a", real=True)(pivot.time)
    m, l, c = (sp.Symbol(n, real=True) for n in ("m", "l", "c"))
    bob = PointMass("bob", m, pivot.rotated("AXIS", a), (0, 0, -l))
    return HarvesterParts(
        coordinates=(a,), bodies=(bob,), forces=(LinearPTO(a, c),),
        parameters={"m": positive("m", "kg", "bob mass", 0.5),
                    "l": positive("l", "m", "arm length", 0.25),
                    "c": nonnegative("c", "N*m*s/rad", "PTO damping", 0.05),
                    "g": positive("g", "m/s^2", "gravitational acceleration", 9.81)})


def define():
    return compose(catalogue_ship("ship_3dof"),
                   [Mount(Harvester("LABEL_bob", bob_on_a_LABEL_hinge), (-0.5, 0.0, 0.3))],
                   name="LABEL_bob_ship")
'''


def bob_ship_source(axis: str, label: str) -> str:
    """A user's model file: a PTO-damped bob on a hinge about ship ``axis`` ("x" roll,
    "y" pitch), composed on the catalogue's three-DOF ship as ``<label>_bob_ship``."""
    return _BOB_SHIP_SOURCE.replace("AXIS", axis).replace("LABEL", label)
