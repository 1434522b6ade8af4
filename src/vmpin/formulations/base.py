"""The formulation protocol: one parameterization of ``M(q) v' + C(q, v) v + D v_r + g(q) = tau``.

A formulation fixes the coordinates ``q`` and the velocity ``v`` (the paper's
point: Property 1 and Property 2 depend on that choice, Sec. 2) and returns
``M``, ``C`` and ``Mdot`` in them. Every built-in one also gives the velocity map
``v_pin = T(q) v`` to Pinocchio's velocity, so a reference torque from
Pinocchio's RNEA maps in as ``tau = T^T tau_pin`` with ``a_pin = T a + Tdot v``.

Each class also declares what it needs and what the checks must know of it:
whether it applies to a robot (:meth:`Formulation.applies_to`, driven by
``requires_free_flyer``), which coordinates are unbounded positions
(:meth:`Formulation.unbounded_coordinates`), and, where it has one, its known
singular set (``singular_configurations(q)``, euler-zyx).

The environment (``robot.environment``: gravity, and the fluid's added mass, damping,
buoyancy and current, ``vmpin.dynamics``) enters every formulation the same way: ``M`` and
``C`` include the added mass (``body.py`` adds it; the others inherit or map it), and
:meth:`Formulation.restoring`, :meth:`Formulation.damping` and
:meth:`Formulation.current_velocity` map the environment's Pinocchio-coordinate terms
through ``T``: ``g' = T^T g``, ``D' = T^T D T``, ``T v_c' = v_c``. With a current the
equations hold in the relative velocity ``v_r = v - v_c`` (``dynamics/environment.py``):
``M v_r_dot + C(q, v_r) v_r + D(q, v) v_r + g(q) = tau``, exactly where ``M`` and ``C`` do not
depend on the vehicle's position and ``Tdot`` not on its linear velocity
(:attr:`Formulation.exact_with_current`; every built-in formulation but ``inertial``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np
import pinocchio as pin

from ..dynamics.thrusters import generalized_matrix
from ..joints import kind_of
from ..state import has_free_flyer_root
from ..structure import LIMITLESS_RANGE, length_scale


@dataclass(frozen=True)
class Expected:
    """What the theory predicts for a formulation (the paper's table; ``docs/conventions.md``)."""

    consistent: bool
    bounded: bool
    skew: bool


@runtime_checkable
class FormulationProtocol(Protocol):
    """What ``vmpin.check`` needs from any formulation, built-in or the user's."""

    name: str
    nq: int
    nv: int

    def inertia(self, q: np.ndarray) -> np.ndarray: ...
    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray: ...
    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray: ...
    def bias(self, q: np.ndarray, v: np.ndarray) -> np.ndarray: ...
    def restoring(self, q: np.ndarray) -> np.ndarray: ...
    def damping(self, q: np.ndarray, v: np.ndarray) -> np.ndarray: ...
    def random_state(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]: ...
    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...
    def from_pinocchio(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]: ...


class Formulation:
    """Base of the built-in formulations; coordinates default to Pinocchio's own."""

    name: ClassVar[str]
    section: ClassVar[str]          #: where the paper treats it
    summary: ClassVar[str]
    expected: ClassVar[Expected]
    #: Whether the formulation changes the vehicle's velocity, so needs joint 1 to be a free-flyer.
    requires_free_flyer: ClassVar[bool] = False
    #: The formulation whose M has the same singular values as this one's at the same
    #: Pinocchio configuration (the same M, or an orthogonal congruence of it): the
    #: boundedness check then runs one search for both and shares it. None: its own.
    shares_inertia_with: ClassVar[str | None] = None
    #: Whether the relative-velocity form ``M v_r_dot + C(q, v_r) v_r + ...`` is exact with a current.
    exact_with_current: ClassVar[bool] = True

    def __init__(self, robot: "Robot") -> None:   # noqa: F821 - vmpin.models.robot.Robot, not imported (it imports us)
        self.robot = robot
        self.model = robot.model
        # one pin.Data per robot (its size is cubic in nv), shared by its formulations
        data = getattr(robot, "data", None)
        self.data = data if data is not None else robot.model.createData()
        self.space = robot.state_space

    def __repr__(self) -> str:
        return f"<{type(self).__name__} '{self.name}' of {self.robot.name}: nq={self.nq}, nv={self.nv}>"

    @classmethod
    def applies_to(cls, robot: "Robot") -> bool:   # noqa: F821
        """Whether this formulation can be built for ``robot`` (``Robot.formulations()`` asks)."""
        return robot.has_free_flyer or not cls.requires_free_flyer

    def unbounded_coordinates(self) -> dict[int, str]:
        """Velocity index -> name of each coordinate that is a position without bounds
        (the boundedness check moves along them; ``vmpin.check`` predicts from them)."""
        return pinocchio_unbounded_coordinates(self.model)

    def rigid_translation_coordinates(self) -> set[int]:
        """Velocity indices of the positions that translate the whole robot rigidly (the
        vehicle's x, y, z; a fixed base's root slides): the robot's structure gives M no
        dependence on them, only a formulation's own velocity choice can (``inertial``)."""
        return pinocchio_rigid_translations(self.model)

    @property
    def keeps_pinocchio_state(self) -> bool:
        """Whether this formulation's ``(q, v)`` is Pinocchio's (``T = I``): true exactly when none of
        the state maps (``to_pinocchio``, ``from_pinocchio``, ``velocity_transform`` and its rate) is
        overridden, so the environment's terms need no mapping (body, pinocchio, newton-euler)."""
        cls = type(self)
        keeps = _KEEPS_PINOCCHIO_STATE.get(cls)
        if keeps is None:                                  # a fact of the class: read once
            keeps = _KEEPS_PINOCCHIO_STATE[cls] = all(getattr(cls, name) is getattr(Formulation, name)
                                                      for name in _STATE_MAPS)
        return keeps

    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    # --- states ---------------------------------------------------------------------
    def check_q(self, q: object) -> np.ndarray:
        return self.space.check_q(q)

    def check_v(self, v: object, what: str = "v") -> np.ndarray:
        return self.space.check_v(v, what)

    def random_state(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """A configuration in this formulation's coordinates and a normal(0, 1) velocity."""
        q, _ = self.from_pinocchio(self.space.random_configuration(rng), None)
        return q, rng.normal(size=self.nv)

    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(q_pin, v_pin)`` of the same physical state."""
        q = self.check_q(q)
        return q, self.check_v(v)

    def from_pinocchio(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        """This formulation's ``(q, v)`` of a Pinocchio state (``v=None`` maps q only)."""
        q = self.space.check_q(q)
        return q, None if v is None else self.space.check_v(v)

    def configurations_from_pinocchio(self, qs_pin: np.ndarray) -> np.ndarray:
        """This formulation's ``q`` (n, nq) of valid Pinocchio configurations (n, nq_pin), e.g. the
        checks' own samples: ``from_pinocchio(q, None)[0]`` of each, without checking them again
        (Pinocchio's coordinates here; a formulation with coordinates of its own maps them)."""
        return np.array(qs_pin, dtype=float)

    def integrate(self, q: np.ndarray, v: np.ndarray, dt: float) -> np.ndarray:
        """The configuration reached from ``q`` along velocity ``v`` after ``dt`` (to first
        order in ``dt``; exact on the manifold for Pinocchio coordinates). Finite
        differences of ``inertia`` along the motion use it."""
        q = self.check_q(q)
        return pin.integrate(self.model, q, dt * (self.velocity_transform(q) @ self.check_v(v)))

    def integrate_stack(self, qs: np.ndarray, vs: np.ndarray, dt: np.ndarray) -> np.ndarray:
        """:meth:`integrate` of each (valid) state ``(qs[k], vs[k])`` for ``dt[k]`` (n, nq)."""
        return np.array([self.integrate(q, v, t) for q, v, t in zip(qs, vs, dt)]).reshape(len(qs), self.nq)

    def velocity_transform(self, q: np.ndarray) -> np.ndarray:
        """``T(q)`` with ``v_pin = T(q) v``."""
        return np.eye(self.nv)

    def velocity_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt T(q)`` along the motion ``v``."""
        return np.zeros((self.nv, self.nv))

    # --- dynamics -------------------------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def inertia_and_coriolis(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(M(q), C(q, v))`` at one state (eq. 6, 7): what a simulation step or a controller asks
        for. The formulations on the link sums answer in one compiled call (one dispatch, the
        kinematics once); the numbers are those of :meth:`inertia` and :meth:`coriolis`."""
        return self.inertia(q), self.coriolis(q, v)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def inertia_stack(self, qs) -> np.ndarray:
        """``(k, nv, nv)``: :meth:`inertia` at each configuration of ``qs`` (the boundedness check
        samples in stacks; the body-based formulations do it in one compiled call)."""
        return np.array([self.inertia(q) for q in qs]).reshape(len(qs), self.nv, self.nv)

    def inertia_difference_stack(self, qa, qb, denominators) -> np.ndarray:
        """``(k, nv, nv)``: ``(inertia(qa[k]) - inertia(qb[k])) / denominators[k]`` (the skew check's
        central differences of M; the link-sum formulations form it in one compiled call, one stack
        written)."""
        out = self.inertia_stack(qa)
        out -= self.inertia_stack(qb)                  # in place: no temporary stacks (the same numbers)
        out /= np.asarray(denominators, dtype=float)[:, None, None]
        return out

    def coriolis_stack(self, qs, vs) -> np.ndarray:
        """``(k, nv, nv)``: :meth:`coriolis` at each state ``(qs[k], vs[k])`` (the checks evaluate their
        sampled states in stacks; the link-sum formulations do it in one compiled call)."""
        return np.array([self.coriolis(q, v) for q, v in zip(qs, vs, strict=True)]).reshape(
            len(qs), self.nv, self.nv)

    def inertia_dot_stack(self, qs, vs) -> np.ndarray:
        """``(k, nv, nv)``: :meth:`inertia_dot` at each state (one compiled call where it can be)."""
        return np.array([self.inertia_dot(q, v) for q, v in zip(qs, vs, strict=True)]).reshape(
            len(qs), self.nv, self.nv)

    def bias(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``C(q, v) v``: the Coriolis and centrifugal forces (gravity is not in vmpin's C)."""
        return self.coriolis(q, v) @ self.check_v(v)

    # --- the environment (robot.environment), mapped through T --------------------------
    def restoring(self, q: np.ndarray) -> np.ndarray:
        """``g(q) = T^T g_pin``: gravity (the model's, 9.81 m/s^2 down by default) and buoyancy,
        generalized, on the left-hand side (``g = dU/dq``)."""
        if self.keeps_pinocchio_state:
            return np.array(self.robot.environment.restoring(self.check_q(q)), dtype=float)
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        return self.velocity_transform(q).T @ self.robot.environment.restoring(q_pin)

    def damping(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``D(q, v_r) = T^T D_pin T`` at the velocity ``v`` (the relative one ``v_r = v - v_c`` is
        formed inside): ``D v_r`` is the damping force on the left-hand side."""
        q_pin, v_pin = self.to_pinocchio(q, v)
        if self.keeps_pinocchio_state:
            return np.array(self.robot.environment.damping(q_pin, v_pin), dtype=float)
        T = self.velocity_transform(q)
        return T.T @ self.robot.environment.damping(q_pin, v_pin) @ T

    def regressor(self, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray) -> np.ndarray:
        """``Y`` (nv x p) with ``Y @ robot.parameters().values == M a_r + C(q, v) v_r + g(q)`` in these
        coordinates (Property 3; built from the link sums: ``identification/link_regressor.py``)."""
        from ..identification.link_regressor import regressor

        return regressor(self, q, v, v_r, a_r)

    def thruster_matrix(self, q: np.ndarray) -> np.ndarray:
        """``B_f(q) = T^T B(q)`` (nv x n): the generalized force of each unit thrust of
        ``robot.thrusters`` in these coordinates (thrusters on arm links through their link
        Jacobians; ``dynamics/thrusters.py``)."""
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        B = generalized_matrix(self.model, self.robot.data, self.robot.thrusters, q_pin)
        return self.velocity_transform(q).T @ B

    def current_velocity(self, q: np.ndarray) -> np.ndarray:
        """``v_c``: the current as a velocity in these coordinates (``T v_c = [R_b^T v_current; 0]``)."""
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        return self.robot.environment.current_velocity(q_pin)

    def relative_velocity(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``v_r = v - v_c``: the motion relative to the water (``v`` without a current)."""
        return self.check_v(v) - self.current_velocity(q)

    def current_acceleration(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt v_c`` along the motion ``v``, so that ``v_r_dot = v_dot - current_acceleration``:
        ``T v_c = [R_b^T v_current; 0]`` differentiated, ``T^-1 ([(R_b^T v_current) x omega_b; 0] - Tdot v_c)``."""
        v_c = self.current_velocity(q)
        if not np.any(v_c):
            return np.zeros(self.nv)
        q_pin, v_pin = self.to_pinocchio(q, v)
        rate = self.robot.environment.current_rate(q_pin, v_pin) - self.velocity_transform_dot(q, v) @ v_c
        return np.linalg.solve(self.velocity_transform(q), rate)

    def potential(self, q: np.ndarray) -> float:
        """``U(q)`` with ``restoring = dU/dq``: the weights' and buoyancies' potential (J)."""
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        return self.robot.environment.potential(q_pin)


def robots_own(f: Any, robot: "Robot") -> bool:   # noqa: F821
    """Whether ``f`` is ``robot.formulation(f.name)`` itself (one instance per name, made without
    options): then its M is the one of the robot's model its class declares (``shares_inertia_with``),
    and a check may let the class's one search, or the sampler's M of the robot, stand for it. One
    made with options (other link inertias: ``robot.formulation("body", inertias=...)``) or a user's
    object is not: its M is judged as its own."""
    if not isinstance(f, Formulation) or f.name not in robot.formulations():
        return False
    return robot.formulation(f.name) is f


def limitless(model: pin.Model, joint: int, length: float | None = None) -> bool:
    """Whether a prismatic joint has no usable limits: an infinite one, or a range beyond
    ``LIMITLESS_RANGE`` robot lengths (URDF cannot say "unlimited" for a prismatic joint, so
    models write 1e9 or 1e16; judged against the robot's own length, so m and mm agree)."""
    iq = model.joints[joint].idx_q
    lo, hi = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return True
    return bool(hi - lo > LIMITLESS_RANGE * (length_scale(model) if length is None else length))


def pinocchio_unbounded_coordinates(model: pin.Model, length: float | None = None) -> dict[int, str]:
    """The unbounded positions among Pinocchio's coordinates of ``model``: the vehicle
    translation (joint 1 a free-flyer), translations of free-flyer, translation and planar
    joints inside the chain, and prismatic joints without limits (:func:`limitless`)
    (velocity index -> name). A fixed-base model has no vehicle: its coordinates are named
    after their joints."""
    found = {0: "vehicle x", 1: "vehicle y", 2: "vehicle z"} if has_free_flyer_root(model) else {}
    L = length_scale(model) if length is None else length
    for j in range(2 if found else 1, model.njoints):
        joint, name = model.joints[j], model.names[j]
        kind, iv = kind_of(joint), joint.idx_v
        if kind.unbounded_translations:
            found.update({iv + k: f"joint '{name}' translation {'xyz'[k]}" for k in kind.unbounded_translations})
        elif kind.translations and limitless(model, j, L):
            what = "prismatic" if kind.pure_translation else "helical: its travel is a translation"
            found.update({iv + k: f"joint '{name}' ({what}, no limits)" for k in kind.translations})
    return found


def infer_unbounded_coordinates(f, model: pin.Model, rng: np.random.Generator | None = None) -> dict[int, str]:
    """The coordinates of any formulation ``f`` (its ``integrate`` and ``to_pinocchio``) that
    are unbounded positions: moving ``1e3 L`` along coordinate k moves one of Pinocchio's
    unbounded positions (:func:`pinocchio_unbounded_coordinates`) by at least half that
    (an angle moves a position by at most the robot's size, a translation by the distance)."""
    L = length_scale(model)
    targets = pinocchio_unbounded_coordinates(model, L)
    if not targets:
        return {}
    q_index = {k: _q_index(model, k) for k in targets}

    def positions(q) -> np.ndarray:
        q_pin, _ = f.to_pinocchio(q, np.zeros(f.nv))
        return np.array([q_pin[i] for i in q_index.values()])

    q0, _ = f.random_state(np.random.default_rng(0) if rng is None else rng)
    p0, s = positions(q0), 1e3 * L
    found = {}
    for k in range(f.nv):
        e = np.zeros(f.nv)
        e[k] = 1.0
        try:
            moved = np.abs(positions(f.integrate(q0, e, s)) - p0)
        except Exception:                 # noqa: BLE001 - a user's map that refuses the point: not a position
            continue
        if moved.max() > 0.5 * s:
            found[k] = f"coordinate {k} ({list(targets.values())[int(np.argmax(moved))]})"
    return found


def _q_index(model: pin.Model, v_index: int) -> int:
    """The q index of a translation's velocity index (free-flyer, translation, planar, prismatic)."""
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.idx_v <= v_index < joint.idx_v + joint.nv:
            return joint.idx_q + (v_index - joint.idx_v)
    raise IndexError(v_index)


def pinocchio_rigid_translations(model: pin.Model) -> set[int]:
    """Velocity indices, among Pinocchio's coordinates, of positions that move everything after
    them by a pure translation of the world frame: the translations of joints reached from the
    universe through translation joints only (joint 1's free-flyer x, y, z; a fixed base's root
    slides). M (body-frame velocities) does not depend on them."""
    found: set[int] = set()
    pure = {0}                                   # joints whose motion so far is a pure translation
    for j in range(1, model.njoints):
        if model.parents[j] not in pure:
            continue
        joint = model.joints[j]
        kind = kind_of(joint)
        if kind.pure_translation:
            found.update(range(joint.idx_v, joint.idx_v + joint.nv))
            pure.add(j)
        elif kind.leading_translations:
            found.update(range(joint.idx_v, joint.idx_v + kind.leading_translations))
    return found


#: the methods that map a formulation's state to Pinocchio's (:attr:`Formulation.keeps_pinocchio_state`)
_STATE_MAPS = ("to_pinocchio", "from_pinocchio", "velocity_transform", "velocity_transform_dot")
_KEEPS_PINOCCHIO_STATE: dict[type, bool] = {}
