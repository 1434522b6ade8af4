"""adam-robotics (numpy back end): ``mass_matrix``, ``coriolis_term`` (``C v`` only: adam has
no Coriolis matrix, docs/conventions.md). adam also gets the default ``<origin/>`` where a joint omits it."""

from __future__ import annotations

from ...models.robot import Robot
from .common import joint_coordinates, mixed_states, urdf_text, with_default_origins

MODULE = "adam.numpy"
PACKAGE = "adam-robotics"


def build(robot: Robot, pstates):
    from adam.numpy import KinDynComputations

    names, _ = joint_coordinates(robot)
    try:                                    # urdf_parser_py prints every tag it does not know
        from urdf_parser_py.xml_reflection import core
        quiet, core.on_error = core.on_error, (lambda message: None)
    except ImportError:
        core = None
    try:
        kd = KinDynComputations(with_default_origins(urdf_text(robot)), names, root_link=robot.links[0])
    finally:
        if core is not None:
            core.on_error = quiet
    states = mixed_states(robot, pstates)
    return {"inertia": (lambda s: kd.mass_matrix(s[0], s[1]), states, "adam numpy mass_matrix"),
            "coriolis": (lambda s: kd.coriolis_term(s[0], s[1], s[2], s[3]), states,
                         "adam numpy coriolis_term (C v only, no matrix)")}
