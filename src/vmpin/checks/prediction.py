"""What the theory predicts for a formulation on a given robot: the paper's table, changed
where the robot's structure changes it.

Property 1 of the paper's bounded formulations fails on a robot whose M is singular or
unbounded whatever the parameterization:

- joints the loader found with no inertia behind them (``robot.massless_joints``: M is
  singular at every configuration; ``--massless lock`` removes them); in a fluid, whose added
  mass can give such a link inertia, the structural search below decides instead;
- a joint group of links that are not positive definite losing rank inside the joint
  limits (``search/rank_loss.py``: a fact of the model, found by the structural search that the
  measured verdict also reports, so prediction and measurement share that evidence);
- a translation joint inside the chain without limits (M grows along it).
"""

from __future__ import annotations

from ..formulations.base import Expected, Formulation
from ..models.robot import Robot
from ..search.rank_loss import rank_loss


def expected_for(f, robot: Robot) -> tuple[Expected, str]:
    """The theory's prediction for ``f`` on ``robot``, and why it differs from the paper's table."""
    if not isinstance(f, Formulation):
        return Expected(True, True, True), ""
    expected = f.expected
    if not expected.bounded:
        return expected, ""
    why = structural_reasons(f, robot)
    if why:
        return Expected(expected.consistent, False, expected.skew), "; ".join(why)
    return expected, ""


def structural_reasons(f: Formulation, robot: Robot) -> list[str]:
    """Why the structure of ``robot`` denies Property 1 to any formulation of it (empty: it does not)."""
    why = []
    env = getattr(robot, "environment", None)
    # The loader judges the rigid body; in a fluid the added mass can give a massless link inertia,
    # so there the structure (links judged on I_i + A_i) decides alone.
    fluid = env is not None and env.has_added_mass
    massless = [] if fluid else list(getattr(robot, "massless_joints", []))
    if massless:
        names = ", ".join(f"'{n}'" for n in massless[:6]) + (f" and {len(massless) - 6} more" if len(massless) > 6 else "")
        vehicle = robot.has_free_flyer and robot.model.names[1] in massless
        hint = "the vehicle's body has no inertia: give it an <inertial>" if vehicle else "hint: --massless lock"
        why.append(f"M is singular: joints {names} have no inertia behind them ({hint})")
    else:
        found = rank_loss(robot).found
        if found:
            why.append("M loses rank inside the joint limits: " + "; ".join(g.describe() for g in found))
    rigid = f.rigid_translation_coordinates()      # the vehicle's x, y, z; a fixed base's root slides
    inner = [name for k, name in f.unbounded_coordinates().items() if k not in rigid]
    if inner:
        why.append(f"M grows with the unbounded {', '.join(inner)}: no uniform bound")
    return why
