"""The claim a passivity proof makes about a closed-loop run, checked on the run's records:
``V`` never increases (``V_dot <= 0`` at every step, from the proof's formula).

The formula's ``V_dot`` is ``-dissipation + skew_term`` (``slotine_li.py``, ``pd_gravity.py``).
With Property 2 the skew term is round-off: central differences of M make it about 1e-10
of ``|M| |s|^2 |v|`` (measured 1e-11 beside a dissipation of 10 on falcon_bravo7_no_ee), so
``V_dot <= RELATIVE * max|V_dot|`` with ``RELATIVE = 1e-6`` decides "never increases" far from
both round-off and the Newton-Euler factorization's skew term under Slotine-Li (measured up
to 4.6 beside a largest |V_dot| of 18).

The formula is the proof's, evaluated at each state; it says nothing of what the run did
between states (a tracking error that jumps with a wrapped angle leaves every V_dot negative
while V leaps: issue 25, 0.047 -> 12.5 across yaw = pi). So the recorded V is judged too: a
rise of V from one step to the next above ``RELATIVE`` times the run's largest V is an increase.
Both verdicts are reported; "never increases" needs both.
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
    recorded_increases: int = 0  #: steps where the recorded V rose above the tolerance
    max_V_rise: float = 0.0      #: largest rise of the recorded V over one step
    rise_time: float = 0.0       #: the end of that step

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "max_V_dot": self.max_V_dot, "scale": self.scale, "time": self.time,
                "max_skew_term": self.max_skew_term, "increasing_steps": self.increasing_steps,
                "recorded_increases": self.recorded_increases, "max_V_rise": self.max_V_rise,
                "rise_time": self.rise_time, "relative_tolerance": RELATIVE}


def decrease(trajectory: Any) -> Decrease:
    """The verdict on ``trajectory.records['V_dot']`` (a run with a controller)."""
    V_dot = np.asarray(trajectory.records["V_dot"], dtype=float)
    skew = np.asarray(trajectory.records["skew_term"], dtype=float)
    finite = bool(np.all(np.isfinite(V_dot)))
    scale = float(np.max(np.abs(V_dot))) if finite else float("inf")
    worst = int(np.nanargmax(V_dot)) if np.any(np.isfinite(V_dot)) else 0
    above = V_dot > RELATIVE * scale
    V = np.asarray(trajectory.V, dtype=float)
    rises = np.diff(V) if len(V) > 1 else np.zeros(1)
    recorded_finite = bool(np.all(np.isfinite(V)))
    risen = ~(rises <= RELATIVE * float(np.max(np.abs(V)))) if recorded_finite else np.ones(len(rises), dtype=bool)
    k = int(np.nanargmax(rises)) if np.any(np.isfinite(rises)) else 0
    return Decrease(holds=finite and not np.any(above) and not np.any(risen), max_V_dot=float(V_dot[worst]),
                    scale=scale, time=float(trajectory.t[worst]), max_skew_term=float(np.max(np.abs(skew))),
                    increasing_steps=int(np.count_nonzero(above | ~np.isfinite(V_dot))),
                    recorded_increases=int(np.count_nonzero(risen)), max_V_rise=float(rises[k]),
                    rise_time=float(trajectory.t[min(k + 1, len(trajectory.t) - 1)]))
