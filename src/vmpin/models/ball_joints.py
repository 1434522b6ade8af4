"""Ball joints of SDF models, through the URDF the SDF reader writes.

URDF has no ball joint and Pinocchio's URDF parser knows none, so ``sdf_files.py`` writes an SDF
``ball`` joint as a URDF ``floating`` joint marked ``vmpin_ball="true"`` (an attribute URDF readers
ignore), and :func:`with_ball_joints` replaces each such joint of the parsed model (a free-flyer,
six velocities) by Pinocchio's ``JointModelSpherical`` (a unit quaternion, the body's angular
velocity): the same joint placement, body, frames and children, the three rotations of the
free-flyer without its translation. A chain of three hinges with massless links between would
be a different mechanism, singular where its middle angle is +-pi/2; the spherical joint has no
singular configuration.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

from .composite import add_joint_like, copy_frames

#: The attribute that marks a URDF ``floating`` joint as an SDF ball joint.
MARK = "vmpin_ball"


def ball_joint_names(root: ET.Element) -> list[str]:
    """Names of the URDF joints marked as ball joints."""
    return [j.get("name", "") for j in root.iter("joint") if j.get(MARK) == "true" and j.get("type") == "floating"]


def with_ball_joints(model: pin.Model, names: list[str]) -> pin.Model:
    """``model`` with each free-flyer joint of ``names`` replaced by a spherical joint (module docstring)."""
    if not names:
        return model
    out = pin.Model()
    out.name, out.gravity = model.name, model.gravity
    new_id, kept_v = {0: 0}, []
    for j in range(1, model.njoints):
        joint, name = model.joints[j], model.names[j]
        parent, placement = new_id[model.parents[j]], model.jointPlacements[j]
        if name in names:
            new_id[j] = out.addJoint(parent, pin.JointModelSpherical(), placement, name)
            kept_v += list(range(joint.idx_v + 3, joint.idx_v + 6))        # the angular velocity
        else:
            new_id[j] = add_joint_like(out, model, parent, joint, placement, name, joint.idx_q, joint.idx_v)
            kept_v += list(range(joint.idx_v, joint.idx_v + joint.nv))
        out.appendBodyToJoint(new_id[j], model.inertias[j], pin.SE3.Identity())
    copy_frames(out, model, {j: [new_id[j]] for j in range(1, model.njoints)})
    for attribute in ("armature", "rotorInertia", "rotorGearRatio"):
        setattr(out, attribute, np.array(getattr(model, attribute), dtype=float)[kept_v])
    return out
