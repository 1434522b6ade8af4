"""``vmpin view MODEL``: the robot in a browser (meshcat), served on 127.0.0.1 until Ctrl-C."""

from __future__ import annotations

import argparse
import contextlib
import json
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType

from .first_run import ensure_compiled
from ..errors import InvalidOption
from . import ExitCode
from .arguments import add_model_options, model_options, output_file, seed


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("model", help="URDF/MJCF path, bundled model or example-robot-data name")
    parser.add_argument("--formulation", action="append", metavar="NAME",
                        help="show sigma_min(M) and cond(M) of this formulation (repeatable; "
                             "default: euler-zyx and body)")
    parser.add_argument("--animate", metavar="pitch-sweep|random|FILE.json",
                        help="pitch the vehicle through +-pi/2, random states, or a JSON file: a list of "
                             "Pinocchio q vectors, or a run written by vmpin simulate --trajectory")
    parser.add_argument("--frames", type=int, metavar="N", help="frames of pitch-sweep or random")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of --animate random and of the --momenta velocity")
    parser.add_argument("--geometry", choices=("auto", "meshes", "inertia"), default="auto",
                        help="meshes, or equivalent-inertia ellipsoids (auto: meshes when there are any)")
    parser.add_argument("--momenta", action="store_true",
                        help="draw each link's linear momentum p_i of h_i = I_i P_i v as an arrow from its "
                             "centre of mass (v: seeded random, --seed; pitch-sweep: the base pitching "
                             "at the sweep's mean rate, joints still)")
    parser.add_argument("--momenta-angular", action="store_true",
                        help="also the angular momenta l_i (cyan; implies --momenta)")
    parser.add_argument("--no-hydrodynamics", action="store_true",
                        help="ignore the file's hydrodynamic parameters (no centres of buoyancy drawn)")
    add_model_options(parser)
    parser.add_argument("--static", metavar="OUT.html",
                        help="write a self-contained page of the scene and animation; without "
                             "--port, exit after writing it")
    parser.add_argument("--port", type=int, metavar="N", help="HTTP port (default: first free from 7000)")
    parser.add_argument("--no-wait", action="store_true", help="set the scene up, then exit")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout (url, pid, static)")


def run(args: argparse.Namespace) -> int:
    from ..models.loading import load
    from ..viewer import view

    if args.frames is not None and args.frames < 1:
        raise InvalidOption(f"--frames must be positive, got {args.frames}")
    seed(args.seed)
    output_file(args.static, "--static")
    serve = not args.no_wait and not (args.static and args.port is None)
    robot = load(args.model, hydrodynamics=not args.no_hydrodynamics, **model_options(args))
    ensure_compiled("view")  # the first command of an installation: every kernel, once
    viewer = view(robot, formulation=args.formulation, animate=args.animate, static=args.static,
                  port=args.port, geometry=args.geometry, frames=args.frames, seed=args.seed,
                  momenta="both" if args.momenta_angular else args.momenta)
    with viewer, (_until_interrupted() if serve else contextlib.nullcontext(threading.Event())) as stopped:
        # The handlers are in place before the URL is printed: whoever reads it may stop us.
        info = {"model": viewer.robot.name, "url": viewer.url if serve else None,
                "server_pid": viewer.server_pid if serve else None, "static": args.static,
                "formulations": viewer.formulations,
                "animation": viewer.trajectory.name if viewer.trajectory else None}
        if args.json:
            print(json.dumps(info), flush=True)
        else:
            if args.static:
                print(f"wrote {args.static}", flush=True)
            if serve:
                print(f"meshcat: {viewer.url}  (Ctrl-C to stop)", flush=True)
            elif not args.static:
                print(_set_up_only(viewer), flush=True)
        if serve:
            while not stopped.wait(0.5):
                pass
            print("stopped", file=sys.stderr)
    return ExitCode.OK


def _set_up_only(viewer) -> str:
    """What ``--no-wait`` without ``--static`` did: the scene was built, nothing is left to see."""
    animation = (f", {viewer.trajectory.name} of {len(viewer.trajectory.qs)} frames" if viewer.trajectory else "")
    return (f"set up {viewer.robot.name}: {viewer.geometry_kind} ({viewer.geometry_model.ngeoms} geometries), "
            f"panel {', '.join(viewer.formulations)}{animation}; --no-wait: no server kept and nothing written "
            "(--static OUT.html writes a page that opens without a server)")


@contextlib.contextmanager
def _until_interrupted() -> Iterator[threading.Event]:
    """An event set by SIGINT or SIGTERM while the block runs (the caller's ``with`` then
    ends the server); the previous handlers come back afterwards."""
    stopped = threading.Event()

    def handler(signum: int, frame: FrameType | None) -> None:
        stopped.set()

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield stopped
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)
