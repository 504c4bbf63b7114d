"""Catalogue of the ships of the thesis (Tables 4.1-4.3 and 6.1-6.3), loadable by name.

Chapter 4 uses five hull forms of equal displacement at the global mean sea state
(Table 4.1), named here after how they differ from the reference geometry:

=========  ============  =============================
name       L_OA/B_OA     remark (Table 4.1)
=========  ============  =============================
reference  6.535         reference geometry
long       8.169         +25 % of the reference L_OA
wide       5.228         +25 % of the reference B_OA
narrow     8.714         -25 % of the reference B_OA
short      4.902         -25 % of the reference L_OA
=========  ============  =============================

and Chapter 6 the towing-tank model ``hms_queen_mary_model`` (Tables 6.1-6.3; its
``k_zz`` is not reported and is taken equal to the measured ``k_yy``).

Scaled ships (Tables 4.2 and 4.3) are obtained with :func:`thesis_ship`, which applies
the dimension ratio ``R`` of Eq. 4.12 that makes the *reference* waterline length a given
fraction of the wavelength ``lambda_i`` at the peak of the wave power spectrum of sea
state ``i`` (the same ``R`` is applied to every geometry, as in the thesis).
"""

from __future__ import annotations

import math
from types import MappingProxyType

from ..constants import RHO_FRESHWATER, RHO_SEAWATER
from ..validation import check_choice, check_positive
from .particulars import Ship

#: Reference waterline length of the thesis (Table 4.2, ``L_WL,mean = 1.00 lambda_mean``) [m].
REFERENCE_LENGTH_WL = 180.093

#: Wavelength ``lambda_i`` at the peak of the wave power spectrum of each global sea
#: state (Table 4.3, column "fraction 1.00") [m].
PEAK_POWER_WAVELENGTHS = MappingProxyType({"min": 43.969, "mean": 180.093, "max": 273.179})

#: Fractions of ``lambda_i`` investigated in Tables 4.2-4.3 [-].
THESIS_FRACTIONS = (0.25, 0.50, 0.75, 1.00, 1.25)

_DELTA_CH4 = 28_028_000.0  # kg (Table 4.1 prints "tonnes"; the value is in kg)
_ROLL_DAMPING_CH4 = 0.075  # Table 4.1, b_44

# name: (L/B, remark, L_OA, B_OA, D, d, C_B, L_WL, B_WL, VCG, GM_T, k_xx, k_yy)
_TABLE_4_1 = {
    "long": (
        8.169,
        "+25% of reference L_OA",
        232.422,
        28.451,
        19.938,
        8.547,
        0.504,
        224.387,
        28.272,
        10.557,
        3.772,
        8.482,
        50.487,
    ),
    "wide": (
        5.228,
        "+25% of reference B_OA",
        185.938,
        35.563,
        19.938,
        8.546,
        0.504,
        179.509,
        35.340,
        15.665,
        3.772,
        10.602,
        40.390,
    ),
    "reference": (
        6.535,
        "reference geometry",
        185.938,
        28.451,
        19.938,
        9.969,
        0.537,
        180.093,
        28.368,
        9.969,
        3.772,
        8.510,
        40.521,
    ),
    "narrow": (
        8.714,
        "-25% of reference B_OA",
        185.938,
        21.338,
        19.938,
        12.253,
        0.577,
        181.333,
        21.324,
        7.033,
        3.772,
        6.397,
        40.800,
    ),
    "short": (
        4.902,
        "-25% of reference L_OA",
        139.453,
        28.451,
        19.938,
        12.253,
        0.577,
        136.000,
        28.432,
        9.743,
        3.772,
        8.530,
        30.600,
    ),
}

_ALIASES = MappingProxyType(
    {
        "ref": "reference",
        "8.169": "long",
        "5.228": "wide",
        "6.535": "reference",
        "8.714": "narrow",
        "4.902": "short",
        "queen_mary": "hms_queen_mary_model",
        "hms_qm": "hms_queen_mary_model",
        "qm": "hms_queen_mary_model",
    }
)


def _chapter4_ship(name: str) -> Ship:
    lb, remark, loa, boa, depth, d, cb, lwl, bwl, vcg, gm, kxx, kyy = _TABLE_4_1[name]
    return Ship(
        name=name,
        length_wl=lwl,
        beam=bwl,
        draft=d,
        displacement=_DELTA_CH4,
        block_coefficient=cb,
        vcg=vcg,
        gm_t=gm,
        kxx=kxx,
        kyy=kyy,
        kzz=kyy,  # Eq. 3.35 gives k_zz = 0.225 L_WL = k_yy
        roll_damping_ratio=_ROLL_DAMPING_CH4,
        rho=RHO_SEAWATER,
        length_overall=loa,
        beam_overall=boa,
        depth=depth,
        description=f"Thesis Table 4.1, L_OA/B_OA = {lb} ({remark}), mean sea state, R = 1",
    )


def _queen_mary_model() -> Ship:
    return Ship(
        name="hms_queen_mary_model",
        length_wl=2.462,
        beam=0.316,
        draft=0.112,
        displacement=48.980,
        block_coefficient=0.562,
        vcg=0.112,
        gm_t=0.274,
        kxx=0.155,  # Table 6.2
        kyy=0.395,  # Table 6.2
        kzz=0.395,  # not reported; taken equal to k_yy
        roll_damping_ratio=math.log(1.220) / math.pi,  # Table 6.3 (0.063)
        rho=RHO_FRESHWATER,
        length_overall=2.470,
        beam_overall=0.315,
        depth=0.190,
        lcg=-0.026,
        description="HMS Queen Mary battle-cruiser towing-tank model, thesis Tables 6.1-6.3",
    )


def ship_names() -> tuple[str, ...]:
    """Names of the catalogue ships (aliases such as ``"6.535"`` are also accepted)."""
    return (*_TABLE_4_1.keys(), "hms_queen_mary_model")


def _canonical(name: str) -> str:
    key = str(name).strip().lower().replace("-", "_").replace(" ", "_")
    key = _ALIASES.get(key, key)
    if key not in ship_names():
        known = ", ".join(ship_names())
        raise ValueError(f"unknown ship {name!r}; known ships: {known}")
    return key


def get_ship(name: str) -> Ship:
    """Catalogue ship at thesis scale (``R = 1``).

    Parameters
    ----------
    name
        One of :func:`ship_names` or an alias (``"ref"``, ``"6.535"``, ``"qm"``...).

    Returns
    -------
    Ship
    """
    key = _canonical(name)
    if key == "hms_queen_mary_model":
        return _queen_mary_model()
    return _chapter4_ship(key)


def thesis_dimension_ratio(*, sea_state: str = "mean", fraction: float = 1.0) -> float:
    """Dimension ratio ``R`` (Eq. 4.12) of the Table 4.2/4.3 scaled ships.

    Parameters
    ----------
    sea_state
        ``"min"``, ``"mean"`` or ``"max"`` global sea state.
    fraction
        Target waterline length as a fraction of ``lambda_i`` [-], > 0.

    Returns
    -------
    float
        ``R = 180.093 m / (fraction * lambda_i)`` [-].
    """
    lam = PEAK_POWER_WAVELENGTHS[check_choice("sea_state", sea_state, PEAK_POWER_WAVELENGTHS)]
    return REFERENCE_LENGTH_WL / (check_positive("fraction", fraction) * lam)


def thesis_ship(name: str, *, sea_state: str = "mean", fraction: float = 1.0) -> Ship:
    """Catalogue ship scaled as in Tables 4.2-4.3.

    Parameters
    ----------
    name
        Chapter 4 ship name (see :func:`ship_names`).
    sea_state
        ``"min"``, ``"mean"`` or ``"max"``.
    fraction
        Reference waterline length as a fraction of ``lambda_i`` [-].

    Returns
    -------
    Ship
        ``get_ship(name).scaled(thesis_dimension_ratio(...))``, named
        ``"<name>@<sea_state>x<fraction>"``.
    """
    ratio = thesis_dimension_ratio(sea_state=sea_state, fraction=fraction)
    base = get_ship(name)
    if base.name == "hms_queen_mary_model":
        raise ValueError("thesis_ship scales the Chapter 4 ships only, not the Chapter 6 model")
    return base.scaled(ratio, name=f"{base.name}@{sea_state}x{fraction:g}")
