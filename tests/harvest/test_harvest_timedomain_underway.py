"""The time-domain (Cummins) power matrix under way (issue 19 §4).

Under way the ship-coupled model runs with the radiation memory at its speed
(:func:`~gimbalsym.simulation.memory_underway.underway_memory`) and every component of
the sea is met at its own encounter frequency (as ``sea-simulate``).  So

* at speed 0 nothing changes: the at-rest memory, bit for bit;
* at small H_s a cell equals its linear limit under way, the realised model's transfer
  function at each wave's encounter frequency summed over the cell's components (the
  encounter frequencies are no longer on one grid, so the one-period cancellation of
  the cross terms holds only to O(U): a small speed keeps it within the at-rest
  tolerance, and the speed's own effect on the power is larger than that tolerance);
* the resume key carries the speed: parts of another speed are recomputed.
"""

from __future__ import annotations

import numpy as np
import pytest

from gimbalsym.harvest.hydro_source import harvest_hydrodynamics
from gimbalsym.harvest.nonlinear_matrix import time_domain_matrix
from gimbalsym.harvest.timedomain import TimeDomainSettings, harvest_memory
from gimbalsym.hydro.memory import radiation_memory
from gimbalsym.simulation.memory_underway import UnderwayMemory

MODEL = "ship_gimbal_2dof"
OMEGA = np.linspace(1.0, 25.0, 97)
SETTINGS = TimeDomainSettings(seeds=(0, 1), duration_s=30.0, transient_s=10.0)
SMALL_U = 0.001  # [m/s]: cross terms O(U) below the at-rest tolerance


def _hydro(speed: float):
    return harvest_hydrodynamics("analytic", ship="hms_queen_mary_model", omega=OMEGA,
                                 heading_deg=[180.0], speed=speed)


def _cell(speed: float, **kw):
    ds, run = time_domain_matrix(MODEL, _hydro(speed), hs_m=[0.001], period_s=[0.6],
                                 heading_deg=180.0, settings=SETTINGS, progress=False, **kw)
    return ds, run


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_at_rest_unchanged_and_a_small_speed_meets_its_linear_limit():
    hydro = _hydro(0.0)
    rest, _ = _cell(0.0)
    # speed 0: the at-rest memory (not the under-way one), the same numbers bit for bit
    assert not isinstance(harvest_memory(hydro), UnderwayMemory)
    explicit, _ = time_domain_matrix(
        MODEL, hydro, hs_m=[0.001], period_s=[0.6], heading_deg=180.0, settings=SETTINGS,
        progress=False, memory=radiation_memory(
            hydro, viscous_damping=[0.0, float(hydro.damping[0, 1, 1]), 0.0]))
    for name in ("power_per_seed", "power_linear", "power_linear_realised"):
        assert np.array_equal(rest[name].values, explicit[name].values), name
    assert rest.attrs["speed_m_s"] == 0.0
    assert abs(float(rest["ratio_realised"][0, 0]) - 1.0) < 1e-3  # the at-rest test's

    moving, _ = _cell(SMALL_U)
    assert moving.attrs["speed_m_s"] == SMALL_U
    assert abs(float(moving["ratio_realised"][0, 0]) - 1.0) < 1e-3
    # the speed shows (encounter shift near the pendulum's resonance): ignoring it would
    # miss the limit by more than the tolerance
    real = float(moving["power_linear_realised"][0, 0])
    assert abs(float(rest["power_time_domain"][0, 0]) / real - 1.0) > 2e-3
    assert abs(float(rest["power_linear_realised"][0, 0]) / real - 1.0) > 2e-3


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_a_resume_at_another_speed_recomputes(tmp_path):
    result = tmp_path / "td.nc"
    _, first = _cell(SMALL_U, result=result)
    assert len(first.computed) == len(first.blocks) == 1
    again, same = _cell(SMALL_U, result=result)
    assert not same.computed  # the same speed resumes
    other, run = _cell(2 * SMALL_U, result=result)
    assert len(run.computed) == 1  # another speed: recomputed, never mixed
    assert not np.array_equal(other["power_per_seed"].values,
                              again["power_per_seed"].values)
