"""Ocean waves: linear wave theory, spectra, encounter, time series and sea-area statistics.

Thesis Chapter 3 (eqs. 3.1-3.28, 3.51-3.54), Section 4.3.1 and Appendix A. Units are SI;
angular frequency ``omega`` is in rad/s; headings follow the thesis (0 deg following,
180 deg head waves). See ``docs/waves.md``.

Sub-modules (each imports only numpy/scipy):

* :mod:`~gimbalsym.waves.dispersion` -- dispersion relation, celerity, group velocity, power
* :mod:`~gimbalsym.waves.spectra` -- Bretschneider/ITTC, JONSWAP, tabulated spectra
* :mod:`~gimbalsym.waves.encounter` -- encounter frequency and (folded) encounter spectrum
* :mod:`~gimbalsym.waves.headings` -- thesis heading mu <-> Capytaine wave direction beta
* :mod:`~gimbalsym.waves.timeseries` -- random-phase elevation and slope time series
* :mod:`~gimbalsym.waves.sea_areas` -- the 104 sea areas of the global wave statistics
"""

from __future__ import annotations

from .dispersion import (
    deep_water_wavelength,
    group_velocity,
    phase_velocity,
    regular_wave_power,
    wavelength,
    wavenumber,
)
from .encounter import encounter_frequency, encounter_spectrum
from .sea_areas import global_sea_states, sea_area, sea_area_at
from .spectra import Bretschneider, Jonswap, PiersonMoskowitz, TabulatedSpectrum, WaveSpectrum
from .timeseries import realisation

__all__ = [
    "Bretschneider",
    "Jonswap",
    "PiersonMoskowitz",
    "TabulatedSpectrum",
    "WaveSpectrum",
    "deep_water_wavelength",
    "encounter_frequency",
    "encounter_spectrum",
    "global_sea_states",
    "group_velocity",
    "phase_velocity",
    "realisation",
    "regular_wave_power",
    "sea_area",
    "sea_area_at",
    "wavelength",
    "wavenumber",
]
