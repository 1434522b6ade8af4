"""``vmpin bench`` and ``benchmarks/``: every formulation timed beside the raw Pinocchio calls
and the peers.

- ``timing.py``: per-call timing, the result rows;
- ``harness.py``: one model, many models (:func:`run`, the JSON document);
- ``targets.py``: the project's speed targets and the scaling fits;
- ``models.py``: programmatic chains and trees of any size (scaling and memory figures);
- ``machine.py``: what the figures were measured on;
- ``plot.py``: time against nv;
- ``peers/``: adam-robotics, iDynTree, MuJoCo, one file each.
"""

from __future__ import annotations

from .harness import BASELINE_OF, NOISY_SPREAD, QUANTITIES, bench_model, noisy, pinocchio_states, run, warn
from .machine import machine
from .plot import plot
from .targets import (PEER_SPEEDUP_TARGET, PINOCCHIO_KINEMATICS, RATIO_TARGETS, RELATIVE_TARGETS, SCALING_TARGET,
                      SPEEDUP_TARGETS, evaluate_targets, fit_exponent, fit_power, scaling)
from .timing import ModelBench, Result, absent_result, models_from_dict, summarize, time_calls, timed_result

__all__ = ["BASELINE_OF", "NOISY_SPREAD", "PEER_SPEEDUP_TARGET", "PINOCCHIO_KINEMATICS", "QUANTITIES", "RATIO_TARGETS",
           "RELATIVE_TARGETS", "SCALING_TARGET",
           "SPEEDUP_TARGETS", "ModelBench", "Result", "absent_result", "bench_model", "evaluate_targets",
           "fit_exponent", "fit_power", "machine", "models_from_dict", "noisy", "pinocchio_states", "plot", "run", "scaling",
           "summarize", "time_calls", "timed_result", "warn"]
