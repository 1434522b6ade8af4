"""Marine conventions: vmpin's frames and the NED/FRD ones of Fossen and SNAME.

vmpin (like Pinocchio, URDF and Gazebo) uses a world frame with z up and a vehicle body frame
with x forward, y left, z up (FLU); the body twist is ``nu = (u, v, w, p, q, r)``, linear then
angular, Pinocchio's order. Marine texts (Fossen 2021, SNAME 1950) use the world frame NED (x
north, y east, z down) and the body frame FRD (x forward, y right, z down). Both pairs differ by
a half turn about x, ``S = diag(1, -1, -1)``, so

    nu_FRD = T nu,   T = diag(1, -1, -1, 1, -1, -1),   T = T^-1 = T^T,

and a matrix acting on body twists maps as ``M_FRD = T M T`` (M, C, D), a generalized force as
``tau_FRD = T tau``. For a robot with joints, ``T`` is that block on the vehicle's 6 velocities
and the identity on the joints. The world position maps by ``S`` and the attitude
``R_NED/FRD = S R S`` (a rotation); the Euler angles (roll, pitch, yaw) are those of ``S R S``.

SNAME notation (:func:`sname`): ``M_A = -[[X_udot, X_vdot, ...], ...]`` (added mass, derivatives
of the force ``X Y Z K M N`` by the accelerations) and ``D = -[[X_u, X_v, ...], ...]`` (linear
damping), both in FRD: a positive added mass gives a negative ``X_udot``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .errors import InvalidOption, InvalidState
from .models.robot import Robot
from .state import as_vector

#: The half turn about x between FLU and FRD (and between z-up and NED world frames).
FLIP = np.diag([1.0, -1.0, -1.0])
#: Its action on a body twist or wrench (linear then angular).
TWIST_FLIP = np.diag([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
FORCES, VELOCITIES = "XYZKMN", "uvwpqr"


def flip(n: int) -> np.ndarray:
    """``T`` for ``n`` velocities: the 6-block on the vehicle's twist, the identity on the joints."""
    if n < 6:
        raise InvalidOption(f"marine conventions need a vehicle (6 velocities), got {n}")
    T = np.eye(n)
    T[:6, :6] = TWIST_FLIP
    return T


def matrix_to_marine(M: object) -> np.ndarray:
    """``T M T`` of a square matrix on vmpin's velocities (M, C, D, a 6 x 6 block)."""
    M = np.asarray(M, dtype=float)
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise InvalidState(f"a square matrix is needed, got shape {M.shape}", what="M", value=M.shape)
    T = flip(M.shape[0])
    return T @ M @ T


#: The map is its own inverse.
matrix_from_marine = matrix_to_marine


def vector_to_marine(x: object) -> np.ndarray:
    """``T x`` of a velocity, acceleration or generalized force (g, tau)."""
    x = np.asarray(x, dtype=float)
    return flip(x.shape[0]) @ x


vector_from_marine = vector_to_marine


def state_to_marine(robot: Robot, q: object, v: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(eta, nu, joints)`` of Pinocchio's ``(q, v)``: ``eta = (n, e, d, roll, pitch, yaw)`` in
    NED, ``nu = (u, v, w, p, q, r)`` in FRD, then the joint coordinates (unchanged)."""
    q = robot.state_space.check_q(q)
    v = robot.state_space.check_v(v)
    if not robot.has_free_flyer:
        raise InvalidOption(f"{robot.name}: marine conventions need a free-flyer vehicle")
    R = pin.Quaternion(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix()
    eta = np.concatenate([FLIP @ q[:3], pin.rpy.matrixToRpy(FLIP @ R @ FLIP)])
    return eta, TWIST_FLIP @ v[:6], q[7:].copy()


def state_from_marine(robot: Robot, eta: object, nu: object, joints: object = ()) -> tuple[np.ndarray, np.ndarray]:
    """Pinocchio's ``(q, v)`` of ``eta`` (NED), ``nu`` (FRD) and the joint coordinates."""
    if not robot.has_free_flyer:
        raise InvalidOption(f"{robot.name}: marine conventions need a free-flyer vehicle")
    eta, nu = as_vector(eta, 6, "eta"), as_vector(nu, 6, "nu")
    rest = np.asarray(joints, dtype=float).reshape(-1)
    if rest.size != robot.model.nq - 7:
        raise InvalidState(f"joints needs {robot.model.nq - 7} coordinates, got {rest.size}", what="joints",
                           value=rest.size)
    R = FLIP @ pin.rpy.rpyToMatrix(*eta[3:]) @ FLIP
    quat = pin.Quaternion(R).coeffs()                                  # x, y, z, w: Pinocchio's order
    q = np.concatenate([FLIP @ eta[:3], quat, rest])
    v = np.concatenate([TWIST_FLIP @ nu, np.zeros(robot.model.nv - 6)])
    return robot.state_space.check_q(q), v


def sname(M: object, kind: str = "added mass") -> dict[str, float]:
    """The SNAME names of a 6 x 6 block in FRD: ``kind="added mass"`` gives ``X_udot = -M[0, 0]``
    ..., ``"damping"`` gives ``X_u = -D[0, 0]`` ...; ``"rigid body"`` gives the entries as they
    are (``m``, ``m z_g``, ``I_x``, ... sit in them: Fossen eq. 3.44)."""
    M = np.asarray(M, dtype=float)
    if M.shape != (6, 6):
        raise InvalidState(f"a 6 x 6 block is needed, got shape {M.shape}", what="M", value=M.shape)
    if kind not in ("added mass", "damping", "rigid body"):
        raise InvalidOption(f"kind must be 'added mass', 'damping' or 'rigid body', got {kind!r}", option="kind")
    sign, dot = (-1.0, "dot") if kind == "added mass" else (-1.0, "") if kind == "damping" else (1.0, "")
    return {f"{FORCES[i]}_{VELOCITIES[j]}{dot}": sign * float(M[i, j]) for i in range(6) for j in range(6)}


def vehicle_matrices(robot: Robot) -> dict[str, np.ndarray]:
    """The vehicle's own 6 x 6 blocks in FRD, about its body origin: ``M_RB`` (its rigid body,
    the links lumped into it), ``M_A`` (added mass) and ``D`` (linear damping) of its link."""
    if not robot.has_free_flyer:
        raise InvalidOption(f"{robot.name}: marine conventions need a free-flyer vehicle")
    out = {"M_RB": matrix_to_marine(robot.model.inertias[1].matrix())}
    record = None
    if robot.hydrodynamics is not None:
        links = [f.name for f in robot.model.frames if f.type == pin.FrameType.BODY and f.parentJoint == 1]
        record = next((robot.hydrodynamics.links[name] for name in links if name in robot.hydrodynamics.links), None)
    out["M_A"] = matrix_to_marine(record.added_mass) if record is not None else np.zeros((6, 6))
    out["D"] = matrix_to_marine(record.linear_damping) if record is not None else np.zeros((6, 6))
    return out


def sname_text(robot: Robot, digits: int = 4) -> str:
    """The vehicle's M_RB, M_A and D in FRD with their nonzero SNAME coefficients, as text."""
    blocks = vehicle_matrices(robot)
    lines = [f"{robot.name}: vehicle matrices in FRD (x forward, y right, z down), about the body origin"]
    for key, kind in (("M_RB", "rigid body"), ("M_A", "added mass"), ("D", "damping")):
        lines.append(f"{key}:")
        lines += ["  " + " ".join(f"{x: .{digits}g}".rjust(digits + 7) for x in row) for row in blocks[key]]
        if key != "M_RB":
            named = {k: x for k, x in sname(blocks[key], kind).items() if x != 0.0}
            lines.append("  " + (", ".join(f"{k} = {x:.{digits}g}" for k, x in named.items()) or "(none)"))
    return "\n".join(lines)
