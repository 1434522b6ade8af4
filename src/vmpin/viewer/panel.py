"""The head-up panel: ``sigma_min(M)`` and ``cond(M)`` of each formulation for the shown
state, a bar of ``log10 sigma_min`` per formulation, and the frame's label; animated
along with the robot when a trajectory plays."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .objects import material, plane, text, translation
from .trajectories import Trajectory

if TYPE_CHECKING:
    from ..models.robot import Robot

HUD = "/Cameras/default/rotated/<object>/vmpin_hud"   # children of the camera stay on screen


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


def draw_panel(vis: Any, robot_name: str, formulations: Sequence[str], trajectory: Trajectory,
               numbers: dict[str, np.ndarray], anim: Any = None, times: np.ndarray | None = None) -> None:
    """The head-up panel: a child of the camera, so it stays in the top of the view.

    Each line slot shows one text per frame; a text that repeats across frames is
    one object whose visibility is animated (meshcat draws a text once per object).
    """
    hud = vis[HUD]
    hud.delete()
    # Camera units at distance 1 (the view is 1.53 high); columns: name, bar, sigma_min, cond.
    width, row_h, top = 1.2, 0.08, 0.74
    name_x, bar_x, smin_x, cond_x = -0.4, -0.2, 0.15, 0.43
    rows = 2 + len(formulations)
    top_smin = max(float(np.max(n[:, 0])) for n in numbers.values())   # one scale for all bars
    height = rows * row_h + 0.03
    hud["panel"].set_object(plane(width, height), material(colour=0xFFFFFF, opacity=0.78))
    hud["panel"].set_transform(translation(0.0, top - height / 2, -1.002))
    y = top - row_h * (np.arange(rows) + 0.6)
    _text_slot(hud["title"], [f"{robot_name}: {trajectory.name}"], [0], (0.0, y[0]), 0.8, anim, times,
               0.045)
    _text_slot(hud["frame"], trajectory.labels, None, (name_x + 0.05, y[1]), 0.5, anim, times, 0.045)
    _text_slot(hud["head_smin"], ["sigma_min(M)"], [0], (smin_x, y[1]), 0.3, anim, times, 0.04)
    _text_slot(hud["head_cond"], ["cond(M)"], [0], (cond_x, y[1]), 0.3, anim, times, 0.04)
    for r, name in enumerate(formulations):
        smin, cond = numbers[name][:, 0], numbers[name][:, 1]
        row = y[2 + r]
        _text_slot(hud[f"{name}/label"], [name], [0], (name_x, row), 0.36, anim, times)
        _bar(hud[f"{name}/bar"], smin, top_smin, (bar_x, row + 0.012), 0.2, anim, times)
        _text_slot(hud[f"{name}/smin"], [f"{v:.2e}" for v in smin], None, (smin_x, row), 0.3, anim, times)
        _text_slot(hud[f"{name}/cond"], [f"{v:.2e}" for v in cond], None, (cond_x, row), 0.3, anim, times)


def _text_slot(node: Any, texts: Sequence[str], index: Sequence[int] | None, at: tuple[float, float],
               size: float, anim: Any, times: np.ndarray | None, height: float = 0.05) -> None:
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
    for k, words in enumerate(dict.fromkeys(shown)):
        child = node[f"t{k}"]
        child.set_object(plane(size, size), material(texture=text(words, font)))
        child.set_transform(translation(at[0], at[1] - 0.02, -1.0))
        if not animated:
            child.set_property("visible", shown[0] == words)
            continue
        # No static visibility here: three.js writes an animated value only when it
        # changes, so a late static one (the static page sends the animation first
        # and its commands arrive asynchronously) would stick until the loop wraps.
        for t, s in zip(times, shown):
            anim.at_frame(child, float(t)).set_property("visible", "boolean", s == words)


def _bar(node: Any, smin: np.ndarray, largest: float, at: tuple[float, float], length: float,
         anim: Any, times: np.ndarray | None) -> None:
    """A bar of log10(sigma_min) from 1e-16 (no bar) to ``largest`` (full bar)."""
    floor, top = -16.0, max(float(np.log10(max(largest, 1e-16))), -15.0) + 0.5
    fill = np.clip((np.log10(np.maximum(smin, 1e-300)) - floor) / (top - floor), 0.01, 1.0)
    node["<object>"].set_object(plane(1.0, 0.018), material(colour=0xC0392B))
    node["<object>"].set_transform(translation(0.5, 0.0, 0.0))
    node.set_transform(translation(at[0], at[1], -1.001) @ np.diag([length * fill[0], 1, 1, 1]))
    if anim is not None and len(set(fill)) > 1:
        for t, f in zip(times, fill):
            anim.at_frame(node, float(t)).set_property("scale", "vector3", [length * float(f), 1.0, 1.0])
