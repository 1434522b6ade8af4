"""Property 1: estimates of d1 = inf sigma_min(M) and d2 = sup sigma_max(M), with reasons.

Samples alone prove nothing about an infimum, so the verdict rests on structure
that is tested, not assumed:

1. whether M (and its singular values) depends on the vehicle pose: compare M at
   the same joints and another random base pose;
2. the unbounded coordinates (vehicle position, prismatic joints without limits,
   translations of planar and free-floating joints inside the chain): M is
   evaluated 1, 10, 100, 1000 m along each; growth of sigma_max (or decay of
   sigma_min) beyond ``GROWTH_FACTOR`` means no uniform bound, with the exponent;
3. the remaining coordinates are angles or limited joints (a compact set on
   which M is continuous): samples plus a coordinate-wise line search from the
   extreme samples estimate d1 and d2 there;
4. a formulation's known singular set (euler-zyx: pitch = +-pi/2) is evaluated
   exactly, with sigma_min and cond(M) there.

Since M is symmetric positive (semi)definite, its singular values are its
eigenvalues (``numpy.linalg.eigvalsh``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..formulations.base import pinocchio_unbounded_coordinates
from . import spectrum
from .tolerances import GROWTH_FACTOR, SINGULAR_TOL

DISTANCES = (1.0, 10.0, 100.0, 1000.0)
_GRID = np.linspace(-np.pi, np.pi, 25)
_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


@dataclass
class Boundedness:
    holds: bool
    d1: float
    d2: float
    argmin_q: list[float]
    argmax_q: list[float]
    reason: str
    pose_dependence: dict[str, Any] = field(default_factory=dict)
    growth: dict[str, Any] = field(default_factory=dict)
    singular_set: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "d1": self.d1, "d2": self.d2, "argmin_q": self.argmin_q,
                "argmax_q": self.argmax_q, "reason": self.reason, "pose_dependence": self.pose_dependence,
                "growth": self.growth, "singular_set": self.singular_set}


def unbounded_coordinates(robot, f) -> dict[int, str]:
    """Velocity index -> name of each coordinate that is a position without bounds, as the
    formulation declares it (``unbounded_coordinates()``); a protocol object that does not
    is taken at its ``unbounded`` indices, else as using Pinocchio's coordinates."""
    declared = getattr(f, "unbounded_coordinates", None)
    if declared is not None:
        return declared()
    if hasattr(f, "unbounded"):
        return {int(k): f"coordinate {k}" for k in f.unbounded}
    return pinocchio_unbounded_coordinates(robot.model)


def extremes(M: np.ndarray) -> tuple[float, float]:
    """(sigma_min, sigma_max) of a symmetric M: its extreme |eigenvalues|."""
    sigma = np.abs(np.linalg.eigvalsh(M))
    return float(sigma.min()), float(sigma.max())


def sample_extremes(f, qs) -> np.ndarray:
    """(len(qs), 2) sigma_min, sigma_max of M at each configuration, exact where they are the
    extremes of the stack (spectrum.py: certified bounds elsewhere)."""
    return spectrum.sample_extremes(f, qs)


def _axis(nv: int, k: int) -> np.ndarray:
    e = np.zeros(nv)
    e[k] = 1.0
    return e


def _line_search(f, q: np.ndarray, k: int, sign: float) -> tuple[float, np.ndarray]:
    """Minimize sign * lambda(t) along coordinate k, t in [-pi, pi] (grid, then golden section);
    sign = +1 minimizes lambda_min, -1 maximizes lambda_max."""
    e = _axis(f.nv, k)
    idx = 0 if sign > 0 else -1

    def value(t: float) -> float:
        return sign * extremes(f.inertia(f.integrate(q, e, t)))[idx]

    vals = [value(t) for t in _GRID]
    i = int(np.argmin(vals))
    a, b = _GRID[max(i - 1, 0)], _GRID[min(i + 1, len(_GRID) - 1)]
    c, d = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    fc, fd = value(c), value(d)
    for _ in range(40):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - _GOLDEN * (b - a)
            fc = value(c)
        else:
            a, c, fc = c, d, fd
            d = a + _GOLDEN * (b - a)
            fd = value(d)
    t, best = (c, fc) if fc < fd else (d, fd)
    if vals[i] < best:
        t, best = _GRID[i], vals[i]
    return sign * best, f.integrate(q, e, t)


def boundedness(f, robot, rng: np.random.Generator, samples: int, refine: bool = True) -> Boundedness:
    """Estimate d1, d2 and judge Property 1 for formulation ``f`` of ``robot``."""
    qs = [f.random_state(rng)[0] for _ in range(max(samples, 2))]
    lams = sample_extremes(f, qs)
    i_min, i_max = int(np.argmin(lams[:, 0])), int(np.argmax(lams[:, 1]))
    d1, q1 = lams[i_min, 0], qs[i_min]
    d2, q2 = lams[i_max, 1], qs[i_max]
    unbounded = unbounded_coordinates(robot, f)
    bounded_axes = [k for k in range(f.nv) if k not in unbounded]

    # 3. coordinate-wise refinement over the compact coordinates
    if refine:
        for k in bounded_axes:
            lo, q_lo = _line_search(f, q1, k, +1.0)
            if lo < d1:
                d1, q1 = lo, q_lo
            hi, q_hi = _line_search(f, q2, k, -1.0)
            if hi > d2:
                d2, q2 = hi, q_hi

    pose = _pose_dependence(f, robot, rng)
    growth = _growth(f, qs[0], unbounded)
    for g in growth.values():
        if g["lambda_min"][-1] < d1:
            d1, q1 = g["lambda_min"][-1], np.asarray(g["argmin_q"])
        if g["lambda_max"][-1] > d2:
            d2, q2 = g["lambda_max"][-1], np.asarray(g["argmax_q"])
    singular = _singular_set(f, q1)
    if singular is not None and singular["sigma_min"] < d1:
        d1, q1 = singular["sigma_min"], np.asarray(singular["q"])

    grows = [name for name, g in growth.items() if g["unbounded"]]
    regular = d1 > SINGULAR_TOL * d2
    holds = regular and not grows
    reason = _reason(pose, growth, grows, singular, regular, d1, d2, samples, len(bounded_axes), refine)
    return Boundedness(bool(holds), float(d1), float(d2), np.asarray(q1).tolist(), np.asarray(q2).tolist(),
                       reason, pose, growth, singular)


def _pose_dependence(f, robot, rng: np.random.Generator, pairs: int = 8) -> dict[str, Any]:
    """Max relative change of M and of its extreme eigenvalues when only the vehicle pose changes
    (a fixed-base robot has no vehicle pose: not tested)."""
    if not robot.has_free_flyer:
        return {"tested": False}
    dm = de = 0.0
    tested = 0
    for _ in range(pairs):
        q, _ = f.random_state(rng)
        try:
            q_pin, _ = f.to_pinocchio(q, np.zeros(f.nv))
            other = q_pin.copy()
            other[:7] = robot.state_space.random_configuration(rng)[:7]
            q2, _ = f.from_pinocchio(other, None)
        except (NotImplementedError, AttributeError):
            return {"tested": False}
        M, M2 = f.inertia(q), f.inertia(q2)
        dm = max(dm, float(np.linalg.norm(M - M2) / np.linalg.norm(M)))
        e, e2 = np.array(extremes(M)), np.array(extremes(M2))
        de = max(de, float(np.max(np.abs(e - e2) / np.abs(e).max())))
        tested += 1
    return {"tested": True, "pairs": tested, "max_rel_change_M": dm, "max_rel_change_eigenvalues": de}


def _growth(f, q0: np.ndarray, unbounded: dict[int, str]) -> dict[str, Any]:
    """lambda_min, lambda_max at 1..1000 m along each unbounded coordinate."""
    out = {}
    lam0 = extremes(f.inertia(q0))
    for k, name in unbounded.items():
        e = _axis(f.nv, k)
        points = [f.integrate(q0, e, s) for s in DISTANCES]
        lam = np.array([extremes(f.inertia(q)) for q in points])
        up, down = lam[-1, 1] / lam0[1], lam[-1, 0] / lam0[0] if lam0[0] > 0 else 1.0
        exponent = float(np.log(lam[-1, 1] / lam[-2, 1]) / np.log(DISTANCES[-1] / DISTANCES[-2]))
        out[name] = {"distances": list(DISTANCES), "lambda_min": lam[:, 0].tolist(), "lambda_max": lam[:, 1].tolist(),
                     "sigma_max_exponent": exponent, "unbounded": bool(up > GROWTH_FACTOR or down < 1 / GROWTH_FACTOR),
                     "argmin_q": points[int(np.argmin(lam[:, 0]))].tolist(),
                     "argmax_q": points[int(np.argmax(lam[:, 1]))].tolist()}
    return out


def _singular_set(f, q: np.ndarray) -> dict[str, Any] | None:
    finder = getattr(f, "singular_configurations", None)
    if finder is None:
        return None
    worst = None
    for label, qs in finder(q):
        lo, hi = extremes(f.inertia(qs))
        entry = {"where": label, "sigma_min": lo, "sigma_max": hi, "cond": hi / lo if lo > 0 else float("inf"),
                 "q": np.asarray(qs).tolist()}
        if worst is None or lo < worst["sigma_min"]:
            worst = entry
    return worst


def _reason(pose, growth, grows, singular, regular, d1, d2, samples, n_axes, refine) -> str:
    parts = []
    if pose.get("tested"):
        if pose["max_rel_change_M"] < 1e-12:
            parts.append(f"M does not depend on the vehicle pose (max rel. change {pose['max_rel_change_M']:.1e} "
                         f"over {pose['pairs']} pose pairs)")
        elif pose["max_rel_change_eigenvalues"] < 1e-10:
            parts.append(f"M depends on the vehicle pose (rel. change {pose['max_rel_change_M']:.2g}) but its "
                         f"singular values do not ({pose['max_rel_change_eigenvalues']:.1e}): T is orthogonal")
        else:
            parts.append(f"M and its singular values depend on the vehicle pose "
                         f"(rel. change {pose['max_rel_change_eigenvalues']:.2g})")
    if grows:
        g = growth[grows[0]]
        parts.append(f"unbounded along {', '.join(grows)}: sigma_max grows like |p|^{g['sigma_max_exponent']:.2f} "
                     f"({g['lambda_max'][0]:.3g} at 1 m, {g['lambda_max'][-1]:.3g} at 1000 m), "
                     f"sigma_min falls to {min(growth[n]['lambda_min'][-1] for n in grows):.3g}")
    elif growth:
        parts.append(f"no growth along the {len(growth)} unbounded coordinates (tested to {DISTANCES[-1]:g} m)")
    if singular is not None:
        parts.append(f"singular at {singular['where']}: sigma_min = {singular['sigma_min']:.3g}, "
                     f"cond(M) = {singular['cond']:.3g}")
    elif not regular and not grows:
        parts.append(f"singular M: sigma_min / sigma_max = {d1 / d2:.2g} (a coordinate singularity, "
                     "or massless bodies behind a joint)")
    search = f"{samples} samples" + (f" + line searches over {n_axes} compact coordinates" if refine else "")
    if regular and not grows:
        parts.append(f"remaining coordinates are angles or limited joints (compact), {search}: "
                     f"d1 = {d1:.4g}, d2 = {d2:.4g}")
    else:
        parts.append(f"{search}")
    return "; ".join(parts)
