"""The harness of ``vmpin bench`` and ``benchmarks/``: every formulation and peer of a model.

Every formulation's ``inertia``, ``coriolis`` and both together are timed on the
same seeded physical states as the raw Pinocchio calls (``pin.crba``,
``pin.computeCoriolisMatrix``), and reported as per-call median, p10 and p90
microseconds and as a ratio to the matching Pinocchio figure of the same run
(machines differ; ratios travel better). ``bounded`` is the boundedness check's
cost per sampled configuration (``inertia`` plus ``boundedness.sample_extremes``, batched) against
``pin.crba`` alone. Peers (adam-robotics, iDynTree, MuJoCo; extra ``bench``) run on
the same URDF and states; one that is not installed is reported as missing.

Each sample is one call timed with ``time.perf_counter_ns`` with the garbage
collector off, after a warm-up pass; states cycle so no call sees the state of the
call before (formulations cache the last state, which only ``both`` may reuse).
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from ..checks.boundedness import sample_extremes
from ..loading import load
from ..options import positive_int, seed as valid_seed
from ..robot import Robot
from .machine import machine
from .peers import bench_peers
from .targets import evaluate_targets, scaling
from .timing import ModelBench, Result, absent_result, summarize, time_calls, timed_result

QUANTITIES = ("inertia", "coriolis", "both", "bounded")
#: Which Pinocchio figure each quantity is a ratio to.
BASELINE_OF = {"inertia": "crba", "coriolis": "coriolis", "both": "both", "bounded": "crba"}
#: p90 / p10 above this: the run was noisy (warned on stderr).
NOISY_SPREAD = 2.0


def pinocchio_states(robot: Robot, count: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``count`` seeded Pinocchio states ``(q, v)``: the states every figure is measured on."""
    rng = np.random.default_rng(seed)
    return [robot.random_state(rng) for _ in range(count)]


def bench_model(source: str | Robot, *, repeat: int = 50, states: int = 8, seed: int = 0,
                formulations: Sequence[str] | None = None, peers: bool = True) -> ModelBench:
    """Time every formulation (and the peers) of one robot; see the module docstring."""
    robot = load(source)
    pstates = pinocchio_states(robot, states, seed)
    model, data = robot.model, robot.model.createData()
    out = ModelBench(robot.name, robot.nv)

    def crba(s):
        return pin.crba(model, data, s[0])

    def coriolis(s):
        return pin.computeCoriolisMatrix(model, data, s[0], s[1])

    def both(s):
        pin.crba(model, data, s[0])
        return pin.computeCoriolisMatrix(model, data, s[0], s[1])

    base: dict[str, float] = {}
    for label, fn in (("crba", crba), ("coriolis", coriolis), ("both", both)):
        ns = time_calls(fn, pstates, repeat)
        base[label] = summarize(ns)[0]
        quantity = {"crba": "inertia", "coriolis": "coriolis", "both": "both"}[label]
        out.results.append(timed_result("pin", quantity, ns, base[label],
                                   {"crba": "pin.crba", "coriolis": "pin.computeCoriolisMatrix",
                                    "both": "pin.crba + pin.computeCoriolisMatrix"}[label]))
    for name in formulations or robot.formulations():
        out.results.extend(_bench_formulation(robot, name, pstates, repeat, base))
    if peers:
        out.results.extend(bench_peers(robot, pstates, repeat, base))
    return out


def _bench_formulation(robot: Robot, name: str, pstates, repeat: int, base: dict[str, float]) -> list[Result]:
    try:
        f = robot.formulation(name)
        fstates = [f.from_pinocchio(q, v) for q, v in pstates]
    except Exception as exc:  # noqa: BLE001 - reported, not raised: one formulation must not stop the run
        return [absent_result(name, qty, "error", f"{type(exc).__name__}: {exc}") for qty in QUANTITIES]

    calls = {
        "inertia": lambda s: f.inertia(s[0]),
        "coriolis": lambda s: f.coriolis(s[0], s[1]),
        "both": lambda s: (f.inertia(s[0]), f.coriolis(s[0], s[1])),
    }
    configurations = [q for q, _ in fstates]
    results = []
    for qty, fn in (*calls.items(), ("bounded", None)):
        try:
            if qty == "bounded":   # the check samples configurations in a batch: cost per configuration
                ns = time_calls(lambda _: sample_extremes(f, configurations), [None], repeat) / len(configurations)
            else:
                ns = time_calls(fn, fstates, repeat)
        except Exception as exc:  # noqa: BLE001
            results.append(absent_result(name, qty, "error", f"{type(exc).__name__}: {exc}"))
            continue
        results.append(timed_result(name, qty, ns, base[BASELINE_OF[qty]]))
    return results


def noisy(models: Sequence[ModelBench], spread: float = NOISY_SPREAD) -> list[str]:
    """``model formulation quantity (p90/p10)`` for every figure whose spread exceeds ``spread``."""
    out = []
    for m in models:
        for r in m.results:
            if r.p10_us and r.p90_us and r.p90_us / r.p10_us > spread:
                out.append(f"{m.name} {r.formulation} {r.quantity} (p90/p10 = {r.p90_us / r.p10_us:.1f})")
    return out


def run(sources: Sequence[str | Robot], *, repeat: int = 50, states: int = 8, seed: int = 0,
        peers: bool = True, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Benchmark ``sources``; the JSON document of ``vmpin bench --json`` (and benchmarks/)."""
    repeat, states, seed = positive_int(repeat, "repeat"), positive_int(states, "states"), valid_seed(seed)
    robots = [load(s) for s in sources]          # bad names fail before any timing
    start = machine()
    models = []
    for robot in robots:
        if progress:
            progress(f"bench {robot.name} (nv {robot.nv})")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            models.append(bench_model(robot, repeat=repeat, states=states, seed=seed, peers=peers))
    scale = scaling(models)
    doc = {"machine": start, "settings": {"repeat": repeat, "states": states, "seed": seed},
           "models": [m.to_dict() for m in models], "scaling": scale,
           "targets": evaluate_targets(models, scale), "noisy": noisy(models)}
    doc["machine"]["load_average_end"] = machine()["load_average"]
    return doc


def warn(message: str) -> None:
    print(f"vmpin bench: warning: {message}", file=sys.stderr)
