r"""Infinite-frequency added mass ``A∞`` solved by Capytaine (not fitted).

Cummins' equation needs ``A∞ = lim_{ω→∞} A(ω)``.  Capytaine solves the radiation problem at
``omega = inf`` directly (free-surface condition ``φ = 0``, the Green function's high-frequency
limit), so ``A∞`` need not be extrapolated from the data.  :func:`solve_added_mass_inf` does
so for a :class:`~gimbalsym.hydro.problem.BEMProblem` on the same mesh and body (lid
included) as the finite-frequency data of :func:`gimbalsym.hydro.bem.solve`, and caches the
result in the same netCDF cache and with the same integrity checks
(:mod:`gimbalsym.hydro.cache`); the cache key is the problem's inputs plus
``"omega": "inf"`` (a file of the finite-frequency data can never be taken for it).

:func:`gimbalsym.ship.hydrodynamics.from_capytaine` stores the result as
``ShipHydrodynamics.added_mass_inf``; :func:`gimbalsym.hydro.memory.radiation_memory` uses
it and still reports the fitted value beside it.
"""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..errors import HydroCacheWarning
from ..notices import notice
from . import cache as _cache
from .adapters import capytaine_version, require_capytaine
from .body import build_body
from .hull import HULL_FORM_VERSION
from .mesh import mesh_hull
from .problem import BEMProblem

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr

__all__ = ["solve_added_mass_inf"]

LOG = logging.getLogger(__name__)
_CACHE_PREFIX = "ship_ainf"


def _compute(problem: BEMProblem) -> xr.Dataset:
    """Radiation problems of the problem's dofs at ``omega = inf`` (no cache)."""
    cpt = require_capytaine()
    mesh = mesh_hull(problem.hull, panel_size=problem.resolved_panel_size,
                     match_volume=problem.match_volume)
    body = build_body(problem, mesh)
    solver = cpt.BEMSolver()
    results = [solver.solve(cpt.RadiationProblem(body=body.body, radiating_dof=dof,
                                                 omega=np.inf, rho=problem.rho, g=problem.g,
                                                 water_depth=problem.water_depth))
               for dof in problem.solved_dofs]
    ds = cpt.assemble_dataset(results)
    out = ds[["added_mass"]].squeeze("omega", drop=True)
    for dim in ("rho", "g", "water_depth", "forward_speed"):
        if dim in out.dims:
            out = out.squeeze(dim, drop=True)
    out["added_mass"].attrs["units"] = "kg, kg*m, kg*m^2"
    out.attrs["omega"] = "inf"
    return out


def solve_added_mass_inf(problem: BEMProblem, *, cache_dir: str | os.PathLike[str] | None = None,
                         use_cache: bool = True, dofs: tuple[str, ...] | None = None
                         ) -> NDArray[np.float64]:
    """``A∞`` of ``problem``'s hull [kg, kg*m, kg*m^2], Capytaine at ``omega = inf``, cached.

    Parameters
    ----------
    problem
        The BEM problem of the finite-frequency data (its frequencies and directions only
        enter through the lid choice; they are part of the cache key all the same).
    cache_dir, use_cache
        As :func:`gimbalsym.hydro.bem.solve` (default ``$GIMBALSYM_CACHE_DIR/hydro``).
    dofs
        Rows and columns of the result (default the problem's ``dofs``), e.g.
        ``("Heave", "Roll", "Pitch")``.

    Returns
    -------
    numpy.ndarray
        ``(len(dofs), len(dofs))``, rows = influenced dof (force), columns = radiating dof.
    """
    names = list(problem.dofs if dofs is None else dofs)
    inputs = {**problem.cache_inputs(), "omega_limit": "inf",
              "capytaine_version": capytaine_version(), "hull_form_version": HULL_FORM_VERSION,
              "cache_format": _cache.CACHE_FORMAT_VERSION,
              "function": "gimbalsym.hydro.limits.solve_added_mass_inf"}
    key = _cache.input_hash(inputs)
    path: Path | None = None
    ds = None
    if use_cache:
        root = Path(cache_dir) if cache_dir is not None else _cache.default_cache_dir()
        path = _cache.cache_path(root, key, prefix=_CACHE_PREFIX)
        ds = _cache.load_cached(path, key=key)
    if ds is None:
        ds = _cache.normalise(_compute(problem), key=key, inputs=inputs)
        if path is not None:
            try:
                _cache.store_cached(path, ds)
            except (OSError, ImportError, ValueError) as exc:
                notice(f"could not write the hydro cache file {path} "
                       f"({type(exc).__name__}: {exc}); A_inf is returned but not cached",
                       HydroCacheWarning, stacklevel=2)
    da = ds["added_mass"].sel(influenced_dof=names, radiating_dof=names)
    out = np.asarray(da.transpose("influenced_dof", "radiating_dof").values, dtype=float)
    out.setflags(write=False)
    return out
