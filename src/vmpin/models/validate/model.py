"""Checks of the built :class:`pinocchio.Model`: a singular joint-space inertia
matrix M (massless bodies leaving a joint with no inertia behind it).

Singularity is judged as the checker judges it (``vmpin.structure``): on the
Jacobi-scaled ``D^-1/2 M D^-1/2`` against the one threshold ``SINGULAR_TOL``, with a
diagonal entry below the round-off of its own subtree taken as zero; so millimetres
and metres, or a 1e-9 kg link on a heavy vehicle, get the same answer."""

from __future__ import annotations

import numpy as np

from vmpin.errors import InvalidModel, SingularInertia
from vmpin.joints import is_free_flyer
from vmpin.structure import diagonal_floors, jacobi_scaled

from .limits import SINGULAR_REL_TOL
from .messages import _name


def check_model(model, source: str, *, samples: int = 2, seed: int = 0) -> None:
    """Raise if the joint-space inertia matrix of a built model is singular.

    M is computed with :func:`pinocchio.crba` at ``samples`` generic
    configurations (see :func:`_sample_configurations`). Joints are named when
    their own diagonal block of M, which is ``S^T Ycrb S`` (the joint's motion
    subspace against the composite inertia of the subtree it moves), is
    singular; otherwise the joints spanning the null space of M are named.
    Only a singularity present at every sample is reported, so an unlucky
    configuration cannot trigger it.

    Raises:
        SingularInertia: M is singular, naming the joint(s) and DoF indices.
        InvalidModel: M has NaN/inf or a clearly negative eigenvalue.
    """
    findings = [_singularity(model, m, source) for m in _mass_matrices(model, samples, seed)]
    if findings and all(f is not None for f in findings):
        raise findings[0]


def singular_joints(model, *, samples: int = 2, seed: int = 0) -> list[int]:
    """Joints whose diagonal block of M is singular at every sample.

    These are the joints with no inertia behind them (e.g. a gripper finger
    whose link has no ``<inertial>``). A loader may lock them with
    :func:`pinocchio.buildReducedModel` to get a regular M. The vehicle (a
    free-flyer attached to the universe) is never listed: locking it would
    leave no free-floating robot, so a massless vehicle stays an error of
    :func:`check_model`.
    """
    found: set[int] | None = None
    for mass_matrix in _mass_matrices(model, samples, seed):
        here = set(_singular_blocks(model, mass_matrix))
        found = here if found is None else found & here
    return sorted(j for j in found or () if not _is_vehicle(model, j))


def _is_vehicle(model, joint: int) -> bool:
    return model.parents[joint] == 0 and is_free_flyer(model, joint)


def _mass_matrices(model, samples: int, seed: int) -> list[np.ndarray]:
    """M at generic configurations: base pose and joints drawn from a seeded
    normal distribution, mapped onto the manifold with :func:`pinocchio.integrate`
    (``randomConfiguration`` would give inf for a free-flyer's translation)."""
    import pinocchio as pin

    rng = np.random.default_rng(seed)
    data = model.createData()
    matrices = []
    for _ in range(max(1, samples)):
        q = pin.integrate(model, pin.neutral(model), rng.standard_normal(model.nv))
        matrices.append(np.array(pin.crba(model, data, q)))
    return matrices


def _singular_blocks(model, mass_matrix: np.ndarray) -> dict[int, tuple[int, float]]:
    """joint id -> (DoF index of the null direction, scaled block eigenvalue) for singular blocks."""
    floors = diagonal_floors(model)
    found = {}
    for j in range(1, model.njoints):
        iv, nv = model.idx_vs[j], model.nvs[j]
        if nv == 0:
            continue
        scaled, zero = jacobi_scaled(mass_matrix[iv:iv + nv, iv:iv + nv], floors[iv:iv + nv])
        if zero.any():
            found[j] = (iv + int(np.argmax(zero)), 0.0)
            continue
        w, u = np.linalg.eigh(scaled)
        if w[0] <= SINGULAR_REL_TOL:
            found[j] = (iv + int(np.argmax(np.abs(u[:, 0]))), float(w[0]))
    return found


def _singularity(model, mass_matrix: np.ndarray, source: str) -> Exception | None:
    """The error M deserves at one configuration, or None if it is regular."""
    if mass_matrix.size == 0:
        return None
    if not np.all(np.isfinite(mass_matrix)):
        return InvalidModel("inertia matrix M has NaN or inf entries", file=source)
    raw, raw_vectors = np.linalg.eigh(mass_matrix)
    largest = float(raw[-1])
    if largest > 0 and raw[0] < -1e-9 * largest:
        return InvalidModel(f"inertia matrix M is not positive definite (eigenvalue "
                            f"{raw[0]:.3g}, joints {_joints(model, raw_vectors[:, 0])})",
                            file=source)
    if largest <= 0:
        return SingularInertia(f"{source}: the robot has no mass and no inertia at all "
                               f"(largest eigenvalue of M {largest:.3g}): joint "
                               f"{_name(model.names[1])} has no inertia behind it",
                               joints=[model.names[1]], source=source)
    scaled, zero = jacobi_scaled(mass_matrix, diagonal_floors(model))
    eigenvalues, vectors = np.linalg.eigh(scaled)
    if eigenvalues[0] < -1e-9:
        return InvalidModel(f"inertia matrix M is not positive definite (scaled eigenvalue "
                            f"{eigenvalues[0]:.3g}, joints {_joints(model, vectors[:, 0])})",
                            file=source)
    blocks = _singular_blocks(model, mass_matrix)
    if blocks:
        named = [f"{_name(model.names[j])} (DoF {dof})" for j, (dof, _) in sorted(blocks.items())]
        names = ", ".join(named[:8]) + (f" and {len(named) - 8} more" if len(named) > 8 else "")
        they = "it" if len(blocks) == 1 else "them"
        return SingularInertia(
            f"{source}: joint{'s' if len(blocks) > 1 else ''} {names}: no inertia behind "
            f"{they}, the bodies moved are massless along the joint's motion "
            f"(scaled block eigenvalue {min(w for _, w in blocks.values()):.3g}); M is singular",
            joints=[model.names[j] for j in sorted(blocks)], source=source)
    if zero.any() or eigenvalues[0] <= SINGULAR_REL_TOL:
        vector = zero.astype(float) if zero.any() else vectors[:, 0]
        return SingularInertia(
            f"{source}: inertia matrix M is singular (scaled eigenvalue {max(eigenvalues[0], 0.0):.3g}, "
            f"at most {SINGULAR_REL_TOL:g}): joints {_joints(model, vector)} move together "
            f"with no inertia (massless bodies between them)",
            joints=[model.names[j] for j, _ in _carriers(model, vector)], source=source)
    return None


def _joints(model, vector: np.ndarray) -> str:
    """Name the joints carrying a null vector's weight, with their DoF indices."""
    parts = [f"{_name(model.names[j])} (DoF {', '.join(map(str, dofs))})" for j, dofs in _carriers(model, vector)]
    return " and ".join(parts) if parts else "(none)"


def _carriers(model, vector: np.ndarray) -> list[tuple[int, list[int]]]:
    """(joint id, DoF indices) of the joints carrying a null vector's weight."""
    weight = np.abs(vector) / max(float(np.max(np.abs(vector))), 1e-300)
    out = []
    for j in range(1, model.njoints):
        iv, nv = model.idx_vs[j], model.nvs[j]
        dofs = [d for d in range(iv, iv + nv) if weight[d] > 0.1]
        if dofs:
            out.append((j, dofs))
    return out
