"""Checks of hydrodynamic parameters, in vmpin's internal convention (``parameters.py``).

The same treatment as bad rigid-body inertias: an added mass that is not symmetric is
symmetrized with a :class:`~vmpin.errors.HydrodynamicsWarning` giving the largest asymmetry
(Kirchhoff's equations, and Property 1's symmetric M, need ``A = A^T``); one that is not
positive semidefinite is refused with the eigenvalue (a negative kinetic energy of the fluid).

Damping ``D(nu) = L + sum_k Q_k |nu_k| + sum_k S_k nu_k`` dissipates when
``nu^T D(nu) nu >= 0``. Along a direction ``e`` at speed ``s`` this power is
``s^2 a(e) + s^3 b(e)`` with ``a(e) = e^T L e`` and ``b(e) = sum_k |e_k| e^T Q_k e + sum_k e_k e^T S_k e``,
so it is non-negative at every speed exactly when ``a(e) >= 0`` and ``b(e) >= 0``:

- ``min a`` is the smallest eigenvalue of ``(L + L^T) / 2`` (exact). Negative: energy is
  created near rest whatever the quadratic terms: refused, with the twist.
- ``b`` is searched over directions (:func:`dissipation_search`). Negative with the
  ``|nu|``-terms alone: energy is created at high speed: refused, with the twist. Negative
  only once the signed terms ``S`` (uuv_simulator's forward-speed damping, gz-sim's
  ``xUV``-style quadratic) are added: a warning with the twist (such models exist and run).

Where ``(L + L^T)/2`` and every ``(Q_k + Q_k^T)/2`` are positive semidefinite and there is no
signed term, ``D`` dissipates at every twist (each term does): :func:`structurally_dissipative`.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import HydrodynamicsWarning, InvalidHydrodynamics

#: Relative asymmetry of an added mass below which it is taken as symmetric round-off.
ASYMMETRY_TOL = 1e-12
#: Eigenvalues above ``-EIGEN_TOL * max |eigenvalue|`` count as non-negative (round-off of eigh).
EIGEN_TOL = 1e-12
#: Directions of the damping search (seeded, so every run finds the same ones).
SEARCH_DIRECTIONS = 4096
SEARCH_SEED = 15


def as_array(values: object, shape: tuple[int, ...], what: str, link: str, where: str) -> np.ndarray:
    """``values`` as a finite float array of ``shape``, or InvalidHydrodynamics naming it."""
    try:
        arr = np.array(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidHydrodynamics(f"{what} of link '{link}' is not a list of numbers: {exc}",
                                   file=where or None, link=link, value=values) from None
    if arr.size != int(np.prod(shape)):
        raise InvalidHydrodynamics(f"{what} of link '{link}' needs {int(np.prod(shape))} values, got {arr.size}",
                                   file=where or None, link=link, value=arr.size)
    arr = arr.reshape(shape)
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise InvalidHydrodynamics(f"{what} of link '{link}' has {arr.flat[bad[0]]} at flat index {bad[0]}",
                                   file=where or None, link=link, value=float(arr.flat[bad[0]]))
    return arr


def checked_added_mass(A: np.ndarray, link: str, where: str) -> np.ndarray:
    """``A`` symmetrized (warning when it was not symmetric), refused unless positive semidefinite."""
    scale = float(np.abs(A).max())
    gap = np.abs(A - A.T)
    if scale > 0 and gap.max() > ASYMMETRY_TOL * scale:
        i, j = np.unravel_index(int(np.argmax(gap)), gap.shape)
        warnings.warn(f"{where}: added mass of link '{link}' is not symmetric: A[{i},{j}] = {A[i, j]:.6g} but "
                      f"A[{j},{i}] = {A[j, i]:.6g} (max |A - A^T| = {gap.max():.3g}); vmpin uses (A + A^T)/2",
                      HydrodynamicsWarning, stacklevel=4)
    A = 0.5 * (A + A.T)
    lam, vec = np.linalg.eigh(A)
    if scale > 0 and lam[0] < -EIGEN_TOL * max(abs(lam[0]), abs(lam[-1])):
        e = vec[:, 0] / np.abs(vec[:, 0]).max()
        raise InvalidHydrodynamics(f"added mass of link '{link}' is not positive semidefinite: eigenvalue "
                                   f"{lam[0]:.6g} along {np.array2string(e, precision=3)} (the fluid's kinetic "
                                   "energy would be negative)", file=where or None, link=link, value=float(lam[0]))
    return A


def damping_at(L: np.ndarray, Q: np.ndarray, S: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """``D(nu) = L + sum_k Q[:, :, k] |nu_k| + sum_k S[:, :, k] nu_k`` (6 x 6)."""
    return L + Q @ np.abs(nu) + S @ nu


def cubic_coefficient(Q: np.ndarray, S: np.ndarray, E: np.ndarray) -> np.ndarray:
    """``b(e)`` of the module docstring for each row ``e`` of ``E`` (m, 6)."""
    quad = np.einsum("mi,ijk,mj,mk->m", E, Q, E, np.abs(E))
    signed = np.einsum("mi,ijk,mj,mk->m", E, S, E, E)
    return quad + signed


def _directions(extra: np.ndarray | None = None) -> np.ndarray:
    rng = np.random.default_rng(SEARCH_SEED)
    E = rng.normal(size=(SEARCH_DIRECTIONS, 6))
    eye = np.eye(6)
    pairs = [(eye[i] + s * eye[j]) / np.sqrt(2.0) for i in range(6) for j in range(i + 1, 6) for s in (1.0, -1.0)]
    E = np.vstack([E, eye, -eye, pairs, -np.array(pairs)] + ([extra] if extra is not None else []))
    return E / np.linalg.norm(E, axis=1, keepdims=True)


def suspect_directions(Q: np.ndarray, S: np.ndarray) -> np.ndarray:
    """Where ``b`` can be negative: each eigenvector ``u`` of a ``sym(Q_k)`` or ``sym(S_k)`` with a
    negative eigenvalue, and ``u`` tilted towards axis ``k`` (whose ``|e_k|`` weighs that term:
    ``cos t u + sin t e_k``, t in 0.05 .. 1.2 rad), both signs. A cone of negative power around
    ``u`` narrower than the random directions' spacing is found from these (issue 25: Q_0 =
    20 (I - 1.01 w w^T), negative within 0.1 rad of w only, was missed by 4,096 random ones)."""
    out = []
    for T in (Q, S):
        for k in range(6):
            lam, vec = np.linalg.eigh(0.5 * (T[:, :, k] + T[:, :, k].T))
            for i in np.flatnonzero(lam < 0):
                u = vec[:, i]
                for t in (0.0, 0.05, 0.15, 0.4, 0.8, 1.2):
                    for sk in (1.0, -1.0):
                        e = np.cos(t) * u + np.sin(t) * sk * np.eye(6)[k]
                        out += [e, -e]
    return np.array(out).reshape(-1, 6)


def dissipation_search(Q: np.ndarray, S: np.ndarray) -> tuple[float, np.ndarray]:
    """Smallest ``b(e)`` found over unit directions (seeded normals, the axes, their pairs, the
    :func:`suspect_directions`), refined by a seeded local search around the best ones; and its
    direction."""
    suspects = suspect_directions(Q, S)
    E = _directions(suspects if len(suspects) else None)
    b = cubic_coefficient(Q, S, E)
    rng = np.random.default_rng(SEARCH_SEED + 1)
    order = np.argsort(b)[:8]
    best_b, best_e = float(b[order[0]]), E[order[0]]
    for k in order:
        e, value, step = E[k], float(b[k]), 0.3
        for _ in range(60):
            trial = e + step * rng.normal(size=(16, 6))
            trial /= np.linalg.norm(trial, axis=1, keepdims=True)
            tb = cubic_coefficient(Q, S, trial)
            i = int(np.argmin(tb))
            if tb[i] < value:
                e, value = trial[i], float(tb[i])
            else:
                step *= 0.7
        if value < best_b:
            best_b, best_e = value, e
    return best_b, best_e


def structurally_dissipative(L: np.ndarray, Q: np.ndarray, S: np.ndarray) -> bool:
    """Every term of ``D`` dissipates on its own: ``sym(L) >= 0``, each ``sym(Q_k) >= 0``, no ``S``."""
    def psd(X: np.ndarray) -> bool:
        lam = np.linalg.eigvalsh(0.5 * (X + X.T))
        return bool(lam[0] >= -EIGEN_TOL * max(1e-300, float(np.abs(lam).max())))

    return not np.any(S) and psd(L) and all(psd(Q[:, :, k]) for k in range(6))


def power(L: np.ndarray, Q: np.ndarray, S: np.ndarray, nu: np.ndarray) -> float:
    """``nu^T D(nu) nu``: the power the damping takes out (positive when it dissipates)."""
    return float(nu @ damping_at(L, Q, S, nu) @ nu)


def check_damping(L: np.ndarray, Q: np.ndarray, S: np.ndarray, link: str, where: str) -> None:
    """Refuse damping that creates energy near rest or with its ``|nu|`` terms; warn, with the
    twist, when only its signed terms make it create energy at some speed."""
    if structurally_dissipative(L, Q, S):
        return
    scale = max(float(np.abs(L).max()), 1e-300)
    lam, vec = np.linalg.eigh(0.5 * (L + L.T))
    if lam[0] < -EIGEN_TOL * scale:
        e = vec[:, 0]
        b = abs(float(cubic_coefficient(Q, S, e[None])[0]))
        s = 1.0 if b == 0 else min(1.0, 0.1 * abs(lam[0]) / b)
        nu = s * e
        raise InvalidHydrodynamics(
            f"damping of link '{link}' creates energy near rest: nu^T D nu = {power(L, Q, S, nu):.3g} W at twist "
            f"{_twist(nu)} (linear damping has eigenvalue {lam[0]:.6g}; damping values are positive in vmpin's "
            "convention, negative in uuv_simulator's and gz-sim's)", file=where or None, link=link,
            value=float(lam[0]), state=nu.tolist())
    qscale = max(float(np.abs(Q).max()) + float(np.abs(S).max()), 1e-300)
    for signed, label in ((np.zeros_like(S), "quadratic"), (S, "signed (forward-speed) quadratic")):
        b, e = dissipation_search(Q, signed)
        if b >= -EIGEN_TOL * qscale:
            continue
        a = float(e @ L @ e)
        s = 1.0 if a <= 0 else 2.0 * a / abs(b)
        nu = s * e
        message = (f"damping of link '{link}' creates energy at speed: nu^T D nu = {power(L, Q, S, nu):.3g} W at twist "
                   f"{_twist(nu)} (at every speed beyond {s / 2:.3g} in that direction), from its {label} terms")
        if label == "quadratic":
            raise InvalidHydrodynamics(message, file=where or None, link=link, value=b, state=nu.tolist())
        warnings.warn(f"{where}: {message}", HydrodynamicsWarning, stacklevel=4)
        return


def _twist(nu: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.4g}" for x in nu) + "] (m/s, rad/s)"
