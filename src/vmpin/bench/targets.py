"""The project's own speed targets (issue 14, and issue 4's peer speed-up) and the fits they
are judged on.

Ratio targets compare a formulation's figure with Pinocchio's of the same run, on the
models whose nv the issue names; relative targets compare two formulations of the same run;
speed-up targets compare a peer's figure with a formulation's. The scaling of time with nv
is fitted as ``t = a + c nv^p`` (:func:`fit_power`) on programmatic chains and trees
(``benchmarks/scaling.py``): a plain log-log line over a few real robots is flattered by
the fixed cost ``a`` (it reads a smaller ``p``), so it is reported (:func:`scaling`) but no
target is judged on it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from .timing import ModelBench

#: The body formulation on Pinocchio's kinematics (the route of every joint type): harness row name.
PINOCCHIO_KINEMATICS = "body (pinocchio kinematics)"
#: (formulation, quantity, max ratio to Pinocchio, smallest nv, largest nv) it applies to (issue 14).
#: "both" is ``inertia`` then ``coriolis`` (two calls), "together" ``inertia_and_coriolis`` (one
#: call: one Pinocchio pass and one kernel, the design of the issue's 1.22x / 0.81x prototype);
#: each is judged against Pinocchio's ``crba`` + ``computeCoriolisMatrix``.
RATIO_TARGETS = (
    ("body", "both", 1.25, 12, 12),
    ("body", "both", 1.0, 24, None),
    (PINOCCHIO_KINEMATICS, "both", 1.25, 12, 12),
    (PINOCCHIO_KINEMATICS, "both", 1.0, 24, None),
    (PINOCCHIO_KINEMATICS, "together", 1.25, 12, 12),
    (PINOCCHIO_KINEMATICS, "together", 1.0, 24, None),
    ("body", "bounded", 4.0, 12, 12),
    ("body", "bounded", 8.0, 38, 38),
)
#: (formulation, quantity, reference formulation, max ratio of the two in the same run).
RELATIVE_TARGETS = (
    ("euler-zyx", "both", "body", 1.3),
    ("mixed", "both", "body", 1.3),
)
SCALING_TARGET = 2.2          #: exponent p of body M+C time against nv (t = a + c nv^p, chains and trees)
PEER_SPEEDUP_TARGET = 100.0   #: adam mass matrix time / body inertia time
#: Speed-ups over a peer: (peer, its quantity, formulation, its quantity, min peer time / ours, label).
SPEEDUP_TARGETS = (
    ("adam", "inertia", "body", "inertia", PEER_SPEEDUP_TARGET, "adam mass_matrix / body inertia"),
)


def fit_exponent(nv: Sequence[float], us: Sequence[float]) -> tuple[float, float]:
    """Least squares ``log t = log a + b log nv``: returns ``(b, a)``."""
    x, y = np.log(np.asarray(nv, float)), np.log(np.asarray(us, float))
    b, log_a = np.polyfit(x, y, 1)
    return float(b), float(math.exp(log_a))


def fit_power(nv: Sequence[float], us: Sequence[float]) -> dict[str, float]:
    """``t = a + c nv^p`` by least squares on the relative residuals ``(model - t) / t`` (every
    size counts alike, as timing noise is relative): for each ``p`` on a fine grid ``a`` and
    ``c`` are linear (weighted least squares, ``a, c >= 0``), and the best ``p`` is kept.
    Returns ``a``, ``c``, ``p`` and the rms relative residual."""
    x, t = np.asarray(nv, float), np.asarray(us, float)
    if len(x) < 3:
        raise ValueError(f"a fit of t = a + c nv^p needs 3 sizes or more, got {len(x)}")
    best: dict[str, float] | None = None
    for p in np.arange(0.5, 3.5001, 0.005):
        A = np.stack([np.ones_like(x), x ** p], axis=1) / t[:, None]
        coef, *_ = np.linalg.lstsq(A, np.ones_like(t), rcond=None)
        if coef[0] < 0:                                   # a >= 0: refit through the origin
            coef = np.array([0.0, float(np.dot(A[:, 1], np.ones_like(t)) / np.dot(A[:, 1], A[:, 1]))])
        residual = float(np.sqrt(np.mean((A @ coef - 1.0) ** 2)))
        if best is None or residual < best["rms_relative_residual"]:
            best = {"a_us": float(coef[0]), "c_us": float(coef[1]), "p": round(float(p), 3),
                    "rms_relative_residual": residual}
    return best


def scaling(models: Sequence[ModelBench], formulation: str = "body", quantity: str = "coriolis") -> dict[str, Any]:
    """The log-log slope of ``formulation``'s ``quantity`` time against nv over these models
    (needs >= 2 distinct nv); reported, not judged (module docstring)."""
    pts = [(m.nv, r.median_us) for m in models
           if (r := m.get(formulation, quantity)) is not None and r.median_us]
    out: dict[str, Any] = {"formulation": formulation, "quantity": quantity,
                           "points": [{"nv": n, "median_us": t} for n, t in pts]}
    if len({n for n, _ in pts}) >= 2:
        b, a = fit_exponent(*zip(*pts))
        out.update(exponent=round(b, 3), prefactor_us=round(a, 4))
        base = [(m.nv, r.median_us) for m in models if (r := m.get("pin", quantity)) is not None and r.median_us]
        if len({n for n, _ in base}) >= 2:
            out["pinocchio_exponent"] = round(fit_exponent(*zip(*base))[0], 3)
    return out


def _applies(nv: int, lo: int | None, hi: int | None) -> bool:
    return (lo is None or nv >= lo) and (hi is None or nv <= hi)


def _where(lo: int | None, hi: int | None) -> str:
    return f"nv {lo}" if lo == hi else f"nv >= {lo}"


def evaluate_targets(models: Sequence[ModelBench], scale: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """The issue's targets that apply to these models, each with value, limit and verdict."""
    rows: list[dict[str, Any]] = []
    for m in models:
        for formulation, quantity, limit, lo, hi in RATIO_TARGETS:
            r = m.get(formulation, quantity)
            if not _applies(m.nv, lo, hi) or r is None:
                continue
            value = r.ratio_to_pinocchio
            rows.append({"target": f"{formulation} {quantity} <= {limit:g}x pinocchio at {_where(lo, hi)}",
                         "model": m.name, "value": value, "limit": limit,
                         "met": value is not None and value <= limit})
        for formulation, quantity, reference, limit in RELATIVE_TARGETS:
            ours, theirs = m.get(formulation, quantity), m.get(reference, quantity)
            if ours is None or theirs is None or not ours.median_us or not theirs.median_us:
                continue
            value = round(ours.median_us / theirs.median_us, 3)
            rows.append({"target": f"{formulation} {quantity} <= {limit:g}x {reference} {quantity}", "model": m.name,
                         "value": value, "limit": limit, "met": value <= limit})
        for peer, peer_quantity, formulation, quantity, limit, label in SPEEDUP_TARGETS:
            theirs, ours = m.get(peer, peer_quantity), m.get(formulation, quantity)
            if theirs is not None and theirs.median_us and ours is not None and ours.median_us:
                speedup = theirs.median_us / ours.median_us
                rows.append({"target": f"{label} >= {limit:g}", "model": m.name, "value": round(speedup, 1),
                             "limit": limit, "met": speedup >= limit})
    return rows
