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
