"""The sampled states of a built-in formulation as stacks: every quantity computed once, in batches.

The checks of one formulation read the same few things at every sampled state: ``M`` and ``C``
(consistency, skew, the boundedness search of its own M), the map to Pinocchio's coordinates
(``v_pin = T v``, ``T = blockdiag(T_b, I)`` for a change of base velocity, the identity for the
paper's coordinates), and Pinocchio's RNEA there. For vmpin's own formulations the states come
from :func:`~vmpin.search.sampling.sample_states` (valid by construction: the state is
checked once, where it is made), so a :class:`StateStack` evaluates each quantity for all states
in one call (``inertia_stack``, ``coriolis_stack``: one compiled call each on the link sums) and
the checks form their residuals on the stacks with numpy. The numbers are those of the
one-state-at-a-time route the checks keep for users' formulations (tests compare both); a
non-finite entry anywhere sends the check back to that route, which names the state.
"""

from __future__ import annotations

from functools import cached_property
from typing import Any

import numpy as np
import pinocchio as pin

from ..formulations.base import Formulation
from ..formulations.reduced import MimicReduced
from ..formulations.velocity_change import VelocityChange
from ..state import integrate_stack


#: Bytes of one stack of nv x nv matrices a check holds at a time: states are taken in parts of
#: at most this (a 240-DoF chain: 36 states a part; nv 12: every state in one), so a check's memory
#: stays a small fraction of Pinocchio's own ``Data`` (``benchmarks/memory.py``).
PART_BYTES = 16 * 2 ** 20


def part_length(nv: int) -> int:
    """States per part: :data:`PART_BYTES` over the bytes of one nv x nv matrix."""
    return max(1, PART_BYTES // (8 * max(nv, 1) ** 2))


def stacks_states(f: Any, robot: Any) -> bool:
    """Whether ``f``'s checks can run on a :class:`StateStack`: one of vmpin's formulations on the
    robot's own coordinates (a mimic reduction, a user's object: one state at a time)."""
    return (isinstance(f, Formulation) and not isinstance(f, MimicReduced) and robot.mimic is None
            and f.nv == robot.model.nv)


class StateStack:
    """``(q, v)`` states and accelerations of built-in formulation ``f`` as arrays, with what the
    checks read at them (each a cached property: computed on first use, once)."""

    def __init__(self, f: Formulation, robot: Any, states, accelerations, *, inertia: np.ndarray | None = None,
                 base_transforms: np.ndarray | None = None, shared: Any = None,
                 arrays: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> None:
        """``arrays``: the states' q, v and accelerations as (n, nq), (n, nv), (n, nv) arrays when the
        caller has them (they are then this stack's own, not copied); else made from ``states``."""
        self.f, self.robot, self.model = f, robot, robot.model
        if arrays is None:
            arrays = (np.array([q for q, _ in states], dtype=float).reshape(len(states), f.nq),
                      np.array([v for _, v in states], dtype=float).reshape(len(states), f.nv),
                      np.array(accelerations, dtype=float).reshape(len(states), f.nv))
        self.qs, self.vs, self.accelerations = arrays
        self.n = len(states)
        self._states, self._accelerations = states, accelerations
        #: the Pinocchio configurations the sampler drew and Pinocchio's M there (the body class's; None
        #: when not formed in one piece, or when the sampler formed the formulation's own M instead, a
        #: change of base velocity's), set by ``sampling.sample_stack``: the boundedness search of that
        #: class starts from them (``checks/boundedness.py``; it forms M itself when None)
        self.sampled_configurations: np.ndarray | None = None
        self.sampled_inertia: np.ndarray | None = None
        #: the check's :class:`~vmpin.search.shared_states.SharedStacks` for a formulation in
        #: Pinocchio's coordinates (whole stacks only: a part or a subset has None)
        self.shared = shared
        if inertia is not None:
            self.__dict__["inertia"] = inertia
        if base_transforms is not None or not _changes_velocity(f):
            self.__dict__["base_transforms"] = base_transforms

    def parts(self) -> list["StateStack"]:
        """The states in parts of at most :func:`part_length` (this stack itself when it is one):
        what the checks iterate over, each part's stacks freed after it."""
        size = part_length(self.f.nv)
        if self.n <= size:
            return [self]
        out = []
        for start in range(0, self.n, size):
            part = slice(start, start + size)
            Tb = self.__dict__.get("base_transforms")
            out.append(StateStack(self.f, self.robot, self._states[part], self._accelerations[part],
                                  base_transforms=None if Tb is None else Tb[part], arrays=self._rows(part)))
        return out

    def subset(self, indices: np.ndarray) -> "StateStack":
        """The states at ``indices`` as a stack of their own."""
        Tb = self.__dict__.get("base_transforms")
        return StateStack(self.f, self.robot, [self._states[i] for i in indices],
                          [self._accelerations[i] for i in indices],
                          base_transforms=None if Tb is None else Tb[indices], arrays=self._rows(indices))

    def _rows(self, rows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Copies of the q, v and acceleration rows ``rows`` (a slice or indices)."""
        return np.array(self.qs[rows]), np.array(self.vs[rows]), np.array(self.accelerations[rows])

    # --- the maps to Pinocchio's coordinates --------------------------------------------
    @cached_property
    def base_transforms(self) -> np.ndarray | None:
        """``T_b`` (n, 6, 6) of each state when ``f`` changes the base velocity, else None (T = I)."""
        return base_transform_stack(self.f, self.qs)

    @cached_property
    def pinocchio_configurations(self) -> np.ndarray:
        """Pinocchio's q of each state (n, nq_pin)."""
        f = self.f
        return f.pinocchio_configuration_stack(self.qs) if isinstance(f, VelocityChange) else self.qs

    @cached_property
    def pinocchio_velocities(self) -> np.ndarray:
        """``v_pin = T v`` of each state (n, nv)."""
        return apply(self.base_transforms, self.vs)

    @cached_property
    def pinocchio_accelerations(self) -> np.ndarray:
        """``T a + Tdot v`` of each state: the Pinocchio acceleration of the sampled ``a``."""
        out = apply(self.base_transforms, self.accelerations)
        if self.base_transforms is not None:
            out[:, :6] += np.einsum("nij,nj->ni", self.f.base_transform_dot_stack(self.qs, self.vs), self.vs[:, :6])
        return out

    def to_formulation(self, forces: np.ndarray) -> np.ndarray:
        """``T^T tau`` of Pinocchio generalized forces (n, nv)."""
        return apply_transpose(self.base_transforms, forces)

    # --- dynamics -----------------------------------------------------------------------
    @cached_property
    def inertia(self) -> np.ndarray:
        """``M`` (n, nv, nv) of ``f`` at each configuration."""
        return self.f.inertia_stack(self.qs)

    @cached_property
    def coriolis(self) -> np.ndarray:
        """``C`` (n, nv, nv) of ``f`` at each state."""
        return self.f.coriolis_stack(self.qs, self.vs)

    @cached_property
    def inertia_dot(self) -> np.ndarray:
        """``f``'s own (analytic) ``Mdot`` (n, nv, nv) at each state; NotImplementedError as
        ``f.inertia_dot``."""
        return self.f.inertia_dot_stack(self.qs, self.vs)

    def inertia_difference(self, ahead: np.ndarray, behind: np.ndarray, denominators: np.ndarray) -> np.ndarray:
        """``(M(ahead[k]) - M(behind[k])) / denominators[k]`` of ``f`` at other configurations (in ``f``'s
        coordinates): one compiled call for the link-sum formulations; once for all the formulations
        that form it with the same function and declare the same M (body and newton-euler)."""
        f = self.f
        if self.shared is None:
            return f.inertia_difference_stack(ahead, behind, denominators)
        what = (type(f).inertia_difference_stack, f.shares_inertia_with or f.name)
        return self.shared.get(what, (ahead, behind, denominators),
                               lambda: f.inertia_difference_stack(ahead, behind, denominators))

    def moved(self, dt: np.ndarray) -> np.ndarray:
        """Each configuration moved along its own velocity for ``dt[k]`` (``f.integrate``: on the
        manifold in Pinocchio's coordinates, one ``pin.integrate`` each)."""
        f, model = self.f, self.model
        if type(f).integrate is Formulation.integrate:        # q is Pinocchio's: integrate T v there
            V = self.pinocchio_velocities
            moved = integrate_stack(model, self.qs, dt[:, None] * V)
            if moved is not None:
                return moved
            return np.array([pin.integrate(model, q, t * v) for q, v, t in zip(self.qs, V, dt)]).reshape(
                self.n, f.nq)
        return f.integrate_stack(self.qs, self.vs, dt)

    def reference_torques(self) -> np.ndarray:
        """Pinocchio's ``rnea(q_pin, T v, T a + Tdot v)`` with gravity off (n, nv), the fluid's
        added-mass wrenches as ``fext`` in a fluid (``dynamics/fluid_rnea.py``); once for the
        formulations in Pinocchio's coordinates (:attr:`shared`: the same states)."""
        Q, V, A = self.pinocchio_configurations, self.pinocchio_velocities, self.pinocchio_accelerations
        if self.shared is not None:
            return self.shared.get("Pinocchio's RNEA", (Q, V, A), lambda: self._reference_torques(Q, V, A))
        return self._reference_torques(Q, V, A)

    def _reference_torques(self, Q: np.ndarray, V: np.ndarray, A: np.ndarray) -> np.ndarray:
        from ..dynamics import Reference

        env = self.robot.environment
        if env.has_added_mass:
            reference = Reference(env, self.robot.data)
            return np.array([reference.torque(q, v, a) for q, v, a in zip(Q, V, A)]).reshape(self.n, self.f.nv)
        model, data = self.model, self.robot.data
        gravity = pin.Motion(model.gravity)
        model.gravity.setZero()                 # the robot's own model: restored below
        out = np.empty((self.n, self.f.nv))
        try:
            for k in range(self.n):
                out[k] = pin.rnea(model, data, Q[k], V[k], A[k])
            return out
        finally:
            model.gravity = gravity


def _changes_velocity(f: Any) -> bool:
    return type(f).velocity_transform is not Formulation.velocity_transform


def base_transform_stack(f: Any, qs: np.ndarray) -> np.ndarray | None:
    """``T_b`` (n, 6, 6) of formulation ``f`` at configurations ``qs``, or None when ``T`` is the identity."""
    if not _changes_velocity(f):
        return None
    if isinstance(f, VelocityChange):
        return f.base_transform_stack(np.asarray(qs, dtype=float))
    raise TypeError(f"{type(f).__name__}: a velocity map other than a change of base velocity is not stacked")


def apply(Tb: np.ndarray | None, x: np.ndarray) -> np.ndarray:
    """``T x`` for each row of ``x`` (n, nv), ``T = blockdiag(Tb[k], I)`` (``Tb`` None: the identity; a copy)."""
    out = np.array(x, dtype=float)
    if Tb is not None:
        out[:, :6] = np.einsum("nij,nj->ni", Tb, x[:, :6])
    return out


def apply_transpose(Tb: np.ndarray | None, y: np.ndarray) -> np.ndarray:
    """``T^T y`` for each row of ``y`` (n, nv)."""
    out = np.array(y, dtype=float)
    if Tb is not None:
        out[:, :6] = np.einsum("nji,nj->ni", Tb, y[:, :6])
    return out


def congruence_diagonal(Tb: np.ndarray | None, M: np.ndarray) -> np.ndarray:
    """``diag(T^T M T)`` (n, nv) of a stack of Pinocchio M."""
    d = np.array(np.diagonal(M, axis1=1, axis2=2))
    if Tb is not None:
        d[:, :6] = np.einsum("nik,nij,njk->nk", Tb, M[:, :6, :6], Tb)
    return d


def scaling_stack(M: np.ndarray, floors: np.ndarray | float = 0.0) -> np.ndarray:
    """:func:`vmpin.checks.rows.scaling` of each matrix of a stack (n, nv)."""
    d = np.array(np.diagonal(M, axis1=1, axis2=2))
    top = np.maximum(np.max(d, axis=1, initial=0.0), 1e-300)
    d = np.where(d > floors, d, top[:, None])
    return 1.0 / np.sqrt(d)


def judged_rows_stack(residual: np.ndarray, terms: np.ndarray, empty: np.ndarray,
                      s: np.ndarray | None = None) -> np.ndarray:
    """:func:`vmpin.checks.rows.judged_rows` of each state of a stack (rows of (n, nv) arrays)."""
    r, t = np.abs(residual), np.asarray(terms, dtype=float)
    if s is not None:
        r, t = r * s, t * s
    some = empty.any(axis=1) & ~empty.all(axis=1)
    if some.any():
        top = np.max(np.where(empty, -np.inf, t), axis=1)
        t = np.where(empty & some[:, None], t + top[:, None], t)
    with np.errstate(divide="ignore", invalid="ignore"):
        e = r / t
    return np.where(r == 0, 0.0, np.where(t > 0, e, np.inf))


def last_argmax(x: np.ndarray) -> int:
    """Index of the last largest entry (the one-state route keeps a later state on a tie)."""
    return len(x) - 1 - int(np.argmax(x[::-1]))


def finite_inputs(outputs: tuple[np.ndarray, ...], inputs: tuple[np.ndarray, ...]) -> bool:
    """Whether every entry of ``inputs`` is finite, read first from ``outputs`` computed from them: in
    the residual rows (``kernels/residuals.py`` and its numpy twins) every entry of every input is
    squared or multiplied into some output's sum, and NaN or inf there makes that output NaN or inf,
    so finite outputs prove finite inputs. The inputs (stacks of nv x nv matrices: at nv 38 and 960
    states, 11 MB each) are read again only when an output is not finite (an overflow of finite
    inputs, or a non-finite entry: then :func:`all_finite` reads the inputs themselves)."""
    return all_finite(*outputs) or all_finite(*inputs)


def all_finite(*arrays: np.ndarray) -> bool:
    """Whether every entry of every array is finite. A finite sum says so without a boolean
    temporary (NaN and inf propagate through a sum); only a sum that is not (a non-finite entry, or
    an overflow of finite ones) is looked at entry by entry."""
    return all(bool(np.isfinite(np.sum(a))) or bool(np.isfinite(a).all()) for a in arrays)


__all__ = ["StateStack", "apply", "apply_transpose", "congruence_diagonal", "finite_inputs",
           "judged_rows_stack", "scaling_stack", "stacks_states"]
