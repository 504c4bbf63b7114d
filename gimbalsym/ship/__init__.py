"""Ship description, ship responses and the available mechanical power of ship motions.

Thesis Chapter 3 (ship dynamics), Chapter 4 (available power), Appendices B and C and
Section 6.2 (model tests).  One concept per module:

* :mod:`.particulars` -- the frozen :class:`Ship` (inertia estimates Eqs. 3.33-3.35,
  Froude scaling :meth:`Ship.scaled`);
* :mod:`.scaling` -- Froude scaling laws of Table C.1;
* :mod:`.catalogue` -- the thesis ships (Tables 4.1-4.3, 6.1-6.3) by name;
* :mod:`.roll` -- roll from hydrostatics (Appendix B.2);
* :mod:`.analytic` -- closed-form heave/pitch (Froude-Krylov box strips) + roll;
* :mod:`gimbalsym.waves.headings` -- thesis heading mu <-> Capytaine wave direction beta
  (Eq. 3.29), one floor below;
* :mod:`.raos` -- the RAO container (Capytaine conventions) and its port-starboard mirror;
* :mod:`.interpolation` -- RAOs at other frequencies and directions;
* :mod:`.transfer` -- thesis transfer functions (Eqs. 3.45-3.50);
* :mod:`.responses` -- the face of the four above;
* :mod:`.csv_tables`, :mod:`.netcdf_io` -- file parsing; :mod:`.motion_equation` -- RAOs
  from hydrodynamic coefficients (Eq. 3.38);
* :mod:`.rao_io` -- public import and export of RAOs and hydrodynamic coefficients;
* :mod:`.sources` -- RAO sources: analytic (default), Capytaine BEM adapter, file;
* :mod:`.hydrodynamics` -- the ship's frequency-domain coefficients
  (:class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`): closed forms or Capytaine,
  at rest or under way (:func:`underway_hydrodynamics`: several speeds);
* :mod:`.stf` -- the Salvesen-Tuck-Faltinsen forward-speed terms of strip theory;
* :mod:`.underway_io` -- netCDF files of hydrodynamics with a speed axis;
  (:class:`~gimbalsym.hydro.coefficients.ShipHydrodynamics`): closed forms or Capytaine;
* :mod:`.horizontal` -- closed-form surge, sway and yaw coefficients (six-DOF data);
* :mod:`.restoring` -- the horizontal restoring of a ship free in surge, sway and yaw
  (tow post, mooring, autopilot, thrust balancing the resistance);
* :mod:`.model_tests` -- swing and decay tests (Eqs. 6.16-6.19, 5.23);
* :mod:`.power` -- motion mechanical power, capture width, efficiency, power spectra and
  sea-state power (Eqs. 4.1-4.11);
* :mod:`.sweeps` -- heading / scale / sea-state sweeps (Figs. 4.14, 4.22-4.30);
* :mod:`.plots` -- the figures (matplotlib imported on use);
* :mod:`.mass_properties`, :mod:`.loading`, :mod:`.retrofit` -- adding a harvester to a
  ship: mass properties by the parallel-axis theorem, hull hydrostatics, the loading
  condition (sinkage, GM locked and free, static heel and trim; docs/retrofit.md).

Importing this package imports numpy only; xarray, scipy-heavy, matplotlib and Capytaine
code is loaded by the functions that need it.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Ship": "particulars",
    "estimate_kxx": "particulars",
    "estimate_kyy": "particulars",
    "estimate_kzz": "particulars",
    "scale_factor": "scaling",
    "dimension_ratio": "scaling",
    "get_ship": "catalogue",
    "ship_names": "catalogue",
    "thesis_ship": "catalogue",
    "thesis_dimension_ratio": "catalogue",
    "natural_roll_frequency": "roll",
    "roll_damping_coefficient": "roll",
    "roll_transfer_function": "roll",
    "roll_rao": "roll",
    "analytic_raos": "analytic",
    "DOF_NAMES": "raos",
    "heading_to_wave_direction": "responses",
    "wave_direction_to_heading": "responses",
    "make_raos": "raos",
    "transfer_functions": "transfer",
    "raos_at": "interpolation",
    "load_raos": "rao_io",
    "save_raos": "rao_io",
    "load_hydrodynamics": "rao_io",
    "raos_from_hydrodynamics": "motion_equation",
    "bem_raos": "sources",
    "underway_hydrodynamics": "hydrodynamics",
    "froude_number": "stf",
    "stf_coefficients": "stf",
    "stf_increments": "stf",
    "load_underway": "underway_io",
    "save_underway": "underway_io",
    "ship_raos": "sources",
    "radius_of_gyration_from_swing": "model_tests",
    "damping_ratio_from_decay": "model_tests",
    "capture_width": "power",
    "motion_mechanical_power": "power",
    "assess_power": "power",
    "ShipPower": "power",
    "assess_ship": "sweeps",
    "heading_sweep": "sweeps",
    "scale_sweep": "sweeps",
    "sea_state_sweep": "sweeps",
    "resolve_sea_state": "sweeps",
    "MassProperties": "mass_properties",
    "Hull": "loading",
    "Hydrostatics": "loading",
    "HarvesterBody": "loading",
    "HarvesterMasses": "loading",
    "full_gimbal_harvester": "loading",
    "point_pendulum": "loading",
    "LoadingCondition": "retrofit",
    "unload": "retrofit",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    try:
        module = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
