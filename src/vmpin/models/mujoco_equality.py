"""MJCF ``<equality>`` constraints as MuJoCo compiled them: couplings, and loops to refuse.

* ``<joint joint1="a" joint2="b" polycoef="c0 c1 0 0 0">``: MuJoCo keeps
  ``q_a - ref_a = c0 + c1 (q_b - ref_b)`` (``mj_equality``: both relative to ``qpos0``), so
  ``q_a = c1 q_b + (c0 + ref_a - c1 ref_b)``: a coupling like a URDF mimic joint
  (:class:`~vmpin.models.mimic.MimicJoint`, dynamics ``G^T M G``). Without ``joint2``, or with
  ``c1 = 0``, joint ``a`` is held at ``ref_a + c0``: it is locked there. A non-zero ``c2..c4``
  is a nonlinear coupling, ``G`` would depend on ``q``: refused, naming both joints.
* ``<connect>``, ``<weld>`` close a kinematic loop (the tree model has the loop open); a
  :class:`Loop` names the constraint, its bodies and the joints of the loop, the tree path
  between the two bodies. The loader refuses it unless every one of those joints is locked.
* ``<tendon>``, ``<flex>`` constraints: refused.

An equality with ``active="false"`` is not enforced when the simulation starts (MuJoCo's
``eq_active0``): it is left out, with a note.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..errors import InvalidModel
from .mimic import MimicJoint
from .mujoco_tree import Tree, body_name

_EQ = mujoco.mjtEq
_ONE_COORDINATE = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
_KIND = {int(_EQ.mjEQ_CONNECT): "connect", int(_EQ.mjEQ_WELD): "weld", int(_EQ.mjEQ_JOINT): "joint",
         int(_EQ.mjEQ_TENDON): "tendon", int(_EQ.mjEQ_FLEX): "flex"}


@dataclass(frozen=True)
class Loop:
    """A ``<connect>`` or ``<weld>`` between two bodies: a closed kinematic loop."""

    kind: str
    name: str
    bodies: tuple[str, str]
    joints: tuple[str, ...]          #: the joints on the tree path between the two bodies
    index: int = -1                  #: the equality's id in the compiled model

    def describe(self) -> str:
        named = f" '{self.name}'" if self.name else ""
        return f"<equality><{self.kind}{named}> between bodies '{self.bodies[0]}' and '{self.bodies[1]}'"

    def gap(self, mj: mujoco.MjModel, values: dict[str, float | None]) -> float:
        """How far the loop is from closed (m) with the joints of ``values`` at those values and
        the others at ``qpos0``, by MuJoCo's kinematics: a connect's two anchors apart (0 when it
        closes); for a weld, how far body1's origin moved in body2's frame from where it is at
        ``qpos0`` (where MuJoCo's compiler puts a weld without ``relpose``)."""
        def kinematics(at: dict[str, float | None]) -> mujoco.MjData:
            data = mujoco.MjData(mj)
            data.qpos[:] = mj.qpos0
            for name, value in at.items():
                j = mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_JOINT, name)
                if j >= 0 and value is not None and mj.jnt_type[j] in _ONE_COORDINATE:
                    data.qpos[mj.jnt_qposadr[j]] = value
            mujoco.mj_kinematics(mj, data)
            return data

        e, one, two = self.index, int(mj.eq_obj1id[self.index]), max(int(mj.eq_obj2id[self.index]), 0)
        data = kinematics(values)
        if int(mj.eq_objtype[e]) == int(mujoco.mjtObj.mjOBJ_SITE):
            return float(np.linalg.norm(data.site_xpos[one] - data.site_xpos[two]))

        def in_frame(d: mujoco.MjData, body: int, point: np.ndarray) -> np.ndarray:
            return d.xpos[body] + d.xmat[body].reshape(3, 3) @ point

        if self.kind == "connect":
            return float(np.linalg.norm(in_frame(data, one, mj.eq_data[e][0:3]) - in_frame(data, two, mj.eq_data[e][3:6])))
        home = kinematics({})
        def relative(d: mujoco.MjData) -> np.ndarray:
            return d.xmat[two].reshape(3, 3).T @ (d.xpos[one] - d.xpos[two])
        return float(np.linalg.norm(relative(data) - relative(home)))


@dataclass
class Equalities:
    """What the ``<equality>`` section says about the tree."""

    couplings: list[MimicJoint]
    held: dict[str, float]           #: joints an equality holds at a value (to lock)
    loops: list[Loop]
    notes: list[str]


def read_equalities(mj: mujoco.MjModel, tree: Tree, label: str) -> Equalities:
    """The couplings, held joints and loops of ``mj`` (module docstring); refuses the rest."""
    out = Equalities([], {}, [], [])
    for e in range(mj.neq):
        kind = _KIND.get(int(mj.eq_type[e]), f"type {int(mj.eq_type[e])}")
        name = mj.eq(e).name
        named = f"<equality><{kind}{f' name={name!r}' if name else ''}>"
        if not mj.eq_active0[e]:
            out.notes.append(f"{named} is inactive (active=\"false\") and left out")
            continue
        one, two = int(mj.eq_obj1id[e]), int(mj.eq_obj2id[e])
        if kind == "joint":
            _joint_equality(mj, tree, e, one, two, named, label, out)
        elif kind in ("connect", "weld"):
            bodies = [_body_of(mj, e, obj) for obj in (one, two)]
            out.loops.append(Loop(kind, name, (body_name(mj, bodies[0]), body_name(mj, bodies[1])),
                                  tuple(_loop_joints(mj, tree, *bodies)), e))
        else:
            raise InvalidModel(f"{named}: a {kind} equality constraint is not a coupling of joints of the tree "
                               "vmpin can model", file=label)
    return out


def _body_of(mj: mujoco.MjModel, e: int, obj: int) -> int:
    """The body of a connect/weld's object (a body, or a site's body; -1 is the world)."""
    if obj < 0:
        return 0
    return int(mj.site_bodyid[obj]) if int(mj.eq_objtype[e]) == int(mujoco.mjtObj.mjOBJ_SITE) else obj


def _loop_joints(mj: mujoco.MjModel, tree: Tree, a: int, b: int) -> list[str]:
    """Names of the joints of the bodies on the tree path between ``a`` and ``b``."""
    def chain(body: int) -> list[int]:
        out = [body]
        while body:
            body = int(mj.body_parentid[body])
            out.append(body)
        return out

    up_a, up_b = chain(a), chain(b)
    common = next(x for x in up_a if x in up_b)
    path = up_a[:up_a.index(common)] + up_b[:up_b.index(common)]
    return [tree.joint_names[j] for body in sorted(path)
            for j in range(int(mj.body_jntadr[body]), int(mj.body_jntadr[body] + mj.body_jntnum[body]))]


def _joint_equality(mj: mujoco.MjModel, tree: Tree, e: int, one: int, two: int, named: str, label: str,
                    out: Equalities) -> None:
    c = np.array(mj.eq_data[e][:5], dtype=float)
    a = tree.joint_names[one]
    ref_a = float(mj.qpos0[mj.jnt_qposadr[one]])
    if two < 0:
        out.held[a] = ref_a + c[0]
        return
    b = tree.joint_names[two]
    if np.any(c[2:] != 0):
        raise InvalidModel(f"{named} couples joint '{a}' to joint '{b}' by a polynomial of degree "
                           f"{int(np.flatnonzero(c)[-1])} (polycoef {' '.join(f'{x:g}' for x in c)}): only linear "
                           "couplings (polycoef c0 c1 0 0 0) are modelled", file=label)
    for joint in (one, two):
        if int(mj.jnt_type[joint]) not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)):
            raise InvalidModel(f"{named}: joint '{tree.joint_names[joint]}' is not a hinge or slide joint",
                               file=label)
    ref_b = float(mj.qpos0[mj.jnt_qposadr[two]])
    if c[1] == 0:
        out.held[a] = ref_a + c[0]
        return
    out.couplings.append(MimicJoint(a, b, float(c[1]), float(c[0] + ref_a - c[1] * ref_b)))
