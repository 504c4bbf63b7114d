"""The part runner: a sweep's independent parts, where they run and how they resume.

Below every room that sweeps (hydro's BEM frequencies, the Chapter 5 and 6 campaigns,
PTO maps, harvest transfer functions and power matrices); it imports no other room.

- :mod:`.executor` - :func:`~.executor.run_parts`: the parts here, in local processes or on
  a Dask cluster (:class:`~.executor.ExecutorSettings`), each written as it arrives;
- :mod:`.store` - :class:`~.store.PartStore`: durable parts and sealed results (keys,
  checksums, the output lock, stale-file cleanup, free space);
- :mod:`.netcdf` - the netCDF-4 result files, written atomically;
- :mod:`.campaign_engine` - one resumable campaign (a grid swept part by part into one
  sealed result, under its lock): the engine of ``gimbalsym sweep`` and ``ship-sweep``;
- :mod:`.dask_process`, :mod:`.main_guard` - quiet local Dask processes and the
  ``if __name__ == "__main__":`` check of a script that starts them.

Importing this package is light: Dask, xarray and tqdm are imported inside the functions
that need them.
"""
