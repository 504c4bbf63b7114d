"""Sway-roll-yaw under way: Capytaine's forward speed against the strip-theory (STF) terms.

Run: ``python benchmarks/under_way_sources_lateral.py [--panel 0.2] [--cache DIR]``
(markdown on stdout; the lateral table of docs/under_way.md).  The catalogue hull of
``ship_6dof`` (``hms_queen_mary_model``, L_WL = 2.46 m) free in all six DOFs, at Froude
numbers 0.1, 0.2 and 0.3, radiation at a few encounter frequencies:

* ``capytaine``: Capytaine 3's approximate forward speed
  (``from_capytaine(..., speed_terms="capytaine", dofs=ALL_DOFS)``; its uniform-stream
  m-terms act on pitch and yaw);
* ``capytaine+stf``: the zero-speed Capytaine coefficients with the Salvesen-Tuck-Faltinsen
  terms (``speed_terms="stf"``, the default);
* ``analytic+stf``: the analytic strips (flat-plate sway, ``a24 = 0``) with the STF terms.

Speed increments ``ΔX = X(U) - X(0)`` of the sway-yaw and roll-yaw couplings, ``A66``,
``B66``, and the Timman-Newman residual of the sway-yaw pair.  Not a timing benchmark.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

FROUDE = (0.1, 0.2, 0.3)
PROBE = np.array([3.0, 6.0, 9.0])  # rad/s: encounter frequencies
NAMES = ("A26", "A62", "B26", "B62", "A46", "A64", "B46", "B64", "A66", "B66")
_IX = {"2": 1, "4": 3, "6": 5}


def routes(panel: float, cache: str | None) -> dict[str, dict[float, object]]:
    from gimbalsym.hydro.coefficients import ALL_DOFS
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_analytic, from_capytaine

    ship = get_ship("hms_queen_mary_model")
    out: dict[str, dict[float, object]] = {"capytaine": {}, "capytaine+stf": {},
                                          "analytic+stf": {}}
    for fn in (0.0, *FROUDE):
        s = ship.replace(speed=fn * math.sqrt(9.81 * ship.length_wl))
        kw = dict(omega=PROBE, heading_deg=[90.0], panel_size=panel, cache_dir=cache,
                  dofs=ALL_DOFS)
        out["capytaine"][fn] = from_capytaine(s, speed_terms="capytaine", **kw)
        out["capytaine+stf"][fn] = from_capytaine(s, speed_terms="stf", **kw)
        out["analytic+stf"][fn] = from_analytic(s, omega=PROBE, heading_deg=[90.0],
                                                dofs=ALL_DOFS)
    return out


def increments(h, h0, i: int) -> dict[str, float]:
    """``ΔX`` of :data:`NAMES` at grid index ``i``."""
    out = {}
    for n in NAMES:
        m = (h.added_mass if n[0] == "A" else h.damping)[i]
        m0 = (h0.added_mass if n[0] == "A" else h0.damping)[i]
        j, k = _IX[n[1]], _IX[n[2]]
        out[n] = float(m[j, k] - m0[j, k])
    return out


def coefficient_table(data: dict[str, dict[float, object]]) -> list[str]:
    head = " | ".join(f"Δ{n}" for n in NAMES)
    rows = [f"| Fn | route | ω_e [rad/s] | {head} | TN residual 26 |",
            "|---|---|---|" + "---|" * len(NAMES) + "---|"]
    for fn in FROUDE:
        for name in ("capytaine", "capytaine+stf", "analytic+stf"):
            for i, we in enumerate(PROBE):
                d = increments(data[name][fn], data[name][0.0], i)
                tn = abs(d["A26"] + d["A62"]) / max(abs(d["A26"]), abs(d["A62"]), 1e-300)
                vals = " | ".join(f"{d[n]:.3g}" for n in NAMES)
                rows.append(f"| {fn} | {name} | {we:g} | {vals} | {tn:.2f} |")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--panel", type=float, default=0.2, help="panel size [m]")
    ap.add_argument("--cache", default=None, help="hydro cache directory")
    args = ap.parse_args()
    print("\n".join(coefficient_table(routes(args.panel, args.cache))))


if __name__ == "__main__":
    main()
