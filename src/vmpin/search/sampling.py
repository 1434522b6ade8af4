"""The states the checks sample: stratified configurations, physical velocities.

Configurations are drawn in Pinocchio's tangent coordinates at the neutral
configuration by Latin hypercube sampling: each coordinate's range is cut into N
equal strata and each stratum holds exactly one of the N samples, so every
interval of width ``2 * range / N`` of every coordinate holds a sample, whatever the
seed. Ranges are the joint limits (:class:`SearchBox`); the vehicle's position is drawn
in a box of half-width ``2 L`` (L the robot's length, ``structure.length_scale``) and
its orientation uniformly on SO(3) (Shoemake's map of three stratified uniforms).
With mimic joints (``models/mimic.py``) every configuration keeps their constraints: the
mimic joint's coordinate follows the one it mimics, whose range is narrowed so that both
stay inside their limits (:meth:`SearchBox.of`).

Velocities and accelerations are physical: for every other state drawn in the
Jacobi-scaled coordinates of the physical M (``T^T M_pin T`` in the formulation's
coordinates, never the formulation's own M), ``v = D^-1/2 z``, ``z ~ N(0, I)`` (equal
kinetic energy per coordinate: the light links move fast), for the others ``z_k`` in
each coordinate's own unit (rad/s, L/s: all move alike); then scaled so the configuration
moves at unit speed (a user formulation's, whose C nothing makes linear in v, at speeds over four
decades, :data:`USER_SPEEDS`). A change of units (m or mm) or of the overall mass only rescales
``v`` as a whole, so the same physical states are sampled.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from ..formulations.base import Formulation, limitless, pinocchio_unbounded_coordinates
from ..joints import kind_of
from ..state import has_free_flyer_root, integrate_stack
from ..structure import angular_dofs, length_scale, pinocchio_inertia


def latin_hypercube(rng: np.random.Generator, n: int, dims: int) -> np.ndarray:
    """(n, dims) in [0, 1): one sample in each of the n strata of every coordinate."""
    strata = np.argsort(rng.random((dims, n)), axis=1).T
    return (strata + rng.random((n, dims))) / n


def shoemake(u: np.ndarray) -> np.ndarray:
    """Unit quaternions (x y z w), uniform on SO(3) for u uniform in [0, 1)^3 (Shoemake 1992)."""
    u1, u2, u3 = u[..., 0], 2 * np.pi * u[..., 1], 2 * np.pi * u[..., 2]
    a, b = np.sqrt(1 - u1), np.sqrt(u1)
    return np.stack([a * np.sin(u2), a * np.cos(u2), b * np.sin(u3), b * np.cos(u3)], axis=-1)


@dataclass
class SearchBox:
    """The range of every tangent coordinate of a Pinocchio model: joint limits where the
    joint has them, ``[-pi, pi]`` for angles without, ``+-2 L`` around 0 for positions
    without bounds (``unbounded``: the vehicle position, limitless prismatic joints). A joint
    whose limits are equal (URDF ``lower = upper``) is locked: its range is that one value."""

    model: pin.Model
    length: float
    lo: np.ndarray
    hi: np.ndarray
    unbounded: dict[int, str]
    limited: np.ndarray                 #: (nv,) the coordinate is a 1-DoF joint with limits
    iq: np.ndarray                      #: (nv,) its q index there, else -1
    free_flyer_root: bool
    angular: np.ndarray = field(repr=False, default=None)  # type: ignore[assignment]
    reduction: Any = None               #: the mimic joints' ``Reduction`` (``models/mimic.py``), or None

    @classmethod
    def of(cls, model: pin.Model, reduction: Any = None) -> "SearchBox":
        """The box of ``model``; with ``reduction`` (``robot.mimic.reduction()``) its
        configurations keep the mimic constraints."""
        L = length_scale(model)
        unbounded = pinocchio_unbounded_coordinates(model, L)
        lo, hi = np.full(model.nv, -np.pi), np.full(model.nv, np.pi)
        limited, iq = np.zeros(model.nv, dtype=bool), np.full(model.nv, -1)
        for j in range(1, model.njoints):
            joint = model.joints[j]
            if joint.nv == 1 and joint.nq == 1:
                a, b = model.lowerPositionLimit[joint.idx_q], model.upperPositionLimit[joint.idx_q]
                # b == a: a joint locked by its limits is a fixed joint, searched at that one value
                if np.isfinite(a) and np.isfinite(b) and b >= a and not limitless(model, j, L):
                    if kind_of(joint).revolute:
                        b = min(b, a + 2 * np.pi)               # one turn covers every angle
                    lo[joint.idx_v], hi[joint.idx_v] = a, b
                    limited[joint.idx_v], iq[joint.idx_v] = True, joint.idx_q
        for k in unbounded:
            lo[k], hi[k] = _window(model, k, L)
        box = cls(model, L, lo, hi, unbounded, limited, iq, has_free_flyer_root(model))
        box.angular = angular_dofs(model)
        if reduction is not None and len(reduction.pairs_v):
            box.reduction = reduction
            box._couple_limits()
        return box

    @classmethod
    def for_robot(cls, robot: Any) -> "SearchBox":
        """The box of ``robot.model`` keeping ``robot.mimic``'s constraints."""
        mimic = getattr(robot, "mimic", None)
        return cls.of(robot.model, mimic.reduction() if mimic is not None else None)

    def _couple_limits(self) -> None:
        """Narrow each mimicked joint's range to where ``k q_a + c`` keeps the mimic joint in its
        limits (left as it is when the two ranges do not meet: the model cannot keep both)."""
        red = self.reduction
        for (m, a), (_, a_q), k, c in zip(red.pairs_v, red.pairs_q, red.multiplier, red.offset):
            if not self.limited[m]:
                continue
            ends = sorted(((self.lo[m] - c) / k, (self.hi[m] - c) / k))
            lo, hi = max(self.lo[a], ends[0]), min(self.hi[a], ends[1])
            if lo < hi:
                self.lo[a], self.hi[a] = lo, hi
                self.limited[a], self.iq[a] = True, a_q

    def constrained(self, q: np.ndarray) -> np.ndarray:
        """``q`` with every mimic joint's coordinate set from the joint it mimics."""
        red = self.reduction
        return q if red is None else red.expand_q(red.reduce_q(q))

    def configurations(self, u: np.ndarray) -> list[np.ndarray]:
        """Pinocchio configurations of points ``u`` in [0, 1)^nv of the box (for a free-flyer
        root, u[:, 0:3] place the vehicle in its box and u[:, 3:6] orient it uniformly)."""
        xi = self.lo + (self.hi - self.lo) * u
        neutral, model = pin.neutral(self.model), self.model
        steps = np.array(xi, dtype=float)
        if self.free_flyer_root:
            steps[:, :6] = 0.0
            poses = np.concatenate([xi[:, :3], shoemake(u[:, 3:6])], axis=1)
        moved = integrate_stack(model, np.tile(neutral, (len(steps), 1)), steps)   # None: a joint it does not map
        if moved is None:
            moved = np.array([pin.integrate(model, neutral, step) for step in steps]).reshape(len(steps), model.nq)
        if self.free_flyer_root:
            moved[:, :7] = poses
        out = list(moved)
        return out if self.reduction is None else [self.constrained(q) for q in out]

    def clip(self, q: np.ndarray) -> np.ndarray:
        """``q`` with every limited joint inside its limits (the projection of a search step)."""
        idx = self.iq[self.limited]
        q = q.copy()
        q[idx] = np.clip(q[idx], self.lo[self.limited], self.hi[self.limited])
        return self.constrained(q)

    def speed(self, v_pin: np.ndarray) -> float:
        """How fast a Pinocchio velocity moves the configuration: rad/s for angles, L/s for positions."""
        return float(self.speeds(np.asarray(v_pin)[:, None])[0])

    def speeds(self, V: np.ndarray) -> np.ndarray:
        """:meth:`speed` of each column of ``V`` (nv x k)."""
        V = np.abs(V)
        angles = np.max(V[self.angular], axis=0, initial=0.0)
        return np.maximum(angles, np.max(V[~self.angular], axis=0, initial=0.0) / self.length)


def _window(model: pin.Model, k: int, L: float) -> tuple[float, float]:
    """Where an unbounded position is sampled: ``+-2 L`` around 0, inside its limits if it has any."""
    a, b = -np.inf, np.inf
    for j in range(2, model.njoints):
        joint = model.joints[j]
        if joint.idx_v == k and joint.nq == 1:
            a, b = model.lowerPositionLimit[joint.idx_q], model.upperPositionLimit[joint.idx_q]
    lo, hi = max(-2 * L, a), min(2 * L, b)
    return (lo, hi) if hi > lo else (a, a + 4 * L) if np.isfinite(a) else (b - 4 * L, b)


def physical_rates(box: SearchBox, M_phys: np.ndarray, T: np.ndarray, z: np.ndarray, jacobi: bool = True) -> np.ndarray:
    """Rates in the formulation's coordinates, scaled to unit configuration speed as a whole.
    ``jacobi``: ``D^-1/2 z`` (D = diag of the physical M there: every coordinate with the same
    kinetic energy, so light links move fast); else ``z_k`` in each coordinate's own speed unit
    (rad/s, L/s: heavy and light coordinates move alike). A coordinate without inertia moves
    at its own unit speed in both."""
    d = np.diagonal(M_phys)
    unit = np.maximum(box.speeds(T), 1e-300)
    v = z / unit
    if jacobi:
        massive = d > 0
        v[massive] = z[massive] / np.sqrt(d[massive])
    speed = box.speed(T @ v)
    return v / speed if speed > 0 else v


#: Configuration speeds a user formulation's states cycle through (rad/s, L/s): unit speed tests
#: only a C linear in v, so a user's C, which nothing makes linear, is tested over four decades
#: (issue 25: a C exact below |v| = 1.5 and wrong by 0.67 at 3 passed at unit speed).
USER_SPEEDS = (1e-2, 1e-1, 1.0, 1e1, 1e2)


def coverage(n: int, how: str, box: SearchBox | None) -> dict[str, Any]:
    """What a set of sampled states covers, for the report."""
    if box is None:
        return {"states": n, "sampler": how}
    spans = {k: float(box.hi[k] - box.lo[k]) for k in range(box.model.nv)}
    return {"states": n, "sampler": how,
            "guarantee": f"every interval of width 2*range/{n} of each joint coordinate holds a sample",
            "widest_gap_rad": max((2 * s / n for k, s in spans.items() if box.angular[k] and k >= 6), default=0.0),
            "vehicle_box_half_width": 2 * box.length if box.free_flyer_root else None}


def sample_states(f, robot, box: SearchBox, n: int, rng: np.random.Generator) \
        -> tuple[list[tuple[np.ndarray, np.ndarray]], list[np.ndarray], dict[str, Any]]:
    """``n`` states ``(q, v)`` of ``f``, an acceleration for each, and their coverage.

    Configurations are stratified (Latin hypercube in Pinocchio's coordinates, mapped by
    ``from_pinocchio``) unless ``f`` brings its own sampler (a user's ``random_state``) or
    ``from_pinocchio`` does not map back to the same physical configuration; velocities
    and accelerations are physical (:func:`physical_rates`)."""
    return sample_stack(f, robot, box, n, rng)[:3]


def sample_stack(f, robot, box: SearchBox, n: int, rng: np.random.Generator, *, shared: Any = None) \
        -> tuple[list[tuple[np.ndarray, np.ndarray]], list[np.ndarray], dict[str, Any], Any]:
    """:func:`sample_states` and, for vmpin's own formulations (``state_stack.stacks_states``), the
    states as a :class:`~vmpin.search.state_stack.StateStack` (else None): the same numbers, the
    physical M of all states in one compiled call. ``shared`` (a check's
    :class:`~vmpin.search.shared_states.SharedStacks`): the stacks the formulations in Pinocchio's
    coordinates compute alike, formed once."""
    from .shared_states import in_pinocchio_coordinates
    from .state_stack import stacks_states

    stratified = _stratifies(f, robot, box, rng)
    if stratified and stacks_states(f, robot):
        if shared is not None and in_pinocchio_coordinates(f, robot):
            # one draw for the formulations in Pinocchio's coordinates (shared_states.py): their
            # generators start alike (states_seed), so the first one's draw is every one's, to the bit
            what = ("the sampled states", id(box), n, repr(rng.bit_generator.state))
            drawn = shared.get(what, (), lambda: _stratified_draw(f, robot, box, n, rng, shared))
            return _stack_of(f, robot, drawn, shared, copy=True)
        return _stack_of(f, robot, _stratified_draw(f, robot, box, n, rng, shared), shared)
    if stratified:
        qs = [f.from_pinocchio(q, None)[0] for q in box.configurations(latin_hypercube(rng, n, box.model.nv))]
        how = _stratified(box)
    else:
        qs = [f.random_state(rng)[0] for _ in range(n)]
        how = "the formulation's own random_state (not stratified)"
    inertia = pinocchio_inertia(robot)
    states, accelerations = [], []
    for i, q in enumerate(qs):
        z, w = rng.normal(size=f.nv), rng.normal(size=f.nv)
        try:
            T = np.asarray(f.velocity_transform(q), dtype=float)
            q_pin = f.to_pinocchio(q, np.zeros(f.nv))[0]
            M_phys = T.T @ inertia(q_pin) @ T
            if not np.all(np.isfinite(M_phys)):
                raise ValueError
            jacobi = i % 2 == 0                       # every other state: equal energies, then equal speeds
            states.append((q, physical_rates(box, M_phys, T, z, jacobi)))
            accelerations.append(physical_rates(box, M_phys, T, w, jacobi))
        except Exception:          # noqa: BLE001 - a user's map that fails here fails its checks with a reason
            states.append((q, z))
            accelerations.append(w)
    covered = coverage(n, how, box if stratified else None)
    if not isinstance(f, Formulation):                 # a user's C: speeds over decades
        states = [(q, v * USER_SPEEDS[i % len(USER_SPEEDS)]) for i, (q, v) in enumerate(states)]
        covered["speeds"] = f"configuration speeds {USER_SPEEDS[0]:g} .. {USER_SPEEDS[-1]:g} (cycled over the states)"
    return states, accelerations, covered, None


def _stratified(box: SearchBox) -> str:
    """How stratified states were drawn, for the report."""
    return "Latin hypercube over the joint limits (Pinocchio coordinates)" + \
        (", vehicle pose uniform" if box.free_flyer_root else "")


def _stratified_draw(f, robot, box: SearchBox, n: int, rng: np.random.Generator, shared: Any) -> "_Draw":
    """The stratified draw of :func:`sample_stack` for one of vmpin's own formulations: the Latin
    hypercube mapped without checking the configurations again (valid by construction), the rates."""
    q_pins = box.configurations(latin_hypercube(rng, n, box.model.nv))
    return _stacked_draw(f, robot, box, q_pins, list(f.configurations_from_pinocchio(np.array(q_pins))), rng,
                         coverage(n, _stratified(box), box), shared)


@dataclass
class _Draw:
    """What :func:`_stacked_draw` drew and formed: the states, their coverage, the Pinocchio
    configurations and the M stacks the stack keeps (``own``: the formulation's own ``T^T M T``)."""

    qs: np.ndarray                      #: (n, nq): the formulation's configurations
    rates: np.ndarray                   #: (2, n, nv): the velocities, then the accelerations
    covered: dict[str, Any]
    Q: np.ndarray
    Tb: np.ndarray | None
    M_pin: np.ndarray | None
    M_own: np.ndarray | None


def _stacked_draw(f, robot, box: SearchBox, q_pins: list[np.ndarray], qs: list[np.ndarray],
                  rng: np.random.Generator, covered: dict[str, Any], shared: Any = None) -> _Draw:
    """The loop of :func:`sample_stack` for all states at once (a built-in formulation): the physical
    M of every configuration in one call (the body formulation's link sums: Pinocchio's CRBA with the
    fluid's added mass, as :func:`~vmpin.structure.pinocchio_inertia`; for a change of base velocity
    its own ``T^T M T``, whose diagonal is what the rates read), then :func:`physical_rates` row by
    row in numpy. The generator is drawn in the loop's order (z, w per state). For a formulation in
    Pinocchio's coordinates (``shared_states.py``) the robot's M and the stacks its checks share are
    held in ``shared`` (one part only: memory stays bounded)."""
    from .shared_states import in_pinocchio_coordinates
    from ..formulations.velocity_change import VelocityChange
    from .state_stack import apply, base_transform_stack, congruence_diagonal, part_length

    n, nv = len(qs), f.nv
    draws = rng.normal(size=(n, 2, nv))
    body = robot.formulation("body")
    Qf = np.array(qs, dtype=float).reshape(n, f.nq)
    Tb = base_transform_stack(f, Qf)
    size, Q = part_length(nv), np.array(q_pins)
    # a change of base velocity's own M is T^T M_pin T (velocity_change.py): its diagonal is d, and
    # the stack keeps it for the checks (one M stack, not Pinocchio's and then the formulation's)
    own = Tb is not None and n <= size and isinstance(f, VelocityChange)
    M_own = f.inertia_stack(Qf) if own else None
    common = shared if shared is not None and n <= size and in_pinocchio_coordinates(f, robot) else None
    if common is not None:                              # one M for the samplers of body, newton-euler, pinocchio
        M_pin = common.get("the robot's M", (Q,), lambda: body.inertia_stack(Q))
    else:
        M_pin = body.inertia_stack(Q) if n <= size and not own else None    # kept for the checks when it is one part
    if M_own is not None:
        d = np.array(np.diagonal(M_own, axis1=1, axis2=2))
    else:
        d = congruence_diagonal(Tb, M_pin) if M_pin is not None else np.concatenate(
            [congruence_diagonal(None if Tb is None else Tb[k:k + size], body.inertia_stack(Q[k:k + size]))
             for k in range(0, n, size)])
    unit = np.tile(np.where(box.angular, 1.0, 1.0 / box.length), (n, 1))   # speeds of T's columns
    if Tb is not None:
        top = np.abs(Tb)
        angles = np.max(top[:, box.angular[:6], :], axis=1, initial=0.0)
        unit[:, :6] = np.maximum(angles, np.max(top[:, ~box.angular[:6], :], axis=1, initial=0.0) / box.length)
    unit = np.maximum(unit, 1e-300)
    good = np.isfinite(d).all(axis=1)
    jacobi = (np.arange(n) % 2 == 0)[:, None]          # every other state: equal energies, then equal speeds
    rates = np.empty((2, n, nv))
    for i, z in enumerate((draws[:, 0], draws[:, 1])):
        v = z / unit
        massive = jacobi & (d > 0)
        v = np.where(massive, z / np.sqrt(np.where(massive, d, 1.0)), v)
        speed = box.speeds(apply(Tb, v).T)
        rates[i] = np.where(good[:, None], np.where((speed > 0)[:, None], v / np.where(speed > 0, speed, 1.0)[:, None],
                                                    v), z)
    return _Draw(Qf, rates, covered, Q, Tb, M_pin, M_own)


def _stack_of(f, robot, drawn: _Draw, shared: Any, copy: bool = False):
    """:func:`sample_stack`'s four results for ``f`` from a draw: its own, or with ``copy`` its
    family's, whose arrays are then copied (no formulation's checks can change another's states).
    The states' vectors are rows of the stack's arrays (nothing in the checks writes to either),
    so no array is made twice: at 960 states each copy is a fresh mapping of a few hundred KB, and
    on this machine page faults were a visible part of a check."""
    from ..formulations.base import robots_own
    from ..formulations.body import BodyFormulation
    from .shared_states import in_pinocchio_coordinates
    from .state_stack import StateStack, part_length

    Qf, rates = (drawn.qs.copy(), drawn.rates.copy()) if copy else (drawn.qs, drawn.rates)
    qs = list(Qf)
    states = [(q, rates[0][k]) for k, q in enumerate(qs)]
    accelerations = list(rates[1])
    common = shared if shared is not None and len(qs) <= part_length(f.nv) and in_pinocchio_coordinates(f, robot) \
        else None
    own, M_pin = drawn.M_own is not None, drawn.M_pin
    same = (M_pin is not None and drawn.Tb is None and type(f).inertia_stack is BodyFormulation.inertia_stack
            and f.nq == robot.model.nq and robots_own(f, robot))     # not one made with other link inertias
    stack = StateStack(f, robot, states, accelerations, inertia=drawn.M_own if own else M_pin if same else None,
                       base_transforms=drawn.Tb, shared=common, arrays=(Qf, rates[0], rates[1]))
    stack.sampled_configurations, stack.sampled_inertia = drawn.Q, M_pin
    return states, accelerations, dict(drawn.covered), stack


def _stratifies(f, robot, box: SearchBox, rng: np.random.Generator) -> bool:
    """Whether ``f``'s states can be drawn from stratified Pinocchio configurations: it has no
    sampler of its own and ``to_pinocchio(from_pinocchio(q))`` gives back ``q``."""
    if getattr(f, "_random_state", None) is not None:
        return False
    probe = np.random.default_rng(rng.integers(2**32))
    for q_pin in box.configurations(probe.random((3, box.model.nv))):
        try:
            back = f.to_pinocchio(f.from_pinocchio(q_pin, None)[0], np.zeros(f.nv))[0]
            if np.linalg.norm(pin.difference(robot.model, q_pin, np.asarray(back, dtype=float))) > 1e-8:
                return False
        except Exception:          # noqa: BLE001 - NotImplementedError, a singular map, a user's error
            return False
    return True
