"""The vectorised steady-state measures against their plain per-segment / per-column
definitions and an analytical harmonic (seeded)."""

from __future__ import annotations

import numpy as np
import pytest

from gimbalsym.simulation.results import average_peak
from gimbalsym.simulation.ship_runs import harmonics


def _average_peak_loop(v: np.ndarray) -> float:
    """The definition: mean over the segments strictly between zero crossings of max |v|."""
    s = np.signbit(v)
    cuts = np.flatnonzero(s[1:] != s[:-1]) + 1
    if cuts.size < 2:
        return 0.0
    return float(np.mean([np.max(np.abs(seg)) for seg in np.split(v, cuts)[1:-1]]))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_average_peak_equals_segment_loop(seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 30.0, 3001)
    v = (np.sin(2.1 * t + rng.uniform(0, 6)) * (1 + 0.3 * np.sin(0.2 * t))
         + 0.05 * rng.standard_normal(t.size))
    assert average_peak(v) == _average_peak_loop(v)
    assert average_peak(v) > 0.1  # crossings found (noise adds short segments)


def test_average_peak_fewer_than_two_crossings_is_zero():
    assert average_peak(np.array([1.0, 2.0, 3.0])) == 0.0
    assert average_peak(np.array([1.0, -2.0, -3.0])) == 0.0
    assert average_peak(np.array([1.0, -2.0, 3.0])) == 2.0


def test_harmonics_recovers_amplitudes_and_phases_of_every_column():
    rng = np.random.default_rng(7)
    omega = 2 * np.pi * 0.37
    t = np.arange(0.0, 40.0, 0.01)
    Y = rng.uniform(0.1, 2.0, 3) * np.exp(1j * rng.uniform(-np.pi, np.pi, 3))
    offsets = rng.uniform(-1, 1, 3)
    y = np.real(Y[None, :] * np.exp(1j * omega * t[:, None])) + offsets[None, :]
    X = harmonics(t, y, omega)
    np.testing.assert_allclose(X, Y, rtol=1e-12, atol=1e-12)
    for j in range(3):  # one column alone gives the same amplitude
        np.testing.assert_allclose(harmonics(t, y[:, j:j + 1], omega)[0], X[j], rtol=1e-12)
