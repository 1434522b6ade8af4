"""The paper's per-link momenta ``h_i = I_i P_i v = [p_i; l_i]`` as arrows: for each link i
its linear momentum ``p_i`` (and, optionally, its angular momentum ``l_i``) drawn from the
link's centre of mass, in the world frame, one scale for all links and frames.

``p_i`` and ``l_i`` come from the body formulation (``momenta``, each link's own frame,
``l_i`` about the link frame's origin) and are rotated to the world by the link's
placement ``oMi[i]``. Each arrow is a cylinder shaft and a cone head (meshcat's
``CylinderGeometry`` runs along its y axis); its node holds the foot and the direction,
its shaft's and head's nodes the length, so an animation moves all three.

Velocities: the pitch sweep turns the base about its pitch axis (the body y axis, roll =
yaw = 0) at the sweep's own mean pitch rate (its pitch span over its duration) with the
joints still; a simulated run (``vmpin simulate --trajectory``) uses its own velocities; every
other state or trajectory uses one seeded random velocity
(``normal(0, 1)`` per component, ``numpy.random.default_rng(seed)``) unless one is given.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from ..errors import ViewerError
from ..state import base_rpy
from .objects import translation

if TYPE_CHECKING:
    from ..models.robot import Robot
    from .trajectories import Trajectory

NODE = "momenta"                 # under scene.ROOT
KINDS = ("linear", "angular")
#: Arrow colours (unlit, so drawn exactly): magenta p_i, cyan l_i; neither is in the link palette.
COLOURS = {"linear": 0xFF00FF, "angular": 0x00FFFF}
#: The longest arrow (over links and frames) is this fraction of the robot's size.
FRACTION = 0.4
MODES = (False, True, "linear", "both")


def kinds(mode: bool | str) -> tuple[str, ...]:
    """The arrows drawn for ``momenta=mode``: none, ``p_i`` (True/"linear"), or both."""
    if mode not in MODES:
        raise ViewerError(f"momenta must be one of False, True, 'linear', 'both', got {mode!r}")
    return () if mode is False else ("linear", "angular") if mode == "both" else ("linear",)


@dataclass
class Arrows:
    """Feet (centres of mass) and vectors of each link's arrows, world frame, per frame."""

    feet: np.ndarray                          # (frames, nlinks, 3)
    vectors: dict[str, np.ndarray]            # kind -> (frames, nlinks, 3), momentum units


def world_momenta(robot: Robot, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centres of mass ``oMi[i] * c_i``, ``R_i p_i`` and ``R_i l_i`` of links 1..n, each (nlinks, 3)."""
    model = robot.model
    body = robot.formulation("body")
    h = getattr(body, "inner", body).momenta(q, v)        # Pinocchio's (q, v), mimic joints included
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    placements = [data.oMi[i] for i in range(1, model.njoints)]
    feet = np.array([M.act(model.inertias[i].lever) for i, M in enumerate(placements, start=1)])
    linear = np.array([M.rotation @ h[k, :3] for k, M in enumerate(placements)])
    angular = np.array([M.rotation @ h[k, 3:] for k, M in enumerate(placements)])
    return feet, linear, angular


def velocities(robot: Robot, trajectory: Trajectory | None, v: np.ndarray | None, seed: int,
               fps: float = 8.0) -> list[np.ndarray]:
    """One Pinocchio velocity per state shown (the module docstring says which)."""
    if v is not None:
        v = robot.state_space.check_v(v)
    if trajectory is None:
        return [v if v is not None else robot.pinocchio_velocity(np.random.default_rng(seed).normal(size=robot.nv))]
    if v is None and trajectory.vs is not None:         # a simulated run: its own velocities
        return list(trajectory.vs)
    if v is None and trajectory.name == "pitch-sweep" and robot.has_free_flyer:
        pitches = [base_rpy(q)[1] for q in trajectory.qs]
        seconds = max(sum(trajectory.durations[:-1]) / fps, 1e-9)
        v = np.zeros(robot.model.nv)
        v[4] = (pitches[-1] - pitches[0]) / seconds    # free flyer v = [v_lin, omega] in the base frame
    if v is None:
        v = robot.pinocchio_velocity(np.random.default_rng(seed).normal(size=robot.nv))
    return [v] * len(trajectory.qs)


def compute(robot: Robot, qs: Sequence[np.ndarray], vs: Sequence[np.ndarray]) -> Arrows:
    feet, linear, angular = zip(*(world_momenta(robot, q, v) for q, v in zip(qs, vs)))
    return Arrows(np.array(feet), {"linear": np.array(linear), "angular": np.array(angular)})


def size(feet: np.ndarray) -> float:
    """The robot's size: twice the largest distance of a centre of mass from their mean, the
    largest over the frames (at least 0.3)."""
    spread = np.linalg.norm(feet - feet.mean(axis=1, keepdims=True), axis=2)
    return max(2.0 * float(spread.max()), 0.3)


def lengths(arrows: Arrows, kind: str) -> np.ndarray:
    """Arrow lengths (frames, nlinks): the longest is ``FRACTION * size``."""
    norms = np.linalg.norm(arrows.vectors[kind], axis=2)
    top = float(norms.max())
    return np.zeros_like(norms) if top <= 0 else norms * (FRACTION * size(arrows.feet) / top)


def _pose(foot: np.ndarray, vector: np.ndarray, length: float, radius: float
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[float]]:
    """Transforms of the arrow node, its shaft and its head, and the head's scale."""
    n = np.linalg.norm(vector)
    direction = vector / n if n > 0 else np.array([0.0, 0.0, 1.0])
    T = translation(*foot)
    T[:3, :3] = pin.Quaternion.FromTwoVectors(np.array([0.0, 1.0, 0.0]), direction).matrix()
    head = min(6.0 * radius, 0.4 * length)
    shaft = max(length - head, 1e-6)
    S = translation(0.0, shaft / 2, 0.0) @ np.diag([1.0, shaft, 1.0, 1.0])
    s = max(head / (6.0 * radius), 1e-6)
    H = translation(0.0, shaft + head / 2, 0.0) @ np.diag([s, s, s, 1.0])
    return T, S, H, [s, s, s]


def draw(vis: Any, root: Any, robot: Robot, arrows: Arrows, which: Sequence[str], anim: Any = None,
         times: np.ndarray | None = None) -> None:
    """The arrows of the first frame under ``root`` (= ``vis[ROOT/momenta]``), and key frames of
    all frames in ``anim`` when given."""
    import meshcat.geometry as mg

    root.delete()
    if not which:
        return
    radius = 0.012 * size(arrows.feet)
    names = [robot.model.names[i] for i in range(1, robot.model.njoints)]
    for kind in which:
        L = lengths(arrows, kind)
        # Drawn over the robot (an arrow starts inside its link), under the panel: transparent
        # objects come after the opaque ones, farthest first, and the panel is nearest.
        material = mg.MeshBasicMaterial(color=COLOURS[kind], transparent=True, opacity=1.0,
                                        depthTest=False, depthWrite=False)
        for k, name in enumerate(names):
            node = root[f"{kind}/{name}"]
            node["shaft"].set_object(mg.Cylinder(1.0, radius), material)
            node["head"].set_object(mg.Cylinder(6.0 * radius, radiusTop=0.0, radiusBottom=2.5 * radius),
                                    material)
            T, S, H, _ = _pose(arrows.feet[0, k], arrows.vectors[kind][0, k], L[0, k], radius)
            node.set_transform(T)
            node["shaft"].set_transform(S)
            node["head"].set_transform(H)
            if anim is None or times is None:
                continue
            for f, t in enumerate(times):
                T, S, H, s = _pose(arrows.feet[f, k], arrows.vectors[kind][f, k], L[f, k], radius)
                anim.at_frame(node, float(t)).set_transform(T)
                shaft_at, head_at = anim.at_frame(node["shaft"], float(t)), anim.at_frame(node["head"], float(t))
                shaft_at.set_transform(translation(*S[:3, 3]))       # position (and no rotation) only
                shaft_at.set_property("scale", "vector3", [1.0, float(S[1, 1]), 1.0])
                head_at.set_transform(translation(*H[:3, 3]))
                head_at.set_property("scale", "vector3", [float(x) for x in s])
