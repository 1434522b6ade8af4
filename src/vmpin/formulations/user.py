"""Your own equations: a formulation built from plain functions.

``UserFormulation`` wraps a hand-derived ``M(q)`` and ``C(q, v)`` so that
``vmpin.check`` can give them the same verdicts as the built-in formulations.
The reference for the consistency check is Pinocchio's RNEA on ``robot``,
mapped through ``to_pinocchio``: ``v_pin = T(q) v`` (``T`` may be non-square, for
a model restricted to a subspace, e.g. a planar vehicle), ``tau = T^T tau_pin``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin

from ..errors import InvalidFormulation, NonFiniteOutput
from ..state import as_vector
from .base import Expected, infer_unbounded_coordinates, pinocchio_unbounded_coordinates

Array = np.ndarray


class UserFormulation:
    """A formulation from functions; only ``inertia`` and ``coriolis`` are required.

    Args:
        robot: the Pinocchio robot of the same physical system (the reference).
        inertia, coriolis: ``M(q)`` and ``C(q, v)`` in your coordinates.
        to_pinocchio: ``(q, v) -> (q_pin, v_pin)``, linear in ``v``; default: identity
            (your coordinates are Pinocchio's), or for a robot with mimic joints and
            ``nq``, ``nv`` its independent ones, the mimic map (Pinocchio's coordinates less
            the mimic joints', ``robot.mimic``).
        integrate: ``(q, v, dt) -> q`` moving along ``v`` (first order suffices);
            default ``pin.integrate`` for Pinocchio coordinates, else through
            ``to_pinocchio``/``from_pinocchio`` when both are given, else ``q + dt v``.
        random_state: ``rng -> (q, v)``; default: the robot's random state mapped with
            ``from_pinocchio`` when given, else normal samples.
        inertia_dot: analytic ``Mdot(q, v)``, compared with finite differences if given.
        unbounded: velocity indices whose coordinates are unbounded (positions);
            default: inferred from the model as for the built-in formulations (the
            vehicle translation and limitless prismatic joints, found through
            ``integrate`` and ``to_pinocchio``: ``base.infer_unbounded_coordinates``).
        singular_configurations: ``q -> [(label, q_singular), ...]``, a known singular
            set near ``q`` (e.g. pitch = +-pi/2 of Euler angles) evaluated exactly by the
            boundedness check.
        restoring: your ``g(q)`` (gravity and buoyancy, left-hand side); default: the robot's
            (``robot.environment``) mapped by ``T^T``.
        damping: your ``D(q, v)`` (``D v_r`` the force on the left); default: the robot's, ``T^T D T``.
    """

    section = "user"
    summary = "user-supplied M and C"
    expected = Expected(consistent=True, bounded=True, skew=True)

    def __init__(self, robot: "Robot", *, inertia: Callable[[Array], Array],  # noqa: F821
                 coriolis: Callable[[Array, Array], Array], name: str = "user",
                 nq: int | None = None, nv: int | None = None,
                 to_pinocchio: Callable[[Array, Array], tuple[Array, Array]] | None = None,
                 from_pinocchio: Callable[[Array, Array | None], tuple[Array, Array | None]] | None = None,
                 integrate: Callable[[Array, Array, float], Array] | None = None,
                 random_state: Callable[[np.random.Generator], tuple[Array, Array]] | None = None,
                 inertia_dot: Callable[[Array, Array], Array] | None = None,
                 unbounded: Sequence[int] | None = None,
                 singular_configurations: Callable[[Array], list[tuple[str, Array]]] | None = None,
                 restoring: Callable[[Array], Array] | None = None,
                 damping: Callable[[Array, Array], Array] | None = None) -> None:
        for label, fn in (("inertia", inertia), ("coriolis", coriolis)):
            if not callable(fn):
                raise InvalidFormulation(f"UserFormulation '{name}': {label} must be callable, "
                                         f"got {type(fn).__name__}")
        self.robot = robot
        self.name = name
        self.nq = int(nq if nq is not None else robot.nq)
        self.nv = int(nv if nv is not None else robot.nv)
        self._inertia, self._coriolis = inertia, coriolis
        mimic = getattr(robot, "mimic", None)
        if mimic is not None and to_pinocchio is None and (self.nq, self.nv) == (robot.nq, robot.nv):
            to_pinocchio, from_pinocchio, integrate = _mimic_maps(robot, from_pinocchio, integrate)
        self._to_pinocchio, self._from_pinocchio = to_pinocchio, from_pinocchio
        self._integrate, self._random_state = integrate, random_state
        self._inertia_dot = inertia_dot
        self._restoring, self._damping = restoring, damping
        if singular_configurations is not None:
            self.singular_configurations = lambda q: [(label, self._q(qs)) for label, qs
                                                      in singular_configurations(self._q(q))]
        same = to_pinocchio is None and self.nq == robot.model.nq and self.nv == robot.model.nv
        self.pinocchio_coordinates = same
        self._unbounded = None if unbounded is None else {int(k): f"coordinate {int(k)}" for k in unbounded}
        if not same and to_pinocchio is None:
            raise InvalidFormulation(f"UserFormulation '{name}': nq={self.nq}, nv={self.nv} differ from "
                                     f"Pinocchio's ({robot.model.nq}, {robot.model.nv}); give to_pinocchio")

    def __repr__(self) -> str:
        return f"<UserFormulation '{self.name}': nq={self.nq}, nv={self.nv}>"

    # --- the protocol -------------------------------------------------------------------
    def inertia(self, q: Array) -> Array:
        return self._matrix(self._inertia(self._q(q)), "inertia")

    def coriolis(self, q: Array, v: Array) -> Array:
        return self._matrix(self._coriolis(self._q(q), self._v(v)), "coriolis")

    def inertia_and_coriolis(self, q: Array, v: Array) -> tuple[Array, Array]:
        """``(inertia(q), coriolis(q, v))``, as the built-in formulations give them."""
        return self.inertia(q), self.coriolis(q, v)

    def inertia_dot(self, q: Array, v: Array) -> Array:
        if self._inertia_dot is None:
            raise NotImplementedError(f"{self.name}: no analytic inertia_dot")
        return self._matrix(self._inertia_dot(self._q(q), self._v(v)), "inertia_dot")

    @property
    def has_inertia_dot(self) -> bool:
        return self._inertia_dot is not None

    def bias(self, q: Array, v: Array) -> Array:
        return self.coriolis(q, v) @ self._v(v)

    def restoring(self, q: Array) -> Array:
        """Yours, or the robot's ``T^T g(q_pin)``."""
        if self._restoring is not None:
            return as_vector(self._restoring(self._q(q)), self.nv, f"{self.name}: restoring(q)")
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        return self.velocity_transform(q).T @ self.robot.environment.restoring(q_pin)

    def damping(self, q: Array, v: Array) -> Array:
        """Yours, or the robot's ``T^T D(q_pin, T v) T``."""
        if self._damping is not None:
            return self._matrix(self._damping(self._q(q), self._v(v)), "damping")
        q_pin, v_pin = self.to_pinocchio(q, v)
        T = self.velocity_transform(q)
        return T.T @ self.robot.environment.damping(q_pin, v_pin) @ T

    def relative_velocity(self, q: Array, v: Array) -> Array:
        """``v - v_c`` with ``T v_c`` the robot's current (least squares when ``T`` is not square)."""
        q_pin, _ = self.to_pinocchio(q, np.zeros(self.nv))
        v_c = self.robot.environment.current_velocity(q_pin)
        if not np.any(v_c):
            return self._v(v)
        return self._v(v) - np.linalg.lstsq(self.velocity_transform(q), v_c, rcond=None)[0]

    def to_pinocchio(self, q: Array, v: Array) -> tuple[Array, Array]:
        if self._to_pinocchio is None:
            return self.robot.state_space.check_q(q), self.robot.state_space.check_v(v)
        q_pin, v_pin = self._to_pinocchio(self._q(q), self._v(v))
        return self.robot.state_space.check_q(q_pin, f"{self.name}: to_pinocchio q"), \
            self.robot.state_space.check_v(v_pin, f"{self.name}: to_pinocchio v")

    def from_pinocchio(self, q: Array, v: Array | None) -> tuple[Array, Array | None]:
        if self._from_pinocchio is not None:          # the user's function gets arrays only
            if v is None:
                return self._from_pinocchio(q, np.zeros(self.robot.model.nv))[0], None
            return self._from_pinocchio(q, v)
        if self.pinocchio_coordinates:
            return q, v
        raise NotImplementedError(f"{self.name}: no from_pinocchio")

    def integrate(self, q: Array, v: Array, dt: float) -> Array:
        q, v = self._q(q), self._v(v)
        if self._integrate is not None:
            return as_vector(self._integrate(q, v, dt), self.nq, f"{self.name}: integrate(q, v, dt)")
        if self.pinocchio_coordinates:
            return pin.integrate(self.robot.model, q, dt * v)
        if self._to_pinocchio is not None and self._from_pinocchio is not None:
            q_pin, v_pin = self.to_pinocchio(q, v)
            return self._q(self.from_pinocchio(pin.integrate(self.robot.model, q_pin, dt * v_pin), None)[0])
        return q + dt * v

    def random_state(self, rng: np.random.Generator) -> tuple[Array, Array]:
        if self._random_state is not None:
            q, v = self._random_state(rng)
            return self._q(q), self._v(v)
        q_pin, _ = self.robot.random_state(rng)
        if self.pinocchio_coordinates:
            return q_pin, rng.normal(size=self.nv)
        q, _ = self.from_pinocchio(q_pin, None)
        return self._q(q), rng.normal(size=self.nv)

    def unbounded_coordinates(self) -> dict[int, str]:
        """Velocity index -> name of the unbounded positions: the ``unbounded`` given, else
        inferred from the model (Pinocchio's own for Pinocchio coordinates)."""
        if self._unbounded is None:
            self._unbounded = (pinocchio_unbounded_coordinates(self.robot.model) if self.pinocchio_coordinates
                               else infer_unbounded_coordinates(self, self.robot.model))
        return dict(self._unbounded)

    @property
    def unbounded(self) -> tuple[int, ...]:
        """The indices of :meth:`unbounded_coordinates`."""
        return tuple(self.unbounded_coordinates())

    def velocity_transform(self, q: Array) -> Array:
        """``T`` (robot nv x nv) from ``to_pinocchio``'s linear velocity map, column by column."""
        if self.pinocchio_coordinates:
            return np.eye(self.nv)
        return np.column_stack([self.to_pinocchio(q, e)[1] for e in np.eye(self.nv)])

    # --- checks -------------------------------------------------------------------------
    def _q(self, q: object) -> Array:
        return as_vector(q, self.nq, f"{self.name}: q")

    def _v(self, v: object) -> Array:
        return as_vector(v, self.nv, f"{self.name}: v")

    def _matrix(self, value: object, what: str) -> Array:
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError) as exc:
            raise InvalidFormulation(f"{self.name}: {what} returned {type(value).__name__}: {exc}") from None
        if arr.shape != (self.nv, self.nv):
            raise InvalidFormulation(f"{self.name}: {what} must return shape ({self.nv}, {self.nv}), "
                                     f"got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise NonFiniteOutput(f"{self.name}: {what} returned NaN or inf", what=what)
        return arr


def _mimic_maps(robot, from_pinocchio, integrate):
    """``to_pinocchio``, ``from_pinocchio``, ``integrate`` of Pinocchio's coordinates less the mimic
    joints' (those given by the user are kept)."""
    red = robot.mimic.reduction()

    def to_pin(q: Array, v: Array) -> tuple[Array, Array]:
        return red.expand_q(q), red.expand_v(v)

    def from_pin(q: Array, v: Array | None) -> tuple[Array, Array | None]:
        return red.reduce_q(q), None if v is None else red.reduce_v(v)

    def move(q: Array, v: Array, dt: float) -> Array:
        return red.reduce_q(pin.integrate(robot.model, red.expand_q(q), dt * red.expand_v(v)))

    return to_pin, from_pinocchio or from_pin, integrate or move
