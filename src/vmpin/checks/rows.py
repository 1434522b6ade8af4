"""How a row of an equation is judged when its coordinate moves no inertia.

Both residual checks judge row by row against the row's own terms (consistency per equation,
skew on the Jacobi-scaled matrices), so that a light link's rows count as much as the heavy
vehicle's. A row whose coordinate moves no inertia at all (``M_kk`` at or below its floor,
:func:`vmpin.structure.diagonal_floors`: a point mass on the joint's axis, a massless leaf) is
the equation ``0 = 0``: its terms are round-off themselves, and dividing by them reads that
round-off as an error of order one (issue 25: an arm of point masses, whose wrist turns a point
on its axis, failed both checks on Pinocchio's own ``C`` at 1e-16 of the other rows). Such a row
is judged against the largest terms of the other rows, in the Jacobi scaling (where the rows are
comparable: ``D^-1/2`` makes every equation one of unit kinetic energy), as an exact zero is:
a wrong entry there is still of the order of the others and fails.
"""

from __future__ import annotations

import numpy as np

from ..structure import added_mass_of, diagonal_floors


def judged_rows(residual: np.ndarray, terms: np.ndarray, empty: np.ndarray, s: np.ndarray | None = None) -> np.ndarray:
    """``|residual_k| / terms_k`` per row (0 where both vanish, inf where only the terms do); a row
    marked ``empty`` (no inertia) adds the largest scaled terms of the others to its own. ``s``: the
    rows' Jacobi scaling when ``residual`` and ``terms`` are not scaled yet (consistency)."""
    r, t = np.abs(residual), np.asarray(terms, dtype=float)
    if s is not None:
        r, t = r * s, t * s
    if np.any(empty) and not np.all(empty):
        t = np.where(empty, t + np.max(t[~empty]), t)
    with np.errstate(divide="ignore", invalid="ignore"):
        e = r / t
    return np.where(r == 0, 0.0, np.where(t > 0, e, np.inf))


def scaling(M: np.ndarray, floors: np.ndarray | float = 0.0) -> np.ndarray:
    """``D^-1/2`` as a vector; a coordinate without inertia (``M_kk <= floors_k``) is judged in the
    units of the heaviest one.

    Why a floor and not only ``M_kk <= 0``: a DoF that moves no inertia (``structure.py``: a link
    without inertia about its joint's axis) has ``M_kk = 0`` exactly in Pinocchio's local-frame
    CRBA, but any sum taken in another frame (the compiled link sums: rotated inertias and
    Jacobian columns) leaves ``|M_kk| ~ eps`` times the link's inertia, of either sign; divided by
    its square root, column k of every other row would be weighted ~1e8 times the others and
    round-off there read as a failure. The floors (:func:`vmpin.structure.diagonal_floors`, 64
    eps times the mass the DoF moves, times ``L^2`` for a rotation) are the ones the structural
    and rank checks use to call a DoF massless. This is sound: row k's own weight cancels in its
    ratio ``s_k`` (numerator and denominator both carry ``D_kk^-1/2``), and column k of the other
    rows is judged in the units of the heaviest coordinate, as it is for an exact zero; a
    coordinate whose ``M_kk`` exceeds its floor (any real inertia, however light relative to the
    vehicle: the floor is relative to its own subtree) keeps its own units."""
    d = np.diagonal(M).copy()
    d[~(d > floors)] = max(float(d.max(initial=0.0)), 1e-300)
    return 1.0 / np.sqrt(d)


def row_floors(f, run) -> np.ndarray | float:
    """:func:`vmpin.structure.diagonal_floors` in ``f``'s velocity coordinates when they are
    Pinocchio's joint columns (a velocity change only mixes the six base columns, whose floors are
    the whole robot's mass: round-off of zero in any of them), or their reduction ``G`` (mimic);
    else 0 (exact zeros only)."""
    robot = getattr(run, "robot", None)
    model = getattr(robot, "model", None)
    nv = getattr(f, "nv", None)
    if model is None or nv is None:
        return 0.0
    floors = diagonal_floors(model, run.box.length, added_mass_of(robot))
    if nv == model.nv:
        return floors
    red = getattr(run.box, "reduction", None)
    G = None if red is None else getattr(red, "G", None)
    return np.square(G).T @ floors if G is not None and G.shape == (model.nv, nv) else 0.0
