"""URDF planar joints whose ``<axis>`` (the plane's normal) is not z.

URDF's planar joint moves its child in the plane normal to ``axis``; Pinocchio's URDF parser
(pin 4.1) ignores the axis and builds ``JointModelPlanar``, which moves in the joint frame's xy
plane and turns about its z: a wall sled (axis x) becomes a floor sled. :func:`orient_planar_joints`
turns each such joint's frame by ``R`` (``R z = axis``, ``pin.Quaternion.FromTwoVectors``) and
turns what the joint carries back by ``R^T`` (its body's inertia, its frames, its children's
placements), so at ``q = 0`` every body is where the URDF puts it and the motion is in the plane
normal to ``axis``: the child's pose is ``J R P(q) R^T``, ``P(q)`` the xy-plane motion.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

from ..joints import kind_of


def planar_axes(root: ET.Element) -> dict[str, np.ndarray]:
    """URDF planar joint name -> unit axis, for the axes that are not +z."""
    out = {}
    for joint in root.iter("joint"):
        if joint.get("type") != "planar" or joint.find("axis") is None:
            continue
        axis = np.array([float(x) for x in joint.find("axis").get("xyz", "1 0 0").split()])
        axis = axis / np.linalg.norm(axis)
        if not np.allclose(axis, [0, 0, 1], rtol=0, atol=1e-15):
            out[joint.get("name", "")] = axis
    return out


def orient_planar_joints(model: pin.Model, axes: dict[str, np.ndarray]) -> list[str]:
    """Turn the planar joints of ``axes`` in place (module docstring); the names turned."""
    done = []
    for name, axis in axes.items():
        if not model.existJointName(name):
            continue
        j = model.getJointId(name)
        if kind_of(model.joints[j]).shortname != "JointModelPlanar":
            continue
        R = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), axis).matrix()
        turn, back = pin.SE3(R, np.zeros(3)), pin.SE3(R.T, np.zeros(3))
        model.jointPlacements[j] = model.jointPlacements[j] * turn
        model.inertias[j] = back.act(model.inertias[j])
        for child in range(j + 1, model.njoints):
            if model.parents[child] == j:
                model.jointPlacements[child] = back * model.jointPlacements[child]
        for i, frame in enumerate(model.frames):
            if frame.parentJoint == j and frame.type != pin.FrameType.JOINT:
                frame.placement = back * frame.placement
                frame.inertia = back.act(frame.inertia)
                model.frames[i] = frame
        done.append(name)
    return done
