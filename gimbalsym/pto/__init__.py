"""PTO (power take-off) design: closed forms, NLP optimisation, irregular seas, co-design.

- :mod:`.analytic` - linear 1-DOF resistive optimum and complex-conjugate bound
  (thesis Section 2.1.4), generator damping vs load resistance (Section 5.4.2);
- :mod:`.optimise` - per-axis PTO damping / load resistance maximising the mean power
  of the nonlinear periodic steady state (CasADi collocation + IPOPT) with swing-angle,
  generator-speed and gearhead-torque limits (Appendix F); built from
  :mod:`.scenario`, :mod:`.limits`, :mod:`.design`, :mod:`.transcription`,
  :mod:`.guess`, :mod:`.problem`, :mod:`.postprocess`, :mod:`.result`, :mod:`.shooting`;
- :mod:`.maps` - the Table 5.2 grid; :mod:`.checkplot` - power-versus-design check
  curves on both sides of an optimum;
- :mod:`.spectral` - one constant damping per axis for a base-motion spectrum;
- :mod:`.control_nlp` - PTO control beyond constant damping (spring-damper, saturated,
  declutching, latching, the free periodic torque) for the net electrical power (issue
  21); :mod:`.mpc_qp` - receding-horizon control in irregular seas (:mod:`.mpc`: the
  non-causal optimum and the IPOPT reference MPC);
- :mod:`.codesign` - pendulum length/mass and damping for a frequency band (Section 7.3);
- :mod:`.impedance` - the linear optimum of every PTO joint by impedance matching
  (Thevenin, ``c = |Z_th|``) for any model and excitation, and its nonlinear check curve;
- on the moving ship (issue 9 section 4): :mod:`.ship_pto` (that optimum and curve in
  the ship's vocabulary: wave forces and coefficients of the frequency), :mod:`.ship_roll`
  (roll bare / locked / free / with PTO).

Importing this package is light; matplotlib and tqdm are imported inside functions.
"""

from __future__ import annotations

from .analytic import (
    ConjugateOptimum,
    GeneratorMap,
    OneDOFPendulum,
    ResistiveOptimum,
)
from .control import ControlLimits, Generator
from .control_nlp import ControlProblem
from .control_result import ControlResult
from .design import DesignVariable
from .impedance import LinearPTOOptimum, linear_pto_optimum, power_curve
from .limits import DEFAULT_LIMITS, NO_LIMITS, Limits
from .optimise import optimise_pto
from .problem import FRICTION_WIDTH_RANGE, PTOProblem
from .result import ConstraintReport, PTOOptimum
from .scenario import Scenario
from .ship_pto import (
    NonlinearPowerCurve,
    ShipPTOOptimum,
    nonlinear_power_curve,
    optimal_pto_damping,
)
from .ship_roll import RollDamping, plot_roll_damping, roll_damping

__all__ = [
    "DEFAULT_LIMITS",
    "FRICTION_WIDTH_RANGE",
    "NO_LIMITS",
    "ConjugateOptimum",
    "ConstraintReport",
    "ControlLimits",
    "ControlProblem",
    "ControlResult",
    "DesignVariable",
    "Generator",
    "GeneratorMap",
    "LinearPTOOptimum",
    "Limits",
    "NonlinearPowerCurve",
    "OneDOFPendulum",
    "PTOOptimum",
    "PTOProblem",
    "ResistiveOptimum",
    "RollDamping",
    "Scenario",
    "ShipPTOOptimum",
    "linear_pto_optimum",
    "nonlinear_power_curve",
    "optimal_pto_damping",
    "optimise_pto",
    "plot_roll_damping",
    "power_curve",
    "roll_damping",
]
