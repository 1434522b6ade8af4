"""Rebuilding Pinocchio models: a free-flyer root under a model, locked joints, renamed
frames, and the per-velocity arrays that Pinocchio's own rebuilders drop.

Measured on pin 4.1.0:

* ``pin.appendModel`` keeps rotor inertias, friction, damping and limits of the
  appended model but resets its ``armature`` (MuJoCo's ``armature``, example-robot-data's
  rotor inertias) to zero: :func:`append` copies it back, joint by joint.
* ``pin.appendModel`` and ``pin.buildReducedModel`` look frames up by name without
  their type and refuse a model whose joint and link share a name ("Several frames
  match the filter"), which URDF allows (example-robot-data ``z1``, ``so100``,
  ``anymal_c``; a fixed joint and a link in ``z1``): :func:`_frames_tagged` gives
  non-joint frames a temporary prefix, one per frame type, while they work.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager

import numpy as np
import pinocchio as pin

#: Temporary prefix of non-joint frame names while Pinocchio looks frames up by name.
_TAG = "vmpin\x1f"
#: Name of the vehicle's free-flyer joint, as Pinocchio's URDF parser names it.
ROOT_JOINT = "root_joint"


def joint_names(model: pin.Model) -> list[str]:
    """Names of joints 1..njoints-1."""
    return [model.names[j] for j in range(1, model.njoints)]


def frame_names(model: pin.Model) -> list[str]:
    """Names of every frame but the universe."""
    return [f.name for f in model.frames if f.name != "universe" or f.parentJoint != 0]


@contextmanager
def _frames_tagged(*models: pin.Model) -> Iterator[None]:
    """Non-joint frames of ``models`` renamed ``_TAG + name`` inside the block (in place)."""
    for model in models:
        _retag(model, add=True)
    try:
        yield
    finally:
        for model in models:
            _retag(model, add=False)


def _retag(model: pin.Model, add: bool) -> None:
    for i, frame in enumerate(model.frames):
        if frame.type == pin.FrameType.JOINT or i == 0:
            continue
        if add:
            frame.name = f"{_TAG}{int(frame.type)}{_TAG}{frame.name}"
        elif frame.name.startswith(_TAG):
            frame.name = frame.name.split(_TAG, 2)[2]
        model.frames[i] = frame


def copy_armature(target: pin.Model, source: pin.Model, rename: Mapping[str, str] | None = None) -> None:
    """``target.armature`` of each joint of ``source`` found in ``target`` by name (through ``rename``)."""
    rename = rename or {}
    armature = np.array(target.armature, dtype=float)
    for j in range(1, source.njoints):
        name = rename.get(source.names[j], source.names[j])
        if not target.existJointName(name):
            continue
        src, dst = source.joints[j], target.joints[target.getJointId(name)]
        armature[dst.idx_v:dst.idx_v + dst.nv] = source.armature[src.idx_v:src.idx_v + src.nv]
    target.armature = armature


def append(parent: pin.Model, child: pin.Model, frame: int, placement: pin.SE3) -> pin.Model:
    """``pin.appendModel(parent, child, frame, placement)`` with the armature of both kept and
    same-named joints and links allowed within each model; ``frame`` is a frame id of ``parent``."""
    work_parent, work_child = parent.copy(), child.copy()
    with _frames_tagged(work_parent, work_child):
        model = pin.appendModel(work_parent, work_child, frame, placement)
    _retag(model, add=False)
    copy_armature(model, parent)
    copy_armature(model, child)
    return model


def with_free_flyer_root(model: pin.Model) -> pin.Model:
    """``model`` under a free-flyer joint ``root_joint``: whatever is fixed to the model's
    root (its root link or MJCF world body) becomes the vehicle, as
    ``pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())`` makes it for URDF."""
    vehicle = pin.Model()
    joint = vehicle.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), ROOT_JOINT)
    frame = vehicle.addJointFrame(joint)
    out = append(vehicle, model, frame, pin.SE3.Identity())
    out.name, out.gravity = model.name, model.gravity
    return out


def lock_joints(model: pin.Model, joints: Sequence[int], reference: np.ndarray | None = None) -> pin.Model:
    """``pin.buildReducedModel`` at ``reference`` (default: the neutral configuration), the
    armature of the joints that stay kept."""
    work = model.copy()
    q = pin.neutral(work) if reference is None else reference
    with _frames_tagged(work):
        reduced = pin.buildReducedModel(work, list(joints), q)
    _retag(reduced, add=False)
    copy_armature(reduced, model)
    return reduced


def rename(model: pin.Model, names: Mapping[str, str]) -> pin.Model:
    """A copy of ``model`` with joints and frames renamed by ``names`` (old -> new)."""
    out = model.copy()
    for j in range(1, out.njoints):
        if out.names[j] in names:
            out.names[j] = names[out.names[j]]
    for i, frame in enumerate(out.frames):
        if i and frame.name in names:
            frame.name = names[frame.name]
            out.frames[i] = frame
    return out
