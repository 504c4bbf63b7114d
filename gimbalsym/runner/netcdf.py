"""netCDF-4 result files, written atomically: a dataset, or a few plain arrays without xarray.

One format for every result: a sweep's parts and sealed results (:mod:`.store`), and the
single results of the commands.  Written shuffled and zlib-compressed (level 1) through
the atomic writer (:func:`gimbalsym.files.atomic_write`), after a free-space check; read
with the same engine (``netcdf4`` if installed, else ``h5netcdf``).

xarray is imported inside the functions (``import gimbalsym`` stays light).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..files import atomic_write, check_free_space

__all__ = ["estimated_size", "load_netcdf", "save_netcdf", "save_netcdf_arrays"]


def _engine() -> str:
    """netCDF engine: ``netcdf4`` if installed, else ``h5netcdf``."""
    import importlib.util

    for mod, engine in (("netCDF4", "netcdf4"), ("h5py", "h5netcdf")):
        if importlib.util.find_spec(mod) is not None:
            return engine
    raise ImportError("writing netCDF needs netCDF4 or h5netcdf+h5py "
                      "(pip install 'gimbalsym[results]')")


def estimated_size(ds: Any) -> int:
    """Upper bound of a dataset's file size [bytes] (uncompressed bytes + 1 MiB headers)."""
    return int(sum(v.nbytes for v in ds.variables.values())) + 2**20


def _target(path: str | os.PathLike, nbytes: int) -> Path:
    """The output path, its directory made and checked to hold ``nbytes`` [bytes]."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    check_free_space(path.parent, nbytes, str(path))
    return path


def save_netcdf(ds: Any, path: str | os.PathLike, *, compress: bool = True) -> Path:
    """Save a dataset as netCDF-4 (shuffled, zlib-compressed; ``compress=False``: raw, for
    a temporary file such as a sweep's part), atomically.

    Raises
    ------
    InsufficientSpaceError
        The disk cannot take the (uncompressed) dataset; nothing is written.
    """
    path = _target(path, estimated_size(ds))
    # shuffle + level 1: as small as level 4 on sampled floats, at a fraction of the time
    enc = {v: {"zlib": True, "complevel": 1, "shuffle": True} for v in ds.data_vars
           if compress and np.issubdtype(ds[v].dtype, np.number)}
    engine = _engine()
    return atomic_write(path, lambda p: ds.to_netcdf(p, engine=engine, encoding=enc))


def save_netcdf_arrays(variables: Mapping[str, tuple[tuple[str, ...], np.ndarray,
                                                       Mapping[str, str]]],
                       attrs: Mapping[str, Any], path: str | os.PathLike) -> Path:
    """Save a few plain arrays as netCDF-4 (zlib-compressed), atomically, without xarray.

    The same file as :func:`save_netcdf` of the equivalent ``xarray.Dataset`` (read it
    back with :func:`load_netcdf`), for a small result of a short command: importing
    xarray (and the dask it loads) costs more than such a command's computation.

    Parameters
    ----------
    variables
        Name -> ``(dims, values, attrs)``; each dimension is created from the first
        variable that uses it.
    attrs
        Global attributes (numbers or strings).
    path
        Output file.

    Raises
    ------
    InsufficientSpaceError
        The disk cannot take the (uncompressed) arrays; nothing is written.
    """
    arrays = {k: (dims, np.asarray(v), dict(a)) for k, (dims, v, a) in variables.items()}
    path = _target(path, sum(v.nbytes for _, v, _ in arrays.values()) + 2**20)
    if _engine() == "netcdf4":
        from netCDF4 import Dataset
    else:
        from h5netcdf.legacyapi import Dataset

    def write(p: Path) -> None:
        with Dataset(str(p), "w") as nc:
            for name, (dims, values, var_attrs) in arrays.items():
                for dim, n in zip(dims, values.shape, strict=True):
                    if dim not in nc.dimensions:
                        nc.createDimension(dim, n)
                fill = {"fill_value": np.nan} if values.dtype.kind == "f" else {}
                var = nc.createVariable(name, values.dtype, dims, zlib=True, complevel=1,
                                        shuffle=True, **fill)
                var[...] = values
                for key, value in var_attrs.items():
                    var.setncattr(key, value)
            for key, value in attrs.items():
                nc.setncattr(key, value)

    return atomic_write(path, write)


def load_netcdf(path: str | os.PathLike) -> Any:
    """Load a dataset saved by :func:`save_netcdf` (fully read into memory)."""
    import xarray as xr

    with xr.open_dataset(path, engine=_engine()) as ds:
        return ds.load()
