"""The Pinocchio model of an MJCF file as MuJoCo's own compiler reads it.

``mujoco.MjModel.from_xml_path`` resolves everything MJCF can say about the tree:
``<include>``, ``<frame>``, ``<replicate>``, ``<default>`` classes, ``eulerseq``, angles in
degrees, ``autolimits``/``limited``, and the inertias it computes (mesh geoms, ``settotalmass``,
``inertiagrouprange``, ``contype="0"`` geoms, ``inertiafromgeom``). :func:`tree_model` builds
the Pinocchio model from the compiled arrays, so M and the bias are MuJoCo's by construction:

* body ``b`` sits at ``body_pos``/``body_quat`` in its parent's frame at ``qpos = qpos0``;
  its joints act one after the other (MuJoCo's ``mj_kinematics``): a hinge turns the frame
  about ``jnt_axis`` through the anchor ``jnt_pos`` by ``q - ref``, a slide moves it along
  ``jnt_axis`` by ``q - ref``, a ball turns it about the anchor;
* each joint becomes one simple Pinocchio joint (a body with several joints: a chain, the
  bodies in between massless); the joint frame is the anchor, turned back by ``ref``, so
  Pinocchio's ``q`` is MuJoCo's ``qpos`` (limits, ``ref`` and couplings keep their values);
* the body's inertia is ``body_mass``, ``body_ipos``, ``body_iquat`` and the principal
  moments ``body_inertia``; bodies without joints are welded to their parent's joint;
* ``dof_armature`` and ``dof_damping`` per velocity, ``jnt_range`` where ``jnt_limited``
  (else unlimited), ``opt.gravity``.

A free joint sets its body's pose in the world (MuJoCo), Pinocchio's free-flyer in its parent's
frame: a free joint below another body is refused. Velocities: hinge, slide and ball as
MuJoCo's; a free joint's linear velocity is in the world in MuJoCo, in the body in Pinocchio.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import mujoco
import numpy as np
import pinocchio as pin

from ..errors import InvalidModel, ModelWarning
from ..joints import free_flyer, prismatic_joint, revolute_joint, spherical_joint
from .composite import Split

_FREE, _BALL, _SLIDE, _HINGE = (int(mujoco.mjtJoint.mjJNT_FREE), int(mujoco.mjtJoint.mjJNT_BALL),
                                int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE))
_HUGE = np.finfo(float).max


@dataclass
class Tree:
    """A Pinocchio model built from a compiled MuJoCo model and what the build knows of it."""

    model: pin.Model
    joint_names: list[str]                      #: MuJoCo joint id -> Pinocchio joint name
    body_joint: list[int]                       #: MuJoCo body id -> Pinocchio joint id carrying it
    home: dict[str, float] = field(default_factory=dict)   #: 1-coordinate joint -> qpos0 (its ``ref``)
    splits: list[Split] = field(default_factory=list)


def _pose(pos, quat_wxyz) -> pin.SE3:
    w, x, y, z = (float(c) for c in quat_wxyz)
    return pin.SE3(pin.Quaternion(w, x, y, z).normalized().toRotationMatrix(), np.array(pos, dtype=float))


def _shift(vector) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array(vector, dtype=float))


def body_name(mj: mujoco.MjModel, body: int) -> str:
    """MuJoCo's name of ``body``, ``body<id>`` when it has none."""
    return mj.body(body).name or f"body{body}"


def joint_name(mj: mujoco.MjModel, joint: int) -> str:
    """MuJoCo's name of ``joint``; unnamed ones as Pinocchio's MJCF parser names them,
    ``<body>Joint_<k>`` (the k-th joint of its body)."""
    name = mj.joint(joint).name
    if name:
        return name
    body = int(mj.jnt_bodyid[joint])
    return f"{body_name(mj, body)}Joint_{joint - int(mj.body_jntadr[body])}"


def vehicle_body(mj: mujoco.MjModel) -> int:
    """The body a free-flyer vehicle is put at when the model has no free joint: the first
    top-level body that is not a mocap target, when it has no joint of its own (an arm's base),
    else the world (0)."""
    first = next((b for b in range(1, mj.nbody) if mj.body_parentid[b] == 0 and mj.body_mocapid[b] < 0), 0)
    return first if first and mj.body_jntnum[first] == 0 else 0


def tree_model(mj: mujoco.MjModel, label: str, root: int = 0) -> Tree:
    """The Pinocchio model of the compiled ``mj`` on its own root (module docstring), in the
    frame of body ``root`` (a top-level body without joints; 0: the world's)."""
    model = pin.Model()
    model.name = mj.names[:mj.names.find(b"\0")].decode() if mj.names else ""
    model.gravity = pin.Motion(np.array(mj.opt.gravity, dtype=float), np.zeros(3))
    names = [joint_name(mj, j) for j in range(mj.njnt)]
    body_joint, offset, body_frame = [0] * mj.nbody, [pin.SE3.Identity()] * mj.nbody, [0] * mj.nbody
    if root:
        offset[0] = _pose(mj.body_pos[root], mj.body_quat[root]).inverse()
    armature, damping, home, splits = [], [], {}, []
    for b in range(1, mj.nbody):
        parent = int(mj.body_parentid[b])
        joint, frame = body_joint[parent], body_frame[parent]
        pre = offset[parent] * _pose(mj.body_pos[b], mj.body_quat[b])
        first, count = int(mj.body_jntadr[b]), int(mj.body_jntnum[b])
        for j in range(first, first + count):
            kind, anchor, axis = int(mj.jnt_type[j]), np.array(mj.jnt_pos[j]), np.array(mj.jnt_axis[j])
            qpos0 = float(mj.qpos0[mj.jnt_qposadr[j]])
            if kind == _FREE:
                if parent != 0:
                    raise InvalidModel(f"body '{body_name(mj, b)}': a free joint below body "
                                       f"'{body_name(mj, parent)}' is set in the world frame by MuJoCo; vmpin "
                                       "models free joints of top-level bodies only", file=label)
                jmodel, placement, after = free_flyer(), pin.SE3.Identity(), pin.SE3.Identity()
            elif kind == _BALL:
                jmodel, placement, after = spherical_joint(), pre * _shift(anchor), _shift(-anchor)
            elif kind == _SLIDE:
                jmodel, placement, after = prismatic_joint(axis), pre * _shift(-qpos0 * axis), pin.SE3.Identity()
            else:
                turn = pin.SE3(pin.AngleAxis(-qpos0, axis).matrix(), np.zeros(3))
                jmodel, placement, after = revolute_joint(axis), pre * _shift(anchor) * turn, _shift(-anchor)
            joint = _add_joint(model, mj, j, joint, jmodel, placement, names[j])
            frame = model.addJointFrame(joint, frame)
            dof, nv = int(mj.jnt_dofadr[j]), jmodel.nv
            armature += list(mj.dof_armature[dof:dof + nv])
            damping += list(mj.dof_damping[dof:dof + nv])
            if jmodel.nq == 1:
                home[names[j]] = qpos0
            pre = after
        if count > 1:
            splits.append(Split(names[first], body_name(mj, b), tuple(names[first:first + count]),
                                tuple(model.joints[joint - count + 1 + k].shortname() for k in range(count))))
        body_joint[b], offset[b] = joint, pre
        inertia = pin.Inertia(float(mj.body_mass[b]), np.zeros(3), np.diag(mj.body_inertia[b]))
        inertia = (pre * _pose(mj.body_ipos[b], mj.body_iquat[b])).act(inertia)
        model.appendBodyToJoint(joint, inertia, pin.SE3.Identity())
        body_frame[b] = model.addFrame(pin.Frame(body_name(mj, b), joint, frame, pre, pin.FrameType.BODY), False)
    model.armature, model.damping = np.array(armature, dtype=float), np.array(damping, dtype=float)
    return Tree(model, names, body_joint, home, splits)


def _add_joint(model: pin.Model, mj: mujoco.MjModel, j: int, parent: int, jmodel: pin.JointModel,
               placement: pin.SE3, name: str) -> int:
    """Add ``jmodel`` with MuJoCo's range of joint ``j`` when it is limited (hinge and slide)."""
    big = np.full(jmodel.nv, _HUGE)
    if jmodel.nq == 1:                  # unlimited: +-inf, as Pinocchio's MJCF parser has it
        lower, upper = mj.jnt_range[j] if mj.jnt_limited[j] else (-np.inf, np.inf)
        lower, upper = np.array([lower]), np.array([upper])
    else:                               # free and ball joints: Pinocchio's own (URDF parser) bounds
        lower, upper = np.full(jmodel.nq, -_HUGE), np.full(jmodel.nq, _HUGE)
    return model.addJoint(parent, jmodel, placement, name, big, big, lower, upper)


def compile_file(path: str, label: str) -> mujoco.MjModel:
    """``mujoco.MjModel.from_xml_path(path)``; MuJoCo's refusal becomes one
    :class:`~vmpin.errors.InvalidModel` line, its warnings Python warnings (not ``MUJOCO_LOG.TXT``)."""
    said: list[str] = []
    before = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(said.append)
    try:
        mj = mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:
        reason = "; ".join(line.strip() for line in str(exc).splitlines() if line.strip())
        raise InvalidModel(f"MuJoCo's compiler refused it: {reason}", file=label) from None
    finally:
        mujoco.set_mju_user_warning(before)
    for text in said:
        warnings.warn(f"{label}: MuJoCo: {text.strip()}", ModelWarning, stacklevel=3)
    _refuse_what_is_not_a_tree(mj, label)
    return mj


def _refuse_what_is_not_a_tree(mj: mujoco.MjModel, label: str) -> None:
    """Deformable bodies and tendon armature (inertia along a tendon, configuration dependent)."""
    if mj.nflex:
        name = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_FLEX, 0) or "0"
        raise InvalidModel(f"flex '{name}': deformable bodies (<flex>, <flexcomp>) are not "
                           "rigid bodies: there is no M(q) of them", file=label)
    for t in range(mj.ntendon):
        if mj.tendon_armature[t] > 0:
            raise InvalidModel(f"tendon '{mj.tendon(t).name or t}' armature {mj.tendon_armature[t]:g}: inertia "
                               "along a tendon is not part of the tree model vmpin checks", file=label)


def passive_notes(mj: mujoco.MjModel, tree: Tree) -> list[str]:
    """What MuJoCo adds as passive forces (``qfrc_passive``, not ``qfrc_bias``) and vmpin leaves out."""
    notes = []
    springs = [tree.joint_names[j] for j in range(mj.njnt) if mj.jnt_stiffness[j] != 0]
    if springs:
        notes.append(f"joint stiffness (springs) of {', '.join(springs[:5])}{' ...' if len(springs) > 5 else ''} "
                     "left out: a passive force, not part of M or C")
    held = [body_name(mj, b) for b in range(1, mj.nbody) if mj.body_gravcomp[b] != 0]
    if held:
        notes.append(f"gravity compensation (gravcomp) of bodies {', '.join(held[:5])}"
                     f"{' ...' if len(held) > 5 else ''} left out: vmpin applies full gravity")
    return notes
