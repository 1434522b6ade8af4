"""Peers timed by ``vmpin bench`` on the same URDF and states (extra ``bench``), one file each.

Every per-call time includes setting the peer's state, as vmpin's include checking
it. Visual, collision, transmission and gazebo elements are stripped from the URDF
first (``common.urdf_text``): they play no part in M or C, and mesh paths are the
usual reason a peer refuses a file. Pinocchio's M includes the SRDF rotor inertias
(armature, talos 0.1); the peers' do not. A peer that is not installed gives rows
with status ``missing``; one that refuses the model gives ``error`` with its message.

Adding a peer: one file here with ``MODULE`` (what to import), ``PACKAGE`` (its pip
name) and ``build(robot, pstates) -> {quantity: (call, states, note)}``, and one entry
in :data:`PEERS`.
"""

from __future__ import annotations

import importlib.util

from ...models.robot import Robot
from ..timing import absent_result, time_calls, timed_result
from . import adam, idyntree, mujoco

#: Peer name -> its module (``MODULE``, ``PACKAGE``, ``build``), in the order rows are listed.
PEERS = {"adam": adam, "idyntree": idyntree, "mujoco": mujoco}


def available(peer: str) -> bool:
    module = PEERS[peer].MODULE
    try:
        return importlib.util.find_spec(module.split(".")[0]) is not None and \
            importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def peer_calls(robot: Robot, pstates) -> tuple[list, dict]:
    """Rows for the peers that are missing or refuse the model, and the calls of the others:
    ``{(peer, quantity): (call, states, note)}`` (timed by the harness with vmpin's, interleaved)."""
    rows, calls = [], {}
    for peer, module in PEERS.items():
        if not available(peer):
            note = f"not installed (pip install {module.PACKAGE})"
            rows += [absent_result(peer, q, "missing", note) for q in ("inertia", "coriolis")]
            continue
        try:
            built = module.build(robot, pstates)
        except Exception as exc:  # noqa: BLE001 - a peer refusing a model is a result, not a crash
            msg = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else type(exc).__name__
            rows += [absent_result(peer, q, "error", msg) for q in ("inertia", "coriolis")]
            continue
        calls.update({(peer, quantity): entry for quantity, entry in built.items()})
    return rows, calls


def bench_peers(robot: Robot, pstates, repeat: int, base: dict[str, float]) -> list:
    """Rows for every peer (timed, missing or error), timed on their own (the harness times
    them interleaved with vmpin's instead, :func:`peer_calls`)."""
    rows, calls = peer_calls(robot, pstates)
    for (peer, quantity), (fn, states, note) in calls.items():
        try:
            ns = time_calls(fn, states, repeat)
        except Exception as exc:  # noqa: BLE001
            rows.append(absent_result(peer, quantity, "error", f"{type(exc).__name__}: {exc}"[:200]))
            continue
        rows.append(timed_result(peer, quantity, ns, base["crba" if quantity == "inertia" else "coriolis"], note))
    return rows
