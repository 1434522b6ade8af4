"""The states a viewer plays: a pitch sweep through the Euler-angle singularity, random
states, a JSON file (a list of q vectors, or the object ``vmpin simulate --trajectory`` writes),
or a :class:`Trajectory` given as is."""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..errors import InvalidState, ViewerError, ViewerWarning
from ..simulation.trajectory import Trajectory as Run, read_json
from ..state import with_base_rpy

if TYPE_CHECKING:
    from ..models.robot import Robot

ANIMATIONS = ("pitch-sweep", "random")
#: Frames shown of a simulated run (evenly in time, the last one kept): the panel draws a text
#: per distinct number, so frames cost page size.
MAX_FRAMES = 120
#: ``Viewer.animate``'s default frame rate: durations of a simulated run are its seconds times it,
#: so it plays in real time.
REAL_TIME_FPS = 8.0


@dataclass
class Trajectory:
    """Pinocchio configurations to show, with a label per frame and seconds per frame (and the
    Pinocchio velocities, for the momentum arrows, when the states come from a simulation)."""

    name: str
    qs: list[np.ndarray]
    labels: list[str]
    durations: list[float] = field(default_factory=list)
    vs: list[np.ndarray] | None = None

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
    q0 = robot.neutral() if q is None else robot.state_space.check_q(q)
    half = np.pi / 2
    near = np.array([0.1, 0.03, 0.01, 0.003, 0.0])
    pitches = np.unique(np.round(np.concatenate([
        np.linspace(-half - margin, half + margin, max(frames, 2)), -half + near, -half - near,
        half + near, half - near]), 12))
    qs, labels, durations = [], [], []
    for pitch in pitches:
        qs.append(with_base_rpy(q0, 0.0, float(pitch), 0.0))
        labels.append(f"pitch {np.degrees(pitch):+7.2f} deg")
        durations.append(4.0 if abs(abs(pitch) - half) < 1e-9 else 1.0)
    return Trajectory("pitch-sweep", qs, labels, durations)


def random_states(robot: Robot, frames: int = 20, seed: int = 0) -> Trajectory:
    """Random configurations (StateSpace sampling), the base kept at the origin to stay in view."""
    rng = np.random.default_rng(seed)
    qs = []
    for _ in range(max(frames, 1)):
        q = robot.random_configuration(rng)
        if robot.has_free_flyer:
            q[:3] = 0.0
        qs.append(q)
    return Trajectory("random", qs, [f"random state {k + 1}/{len(qs)}" for k in range(len(qs))],
                      [3.0] * len(qs))


def load_states(robot: Robot, path: str | os.PathLike) -> Trajectory:
    """Configurations from a JSON file: a list of Pinocchio ``q`` vectors (or one vector), or a
    simulated run's object (:func:`simulated_run`)."""
    where = os.fspath(path)
    raw = read_json(where, "states")
    if isinstance(raw, dict):
        return simulated_run(robot, raw, where)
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
            raise InvalidState(f"{where}: {exc}", what=exc.what, index=exc.index, value=exc.value,
                               joint=exc.joint) from None
    name = Path(where).name
    return Trajectory(name, qs, [f"{name} state {k + 1}/{len(qs)}" for k in range(len(qs))],
                      [2.0] * len(qs))


def simulated_run(robot: Robot, raw: dict, where: str) -> Trajectory:
    """The frames of a ``vmpin simulate`` trajectory object: at most :data:`MAX_FRAMES` states,
    evenly in time, played in real time, each labelled with its time (and ``V`` and the tracking
    error when a controller ran); the panel adds sigma_min and cond of each formulation."""
    run = Run.from_dict(raw, where)
    if run.model != robot.name:
        warnings.warn(f"{where}: a run of '{run.model}' shown on '{robot.name}'", ViewerWarning, stacklevel=3)
    n = len(run)
    keep = np.unique(np.round(np.linspace(0, n - 1, min(n, MAX_FRAMES))).astype(int))
    qs, vs, labels = [], [], []
    for k in keep:
        try:
            qs.append(robot.state_space.check_q(run.q_pinocchio[k], what=f"state {k}"))
            vs.append(robot.state_space.check_v(run.v_pinocchio[k], what=f"state {k}: v"))
        except InvalidState as exc:
            raise InvalidState(f"{where}: {exc}", what=exc.what, index=exc.index, value=exc.value,
                               joint=exc.joint) from None
        label = f"{run.formulation} t = {run.t[k]:.3f} s"
        if run.V is not None:
            label += f"  V {run.V[k]:.3g}"
        if run.tracking_error is not None:
            label += f"  error {run.tracking_error[k]:.3g}"
        labels.append(label)
    if run.stopped:
        labels[-1] += f"  stopped: {run.stopped.split(':')[0]}"
    gaps = np.diff(run.t[keep]) * REAL_TIME_FPS
    durations = [max(float(g), 1e-3) for g in gaps] + [2.0 * REAL_TIME_FPS]   # hold the last state 2 s
    return Trajectory(f"{Path(where).name} ({run.formulation})", qs, labels, durations, vs)


def trajectory(robot: Robot, what: str | os.PathLike | Trajectory, q: np.ndarray, frames: int | None,
               seed: int) -> Trajectory:
    """What :meth:`Viewer.animate <vmpin.viewer.Viewer.animate>` plays: ``"pitch-sweep"`` (from
    ``q``), ``"random"``, a JSON file of q vectors, or a Trajectory (its states checked)."""
    if isinstance(what, Trajectory):
        n = len(what.qs)
        if n == 0 or len(what.labels) != n or len(what.durations) != n \
                or not all(d > 0 for d in what.durations):
            raise ViewerError(f"trajectory '{what.name}' needs as many labels and positive durations "
                              f"as states, got {n} states, {len(what.labels)} labels, "
                              f"{len(what.durations)} durations")
        qs = [robot.state_space.check_q(q_k, f"state {k}") for k, q_k in enumerate(what.qs)]
        return Trajectory(what.name, qs, list(what.labels), list(what.durations), what.vs)
    if what == "pitch-sweep":
        return pitch_sweep(robot, q, frames or 61)
    if what == "random":
        return random_states(robot, frames or 20, seed)
    path = os.fspath(what)
    if path.endswith(".json") or os.path.exists(path):
        return load_states(robot, path)
    raise ViewerError(f"--animate must be one of {', '.join(ANIMATIONS)} or a FILE.json, got {path!r}")


def _need_free_flyer(robot: Robot, what: str) -> None:
    if not robot.has_free_flyer:
        raise ViewerError(f"{what} needs a free-flyer base; {robot.name} has none")
