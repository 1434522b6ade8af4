"""What the peers share: the URDF they read, the joint order and angles, and the state in
the mixed representation (from :meth:`MixedFormulation.from_pinocchio`)."""

from __future__ import annotations

import math
import re
from collections.abc import Callable

import numpy as np

from ...models.robot import Robot
from ...state import base_placement


def urdf_text(robot: Robot) -> str:
    if robot.path is None or robot.path.suffix.lower() != ".urdf":
        raise ValueError("peers need a URDF file (this model has none)")
    text = robot.path.read_text()
    return re.sub(r"<(visual|collision|transmission|gazebo)\b.*?</\1>|<(visual|collision)\b[^>]*/>", "", text,
                  flags=re.S)


def joint_coordinates(robot: Robot) -> tuple[list[str], Callable[[np.ndarray], np.ndarray]]:
    """Names of the 1-DoF joints after the free-flyer, and ``q -> joint angles`` (continuous
    joints are (cos, sin) pairs in Pinocchio)."""
    model = robot.model
    names, index = [], []
    for j in range(2, model.njoints):
        joint = model.joints[j]
        if joint.nv != 1:
            raise ValueError(f"joint '{model.names[j]}' has {joint.nv} DoF; peers are timed on 1-DoF joints only")
        names.append(model.names[j])
        index.append((joint.idx_q, joint.nq))

    def angles(q: np.ndarray) -> np.ndarray:
        return np.array([math.atan2(q[i + 1], q[i]) if nq == 2 else q[i] for i, nq in index])

    return names, angles


def mixed_states(robot: Robot, pstates):
    """Per state: base pose (4x4), joint angles, mixed base velocity (world ``pdot``, ``omega``),
    joint rates: the Pinocchio states through the ``mixed`` formulation's ``from_pinocchio``."""
    _, angles = joint_coordinates(robot)
    mixed = robot.formulation("mixed")
    out = []
    for q, v in pstates:
        _, v_mixed = mixed.from_pinocchio(q, v)
        out.append((base_placement(q).homogeneous, angles(q), v_mixed[:6].copy(), v_mixed[6:].copy()))
    return out


def with_default_origins(text: str) -> str:
    """``<origin/>`` added to joints and inertials that omit it (the URDF default, identity):
    adam's parser reads ``origin.xyz`` unconditionally."""
    def fill(match: re.Match) -> str:
        block = match.group(0)
        if "<origin" in block:
            return block
        head_end = block.index(">") + 1
        return block[:head_end] + '<origin xyz="0 0 0" rpy="0 0 0"/>' + block[head_end:]

    text = re.sub(r"<joint\b[^>]*\btype=[^>]*[^/]>.*?</joint>", fill, text, flags=re.S)  # not transmissions
    return re.sub(r"<inertial\b[^>]*>.*?</inertial>", fill, text, flags=re.S)
