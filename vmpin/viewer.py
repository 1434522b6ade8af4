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
"""

from __future__ import annotations

import atexit
import contextlib
import html
import io
import json
import os
import queue
import signal
import subprocess
import sys
import tempfile
import threading
import warnings
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from .errors import InvalidState, ViewerError

if TYPE_CHECKING:
    from .robot import Robot

#: Seconds to wait for the server to start, and for any answer from it.
SERVER_TIMEOUT = 20.0
REQUEST_TIMEOUT = 20.0
#: Formulations on the panel when none are chosen: the singular one and the one that is not.
DEFAULT_FORMULATIONS = ("euler-zyx", "body")
ANIMATIONS = ("pitch-sweep", "random")
GEOMETRIES = ("auto", "meshes", "inertia")
ROOT = "vmpin"                        # scene path of everything vmpin draws
HUD = "/Cameras/default/rotated/<object>/vmpin_hud"   # children of the camera stay on screen

# The server process: meshcat's bridge with its HTTP socket on the loopback only,
# ending itself when the process that started it is gone (argv: port or 0, parent pid).
_SERVER_SCRIPT = """
import os, sys
import tornado.ioloop
import meshcat.servers.zmqserver as z

class Bridge(z.ZMQWebSocketBridge):
    def make_app(self):
        app = super().make_app()
        listen = app.listen
        app.listen = lambda port, **kw: listen(port, address="127.0.0.1", **kw)
        return app

port, parent = int(sys.argv[1]) or None, int(sys.argv[2])
bridge = Bridge(host="127.0.0.1", port=port)
print("zmq_url=" + bridge.zmq_url, flush=True)
print("web_url=" + bridge.web_url, flush=True)
tornado.ioloop.PeriodicCallback(lambda: os.getppid() != parent and os._exit(0), 1000).start()
bridge.run()
"""


# --- the server process -------------------------------------------------------------------
class MeshcatServer:
    """A meshcat server subprocess on 127.0.0.1, leader of its own process group."""

    def __init__(self, port: int | None = None, timeout: float = SERVER_TIMEOUT) -> None:
        if port is not None and not 0 < port < 65536:
            raise ViewerError(f"--port must be in 1..65535, got {port}")
        self._stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, "-u", "-c", _SERVER_SCRIPT, str(port or 0), str(os.getpid())],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=self._stderr,
            start_new_session=True)
        atexit.register(self.stop)
        lines: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=_drain, args=(self.process.stdout, lines), daemon=True).start()
        urls: dict[str, str] = {}
        try:
            while len(urls) < 2:
                line = lines.get(timeout=timeout)
                if line is None:
                    raise ViewerError(f"the meshcat server exited at start{self._why(port)}")
                key, _, value = line.partition("=")
                if key in ("zmq_url", "web_url"):
                    urls[key] = value
        except queue.Empty:
            self.stop()
            raise ViewerError(f"the meshcat server printed no URL within {timeout:g} s") from None
        except BaseException:                      # ViewerError, KeyboardInterrupt: no server left
            self.stop()
            raise
        self.zmq_url, self.web_url = urls["zmq_url"], urls["web_url"]

    @property
    def pid(self) -> int:
        return self.process.pid

    @property
    def running(self) -> bool:
        return self.process.poll() is None

    def _why(self, port: int | None) -> str:
        self._stderr.seek(0)
        lines = self._stderr.read().decode(errors="replace").strip().splitlines()
        last = lines[-1] if lines else ""
        if port is not None and "Address already in use" in last:
            return f": port {port} is in use"
        return f": {last}" if last else ""

    def stop(self, timeout: float = 5.0) -> None:
        """End the server's process group (SIGTERM, then SIGKILL); idempotent."""
        atexit.unregister(self.stop)
        if self.process.poll() is None:
            # The child is not reaped yet, so its pid (= its group id) cannot have been reused.
            for sig in (signal.SIGTERM, signal.SIGKILL):
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self.process.pid, sig)
                try:
                    self.process.wait(timeout)
                    break
                except subprocess.TimeoutExpired:
                    continue
        if self.process.stdout is not None:
            self.process.stdout.close()
        self._stderr.close()


def _drain(stream: io.BufferedReader, lines: queue.Queue[str | None]) -> None:
    """Read the server's stdout for good (a full pipe would block it); None at its end."""
    with contextlib.suppress(ValueError, OSError):
        for raw in stream:
            lines.put(raw.decode(errors="replace").strip())
    lines.put(None)


# --- what is drawn ------------------------------------------------------------------------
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


#: Link colours of the inertia drawing (no blue: it would vanish in meshcat's sky).
_PALETTE = ((0.95, 0.55, 0.10, 1.0), (0.20, 0.70, 0.35, 1.0), (0.85, 0.25, 0.30, 1.0),
            (0.60, 0.40, 0.80, 1.0), (0.90, 0.80, 0.20, 1.0), (0.30, 0.75, 0.75, 1.0))


def _add(geom: pin.GeometryModel, name: str, joint: int, placement: pin.SE3, shape: Any,
         colour: Sequence[float]) -> None:
    obj = pin.GeometryObject(name, joint, placement, shape)
    obj.meshColor = np.array(colour, dtype=float)
    geom.addGeometryObject(obj)


# --- states -------------------------------------------------------------------------------
@dataclass
class Trajectory:
    """Pinocchio configurations to show, with a label per frame and seconds per frame."""

    name: str
    qs: list[np.ndarray]
    labels: list[str]
    durations: list[float] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not self.durations:
            self.durations = [1.0] * len(self.qs)


def pitch_sweep(robot: Robot, q: np.ndarray | None = None, frames: int = 61,
                margin: float = 0.3) -> Trajectory:
    """The vehicle pitching from ``-pi/2 - margin`` to ``pi/2 + margin`` (roll = yaw = 0).

    Frames are dense near ``+-pi/2`` (down to the singular pitch itself) and the
    singular frames are held longer, so the collapse of the Euler-angle M is seen.
    """
    _need_free_flyer(robot, "pitch-sweep")
    q0 = pin.neutral(robot.model) if q is None else robot.state_space.check_q(q)
    half = np.pi / 2
    near = np.array([0.1, 0.03, 0.01, 0.003, 0.0])
    pitches = np.unique(np.round(np.concatenate([
        np.linspace(-half - margin, half + margin, max(frames, 2)), -half + near, -half - near,
        half + near, half - near]), 12))
    qs, labels, durations = [], [], []
    for pitch in pitches:
        q_k = q0.copy()
        q_k[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0.0, float(pitch), 0.0)).coeffs()
        qs.append(q_k)
        labels.append(f"pitch {np.degrees(pitch):+7.2f} deg")
        durations.append(4.0 if abs(abs(pitch) - half) < 1e-9 else 1.0)
    return Trajectory("pitch-sweep", qs, labels, durations)


def random_states(robot: Robot, frames: int = 20, seed: int = 0) -> Trajectory:
    """Random configurations (StateSpace sampling), the base kept at the origin to stay in view."""
    rng = np.random.default_rng(seed)
    qs = []
    for _ in range(max(frames, 1)):
        q = robot.state_space.random_configuration(rng)
        if robot.has_free_flyer:
            q[:3] = 0.0
        qs.append(q)
    return Trajectory("random", qs, [f"random state {k + 1}/{len(qs)}" for k in range(len(qs))],
                      [3.0] * len(qs))


def load_states(robot: Robot, path: str | os.PathLike) -> Trajectory:
    """Configurations from a JSON file: a list of Pinocchio ``q`` vectors (or one vector)."""
    where = os.fspath(path)
    try:
        with open(where, encoding="utf-8") as f:
            raw = json.load(f)
    except OSError as exc:
        raise InvalidState(f"{where}: cannot read states: {exc.strerror or exc}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InvalidState(f"{where}: not JSON: {exc}") from None
    if isinstance(raw, list) and raw and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                             for x in raw):
        raw = [raw]
    if not isinstance(raw, list) or not raw:
        raise InvalidState(f"{where}: expected a non-empty list of q vectors of length {robot.nq}, "
                           f"got {type(raw).__name__}{' (empty)' if raw == [] else ''}")
    qs = []
    for k, item in enumerate(raw):
        if not isinstance(item, list) or any(isinstance(x, bool) or not isinstance(x, (int, float))
                                             for x in item):
            raise InvalidState(f"{where}: state {k} must be a list of {robot.nq} numbers, "
                               f"got {type(item).__name__}")
        try:
            qs.append(robot.state_space.check_q(item, what=f"state {k}"))
        except InvalidState as exc:
            raise InvalidState(f"{where}: {exc}") from None
    name = Path(where).name
    return Trajectory(name, qs, [f"{name} state {k + 1}/{len(qs)}" for k in range(len(qs))],
                      [2.0] * len(qs))


def _need_free_flyer(robot: Robot, what: str) -> None:
    if not robot.has_free_flyer:
        raise ViewerError(f"{what} needs a free-flyer base; {robot.name} has none")


# --- numbers on the panel -----------------------------------------------------------------
def inertia_numbers(robot: Robot, formulations: Sequence[str], qs: Sequence[np.ndarray]
                    ) -> dict[str, np.ndarray]:
    """``sigma_min(M)`` and ``cond(M)`` of each formulation at each Pinocchio configuration,
    as an array of shape ``(len(qs), 2)`` per formulation name."""
    out = {}
    for name in formulations:
        f = robot.formulation(name)
        rows = []
        for q in qs:
            q_f, _ = f.from_pinocchio(q, None)
            s = np.linalg.svd(f.inertia(q_f), compute_uv=False)
            rows.append((s[-1], s[0] / s[-1] if s[-1] > 0 else np.inf))
        out[name] = np.array(rows)
    return out


# --- the viewer ---------------------------------------------------------------------------
class Viewer:
    """A robot in a meshcat scene served on 127.0.0.1; use as a context manager or ``close()``.

    ``formulations``: names whose ``sigma_min(M)`` and ``cond(M)`` the panel shows
    (default: euler-zyx and body). ``geometry``: ``"auto"`` (meshes when the
    source has them, else inertia ellipsoids), ``"meshes"`` or ``"inertia"``.
    """

    def __init__(self, robot: Robot | str, q: np.ndarray | None = None, *,
                 formulations: Sequence[str] | str | None = None, port: int | None = None,
                 geometry: str = "auto") -> None:
        from .robot import load

        self.robot = load(robot)
        if isinstance(formulations, str):
            formulations = [formulations]
        default = DEFAULT_FORMULATIONS if self.robot.has_free_flyer else ("body",)
        self.formulations = list(dict.fromkeys(formulations or default))
        for name in self.formulations:
            self.robot.formulation(name)            # UnknownFormulation before any server starts
        if geometry not in GEOMETRIES:
            raise ViewerError(f"geometry must be one of {', '.join(GEOMETRIES)}, got {geometry!r}")
        self.geometry_model, self.geometry_kind = self._geometry(geometry)
        self.trajectory: Trajectory | None = None
        self.q = pin.neutral(self.robot.model) if q is None else self.robot.state_space.check_q(q)
        self.server = MeshcatServer(port)
        try:
            self._connect()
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

    # --- connection ---------------------------------------------------------------------
    def _connect(self) -> None:
        import meshcat
        from meshcat.visualizer import ViewerWindow

        with contextlib.redirect_stdout(io.StringIO()), self._request("connect"):
            window = ViewerWindow(zmq_url=self.server.zmq_url, start_server=False, server_args=[])
        self._set_timeouts(window)
        self.vis = meshcat.Visualizer(window=window)

    @staticmethod
    def _set_timeouts(window: Any) -> None:
        import zmq

        ms = int(REQUEST_TIMEOUT * 1000)
        for opt, value in ((zmq.RCVTIMEO, ms), (zmq.SNDTIMEO, ms), (zmq.LINGER, 0)):
            window.zmq_socket.setsockopt(opt, value)

    @contextlib.contextmanager
    def _request(self, what: str) -> Iterator[None]:
        """Turn a server that does not answer into a ViewerError (the REQ socket has timeouts)."""
        import zmq

        try:
            yield
        except zmq.ZMQError as exc:
            alive = "" if self.server.running else " (the server process has exited)"
            raise ViewerError(f"meshcat server did not answer '{what}' within "
                              f"{REQUEST_TIMEOUT:g} s{alive}: {exc}") from None

    # --- scene --------------------------------------------------------------------------
    def _geometry(self, kind: str) -> tuple[pin.GeometryModel, str]:
        visual = self.robot.visual_model if kind in ("auto", "meshes") else None
        if visual is not None:
            return visual, "meshes"
        if kind == "meshes":
            raise ViewerError(f"{self.robot.name} has no visual geometry; use geometry='inertia'")
        return inertia_geometry(self.robot.model), "inertia"

    def _load_scene(self) -> None:
        """The robot through Pinocchio's MeshcatVisualizer; the inertia drawing if it draws none."""
        failed = self._load_geometry()
        total = self.geometry_model.ngeoms
        if failed and len(failed) >= total and self.geometry_kind == "meshes":
            warnings.warn(f"{self.robot.name}: meshcat drew none of its {total} visual geometries "
                          f"({failed[0]}); showing inertia ellipsoids instead", stacklevel=3)
            with self._request("load the robot"):
                self.vis[f"{ROOT}/robot"].delete()
            self.geometry_model, self.geometry_kind = inertia_geometry(self.robot.model), "inertia"
            failed = self._load_geometry()
        if failed:
            warnings.warn(f"{self.robot.name}: {len(failed)} of {total} visual geometries not drawn "
                          f"({failed[0]})", stacklevel=3)
        with self._request("frame the robot"):
            self._frame([self.q])

    def _load_geometry(self) -> list[str]:
        """Load ``self.geometry_model``; the first line of each geometry's failure."""
        from pinocchio.visualize import MeshcatVisualizer

        self.viz = MeshcatVisualizer(self.robot.model, None, self.geometry_model)
        with self._request("load the robot"), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.viz.initViewer(viewer=self.vis, loadModel=False)
            self.viz.loadViewerModel(rootNodeName=f"{ROOT}/robot")
        return [str(w.message).strip().splitlines()[0] for w in caught
                if issubclass(w.category, UserWarning) and "geometry" in str(w.message).lower()]

    def _node(self, geometry: pin.GeometryObject) -> str:
        return self.viz.getViewerNodeName(geometry, pin.GeometryType.VISUAL)

    def _frame(self, qs: Sequence[np.ndarray]) -> None:
        """Centre the robot's drawing on the origin, where the camera looks, and back the
        camera off to see all of it (the world origin moves with the robot's drawing)."""
        model, data = self.robot.model, self.viz.data
        gmodel, gdata = self.viz.visual_model, self.viz.visual_data
        points = []
        for q in list(qs)[:: max(1, len(qs) // 20)]:
            pin.forwardKinematics(model, data, q)
            pin.updateGeometryPlacements(model, data, gmodel, gdata)
            points += [data.oMi[j].translation.copy() for j in range(1, model.njoints)]
            points += [placement.translation.copy() for placement in gdata.oMg]
        points = np.array(points)
        centre = (points.min(axis=0) + points.max(axis=0)) / 2
        reach = max(float(np.max(np.linalg.norm(points - centre, axis=1))), 0.3)
        self.vis[ROOT].set_transform(_translation(*-centre))
        distance = max(1.2, 2.2 * reach + 0.6)
        direction = np.array([1.0, 0.7, 0.45]) / np.linalg.norm([1.0, 0.7, 0.45])
        x, y, z = distance * direction        # the camera's parent frame is y-up: (x, z, -y)
        self.vis["/Cameras/default/rotated/<object>"].set_property("position", [x, z, -y])

    def show_robot(self, visible: bool = True) -> None:
        """Show or hide the robot (the panel stays)."""
        with self._request("show_robot"):
            self.vis[f"{ROOT}/robot"].set_property("visible", bool(visible))

    # --- states -------------------------------------------------------------------------
    def display(self, q: np.ndarray | None = None, *, reframe: bool = False) -> None:
        """Show one Pinocchio configuration (the current one by default) and its panel.

        The camera stays where it is unless ``reframe`` (then it is re-aimed at the robot).
        """
        if q is not None:
            self.q = self.robot.state_space.check_q(q)
        with self._request("display"):
            if reframe:
                self._frame([self.q])
            if self.trajectory is not None:             # stop the animation (an empty one)
                from meshcat.animation import Animation

                self.vis.set_animation(Animation(), play=False)
                self.trajectory = None
            self.viz.display(self.q)
            numbers = inertia_numbers(self.robot, self.formulations, [self.q])
            self._draw_panel(Trajectory("state", [self.q], ["displayed state"]), numbers)

    def animate(self, what: str | os.PathLike | Trajectory, *, frames: int | None = None,
                seed: int = 0, fps: float = 8.0) -> Trajectory:
        """Play ``"pitch-sweep"``, ``"random"``, a JSON file of q vectors, or a Trajectory
        (a duration of 1 lasts ``1 / fps`` seconds).

        The panel follows the frames. The animation loops, and the static page keeps it.
        """
        from meshcat.animation import Animation

        trajectory = self._trajectory(what, frames, seed)
        numbers = inertia_numbers(self.robot, self.formulations, trajectory.qs)
        times = np.concatenate([[0.0], np.cumsum(trajectory.durations)[:-1]])
        anim = Animation(default_framerate=fps)
        model, data = self.robot.model, self.viz.data
        gmodel, gdata = self.viz.visual_model, self.viz.visual_data
        nodes = [self._node(g) for g in gmodel.geometryObjects]
        for t, q in zip(times, trajectory.qs):
            pin.forwardKinematics(model, data, q)
            pin.updateGeometryPlacements(model, data, gmodel, gdata)
            with anim.at_frame(self.vis, float(t)) as frame:
                for node, placement in zip(nodes, gdata.oMg):
                    # position and quaternion only: the mesh scale set by display() stays
                    frame[node].set_transform(placement.homogeneous)
        self.trajectory = trajectory
        with self._request("animate"):
            self._frame(trajectory.qs)
            self.viz.display(trajectory.qs[0])
            self._draw_panel(trajectory, numbers, anim, times)
            self.vis.set_animation(anim, play=True, repetitions=1_000_000)   # loops "forever"
        return trajectory

    def _trajectory(self, what: str | os.PathLike | Trajectory, frames: int | None, seed: int
                    ) -> Trajectory:
        if isinstance(what, Trajectory):
            n = len(what.qs)
            if n == 0 or len(what.labels) != n or len(what.durations) != n \
                    or not all(d > 0 for d in what.durations):
                raise ViewerError(f"trajectory '{what.name}' needs as many labels and positive durations "
                                  f"as states, got {n} states, {len(what.labels)} labels, "
                                  f"{len(what.durations)} durations")
            qs = [self.robot.state_space.check_q(q, f"state {k}") for k, q in enumerate(what.qs)]
            return Trajectory(what.name, qs, list(what.labels), list(what.durations))
        if what == "pitch-sweep":
            return pitch_sweep(self.robot, self.q, frames or 61)
        if what == "random":
            return random_states(self.robot, frames or 20, seed)
        path = os.fspath(what)
        if path.endswith(".json") or os.path.exists(path):
            return load_states(self.robot, path)
        raise ViewerError(f"--animate must be one of {', '.join(ANIMATIONS)} or a FILE.json, got {path!r}")

    # --- panel --------------------------------------------------------------------------
    def _draw_panel(self, trajectory: Trajectory, numbers: dict[str, np.ndarray],
                    anim: Any = None, times: np.ndarray | None = None) -> None:
        """The head-up panel: a child of the camera, so it stays in the top of the view.

        Each line slot shows one text per frame; a text that repeats across frames is
        one object whose visibility is animated (meshcat draws a text once per object).
        """
        hud = self.vis[HUD]
        hud.delete()
        # Camera units at distance 1 (the view is 1.53 high); columns: name, bar, sigma_min, cond.
        width, row_h, top = 1.2, 0.08, 0.74
        name_x, bar_x, smin_x, cond_x = -0.4, -0.2, 0.15, 0.43
        rows = 2 + len(self.formulations)
        top_smin = max(float(np.max(n[:, 0])) for n in numbers.values())   # one scale for all bars
        height = rows * row_h + 0.03
        hud["panel"].set_object(_plane(width, height), _material(colour=0xFFFFFF, opacity=0.78))
        hud["panel"].set_transform(_translation(0.0, top - height / 2, -1.002))
        y = top - row_h * (np.arange(rows) + 0.6)
        self._text_slot(hud["title"], [f"{self.robot.name}: {trajectory.name}"], [0], (0.0, y[0]),
                        0.8, anim, times, 0.045)
        self._text_slot(hud["frame"], trajectory.labels, None, (name_x + 0.05, y[1]), 0.5, anim, times,
                        0.045)
        self._text_slot(hud["head_smin"], ["sigma_min(M)"], [0], (smin_x, y[1]), 0.3, anim, times, 0.04)
        self._text_slot(hud["head_cond"], ["cond(M)"], [0], (cond_x, y[1]), 0.3, anim, times, 0.04)
        for r, name in enumerate(self.formulations):
            smin, cond = numbers[name][:, 0], numbers[name][:, 1]
            row = y[2 + r]
            self._text_slot(hud[f"{name}/label"], [name], [0], (name_x, row), 0.36, anim, times)
            self._bar(hud[f"{name}/bar"], smin, top_smin, (bar_x, row + 0.012), 0.2, anim, times)
            self._text_slot(hud[f"{name}/smin"], [f"{v:.2e}" for v in smin], None, (smin_x, row), 0.3,
                            anim, times)
            self._text_slot(hud[f"{name}/cond"], [f"{v:.2e}" for v in cond], None, (cond_x, row), 0.3,
                            anim, times)

    def _text_slot(self, node: Any, texts: Sequence[str], index: Sequence[int] | None,
                   at: tuple[float, float], size: float, anim: Any, times: np.ndarray | None,
                   height: float = 0.05) -> None:
        """One text per frame at ``at``; ``index`` maps frames to ``texts`` (identity if None).

        The text is drawn on a square ``size`` wide with letters ``height`` high
        (meshcat shrinks the font further when the text is wider than its canvas).
        """
        font = max(8, int(256 * height / size))
        frames = list(range(len(texts))) if index is None else list(index)
        if anim is not None and len(frames) == 1 and times is not None:
            frames = frames * len(times)
        shown = [texts[k] for k in frames]
        animated = anim is not None and len(set(shown)) > 1
        for k, text in enumerate(dict.fromkeys(shown)):
            child = node[f"t{k}"]
            child.set_object(_plane(size, size), _material(texture=_text(text, font)))
            child.set_transform(_translation(at[0], at[1] - 0.02, -1.0))
            if not animated:
                child.set_property("visible", shown[0] == text)
                continue
            # No static visibility here: three.js writes an animated value only when it
            # changes, so a late static one (the static page sends the animation first
            # and its commands arrive asynchronously) would stick until the loop wraps.
            for t, s in zip(times, shown):
                anim.at_frame(child, float(t)).set_property("visible", "boolean", s == text)

    def _bar(self, node: Any, smin: np.ndarray, largest: float, at: tuple[float, float], length: float,
             anim: Any, times: np.ndarray | None) -> None:
        """A bar of log10(sigma_min) from 1e-16 (no bar) to ``largest`` (full bar)."""
        floor, top = -16.0, max(float(np.log10(max(largest, 1e-16))), -15.0) + 0.5
        fill = np.clip((np.log10(np.maximum(smin, 1e-300)) - floor) / (top - floor), 0.01, 1.0)
        node["<object>"].set_object(_plane(1.0, 0.018), _material(colour=0xC0392B))
        node["<object>"].set_transform(_translation(0.5, 0.0, 0.0))
        node.set_transform(_translation(at[0], at[1], -1.001) @ np.diag([length * fill[0], 1, 1, 1]))
        if anim is not None and len(set(fill)) > 1:
            for t, f in zip(times, fill):
                anim.at_frame(node, float(t)).set_property("scale", "vector3", [length * float(f), 1.0, 1.0])

    # --- export -------------------------------------------------------------------------
    def static_html(self) -> str:
        """A self-contained page of the scene and its animation (meshcat's ``static_html``)."""
        with self._request("static_html"):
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


# --- meshcat objects the python package lacks ---------------------------------------------
def _plane(width: float, height: float) -> Any:
    import meshcat.geometry as mg

    class Plane(mg.Geometry):
        def lower(self, object_data: Any) -> dict[str, Any]:
            return {"uuid": self.uuid, "type": "PlaneGeometry", "width": width, "height": height,
                    "widthSegments": 1, "heightSegments": 1}

    return Plane()


def _text(text: str, font_size: int) -> Any:
    """meshcat's canvas text texture (drawn by the browser on 256 x 256 px, black on transparent)."""
    import meshcat.geometry as mg

    return mg.GenericTexture({"type": "_text", "text": text, "font_size": font_size,
                              "font_face": "sans-serif"})


def _material(colour: int = 0xFFFFFF, opacity: float = 1.0, texture: Any = None) -> Any:
    """An unlit material drawn over the scene (the panel never hides behind the robot)."""
    import meshcat.geometry as mg

    return mg.MeshBasicMaterial(color=colour, map=texture, transparent=True, opacity=opacity,
                                depthTest=False, depthWrite=False)


def _translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


# --- entry point used by Robot.view and the CLI -------------------------------------------
def view(robot: Robot | str, q: np.ndarray | None = None, *, formulation: Sequence[str] | str | None = None,
         animate: str | os.PathLike | Trajectory | None = None, static: str | os.PathLike | None = None,
         port: int | None = None, geometry: str = "auto", frames: int | None = None, seed: int = 0,
         ) -> Viewer:
    """Open a :class:`Viewer` on ``robot`` showing ``q`` (neutral by default).

    ``animate``: ``"pitch-sweep"``, ``"random"``, a JSON file of q vectors or a
    :class:`Trajectory`. ``static``: also write the self-contained page there. The
    server keeps running until ``close()`` (or the ``with`` block ends).
    """
    viewer = Viewer(robot, q, formulations=formulation, port=port, geometry=geometry)
    try:
        if animate is not None:
            viewer.animate(animate, frames=frames, seed=seed)
        if static is not None:
            viewer.save_static(static)
    except BaseException:
        viewer.close()
        raise
    return viewer


__all__ = ["ANIMATIONS", "DEFAULT_FORMULATIONS", "MeshcatServer", "Trajectory", "Viewer", "inertia_geometry",
           "inertia_numbers", "load_states", "pitch_sweep", "random_states", "view"]
