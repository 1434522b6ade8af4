"""Spatial-algebra helpers, batched over links.

Twists and wrenches are ordered ``[linear; angular]`` (the paper's
``Ad_g = [[R, p^R], [0, R]]`` and Pinocchio's ``Motion``). Pinocchio offers
``pin.skew`` and ``Motion.action`` for one vector at a time; these helpers do
the same on stacks ``(..., 3)`` / ``(..., 6)`` so a whole robot is one numpy
call instead of a Python loop over ``data`` elements (~2 us each).

Every operator here is linear in its argument, so each is one matrix product
with a constant 0/+-1 map (``x @ MAP``, then a reshape): one numpy call for a
whole stack. Each output entry is a single +-x_k (the other terms are exact
zeros), so the results are exact, and ``hat(x)``, ``momentum_skew(h)`` are
exactly skew-symmetric.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

# Index pairs of the skew matrix hat(x): hat(x)[r, c] = sign * x[k].
_HAT = ((0, 1, 2, -1.0), (0, 2, 1, 1.0), (1, 0, 2, 1.0), (1, 2, 0, -1.0), (2, 0, 1, -1.0), (2, 1, 0, 1.0))


def _hat_map() -> np.ndarray:
    """(3, 9): ``hat(x).ravel() == x @ map``."""
    out = np.zeros((3, 3, 3))
    for r, c, k, s in _HAT:
        out[k, r, c] = s
    return out.reshape(3, 9)


def _block_map(blocks: dict[tuple[int, int], tuple[int, float]]) -> np.ndarray:
    """(6, 36) map of a 6x6 operator made of hat blocks: ``{(row_block, col_block): (arg_offset, sign)}``."""
    hat3 = _hat_map().reshape(3, 3, 3)
    out = np.zeros((6, 6, 6))
    for (rb, cb), (offset, sign) in blocks.items():
        out[offset:offset + 3, 3 * rb:3 * rb + 3, 3 * cb:3 * cb + 3] = sign * hat3
    return out.reshape(6, 36)


HAT_MAP = _hat_map()
#: ``(nu x).ravel() == nu @ MOTION_CROSS_MAP``: ``[[hat(w), hat(v)], [0, hat(w)]]`` for ``nu = [v; w]``.
MOTION_CROSS_MAP = _block_map({(0, 0): (3, 1.0), (0, 1): (0, 1.0), (1, 1): (3, 1.0)})
#: ``(nu x*).ravel() == nu @ FORCE_CROSS_MAP``: ``[[hat(w), 0], [hat(v), hat(w)]]``.
FORCE_CROSS_MAP = _block_map({(0, 0): (3, 1.0), (1, 0): (0, 1.0), (1, 1): (3, 1.0)})
#: ``W(h).ravel() == h @ MOMENTUM_SKEW_MAP``: ``[[0, hat(p)], [hat(p), hat(l)]]`` for ``h = [p; l]``.
MOMENTUM_SKEW_MAP = _block_map({(0, 1): (0, 1.0), (1, 0): (0, 1.0), (1, 1): (3, 1.0)})
for _m in (HAT_MAP, MOTION_CROSS_MAP, FORCE_CROSS_MAP, MOMENTUM_SKEW_MAP):
    _m.flags.writeable = False


def _apply(x: np.ndarray, op: np.ndarray, n: int) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return (x @ op).reshape(x.shape[:-1] + (n, n))


def hat(x: np.ndarray) -> np.ndarray:
    """``hat(x) @ y == cross(x, y)`` for a stack ``x`` of shape ``(..., 3)``."""
    return _apply(x, HAT_MAP, 3)


def motion_cross(nu: np.ndarray) -> np.ndarray:
    """``(nu x)``: ``[[hat(w), hat(v)], [0, hat(w)]]`` for ``nu = [v; w]``, shape ``(..., 6, 6)``."""
    return _apply(nu, MOTION_CROSS_MAP, 6)


def force_cross(nu: np.ndarray) -> np.ndarray:
    """``(nu x*) = -(nu x)^T``: ``[[hat(w), 0], [hat(v), hat(w)]]``, shape ``(..., 6, 6)``."""
    return _apply(nu, FORCE_CROSS_MAP, 6)


def momentum_skew(h: np.ndarray) -> np.ndarray:
    """The paper's ``W(h)`` (eq. 13) for momenta ``h = [p; l]``: ``[[0, hat(p)], [hat(p), hat(l)]]``.

    It is skew-symmetric and ``-W(h) nu == nu x* h`` (Featherstone's force cross
    product), so ``-W(I nu) nu`` is the gyroscopic bias of a rigid body.
    """
    return _apply(h, MOMENTUM_SKEW_MAP, 6)


def quaternion_rotations(quaternions: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4) in Pinocchio's order ``x y z w``
    (Eigen's ``toRotationMatrix``, for stacks)."""
    x, y, z, w = np.moveaxis(np.asarray(quaternions, dtype=float), -1, 0)
    return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                     np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                     np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)


def rpy_rotations(rpy: np.ndarray) -> np.ndarray:
    """``Rz(yaw) Ry(pitch) Rx(roll)`` (..., 3, 3) of ZYX Euler angles (..., 3) (``pin.rpy.rpyToMatrix``)."""
    r, p, y = np.moveaxis(np.asarray(rpy, dtype=float), -1, 0)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.stack([np.stack([cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr], -1),
                     np.stack([sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], -1),
                     np.stack([-sp, cp * sr, cp * cr], -1)], -2)


def rotation_rpy(R: np.ndarray) -> np.ndarray:
    """ZYX Euler angles (n, 3) of rotations (n, 3, 3), as ``pin.rpy.matrixToRpy`` gives them: away from
    pitch = +-pi/2 in closed form, within 1e-3 of it by Pinocchio's own function (its branch there)."""
    R = np.asarray(R, dtype=float)
    m = np.hypot(R[:, 2, 1], R[:, 2, 2])
    out = np.stack([np.arctan2(R[:, 2, 1], R[:, 2, 2]), np.arctan2(-R[:, 2, 0], m),
                    np.arctan2(R[:, 1, 0], R[:, 0, 0])], axis=1)
    for k in np.flatnonzero(np.abs(np.abs(out[:, 1]) - np.pi / 2) < 1e-3):
        out[k] = pin.rpy.matrixToRpy(R[k])
    return out
