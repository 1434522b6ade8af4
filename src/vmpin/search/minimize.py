"""Derivative-free minimizers over a box, for the searches of Property 1.

Both keep every point they evaluate inside ``[lo, hi]`` (joint limits), and both
count their evaluations, so the report can state the coverage of a search.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def compass_search(fun: Callable[[np.ndarray], float], x0: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                   step: np.ndarray, *, stop_below: float = -np.inf, min_step: float = 1e-10,
                   max_evaluations: int = 4000) -> tuple[np.ndarray, float, int]:
    """Minimize ``fun`` from ``x0`` by compass (pattern) search: try +-step along each
    coordinate, move to any improvement (and once more in the same direction), halve the
    steps when none improves; stop when the steps fall below ``min_step`` times the box,
    or the value below ``stop_below``, or after ``max_evaluations`` evaluations (never more).
    Returns (x, f(x), evaluations)."""
    x, fx = np.clip(np.asarray(x0, dtype=float), lo, hi), None
    fx = fun(x)
    step = np.asarray(step, dtype=float).copy()
    width = np.maximum(hi - lo, 1e-300)
    count = 1
    while count < max_evaluations and fx > stop_below and np.any(step > min_step * width):
        moved = False
        for k in range(len(x)):
            if step[k] <= min_step * width[k]:
                continue
            for sign in (1.0, -1.0):
                if count >= max_evaluations:
                    break
                y = x.copy()
                y[k] = np.clip(x[k] + sign * step[k], lo[k], hi[k])
                if y[k] == x[k]:
                    continue
                fy = fun(y)
                count += 1
                if fy < fx:
                    x, fx, moved = y, fy, True
                    z = x.copy()                                  # pattern move: once more
                    z[k] = np.clip(x[k] + sign * step[k], lo[k], hi[k])
                    fz = fun(z)
                    count += 1
                    if fz < fx:
                        x, fx = z, fz
                    break
        if not moved:
            step /= 2.0
    return x, float(fx), count


def golden_line(fun: Callable[[float], float], lo: float, hi: float, points: int = 25,
                iterations: int = 40) -> tuple[float, float, int]:
    """Minimize ``fun`` on ``[lo, hi]``: a grid of ``points``, then golden-section search in
    the bracket around the best grid point. Returns (t, f(t), evaluations)."""
    grid = np.linspace(lo, hi, points)
    vals = [fun(t) for t in grid]
    i = int(np.argmin(vals))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, points - 1)]
    c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    fc, fd = fun(c), fun(d)
    for _ in range(iterations):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - _GOLDEN * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + _GOLDEN * (b - a)
            fd = fun(d)
    t, best = (c, fc) if fc < fd else (d, fd)
    if vals[i] <= best:
        t, best = grid[i], vals[i]
    return float(t), float(best), points + 2 + iterations
