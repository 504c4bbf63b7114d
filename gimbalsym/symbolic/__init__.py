"""The symbolic engine (sympy): derive equations of motion and describe models.

Importing this package imports sympy; the numeric side never does.
"""

from .bodies import Frame, PointMass, RigidBody, inertia_tensor, rotation_matrix
from .compose import Harvester, HarvesterParts, Mount, ShipParts, compose, on_pivot
from .eom import EquationsOfMotion, derive
from .forces import CoulombFriction, DCGenerator, LinearPTO, ViscousDamping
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
    "Harvester",
    "HarvesterParts",
    "Frame",
    "LinearPTO",
    "ModelDefinition",
    "Mount",
    "Output",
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
    "inertia_tensor",
    "on_pivot",
    "pivot_inputs",
    "rotation_matrix",
]
