"""``vmpin.check``: every formulation's consistency, Property 2 and Property 1, judged.

For each formulation the report holds what the theory predicts (the paper's
table, math.md) beside what was measured; the robot's structure can change the
prediction (a translation joint inside the chain makes every M unbounded).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .boundedness import Boundedness, boundedness
from .errors import InvalidFormulation, UnknownFormulation
from .formulations.base import Expected, Formulation
from .properties import Consistency, Skew, consistency, skew
from .loading import load
from .robot import Robot

DEFAULT_SAMPLES = 100
_PROTOCOL = ("name", "nq", "nv", "inertia", "coriolis", "random_state", "to_pinocchio", "integrate",
             "velocity_transform")


@dataclass
class FormulationReport:
    name: str
    section: str
    summary: str
    expected: Expected
    consistency: Consistency
    skew: Skew
    bounded: Boundedness
    user: bool
    seconds: float
    expected_reason: str = ""

    @property
    def measured(self) -> Expected:
        return Expected(self.consistency.holds, self.bounded.holds, self.skew.holds)

    @property
    def ok(self) -> bool:
        """Built-in: measured verdicts equal the predicted ones. User: everything holds."""
        return self.measured == (Expected(True, True, True) if self.user else self.expected)

    def to_dict(self) -> dict[str, Any]:
        return {"section": self.section, "summary": self.summary, "user": self.user,
                "expected": vars(self.expected) | ({"reason": self.expected_reason} if self.expected_reason else {}),
                "measured": vars(self.measured), "ok": self.ok,
                "consistency": self.consistency.to_dict(), "skew": self.skew.to_dict(),
                "bounded": self.bounded.to_dict(), "seconds": self.seconds}


@dataclass
class Report:
    robot: Robot
    seed: int
    samples: int
    formulations: dict[str, FormulationReport]

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.formulations.values())

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``vmpin check --json``; non-finite numbers (cond(M) of a
        singular M) become ``None``, since JSON has no infinity."""
        return _finite(self._dict())

    def _dict(self) -> dict[str, Any]:
        r = self.robot
        return {"model": {"name": r.name, "source": r.source, "nq": r.nq, "nv": r.nv, "links": r.links,
                          "mass": r.mass},
                "seed": self.seed, "samples": self.samples, "ok": self.ok,
                "formulations": {name: fr.to_dict() for name, fr in self.formulations.items()}}

    def __str__(self) -> str:
        from .report import format_report

        return format_report(self)


def _finite(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def expected_for(f, robot: Robot) -> tuple[Expected, str]:
    """The theory's prediction for ``f`` on ``robot``, and why it differs from the paper's table."""
    if not isinstance(f, Formulation):
        return Expected(True, True, True), ""
    expected = f.expected
    inner = [name for k, name in f.unbounded_coordinates().items() if k >= 6]
    if inner and expected.bounded:
        return (Expected(expected.consistent, False, expected.skew),
                f"M grows with the unbounded {', '.join(inner)}: no uniform bound")
    return expected, ""


def check(robot: Robot | str, formulations: Iterable[str | Any] | None = None, *, samples: int = DEFAULT_SAMPLES,
          seed: int = 0, refine: bool = True, progress: Callable[[str, int, int], None] | None = None) -> Report:
    """Check ``formulations`` (names, formulation objects, or :class:`UserFormulation`) of ``robot``."""
    robot = load(robot)
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise InvalidFormulation(f"samples must be a positive integer, got {samples!r}")
    chosen = _resolve(robot, formulations)
    results: dict[str, FormulationReport] = {}
    for index, f in enumerate(chosen):
        if progress:
            progress(f.name, index, len(chosen))
        start = time.perf_counter()
        # One generator per formulation and purpose: adding a formulation changes no other's numbers.
        rng = np.random.default_rng([seed, index])
        states = [f.random_state(rng) for _ in range(samples)]
        cons = consistency(f, robot, states, rng)
        sk = skew(f, states)
        bnd = boundedness(f, robot, np.random.default_rng([seed, index, 1]), samples, refine=refine)
        expected, why = expected_for(f, robot)
        results[f.name] = FormulationReport(f.name, getattr(f, "section", "user"), getattr(f, "summary", ""),
                                            expected, cons, sk, bnd, not isinstance(f, Formulation),
                                            time.perf_counter() - start, why)
    if progress:
        progress("", len(chosen), len(chosen))
    return Report(robot, seed, samples, results)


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
            missing = [attr for attr in _PROTOCOL if not hasattr(item, attr)]
            if missing:
                raise InvalidFormulation(f"{type(item).__name__} lacks {', '.join(missing)} of the formulation "
                                         "protocol (wrap plain functions in vmpin.UserFormulation)")
            f = item
        if f.name in names:
            raise UnknownFormulation(f"formulation '{f.name}' given twice")
        names.add(f.name)
        chosen.append(f)
    if not chosen:
        raise UnknownFormulation("no formulation to check")
    return chosen
