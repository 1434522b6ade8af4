"""The compiled route of a run: which runs take :func:`compiled_stepping.rk4_steps`, and how its
rows go into the run's :class:`~vmpin.simulation.trajectory.Recorder`.

A run takes it when the loop computes nothing but ``M v_dot = tau - C v`` with a constant
``tau`` (``None`` or a vector; not a function, not a controller), with ``rk4``, and numba's link
kernel knows the formulation's ``M`` and ``C`` at once:

- the formulation is ``body`` or ``newton-euler`` (their M and C are the link sums of their
  ``link_kind``; Pinocchio coordinates, ``T = I``) or ``euler-zyx`` (the same sums after the
  kernel's velocity change ``EULER_ZYX``; its own coordinates, ``T = I``), on the compiled route;
- the robot is dry (no hydrodynamics: ``forward.absent_terms`` has no ``damping``, no current),
  its tree has one root (link 1), and the formulation's ``restoring`` and ``potential`` are the built-in
  ones: gravity alone, the model's ``model.gravity`` as it is at the start of the run, which the
  loop applies from the link kernel's own state (``compiled_stepping._weight``, ``potential``).

Every other run, and every step the kernel does not accept (``compiled_stepping.py``), runs the
Python loop, which is also the reference the tests compare the kernel with.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import kernels
from ..joints import FREE_FLYER


@dataclass
class Plan:
    """What :func:`compiled_stepping.rk4_steps` needs for one formulation: its link kernel's tables,
    the sums' kind, the velocity-change code, the joints' ``(code, idx_q, idx_v)`` and whether the
    coordinates are euler-zyx's."""

    ints: np.ndarray
    buf: np.ndarray
    kind: int
    change: int
    joints: np.ndarray
    euler: bool
    gravity: np.ndarray                 #: the model's gravity (world, 3) at the start of the run


def plan(robot: Any, f: Any, integrator: str, tau: Any, absent: frozenset[str]) -> Plan | None:
    """The :class:`Plan` of a run of ``f``, or None when it takes the Python loop (module docstring).
    ``absent``: the terms that are zero (``forward.absent_terms``)."""
    if not kernels.ENABLED or integrator != "rk4" or not {"damping", "current"} <= absent:
        return None
    if tau is not None and (callable(tau) or hasattr(tau, "torque")):
        return None
    from ..formulations.base import Formulation
    from ..formulations.body import BodyFormulation
    from ..formulations.euler_zyx import EulerZYXFormulation
    from ..kernels.velocity_change import NONE
    from ..linksums import layout

    if getattr(robot, "in_fluid", True) is not False or getattr(robot, "hydrodynamics", None) is not None:
        return None
    if type(f).restoring is not Formulation.restoring or type(f).potential is not Formulation.potential:
        return None
    if isinstance(f, BodyFormulation) and getattr(f, "_own_sums", False):
        sums, change, euler = f.kinematics, NONE, False
    elif type(f) is EulerZYXFormulation and f.change_code is not None:
        sums, change, euler = f.body.kinematics, f.change_code, True
    else:
        return None
    if sums.route != "compiled":
        return None
    li = layout.link_ints(sums._ints)
    joints = np.ascontiguousarray(li[:, [layout.JTYPE, layout.IDX_Q, layout.IDX_V]], dtype=np.int64)
    if np.any(joints[:, 0] < 0) or (euler and joints[0, 0] != FREE_FLYER) or np.any(li[1:, layout.PARENT] < 0):
        return None
    kind = f.body.link_kind if euler else f.link_kind
    gravity = np.array(robot.model.gravity.linear, dtype=float)
    return Plan(sums._ints, sums._buf, int(kind), int(change), joints, euler, gravity)


def run_steps(p: Plan, f: Any, q: np.ndarray, v: np.ndarray, a: np.ndarray, M: np.ndarray, tau: np.ndarray,
              dt: float, first: int, steps: int, tolerance: float, max_condition: float, recorder: Any,
              progress: Any) -> int:
    """Steps ``first .. steps - 1`` from the accepted state ``(q, v)`` at ``first * dt`` (``a`` its
    ``v_dot``, ``M`` its inertia; row ``first`` is recorded already), in blocks of about 1 % of the
    run (``progress`` after each); the rows go into ``recorder``. Returns the index of the last
    accepted step: ``steps`` when the run is complete, else the step the Python loop redoes."""
    from .compiled_stepping import DONE, rk4_steps

    nq, nv = len(q), len(v)
    nq_pin = nq + 1 if p.euler else nq
    total = steps - first
    Q, V, A = np.empty((total + 1, nq)), np.empty((total + 1, nv)), np.empty((total + 1, nv))
    Ms = np.empty((total + 1, nv, nv))
    KE, PE, ERR = np.empty(total + 1), np.empty(total + 1), np.empty(total + 1)
    QP, VP = (np.empty((total + 1, nq_pin)), np.empty((total + 1, nv))) if p.euler else (Q, V)
    Q[0], V[0], A[0], Ms[0] = q, v, a, M
    tau = np.ascontiguousarray(tau, dtype=float)
    every = max(1, steps // 100) if progress is not None else total
    done = 0
    while done < total:
        chunk = min(total, done + every)
        status, k = rk4_steps(Q, V, A, Ms, KE, PE, ERR, QP, VP, done, chunk, tau, p.gravity, float(dt), float(tolerance),
                              float(max_condition), p.ints, p.buf, p.kind, p.change, p.joints, p.euler)
        _record(recorder, Q, V, Ms, KE, PE, ERR, QP, VP, tau, dt, first, done + 1, k + 1)
        done = k
        if status != DONE:
            break
        if progress is not None:
            progress(f"t = {(first + done) * dt:.3g} s", first + done, steps)
    return first + done


def _record(recorder: Any, Q, V, Ms, KE, PE, ERR, QP, VP, tau: np.ndarray, dt: float, first: int, lo: int,
            hi: int) -> None:
    """Rows ``lo .. hi - 1`` of the kernel's arrays (steps ``first + lo ..``) into ``recorder``."""
    if hi <= lo:
        return
    n = hi - lo
    recorder.add_block(t=(first + np.arange(lo, hi)) * dt, q=Q[lo:hi].copy(), v=V[lo:hi].copy(),
                       q_pinocchio=QP[lo:hi].copy(), v_pinocchio=VP[lo:hi].copy(),
                       tau=np.broadcast_to(tau, (n, len(tau))).copy(), kinetic_energy=KE[lo:hi].copy(),
                       potential_energy=PE[lo:hi].copy(), step_error=ERR[lo:hi].copy(), inertia=Ms[lo:hi].copy())
