"""The words of a Property 1 verdict: the argument, what was searched, the figures.

``reason_for`` writes the ``reason`` of :class:`~vmpin.checks.boundedness.Boundedness`
(the table's "why" lines and the JSON), and :func:`pose_dependence` measures how M
and its singular values change when only the vehicle pose changes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..search.growth import DECADES
from ..search.spectrum import extremes
from .tolerances import GROWTH_EXPONENT, SINGULAR_TOL


def pose_dependence(f, robot, rng: np.random.Generator, pairs: int = 8) -> dict[str, Any]:
    """Max relative change of M and of its extreme eigenvalues when only the vehicle pose changes."""
    if not robot.has_free_flyer:
        return {"tested": False}
    dm = de = 0.0
    for _ in range(pairs):
        try:
            q, _ = f.random_state(rng)
            q_pin, _ = f.to_pinocchio(q, np.zeros(f.nv))
            other = q_pin.copy()
            other[:7] = robot.state_space.random_configuration(rng)[:7]
            q2, _ = f.from_pinocchio(other, None)
        except (NotImplementedError, AttributeError):
            return {"tested": False}
        M, M2 = f.inertia(q), f.inertia(q2)
        dm = max(dm, float(np.linalg.norm(M - M2) / np.linalg.norm(M)))
        e, e2 = np.array(extremes(M)[:2]), np.array(extremes(M2)[:2])
        de = max(de, float(np.max(np.abs(e - e2) / np.abs(e).max())))
    return {"tested": True, "pairs": pairs, "max_rel_change_M": dm, "max_rel_change_eigenvalues": de}


def _pose_words(pose: dict[str, Any]) -> str | None:
    if not pose.get("tested"):
        return None
    if pose["max_rel_change_M"] < 1e-12:
        return (f"M does not depend on the vehicle pose (max rel. change {pose['max_rel_change_M']:.1e} "
                f"over {pose['pairs']} pose pairs)")
    if pose["max_rel_change_eigenvalues"] < 1e-10:
        return (f"M depends on the vehicle pose (rel. change {pose['max_rel_change_M']:.2g}) but its singular "
                f"values do not ({pose['max_rel_change_eigenvalues']:.1e}): T is orthogonal")
    return f"M and its singular values depend on the vehicle pose (rel. change {pose['max_rel_change_eigenvalues']:.2g})"


def _growth_words(grown: dict[str, Any], grows: list[str]) -> str | None:
    if grows:
        g = grown[grows[0]]
        return (f"unbounded along {', '.join(grows)}: sigma_max grows like |s|^{g['sigma_max_exponent']:.2f} "
                f"({g['lambda_max'][0]:.3g} at s = L, {g['lambda_max'][-1]:.3g} at {abs(g['distances'][-1]):.3g}), "
                f"sigma_min like |s|^{g['sigma_min_exponent']:.2f} (threshold |exponent| > {GROWTH_EXPONENT:g})")
    if grown:
        far = max(abs(g["distances"][-1]) for g in grown.values())
        worst = max(abs(g["sigma_max_exponent"]) for g in grown.values())
        return (f"no growth along the {len(grown)} unbounded coordinates (walked to {far:.3g}, "
                f"{10 ** DECADES[-1]:.0e} robot lengths; |exponent| <= {worst:.2f})")
    return None


def _estimates(d1, d2, d1_scaled: float) -> str:
    return (f"d1 = {d1.value:.4g} (model units; an estimate from above of inf sigma_min, by {d1.found_by}), "
            f"d2 = {d2.value:.4g} (from below of sup sigma_max), scaled d1 = {d1_scaled:.3g} "
            f"(smallest eigenvalue of D^-1/2 M D^-1/2, unit-free; singular at or below {SINGULAR_TOL:g})")


def _links_words(structure) -> str:
    parts = [f"'{d.name}' ({d.kind})" for d in structure.deficient[:6]]
    more = f" and {len(structure.deficient) - 6} more" if len(structure.deficient) > 6 else ""
    return f"the links of joints {', '.join(parts)}{more} are not positive definite"


def _proof_words(f, robot, structure, L: float) -> str:
    env = getattr(robot, "environment", None)
    fluid = env is not None and env.has_added_mass
    inertia = "generalized inertia I_i + A_i (the fluid's added mass A_i included)" if fluid else "spatial inertia"
    if structure.all_links_positive_definite:
        test = ("its translational block and its rotational block about the centre" if fluid else
                "m_i > 0, rotational inertia eigenvalues")
        links = (f"every link's {inertia} is positive definite ({test} > {SINGULAR_TOL:g} m_i L^2, L = {L:.3g})")
    else:
        links = (f"{_links_words(structure)} ({inertia}), but none of their joint groups can lose rank: "
                 + "; ".join(g.describe() for g in structure.groups))
    rigid = f.rigid_translation_coordinates()
    unbounded = f.unbounded_coordinates()
    inner = [name for k, name in unbounded.items() if k not in rigid]
    first = 6 if robot.has_free_flyer else 0                      # the vehicle's x, y, z are its pose
    slides = [_coordinate_label(robot, f, k, unbounded) for k in sorted(rigid) if k >= first]
    independent = (["the vehicle pose"] if robot.has_free_flyer else []) + \
        ([f"the root slides {', '.join(slides)}"] if slides else [])
    where = (f"M does not depend on {' or '.join(independent)} (body-frame velocities) and depends continuously on "
             "the other coordinates, angles or limited joints (compact)" if independent else
             "M depends continuously on the joint coordinates, angles or limited joints (compact)")
    if inner:
        where += (f"; along the unbounded {', '.join(inner)} M is a polynomial of degree <= 2 (a translation), "
                  "found constant by the walk")
    return (f"proof: {links}, so M(q) is positive definite at every q; {where}: inf sigma_min > 0 and "
            "sup sigma_max < inf by continuity")


def _coordinate_label(robot, f, k: int, unbounded: dict[int, str]) -> str:
    """A velocity coordinate's name: the unbounded name, else its Pinocchio joint's (``f``'s
    coordinates end with Pinocchio's joints)."""
    if k in unbounded:
        return unbounded[k]
    model, red = robot.model, getattr(f, "reduction", None)          # MimicReduced: its kept columns
    full = int(red.keep_v[k]) if red is not None else k + (model.nv - f.nv)
    for j in range(1, model.njoints):
        if model.joints[j].idx_v <= full < model.joints[j].idx_v + model.joints[j].nv:
            return f"'{model.names[j]}'"
    return f"coordinate {k}"


def reason_for(argument: str, f, robot, d1, d2, d1_scaled: float, structure, pose, grown, grows, singular,
               samples: int, own: bool) -> str:
    parts = [p for p in (_pose_words(pose), _growth_words(grown, grows)) if p]
    L = structure.length if structure is not None else None
    if argument == "proof":
        parts.insert(0, _proof_words(f, robot, structure, L))
    elif argument == "search" and not own and structure is not None:
        groups = "; ".join(g.describe() for g in structure.groups)
        parts.insert(0, f"{_links_words(structure)}: M is positive definite wherever none of their joint groups "
                        f"loses rank, and none was found to: {groups}")
    elif argument == "search":
        parts.insert(0, f"no structural argument for this M (its own coordinates): searched {samples} states "
                        f"({d1.found_by.split(',')[0]}), line searches inside the joint limits, its declared singular "
                        "set and the model's rank-loss configurations; nothing singular found")
    elif argument == "singular":
        if structure is not None and structure.found and not own:
            links = f" ({_links_words(structure)})" if structure.deficient else ""
            parts.insert(0, f"M loses rank: {'; '.join(g.describe() for g in structure.found)}{links}")
        elif singular is not None:
            parts.insert(0, f"singular at {singular['where']}: sigma_min = {singular['sigma_min']:.3g}, "
                            f"cond(M) = {singular['cond']:.3g}")
        else:
            parts.insert(0, f"singular M: scaled d1 = {d1_scaled:.2g} at argmin_q, found by {d1.found_by} "
                            "(a coordinate singularity, or bodies without inertia behind a joint)")
    parts.append(_estimates(d1, d2, d1_scaled))
    return "; ".join(parts)
