"""The symbolic engine (sympy): derive equations of motion and describe models.

Importing this package imports sympy; the numeric side never does.
"""

from .bodies import Frame, PointMass, RigidBody, gravity_vector, inertia_tensor, rotation_matrix
from .constraints import HolonomicConstraints
from .eom import EquationsOfMotion, derive
from .forces import CoulombFriction, DCGenerator, LinearPTO, ViscousDamping
from .functions import SmoothSign
from .loads import FrameTorque, PointLoad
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
    "FrameTorque",
    "HolonomicConstraints",
    "LinearPTO",
    "ModelDefinition",
    "Output",
    "PointLoad",
    "PointMass",
    "RigidBody",
    "RigidBodyLagrangian",
    "Singularity",
    "SmoothSign",
    "ViscousDamping",
    "build_model",
    "derive",
    "gravity_vector",
    "inertia_tensor",
    "pivot_inputs",
    "rotation_matrix",
]
