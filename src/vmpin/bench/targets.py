"""The project's own speed targets (issue 4) and the scaling fit they are judged on.

Ratio targets compare a formulation's figure with Pinocchio's of the same run; speed-up
targets compare a peer's figure with a formulation's (both from the rows, so no peer is a
special case of the harness); the scaling target bounds the exponent of body C time
against nv.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from .timing import ModelBench

#: The issue's targets: (formulation, quantity, max ratio, models it names or None for all).
RATIO_TARGETS = (
    ("body", "both", 4.0, ("falcon_bravo7_no_ee", "talos")),
    ("euler-zyx", "both", 5.0, ("falcon_bravo7_no_ee", "talos")),
    ("body", "bounded", 3.0, None),
)
SCALING_TARGET = 2.2          #: exponent of body C time against nv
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


def scaling(models: Sequence[ModelBench], formulation: str = "body", quantity: str = "coriolis") -> dict[str, Any]:
    """The exponent of ``formulation``'s ``quantity`` time against nv (needs >= 2 distinct nv)."""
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


def evaluate_targets(models: Sequence[ModelBench], scale: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """The issue's targets that apply to these models, each with value, limit and verdict."""
    rows: list[dict[str, Any]] = []
    for m in models:
        for formulation, quantity, limit, names in RATIO_TARGETS:
            if names is not None and m.name not in names:
                continue
            r = m.get(formulation, quantity)
            value = None if r is None else r.ratio_to_pinocchio
            rows.append({"target": f"{formulation} {quantity} <= {limit:g}x pinocchio", "model": m.name,
                         "value": value, "limit": limit, "met": value is not None and value <= limit})
        for peer, peer_quantity, formulation, quantity, limit, label in SPEEDUP_TARGETS:
            theirs, ours = m.get(peer, peer_quantity), m.get(formulation, quantity)
            if theirs is not None and theirs.median_us and ours is not None and ours.median_us:
                speedup = theirs.median_us / ours.median_us
                rows.append({"target": f"{label} >= {limit:g}", "model": m.name, "value": round(speedup, 1),
                             "limit": limit, "met": speedup >= limit})
    if scale is not None and "exponent" in scale:
        rows.append({"target": f"body coriolis scaling exponent <= {SCALING_TARGET:g}", "model": "all",
                     "value": scale["exponent"], "limit": SCALING_TARGET, "met": scale["exponent"] <= SCALING_TARGET})
    return rows
