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

A group whose every DoF has armature, or whose DoFs are each coupled by a mimic joint to a
link with inertia, has no coordinate of its own: regular by the structure alone. With mimic
joints the blocks are those of ``G^T M G`` (:func:`blocks`); in a fluid the links' inertias
are ``I_i + A_i`` and M has the added mass (``structure.pinocchio_inertia``).

The result is a fact of the model (not of a formulation or a seed): it is computed
once per robot (:func:`rank_loss`) and used by the prediction and by the measured
verdict of every formulation.
"""

from __future__ import annotations

import itertools
import time
import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from ..structure import (SINGULAR_TOL, DeficientLink, JointGroup, added_mass_of, deficient_links, diagonal_floors,
                         joint_groups, pinocchio_inertia, scaled_min_eigenvalue)
from ..joints import kind_of
from .minimize import compass_search
from .sampling import SearchBox

#: Grid points per group (the grid has ``floor(GRID_BUDGET ** (1/d))`` points per internal
#: coordinate, at most ``MAX_PER_AXIS``): 4096 crba calls cost ~20-40 ms.
GRID_BUDGET = 4096
MAX_PER_AXIS = 721               #: 0.5 degree over a full turn for a single internal joint
REFINE_STARTS = 8
#: Evaluations of M the compass searches of one group may spend in all (each start gets its
#: share): with the grid, a group costs at most ``GRID_BUDGET + REFINE_BUDGET`` evaluations of M
#: (a crba of the whole model and one small eigenvalue problem each), whatever its dimension
#: (issue 25: without a budget, 8 starts of up to 4000 steps each took 39-58 s on laikago).
REFINE_BUDGET = 4096
#: A group of more than ``TAIL_COORDINATES`` internal coordinates is also searched tail by tail:
#: the block of M on the DoFs of one of its joints and everything below it (``tail_blocks``) with
#: at most that many internal coordinates, dense and alone. Such a block is singular only if M is
#: (a null vector of it is one of M), and whether it is depends only on the tail's own internal
#: angles (the rest moves the tail rigidly), so a narrow rank loss near a leaf, which the search
#: of the whole group's many coordinates can miss, is found there. A tail's grid also holds the
#: multiples of pi/2 inside the limits (where joint axes line up). All tails share
#: ``TAIL_BUDGET`` evaluations of M.
TAIL_COORDINATES = 3
TAIL_BUDGET = 4096


@dataclass
class GroupFinding:
    """What the search of one joint group (or of groups a mimic joint couples) found."""

    joints: list[str]                   #: the group's joints: its links' and the terminals'
    links: dict[str, str]               #: joint -> kind of the link it carries ("point mass", ...)
    internal: list[str]                 #: the joints whose angles were searched
    rank_loss: bool
    everywhere: bool                    #: no inertia at all behind these joints: singular at every q
    scaled_min: float                   #: smallest Jacobi-scaled eigenvalue of the group's block found
    q: list[float]                      #: Pinocchio configuration of that minimum
    at: dict[str, float]                #: internal joint -> its value there
    coverage: dict[str, Any] = field(default_factory=dict)
    columns: int = 0                    #: coordinates (of M's, mimic joints reduced) the block has
    regular_because: str = ""           #: why a block without coordinates is regular
    because: str = ""                   #: why it loses rank, when not the links' inertias

    @property
    def proved(self) -> bool:
        """Regular by the structure alone: no coordinate lives on the group only, or no angle
        can change whether its block is singular (no internal joint)."""
        return not self.rank_loss and (self.columns == 0 or not self.internal)

    def describe(self) -> str:
        joints = ", ".join(f"'{j}'" for j in self.joints)
        if self.everywhere:
            return f"joints {joints} have no inertia behind them: M is singular at every configuration"
        if self.columns == 0:
            return f"joints {joints}: regular at every configuration ({self.regular_because})"
        where = ", ".join(f"{k} = {v:.4g}" for k, v in self.at.items()) or "any configuration"
        if self.rank_loss:
            why = f": {self.because}" if self.because else ""
            return f"joints {joints} lose rank at {where} (scaled lambda_min {self.scaled_min:.2g}){why}"
        c = self.coverage
        if not self.internal:
            return (f"joints {joints}: regular, and no angle can change that (no internal joint; "
                    f"scaled lambda_min {self.scaled_min:.3g})")
        grid = (f"{c['grid_points']} grid points" if c.get("full_grid", 0) <= c["grid_points"] else
                f"{c['grid_points']} of the {c['full_grid']} points of a {c['per_axis']}-level grid (every level of "
                f"every joint in 1/{c['per_axis']} of them)")
        return (f"joints {joints}: no rank loss found (smallest scaled lambda_min {self.scaled_min:.3g} at {where}; "
                f"{grid} over {len(self.internal)} internal joint(s) "
                f"+ compass search from the {c['refine_starts']} best"
                + (f", and {c['tails']} tail(s) of at most {TAIL_COORDINATES} internal coordinates searched alone "
                   f"({c['tail_evaluations']} evaluations)" if c.get("tails") else "")
                + f"; {c['evaluations']} evaluations of M, "
                f"{c['seconds']:.2g} s)")

    def to_dict(self) -> dict[str, Any]:
        return dict(vars(self))


@dataclass(frozen=True)
class Block:
    """The principal block of M (mimic joints reduced) where one null vector can live: one
    joint group, or the groups that a mimic joint's column couples."""

    groups: tuple[JointGroup, ...]
    columns: tuple[int, ...]            #: columns of ``G^T M G`` (of M without mimic joints)
    coordinates: tuple[int, ...]        #: independent tangent coordinates of the internal joints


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
    def proved(self) -> bool:
        """M positive definite at every configuration by the structure alone: every link's
        inertia is, or every joint group is regular whatever the angles (``GroupFinding.proved``)."""
        return all(g.proved for g in self.groups)

    @property
    def found(self) -> list[GroupFinding]:
        """The groups that lose rank somewhere inside the limits."""
        return [g for g in self.groups if g.rank_loss]

    def to_dict(self) -> dict[str, Any]:
        return {"length_scale": self.length,
                "links_not_positive_definite": [{"joint": d.name, "kind": d.kind, "mass": d.mass}
                                                for d in self.deficient],
                "groups": [g.to_dict() for g in self.groups]}


_CACHE: "weakref.WeakKeyDictionary[Any, tuple[Any, RankLoss]]" = weakref.WeakKeyDictionary()


def rank_loss(robot: Any) -> RankLoss:
    """The structural analysis of ``robot``'s M (computed once per robot and environment:
    the fluid's added mass enters the link inertias)."""
    env = getattr(robot, "environment", None)
    cached = _CACHE.get(robot)
    if cached is None or cached[0] is not env:
        _CACHE[robot] = (env, analyse(robot))
    return _CACHE[robot][1]


def analyse(robot: Any) -> RankLoss:
    model = robot.model
    box = SearchBox.for_robot(robot)
    added = added_mass_of(robot)
    deficient = deficient_links(model, box.length, added)
    kinds = {d.joint: d for d in deficient}
    floors = diagonal_floors(model, box.length, added)
    inertia = pinocchio_inertia(robot)
    rng = np.random.default_rng(0)                 # one generic configuration for the other joints
    q_generic = box.configurations(rng.random((1, model.nv)))[0]
    xi_generic = pin.difference(model, pin.neutral(model), q_generic)
    findings = []
    for block in blocks(model, joint_groups(model, deficient), box.reduction):
        finding = _search(model, box, block, kinds, floors, inertia, q_generic, xi_generic)
        searched_alone = box.reduction is None and not finding.rank_loss and len(block.coordinates) > TAIL_COORDINATES
        tails = tail_blocks(model, block) if searched_alone else []
        if tails:
            finding = _with_tails(finding, [_search(model, box, tail, kinds, floors, inertia, q_generic, xi_generic,
                                                    TAIL_BUDGET // (2 * len(tails)), TAIL_BUDGET // (2 * len(tails)),
                                                    aligned=True)
                                            for tail in tails])
        findings.append(finding)
    findings += rate_singularities(model, box, floors, inertia, q_generic)
    return RankLoss(box.length, deficient, findings)


def rate_singularities(model: pin.Model, box: SearchBox, floors, inertia, q_generic) -> list[GroupFinding]:
    """Joints whose own motion subspace loses rank inside their range (``joints.rate_singular``:
    spherical ZYX at a middle angle of +-pi/2), whatever the link inertias: M is singular there
    (``S u = 0`` for some rate ``u`` makes every link twist, hence ``u^T M u``, zero). Each is
    reported at the value closest to the generic configuration inside the joint's range (its
    limits where finite, else one turn), with the measured scaled lambda_min of M there."""
    out = []
    for j in range(1, model.njoints):
        joint = model.joints[j]
        singular = kind_of(joint).rate_singular
        if singular is None:
            continue
        k, at = singular
        iq = joint.idx_q + k
        lo, hi = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
        if not (-np.pi <= lo <= hi <= np.pi):                    # no usable limits (URDF writes +-1.8e308)
            lo, hi = -np.pi, np.pi
        values = [at + n * np.pi for n in range(int(np.floor((lo - at) / np.pi)), int(np.ceil((hi - at) / np.pi)) + 1)]
        values = [x for x in values if lo <= x <= hi]
        if not values:
            continue
        q = q_generic.copy()
        q[iq] = min(values, key=lambda x: abs(x - q_generic[iq]))
        name = model.names[j]
        best = float(scaled_min_eigenvalue(inertia(q), floors))
        finding = _finding(model, [], [name], {name: kind_of(joint).shortname}, [name], best, [], q, False,
                           {"grid_points": 1, "refine_starts": 0, "evaluations": 1, "seconds": 0.0}, joint.nv)
        finding.at = {f"{name}[{k}]": float(q[iq])}
        finding.because = "its own motion subspace (the rates of its angles) loses rank there"
        out.append(finding)
    return out


def blocks(model: pin.Model, groups: list[JointGroup], reduction: Any = None) -> list[Block]:
    """The blocks to search. Without mimic joints, one per group (its DoFs). With them, a null
    vector ``u`` of ``G^T M G`` makes ``G u`` one of M, which lives on the groups' DoFs: ``u``
    uses only the columns of ``G`` whose rows all lie there, and a column whose rows reach two
    groups couples them into one block."""
    def coordinates(members: list[JointGroup]) -> tuple[int, ...]:
        mimicked = {} if reduction is None else {int(m): int(a) for m, a in reduction.pairs_v}
        out = [mimicked.get(model.joints[j].idx_v + k, model.joints[j].idx_v + k)
               for g in members for j in g.internal for k in range(model.joints[j].nv)]
        return tuple(sorted(set(out)))

    if reduction is None:
        return [Block((g,), g.dofs, coordinates([g])) for g in groups]
    owner = {dof: i for i, g in enumerate(groups) for dof in g.dofs}
    root = list(range(len(groups)))

    def find(i: int) -> int:
        while root[i] != i:
            i = root[i]
        return i

    usable = []
    for c in range(reduction.G.shape[1]):
        rows = np.flatnonzero(reduction.G[:, c])
        if all(int(r) in owner for r in rows):
            members = sorted({find(owner[int(r)]) for r in rows})
            for i in members[1:]:
                root[i] = members[0]
            usable.append((c, members[0]))
    out = []
    for i in sorted({find(i) for i in range(len(groups))}):
        members = [g for k, g in enumerate(groups) if find(k) == i]
        columns = tuple(c for c, k in usable if find(k) == i)
        out.append(Block(tuple(members), columns, coordinates(members)))
    return out


def tail_blocks(model: pin.Model, block: Block) -> list[Block]:
    """The tails of a one-group block: for each of its joints, the block on the DoFs of that joint
    and its descendants in the group, over the group's internal joints strictly below it, when
    they are 1 to ``TAIL_COORDINATES`` coordinates (and not the whole group)."""
    (group,) = block.groups
    members = group.links + group.terminals
    internal, dofs = set(group.internal), set(block.columns)

    def below(k: int, j: int) -> bool:                    # k is j or a descendant of j
        while k > j:
            k = model.parents[k]
        return k == j

    out, seen = [], set()
    for j in members:
        tail = [k for k in members if below(k, j)]
        inner = [k for k in tail if k != j and k in internal]
        coords = tuple(model.joints[k].idx_v + i for k in inner for i in range(model.joints[k].nv))
        columns = tuple(sorted(d for k in tail for d in range(model.joints[k].idx_v, model.joints[k].idx_v
                                                                  + model.joints[k].nv) if d in dofs))
        if not 1 <= len(coords) <= TAIL_COORDINATES or len(tail) == len(members) or (columns, coords) in seen:
            continue
        seen.add((columns, coords))
        out.append(Block(block.groups, columns, coords))
    return out


def _with_tails(finding: GroupFinding, tails: list[GroupFinding]) -> GroupFinding:
    """The group's finding with its tails' searches: the first tail that loses rank (M does there),
    else the group's own, its coverage counting the tails' evaluations and seconds."""
    evaluations = sum(t.coverage["evaluations"] for t in tails)
    seconds = sum(t.coverage["seconds"] for t in tails)
    lost = [t for t in tails if t.rank_loss]
    out = min(lost, key=lambda t: t.scaled_min) if lost else finding
    if lost:
        out.joints, out.links = finding.joints, finding.links
        out.because = ("a tail of the group (the block of M on one joint and those below it, searched alone over "
                       f"{', '.join(out.at)}) is singular there, so M is")
    out.coverage = dict(finding.coverage, tails=len(tails), tail_evaluations=evaluations,
                        evaluations=finding.coverage["evaluations"] + evaluations,
                        seconds=finding.coverage["seconds"] + seconds,
                        bound=finding.coverage["bound"] + TAIL_BUDGET)
    return out


def _search(model, box: SearchBox, block: Block, kinds, floors, inertia, q_generic, xi_generic,
            grid_budget: int = GRID_BUDGET, refine_budget: int = REFINE_BUDGET, aligned: bool = False) -> GroupFinding:
    reduction = box.reduction
    columns = np.array(block.columns, dtype=int)
    if reduction is None:
        select = None
        block_floors = floors[columns]
    else:
        select = reduction.G[:, columns]
        block_floors = np.square(select).T @ floors
    coords = list(block.coordinates)
    lo, hi = box.lo[coords], box.hi[coords]
    neutral = pin.neutral(model)
    free_root = box.free_flyer_root

    def configuration(x: np.ndarray) -> np.ndarray:
        xi = xi_generic.copy()
        xi[coords] = x
        q = pin.integrate(model, neutral, xi)
        if free_root:
            q[:7] = q_generic[:7]
        return box.constrained(q)

    def part(M: np.ndarray) -> np.ndarray:
        return M[np.ix_(columns, columns)] if select is None else select.T @ M @ select

    def value(x: np.ndarray) -> float:
        if not columns.size:
            return 1.0
        return float(scaled_min_eigenvalue(part(inertia(configuration(x))), block_floors))

    links = [j for g in block.groups for j in g.links]
    terminals = [j for g in block.groups for j in g.terminals]
    everywhere = bool(columns.size) and bool(links) and not terminals and all(
        kinds[j].kind == "massless" for j in links)
    names = [model.names[j] for j in links + terminals]
    kinds_of = {model.names[j]: kinds[j].kind for j in links}
    internal = [model.names[j] for g in block.groups for j in g.internal]
    if everywhere or not coords or not columns.size:
        x = xi_generic[coords]
        best = 0.0 if everywhere else value(x)
        finding = _finding(model, coords, names, kinds_of, internal, best, x, configuration(x), everywhere,
                           {"grid_points": 1, "refine_starts": 0, "evaluations": 1, "seconds": 0.0}, len(columns))
        if not columns.size:
            finding.regular_because = (
                "every joint of the group has armature, rotor inertia on M's diagonal, so no null vector can move "
                "it" if not any(g.dofs for g in block.groups) else "each of its coordinates also moves, through a "
                "mimic joint, a link with inertia or a joint with armature")
        return finding
    moving = max(int(np.sum(hi > lo)), 1)          # a joint locked by its limits (lo = hi) takes one point
    start = time.perf_counter()
    per_axis = int(min(MAX_PER_AXIS, max(3, np.floor(grid_budget ** (1.0 / moving) + 1e-9))))
    axes = [np.linspace(a, b, per_axis) if b > a else np.array([a]) for a, b in zip(lo, hi)]
    if aligned:                      # the angles where axes line up: multiples of pi/2 inside the limits
        axes = [np.union1d(x, [k * np.pi / 2 for k in range(-4, 5) if a < k * np.pi / 2 < b]) if b > a else x
                for x, a, b in zip(axes, lo, hi)]
    grid, full = grid_points(axes, grid_budget)
    Ms = np.array([part(inertia(configuration(x))) for x in grid])
    vals = np.asarray(scaled_min_eigenvalue(Ms, block_floors))
    order = np.argsort(vals)[:REFINE_STARTS]
    best_x, best = grid[order[0]], float(vals[order[0]])
    evaluations = len(grid)
    spacing = (hi - lo) / max(per_axis - 1, 1)
    for i in order:
        x, fx, n = compass_search(value, grid[i], lo, hi, spacing, stop_below=1e-3 * SINGULAR_TOL,
                                  max_evaluations=refine_budget // REFINE_STARTS)
        evaluations += n
        if fx < best:
            best_x, best = x, fx
        if best <= 1e-3 * SINGULAR_TOL:
            break
    return _finding(model, coords, names, kinds_of, internal, best, best_x, configuration(best_x), False,
                    {"grid_points": len(grid), "per_axis": per_axis, "full_grid": full, "refine_starts": len(order),
                     "evaluations": evaluations, "seconds": time.perf_counter() - start,
                     "bound": grid_budget + refine_budget, "ranges": [[float(a), float(b)] for a, b in zip(lo, hi)]},
                    len(columns))


def grid_points(axes: list[np.ndarray], budget: int = GRID_BUDGET) -> tuple[np.ndarray, int]:
    """The grid over ``axes`` (one array of values per coordinate) and its size. Past
    ``GRID_BUDGET`` points (three levels per axis already exceed it from 8 internal joints: 3^12 =
    531,441 on a quadruped of point masses), ``GRID_BUDGET`` distinct points of it, seeded: each
    column a shuffle of the axis's levels repeated equally often, so every level of every joint
    (its limits and middle) appears in a third of the points, in combinations that vary."""
    full = int(np.prod([len(a) for a in axes]))
    if full <= budget:
        return np.array(list(itertools.product(*axes))).reshape(-1, len(axes)), full
    rng = np.random.default_rng(0)
    levels = np.stack([rng.permutation(np.arange(budget) % len(a)) for a in axes], axis=1)
    levels = np.unique(levels, axis=0)
    return np.stack([a[levels[:, k]] for k, a in enumerate(axes)], axis=1), full


def _finding(model, coords, names, links, internal, best, x, q, everywhere, coverage, columns) -> GroupFinding:
    labels = [_coordinate_name(model, k) for k in coords]
    at = {label: float(value) for label, value in zip(labels, x)}
    return GroupFinding(names, links, internal, bool(best <= SINGULAR_TOL), everywhere, float(best),
                        np.asarray(q).tolist(), at, coverage, columns)


def _coordinate_name(model: pin.Model, k: int) -> str:
    """The name of tangent coordinate ``k``: its joint's, with ``[i]`` for a joint of several."""
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.idx_v <= k < joint.idx_v + joint.nv:
            return model.names[j] if joint.nv == 1 else f"{model.names[j]}[{k - joint.idx_v}]"
    return f"coordinate {k}"
