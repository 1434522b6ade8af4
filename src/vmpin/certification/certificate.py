"""``vmpin.certify``: certified bounds of Property 1's constants, ``d1 I <= M(q) <= d2 I``.

A proof (gain conditions, convergence rates, the PD and Slotine-Li bounds of ``docs/control.md``)
needs ``d1 <= inf_q lambda_min(M(q))`` and ``d2 >= sup_q lambda_max(M(q))``: the check's d1 and d2
(``checks/boundedness.py``) are search estimates, on the wrong side for that. This module returns
both ends of each:

    d1_lower <= inf lambda_min(M) <= d1_upper,        d2_lower <= sup lambda_max(M) <= d2_upper

over every configuration within the joint limits, by branch and bound (``branch_and_bound.py``) on
rigorous enclosures of M over boxes (``enclosure.py``, ``taylor.py``) turned into eigenvalue
bounds (``eigen_bounds.py``), round-off included. ``certified`` when both relative gaps
(``(d1_upper - d1_lower) / d1_upper``, ``(d2_upper - d2_lower) / d2_lower``) are within ``gap``.

What M is: the body-frame M of paper eq. (6), ``sum_i P_i^T (I_i + A_i) P_i`` plus armature (the
fluid's added mass ``A_i`` included), which the formulations body, pinocchio, newton-euler and
mixed share up to an orthogonal congruence (the same eigenvalues; ``shares_inertia_with``). It
depends only on the joint angles and the limited prismatic positions (the structural argument of
``structure.py``: not on the vehicle pose, nor on a fixed base's root slides), so those are the
box. Others are refused with the reason: a formulation whose M is singular somewhere (euler-zyx)
or grows with an unbounded coordinate (inertial), a prismatic joint without limits, joints other
than revolute and prismatic ones inside the chain.

With ``scaled=True`` the constants certified are those of ``S M S / m`` (``S`` = 1 on lengths,
``1 / L`` on angles; ``L`` the robot's length, ``m`` its mass): dimensionless, the same for a model
in metres and in millimetres, in kilograms and in grams.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..search.rank_loss import rank_loss
from ..errors import InvalidOption
from ..formulations.base import robots_own
from ..structure import angular_dofs, length_scale
from .branch_and_bound import SearchResult, branch_and_bound, gap_of_d1, gap_of_d2
from .enclosure import InertiaEnclosure

#: What the floating-point account rests on (the Certificate's ``margin``).
MARGIN = ("outward rounding: every sum and product's round-off bounded by gamma_n (Higham, eq. 3.5) and every "
          "computed bound inflated by 2^-40 relative plus 2^-1000; assumed: numpy's sin and cos within 2^-50 of the "
          "exact values (measured in tests/test_certify.py), the model's numbers exact as stored")


@dataclass
class Certificate:
    """Certified bounds of d1 = inf lambda_min(M) and d2 = sup lambda_max(M) (model units, or
    dimensionless with ``scaled``); the ``argmin``/``argmax`` configurations are where ``d1_upper``
    and ``d2_lower`` were reached (the formulation's q). ``None`` bounds: nothing was certified
    (``reason`` says why)."""

    formulation: str
    d1_lower: float | None
    d1_upper: float | None
    d2_lower: float | None
    d2_upper: float | None
    certified: bool
    gap: float                                   #: the target relative gap
    d1_gap: float | None                         #: reached: (d1_upper - d1_lower) / d1_upper
    d2_gap: float | None                         #: reached: (d2_upper - d2_lower) / d2_lower
    boxes: int
    seconds: float
    reason: str
    argmin_q: list[float] = field(default_factory=list)
    argmax_q: list[float] = field(default_factory=list)
    coordinates: list[dict[str, Any]] = field(default_factory=list)   #: the box: name, lo, hi, unit
    scaled: bool = False
    margin: str = MARGIN
    #: joints M provably does not depend on (a leaf link symmetric about its axis): not in the box
    invariant: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        out = dict(vars(self))
        for key in ("d1_gap", "d2_gap"):              # JSON has no infinity
            if out[key] is not None and not np.isfinite(out[key]):
                out[key] = None
        return out

    def __str__(self) -> str:
        if self.d1_lower is None:
            return f"certify {self.formulation}: nothing certified: {self.reason}"
        verdict = "certified" if self.certified else "NOT certified"
        return (f"certify {self.formulation}{' (scaled)' if self.scaled else ''}: {verdict} (gap {self.gap:g})\n"
                f"  d1 in [{self.d1_lower:.6g}, {self.d1_upper:.6g}]  (gap {_pct(self.d1_gap)})\n"
                f"  d2 in [{self.d2_lower:.6g}, {self.d2_upper:.6g}]  (gap {_pct(self.d2_gap)})\n"
                f"  {self.boxes} boxes, {self.seconds:.1f} s; {self.reason}")


def _pct(x: float | None) -> str:
    return "-" if x is None or not np.isfinite(x) else f"{100 * x:.3g} %"


def certify(robot, formulation: str = "body", gap: float = 0.1, time_limit: float = 120.0, *,
            scaled: bool = False, seed: int = 0, workers: int = 1) -> Certificate:
    """Certified bounds of Property 1's constants of ``formulation``'s M on ``robot`` (module docstring).

    ``gap``: the relative gap of each constant at which the search stops (``certified``);
    ``time_limit`` (s): when it ends first, the bounds reached (still valid) with ``certified=False``;
    ``workers``: processes evaluating the boxes (this one and ``workers - 1`` forked ones; the same
    search, sooner where cores are free)."""
    if not (isinstance(gap, (int, float)) and np.isfinite(gap) and 0 < gap < 1):
        raise InvalidOption(f"certify: gap must be a number in (0, 1), got {gap!r}", option="gap", value=gap)
    if not (isinstance(time_limit, (int, float)) and np.isfinite(time_limit) and time_limit > 0):
        raise InvalidOption(f"certify: time_limit must be a positive number of seconds, got {time_limit!r}",
                            option="time_limit", value=time_limit)
    if not (isinstance(workers, (int, np.integer)) and not isinstance(workers, bool) and workers >= 1):
        raise InvalidOption(f"certify: workers must be a whole number >= 1, got {workers!r}", option="workers",
                            value=workers)
    return certify_formulation(robot.formulation(formulation), robot, float(gap), float(time_limit), scaled=scaled,
                               seed=seed, workers=int(workers))


def certify_formulation(f, robot, gap: float, time_limit: float, *, scaled: bool = False, seed: int = 0,
                        workers: int = 1) -> Certificate:
    """:func:`certify` of a formulation object ``f`` of ``robot`` (a user's too: refused with the reason)."""
    name = getattr(f, "name", type(f).__name__)
    refusal = _refusal(f, robot)
    if refusal is not None:
        return _nothing(name, gap, refusal, scaled)
    scaling = _unit_scaling(robot) if scaled else None
    enclosure = InertiaEnclosure(robot, scaling)
    if not enclosure.certifiable:
        why = "; ".join(enclosure.unsupported + [u + ": M grows along it, no finite d2" for u in enclosure.unbounded])
        return _nothing(name, gap, why, scaled)
    start = [x for x in (enclosure.coordinates_of(np.asarray(g.q)) for g in rank_loss(robot).found) if x is not None]
    found = branch_and_bound(enclosure, float(gap), float(time_limit), np.random.default_rng(seed), np.array(start),
                             workers)
    return _certificate(f, robot, enclosure, found, float(gap), scaled)


def _certificate(f, robot, enclosure: InertiaEnclosure, found: SearchResult, gap: float, scaled: bool) -> Certificate:
    g1 = gap_of_d1(found.d1_lower, found.d1_upper.value)
    g2 = gap_of_d2(found.d2_lower.value, found.d2_upper)
    certified = bool(g1 <= gap and g2 <= gap and found.d1_lower > 0)
    if certified:
        reason = (f"both gaps within {gap:g} by branch and bound over {len(enclosure.coordinates)} joint coordinates "
                  f"within their limits")
        if enclosure.invariant:
            reason += (f" (M does not depend on {', '.join(enclosure.invariant)}: a leaf link symmetric about its "
                       "axis, exactly)")
    elif found.singular:
        reason = found.notes[0]
    else:
        reason = "; ".join(found.notes) or f"the gaps did not reach {gap:g}"

    def state(x: np.ndarray) -> list[float]:
        q_pin = enclosure.configuration(x)
        try:
            return np.asarray(f.from_pinocchio(q_pin, None)[0], dtype=float).tolist()
        except Exception:                     # noqa: BLE001 - a map that refuses it: Pinocchio's own q
            return q_pin.tolist()

    box = [{"joint": c.name, "lo": c.lo, "hi": c.hi, "unit": "rad" if c.angle else "length"}
           for c in enclosure.coordinates]
    return Certificate(f.name, found.d1_lower, found.d1_upper.value, found.d2_lower.value, found.d2_upper, certified,
                       gap, g1, g2, found.boxes, found.seconds, reason, state(found.d1_upper.x),
                       state(found.d2_lower.x), box, scaled, invariant=list(enclosure.invariant))


def _nothing(name: str, gap: float, reason: str, scaled: bool) -> Certificate:
    return Certificate(name, None, None, None, None, False, gap, None, None, 0, 0.0, reason, scaled=scaled)


def _refusal(f, robot) -> str | None:
    """Why ``f``'s M has no certificate here, or None when it is the body-frame M's class."""
    if getattr(f, "name", None) == "body" or getattr(f, "shares_inertia_with", None) == "body":
        if robots_own(f, robot):
            return None
        return (f"this {f.name} was made with options (its own link inertias): its M is not the robot model's, "
                "which the certifier encloses; certified nothing")
    if getattr(f, "singular_configurations", None) is not None:
        return (f"{f.name}'s M is singular on its declared singular set (euler-zyx: pitch +-pi/2), so no positive d1 "
                "exists; certified nothing")
    expected = getattr(f, "expected", None)
    if expected is not None and expected.bounded is False:
        return (f"{f.name}'s M depends on unbounded coordinates (the vehicle position), along which it grows: no "
                "finite d2 exists; certified nothing")
    return (f"{getattr(f, 'name', type(f).__name__)}'s M is its own (not the body-frame M up to an orthogonal congruence); the certifier encloses "
            "the body-frame M (formulations body, pinocchio, newton-euler, mixed)")


def _unit_scaling(robot) -> np.ndarray:
    """``S / sqrt(m)`` of the module docstring, per independent velocity coordinate."""
    model = robot.model
    angular = angular_dofs(model)
    if robot.mimic is not None:
        angular = angular[robot.mimic.reduction().keep_v]
    L = length_scale(model)
    mass = float(sum(inertia.mass for inertia in model.inertias))
    return np.where(angular, 1.0 / L, 1.0) / np.sqrt(mass)
