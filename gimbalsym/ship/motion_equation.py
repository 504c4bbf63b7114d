r"""RAOs from hydrodynamic coefficients: the frequency-domain equation of motion (eq. 3.38).

.. math::

    \left[-\omega^2 (M + A(\omega)) - i\omega (B(\omega) + D) + C\right]\hat{X}
    = \hat{F}(\omega, \beta)

in the ``exp(-i omega t)`` convention, vectorised over frequencies and directions.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .netcdf_io import dof_strings
from .raos import make_raos

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr

__all__ = ["raos_from_hydrodynamics"]


def raos_from_hydrodynamics(
    dataset: xr.Dataset,
    *,
    inertia_matrix: ArrayLike | None = None,
    hydrostatic_stiffness: ArrayLike | None = None,
    dissipation: ArrayLike | None = None,
) -> xr.DataArray:
    """Solve the linear equations of motion (3.38) for RAOs from hydrodynamic coefficients.

    ``[-omega^2 (M + A) - i omega (B + D) + C] X = F`` (``exp(-i omega t)``), per wave
    direction and frequency, vectorised.

    Parameters
    ----------
    dataset
        Capytaine-like dataset with ``added_mass`` and ``radiation_damping`` (dims
        ``omega, radiating_dof, influenced_dof``) and ``excitation_force`` (dims
        ``omega, wave_direction, influenced_dof``, per wave amplitude); optionally
        ``inertia_matrix`` and ``hydrostatic_stiffness`` (dims ``influenced_dof,
        radiating_dof``).
    inertia_matrix, hydrostatic_stiffness
        ``(n, n)`` matrices in the dataset's DOF order [kg, kg m, kg m^2 / N/m, N, N m];
        override the dataset's.
    dissipation
        Extra ``(n, n)`` damping (e.g. viscous roll damping) [N s/m ... N m s/rad].

    Returns
    -------
    xarray.DataArray
        RAO container.
    """
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        if name not in dataset.data_vars:
            raise ValueError(f"missing variable {name!r}")
    dofs = dof_strings(dataset["added_mass"]["radiating_dof"].values)
    n = len(dofs)
    a = dataset["added_mass"].transpose("omega", "influenced_dof", "radiating_dof")
    b = dataset["radiation_damping"].transpose("omega", "influenced_dof", "radiating_dof")
    f = dataset["excitation_force"].transpose("omega", "wave_direction", "influenced_dof")
    influenced = (dof_strings(a["influenced_dof"].values), dof_strings(f["influenced_dof"].values))
    if any(labels != dofs for labels in influenced):
        raise ValueError(
            "added_mass, radiation_damping and excitation_force must share one DOF order"
        )

    def _matrix(given: ArrayLike | None, var: str) -> np.ndarray:
        if given is not None:
            m = np.asarray(given, dtype=float)
        elif var in dataset.data_vars:
            m = np.asarray(
                dataset[var].transpose("influenced_dof", "radiating_dof").values, dtype=float
            )
        else:
            raise ValueError(f"missing {var!r} (give it as an argument or in the dataset)")
        if m.shape != (n, n):
            raise ValueError(f"{var} must have shape ({n}, {n}) for DOFs {dofs}, got {m.shape}")
        return m

    m = _matrix(inertia_matrix, "inertia_matrix")
    c = _matrix(hydrostatic_stiffness, "hydrostatic_stiffness")
    d = np.zeros((n, n)) if dissipation is None else np.asarray(dissipation, dtype=float)
    if d.shape != (n, n):
        raise ValueError(f"dissipation must have shape ({n}, {n}), got {d.shape}")
    w = np.asarray(a["omega"].values, dtype=float)
    h = (
        -(w**2)[:, None, None] * (m[None] + np.asarray(a.values, dtype=float))
        - 1j * w[:, None, None] * (np.asarray(b.values, dtype=float) + d[None])
        + c[None]
    )
    fv = np.asarray(f.values, dtype=complex)  # (omega, dir, dof)
    x = np.linalg.solve(h[:, None, :, :], fv[..., None])[..., 0]
    return make_raos(
        x,
        omega=w,
        wave_direction=f["wave_direction"].values,
        dofs=dofs,
        attrs={"source": "hydrodynamic coefficients"},
    )
