"""Where M can lose rank: the joint groups of links that are not positive definite.

``structure.py`` proves M positive definite where every link's spatial inertia is,
and reduces the rest to a few :class:`~vmpin.structure.JointGroup`: M(q) is singular
exactly when the principal block of M on one group's DoFs is, and that depends
only on the angles of the group's internal joints. So each group is searched on its
own low-dimensional set: a dense grid over its internal joints within their limits
(``GRID_BUDGET`` points), then compass search from the ``REFINE_STARTS`` best grid
points, minimizing the Jacobi-scaled smallest eigenvalue of the block (unit- and
mass-ratio-invariant); below ``SINGULAR_TOL`` is a rank loss, reported with the
joints and the configuration. Other joints sit at one fixed generic configuration:
they do not change whether the block is singular.

The result is a fact of the model (not of a formulation or a seed): it is computed
once per robot (:func:`rank_loss`) and used by the prediction and by the measured
verdict of every formulation.
"""

from __future__ import annotations

import itertools
import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from ..structure import (SINGULAR_TOL, DeficientLink, JointGroup, deficient_links, diagonal_floors, joint_groups,
                         scaled_min_eigenvalue)
from .minimize import compass_search
from .sampling import SearchBox

#: Grid points per group (the grid has ``floor(GRID_BUDGET ** (1/d))`` points per internal
#: coordinate, at most ``MAX_PER_AXIS``): 4096 crba calls cost ~20-40 ms.
GRID_BUDGET = 4096
MAX_PER_AXIS = 721               #: 0.5 degree over a full turn for a single internal joint
REFINE_STARTS = 8


@dataclass
class GroupFinding:
    """What the search of one joint group found."""

    joints: list[str]                   #: the group's joints: its links' and the terminals'
    links: dict[str, str]               #: joint -> kind of the link it carries ("point mass", ...)
    internal: list[str]                 #: the joints whose angles were searched
    rank_loss: bool
    everywhere: bool                    #: no inertia at all behind these joints: singular at every q
    scaled_min: float                   #: smallest Jacobi-scaled eigenvalue of the group's block found
    q: list[float]                      #: Pinocchio configuration of that minimum
    at: dict[str, float]                #: internal joint -> its value there
    coverage: dict[str, Any] = field(default_factory=dict)

    def describe(self) -> str:
        joints = ", ".join(f"'{j}'" for j in self.joints)
        if self.everywhere:
            return f"joints {joints} have no inertia behind them: M is singular at every configuration"
        where = ", ".join(f"{k} = {v:.4g}" for k, v in self.at.items()) or "any configuration"
        if self.rank_loss:
            return f"joints {joints} lose rank at {where} (scaled lambda_min {self.scaled_min:.2g})"
        c = self.coverage
        if not self.internal:
            return (f"joints {joints}: regular, and no angle can change that (no internal joint; "
                    f"scaled lambda_min {self.scaled_min:.3g})")
        return (f"joints {joints}: no rank loss found (smallest scaled lambda_min {self.scaled_min:.3g} at {where}; "
                f"{c['grid_points']} grid points over {len(self.internal)} internal joint(s) "
                f"+ compass search from the {c['refine_starts']} best)")

    def to_dict(self) -> dict[str, Any]:
        return dict(vars(self))


@dataclass
class RankLoss:
    """The structural analysis of one robot's M: deficient links, their groups, what was found."""

    length: float                        #: L, the robot's length (model units)
    deficient: list[DeficientLink]
    groups: list[GroupFinding]

    @property
    def all_links_positive_definite(self) -> bool:
        return not self.deficient

    @property
    def found(self) -> list[GroupFinding]:
        """The groups that lose rank somewhere inside the limits."""
        return [g for g in self.groups if g.rank_loss]

    def to_dict(self) -> dict[str, Any]:
        return {"length_scale": self.length,
                "links_not_positive_definite": [{"joint": d.name, "kind": d.kind, "mass": d.mass}
                                                for d in self.deficient],
                "groups": [g.to_dict() for g in self.groups]}


_CACHE: "weakref.WeakKeyDictionary[Any, RankLoss]" = weakref.WeakKeyDictionary()


def rank_loss(robot: Any) -> RankLoss:
    """The structural analysis of ``robot``'s M (computed once per robot)."""
    if robot not in _CACHE:
        _CACHE[robot] = analyse(robot.model)
    return _CACHE[robot]


def analyse(model: pin.Model) -> RankLoss:
    box = SearchBox.of(model)
    deficient = deficient_links(model, box.length)
    kinds = {d.joint: d for d in deficient}
    floors = diagonal_floors(model, box.length)
    rng = np.random.default_rng(0)                 # one generic configuration for the other joints
    q_generic = box.configurations(rng.random((1, model.nv)))[0]
    xi_generic = pin.difference(model, pin.neutral(model), q_generic)
    findings = []
    for group in joint_groups(model, deficient):
        findings.append(_search(model, box, group, kinds, floors, q_generic, xi_generic))
    return RankLoss(box.length, deficient, findings)


def _search(model, box: SearchBox, group: JointGroup, kinds, floors, q_generic, xi_generic) -> GroupFinding:
    data = model.createData()
    dofs = np.array(group.dofs, dtype=int)
    coords = [model.joints[j].idx_v + k for j in group.internal for k in range(model.joints[j].nv)]
    lo, hi = box.lo[coords], box.hi[coords]
    neutral = pin.neutral(model)
    free_root = box.free_flyer_root

    def configuration(x: np.ndarray) -> np.ndarray:
        xi = xi_generic.copy()
        xi[coords] = x
        q = pin.integrate(model, neutral, xi)
        if free_root:
            q[:7] = q_generic[:7]
        return q

    def value(x: np.ndarray) -> float:
        M = pin.crba(model, data, configuration(x))
        if not dofs.size:
            return 1.0
        return float(scaled_min_eigenvalue(M[np.ix_(dofs, dofs)], floors[dofs]))

    everywhere = bool(group.links) and not group.terminals and all(
        kinds[j].kind == "massless" for j in group.links)
    names = group.names(model)
    links = {model.names[j]: kinds[j].kind for j in group.links}
    internal = [model.names[j] for j in group.internal]
    if everywhere or not coords:
        x = xi_generic[coords]
        best = 0.0 if everywhere else value(x)
        return _finding(model, group, names, links, internal, best, x, configuration(x), everywhere,
                        {"grid_points": 1, "refine_starts": 0, "evaluations": 1})
    per_axis = int(min(MAX_PER_AXIS, max(3, np.floor(GRID_BUDGET ** (1.0 / len(coords)) + 1e-9))))
    axes = [np.linspace(a, b, per_axis) for a, b in zip(lo, hi)]
    grid = np.array(list(itertools.product(*axes)))
    Ms = np.array([pin.crba(model, data, configuration(x))[np.ix_(dofs, dofs)] for x in grid])
    vals = np.asarray(scaled_min_eigenvalue(Ms, floors[dofs]))
    order = np.argsort(vals)[:REFINE_STARTS]
    best_x, best = grid[order[0]], float(vals[order[0]])
    evaluations = len(grid)
    spacing = (hi - lo) / max(per_axis - 1, 1)
    for i in order:
        x, fx, n = compass_search(value, grid[i], lo, hi, spacing, stop_below=1e-3 * SINGULAR_TOL)
        evaluations += n
        if fx < best:
            best_x, best = x, fx
        if best <= 1e-3 * SINGULAR_TOL:
            break
    return _finding(model, group, names, links, internal, best, best_x, configuration(best_x), False,
                    {"grid_points": len(grid), "per_axis": per_axis, "refine_starts": len(order),
                     "evaluations": evaluations, "ranges": [[float(a), float(b)] for a, b in zip(lo, hi)]})


def _finding(model, group, names, links, internal, best, x, q, everywhere, coverage) -> GroupFinding:
    labels = [model.names[j] if model.joints[j].nv == 1 else f"{model.names[j]}[{k}]"
              for j in group.internal for k in range(model.joints[j].nv)]
    at = {label: float(value) for label, value in zip(labels, x)}
    return GroupFinding(names, links, internal, bool(best <= SINGULAR_TOL), everywhere, float(best),
                        np.asarray(q).tolist(), at, coverage)
