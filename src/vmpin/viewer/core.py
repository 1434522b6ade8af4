"""The :class:`Viewer`: one robot in the scene of its own meshcat server, the panel of
its formulations, the state or trajectory shown, and the static page; :func:`view`."""

from __future__ import annotations

import contextlib
import html
import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..errors import ViewerError, ViewerWarning
from . import buoyancy as _buoyancy, momenta as _momenta, scene
from .panel import draw_panel, inertia_numbers
from .server import MeshcatServer
from .trajectories import Trajectory, trajectory as _trajectory

if TYPE_CHECKING:
    from ..models.robot import Robot

#: Formulations on the panel when none are chosen: the singular one and the one that is not.
DEFAULT_FORMULATIONS = ("euler-zyx", "body")


class Viewer:
    """A robot in a meshcat scene served on 127.0.0.1; use as a context manager or ``close()``.

    ``formulations``: names whose ``sigma_min(M)`` and ``cond(M)`` the panel shows
    (default: euler-zyx and body). ``geometry``: ``"auto"`` (meshes when the
    source has them, else inertia ellipsoids), ``"meshes"`` or ``"inertia"``.
    ``momenta``: also draw each link's momentum ``h_i = I_i P_i v`` as arrows from its
    centre of mass, world frame (``True`` or ``"linear"``: ``p_i``, magenta; ``"both"``:
    also ``l_i``, cyan), the longest arrow 0.4 of the robot's size. ``v``: the Pinocchio
    velocity of the arrows (default: ``normal(0, 1)`` from ``default_rng(seed)``; a pitch
    sweep without ``v`` pitches the base at the sweep's mean rate, joints still). See
    :mod:`vmpin.viewer.momenta`. ``buoyancy``: draw each link's centre of buoyancy (default
    ``None``: when the robot's hydrodynamics give some link a volume; :mod:`vmpin.viewer.buoyancy`).
    """

    def __init__(self, robot: Robot | str, q: np.ndarray | None = None, *,
                 formulations: Sequence[str] | str | None = None, port: int | None = None,
                 geometry: str = "auto", momenta: bool | str = False, v: np.ndarray | None = None,
                 seed: int = 0, buoyancy: bool | None = None) -> None:
        from ..models.loading import load

        self.robot = load(robot)
        if isinstance(formulations, str):
            formulations = [formulations]
        default = DEFAULT_FORMULATIONS if self.robot.has_free_flyer else ("body",)
        self.formulations = list(dict.fromkeys(formulations or default))
        for name in self.formulations:
            self.robot.formulation(name)            # UnknownFormulation before any server starts
        self.geometry_model, self.geometry_kind = scene.geometry(self.robot, geometry)
        self.momenta = _momenta.kinds(momenta)
        self.buoyancy = _buoyancy.enabled(self.robot, buoyancy)
        self.v = None if v is None else self.robot.state_space.check_v(v)
        self.seed = seed
        self.arrows: _momenta.Arrows | None = None
        self.trajectory: Trajectory | None = None
        self.q = self.robot.neutral() if q is None else self.robot.state_space.check_q(q)
        self.server = MeshcatServer(port)
        try:
            self.vis = self.server.connect()
            self._load_scene()
            self.display()
        except BaseException:
            self.close()
            raise

    # --- life cycle ---------------------------------------------------------------------
    @property
    def url(self) -> str:
        """The page to open: ``http://127.0.0.1:PORT/static/``."""
        return self.server.web_url

    @property
    def server_pid(self) -> int:
        return self.server.pid

    def close(self) -> None:
        """Disconnect and end the server process group; idempotent."""
        window = getattr(getattr(self, "vis", None), "window", None)
        if window is not None:
            with contextlib.suppress(Exception):
                window.zmq_socket.close(linger=0)
        if hasattr(self, "server"):
            self.server.stop()

    def __enter__(self) -> Viewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        state = "running" if self.server.running else "closed"
        return f"<Viewer of '{self.robot.name}' at {self.url} ({state}, pid {self.server_pid})>"

    # --- scene --------------------------------------------------------------------------
    def _load_scene(self) -> None:
        """The robot through Pinocchio's MeshcatVisualizer; the inertia drawing if it draws none."""
        self.viz, failed = scene.load_geometry(self.server, self.vis, self.robot.model, self.geometry_model)
        total = self.geometry_model.ngeoms
        if failed and len(failed) >= total and self.geometry_kind == "meshes":
            warnings.warn(f"{self.robot.name}: meshcat drew none of its {total} visual geometries "
                          f"({failed[0]}); showing inertia ellipsoids instead", ViewerWarning, stacklevel=3)
            with self.server.request("load the robot"):
                self.vis[f"{scene.ROOT}/robot"].delete()
            self.geometry_model, self.geometry_kind = scene.inertia_geometry(self.robot.model), "inertia"
            self.viz, failed = scene.load_geometry(self.server, self.vis, self.robot.model,
                                                   self.geometry_model)
        if failed:
            warnings.warn(f"{self.robot.name}: {len(failed)} of {total} visual geometries not drawn "
                          f"({failed[0]})", ViewerWarning, stacklevel=3)
        with self.server.request("frame the robot"):
            scene.frame(self.vis, self.viz, self.robot.model, [self.q])

    def show_robot(self, visible: bool = True) -> None:
        """Show or hide the robot (the panel stays)."""
        with self.server.request("show_robot"):
            self.vis[f"{scene.ROOT}/robot"].set_property("visible", bool(visible))

    # --- states -------------------------------------------------------------------------
    def display(self, q: np.ndarray | None = None, *, reframe: bool = False) -> None:
        """Show one Pinocchio configuration (the current one by default) and its panel.

        The camera stays where it is unless ``reframe`` (then it is re-aimed at the robot).
        """
        if q is not None:
            self.q = self.robot.state_space.check_q(q)
        with self.server.request("display"):
            if reframe:
                scene.frame(self.vis, self.viz, self.robot.model, [self.q])
            if self.trajectory is not None:             # stop the animation (an empty one)
                from meshcat.animation import Animation

                self.vis.set_animation(Animation(), play=False)
                self.trajectory = None
            self.viz.display(self.q)
            self._draw_momenta(None, [self.q])
            self._draw_buoyancy([self.q])
            numbers = inertia_numbers(self.robot, self.formulations, [self.q])
            draw_panel(self.vis, self.robot.name, self.formulations,
                       Trajectory("state", [self.q], ["displayed state"]), numbers)

    def animate(self, what: str | os.PathLike | Trajectory, *, frames: int | None = None,
                seed: int = 0, fps: float = 8.0) -> Trajectory:
        """Play ``"pitch-sweep"``, ``"random"``, a JSON file of q vectors, or a Trajectory
        (a duration of 1 lasts ``1 / fps`` seconds).

        The panel follows the frames. The animation loops, and the static page keeps it.
        """
        from meshcat.animation import Animation

        trajectory = _trajectory(self.robot, what, self.q, frames, seed)
        numbers = inertia_numbers(self.robot, self.formulations, trajectory.qs)
        times = np.concatenate([[0.0], np.cumsum(trajectory.durations)[:-1]])
        anim = Animation(default_framerate=fps)
        scene.animate_placements(anim, self.vis, self.viz, self.robot.model, trajectory.qs, times)
        self.trajectory = trajectory
        with self.server.request("animate"):
            scene.frame(self.vis, self.viz, self.robot.model, trajectory.qs)
            self.viz.display(trajectory.qs[0])
            self._draw_momenta(trajectory, trajectory.qs, anim, times, fps)
            self._draw_buoyancy(trajectory.qs, anim, times)
            draw_panel(self.vis, self.robot.name, self.formulations, trajectory, numbers, anim, times)
            self.vis.set_animation(anim, play=True, repetitions=1_000_000)   # loops "forever"
        return trajectory

    def _draw_momenta(self, trajectory: Trajectory | None, qs: Sequence[np.ndarray], anim: object = None,
                      times: np.ndarray | None = None, fps: float = 8.0) -> None:
        """The momentum arrows of ``qs`` (nothing, and no scene node, when the option is off)."""
        if not self.momenta:
            return
        vs = _momenta.velocities(self.robot, trajectory, self.v, self.seed, fps)
        self.arrows = _momenta.compute(self.robot, qs, vs)
        _momenta.draw(self.vis, self.vis[f"{scene.ROOT}/{_momenta.NODE}"], self.robot, self.arrows,
                      self.momenta, anim, times)

    def _draw_buoyancy(self, qs: Sequence[np.ndarray], anim: object = None, times: np.ndarray | None = None) -> None:
        """The centres of buoyancy of ``qs`` (nothing, and no scene node, when the option is off)."""
        if self.buoyancy:
            _buoyancy.draw(self.vis, self.vis[f"{scene.ROOT}/{_buoyancy.NODE}"], self.robot, qs, anim, times)

    # --- export -------------------------------------------------------------------------
    def static_html(self) -> str:
        """A self-contained page of the scene and its animation (meshcat's ``static_html``)."""
        with self.server.request("static_html"):
            page = self.vis.static_html()
        title = html.escape(f"vmpin view {self.robot.name}")
        return page.replace("<title>MeshCat</title>", f"<title>{title}</title>", 1)

    def save_static(self, path: str | os.PathLike) -> Path:
        """Write :meth:`static_html` to ``path``; the page opens with no server."""
        out = Path(path)
        try:
            out.write_text(self.static_html(), encoding="utf-8")
        except OSError as exc:
            raise ViewerError(f"{out}: cannot write the static page: {exc.strerror or exc}") from None
        return out

    def iframe(self, height: int = 420) -> str:
        """An ``<iframe>`` holding the static page, for notebooks (no server needed later)."""
        doc = html.escape(self.static_html(), quote=True)
        return (f'<iframe srcdoc="{doc}" style="width:100%;height:{int(height)}px;border:none">'
                "</iframe>")

    def _repr_html_(self) -> str:
        return self.iframe()


def view(robot: Robot | str, q: np.ndarray | None = None, *, formulation: Sequence[str] | str | None = None,
         animate: str | os.PathLike | Trajectory | None = None, static: str | os.PathLike | None = None,
         port: int | None = None, geometry: str = "auto", frames: int | None = None, seed: int = 0,
         momenta: bool | str = False, v: np.ndarray | None = None, buoyancy: bool | None = None) -> Viewer:
    """Open a :class:`Viewer` on ``robot`` showing ``q`` (neutral by default).

    ``animate``: ``"pitch-sweep"``, ``"random"``, a JSON file of q vectors or a
    :class:`Trajectory`. ``static``: also write the self-contained page there.
    ``momenta``: per-link momentum arrows ``h_i`` (``True``/``"linear"``: ``p_i``; ``"both"``:
    also ``l_i``) at velocity ``v`` (default: seeded random from ``seed``; a pitch sweep
    pitches the base at its own mean rate, joints still); see :class:`Viewer`. ``buoyancy``:
    each link's centre of buoyancy (default: when there are any). The server keeps running
    until ``close()`` (or the ``with`` block ends).
    """
    viewer = Viewer(robot, q, formulations=formulation, port=port, geometry=geometry, momenta=momenta,
                    v=v, seed=seed, buoyancy=buoyancy)
    try:
        if animate is not None:
            viewer.animate(animate, frames=frames, seed=seed)
        if static is not None:
            viewer.save_static(static)
    except BaseException:
        viewer.close()
        raise
    return viewer
