"""Per-run inputs of a batched simulation: parameter columns, excitation parameters, and
the runs' sampled signals computed on threads."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..errors import InputError
from ..excitation import Excitation
from .system import System
from .trajectory import Simulation


def parameter_matrix(system: System, parameters, n_runs: int) -> np.ndarray:
    """``(n_p, n_runs)`` validated parameters: each run's vector through the model's specs."""
    if parameters is None or isinstance(parameters, Mapping):
        return np.tile(system.parameter_vector(parameters)[:, None], (1, n_runs))
    arr = np.asarray(parameters)
    n_p = system.model.n_p
    if arr.ndim == 1:
        return np.tile(system.parameter_vector(arr)[:, None], (1, n_runs))
    if arr.shape != (n_runs, n_p):
        raise InputError(f"parameters must be one vector of {n_p} entries or one per run "
                         f"({n_runs}), got shape {arr.shape}")
    return np.stack([system.parameter_vector(row) for row in arr], axis=1)


def thetas(excitations: Sequence[Excitation]) -> np.ndarray:
    fam = {e.family for e in excitations}
    if len(fam) != 1:
        raise ValueError(f"a batch needs excitations of one family, got {sorted(map(str, fam))}")
    if excitations[0].theta.size == 0:
        return np.zeros((0, len(excitations)))
    return np.stack([e.theta for e in excitations], axis=1)


def signals_in_threads(system: System, sims: list[Simulation], n_threads: int) -> None:
    """Every run's :meth:`~.trajectory.Simulation.signals` (cached on the run, read by the
    trust checks and the measures) on ``n_threads`` threads when the outputs run in the
    SIMD map (thread-safe C, GIL released); serially otherwise."""
    if not sims:
        return
    sims[0].signals()  # builds (or loads) the map once, before any thread
    if n_threads < 2 or len(sims) < 2 or not system.sampled_in_lanes("outputs"):
        return
    with ThreadPoolExecutor(min(n_threads, len(sims) - 1)) as pool:
        list(pool.map(Simulation.signals, sims[1:]))
