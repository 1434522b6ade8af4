"""Peers timed by ``vmpin bench`` on the same URDF and states (extra ``bench``).

- adam-robotics (numpy back end): ``mass_matrix``, ``coriolis_term`` (``C v`` only:
  adam has no Coriolis matrix, math.md);
- iDynTree: ``getFreeFloatingMassMatrix``, ``getCoriolisAndMassMatrices`` (C, M and Mdot
  in one call; its C and Mdot are wrong in the base rows, math.md: timed, not trusted);
- MuJoCo: ``mj_fullM`` after ``mj_kinematics``, ``mj_comPos`` and ``mj_makeM`` (no
  Coriolis matrix: ``qfrc_bias`` after ``mj_rne`` is timed as its ``C v``).

Every per-call time includes setting the peer's state, as vmpin's include checking
it. Visual, collision, transmission and gazebo elements are stripped from the URDF
first: they play no part in M or C, and mesh paths are the usual reason a peer
refuses a file; adam also gets the default ``<origin/>`` where a joint omits it.
Pinocchio's M includes the SRDF rotor inertias (armature, talos 0.1); the peers' do not. A peer
that is not installed gives rows with status ``missing``; one that refuses the
model gives ``error`` with its message.
"""

from __future__ import annotations

import importlib.util
import math
import re
from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin

from .robot import Robot

#: Peer -> (module to import, pip package of the ``bench`` extra)
PEERS = {"adam": ("adam.numpy", "adam-robotics"), "idyntree": ("idyntree.bindings", "idyntree"),
         "mujoco": ("mujoco", "mujoco")}


def available(peer: str) -> bool:
    module = PEERS[peer][0]
    try:
        return importlib.util.find_spec(module.split(".")[0]) is not None and \
            importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def bench_peers(robot: Robot, pstates, repeat: int, base: dict[str, float]) -> list:
    """Rows for every peer (timed, missing or error)."""
    from .bench import _absent, _result, time_calls

    rows = []
    for peer, build in (("adam", _adam), ("idyntree", _idyntree), ("mujoco", _mujoco)):
        if not available(peer):
            note = f"not installed (pip install {PEERS[peer][1]})"
            rows += [_absent(peer, q, "missing", note) for q in ("inertia", "coriolis")]
            continue
        try:
            calls = build(robot, pstates)
        except Exception as exc:  # noqa: BLE001 - a peer refusing a model is a result, not a crash
            msg = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else type(exc).__name__
            rows += [_absent(peer, q, "error", msg) for q in ("inertia", "coriolis")]
            continue
        for quantity, (fn, states, note) in calls.items():
            try:
                ns = time_calls(fn, states, repeat)
            except Exception as exc:  # noqa: BLE001
                rows.append(_absent(peer, quantity, "error", f"{type(exc).__name__}: {exc}"[:200]))
                continue
            rows.append(_result(peer, quantity, ns, base["crba" if quantity == "inertia" else "coriolis"], note))
    return rows


# --- shared state conversion ---------------------------------------------------------------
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


def _mixed_states(robot: Robot, pstates):
    """Per state: base pose (4x4), joint angles, mixed base velocity (world), joint rates."""
    _, angles = joint_coordinates(robot)
    out = []
    for q, v in pstates:
        H = pin.XYZQUATToSE3(q[:7]).homogeneous
        R = H[:3, :3]
        out.append((H, angles(q), np.concatenate([R @ v[:3], R @ v[3:6]]), v[6:].copy()))
    return out


# --- the peers --------------------------------------------------------------------------------
def _with_default_origins(text: str) -> str:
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


def _adam(robot: Robot, pstates):
    from adam.numpy import KinDynComputations

    names, _ = joint_coordinates(robot)
    try:                                    # urdf_parser_py prints every tag it does not know
        from urdf_parser_py.xml_reflection import core
        quiet, core.on_error = core.on_error, (lambda message: None)
    except ImportError:
        core = None
    try:
        kd = KinDynComputations(_with_default_origins(urdf_text(robot)), names, root_link=robot.links[0])
    finally:
        if core is not None:
            core.on_error = quiet
    states = _mixed_states(robot, pstates)
    return {"inertia": (lambda s: kd.mass_matrix(s[0], s[1]), states, "adam numpy mass_matrix"),
            "coriolis": (lambda s: kd.coriolis_term(s[0], s[1], s[2], s[3]), states,
                         "adam numpy coriolis_term (C v only, no matrix)")}


def _idyntree(robot: Robot, pstates):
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

    states = _mixed_states(robot, pstates)
    set_state(states[0])
    return {"inertia": (inertia, states, "iDynTree getFreeFloatingMassMatrix (setRobotState included)"),
            "coriolis": (coriolis, states, "iDynTree getCoriolisAndMassMatrices (C, M, Mdot; setRobotState included)")}


def _mujoco(robot: Robot, pstates):
    import mujoco

    spec = mujoco.MjSpec.from_string(urdf_text(robot))
    root = spec.worldbody.first_body()
    root.add_freejoint()
    m = spec.compile()
    d = mujoco.MjData(m)
    if m.nv != robot.nv:
        raise ValueError(f"MuJoCo's model has nv {m.nv}, Pinocchio's {robot.nv}")
    names, angles = joint_coordinates(robot)
    qadr = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names], dtype=int)
    dadr = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names], dtype=int)
    make_m = getattr(mujoco, "mj_makeM", None) or mujoco.mj_crb
    full = np.zeros((m.nv, m.nv))
    # mj_fullM(m, dst, qM) before MuJoCo 3.4; mj_fullM(m, d, dst) since
    new_api = hasattr(d, "M") and not hasattr(d, "qM")
    fullM = (lambda: mujoco.mj_fullM(m, d, full)) if new_api else (lambda: mujoco.mj_fullM(m, full, d.qM))
    states = []
    for q, v in pstates:
        qpos, qvel = np.zeros(m.nq), np.zeros(m.nv)
        qpos[:3], qpos[3:7] = q[:3], [q[6], q[3], q[4], q[5]]       # MuJoCo quaternion is w x y z
        qpos[qadr] = angles(q)
        R = pin.Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix()
        qvel[:3], qvel[3:6] = R @ v[:3], v[3:6]                       # world linear, body angular
        qvel[dadr] = v[6:]
        states.append((qpos, qvel))

    def inertia(s):
        d.qpos[:] = s[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        make_m(m, d)
        fullM()
        return full

    def bias(s):
        d.qpos[:] = s[0]
        d.qvel[:] = s[1]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        mujoco.mj_rne(m, d, 0, d.qfrc_bias)
        return d.qfrc_bias

    return {"inertia": (inertia, states, "MuJoCo mj_kinematics + mj_comPos + mj_makeM + mj_fullM"),
            "coriolis": (bias, states, "MuJoCo mj_rne bias C v + gravity (no Coriolis matrix)")}


def installed(peers: Sequence[str] = tuple(PEERS)) -> dict[str, bool]:
    return {p: available(p) for p in peers}
