"""The robot in the meshcat scene: which geometry is drawn (its meshes, or equivalent-inertia
ellipsoids with sticks between joints and link axes), loading it through Pinocchio's
``MeshcatVisualizer``, its placements along a trajectory, and the camera framing it."""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from ..errors import ViewerError
from .objects import translation

if TYPE_CHECKING:
    from ..models.robot import Robot
    from .server import MeshcatServer

GEOMETRIES = ("auto", "meshes", "inertia")
ROOT = "vmpin"                        # scene path of everything vmpin draws

#: Link colours of the inertia drawing (no blue: it would vanish in meshcat's sky).
_PALETTE = ((0.95, 0.55, 0.10, 1.0), (0.20, 0.70, 0.35, 1.0), (0.85, 0.25, 0.30, 1.0),
            (0.60, 0.40, 0.80, 1.0), (0.90, 0.80, 0.20, 1.0), (0.30, 0.75, 0.75, 1.0))


def geometry(robot: Robot, kind: str) -> tuple[pin.GeometryModel, str]:
    """The geometry to draw for ``kind`` (one of :data:`GEOMETRIES`) and what it is."""
    if kind not in GEOMETRIES:
        raise ViewerError(f"geometry must be one of {', '.join(GEOMETRIES)}, got {kind!r}")
    visual = robot.visual_model if kind in ("auto", "meshes") else None
    if visual is not None:
        return visual, "meshes"
    if kind == "meshes":
        raise ViewerError(f"{robot.name} has no visual geometry; use geometry='inertia'")
    return inertia_geometry(robot.model), "inertia"


def inertia_geometry(model: pin.Model) -> pin.GeometryModel:
    """Equivalent-inertia ellipsoids (one per massive link), sticks between joints and link axes.

    A uniform solid ellipsoid of mass ``m`` with semi-axes ``a`` has principal
    inertias ``m (a_j^2 + a_k^2) / 5``, so ``a_i^2 = 5 (tr I - 2 I_i) / (2 m)``.
    """
    import coal

    geom = pin.GeometryModel()
    origins = pin.neutral(model)
    data = model.createData()
    pin.forwardKinematics(model, data, origins)
    extent = max([np.linalg.norm(data.oMi[j].translation) for j in range(model.njoints)] + [0.2])
    palette = _PALETTE
    for j in range(1, model.njoints):
        name = model.names[j]
        inertia = model.inertias[j]
        if inertia.mass > 1e-9:
            w, R = np.linalg.eigh(0.5 * (inertia.inertia + inertia.inertia.T))
            if np.linalg.det(R) < 0:
                R[:, 0] *= -1
            axes = np.sqrt(np.maximum(5.0 * (w.sum() - 2.0 * w) / (2.0 * inertia.mass), 1e-6))
            _add(geom, f"{name}_ellipsoid", j, pin.SE3(R, inertia.lever), coal.Ellipsoid(*axes),
                 palette[(j - 1) % len(palette)])
        offset = model.jointPlacements[j].translation
        parent = model.parents[j]
        if parent > 0 and np.linalg.norm(offset) > 1e-6:
            rot = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), offset).matrix()
            _add(geom, f"{name}_stick", parent, pin.SE3(rot, offset / 2),
                 coal.Cylinder(0.006 * extent, float(np.linalg.norm(offset))), (0.35, 0.35, 0.35, 1.0))
        for axis, colour in zip(np.eye(3), ((0.9, 0.1, 0.1, 1.0), (0.1, 0.7, 0.1, 1.0), (0.1, 0.2, 0.9, 1.0))):
            length = 0.08 * extent
            rot = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), axis).matrix()
            _add(geom, f"{name}_axis_{'xyz'[int(np.argmax(axis))]}", j, pin.SE3(rot, axis * length / 2),
                 coal.Cylinder(0.003 * extent, length), colour)
    return geom


def _add(geom: pin.GeometryModel, name: str, joint: int, placement: pin.SE3, shape: Any,
         colour: Sequence[float]) -> None:
    obj = pin.GeometryObject(name, joint, placement, shape)
    obj.meshColor = np.array(colour, dtype=float)
    geom.addGeometryObject(obj)


def load_geometry(server: MeshcatServer, vis: Any, model: pin.Model, geometry_model: pin.GeometryModel
                  ) -> tuple[Any, list[str]]:
    """Pinocchio's ``MeshcatVisualizer`` drawing ``geometry_model`` under ``ROOT/robot``, and
    the first line of each geometry's failure."""
    from pinocchio.visualize import MeshcatVisualizer

    viz = MeshcatVisualizer(model, None, geometry_model)
    with server.request("load the robot"), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        viz.initViewer(viewer=vis, loadModel=False)
        viz.loadViewerModel(rootNodeName=f"{ROOT}/robot")
    return viz, [str(w.message).strip().splitlines()[0] for w in caught
                 if issubclass(w.category, UserWarning) and "geometry" in str(w.message).lower()]


def animate_placements(anim: Any, vis: Any, viz: Any, model: pin.Model, qs: Sequence[np.ndarray],
                       times: np.ndarray) -> None:
    """Key frames of every drawn geometry's placement at ``times``, one per configuration."""
    data, gmodel, gdata = viz.data, viz.visual_model, viz.visual_data
    nodes = [viz.getViewerNodeName(g, pin.GeometryType.VISUAL) for g in gmodel.geometryObjects]
    for t, q in zip(times, qs):
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, gmodel, gdata)
        with anim.at_frame(vis, float(t)) as frame:
            for node, placement in zip(nodes, gdata.oMg):
                # position and quaternion only: the mesh scale set by display() stays
                frame[node].set_transform(placement.homogeneous)


def frame(vis: Any, viz: Any, model: pin.Model, qs: Sequence[np.ndarray]) -> None:
    """Centre the robot's drawing on the origin, where the camera looks, and back the
    camera off to see all of it (the world origin moves with the robot's drawing)."""
    data, gmodel, gdata = viz.data, viz.visual_model, viz.visual_data
    points = []
    for q in list(qs)[:: max(1, len(qs) // 20)]:
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, gmodel, gdata)
        points += [data.oMi[j].translation.copy() for j in range(1, model.njoints)]
        points += [placement.translation.copy() for placement in gdata.oMg]
    points = np.array(points)
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    reach = max(float(np.max(np.linalg.norm(points - centre, axis=1))), 0.3)
    vis[ROOT].set_transform(translation(*-centre))
    distance = max(1.2, 2.2 * reach + 0.6)
    direction = np.array([1.0, 0.7, 0.45]) / np.linalg.norm([1.0, 0.7, 0.45])
    x, y, z = distance * direction        # the camera's parent frame is y-up: (x, z, -y)
    vis["/Cameras/default/rotated/<object>"].set_property("position", [x, z, -y])
