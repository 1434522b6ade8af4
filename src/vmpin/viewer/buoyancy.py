"""Each link's centre of buoyancy as a small sphere (``buoyancy=True``; on by default when the
robot's hydrodynamics give links a volume).

The centres come from ``robot.environment`` (``dynamics/restoring.py``: each buoyant link's
centre of buoyancy in its Pinocchio joint's frame) placed by ``forwardKinematics``; the spheres
are drawn over the robot (no depth test) in a green no link palette colour uses, one radius
for all (``RADIUS`` of the robot's size), and move with an animation's key frames.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from ..errors import ViewerError
from .objects import translation

if TYPE_CHECKING:
    from ..models.robot import Robot

NODE = "buoyancy"                 # under scene.ROOT
COLOUR = 0x7CFC00                 # lawn green: not in the link palette, the sky or the momentum arrows
#: Sphere radius as a fraction of the robot's size (its joints' spread).
RADIUS = 0.02


def enabled(robot: Robot, option: bool | None) -> bool:
    """Whether to draw the centres: ``None`` means "when some link displaces water"."""
    if option not in (None, True, False):
        raise ViewerError(f"buoyancy must be True, False or None, got {option!r}")
    has = bool(robot.environment.restoring_terms.bodies)
    if option and not has:
        raise ViewerError(f"{robot.name} has no link with a volume: no centre of buoyancy to draw")
    return has if option is None else bool(option)


def centres(robot: Robot, q: np.ndarray) -> tuple[list[str], np.ndarray]:
    """Names of the buoyant links and their centres of buoyancy in the world (n, 3) at ``q``."""
    model, data = robot.model, robot.model.createData()
    pin.forwardKinematics(model, data, q)
    bodies = robot.environment.restoring_terms.bodies
    return [b.link for b in bodies], np.array([data.oMi[b.joint].act(b.center) for b in bodies]).reshape(-1, 3)


def draw(vis: Any, root: Any, robot: Robot, qs: Sequence[np.ndarray], anim: Any = None,
         times: np.ndarray | None = None) -> None:
    """Spheres at the centres of the first configuration under ``root`` (= ``vis[ROOT/buoyancy]``),
    and key frames of all of them in ``anim`` when given."""
    import meshcat.geometry as mg

    root.delete()
    names, first = centres(robot, qs[0])
    frames = [first] + [centres(robot, q)[1] for q in qs[1:]] if anim is not None else [first]
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, qs[0])
    joints = np.array([data.oMi[j].translation for j in range(robot.model.njoints)])
    size = max(float(np.ptp(joints, axis=0).max()), 0.3)
    material = mg.MeshBasicMaterial(color=COLOUR, transparent=True, opacity=1.0, depthTest=False, depthWrite=False)
    for k, name in enumerate(names):
        node = root[name]
        node.set_object(mg.Sphere(RADIUS * size), material)
        node.set_transform(translation(*first[k]))
        if anim is None or times is None:
            continue
        for f, t in enumerate(times):
            anim.at_frame(node, float(t)).set_transform(translation(*frames[f][k]))
