"""The Chapter 5 test-conditions matrix (thesis Table 5.2), defined once.

Plain numbers, no imports, so the simulation campaign, the PTO maps and the CLI share them.
"""

from __future__ import annotations

FREQUENCIES_HZ: tuple[float, ...] = (0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.3)
"""Table 5.2 excitation frequencies Omega [Hz]."""

HEADINGS_DEG: tuple[float, ...] = (0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0)
"""Table 5.2 base-motion directions mu [deg] in the pivot's x-y plane (0 = along x_p)."""

AMPLITUDE_M: float = 0.01
"""Table 5.2 base amplitude X_o [m]."""
