"""The time domain under way against the same runs at rest (ratios, same process).

Run: ``python benchmarks/bench_time_domain_under_way.py [--duration 300]``.  No new
command path: under way the runs use the same batched RK4 kernel
(:func:`gimbalsym.simulation.integrators.simulate_batch`, compiled C, warm cache), so the
figures are the cost of the physics, timed end to end (build the excitation and the
model, integrate):

* regular waves, constant coefficients (``ship_3dof``, six waves at Fn 0.2 vs the same
  six waves at rest): same states, same work: ratio ~1;
* an irregular sea (equal-energy Bretschneider, 100 components) on the Cummins model:
  at rest ``radiation_memory`` of the rest data, under way ``underway_memory`` (the zero-
  speed memory plus two copies of the heave realisation): more states.

Each timing is the best of ``--repeat`` runs after one warm-up (compilation excluded).
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import best_time  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=300.0, help="run length [s]")
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()

    import gimbalsym
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.excitation.waves import WAVE_FORCE_CHANNELS, RegularWaveForces
    from gimbalsym.hydro.memory import radiation_memory
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_analytic
    from gimbalsym.simulation.cummins import cummins_model
    from gimbalsym.simulation.integrators import simulate_batch
    from gimbalsym.simulation.memory_underway import underway_memory
    from gimbalsym.simulation.system import System
    from gimbalsym.waves.spectra import Bretschneider

    warnings.simplefilter("ignore")
    ship = get_ship("hms_queen_mary_model")
    U = 0.2 * math.sqrt(9.81 * 2.46)
    grid, heads = np.linspace(1.0, 16.0, 61), [0.0, 45.0, 135.0, 180.0]
    rest = from_analytic(ship, omega=grid, heading_deg=heads)
    way = from_analytic(ship.replace(speed=U), omega=grid, heading_deg=heads)
    base = gimbalsym.load_model("ship_3dof")
    T = args.duration

    def regular(hydro):
        system = System(base, channels=WAVE_FORCE_CHANNELS, energy=False)
        exc = [RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                                 heading_deg=h, wave_amplitude=0.01)
               for w, h in ((3.0, 180.0), (4.0, 180.0), (3.0, 135.0), (4.0, 135.0),
                            (3.0, 45.0), (3.0, 0.0))]
        P = np.array([system.parameter_vector(e.parameters) for e in exc])
        return lambda: simulate_batch(system, exc, duration=T, parameters=P, dt=0.01,
                                      substeps=4)

    sea = discretise_sea(Bretschneider(hs=0.04, tz=1.2), seed=1, duration=T,
                         spacing="equal_energy", n_components=100)

    def irregular(hydro, memory):
        model = cummins_model(base, memory)
        system = System(model, channels=WAVE_FORCE_CHANNELS, energy=False)
        p = model.parameter_vector({})[None]
        return model, lambda: simulate_batch(
            system, [irregular_wave_forces(hydro, sea, heading_deg=45.0)], duration=T,
            parameters=p, dt=0.01, substeps=4)

    t_reg0 = best_time(regular(rest), args.repeat, warm=True)
    t_reg1 = best_time(regular(way), args.repeat, warm=True)
    m0, run0 = irregular(rest, radiation_memory(rest))
    m1, run1 = irregular(way, underway_memory(way))
    t_irr0 = best_time(run0, args.repeat, warm=True)
    t_irr1 = best_time(run1, args.repeat, warm=True)
    print(f"| run ({T:g} s) | at rest [s] | under way [s] | ratio | states rest / way |")
    print("|---|---|---|---|---|")
    print(f"| regular, 6 waves, constant coefficients | {t_reg0:.3f} | {t_reg1:.3f} | "
          f"{t_reg1 / t_reg0:.2f} | 6 / 6 |")
    print(f"| irregular, 100 components, Cummins | {t_irr0:.3f} | {t_irr1:.3f} | "
          f"{t_irr1 / t_irr0:.2f} | {m0.n_x} / {m1.n_x} |")


if __name__ == "__main__":
    main()
