"""Spatial-algebra helpers, batched over links.

Twists and wrenches are ordered ``[linear; angular]`` (the paper's
``Ad_g = [[R, p^R], [0, R]]`` and Pinocchio's ``Motion``). Pinocchio offers
``pin.skew`` and ``Motion.action`` for one vector at a time; these helpers do
the same on stacks ``(..., 3)`` / ``(..., 6)`` so a whole robot is one numpy
call instead of a Python loop over ``data`` elements (~2 us each).
"""

from __future__ import annotations

import numpy as np

# Index pairs of the skew matrix hat(x): hat(x)[r, c] = sign * x[k].
_HAT = ((0, 1, 2, -1.0), (0, 2, 1, 1.0), (1, 0, 2, 1.0), (1, 2, 0, -1.0), (2, 0, 1, -1.0), (2, 1, 0, 1.0))


def hat(x: np.ndarray) -> np.ndarray:
    """``hat(x) @ y == cross(x, y)`` for a stack ``x`` of shape ``(..., 3)``."""
    x = np.asarray(x, dtype=float)
    out = np.zeros(x.shape + (3,))
    for r, c, k, s in _HAT:
        out[..., r, c] = s * x[..., k]
    return out


def motion_cross(nu: np.ndarray) -> np.ndarray:
    """``(nu x)``: ``[[hat(w), hat(v)], [0, hat(w)]]`` for ``nu = [v; w]``, shape ``(..., 6, 6)``."""
    nu = np.asarray(nu, dtype=float)
    out = np.zeros(nu.shape[:-1] + (6, 6))
    hw, hv = hat(nu[..., 3:]), hat(nu[..., :3])
    out[..., :3, :3] = hw
    out[..., :3, 3:] = hv
    out[..., 3:, 3:] = hw
    return out


def force_cross(nu: np.ndarray) -> np.ndarray:
    """``(nu x*) = -(nu x)^T``: ``[[hat(w), 0], [hat(v), hat(w)]]``, shape ``(..., 6, 6)``."""
    nu = np.asarray(nu, dtype=float)
    out = np.zeros(nu.shape[:-1] + (6, 6))
    hw, hv = hat(nu[..., 3:]), hat(nu[..., :3])
    out[..., :3, :3] = hw
    out[..., 3:, :3] = hv
    out[..., 3:, 3:] = hw
    return out


def momentum_skew(h: np.ndarray) -> np.ndarray:
    """The paper's ``W(h)`` (eq. 13) for momenta ``h = [p; l]``: ``[[0, hat(p)], [hat(p), hat(l)]]``.

    It is skew-symmetric and ``-W(h) nu == nu x* h`` (Featherstone's force cross
    product), so ``-W(I nu) nu`` is the gyroscopic bias of a rigid body.
    """
    h = np.asarray(h, dtype=float)
    out = np.zeros(h.shape[:-1] + (6, 6))
    hp = hat(h[..., :3])
    out[..., :3, 3:] = hp
    out[..., 3:, :3] = hp
    out[..., 3:, 3:] = hat(h[..., 3:])
    return out
