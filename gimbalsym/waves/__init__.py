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

import importlib
from typing import Any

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

# Imported on first use (PEP 562): a command that needs only ``waves.steepness`` (every
# regular-wave command checks it) does not pay for scipy.integrate/optimize of the spectra.
_HOME = {"deep_water_wavelength": "dispersion", "group_velocity": "dispersion",
         "phase_velocity": "dispersion", "regular_wave_power": "dispersion",
         "wavelength": "dispersion", "wavenumber": "dispersion",
         "encounter_frequency": "encounter", "encounter_spectrum": "encounter",
         "global_sea_states": "sea_areas", "sea_area": "sea_areas", "sea_area_at": "sea_areas",
         "Bretschneider": "spectra", "Jonswap": "spectra", "PiersonMoskowitz": "spectra",
         "TabulatedSpectrum": "spectra", "WaveSpectrum": "spectra", "realisation": "timeseries"}
_SUBMODULES = ("dispersion", "encounter", "sea_areas", "spectra", "timeseries")


def __getattr__(name: str) -> Any:
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _HOME:
        return getattr(importlib.import_module(f".{_HOME[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_HOME, *_SUBMODULES])
