"""One resumable campaign: a grid swept part by part into one sealed result file.

Both experiment commands, ``gimbalsym sweep`` (the Chapter 5 matrix,
:mod:`gimbalsym.simulation.campaign`) and ``gimbalsym ship-sweep`` (the Chapter 6 grid,
:mod:`gimbalsym.simulation.ship_campaign`), describe their work as a :class:`Campaign` -
its grid, its unit of work, how its parts assemble into the result - and
:func:`run_campaign` runs it, the same way for both:

1. in memory (no result file): every part computed (:func:`~.executor.run_parts`),
   assembled, returned;
2. into a result file: under its :func:`~.store.output_lock`, with the parts kept in a
   :class:`~.store.PartStore` keyed by the campaign's record (everything that
   determines the numbers), so an interrupted run resumes at the part it stopped at;
   a finished result of the same key (:attr:`Campaign.reuse_result`, checksum intact)
   is loaded instead of recomputed; temporaries a killed run left are removed; the
   result is written sealed (checksummed, atomic) and the parts are removed.

A part covers :attr:`Campaign.part_size` consecutive values of the split axis and the
whole of every other axis; a stored part whose grid is not that is recomputed.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..validation import check_integer
from .executor import ExecutorSettings, Task, run_parts
from .netcdf import save_netcdf
from .store import PartStore, load_result, remove_stale_temporaries, seal
from .store import output_lock as _output_lock

__all__ = ["RUN_KEY_ATTR", "Campaign", "finished_parts", "part_groups", "run_campaign"]

RUN_KEY_ATTR = "gimbalsym_run_key"
"""Attribute of a reusable result (:attr:`Campaign.reuse_result`): its resume key."""

Work = Callable[[tuple[float, ...]], tuple[Callable[..., Any], tuple[Any, ...]]]
"""A unit of work: the split-axis values of one part -> ``(fn, args)`` of its task
(``fn(*args)`` returns the part's dataset)."""


def _same(x: Any) -> Any:
    return x


@dataclass(frozen=True)
class Campaign:
    """What one campaign computes and how its parts become its result (keyword-only).

    Attributes
    ----------
    label
        Progress-bar label (``"B3 full_gimbal"``, ``"ship_gimbal_2dof pto"``).
    axis
        The dimension the parts split (``"frequency"``).
    values
        Its values, in order [the axis's unit].
    whole
        The other axes, ``(dimension, values)``, each whole in every part.
    work
        The unit of work (:data:`Work`) of a part run here or in local processes.
    remote_work
        The unit of work of a part run on a Dask cluster (picklable arguments the worker
        rebuilds its model from); ``None``: :attr:`work` everywhere.
    assemble
        The parts' datasets, in grid order -> the result as stored.
    view
        The stored result -> the dataset returned (default: itself).
    record
        Called (only when a result file is written) for the resume key's content:
        everything that determines the numbers.
    part_size
        Consecutive :attr:`values` per part (>= 1).
    beside
        Suffixes of the other files written beside ``<stem>.nc`` (plots), whose stale
        temporaries are removed with the result's.
    reuse_result
        Load a finished result of the same key (checksum intact) instead of recomputing
        it; the result then carries the key (:data:`RUN_KEY_ATTR`).
    """

    label: str = field(kw_only=True)
    axis: str = field(kw_only=True)
    values: tuple[float, ...] = field(kw_only=True)
    whole: tuple[tuple[str, tuple[float, ...]], ...] = field(kw_only=True)
    work: Work = field(kw_only=True)
    assemble: Callable[[list[Any]], Any] = field(kw_only=True)
    record: Callable[[], Mapping[str, Any]] = field(kw_only=True)
    remote_work: Work | None = field(default=None, kw_only=True)
    view: Callable[[Any], Any] = field(default=_same, kw_only=True)
    part_size: int = field(default=1, kw_only=True)
    beside: tuple[str, ...] = field(default=(), kw_only=True)
    reuse_result: bool = field(default=False, kw_only=True)

    def __post_init__(self) -> None:
        check_integer("part_size", self.part_size, lower=1)
        object.__setattr__(self, "values", tuple(self.values))
        object.__setattr__(self, "whole", tuple((d, tuple(v)) for d, v in self.whole))

    def parts(self) -> dict[str, tuple[float, ...]]:
        """Part name -> its split-axis values, in grid order (:func:`part_groups`)."""
        return part_groups(self.values, self.part_size)

    def grid_check(self, values: tuple[float, ...]) -> Callable[[Any], str | None]:
        """The check of a stored part of ``values``: ``None`` if its grid is that part's
        (``values`` on :attr:`axis`, every :attr:`whole` axis whole), else why not."""
        want = ((self.axis, values), *self.whole)

        def check(ds: Any) -> str | None:
            for dim, vals in want:
                got = ds[dim].values if dim in ds.coords else ()
                if tuple(float(x) for x in got) != vals:
                    return "its grid is not " + " x ".join(
                        f"{d} {v!r}" for d, v in want)
            return None

        return check


def part_groups(values: tuple[float, ...], size: int) -> dict[str, tuple[float, ...]]:
    """``size`` consecutive values per part, named ``f_<repr>_<repr>...`` (repr: two
    distinct values never share a part name)."""
    groups = [values[i:i + size] for i in range(0, len(values), size)]
    return {"f_" + "_".join(repr(v) for v in g): g for g in groups}


def finished_parts(campaign: Campaign, final: str | Path) -> tuple[int, Path]:
    """Finished parts of this campaign already stored beside ``final`` (resumable work),
    and their directory."""
    store = PartStore(final, dict(campaign.record()))
    return store.finished(), store.dir


def run_campaign(campaign: Campaign, *, final: str | Path | None = None,
                 progress: bool = True,
                 on_value: Callable[[float], None] | None = None,
                 executor: ExecutorSettings | None = None) -> Any:
    """Run ``campaign``, into the result file ``final`` (resumable) or in memory.

    Parameters
    ----------
    campaign
        The :class:`Campaign`.
    final
        The result file (``None``: nothing written).
    progress
        tqdm bar, one tick per part.
    on_value
        Called with each finished split-axis value (after its part is stored; tests and
        the CLI's interrupt check use it).
    executor
        Where the parts run (:class:`~.executor.ExecutorSettings`; default: here).

    Returns
    -------
    xarray.Dataset
        :attr:`Campaign.view` of the assembled (or reused) result.
    """
    c = campaign
    if final is None:
        return c.view(c.assemble(_parts(c, None, progress, on_value, executor)))
    final = Path(final)
    with _output_lock(final):
        store = PartStore(final, dict(c.record()))
        if c.reuse_result:
            done = load_result(final, lambda d: None if d.attrs.get(RUN_KEY_ATTR) == store.key
                               else "it belongs to another run")
            if done is not None:
                return c.view(done)
        remove_stale_temporaries(final.parent, [final.name, *(final.stem + s for s in c.beside)],
                                 store.root)
        store.prepare()
        result = c.assemble(_parts(c, store, progress, on_value, executor))
        if c.reuse_result:
            result.attrs[RUN_KEY_ATTR] = store.key
        save_netcdf(seal(result), final)
        store.discard()
    return c.view(result)


def _parts(c: Campaign, store: PartStore | None, progress: bool,
           on_value: Callable[[float], None] | None,
           executor: ExecutorSettings | None) -> list[Any]:
    names = c.parts()
    work = c.remote_work if executor is not None and executor.distributed \
        and c.remote_work is not None else c.work
    tasks = [Task(n, *work(g)) for n, g in names.items()]

    def finished(name: str) -> None:
        for v in names[name]:
            on_value(v)

    run = run_parts(tasks, store=store, settings=executor, progress=progress, desc=c.label,
                    check=lambda n: c.grid_check(names[n]),
                    on_part=None if on_value is None else finished)
    return list(run.blocks.values())
