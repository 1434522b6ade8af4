"""Composite joints split into chains of simple joints.

Pinocchio's MJCF parser turns a body with several joints (a hip with three hinges, a
planar root of two slides and a hinge) into one ``JointModelComposite``. Its motion
subspace ``S(q)`` is not constant, and in pin 4.1 the Coriolis matrix, ``dJ`` and the
RNEA derivatives of such joints are wrong (upstream issue #2053; ``crba`` and ``rnea``
are right). Every vmpin formulation is built on ``dJ`` (``P_i``, ``Pdot_i`` of eq. 19),
so :func:`split_composite_joints` replaces each composite joint by its components, one
joint each, with massless bodies between them:

* the same configuration and velocity layout (the components in their order, where the
  composite's coordinates were), limits, friction, damping and armature;
* component ``k`` placed at ``jointPlacements[k]`` after component ``k - 1`` (the first
  one at the composite's own placement), so the last component's frame is the composite
  joint's frame: the body, its frames and the child joints move there unchanged;
* component names from the model file (MJCF joint names), else Pinocchio's
  ``<body>Joint_<k>`` for unnamed joints.

The split model is checked against the original, at random configurations, before it is
used (:func:`check_split`): joint placements and M agree to round-off.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..joints import is_composite

#: Largest placement or relative M difference between a split model and its original.
SPLIT_TOLERANCE = 1e-10


@dataclass(frozen=True)
class Split:
    """One composite joint of the parsed model and the simple joints that replace it."""

    composite: str                 #: the composite joint's name in the parsed model
    body: str                      #: the body it carries
    components: tuple[str, ...]    #: names of the simple joints, in order
    kinds: tuple[str, ...]         #: their Pinocchio joint types (``JointModelRX`` ...)


def split_note(splits: list[Split]) -> str:
    """The line a robot's notes keep about its split composite joints."""
    parts = "; ".join(f"body '{s.body}': {', '.join(s.components)}" for s in splits)
    return (f"{len(splits)} composite joint(s) (bodies with several joints) split into simple joints ({parts}); "
            "on Pinocchio's composite joints as parsed, computeCoriolisMatrix and dJ are wrong (upstream issue "
            "#2053), crba and rnea are right")


def composite_joints(model: pin.Model) -> list[int]:
    """Ids of the composite joints of ``model``."""
    return [j for j in range(1, model.njoints) if is_composite(model, j)]


def carried_body(model: pin.Model, joint: int) -> str:
    """Name of the first body frame on ``joint`` (the model's name of the joint if none)."""
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY and frame.parentJoint == joint:
            return frame.name
    return model.names[joint]


def split_composite_joints(model: pin.Model,
                           names: Callable[[str, str, int], list[str] | None] | None = None
                           ) -> tuple[pin.Model, list[Split]]:
    """``model`` with every composite joint replaced by a chain of its components.

    ``names(composite, body, count)`` gives the component names (``None``: Pinocchio's
    naming for unnamed MJCF joints, ``<body>Joint_<k>``). Returns the model unchanged
    and ``[]`` when it has no composite joint.
    """
    if not composite_joints(model):
        return model, []
    out = pin.Model()
    out.name, out.gravity = model.name, model.gravity
    chain = {0: [0]}             # old joint id -> new joint ids (a composite's components, in order)
    splits: list[Split] = []
    for j in range(1, model.njoints):
        joint, parent = model.joints[j], chain[model.parents[j]][-1]
        if not is_composite(model, j):
            chain[j] = [add_joint_like(out, model, parent, joint, model.jointPlacements[j], model.names[j],
                                   joint.idx_q, joint.idx_v)]
        else:
            composite = joint.extract()
            body = carried_body(model, j)
            count = composite.njoints
            labels = (names(model.names[j], body, count) if names else None) or \
                [f"{body}Joint_{k}" for k in range(count)]
            iq, iv, chain[j] = joint.idx_q, joint.idx_v, []
            for k, (part, placement) in enumerate(zip(composite.joints, composite.jointPlacements)):
                where = model.jointPlacements[j] * placement if k == 0 else placement
                parent = add_joint_like(out, model, parent, part, where, labels[k], iq, iv)
                chain[j].append(parent)
                iq, iv = iq + part.nq, iv + part.nv
            splits.append(Split(model.names[j], body, tuple(labels[:count]),
                                tuple(p.shortname() for p in composite.joints)))
        out.appendBodyToJoint(chain[j][-1], model.inertias[j], pin.SE3.Identity())
    copy_frames(out, model, chain)
    for name in ("armature", "rotorInertia", "rotorGearRatio"):
        setattr(out, name, np.array(getattr(model, name), dtype=float))
    check_split(model, out, {j: ids[-1] for j, ids in chain.items()})
    return out, splits


def add_joint_like(out: pin.Model, model: pin.Model, parent: int, joint, placement: pin.SE3, name: str,
               iq: int, iv: int) -> int:
    """Add ``joint`` with the limits, friction and damping that ``model`` has at ``iq``, ``iv``."""
    q, v = slice(iq, iq + joint.nq), slice(iv, iv + joint.nv)
    return out.addJoint(parent, joint, placement, name,
                        model.lowerEffortLimit[v], model.upperEffortLimit[v],
                        model.lowerVelocityLimit[v], model.upperVelocityLimit[v],
                        model.lowerPositionLimit[q], model.upperPositionLimit[q],
                        model.positionLimitMargin[q],
                        model.lowerDryFrictionLimit[v], model.upperDryFrictionLimit[v], model.damping[v])


def copy_frames(out: pin.Model, model: pin.Model, chain: dict[int, list[int]]) -> None:
    """Frames of ``model`` on their new joints; a joint frame becomes one joint frame per
    component, each the parent of the next (frames hung on it go on the last one)."""
    new_frame = {0: 0}
    for i in range(1, len(model.frames)):
        frame = model.frames[i]
        parent = new_frame.get(frame.parentFrame, 0)
        if frame.type == pin.FrameType.JOINT:
            for jid in chain[frame.parentJoint]:
                parent = out.addJointFrame(jid, parent)
            new_frame[i] = parent
            continue
        copy = pin.Frame(frame.name, chain[frame.parentJoint][-1], parent, frame.placement, frame.type,
                         frame.inertia)
        new_frame[i] = out.addFrame(copy, False)     # the inertia is in model.inertias already


def check_split(model: pin.Model, split: pin.Model, replacement: dict[int, int], samples: int = 3,
                seed: int = 0) -> None:
    """Raise ``RuntimeError`` unless ``split`` has the kinematics and M of ``model``: each
    original joint's placement equals that of its ``replacement`` (old id -> new id), and M
    agrees, at ``samples`` random configurations."""
    if (split.nq, split.nv) != (model.nq, model.nv):
        raise RuntimeError(f"split model has nq, nv = {split.nq}, {split.nv}; the original {model.nq}, {model.nv}")
    rng = np.random.default_rng(seed)
    d0, d1 = model.createData(), split.createData()
    for _ in range(samples):
        q = pin.integrate(model, pin.neutral(model), rng.uniform(-np.pi, np.pi, model.nv))
        pin.forwardKinematics(model, d0, q)
        pin.forwardKinematics(split, d1, q)
        for a in range(1, model.njoints):
            b = replacement[a]
            gap = np.abs(d0.oMi[a].homogeneous - d1.oMi[b].homogeneous).max()
            if not gap <= SPLIT_TOLERANCE * max(1.0, np.abs(d0.oMi[a].translation).max()):
                raise RuntimeError(f"split of joint '{model.names[a]}': placement differs by {gap:.3g}")
        M0, M1 = pin.crba(model, d0, q), pin.crba(split, d1, q)
        if not np.linalg.norm(M0 - M1) <= SPLIT_TOLERANCE * np.linalg.norm(M0):
            raise RuntimeError(f"split model: M differs by {np.linalg.norm(M0 - M1):.3g}")
