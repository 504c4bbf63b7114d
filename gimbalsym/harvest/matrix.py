"""Power matrix and sea-area / route harvest from a linear power transfer function.

For a one-sided wave spectrum ``S(omega)`` [m^2 s/rad] a spectral line of width
``d omega`` carries the amplitude ``sqrt(2 S d omega)``, so the expected mean power of
the linear model is

    E[P](mu) = int 2 S(omega) P_1(omega, mu) d omega      (trapezoidal rule),

exactly proportional to ``H_s^2`` at fixed period.  Headings are fixed or given as a
distribution (weights, normalised); a route is a list of sea areas with occurrence
weights (time fractions) and its harvest is their weighted mean.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from ..errors import InputError, SpectrumRangeWarning
from ..validation import check_array, check_choice, check_number
from ..waves.sea_areas import SeaArea, sea_area
from ..waves.spectra import Bretschneider, Jonswap
from ..waves.steepness import check_hs_tp, steep_cells
from .transfer import PowerTransfer, model_attrs

__all__ = ["PERIOD_KINDS", "SPECTRUM_KINDS", "HeadingDistribution", "SpectrumRangeWarning",
           "area_harvest", "area_states", "cell_coords", "power_matrix", "route_harvest",
           "route_weights", "sea_state_density", "steep_grid", "steep_note"]

PERIOD_KINDS = ("tz", "te")
SPECTRUM_KINDS = ("bretschneider", "jonswap")
_OUTSIDE_WARN = 0.01  # fraction of wave variance outside the data range worth a notice


@dataclass(frozen=True)
class HeadingDistribution:
    """Headings [deg] (180 = head seas) with occurrence weights (normalised to 1).

    Parameters
    ----------
    heading_deg
        Headings [deg].
    weights
        Non-negative weights (default: equal).
    """

    heading_deg: tuple[float, ...]
    weights: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        h = check_array("wave_heading_deg", self.heading_deg, "deg", lower=0.0, upper=360.0,
                        unique=True)
        w = (np.ones(h.size) if not self.weights
             else check_array("heading_weight", self.weights, "-", lower=0.0))
        if w.size != h.size or not w.sum() > 0:
            raise InputError(f"heading_weight: need {h.size} non-negative weights with a "
                             f"positive sum, got {list(self.weights)}")
        object.__setattr__(self, "heading_deg", tuple(float(x) for x in h))
        object.__setattr__(self, "weights", tuple(float(x) for x in w / w.sum()))

    @classmethod
    def fixed(cls, heading_deg: float) -> HeadingDistribution:
        """One heading [deg]."""
        return cls((heading_deg,))


def sea_state_density(omega: np.ndarray, hs: float, period: float, *, period_kind: str = "tz",
                      spectrum: str = "bretschneider") -> tuple[np.ndarray, Any]:
    """``(S(omega), spectrum)``: density [m^2 s/rad] of ``H_s`` [m], ``T_z``/``T_e`` [s]."""

    kind = check_choice("period_kind", period_kind, PERIOD_KINDS)
    spec = check_choice("spectrum", spectrum, SPECTRUM_KINDS)
    hs = check_number("hs_m", hs, "m", lower=0.0, lower_inclusive=False)
    period = check_number(f"{kind}_s", period, "s", lower=0.0, lower_inclusive=False)
    if kind == "te":  # Te / Tz is a constant of the spectrum's shape
        ref = (Bretschneider(hs=1.0, tz=1.0) if spec == "bretschneider"
               else Jonswap.from_zero_crossing_period(1.0, 1.0))
        period = period / ref.energy_period
    s = (Bretschneider(hs=hs, tz=period) if spec == "bretschneider"
         else Jonswap.from_zero_crossing_period(hs, period))
    return np.asarray(s.density(omega), dtype=float), s


def steep_grid(hs_m: Sequence[float], period_s: Sequence[float], *, period_kind: str = "tz",
               spectrum: str = "bretschneider") -> np.ndarray:
    """``(n_hs, n_period)`` mask of the cells beyond breaking
    (:func:`gimbalsym.waves.steepness.steep_cells` on each period's peak period); a grid
    of such cells only is refused, naming one."""

    hs = np.asarray(hs_m, dtype=float)
    specs = [sea_state_density(np.ones(1), 1.0, float(t), period_kind=period_kind,
                               spectrum=spectrum)[1] for t in period_s]
    steep = steep_cells(hs, specs)
    if steep.all():
        i, j = (int(x) for x in np.argwhere(steep)[0])
        check_hs_tp(float(hs[i]), 2 * np.pi / specs[j].peak_frequency,
                    what=f"hs_m {hs[i]:g} with {period_kind}_s {period_s[j]:g} (every cell of "
                         "the grid)")
    return steep


def steep_note(steep: np.ndarray) -> str:
    """The one-line note of the blank cells of a grid."""
    return (f"{int(steep.sum())} of {steep.size} cells are beyond breaking (significant "
            "steepness 2 pi H_s/(g T_p^2) > 1/15, DNV-RP-C205) and left blank (NaN)")


def _outside_fraction(spectrum: Any, omega: np.ndarray, pt: PowerTransfer | None = None,
                      density: np.ndarray | None = None) -> float:
    """Fraction of the variance not counted: outside the data's range, and under way
    (``pt``, ``density`` on its grid) that of the waves met outside the data (worst
    heading)."""
    inside = float(np.diff(spectrum.cumulative(np.array([omega[0], omega[-1]])))[0])
    out = max(0.0, 1.0 - inside / spectrum.variance)
    if pt is not None and pt.speed != 0.0:
        out += float(np.max(pt.uncovered_variance(density))) / spectrum.variance
    return out


def _weighted(pt: PowerTransfer, headings: HeadingDistribution) -> np.ndarray:
    """Heading-weight vector on the transfer's headings."""
    idx = []
    for h in headings.heading_deg:
        hit = np.flatnonzero(np.isclose(pt.heading_deg, h, atol=1e-9))
        if not hit.size:
            raise InputError(f"wave_heading_deg = {h:g} deg has no transfer function; "
                             f"computed: {pt.heading_deg.tolist()}")
        idx.append(int(hit[0]))
    w = np.zeros(pt.heading_deg.size)
    w[idx] = headings.weights
    return w


def cell_coords(hs: np.ndarray, period: np.ndarray, period_kind: str) -> dict[str, Any]:
    """The ``hs`` [m] and ``period`` [s] coordinates of a power matrix, with their attributes."""
    return {"hs": ("hs", hs, {"units": "m", "long_name": "significant wave height"}),
            "period": ("period", period, {"units": "s", "long_name":
                                          {"tz": "zero-crossing period T_z",
                                           "te": "energy period T_e"}[period_kind]})}


def area_states(areas: Sequence[Any]) -> list[Any]:
    """Appendix A areas of ``areas`` (numbers 1-104 or :class:`SeaArea` objects)."""

    objs = [a if isinstance(a, SeaArea) else sea_area(a) for a in areas]
    if not objs:
        raise InputError("sea_area: give at least one sea area (1-104)")
    return objs


def power_matrix(pt: PowerTransfer, *, hs_m: Sequence[float], period_s: Sequence[float],
                 period_kind: str = "tz", spectrum: str = "bretschneider") -> Any:
    """Mean harvested power [W] on ``(hs, period, heading)`` as an xarray Dataset.

    Cells beyond breaking (:mod:`gimbalsym.waves.steepness`) are left blank (NaN, marked in
    ``beyond_breaking``, with a :class:`SpectrumRangeWarning`); a grid of such cells only
    is refused.

    Parameters
    ----------
    pt
        Linear power transfer function.
    hs_m
        Significant wave heights [m].
    period_s
        Zero-crossing (``period_kind="tz"``) or energy (``"te"``) periods [s].
    period_kind, spectrum
        Period convention and spectrum shape (Bretschneider/ITTC or JONSWAP 3.3).

    """

    hs = check_array("hs_m", hs_m, "m", lower=0.0, lower_inclusive=False, unique=True)
    tp = check_array(f"{period_kind}_s", period_s, "s", lower=0.0, lower_inclusive=False,
                     unique=True)
    dens = np.empty((hs.size, tp.size, pt.omega.size))
    outside = np.empty(tp.size)
    for j, t in enumerate(tp):
        d1, spec = sea_state_density(pt.omega, 1.0, float(t), period_kind=period_kind,
                                     spectrum=spectrum)
        outside[j] = _outside_fraction(spec, pt.omega, pt, d1)
        dens[:, j] = hs[:, None] ** 2 * d1[None]  # S is exactly proportional to Hs^2
    worst = float(outside.max())
    if worst > _OUTSIDE_WARN:
        warnings.warn(f"up to {100 * worst:.1f} % of the wave variance lies outside the "
                      f"hydrodynamic data range {pt.omega[0]:g}-{pt.omega[-1]:g} rad/s and "
                      "is not counted", SpectrumRangeWarning, stacklevel=2)
    p = pt.expected_power(dens)
    steep = steep_grid(hs, tp, period_kind=period_kind, spectrum=spectrum)
    if steep.any():  # blank, as in published power matrices: such seas cannot exist
        p[steep] = np.nan
        warnings.warn(steep_note(steep), SpectrumRangeWarning, stacklevel=2)
    return xr.Dataset(
        {"power": (("hs", "period", "heading"), p,
                   {"units": "W", "long_name": f"expected mean {pt.output} (linear spectral)"}),
         "beyond_breaking": (("hs", "period"), steep.astype(np.int8),
                             {"units": "-", "long_name": "1 where the sea state is beyond "
                              "breaking (power left blank)"}),
         "variance_outside": (("period",), outside,
                              {"units": "-", "long_name": "fraction of wave variance outside "
                               "the hydrodynamic data (not counted)"})},
        coords=cell_coords(hs, tp, period_kind) | {
                "heading": ("heading", pt.heading_deg, {"units": "deg",
                                                        "long_name": "wave heading (180 = head "
                                                        "seas)"})},
        attrs=model_attrs(pt.model_name) | {"output": pt.output, "period_kind": period_kind,
               "spectrum": spectrum, "method": "linear frequency domain about rest",
               "speed_m_s": float(pt.speed),
               "source": "gimbalsym.harvest"})


def area_harvest(pt: PowerTransfer, areas: Sequence[Any], *,
                 headings: HeadingDistribution, spectrum: str = "bretschneider",
                 length_ratio: float = 1.0) -> Any:
    """Expected mean harvest [W] in Appendix A sea areas (their mean ``H_s``, ``T_z``).

    Parameters
    ----------
    pt
        Linear power transfer function (headings including those of ``headings``).
    areas
        Sea-area numbers 1-104 (or :class:`~gimbalsym.waves.sea_areas.SeaArea` objects).
    headings
        Fixed heading or heading distribution.
    spectrum
        Spectrum shape.
    length_ratio
        Froude scale ``R`` = full-scale / model length (>= 1): the area's sea state
        acts on the model as ``H_s / R``, ``T_z / sqrt(R)``; power at model scale.
    """

    r = check_number("length_ratio", length_ratio, "-", lower=1.0, upper=1e4)
    objs = area_states(areas)
    hw = _weighted(pt, headings)
    power, lat, lon, outside = [], [], [], []
    for a in objs:
        d, spec = sea_state_density(pt.omega, a.hs / r, a.tz / np.sqrt(r), spectrum=spectrum)
        outside.append(_outside_fraction(spec, pt.omega, pt, d))
        power.append(float(pt.expected_power(d) @ hw))
        lat.append((a.top_left_lat, a.bottom_right_lat))
        lon.append((a.top_left_lon, a.bottom_right_lon))
    if max(outside) > _OUTSIDE_WARN:
        warnings.warn(f"up to {100 * max(outside):.1f} % of the wave variance lies outside "
                      f"the hydrodynamic data range {pt.omega[0]:g}-{pt.omega[-1]:g} rad/s "
                      "and is not counted", SpectrumRangeWarning, stacklevel=2)
    num = np.array([a.number for a in objs])
    return xr.Dataset(
        {"power": (("area",), np.array(power),
                   {"units": "W", "long_name": f"expected mean {pt.output} (linear spectral)"}),
         "hs": (("area",), np.array([a.hs for a in objs]), {"units": "m"}),
         "tz": (("area",), np.array([a.tz for a in objs]), {"units": "s"}),
         "lat_corner": (("area", "corner"), np.array(lat), {"units": "degrees_north"}),
         "lon_corner": (("area", "corner"), np.array(lon), {"units": "degrees_east"}),
         "variance_outside": (("area",), np.array(outside), {"units": "-"})},
        coords={"area": ("area", num, {"long_name": "Appendix A sea area"}),
                "corner": ("corner", ["top_left", "bottom_right"])},
        attrs=model_attrs(pt.model_name) | {"output": pt.output, "spectrum": spectrum,
               "length_ratio": r, "speed_m_s": float(pt.speed),
               "headings_deg": json.dumps(list(headings.heading_deg)),
               "heading_weights": json.dumps(list(headings.weights)),
               "source": "gimbalsym.harvest"})


def route_weights(n_areas: int, weights: Sequence[float] | None = None) -> np.ndarray:
    """Occurrence weights of a route's ``n_areas`` areas, normalised (default equal)."""
    w = (np.ones(n_areas) if weights is None
         else check_array("area_weight", weights, "-", lower=0.0))
    if w.size != n_areas or not w.sum() > 0:
        raise InputError(f"area_weight: need {n_areas} non-negative weights with a positive "
                         f"sum, got {[float(x) for x in w]}")
    return w / w.sum()


def route_harvest(area_ds: Any, weights: Sequence[float] | None = None) -> float:
    """Occurrence-weighted mean harvest [W] of a route's areas (default weights equal)."""
    p = np.asarray(area_ds["power"].values, dtype=float)
    return float(route_weights(p.size, weights) @ p)
