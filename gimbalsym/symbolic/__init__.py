"""The symbolic engine (sympy): derive equations of motion and describe models.

Importing this package imports sympy; the numeric side never does.
"""

from .bodies import Frame, PointMass, RigidBody, gravity_vector, inertia_tensor, rotation_matrix
from .compose import Harvester, HarvesterParts, Mount, ShipParts, compose, on_pivot
from .constraints import HolonomicConstraints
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
    "Harvester",
    "HarvesterParts",
    "Frame",
    "FrameTorque",
    "HolonomicConstraints",
    "InputForce",
    "LinearPTO",
    "LinearSpring",
    "ModelDefinition",
    "Mount",
    "Output",
    "PointLoad",
    "PointMass",
    "RigidBody",
    "RigidBodyLagrangian",
    "ShipParts",
    "Singularity",
    "SmoothSign",
    "ViscousDamping",
    "build_model",
    "compose",
    "derive",
    "gravity_vector",
    "inertia_tensor",
    "on_pivot",
    "pivot_inputs",
    "rotation_matrix",
]
