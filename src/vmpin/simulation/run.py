"""``vmpin.simulate``: a fixed-step run of ``M v_dot + C v + D v_r + g(q) = tau`` in a
formulation's own coordinates (``forward.py``: gravity and the robot's fluid come with every
built-in formulation; ``robot.model.gravity.setZero()`` turns gravity off), guarded so that it
never returns silently wrong numbers.

Two guards stop a run, each with an error that carries the time, the state and the steps
recorded so far (``.trajectory``):

- :class:`~vmpin.errors.SingularConfiguration`: M cannot be solved with (``forward.py``;
  checked at every stage, and exactly at every step);
- :class:`~vmpin.errors.StepTooLarge`: a step diverged (a non-finite state or force), or the
  integrator's own error estimate for it (``integrators.py``), relative to the step's
  velocities in the Jacobi-scaled norm ``|diag(M)^1/2 x|`` (unit invariant, and blind to no
  coordinate even where M is singular), is above ``step_tolerance``. Near pitch = +-pi/2 the
  Euler-angle rates of a tumbling vehicle spike; a step that cannot resolve the spike misses
  the flip of roll and yaw by pi, and this guard is what stops it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import InvalidFormulation, InvalidOption, InvalidState, SingularConfiguration, StepTooLarge
from ..state import as_vector
from .coordinates import Coordinates
from . import compiled_run
from .forward import MAX_CONDITION, Diverged, ForwardDynamics, absent_terms
from .integrators import INTEGRATORS
from .trajectory import Recorder, Trajectory

#: Largest relative error estimate of one step that a run accepts (measured on falcon_bravo7_no_ee
#: tumbling past pitch = pi/2, docs/simulation.md: 4e-8 for body at h = 0.01 s, final error 3e-6;
#: euler-zyx 8e-5 at h = 2e-3 s, final error 5e-5, and 3e-2 at h = 0.01 s, final error 0.26).
STEP_TOLERANCE = 1e-3

Torque = Callable[[float, np.ndarray, np.ndarray], Any]


def simulate(robot: Any, formulation: Any, q0: Any, v0: Any, duration: float, dt: float, tau: Any = None,
             integrator: str = "rk4", *, max_condition: float = MAX_CONDITION,
             step_tolerance: float = STEP_TOLERANCE,
             progress: Callable[[str, int, int], None] | None = None) -> Trajectory:
    """Integrate ``formulation``'s dynamics from ``(q0, v0)`` (its own coordinates) for ``duration`` s:
    ``M v_dot + C v + D v_r + g(q) = tau`` with the robot's environment (gravity as the model has it,
    ``robot.model.gravity``; the fluid's added mass, damping, buoyancy and current when the robot has
    hydrodynamics).

    Args:
        robot: a :class:`~vmpin.Robot` or a model source for :func:`vmpin.load`.
        formulation: a name (``robot.formulation(name)``) or a formulation object
            (a :class:`~vmpin.UserFormulation` too).
        tau: the generalized force in the formulation's coordinates: None (zero), a vector,
            ``callable(t, q, v)``, or a controller (``vmpin.control``: ``torque`` and ``record``).
        integrator: ``"rk4"`` (commutator-free RK4 on the manifold) or ``"semi-implicit-euler"``.
        max_condition: the largest condition of the Jacobi-scaled M the solve accepts.
        step_tolerance: the largest relative error estimate of one step.
        progress: ``(label, done, total)``, called about every 1 % of the steps.

    Returns:
        the :class:`Trajectory`, one state per step (``duration / dt + 1``).

    Raises:
        SingularConfiguration, StepTooLarge: the run stopped (``.trajectory`` has the steps before).
    """
    from ..models.loading import load

    robot = load(robot)
    f = robot.formulation(formulation) if isinstance(formulation, str) else formulation
    if integrator not in INTEGRATORS:
        raise InvalidOption(f"unknown integrator '{integrator}'; known: {', '.join(INTEGRATORS)}")
    steps = _step_count(duration, dt)
    if not step_tolerance > 0:
        raise InvalidOption(f"step_tolerance must be positive, got {step_tolerance}")
    space = Coordinates.of(f, robot.model)
    q = as_vector(q0, f.nq, "q0")
    v = as_vector(v0, f.nv, "v0").copy()
    f.to_pinocchio(q, v)                                   # InvalidState for a bad quaternion, etc.
    q = space.normalized(q)                                # round-off only, once checked
    dynamics = ForwardDynamics(f, max_condition=max_condition, fixed_environment=True)
    if dynamics.current(q, v) is not None and not getattr(f, "exact_with_current", True):
        raise InvalidFormulation(f"{f.name}: its equations are not exact with a current (M depends on the "
                                 "vehicle's position, which the water's frame does not share); simulate in body, "
                                 "mixed or euler-zyx, or set robot.hydrodynamics.current to zero")
    torque, controller = _torque(tau, f)
    run = _Run(f, space, dynamics, torque, controller,
               Recorder(robot.name, f.name, integrator, dt, None if controller is None else controller.name))
    fast = compiled_run.plan(robot, f, integrator, tau, absent_terms(f))
    with np.errstate(over="ignore", invalid="ignore"):     # a blow-up is detected, not warned about
        try:
            run.loop(q, v, dt, steps, INTEGRATORS[integrator][0], step_tolerance, progress, fast)
        except (SingularConfiguration, StepTooLarge) as exc:
            exc.trajectory = run.recorder.trajectory(str(exc)) if len(run.recorder) else None
            raise
    return run.recorder.trajectory()


class _WithControllerState:
    """The configuration space seen by the integrators when a controller has a state ``z`` of its
    own (an adaptive law's parameter estimate): the integrated "velocity" is ``[v; z]`` and its
    rate ``[v_dot; z_dot]``, so every stage of the integrator advances ``z`` with the plant (``z``
    lives in a vector space: only ``v`` moves the configuration)."""

    def __init__(self, space: Coordinates, nv: int) -> None:
        self.space, self.nv = space, nv

    def tangent(self, q: np.ndarray, w: np.ndarray) -> np.ndarray:
        return self.space.tangent(q, w[:self.nv])

    def step(self, q: np.ndarray, xi: np.ndarray, h: float) -> np.ndarray:
        return self.space.step(q, xi, h)

    def normalized(self, q: np.ndarray) -> np.ndarray:
        return self.space.normalized(q)


class _Run:
    """The loop of one run: the stages' accelerations, the guards, one row per step.

    A controller with ``state0`` (an array) carries a state of its own, integrated with the plant
    (:class:`_WithControllerState`): the run sets ``controller.state`` before each call of its
    ``torque``, ``state_rate(t, q, v)`` and ``record``."""

    def __init__(self, f: Any, space: Coordinates, dynamics: ForwardDynamics, torque: Torque,
                 controller: Any, recorder: Recorder) -> None:
        self.f, self.space, self.dynamics = f, space, dynamics
        self.torque, self.controller, self.recorder = torque, controller, recorder
        self.potential = getattr(f, "potential", None)      # U(q) where known (built-in formulations)
        if dynamics.no_potential:                           # gravity off: U = 0 (forward.absent_terms)
            self.potential = lambda q: 0.0
        state0 = getattr(controller, "state0", None)
        self.nz = 0 if state0 is None else int(np.size(state0))
        self.nv = f.nv

    def _split(self, w: np.ndarray) -> np.ndarray:
        """``v`` of the integrated ``[v; z]`` (and the controller's state set from ``z``)."""
        if self.nz:
            self.controller.state = w[self.nv:]
            return w[:self.nv]
        return w

    def _rate(self, t: float, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        if not self.nz:
            return a
        z_dot = np.asarray(self.controller.state_rate(t, q, v), dtype=float)
        if not np.all(np.isfinite(z_dot)):
            raise _Diverged(f"the controller's state rate at t = {t:.6g} s is not finite")
        return np.concatenate([a, z_dot])

    def accel(self, t: float, q: np.ndarray, w: np.ndarray) -> np.ndarray:
        """``v_dot`` (and the controller state's rate) at one stage."""
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(w))):
            raise _Diverged(f"the state at t = {t:.6g} s is not finite")
        v = self._split(w)
        self.dynamics.time = t
        return self._rate(t, q, v, self.dynamics.acceleration(q, v, self.torque(t, q, v))[0])

    def evaluate(self, t: float, q: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(v_dot, M, tau)`` at a step's state (``v_dot`` with the controller state's rate)."""
        v = self._split(w)
        self.dynamics.time = t
        applied = self.torque(t, q, v)
        a, M = self.dynamics.acceleration(q, v, applied)
        return self._rate(t, q, v, a), M, applied

    def record(self, t: float, q: np.ndarray, w: np.ndarray, M: np.ndarray, applied: np.ndarray,
               error: float) -> np.ndarray:
        """One row (with the exact guard on M's condition); returns the weights of the next error
        (``diag(M)^1/2`` on v; 0 on a controller's state, which the guard does not judge)."""
        v = self._split(w)
        if not self.dynamics.scaled_condition(M) <= self.dynamics.max_condition:
            raise self.dynamics._singular("M is singular to working precision", M, q, v)
        q_pin, v_pin = self.f.to_pinocchio(q, v)
        records = None if self.controller is None else self.controller.record(t, q, v)
        self.recorder.add(records, t=t, q=q, v=v, q_pinocchio=q_pin, v_pinocchio=v_pin, tau=applied,
                          kinetic_energy=0.5 * v @ M @ v,
                          potential_energy=np.nan if self.potential is None else self.potential(q),
                          step_error=error, inertia=M)
        return np.concatenate([np.sqrt(np.diag(M)), np.zeros(self.nz)])

    def loop(self, q: np.ndarray, v: np.ndarray, dt: float, steps: int, step_fn: Callable, tolerance: float,
             progress: Callable[[str, int, int], None] | None, fast: compiled_run.Plan | None = None) -> None:
        """The run's steps; with ``fast`` (``compiled_run.plan``) the compiled loop takes them as long
        as it accepts them, and this loop redoes the step it stopped at (and the rest)."""
        space = self.space
        if self.nz:
            v = np.concatenate([v, np.asarray(self.controller.state0, dtype=float)])
            space = _WithControllerState(self.space, self.nv)
        try:
            a, M, applied = self.evaluate(0.0, q, v)
        except _Diverged as exc:
            raise InvalidState(f"at the initial state: {exc}") from None
        w = self.record(0.0, q, v, M, applied, 0.0)
        every, t, first = max(1, steps // 100), 0.0, 0
        if fast is not None:
            first = compiled_run.run_steps(fast, self.f, q, v, a, M, applied, dt, 0, steps, tolerance,
                                           self.dynamics.max_condition, self.recorder, progress)
            if first == steps:
                return
            rows = self.recorder.rows
            q, v, t = rows["q"][-1][-1].copy(), rows["v"][-1][-1].copy(), first * dt
            a, M, applied = self.evaluate(t, q, v)          # the Python loop redoes the next step
            w = np.sqrt(np.diag(M))
        for k in range(first, steps):
            t_next = (k + 1) * dt
            error, why = np.inf, ""
            try:
                result = step_fn(space, self.accel, t, q, v, dt, a)
                if not (np.all(np.isfinite(result.q)) and np.all(np.isfinite(result.v))):
                    raise _Diverged(f"the state at t = {t_next:.6g} s is not finite")
                a_next, M, applied = self.evaluate(t_next, result.q, result.v)
                error = _relative_error(result.weight * (a_next - result.last), w, v, result.v, dt * a)
            except _Diverged as exc:
                why = f": {exc}"
            if why or not error <= tolerance:
                raise self._too_large(t, q, v[:self.nv], error, tolerance, why)
            q, v, t, a = result.q, result.v, t_next, a_next
            w = self.record(t, q, v, M, applied, error)
            if progress is not None and ((k + 1) % every == 0 or k + 1 == steps):
                progress(f"t = {t:.3g} s", k + 1, steps)

    def _too_large(self, t: float, q: np.ndarray, v: np.ndarray, error: float, tolerance: float,
                   why: str) -> StepTooLarge:
        rec = self.recorder
        numbers = (f"sigma_min(M) = {rec.last('sigma_min'):.3g}, condition of the Jacobi-scaled M "
                   f"{rec.last('scaled_cond'):.3g} at its start")
        message = (f"{self.f.name}: the step from t = {t:.6g} s diverged{why} ({numbers})" if why else
                   f"{self.f.name}: the step from t = {t:.6g} s has an error estimate {error:.3g} > step_tolerance "
                   f"{tolerance:.3g} ({numbers}): take a smaller dt, or the coordinates are near a singular set")
        return StepTooLarge(message, time=t, q=q.copy(), v=v.copy(), error=float(error), tolerance=tolerance)


_Diverged = Diverged          # a non-finite state or force (forward.py raises it for the forces)


def _relative_error(delta: np.ndarray, w: np.ndarray, v0: np.ndarray, v1: np.ndarray, dv: np.ndarray) -> float:
    """``|w * delta| / max(|w * v0|, |w * v1|, |w * dv|)`` (0 when nothing moves)."""
    scale = max(np.linalg.norm(w * v0), np.linalg.norm(w * v1), np.linalg.norm(w * dv))
    size = float(np.linalg.norm(w * delta))
    return size / scale if scale > 0 else (0.0 if size == 0 else np.inf)


def _step_count(duration: float, dt: float) -> int:
    for name, value in (("duration", duration), ("dt", dt)):
        if isinstance(value, bool) or not (isinstance(value, (int, float)) and np.isfinite(value) and value > 0):
            raise InvalidOption(f"{name} must be a positive number of seconds, got {value!r}")
    steps = int(round(duration / dt))
    if steps < 1 or abs(steps * dt - duration) > 1e-9 * duration:
        raise InvalidOption(f"duration {duration:g} s must be a whole number of steps dt = {dt:g} s")
    return steps


def _torque(tau: Any, f: Any) -> tuple[Torque, Any]:
    """``(t, q, v) -> tau`` (checked: shape and finite) and the controller, if ``tau`` is one."""
    controller = tau if hasattr(tau, "torque") and hasattr(tau, "record") else None
    if controller is not None:
        owner = getattr(controller, "formulation", None)
        if owner is not None and (getattr(owner, "name", None) != f.name or owner.nv != f.nv):
            raise InvalidOption(f"the controller is built on formulation '{getattr(owner, 'name', owner)}', "
                                f"the simulation runs '{f.name}': build it on the same one")
        fn: Callable = controller.torque
    elif tau is None:
        zero = np.zeros(f.nv)
        return (lambda t, q, v: zero), None
    elif callable(tau):
        fn = tau
    else:
        constant = as_vector(tau, f.nv, "tau")
        return (lambda t, q, v: constant), None

    def checked(t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        value = fn(t, q, v)
        if isinstance(value, np.ndarray) and value.shape == (f.nv,) and not np.all(np.isfinite(value)):
            raise _Diverged(f"tau(t, q, v) at t = {t:.6g} s is not finite")
        return as_vector(value, f.nv, f"tau(t, q, v) at t = {t:.6g} s")

    return checked, controller
