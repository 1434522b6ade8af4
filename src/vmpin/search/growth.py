"""Growth of M along the unbounded coordinates (vehicle position, limitless translations).

Along a translation the rigid-body kinematics are affine in the distance, so the
entries of M are polynomials of degree at most 2 in it: M is either constant along
the coordinate or unbounded. The test walks ``L * 10^k`` for ``k = 0 .. 8`` (L the
robot's own length, so metres and millimetres walk the same physical distances, and
up to 1e8 L so that even a link 1e-14 times lighter than the vehicle dominates at the
far end) and fits the exponent of sigma_max (and of sigma_min, where it is above
round-off) against the distance over the last two decades: beyond
``GROWTH_EXPONENT`` (or below its negative) the coordinate is unbounded.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: Fitted exponent of sigma_max (or minus that of sigma_min) along a translation above
#: which M is unbounded there: M is a polynomial of degree <= 2 in a translation, so its
#: exponent tends to 0 (constant) or to 1-2 (unbounded) once the distance is large.
GROWTH_EXPONENT = 0.5

DECADES = tuple(range(9))           #: distances L * 10^k
_FIT = 3                            #: points of the fit: the last two decades


def growth(f, q0: np.ndarray, unbounded: dict[int, str], length: float, extremes_of,
           room: dict[int, tuple[float, float]] | None = None) -> dict[str, Any]:
    """For each unbounded coordinate k of ``f``, sigma_min and sigma_max at ``L * 10^j`` from
    ``q0`` and their fitted exponents. ``room[k] = (down, up)``: how far the coordinate may
    move each way before a joint limit (default: without end); the walk takes the longer."""
    out = {}
    for k, name in unbounded.items():
        e = np.zeros(f.nv)
        e[k] = 1.0
        down, up = (room or {}).get(k, (np.inf, np.inf))
        sign, far = (1.0, up) if up >= down else (-1.0, down)
        distances = [length * 10.0 ** d for d in DECADES if length * 10.0 ** d <= far] or [far]
        points = [f.integrate(q0, e, sign * s) for s in distances]
        lam = np.array([extremes_of(q)[:2] for q in points], dtype=float)
        exp_max = _slope(distances, lam[:, 1])
        reliable = lam[:, 0] > 1e3 * np.finfo(float).eps * lam[:, 1]
        exp_min = _slope([s for s, r in zip(distances, reliable) if r], lam[reliable, 0])
        finite = bool(np.all(np.isfinite(lam)))
        grows = (not finite) or exp_max > GROWTH_EXPONENT or exp_min < -GROWTH_EXPONENT
        out[name] = {"coordinate": int(k), "distances": [float(sign * s) for s in distances],
                     "length_scale": float(length), "lambda_min": lam[:, 0].tolist(),
                     "lambda_max": lam[:, 1].tolist(), "sigma_max_exponent": exp_max,
                     "sigma_min_exponent": exp_min, "unbounded": bool(grows),
                     "argmin_q": np.asarray(points[int(np.nanargmin(lam[:, 0]))]).tolist() if finite else [],
                     "argmax_q": np.asarray(points[int(np.nanargmax(lam[:, 1]))]).tolist() if finite else []}
    return out


def _slope(distances: list[float], values: np.ndarray) -> float:
    """Least-squares exponent of ``values`` against ``distances`` over the last ``_FIT`` points
    (0 when fewer than two positive points: nothing to fit)."""
    x, y = np.asarray(distances[-_FIT:], dtype=float), np.asarray(values[-_FIT:], dtype=float)
    keep = (x > 0) & (y > 0) & np.isfinite(y)
    if keep.sum() < 2:
        return 0.0
    lx, ly = np.log(x[keep]), np.log(y[keep])
    return float(np.polyfit(lx, ly, 1)[0]) if np.ptp(lx) > 0 else 0.0
