"""The harness of ``vmpin bench`` and ``benchmarks/``: every formulation and peer of a model.

Every formulation's ``inertia``, ``coriolis``, both (``both``: the two calls one after the
other) and ``together`` (``inertia_and_coriolis``: one call) are timed on the same seeded
physical states as the raw Pinocchio calls (``pin.crba``,
``pin.computeCoriolisMatrix``), and reported as per-call median, p10 and p90
microseconds and as a ratio to the matching Pinocchio figure of the same run
(machines differ; ratios travel better). ``bounded`` is the boundedness check's
cost per sampled configuration (M at a stack of configurations and its extremes,
``search.spectrum.sample_extremes``) against ``pin.crba`` alone. The body formulation is
also timed on Pinocchio's kinematics (``targets.PINOCCHIO_KINEMATICS``, the route every joint
type takes) beside the compiled one. Peers (adam-robotics, iDynTree, MuJoCo; extra
``bench``) run on the same URDF and states; one that is not installed is reported as missing.

Every figure of a model comes from one interleaved run (``timing.time_interleaved``): each
pass times every call in turn, so a change of load on a shared machine reaches all of them,
and a ratio compares calls timed minutes apart never. The peers run in a second interleaved
run beside Pinocchio's calls again, and their ratios are to that run's Pinocchio: a peer's
call of milliseconds (adam-robotics) between two timed calls empties the caches the next call
finds, which distorted the figures of calls with more code behind them (measured on
falcon_bravo7_no_ee: the bounded check 5.85x crba with the peers in the same run, 2.8x
without them, Pinocchio's own calls by less). (Timed one block after another, as
before, a block that met a quieter minute came out faster: "both" below "coriolis" alone on
a hand-made ROV, issue 12.) Each sample is one call timed with ``time.perf_counter_ns``,
the garbage collector off, after a warm-up pass; states cycle so no call sees the state of
the call before, except ``both``, whose ``coriolis`` follows ``inertia`` at the same state and
may reuse what depends on q only (the kinematics, the composite inertias): that is what a
caller asking for M and C gets.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from .. import kernels
from ..search.spectrum import sample_extremes
from ..models.loading import load
from ..options import positive_int, seed as valid_seed
from ..models.robot import Robot
from .machine import machine
from .peers import peer_calls
from .targets import PINOCCHIO_KINEMATICS, evaluate_targets, scaling
from .timing import ModelBench, Result, absent_result, summarize, time_interleaved, timed_result

QUANTITIES = ("inertia", "coriolis", "both", "together", "bounded")
#: Which Pinocchio figure each quantity is a ratio to.
BASELINE_OF = {"inertia": "crba", "coriolis": "coriolis", "both": "both", "together": "both", "bounded": "crba"}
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

    #: (formulation, quantity) -> (call, its states, per how many configurations, note)
    calls: dict[tuple[str, str], tuple[Callable, list, int, str]] = {
        ("pin", "inertia"): (crba, pstates, 1, "pin.crba"),
        ("pin", "coriolis"): (coriolis, pstates, 1, "pin.computeCoriolisMatrix"),
        ("pin", "both"): (both, pstates, 1, "pin.crba + pin.computeCoriolisMatrix")}
    failed: list[Result] = []
    names = list(formulations or robot.formulations())
    built = [(name, _formulation(robot, name)) for name in names]
    if "body" in names and kernels.ENABLED and robot.mimic is None:
        built.append((PINOCCHIO_KINEMATICS, _formulation(robot, "body", route="pinocchio")))
    for name, f in built:
        if isinstance(f, Exception):
            failed += [absent_result(name, qty, "error", f"{type(f).__name__}: {f}") for qty in QUANTITIES]
            continue
        try:
            calls.update(_formulation_calls(name, f, pstates))
        except Exception as exc:  # noqa: BLE001 - reported, not raised: one formulation must not stop the run
            failed += [absent_result(name, qty, "error", f"{type(exc).__name__}: {exc}") for qty in QUANTITIES]
    pin_calls = {key: value for key, value in calls.items() if key[0] == "pin"}
    _time_group(calls, repeat, out, failed)
    if peers:
        rows, more = peer_calls(robot, pstates)
        failed += rows
        group = dict(pin_calls)             # the peers beside their own Pinocchio baseline (module docstring)
        group.update({key: (fn, st, 1, note) for key, (fn, st, note) in more.items()})
        _time_group(group, repeat, out, failed, skip=set(pin_calls))
    out.results.extend(failed)
    return out


def _time_group(calls: dict, repeat: int, out: ModelBench, failed: list[Result], skip: set = frozenset()) -> None:
    """One interleaved run of ``calls`` (which hold Pinocchio's three); each figure as a ratio to
    Pinocchio's of this run, appended to ``out`` (``skip``: keys not reported again)."""
    timed, errors = time_interleaved({key: (fn, st) for key, (fn, st, _, _) in calls.items()}, repeat)
    base = {q: summarize(timed[("pin", q)])[0] for q in ("inertia", "coriolis", "both")}
    base["crba"] = base["inertia"]
    for key, (_, _, per, note) in calls.items():
        if key in skip:
            continue
        name, qty = key
        if key in errors:
            failed.append(absent_result(name, qty, "error", errors[key]))
            continue
        out.results.append(timed_result(name, qty, timed[key] / per, base[BASELINE_OF.get(qty, qty)], note))


def _formulation(robot: Robot, name: str, **options):
    """The formulation, or the exception that building it raised (a row, not a crash)."""
    try:
        return robot.formulation(name) if not options else type(robot.formulation(name))(robot, **options)
    except Exception as exc:  # noqa: BLE001
        return exc


def _formulation_calls(name: str, f, pstates) -> dict[tuple[str, str], tuple[Callable, list, int, str]]:
    fstates = [f.from_pinocchio(q, v) for q, v in pstates]
    configurations = [q for q, _ in fstates]
    return {
        (name, "inertia"): (lambda s: f.inertia(s[0]), fstates, 1, ""),
        (name, "coriolis"): (lambda s: f.coriolis(s[0], s[1]), fstates, 1, ""),
        (name, "both"): (lambda s: (f.inertia(s[0]), f.coriolis(s[0], s[1])), fstates, 1, ""),
        (name, "together"): (lambda s: f.inertia_and_coriolis(s[0], s[1]), fstates, 1,
                             "M and C from one inertia_and_coriolis call"),
        # the check samples configurations in stacks: the cost per configuration
        (name, "bounded"): (lambda _: sample_extremes(f, configurations), [None], len(configurations),
                            "M and its extremes over a stack of configurations, per configuration"),
    }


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
