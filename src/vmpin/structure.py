"""What the link inertias say about M, judged without units.

M = sum_i P_i^T I_i P_i (+ armature), paper eq. (6). If every link's 6x6 spatial
inertia I_i is positive definite, M(q) is positive definite at every q:
``v^T M v = sum_i |P_i v|^2_{I_i} = 0`` forces every link twist to zero, hence every
joint rate to zero by induction from the root (each joint's motion subspace has full
column rank). Where links are not positive definite (point masses, massless links,
thin rods), a null vector of M can only live on a :class:`JointGroup`: a connected
run of such links plus the joints of their first positive-definite descendants. M is
singular exactly where the principal block of one group is, and that depends only on
the angles of the joints *inside* the run (the run hangs from a link whose twist is
zero, and a joint's own angle does not change the span of its motion subspace).

In a fluid each link's inertia is ``I_i + A_i`` (``A_i`` its added mass, positive
semidefinite: ``vmpin.dynamics``), and the same argument runs on those: a massless float
with added mass is a body, a link is judged on ``I_i + A_i`` (:func:`link_inertia`). A joint
with armature (rotor inertia ``a_k > 0`` on M's diagonal) cannot carry a null vector either,
so its DoF leaves its group.

Everything here is invariant to the units (m or mm) and to mass ratios:

- :func:`length_scale` is a length of the robot itself;
- a link is positive definite when ``m_i > 0`` and the eigenvalues of its rotational
  inertia about its centre of mass exceed ``SINGULAR_TOL * m_i * L^2`` (with added mass:
  the translational block and its Schur complement, :func:`deficiency`);
- singularity of a matrix is judged on its Jacobi scaling ``D^-1/2 M D^-1/2``
  (``D = diag M``), invariant to any diagonal change of units and to the overall mass.

:data:`SINGULAR_TOL` is the one threshold of singularity: the loader's warning
(``models/validate/model.py``) and the checker (``checks/``) both use it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .joints import kind_of

#: A Jacobi-scaled matrix whose smallest eigenvalue is at most this is singular (the
#: scaled matrix has unit diagonal, so this is 1/cond up to a factor nv); a link whose
#: rotational inertia has an eigenvalue at most this times ``m L^2`` is a point or a line.
#: 1e-10 sits six orders above double round-off (~1e-16 relative, amplified by nv and the
#: conditioning of the sums) and far below any designed body (a 1 m robot's rod of radius
#: 10 micrometres is still a body).
SINGULAR_TOL = 1e-10

#: A prismatic range beyond this many robot lengths is a placeholder for "no limits"
#: (``formulations.base.limitless``): M is then judged unbounded along it.
LIMITLESS_RANGE = 1e6


def neutral_placements(model: pin.Model) -> list[pin.SE3]:
    """The joints' world placements at the neutral configuration (``data.oMi`` after
    ``pin.forwardKinematics``), joint by joint from each joint's own data: no ``pin.Data``,
    whose size is cubic in nv (861 MB at nv 240), for a few placements."""
    q = pin.neutral(model)
    placements = [pin.SE3.Identity()]
    for i in range(1, model.njoints):
        joint = model.joints[i]
        joint_data = joint.createData()
        joint.calc(joint_data, q)
        placements.append(placements[model.parents[i]] * model.jointPlacements[i] * joint_data.M)
    return placements


def length_scale(model: pin.Model) -> float:
    """L: the largest of the joint origins' and centres of mass' distances from the root
    at the neutral configuration and of the links' radii of gyration (model units).
    1.0 for a robot with no extent at all (every body a point at the origin)."""
    oM = neutral_placements(model)
    L = 0.0
    for i in range(1, model.njoints):
        inertia, placement = model.inertias[i], oM[i]
        L = max(L, float(np.linalg.norm(placement.translation)), float(np.linalg.norm(placement.act(inertia.lever))))
        if inertia.mass > 0:
            L = max(L, float(np.sqrt(max(np.linalg.eigvalsh(inertia.inertia)[-1], 0.0) / inertia.mass)))
    return L if L > 0 and np.isfinite(L) else 1.0


@dataclass(frozen=True)
class DeficientLink:
    """A link whose spatial inertia is not positive definite."""

    joint: int          #: the Pinocchio joint carrying it
    name: str           #: that joint's name
    kind: str           #: "massless", "no mass", "point mass", "thin" or "flat"
    mass: float         #: the rigid body's mass (the fluid's added mass not counted)


#: The fluid's added mass of each link: Pinocchio joint id -> 6 x 6 ``A_i`` in that joint's frame
#: (``vmpin.dynamics``; positive semidefinite, added to the link's ``I_i`` in M).
AddedMass = Mapping[int, np.ndarray]


def link_inertia(model: pin.Model, joint: int, added: AddedMass | None = None) -> np.ndarray:
    """The generalized 6 x 6 inertia of the link on ``joint`` in its frame (linear first):
    ``I_i + A_i`` (``A_i`` the fluid's added mass, if any). ``M = sum_i P_i^T (I_i + A_i) P_i``."""
    K = np.asarray(model.inertias[joint].matrix(), dtype=float)
    return K + added[joint] if added and joint in added else K


def deficiency(K: np.ndarray, L: float) -> str | None:
    """None if the 6 x 6 inertia ``K`` is positive definite, else what it lacks, judged without
    units: the translational block ``K_ll`` (``m I`` for a rigid body) against its largest
    eigenvalue ``m``, and the rotational inertia about the centre, the Schur complement
    ``K_aa - K_al K_ll^-1 K_la`` (``I_c`` for a rigid body), against ``SINGULAR_TOL m L^2``."""
    mu = np.linalg.eigvalsh(K[:3, :3])
    m = float(mu[-1])
    if not m > 0:
        return "massless" if not np.any(np.linalg.eigvalsh(K[3:, 3:]) > 0) else "no mass"
    if mu[0] <= SINGULAR_TOL * m:
        return "no mass"
    schur = K[3:, 3:] - K[3:, :3] @ np.linalg.solve(K[:3, :3], K[:3, 3:])
    zero = int(np.sum(np.linalg.eigvalsh(0.5 * (schur + schur.T)) <= SINGULAR_TOL * m * L * L))
    return None if zero == 0 else {3: "point mass", 1: "thin"}.get(zero, "flat")


def deficient_links(model: pin.Model, L: float | None = None, added: AddedMass | None = None) -> list[DeficientLink]:
    """The links (by joint) whose generalized inertia ``I_i + A_i`` is not positive definite,
    judged against ``m_i L^2`` (:func:`deficiency`)."""
    L = length_scale(model) if L is None else L
    out = []
    for j in range(1, model.njoints):
        kind = deficiency(link_inertia(model, j, added), L)
        if kind is not None:
            out.append(DeficientLink(j, model.names[j], kind, float(model.inertias[j].mass)))
    return out


@dataclass(frozen=True)
class JointGroup:
    """Where a null vector of M can live: a connected run of links that are not positive
    definite (``links``) and their first positive-definite descendants (``terminals``)."""

    links: tuple[int, ...]          #: joint ids carrying the run's links, root first
    terminals: tuple[int, ...]      #: joint ids of the first positive-definite descendants
    internal: tuple[int, ...]       #: joints whose angles decide whether the group loses rank
    dofs: tuple[int, ...]           #: velocity indices of the group (joints with armature left out)

    def names(self, model: pin.Model) -> list[str]:
        return [model.names[j] for j in self.links + self.terminals]


def joint_groups(model: pin.Model, deficient: list[DeficientLink]) -> list[JointGroup]:
    """The :class:`JointGroup` of each connected run of ``deficient`` links."""
    bad = {d.joint for d in deficient}
    runs: dict[int, list[int]] = {}
    for j in sorted(bad):
        root = j
        while model.parents[root] in bad:
            root = model.parents[root]
        runs.setdefault(root, []).append(j)
    armature = np.asarray(model.armature, dtype=float)
    groups = []
    for root, links in runs.items():
        members = set(links)
        terminals = [k for k in range(1, model.njoints) if k not in bad and model.parents[k] in members]
        internal = [j for j in links if model.parents[j] in members]
        # a joint whose own angle may change the span of its motion subspace is searched over too
        internal += [k for k in terminals if not kind_of(model.joints[k]).span_invariant]
        dofs = [iv for j in links + terminals
                for iv in range(model.joints[j].idx_v, model.joints[j].idx_v + model.joints[j].nv)
                if armature[iv] <= 0]
        groups.append(JointGroup(tuple(links), tuple(terminals), tuple(sorted(internal)), tuple(dofs)))
    return groups


def pinocchio_inertia(robot) -> Callable[[np.ndarray], np.ndarray]:
    """``q_pin -> M``: the physical M of ``robot`` in Pinocchio's coordinates (all of
    ``robot.model``'s, mimic joints included), ``crba`` (with armature) plus the fluid's
    ``M_A = sum_i P_i^T A_i P_i`` when ``robot.environment`` has added mass."""
    model = robot.model
    data = robot.data                      # the robot's own (crba returns a copy of data.M)
    env = getattr(robot, "environment", None)
    if env is None or not env.has_added_mass:
        return lambda q: pin.crba(model, data, q)
    return lambda q: pin.crba(model, data, q) + env.added_inertia_at(q)


def added_mass_of(robot) -> dict[int, np.ndarray]:
    """:data:`AddedMass` of ``robot`` (empty in vacuum)."""
    env = getattr(robot, "environment", None)
    if env is None or not env.has_added_mass:
        return {}
    return {int(k) + 1: np.asarray(A) for k, A in zip(env.added_links, env.added_mass)}


def angular_dofs(model: pin.Model) -> np.ndarray:
    """Per velocity index, whether it is a rotation (rad) rather than a translation (length)."""
    out = np.ones(model.nv, dtype=bool)
    for j in range(1, model.njoints):
        joint = model.joints[j]
        for k in kind_of(joint).lengths:
            out[joint.idx_v + k] = False
    return out


def diagonal_floors(model: pin.Model, L: float | None = None, added: AddedMass | None = None) -> np.ndarray:
    """Per velocity index, the size below which a diagonal entry of Pinocchio's M is round-off
    of zero: ``64 eps`` times the mass that DoF moves (its subtree, with the fluid's added mass),
    times ``L^2`` for a rotation. Relative to the subtree, so a light link is never taken for a
    massless one."""
    L = length_scale(model) if L is None else L
    masses = [float(np.linalg.eigvalsh(link_inertia(model, k, added)[:3, :3])[-1]) if k else 0.0
              for k in range(model.njoints)]
    floors = np.zeros(model.nv)
    for j in range(1, model.njoints):
        joint = model.joints[j]
        moved = sum(masses[k] for k in model.subtrees[j])
        floors[joint.idx_v:joint.idx_v + joint.nv] = 64 * np.finfo(float).eps * moved
    return floors * np.where(angular_dofs(model), L * L, 1.0)


def jacobi_scaled(M: np.ndarray, floors: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(D^-1/2 M D^-1/2, no_inertia)`` for one matrix or a stack; a diagonal entry at or
    below ``floors`` (default 0) has no inertia: its row and column are set to zero and
    ``no_inertia`` marks it (M, being positive semi-definite, is singular there)."""
    d = np.diagonal(M, axis1=-2, axis2=-1)
    zero = ~(d > (0.0 if floors is None else floors))
    s = np.where(zero, 0.0, 1.0 / np.sqrt(np.where(zero, 1.0, d)))
    S = M * s[..., :, None]
    S *= s[..., None, :]                      # in place: one stack allocated, not two (the same products)
    return S, zero


def scaled_min_eigenvalue(M: np.ndarray, floors: np.ndarray | None = None) -> np.ndarray | float:
    """Smallest eigenvalue of the Jacobi-scaled M (0 where a DoF has no inertia), for one
    matrix or a stack: the unit- and mass-ratio-invariant measure of singularity."""
    S, zero = jacobi_scaled(M, floors)
    if S.shape[-1] == 0:
        return np.ones(S.shape[:-2]) if S.ndim > 2 else 1.0
    lam = np.linalg.eigvalsh(S)[..., 0]
    lam = np.where(zero.any(axis=-1), 0.0, lam)
    return float(lam) if np.ndim(lam) == 0 else lam
