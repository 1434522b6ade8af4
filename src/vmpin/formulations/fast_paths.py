"""The shortest Python path from a formulation's M or C to one compiled kernel call.

At nv 12 Pinocchio's ``crba + computeCoriolisMatrix`` take ~4 us, and every Python step
between a formulation's ``inertia(q)`` and the kernel (a method call, an attribute read, a
branch on the route) is a percent or two of it: the methods of :class:`LinkKinematics`
(``links.py``) cost 0.3-0.4 us a call around the kernel (measured on falcon_bravo7_no_ee,
``docs/performance.md``). The closures here hold what a call needs (the kernel, its tables
``ints``/``buf``, the output's shape, Pinocchio's model and Data, the pass function) in cells,
and take the route's decisions once, when they are built:

- :func:`compiled`: one kernel call (its own forward kinematics and state check); ``None`` when
  the kernel refuses the input (another type than its one signature, or a bad state), and the
  caller's checked path then says what is wrong;
- :func:`pinocchio`: Pinocchio's pass on a new ``q`` object, then one kernel call that checks
  ``q`` and loads the pass (``kernels/links.py`` ``_given_state``); no pass when ``q`` is the
  object of the call before (the kernel compares the values); any other answer of the kernel
  (a pass needed, a renormalized ``q``, a refused state) goes to ``LinkKinematics._given_rest``,
  which finishes the call or raises ``vmpin.InvalidState``: never ``None``;
- :func:`numpy`: the numpy route's methods, for the same calls (``None`` for a velocity change,
  which only the compiled kernels take from a code).

Each path computes exactly what the method it stands for computes (the methods call these):
the same kernel calls, the same passes (counted in ``tests/test_kernels.py``), the same numbers.
``change`` is a velocity-change code (``kernels/velocity_change.CHANGES``; ``GIVEN`` when ``T``
is already in ``buf``), ``kind`` a link-sum kind (``kernels/layout.BODY``...).
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
import pinocchio as pin

from ..kernels.layout import HELD, PASSED
from ..kernels.velocity_change import NONE


class FastPaths(NamedTuple):
    """``inertia(q, change=NONE)`` -> M, ``sums(q, v, kind, change=NONE)`` -> the sums, and
    ``dynamics(q, v, kind, change=NONE)`` -> ``(M, sums)`` at one state in one call; each a new
    array, or ``None`` when refused (the caller's checks then say why)."""

    inertia: Callable
    sums: Callable
    dynamics: Callable


def compiled(kernels, ints: np.ndarray, buf: np.ndarray, square: tuple[int, int]) -> FastPaths:
    """The compiled route's paths: ``kernels.inertia_fk``, ``sums_fk``, ``dynamics_fk`` on the tables
    ``ints``, ``buf`` (``kernels/links.py``), outputs of shape ``square``."""
    inertia_fk, sums_fk, dynamics_fk, empty = kernels.inertia_fk, kernels.sums_fk, kernels.dynamics_fk, np.empty

    def inertia(q, change=NONE):
        out = empty(square)
        try:
            if inertia_fk(q, ints, buf, change, out) == 0:
                return out
        except TypeError:                   # not the kernel's one signature
            pass
        return None

    def sums(q, v, kind, change=NONE):
        out = empty(square)
        try:
            if sums_fk(q, v, ints, buf, kind, change, out) == 0:
                return out
        except TypeError:
            pass
        return None

    def dynamics(q, v, kind, change=NONE):
        M, out = empty(square), empty(square)
        try:
            if dynamics_fk(q, v, ints, buf, kind, change, M, out) == 0:
                return M, out
        except TypeError:
            pass
        return None

    return FastPaths(inertia, sums, dynamics)


def pinocchio(entry_points, model: pin.Model, data: pin.Data, ints: np.ndarray, buf: np.ndarray,
              square: tuple[int, int], last_q: list, rest: Callable, *, in_place: bool,
              dj_from_pinocchio: bool, placements_only: bool = False) -> FastPaths:
    """The Pinocchio-kinematics route's paths: ``entry_points`` (``inertia_given``, ``sums_given``,
    ``dynamics_given``) after ``pin.computeJointJacobians`` on ``data`` (``...TimeVariation`` when
    ``dj_from_pinocchio``: that dJ depends on v, so its tables are never held). ``last_q[0]`` is the
    q object of the last call (shared with ``LinkKinematics``); ``rest(status, call, q, v)`` finishes
    a call whose first try did not end in 0. Without ``in_place`` (the placements are a copy that
    ``LinkKinematics`` refreshes) every call goes to ``rest``. With ``placements_only`` (every joint's
    motion subspace constant: ``layout.J_FROM_SUBSPACES``) the pass is ``pin.forwardKinematics`` and
    the kernel forms J itself (at nv 12 0.27 us against 0.46 us for ``computeJointJacobians``, measured);
    ``rest``'s passes may still be ``computeJointJacobians``, which computes the placements too."""
    inertia_given, sums_given, dynamics_given = entry_points
    jacobians = pin.forwardKinematics if placements_only else pin.computeJointJacobians
    jacobians_and_rates, empty = pin.computeJointJacobiansTimeVariation, np.empty

    # The rest of a call (``rest``) is in functions of its own: a lambda in the call's body would make
    # its variables closure cells, allocated on every call (~0.03 us each, measured).
    def rest_of_inertia(status, q, change, out):
        rest(status, lambda q, v, mode: inertia_given(q, ints, buf, change, mode, out), q, None)
        return out

    def rest_of_sums(status, q, v, kind, change, out):
        rest(status, lambda q, v, mode: sums_given(q, v, ints, buf, kind, change, mode, out), q, v)
        return out

    def rest_of_dynamics(status, q, v, kind, change, M, out):
        rest(status, lambda q, v, mode: dynamics_given(q, v, ints, buf, kind, change, mode, M, out), q, v)
        return M, out

    def inertia(q, change=NONE):
        out = empty(square)
        status = -1
        if in_place:
            try:                            # a new q: the pass, then one kernel call
                if q is last_q[0]:
                    status = inertia_given(q, ints, buf, change, HELD, out)
                else:
                    jacobians(model, data, q)
                    status = inertia_given(q, ints, buf, change, PASSED, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return out
        return rest_of_inertia(status, q, change, out)

    def sums(q, v, kind, change=NONE):
        out = empty(square)
        status = -1
        if in_place:
            try:                            # as inertia; a Pinocchio dJ (it depends on v) is never held
                if q is last_q[0] and not dj_from_pinocchio:
                    status = sums_given(q, v, ints, buf, kind, change, HELD, out)
                else:
                    if dj_from_pinocchio:
                        jacobians_and_rates(model, data, q, v)
                    else:
                        jacobians(model, data, q)
                    status = sums_given(q, v, ints, buf, kind, change, PASSED, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return out
        return rest_of_sums(status, q, v, kind, change, out)

    def dynamics(q, v, kind, change=NONE):
        M, out = empty(square), empty(square)
        status = -1
        if in_place:
            try:                            # as sums
                if q is last_q[0] and not dj_from_pinocchio:
                    status = dynamics_given(q, v, ints, buf, kind, change, HELD, M, out)
                else:
                    if dj_from_pinocchio:
                        jacobians_and_rates(model, data, q, v)
                    else:
                        jacobians(model, data, q)
                    status = dynamics_given(q, v, ints, buf, kind, change, PASSED, M, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return M, out
        return rest_of_dynamics(status, q, v, kind, change, M, out)

    return FastPaths(inertia, sums, dynamics)


def numpy(kinematics) -> FastPaths:
    """The numpy route's paths: ``kinematics``' own methods (no velocity-change code: ``None``)."""

    def inertia(q, change=NONE):
        return kinematics.inertia(q) if change == NONE else None

    def sums(q, v, kind, change=NONE):
        return kinematics.sums(q, v, kind) if change == NONE else None

    def dynamics(q, v, kind, change=NONE):
        return kinematics.inertia_and_sums(q, v, kind) if change == NONE else None

    return FastPaths(inertia, sums, dynamics)
