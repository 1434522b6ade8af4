"""``vmpin.check``: every formulation's consistency, Property 2 and Property 1, judged.

For each formulation the report holds what the theory predicts (the paper's
table, ``prediction.py``) beside what was measured. The checks run are those of
:data:`CHECKS`; adding a check is one file in ``checks/`` (a function whose result has
``holds`` and ``to_dict()``) and one line there.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import UnknownFormulation
from ..formulations.base import Formulation, robots_own
from ..models.loading import load
from ..options import positive_int, seed as valid_seed
from ..models.robot import Robot
from .boundedness import boundedness
from .consistency import consistency
from .dissipativity import dissipativity
from .prediction import expected_for
from .protocol import adapt
from .report import FormulationReport, Report
from .potential import restoring
from ..search.sampling import SearchBox, sample_stack
from ..search.shared_states import SharedStacks, in_pinocchio_coordinates, states_seed
from .skew import skew

#: States per check (consistency, skew; the boundedness search's samples): with Latin
#: hypercube sampling every interval of width 2 * range / 512 of each joint coordinate
#: holds a state, 0.025 rad for a full turn (a C wrong only within 0.05 rad of one angle is
#: found for every seed; 160 states, 0.079 rad, sufficed for that). The states of vmpin's own
#: formulations are evaluated in stacks (``state_stack.py``): 512 cost about what 160 did before.
DEFAULT_SAMPLES = 512


@dataclass
class Run:
    """What the checks of one formulation share: the robot, the sampled states with an
    acceleration each and their coverage, the options, and the searches shared between
    formulations (``shared``: one boundedness search per class of M)."""

    robot: Robot
    states: list[tuple[np.ndarray, np.ndarray]]
    accelerations: list[np.ndarray]
    coverage: dict[str, Any]
    seed: int
    index: int
    samples: int
    refine: bool
    box: SearchBox
    shared: dict[str, Any] = field(default_factory=dict)
    #: the states as stacks (``state_stack.py``) for vmpin's own formulations, else None
    stack: Any = None

    def generator(self, k: int) -> np.random.Generator:
        """A generator of a check's own (``k`` >= 1): adding a check changes no other's numbers."""
        return np.random.default_rng([self.seed, self.index, k])


#: The checks run on every formulation, in the report's order: name -> ``(f, run) -> result``.
CHECKS: dict[str, Callable[[Any, Run], Any]] = {
    "consistency": lambda f, run: consistency(f, run),
    "skew": lambda f, run: skew(f, run),
    "bounded": lambda f, run: boundedness(f, run),
    "dissipative": lambda f, run: dissipativity(f, run.robot, run.states),
    "restoring": lambda f, run: restoring(f, run.robot, run.generator(3)),
}


def check(robot: Robot | str, formulations: Iterable[str | Any] | None = None, *, samples: int = DEFAULT_SAMPLES,
          seed: int = 0, refine: bool = True, progress: Callable[[str, int, int], None] | None = None,
          certify: dict[str, float] | None = None) -> Report:
    """Check ``formulations`` (names, formulation objects, or :class:`UserFormulation`) of ``robot``.

    ``certify`` (``{"gap": G, "time_limit": S}``, either optional): add ``vmpin.certify``'s certified
    bounds of d1 and d2 to each bounded verdict (one branch and bound per class of M)."""
    samples, seed = positive_int(samples, "samples"), valid_seed(seed)
    robot = load(robot)
    chosen = _resolve(robot, formulations)
    box = SearchBox.for_robot(robot)
    shared: dict[str, Any] = {}
    results: dict[str, FormulationReport] = {}
    # the stacks the formulations in Pinocchio's coordinates compute alike (search/shared_states.py):
    # held only when two or more of them are checked, freed after the last of them
    family = [f for f in chosen if in_pinocchio_coordinates(f, robot)]
    common = SharedStacks() if len(family) > 1 else None
    for index, f in enumerate(chosen):
        if progress:
            progress(f.name, index, len(chosen))
        start = time.perf_counter()
        # One generator per formulation and purpose (the formulations in Pinocchio's coordinates share
        # one for their states: search/shared_states.py): adding a formulation changes no other's numbers.
        rng = np.random.default_rng(states_seed(f, robot, seed, index))
        states, accelerations, coverage, stack = sample_stack(f, robot, box, samples, rng, shared=common)
        run = Run(robot, states, accelerations, coverage, seed, index, samples, refine, box, shared, stack)
        checks = {name: fn(f, run) for name, fn in CHECKS.items()}
        if common is not None and f is family[-1]:
            common.clear()
        expected, why = expected_for(f, robot)
        results[f.name] = FormulationReport(f.name, getattr(f, "section", "user"), getattr(f, "summary", ""),
                                            expected, checks, not isinstance(f, Formulation),
                                            time.perf_counter() - start, why)
    if certify is not None:
        _add_certificates(robot, chosen, results, certify)
    if progress:
        progress("", len(chosen), len(chosen))
    return Report(robot, seed, samples, results)


def _add_certificates(robot: Robot, chosen: Sequence[Any], results: dict[str, FormulationReport],
                      options: dict[str, float]) -> None:
    """``bounded.certificate`` of every row: the body class's one certificate, the others' refusals."""
    from ..certification.certificate import certify_formulation

    gap, limit = float(options.get("gap", 0.1)), float(options.get("time_limit", 120.0))
    done: dict[str, dict[str, Any]] = {}
    for f in chosen:
        key = "body" if robots_own(f, robot) and "body" in (f.name, f.shares_inertia_with) else f.name
        if key not in done:
            done[key] = certify_formulation(robot.formulation("body") if key == "body" else f, robot, gap,
                                            limit).to_dict()
        results[f.name].bounded.certificate = {**done[key], "formulation": f.name,
                                               "shared_with": key if key != f.name else None}


def _resolve(robot: Robot, formulations: Iterable[str | Any] | None) -> Sequence[Any]:
    if formulations is None:
        return [robot.formulation(name) for name in robot.formulations()]
    if isinstance(formulations, str):
        formulations = [formulations]
    chosen, names = [], set()
    for item in formulations:
        if isinstance(item, str):
            f = robot.formulation(item)
        else:
            f = adapt(item, robot)
        if f.name in names:
            raise UnknownFormulation(f"formulation '{f.name}' given twice", name=f.name)
        names.add(f.name)
        chosen.append(f)
    if not chosen:
        raise UnknownFormulation("no formulation to check")
    return chosen
