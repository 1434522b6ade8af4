"""What the theory predicts for a formulation on a given robot: the paper's table, changed
where the robot's structure changes it (a translation joint inside the chain makes every
M unbounded)."""

from __future__ import annotations

from ..formulations.base import Expected, Formulation
from ..robot import Robot


def expected_for(f, robot: Robot) -> tuple[Expected, str]:
    """The theory's prediction for ``f`` on ``robot``, and why it differs from the paper's table."""
    if not isinstance(f, Formulation):
        return Expected(True, True, True), ""
    expected = f.expected
    rigid = f.rigid_translation_coordinates()      # the vehicle's x, y, z; a fixed base's root slides
    inner = [name for k, name in f.unbounded_coordinates().items() if k not in rigid]
    if inner and expected.bounded:
        return (Expected(expected.consistent, False, expected.skew),
                f"M grows with the unbounded {', '.join(inner)}: no uniform bound")
    return expected, ""
