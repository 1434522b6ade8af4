"""iDynTree: ``getFreeFloatingMassMatrix``, ``getCoriolisAndMassMatrices`` (C, M and Mdot in
one call; its C and Mdot are wrong in the base rows, docs/conventions.md: timed, not trusted)."""

from __future__ import annotations

import numpy as np

from ...models.robot import Robot
from .common import joint_coordinates, mixed_states, urdf_text

MODULE = "idyntree.bindings"
PACKAGE = "idyntree"


def build(robot: Robot, pstates):
    import idyntree.bindings as idt

    names, _ = joint_coordinates(robot)
    loader = idt.ModelLoader()
    if not loader.loadReducedModelFromString(urdf_text(robot), names):
        raise ValueError("iDynTree's ModelLoader refused the URDF")
    kd = idt.KinDynComputations()
    if not kd.loadRobotModel(loader.model()) or not kd.setFloatingBase(robot.links[0]):
        raise ValueError("iDynTree could not load the model or set its floating base")
    kd.setFrameVelocityRepresentation(idt.MIXED_REPRESENTATION)
    nv = robot.nv
    M, C, Md = (idt.MatrixDynSize(nv, nv) for _ in range(3))
    gravity = np.array([0.0, 0.0, -9.81])

    def set_state(s):
        kd.setRobotState(s[0], s[1], s[2], s[3], gravity)

    def inertia(s):
        set_state(s)
        kd.getFreeFloatingMassMatrix(M)
        return M

    def coriolis(s):
        set_state(s)
        kd.getCoriolisAndMassMatrices(C, M, Md)
        return C

    states = mixed_states(robot, pstates)
    set_state(states[0])
    return {"inertia": (inertia, states, "iDynTree getFreeFloatingMassMatrix (setRobotState included)"),
            "coriolis": (coriolis, states, "iDynTree getCoriolisAndMassMatrices (C, M, Mdot; setRobotState included)")}
