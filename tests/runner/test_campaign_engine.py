"""The one campaign engine of ``sweep`` and ``ship-sweep`` (runner.campaign_engine).

A toy campaign (a closed-form "measure" on frequency x heading, two frequencies a part)
exercises what both commands rely on: an interrupted run resumes computing only the
missing parts and ends bit for bit as an uninterrupted one; a stored part of another grid
is recomputed with one notice; a finished result of the same key is reused without any
work (and one of another key is not); parts are named by the repr of their values.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

from gimbalsym.errors import SweepPartWarning
from gimbalsym.runner.campaign_engine import (
    RUN_KEY_ATTR,
    Campaign,
    finished_parts,
    part_groups,
    run_campaign,
)
from gimbalsym.runner.store import PartStore

FREQS = (0.7, 0.8, 0.9, 1.0, 1.1)
HEADINGS = (0.0, 45.0, 90.0)


def _block(freqs: tuple[float, ...], headings: tuple[float, ...]) -> xr.Dataset:
    """A part: mean power ~ f^2 cos^2(mu) on its grid (any deterministic numbers)."""
    f, h = np.asarray(freqs), np.radians(headings)
    return xr.Dataset({"p": (("frequency", "heading"),
                             np.outer(f**2, np.cos(h) ** 2), {"units": "W"})},
                      coords={"frequency": list(freqs), "heading": list(headings)})


def _campaign(seen: list | None = None, *, key: str = "a", reuse: bool = False,
              headings: tuple[float, ...] = HEADINGS) -> Campaign:
    def work(g):
        if seen is not None:
            seen.append(g)
        return _block, (g, headings)

    return Campaign(label="toy", axis="frequency", values=FREQS,
                    whole=(("heading", headings),), work=work,
                    assemble=lambda blocks: xr.concat(blocks, dim="frequency"),
                    record=lambda: {"toy": key}, part_size=2, reuse_result=reuse)


def test_parts_are_consecutive_values_named_by_their_repr():
    assert part_groups(FREQS, 2) == {"f_0.7_0.8": (0.7, 0.8), "f_0.9_1.0": (0.9, 1.0),
                                     "f_1.1": (1.1,)}
    assert list(part_groups((0.1 + 0.2, 0.3), 1)) == ["f_0.30000000000000004", "f_0.3"]


def test_an_interrupted_campaign_resumes_the_missing_parts_bit_for_bit(tmp_path):
    final = tmp_path / "toy.nc"
    whole = run_campaign(_campaign(), progress=False)

    def stop(f):
        if f == 0.8:  # the first part is stored, then the run dies
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(_campaign(), final=final, progress=False, on_value=stop)
    assert not final.exists()
    assert finished_parts(_campaign(), final)[0] == 1
    computed: list[float] = []
    ds = run_campaign(_campaign(), final=final, progress=False, on_value=computed.append)
    assert computed == [0.9, 1.0, 1.1]  # the missing parts only
    xr.testing.assert_identical(ds, whole)
    stored = xr.load_dataset(final)
    assert stored.attrs.pop("gimbalsym_checksum")  # sealed
    xr.testing.assert_identical(stored, whole)
    assert not list(tmp_path.glob(".*.parts"))  # removed once the result is written


def test_a_stored_part_of_another_grid_is_recomputed_with_one_notice(tmp_path):
    final = tmp_path / "toy.nc"
    store = PartStore(final, {"toy": "a"})
    store.prepare()
    store.save("f_0.7_0.8", _block((0.7, 0.8), (0.0, 45.0)))  # a heading missing
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ds = run_campaign(_campaign(), final=final, progress=False)
    notes = [str(w.message) for w in caught if issubclass(w.category, SweepPartWarning)]
    assert len(notes) == 1 and "its grid is not frequency (0.7, 0.8)" in notes[0]
    xr.testing.assert_identical(ds, run_campaign(_campaign(), progress=False))


def test_a_finished_result_of_the_same_key_is_reused_without_work(tmp_path):
    final = tmp_path / "toy.nc"
    first = run_campaign(_campaign(reuse=True), final=final, progress=False)
    assert first.attrs[RUN_KEY_ATTR] == PartStore(final, {"toy": "a"}).key
    seen: list = []
    again = run_campaign(_campaign(seen, reuse=True), final=final, progress=False)
    assert seen == [] and again.identical(first)
    with pytest.warns(SweepPartWarning, match="it belongs to another run"):
        other = run_campaign(_campaign(seen, key="b", reuse=True), final=final,
                             progress=False)
    assert len(seen) == 3 and other.attrs[RUN_KEY_ATTR] != first.attrs[RUN_KEY_ATTR]
