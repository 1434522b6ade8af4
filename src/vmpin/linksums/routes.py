"""The route choice, made here once per model, and each route's shortest Python path from a
formulation's M or C to the code that computes it.

:func:`choose` picks the route (``"compiled"``, ``"pinocchio"``, ``"numpy"``); :func:`build` makes
its :class:`FastPaths`, which :class:`~vmpin.linksums.LinkKinematics` (``engine.py``) calls for
every quantity: no method there branches on the route again.

At nv 12 Pinocchio's ``crba + computeCoriolisMatrix`` take ~4 us, and every Python step
between a formulation's ``inertia(q)`` and the kernel (a method call, an attribute read, a
branch on the route) is a percent or two of it: the methods of ``LinkKinematics`` cost
0.3-0.4 us a call around the kernel (measured on falcon_bravo7_no_ee, ``docs/performance.md``).
The closures here hold what a call needs (the kernel, its tables ``ints``/``buf``, the output's
shape, Pinocchio's model and Data, the pass function) in cells, and take the route's decisions
once, when they are built:

- :func:`compiled`: one kernel call (its own forward kinematics and state check); a refused
  input (another type than the kernel's one signature, or a bad state) is checked by the
  state space, which says what is wrong, and then computed as the kernel takes it; ``None``
  only for a velocity change computed in the kernel (``MIXED``...: that ``q`` is the
  formulation's, whose own checks then say what is wrong);
- :func:`pinocchio`: Pinocchio's pass on a new ``q`` object, then one kernel call that checks
  ``q`` and loads the pass (``entry_points._given_state``); no pass when ``q`` is the object of
  the call before (the kernel compares the values); any other answer of the kernel (a pass
  needed, a renormalized ``q``, a refused state) goes to ``LinkKinematics._given_rest``, which
  finishes the call or raises ``vmpin.InvalidState``;
- :func:`numpy`: the numpy twin (``LinkKinematics._numpy_*``) on the same tables.

Only the compiled route computes a velocity change from a code (:attr:`FastPaths.computes_changes`);
the others return ``None`` for one. ``change`` is a velocity-change code
(``kernels/velocity_change.CHANGES``; ``GIVEN`` when ``T`` is already in ``buf``), ``kind`` a
link-sum kind (``layout.BODY``...).
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
import pinocchio as pin

from .. import kernels
from ..kernels.velocity_change import GIVEN, NONE
from .layout import COMPILED_KINEMATICS, HELD, PASSED

ROUTES = ("auto", "compiled", "pinocchio", "numpy")


def choose(route: str, unknown: set[str]) -> str:
    """The route taken for ``route`` (``"auto"`` or forced), given the names of the joint types the
    compiled kinematics do not know (``unknown``, empty when it knows them all): ``"auto"`` is
    compiled when numba is there and every joint is known, else ``"pinocchio"``; ``"numpy"``
    without numba."""
    if route not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, got {route!r}")
    if route == "auto":
        return ("pinocchio" if unknown else "compiled") if kernels.ENABLED else "numpy"
    if route in ("compiled", "pinocchio") and not kernels.ENABLED:
        raise ValueError(f"route {route!r} needs numba (VMPIN_NO_NUMBA is set, or numba is missing)")
    if route == "compiled" and unknown:
        raise ValueError("route 'compiled' needs joints the kernel knows; this model has " + ", ".join(sorted(unknown)))
    return route


class FastPaths(NamedTuple):
    """``inertia(q, change=NONE)`` -> M, ``sums(q, v, kind, change=NONE)`` -> the sums, and
    ``dynamics(q, v, kind, change=NONE)`` -> ``(M, sums)`` at one state in one call; each a new
    array, or ``None`` for a velocity change the route does not compute (module docstring).
    The route computes the entries of the tuple in this order (``body.py`` unpacks the first three)."""

    inertia: Callable
    sums: Callable
    dynamics: Callable
    #: ``inertia_batch(Q, change=NONE)`` -> (k, nv, nv) M at the rows of ``Q`` in one compiled call, and
    #: ``sums_batch(Q, V, kind, change=NONE)`` the sums; ``None`` when the route has no such call or a
    #: row is refused (the caller then takes one state at a time, whose checks say why)
    inertia_batch: Callable
    sums_batch: Callable
    #: whether ``change`` may be a code the kernel computes (``MIXED``, ``INERTIAL``, ``EULER_ZYX``)
    computes_changes: bool = False
    #: ``inertia_difference_batch(QA, QB, denominators, change=NONE)`` -> ``(M(QA) - M(QB)) / denominators``
    #: (k, nv, nv) in one compiled call, or ``None`` as the others
    inertia_difference_batch: Callable | None = None


def build(kinematics) -> FastPaths:
    """The :class:`FastPaths` of ``kinematics`` (a ``LinkKinematics``) on its route."""
    if kinematics.route == "numpy":
        return numpy(kinematics)
    from . import entry_points

    if kinematics.route == "compiled":
        return compiled(entry_points, kinematics._ints, kinematics._buf, kinematics._square, kinematics._checked)
    binding = kinematics.pinocchio
    return pinocchio(entry_points, binding.model, binding.data, kinematics._ints, kinematics._buf,
                     kinematics._square, kinematics._last_q, kinematics._given_rest, in_place=binding.bulk,
                     dj_from_pinocchio=kinematics.dj_from_pinocchio, placements_only=kinematics.j_from_subspaces)


def compiled(kernels, ints: np.ndarray, buf: np.ndarray, square: tuple[int, int], checked: Callable) -> FastPaths:
    """The compiled route's paths: ``kernels.inertia``, ``sums``, ``inertia_and_sums``
    (``entry_points.py``) on the tables ``ints``, ``buf``, outputs of shape ``square``.
    ``checked(q, v)`` is the state check (``v`` None for M alone) that raises what is wrong and
    returns the checked vectors as the kernel takes them."""
    inertia_kernel, sums_kernel, both_kernel, empty = kernels.inertia, kernels.sums, kernels.inertia_and_sums, np.empty
    mode = COMPILED_KINEMATICS

    # The checked rest of a refused call is in functions of its own (no closure cells in the hot
    # functions: pinocchio() below); None for a computed velocity change (its q is the formulation's).
    def run_inertia(q, v, kind, change):
        out = empty(square)
        return out if inertia_kernel(q, ints, buf, change, mode, out) == 0 else None

    def run_sums(q, v, kind, change):
        out = empty(square)
        return out if sums_kernel(q, v, ints, buf, kind, change, mode, out) == 0 else None

    def run_both(q, v, kind, change):
        M, out = empty(square), empty(square)
        return (M, out) if both_kernel(q, v, ints, buf, kind, change, mode, M, out) == 0 else None

    def checked_rest(run, q, v, kind, change):
        if change > GIVEN:
            return None
        q, v = checked(q, v)
        result = run(q, v, kind, change)
        if result is None:
            raise AssertionError("a checked state was refused by the link kernel")
        return result

    def inertia(q, change=NONE):
        out = empty(square)
        try:
            if inertia_kernel(q, ints, buf, change, mode, out) == 0:
                return out
        except TypeError:                   # not the kernel's one signature
            pass
        return checked_rest(run_inertia, q, None, 0, change)

    def sums(q, v, kind, change=NONE):
        out = empty(square)
        try:
            if sums_kernel(q, v, ints, buf, kind, change, mode, out) == 0:
                return out
        except TypeError:
            pass
        return checked_rest(run_sums, q, v, kind, change)

    def dynamics(q, v, kind, change=NONE):
        M, out = empty(square), empty(square)
        try:
            if both_kernel(q, v, ints, buf, kind, change, mode, M, out) == 0:
                return M, out
        except TypeError:
            pass
        return checked_rest(run_both, q, v, kind, change)

    inertia_stack_kernel, sums_stack_kernel = kernels.inertia_batch, kernels.sums_batch

    def inertia_batch(Q, change=NONE):
        out = empty((len(Q),) + square)
        return out if inertia_stack_kernel(Q, ints, buf, change, out) == -1 else None

    def sums_batch(Q, V, kind, change=NONE):
        out = empty((len(Q),) + square)
        return out if sums_stack_kernel(Q, V, ints, buf, kind, change, out) == -1 else None

    difference_kernel = kernels.inertia_difference_batch

    def inertia_difference_batch(QA, QB, denominators, change=NONE):
        out = empty((len(QA),) + square)
        return out if difference_kernel(QA, QB, ints, buf, change, denominators, out) == -1 else None

    return FastPaths(inertia, sums, dynamics, inertia_batch, sums_batch, True, inertia_difference_batch)


def pinocchio(kernels, model: pin.Model, data: pin.Data, ints: np.ndarray, buf: np.ndarray,
              square: tuple[int, int], last_q: list, rest: Callable, *, in_place: bool,
              dj_from_pinocchio: bool, placements_only: bool = False) -> FastPaths:
    """The Pinocchio-kinematics route's paths: the same kernels (``entry_points.py``) after
    ``pin.computeJointJacobians`` on ``data`` (``...TimeVariation`` when ``dj_from_pinocchio``: that dJ
    depends on v, so its tables are never held). ``last_q[0]`` is the q object of the last call
    (shared with ``LinkKinematics``); ``rest(status, call, q, v)`` finishes a call whose first try did
    not end in 0. Without ``in_place`` (the placements are a copy that ``LinkKinematics`` refreshes)
    every call goes to ``rest``. With ``placements_only`` (every joint's motion subspace constant:
    ``layout.J_FROM_SUBSPACES``) the pass is ``pin.forwardKinematics`` and the kernel forms J itself
    (at nv 12 0.27 us against 0.46 us for ``computeJointJacobians``, measured); ``rest``'s passes may
    still be ``computeJointJacobians``, which computes the placements too."""
    inertia_kernel, sums_kernel, both_kernel = kernels.inertia, kernels.sums, kernels.inertia_and_sums
    jacobians = pin.forwardKinematics if placements_only else pin.computeJointJacobians
    jacobians_and_rates, empty = pin.computeJointJacobiansTimeVariation, np.empty

    # The rest of a call (``rest``) is in functions of its own: a lambda in the call's body would make
    # its variables closure cells, allocated on every call (~0.03 us each, measured).
    def rest_of_inertia(status, q, change, out):
        rest(status, lambda q, v, mode: inertia_kernel(q, ints, buf, change, mode, out), q, None)
        return out

    def rest_of_sums(status, q, v, kind, change, out):
        rest(status, lambda q, v, mode: sums_kernel(q, v, ints, buf, kind, change, mode, out), q, v)
        return out

    def rest_of_dynamics(status, q, v, kind, change, M, out):
        rest(status, lambda q, v, mode: both_kernel(q, v, ints, buf, kind, change, mode, M, out), q, v)
        return M, out

    def inertia(q, change=NONE):
        if change > GIVEN:                  # a velocity change from a code: the compiled route's
            return None
        out = empty(square)
        status = -1
        if in_place:
            try:                            # a new q: the pass, then one kernel call
                if q is last_q[0]:
                    status = inertia_kernel(q, ints, buf, change, HELD, out)
                else:
                    jacobians(model, data, q)
                    status = inertia_kernel(q, ints, buf, change, PASSED, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return out
        return rest_of_inertia(status, q, change, out)

    def sums(q, v, kind, change=NONE):
        if change > GIVEN:
            return None
        out = empty(square)
        status = -1
        if in_place:
            try:                            # as inertia; a Pinocchio dJ (it depends on v) is never held
                if q is last_q[0] and not dj_from_pinocchio:
                    status = sums_kernel(q, v, ints, buf, kind, change, HELD, out)
                else:
                    if dj_from_pinocchio:
                        jacobians_and_rates(model, data, q, v)
                    else:
                        jacobians(model, data, q)
                    status = sums_kernel(q, v, ints, buf, kind, change, PASSED, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return out
        return rest_of_sums(status, q, v, kind, change, out)

    def dynamics(q, v, kind, change=NONE):
        if change > GIVEN:
            return None
        M, out = empty(square), empty(square)
        status = -1
        if in_place:
            try:                            # as sums
                if q is last_q[0] and not dj_from_pinocchio:
                    status = both_kernel(q, v, ints, buf, kind, change, HELD, M, out)
                else:
                    if dj_from_pinocchio:
                        jacobians_and_rates(model, data, q, v)
                    else:
                        jacobians(model, data, q)
                    status = both_kernel(q, v, ints, buf, kind, change, PASSED, M, out)
            except Exception:               # noqa: BLE001 - refused: rest checks why
                status = -1
            if status == 0:
                last_q[0] = q
                return M, out
        return rest_of_dynamics(status, q, v, kind, change, M, out)

    return FastPaths(inertia, sums, dynamics, _no_batch, _no_batch, False, _no_batch)


def numpy(kinematics) -> FastPaths:
    """The numpy route's paths: the twin on the same tables (``None`` for a velocity change from a code)."""
    numpy_inertia, numpy_sums = kinematics._numpy_inertia, kinematics._numpy_sums

    def inertia(q, change=NONE):
        return numpy_inertia(q, change) if change <= GIVEN else None

    def sums(q, v, kind, change=NONE):
        return numpy_sums(q, v, kind, change) if change <= GIVEN else None

    def dynamics(q, v, kind, change=NONE):
        return (numpy_inertia(q, change), numpy_sums(q, v, kind, change)) if change <= GIVEN else None

    return FastPaths(inertia, sums, dynamics, _no_batch, _no_batch, False, _no_batch)


def _no_batch(*args) -> None:
    """A route without a batch call: the caller takes one state at a time."""
    return None
