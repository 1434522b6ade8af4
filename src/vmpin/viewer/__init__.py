"""The meshcat browser viewer: a robot, its states, and sigma(M) of each formulation.

A :class:`Viewer` owns one meshcat server process bound to 127.0.0.1 (both its
ZMQ and its HTTP socket; meshcat's own ``zmqserver`` listens for HTTP on every
interface), draws the robot with Pinocchio's ``MeshcatVisualizer`` (its meshes,
or equivalent-inertia ellipsoids when the source has no geometry), and shows a
head-up panel with ``sigma_min(M)`` and ``cond(M)`` of the chosen formulations
for the displayed state. :meth:`Viewer.animate` plays a pitch sweep through the
Euler-angle singularity, random states, or states from a JSON file, as a meshcat
animation that :meth:`Viewer.static_html` keeps: the exported page plays it with
no server.

The server is ended (its process group, which it leads) by :meth:`Viewer.close`,
on leaving a ``with`` block, at interpreter exit, and it ends itself when its
parent process dies. ``get_image`` and ``wait`` are never used: they block
forever without a browser; every request to the server has a timeout.

One file per concept: ``server`` (the process and requests to it), ``scene`` (the
robot's drawing and the camera), ``panel`` (the sigma_min / cond overlay),
``trajectories`` (the states played), ``momenta`` (the optional per-link momentum
arrows ``h_i``, ``momenta=True``), ``buoyancy`` (each link's centre of buoyancy, when the
robot is in water), ``objects`` (meshcat primitives), ``core``
(:class:`Viewer` and :func:`view`).
"""

from __future__ import annotations

from .core import DEFAULT_FORMULATIONS, Viewer, view
from .panel import HUD as HUD, inertia_numbers
from .scene import GEOMETRIES as GEOMETRIES, ROOT as ROOT, inertia_geometry
from .server import REQUEST_TIMEOUT as REQUEST_TIMEOUT, SERVER_TIMEOUT as SERVER_TIMEOUT, MeshcatServer
from .trajectories import ANIMATIONS, Trajectory, load_states, pitch_sweep, random_states

__all__ = ["ANIMATIONS", "DEFAULT_FORMULATIONS", "MeshcatServer", "Trajectory", "Viewer", "inertia_geometry",
           "inertia_numbers", "load_states", "pitch_sweep", "random_states", "view"]

