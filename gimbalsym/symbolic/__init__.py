"""The symbolic engine (sympy): derive equations of motion and describe models.

Importing this package imports sympy; the numeric side never does.
"""

from .bodies import Frame, PointMass, RigidBody, inertia_tensor, rotation_matrix
from .eom import EquationsOfMotion, derive
from .forces import (
    CoulombFriction,
    DCGenerator,
    InputForce,
    LinearPTO,
    LinearSpring,
    ViscousDamping,
)
from .functions import SmoothSign
from .model import (
    Constraint,
    ModelDefinition,
    Output,
    Singularity,
    build_model,
    pivot_inputs,
)
from .tmt import RigidBodyLagrangian

__all__ = [
    "Constraint",
    "CoulombFriction",
    "DCGenerator",
    "EquationsOfMotion",
    "Frame",
    "InputForce",
    "LinearPTO",
    "LinearSpring",
    "ModelDefinition",
    "Output",
    "PointMass",
    "RigidBody",
    "RigidBodyLagrangian",
    "Singularity",
    "SmoothSign",
    "ViscousDamping",
    "build_model",
    "derive",
    "inertia_tensor",
    "pivot_inputs",
    "rotation_matrix",
]
