"""Property 1: is M uniformly bounded, 0 < d1 <= sigma(M(q)) <= d2 < inf? With the reason.

Samples alone prove nothing about an infimum, so a "holds" rests on an argument:

1. **Structure** (formulations whose M is Pinocchio's, or an orthogonal congruence of it:
   body, pinocchio, newton-euler, mixed; ``shares_inertia_with``): if every link's spatial
   inertia is positive definite, M(q) is positive definite at every q, and M depends only
   on the joint coordinates; where those are angles or limited joints (compact), inf
   sigma_min > 0 and sup sigma_max < inf by continuity: a proof (``structure.py``). Links
   that are not positive definite are reduced to joint groups searched for rank loss
   (``search/rank_loss.py``). These formulations share one search (:func:`shared_search`).
2. **Search** (any other formulation): stratified samples, line searches inside the joint
   limits, the formulation's declared singular set, and the configurations where the
   model's M loses rank; the coverage is the reason.
3. **Growth** along the unbounded coordinates (``search/growth.py``), in the robot's own length.

d1 and d2 are estimates (from above of the infimum, from below of the supremum) in model
units; the verdict is judged on unit-invariant figures: the Jacobi-scaled smallest
eigenvalue ``d1_scaled`` against ``SINGULAR_TOL`` and the growth exponents.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..formulations.base import Formulation, robots_own
from ..search.growth import growth as growth_along
from .protocol import OUTPUT_FAILURES, finite
from ..search.rank_loss import RankLoss, rank_loss
from ..search.sampling import SearchBox, latin_hypercube
from ..search.descent import SCOUTS, Extreme, gradient_search, line_search
from ..search.space import SearchSpace
from ..search.spectrum import extremes, sample_extremes, stack_extremes
from ..search.state_stack import part_length
from .tolerances import SHARED_SPECTRUM_TOL, SINGULAR_TOL
from .why import pose_dependence, reason_for

__all__ = ["Boundedness", "boundedness", "extremes", "sample_extremes", "shared_search"]
#: Descents (and ascents) from this many of the best samples (8: on the test ROV and on
#: falcon_bravo7_no_ee every seed reaches the reference's infimum; 4 did not).
STARTS = 4


@dataclass
class Boundedness:
    holds: bool
    d1: float                       #: estimate from above of inf sigma_min(M), model units
    d2: float                       #: estimate from below of sup sigma_max(M), model units
    d1_scaled: float                #: smallest lambda_min(D^-1/2 M D^-1/2) found: unit-invariant
    argmin_q: list[float]
    argmax_q: list[float]
    reason: str
    argument: str                   #: "proof", "search", "singular" or "unbounded"
    found_by: dict[str, str] = field(default_factory=dict)
    structure: dict[str, Any] | None = None
    pose_dependence: dict[str, Any] = field(default_factory=dict)
    growth: dict[str, Any] = field(default_factory=dict)
    singular_set: dict[str, Any] | None = None
    shared_with: str | None = None
    failure: dict[str, Any] | None = None
    #: ``vmpin.certify``'s certified bounds of d1 and d2 (``check(..., certify=...)``), or None
    certificate: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return dict(vars(self))


def _key(f, robot) -> str | None:
    """The class of M ``f`` belongs to (one search per class), or None for its own search: only the
    robot's own instances (``robots_own``) are members, one made with other link inertias is not."""
    if not robots_own(f, robot):
        return None
    key = f.shares_inertia_with or f.name
    return key if key == "body" else None


def boundedness(f, run) -> Boundedness:
    """Judge Property 1 for formulation ``f`` of ``run.robot`` (``run``: see ``run.Run``)."""
    key = _key(f, run.robot)
    if key is None:
        return own_search(f, run)
    if key not in run.shared:
        rep = run.robot.formulation(key)
        rng = np.random.default_rng([run.seed, zlib.crc32(key.encode())])
        run.shared[key] = shared_search(rep, run.robot, run.box, rng, run.samples, run.refine, _sampled(f, run))
    result = run.shared[key]
    if f.name == key:
        return result
    verified = _verify_shared(f, run.robot.formulation(key), run.states[:8])
    pose = {**pose_dependence(f, run.robot, run.generator(2)), "shared_spectrum": verified}
    out = Boundedness(**{**vars(result), "shared_with": key, "pose_dependence": pose})
    out.reason = (f"M has the singular values of {key}'s M at the same configuration (declared: "
                  f"{type(f).__name__}.shares_inertia_with = '{key}'; verified at {verified['states']} states, max rel. "
                  f"difference {verified['max_rel_difference']:.1e}), so {key}'s argument and search are its own: "
                  + result.reason)
    if not verified["holds"]:
        out.holds, out.argument = False, "search"
        out.reason = (f"declares the singular values of {key}'s M but differs from them by "
                      f"{verified['max_rel_difference']:.2g} (tolerance {SHARED_SPECTRUM_TOL:g})")
    return out


def _sampled(f, run) -> tuple[np.ndarray, np.ndarray | None] | None:
    """The Pinocchio configurations of ``run``'s sampled states and Pinocchio's M there (None when
    not formed in one piece), when they were stratified over the box (``sampling.sample_stack``:
    a Latin hypercube, the search's own design) and the robot has no mimic joints; else None (the
    search draws its own). The stacked route holds both; the one-state route maps its states back
    (``to_pinocchio``: the same configurations to round-off) and the search forms M."""
    if run.box.reduction is not None or "guarantee" not in run.coverage or len(run.states) < 2:
        return None
    stack = getattr(run, "stack", None)
    if stack is not None and stack.sampled_configurations is not None:
        return stack.sampled_configurations, stack.sampled_inertia
    zero = np.zeros(f.nv)
    return np.array([np.asarray(f.to_pinocchio(q, zero)[0], dtype=float) for q, _ in run.states]), None


def shared_search(rep, robot, box: SearchBox, rng: np.random.Generator, samples: int, refine: bool,
                  sampled: tuple[np.ndarray, np.ndarray | None] | None = None) -> Boundedness:
    """The search of the M that body, pinocchio, newton-euler and mixed share (Pinocchio's, with
    the fluid's added mass; with mimic joints ``G^T M G``: ``search/space.py``). It moves through
    Pinocchio configurations; the extremes are reported in ``rep``'s coordinates. It starts from
    the stratified samples of the first formulation of the class checked (``sampled``: their
    Pinocchio configurations and M, which that formulation's sampler formed already: the same Latin
    hypercube over the box, one M stack fewer), or draws its own."""
    structure = rank_loss(robot)
    space = SearchSpace(rep, robot, box)
    floors = space.floors
    if sampled is not None:
        q_pins, M_sampled = list(sampled[0]), sampled[1]
    else:
        q_pins = box.configurations(latin_hypercube(rng, max(samples, 2), box.model.nv))
        M_sampled = None
    unbounded = rep.unbounded_coordinates()
    free = np.ones(rep.nv, dtype=bool)
    if box.free_flyer_root:
        free[:6] = False                          # body-frame velocities: M does not see the vehicle pose
    free[list(unbounded)] = False
    free[list(rep.rigid_translation_coordinates())] = False     # nor a fixed base's root slides
    descents = bool(refine and free.any())
    # exact where it is read: the samples the descents start from (ranked), else the extremes alone
    keep = max(SCOUTS, STARTS) if descents else 1
    size = part_length(space.nv)
    if M_sampled is not None:
        lams = stack_extremes(M_sampled, floors, exact=False, keep=keep)
    else:
        lams = np.concatenate([stack_extremes(space.inertia_stack(q_pins[k:k + size]), floors, exact=False,
                                              keep=keep) for k in range(0, len(q_pins), size)])
    if descents:
        d1, d2 = gradient_search(space, free, q_pins, lams[:, :2], STARTS)
    else:
        i, j = int(np.argmin(lams[:, 0])), int(np.argmax(lams[:, 1]))
        d1 = Extreme(float(lams[i, 0]), q_pins[i], f"{len(q_pins)} stratified samples")
        d2 = Extreme(float(lams[j, 1]), q_pins[j], f"{len(q_pins)} stratified samples")
    scaled = [float(np.min(lams[:, 2])), extremes(space.inertia(d1.q), floors)[2]]
    for g in structure.found:                     # the configurations where a joint group loses rank
        lo, _, sc = extremes(space.inertia(np.asarray(g.q)), floors)
        scaled.append(sc)
        if lo < d1.value:
            d1 = Extreme(lo, np.asarray(g.q), "the rank-loss search of the joint groups (structure)")
    d1.q, d2.q = space.to_rep(np.asarray(d1.q)), space.to_rep(np.asarray(d2.q))
    pose = pose_dependence(rep, robot, rng)
    q0 = space.to_rep(q_pins[0])
    grown = growth_along(rep, q0, unbounded, box.length, lambda q: extremes(rep.inertia(q), floors),
                         _room(robot.model, q_pins[0], {int(space.keep_v[k]): k for k in unbounded}))
    d1, d2 = _extend_by_growth(d1, d2, grown)
    return _verdict(rep, robot, d1, d2, min(scaled), structure, pose, grown, None, samples=len(q_pins))


def own_search(f, run) -> Boundedness:
    """The search of a formulation whose M is its own (euler-zyx, inertial, user)."""
    robot, box = run.robot, run.box
    qs = [q for q, _ in run.states] or [f.random_state(run.generator(1))[0]]
    stacked = getattr(run, "stack", None)
    lams = None
    if stacked is not None:                          # by parts (state_stack.py), each part's M in one call
        parts = [part.inertia for part in stacked.parts()]
        if all(np.isfinite(Ms).all() for Ms in parts):
            lams = np.concatenate([stack_extremes(Ms, exact=False) for Ms in parts])   # only its extremes are used
    if lams is None:                                 # one state at a time: a failure names its state
        Ms = []
        for q in qs:
            try:
                Ms.append(finite(f.inertia(q), f"{f.name}: inertia"))
            except OUTPUT_FAILURES as exc:
                return _failure(exc, q)
        lams = stack_extremes(np.array(Ms), exact=False)     # only its extremes are used
    unbounded = f.unbounded_coordinates()
    admissible = _admissible(f, box)
    i, j = int(np.argmin(lams[:, 0])), int(np.argmax(lams[:, 1]))
    d1 = Extreme(float(lams[i, 0]), qs[i], run.coverage["sampler"])
    d2 = Extreme(float(lams[j, 1]), qs[j], run.coverage["sampler"])
    scaled = [float(np.min(lams[:, 2]))]

    def extremes_of(q):
        return extremes(finite(f.inertia(q), f"{f.name}: inertia"))

    def sigma_of(q):
        sigma = np.abs(np.linalg.eigvalsh(finite(f.inertia(q), f"{f.name}: inertia")))
        return float(sigma.min()), float(sigma.max())

    try:
        singular = _singular_set(f, d1.q, extremes_of)
        grown = growth_along(f, qs[0], unbounded, box.length, extremes_of)
        decided = [f"its singular set ({singular['where']})"] if singular and \
            singular["scaled_lambda_min"] <= SINGULAR_TOL else []
        decided += [f"growth along {name}" for name, g in grown.items() if g["unbounded"]]
        if run.refine and not decided:
            axes = [k for k in range(f.nv) if k not in unbounded]
            d1, d2 = line_search(f, admissible, d1.q, d2.q, d1.value, d2.value, axes, sigma_of)
            scaled.append(extremes_of(d1.q)[2])
        elif run.refine:
            d1.found_by = d2.found_by = (f"{run.coverage['sampler']} (no line searches: the verdict is decided by "
                                         f"{decided[0]})")
        for label, q in _probes(f, robot, d1.q):
            lo, _, sc = extremes_of(q)
            scaled.append(sc)
            if lo < d1.value:
                d1 = Extreme(lo, np.asarray(q), label)
        if singular is not None:
            scaled.append(singular["scaled_lambda_min"])
            if singular["sigma_min"] < d1.value:
                d1 = Extreme(singular["sigma_min"], np.asarray(singular["q"]), f"its singular set ({singular['where']})")
    except OUTPUT_FAILURES as exc:
        return _failure(exc, None)
    d1, d2 = _extend_by_growth(d1, d2, grown)
    pose = pose_dependence(f, robot, run.generator(2))
    structure = rank_loss(robot) if isinstance(f, Formulation) else None
    return _verdict(f, robot, d1, d2, min(scaled), structure, pose, grown, singular, samples=len(qs), own=True)


def _verdict(f, robot, d1: Extreme, d2: Extreme, d1_scaled: float, structure: RankLoss | None, pose, grown,
             singular, *, samples: int, own: bool = False) -> Boundedness:
    grows = [name for name, g in grown.items() if g["unbounded"]]
    regular = d1_scaled > SINGULAR_TOL
    rank_lost = bool(structure and structure.found) and not own
    holds = regular and not grows and not rank_lost
    if rank_lost or not regular:
        argument = "singular"
    elif grows:
        argument = "unbounded"
    elif not own and structure is not None and structure.proved:
        argument = "proof"
    else:
        argument = "search"
    reason = reason_for(argument, f, robot, d1, d2, d1_scaled, structure, pose, grown, grows, singular, samples, own)
    return Boundedness(bool(holds), d1.value, d2.value, float(d1_scaled), np.asarray(d1.q).tolist(),
                       np.asarray(d2.q).tolist(), reason, argument, {"d1": d1.found_by, "d2": d2.found_by},
                       structure.to_dict() if structure is not None else None, pose, grown, singular)


def _extend_by_growth(d1: Extreme, d2: Extreme, grown: dict[str, Any]) -> tuple[Extreme, Extreme]:
    for name, g in grown.items():
        lo, hi = np.asarray(g["lambda_min"]), np.asarray(g["lambda_max"])
        reliable = lo > 1e3 * np.finfo(float).eps * hi              # sigma_min above round-off only
        if reliable.any() and lo[reliable].min() < d1.value:
            d1 = Extreme(float(lo[reliable].min()), np.asarray(g["argmin_q"]), f"the walk along {name}")
        if g["lambda_max"] and g["lambda_max"][-1] > d2.value:
            d2 = Extreme(g["lambda_max"][-1], np.asarray(g["argmax_q"]), f"the walk along {name}")
    return d1, d2


def _room(model, q_pin: np.ndarray, unbounded: dict[int, int]) -> dict[int, tuple[float, float]]:
    """How far each unbounded joint coordinate may move down and up inside its limits
    (``unbounded``: Pinocchio velocity index -> the formulation's; keyed by the latter)."""
    room = {}
    for k, own in unbounded.items():
        for j in range(2, model.njoints):
            joint = model.joints[j]
            if joint.idx_v == k and joint.nq == 1:
                x = q_pin[joint.idx_q]
                room[own] = (x - model.lowerPositionLimit[joint.idx_q], model.upperPositionLimit[joint.idx_q] - x)
    return room


def _admissible(f, box: SearchBox):
    """``q -> bool``: the Pinocchio configuration of ``q`` keeps every limited joint in its limits."""
    idx, lo, hi = box.iq[box.limited], box.lo[box.limited] - 1e-9, box.hi[box.limited] + 1e-9

    def admissible(q) -> bool:
        try:
            q_pin = f.to_pinocchio(q, np.zeros(f.nv))[0]
        except OUTPUT_FAILURES + (NotImplementedError,):
            return False
        x = np.asarray(q_pin)[idx]
        return bool(np.all((x >= lo) & (x <= hi)))

    return admissible


def _probes(f, robot, q) -> list[tuple[str, np.ndarray]]:
    """The model's rank-loss configurations in ``f``'s coordinates (where its M must be singular too)."""
    out = []
    for g in rank_loss(robot).found:
        try:
            out.append((f"the model's rank loss ({', '.join(g.joints[:3])})", f.from_pinocchio(np.asarray(g.q), None)[0]))
        except (NotImplementedError, AttributeError) + OUTPUT_FAILURES:
            continue
        except Exception:                                         # noqa: BLE001 - e.g. euler-zyx at pitch pi/2
            continue
    return out


def _singular_set(f, q: np.ndarray, extremes_of) -> dict[str, Any] | None:
    finder = getattr(f, "singular_configurations", None)
    if finder is None:
        return None
    worst = None
    for label, qs in finder(q):
        lo, hi, sc = extremes_of(qs)
        entry = {"where": label, "sigma_min": lo, "sigma_max": hi, "cond": hi / lo if lo > 0 else float("inf"),
                 "scaled_lambda_min": sc, "q": np.asarray(qs).tolist()}
        if worst is None or lo < worst["sigma_min"]:
            worst = entry
    return worst


def _verify_shared(f, rep, states) -> dict[str, Any]:
    """Whether ``f``'s M has ``rep``'s singular values at the same Pinocchio configuration."""
    worst = 0.0
    for q, _ in states:
        q_pin = f.to_pinocchio(q, np.zeros(f.nv))[0]
        a, b = np.linalg.eigvalsh(f.inertia(q)), np.linalg.eigvalsh(rep.inertia(rep.from_pinocchio(q_pin, None)[0]))
        worst = max(worst, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    return {"states": len(states), "max_rel_difference": worst, "tolerance": SHARED_SPECTRUM_TOL,
            "holds": worst <= SHARED_SPECTRUM_TOL}


def _failure(exc: Exception, q) -> Boundedness:
    """A formulation's own output failed (NaN, inf, an invalid state from its map): NO, with the state."""
    state = [] if q is None else np.asarray(q, dtype=float).tolist()
    where = " at the sampled state argmin_q" if state else " during the search"
    return Boundedness(False, float("nan"), float("nan"), float("nan"), state, state,
                       f"{exc}{where}: a failure, never a skipped sample", "failure",
                       failure={"reason": str(exc), "what": getattr(exc, "what", None), "q": state})
