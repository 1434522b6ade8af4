"""The claim a passivity proof makes about a closed-loop run, checked on the run's records:
``V`` never increases (``V_dot <= 0`` at every step, from the proof's formula).

The formula's ``V_dot`` is ``-dissipation + skew_term`` (``slotine_li.py``, ``pd_gravity.py``).
With Property 2 the skew term is round-off: central differences of M make it about 1e-10
of ``|M| |s|^2 |v|`` (measured 1e-11 beside a dissipation of 10 on falcon_bravo7_no_ee), so
``V_dot <= RELATIVE * max|V_dot|`` with ``RELATIVE = 1e-6`` decides "never increases" far from
both round-off and the Newton-Euler factorization's skew term under Slotine-Li (measured up
to 4.6 beside a largest |V_dot| of 18).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

#: ``V_dot`` above this fraction of the run's largest ``|V_dot|`` counts as an increase.
RELATIVE = 1e-6


@dataclass
class Decrease:
    """Whether V never increases along the run, the largest ``V_dot`` and where."""

    holds: bool
    max_V_dot: float
    scale: float                 #: the run's largest |V_dot|
    time: float                  #: of the largest V_dot
    max_skew_term: float         #: largest |skew_term|
    increasing_steps: int        #: steps with V_dot above the tolerance

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "max_V_dot": self.max_V_dot, "scale": self.scale, "time": self.time,
                "max_skew_term": self.max_skew_term, "increasing_steps": self.increasing_steps,
                "relative_tolerance": RELATIVE}


def decrease(trajectory: Any) -> Decrease:
    """The verdict on ``trajectory.records['V_dot']`` (a run with a controller)."""
    V_dot = np.asarray(trajectory.records["V_dot"], dtype=float)
    skew = np.asarray(trajectory.records["skew_term"], dtype=float)
    finite = bool(np.all(np.isfinite(V_dot)))
    scale = float(np.max(np.abs(V_dot))) if finite else float("inf")
    worst = int(np.nanargmax(V_dot)) if np.any(np.isfinite(V_dot)) else 0
    above = V_dot > RELATIVE * scale
    return Decrease(holds=finite and not np.any(above), max_V_dot=float(V_dot[worst]), scale=scale,
                    time=float(trajectory.t[worst]), max_skew_term=float(np.max(np.abs(skew))),
                    increasing_steps=int(np.count_nonzero(above | ~np.isfinite(V_dot))))
