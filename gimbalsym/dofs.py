"""Names of a ship's rigid-body degrees of freedom, defined once (Capytaine's labels).

Body frame: x forward, y to port, z up.  Translations are in m, rotations in rad.
"""

from __future__ import annotations

RIGID_BODY_DOFS: tuple[str, ...] = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
"""The six rigid-body degrees of freedom, in Capytaine's order."""

TRANSLATIONS: tuple[str, ...] = RIGID_BODY_DOFS[:3]
"""Surge, Sway, Heave [m]."""

ROTATIONS: tuple[str, ...] = RIGID_BODY_DOFS[3:]
"""Roll, Pitch, Yaw [rad]."""

SEAKEEPING_DOFS: tuple[str, ...] = ("Heave", "Roll", "Pitch")
"""The three motions of the thesis's ship model (Chapter 4); the others are restrained."""
