"""``vmpin simulate MODEL``: one run in a formulation's coordinates, optionally closed by a
controller and checked against Pinocchio's ``aba``.

Exit codes as for ``check``: 0 when the run reached its duration and everything asked for
holds (``--reference aba``: the run equals the reference within the two runs' own accuracy;
a controller: its Lyapunov function never increases), 1 when the run stopped
(``SingularConfiguration``, ``StepTooLarge``) or a check does not hold, 2 for bad input, 3
internal. The physics is ``vmpin.simulate``'s: the model's gravity and the file's hydrodynamics;
``--no-gravity`` zeroes the loaded model's gravity (a free-floating space robot),
``--no-hydrodynamics`` loads a rigid body in vacuum (the ``aba`` reference needs one: it cannot
take an added mass, and ``--reference aba`` on a robot in water is bad input). The initial state
is Pinocchio's ``(q, v)``: seeded random (base at the origin, ``v`` normal with deviation 0.5),
at rest, or a JSON file ``{"q": [...], "v": [...]}``;
``--pitch-rate W`` sets the base's body angular velocity to ``(0, W, 0)`` (a loop through
pitch = +pi/2 after about ``(pi/2 - pitch) / W`` s).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

import numpy as np
import pinocchio as pin

from .first_run import ensure_compiled
from ..checks.report import _finite as strict_json
from ..errors import InvalidOption, InvalidState, ReferenceUnavailable, SingularConfiguration, StepTooLarge
from ..models.loading import load
from ..simulation import INTEGRATORS, MAX_CONDITION, STEP_TOLERANCE, simulate
from ..simulation.aba_reference import fluid_terms
from . import ExitCode
from .arguments import add_model_options, model_options
from .progress import progress_printer

CONTROLLER_NAMES = ("none", "slotine-li", "adaptive-slotine-li", "pd")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("model", help="URDF/MJCF path, bundled model or example-robot-data name")
    parser.add_argument("--formulation", default="body", metavar="NAME",
                        help="coordinates to simulate in (default body)")
    parser.add_argument("--controller", choices=CONTROLLER_NAMES, default="none",
                        help="slotine-li: track a screw motion about the initial configuration; adaptive-slotine-li: "
                             "the same with its parameters adapted (from --parameter-error); pd: PD plus "
                             "gravity holding the initial configuration (default none: torque-free)")
    parser.add_argument("--parameter-error", type=float, default=0.0, metavar="E",
                        help="adaptive-slotine-li starts from parameters off by this fraction (seeded by --seed)")
    parser.add_argument("--duration", type=float, default=2.0, metavar="T", help="seconds (default 2)")
    parser.add_argument("--dt", type=float, default=0.002, metavar="H", help="fixed step in seconds (default 0.002)")
    parser.add_argument("--integrator", choices=list(INTEGRATORS), default="rk4")
    parser.add_argument("--reference", choices=("none", "aba"), default="none",
                        help="aba: also run Pinocchio's aba (RKMK4 on the manifold) and compare")
    parser.add_argument("--initial", default="random", metavar="random|rest|FILE.json",
                        help="initial Pinocchio state (default random, --seed)")
    parser.add_argument("--pitch-rate", type=float, metavar="W", help="base body angular velocity (0, W, 0) rad/s")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random state and of the joint phases")
    parser.add_argument("--rate", type=float, metavar="R",
                        help="controller gains as a rate in 1/s (K = R diag M; default 5 slotine-li, 2 pd)")
    parser.add_argument("--lambda", dest="Lambda", type=float, default=1.0, metavar="L",
                        help="Slotine-Li's Lambda in 1/s (default 1)")
    parser.add_argument("--omega", type=float, default=1.0, metavar="W", help="frequency of the tracked motion, rad/s")
    parser.add_argument("--step-tolerance", type=float, default=STEP_TOLERANCE, metavar="X",
                        help=f"largest relative error estimate of a step (default {STEP_TOLERANCE:g})")
    parser.add_argument("--max-condition", type=float, default=MAX_CONDITION, metavar="X",
                        help=f"largest condition of the Jacobi-scaled M (default {MAX_CONDITION:g})")
    parser.add_argument("--thrusters", action="store_true",
                        help="the controller's vehicle force through the robot's thrusters (allocated, limits kept)")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    parser.add_argument("--plot", metavar="FILE.png", help="V, skew term and tracking error (or energy), sigma_min")
    parser.add_argument("--trajectory", metavar="OUT.json", help="write the trajectory (vmpin view --animate plays it)")
    parser.add_argument("--progress", action="store_true", help="progress on stderr even when not a terminal")
    parser.add_argument("--massless", choices=("warn", "error", "lock"), default="warn",
                        help="joints with no inertia behind them: warn (default), error, or lock them")
    parser.add_argument("--no-gravity", action="store_true",
                        help="zero the model's gravity (e.g. a free-floating space robot); buoyancy goes with it")
    parser.add_argument("--no-hydrodynamics", action="store_true",
                        help="ignore the file's hydrodynamic parameters (a rigid body in vacuum)")
    add_model_options(parser)


def run(args: argparse.Namespace) -> int:
    robot = load(args.model, massless=args.massless, hydrodynamics=not args.no_hydrodynamics,
                 **model_options(args))
    ensure_compiled("simulate")  # the first command of an installation: every kernel, once
    if args.no_gravity:
        robot.model.gravity.setZero()            # the environment reads it at every call
    if args.reference == "aba" and fluid_terms(robot):
        raise ReferenceUnavailable(f"--reference aba: {robot.name} has hydrodynamics ({', '.join(fluid_terms(robot))}), which "
                                   "Pinocchio's aba cannot take (an added mass's force depends on the acceleration); add "
                                   "--no-hydrodynamics to simulate and compare the rigid body",
                                   terms=fluid_terms(robot))
    f = robot.formulation(args.formulation)
    q_pin, v_pin = initial_state(robot, args.initial, args.seed, args.pitch_rate)
    q0, v0 = f.from_pinocchio(q_pin, v_pin)
    controller = build_controller(robot, f, args, q_pin)
    if args.thrusters:
        if controller is None:
            raise InvalidOption("--thrusters allocates a controller's vehicle force: give --controller",
                                option="--thrusters")
        from ..control import ThrusterActuation

        controller = ThrusterActuation(robot, controller)
    options = {"max_condition": args.max_condition, "step_tolerance": args.step_tolerance}
    show = args.progress or sys.stderr.isatty()
    start = time.perf_counter()
    stopped = None
    try:
        trajectory = simulate(robot, f, q0, v0, args.duration, args.dt, controller, args.integrator,
                              progress=progress_printer(f"simulate {robot.name} {f.name}") if show else None,
                              **options)
    except (SingularConfiguration, StepTooLarge) as exc:
        if show:
            sys.stderr.write("\n")
        trajectory, stopped = exc.trajectory, f"{type(exc).__name__}: {exc}"
    wall = time.perf_counter() - start
    doc = document(robot, f, args, trajectory, stopped, wall)
    if args.reference == "aba" and stopped is None:
        from ..simulation.compare import compare_with_reference

        doc["checks"]["reference"] = compare_with_reference(robot, trajectory, f, controller, **options).to_dict()
    if controller is not None and trajectory is not None:
        from ..control.lyapunov import decrease

        doc["checks"]["lyapunov"] = decrease(trajectory).to_dict()
    if args.trajectory and trajectory is not None:
        trajectory.save(args.trajectory)
    if args.plot and trajectory is not None:
        from ..simulation.plot import plot_trajectory

        plot_trajectory(trajectory, args.plot)
    if args.json:
        json.dump(strict_json(doc), sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
    else:
        print(text(doc))
    return ExitCode.OK if all(c["holds"] for c in doc["checks"].values()) else ExitCode.FAILED


def initial_state(robot: Any, initial: str, seed: int, pitch_rate: float | None) -> tuple[np.ndarray, np.ndarray]:
    """The initial Pinocchio state the options describe."""
    space = robot.state_space
    if initial == "random":
        rng = np.random.default_rng(seed)
        q = robot.random_configuration(rng)              # mimic joints follow the joints they mimic
        if robot.has_free_flyer:
            q[:3] = 0.0
        v = _constrained_v(robot, space.random_velocity(rng, 0.5))
    elif initial == "rest":
        q, v = robot.neutral(), np.zeros(robot.model.nv)    # Pinocchio's sizes (the mimic joints' too)
    else:
        q, v = _state_file(robot, initial)
    if pitch_rate is not None:
        if not robot.has_free_flyer:
            raise InvalidOption(f"--pitch-rate needs a free-flyer base; {robot.name} has none")
        v = v.copy()
        v[3:6] = (0.0, pitch_rate, 0.0)
    return q, v


def _constrained_v(robot: Any, v: np.ndarray) -> np.ndarray:
    """``v`` with every mimic joint's rate set from the joint it mimics (``v = G v_red``)."""
    mimic = getattr(robot, "mimic", None)
    if not mimic:
        return v
    reduction = mimic.reduction()
    return reduction.expand_v(reduction.reduce_v(v))


def _state_file(robot: Any, path: str) -> tuple[np.ndarray, np.ndarray]:
    from ..simulation.trajectory import read_json

    raw = read_json(path, "the initial state (--initial: random, rest or FILE.json)")
    if not isinstance(raw, dict) or "q" not in raw:
        raise InvalidState(f'--initial {path}: expected an object {{"q": [...], "v": [...]}} (Pinocchio coordinates)')
    q = robot.state_space.check_q(raw["q"], f"{path}: q")
    v = robot.state_space.check_v(raw.get("v", np.zeros(robot.nv)), f"{path}: v")
    return q, v


def build_controller(robot: Any, f: Any, args: argparse.Namespace, q_pin: np.ndarray) -> Any:
    if args.controller == "none":
        return None
    if args.rate is not None and not args.rate > 0:
        raise InvalidOption(f"--rate must be positive, got {args.rate}")
    if args.controller == "pd":
        from ..control import PDGravity

        return PDGravity(robot, f, q_pin, rate=args.rate or 2.0)
    from ..control import SlotineLi, screw_motion

    if not robot.has_free_flyer:
        raise InvalidOption(f"--controller slotine-li tracks a vehicle motion; {robot.name} has no free-flyer base")
    desired = screw_motion(robot, q_pin, omega=args.omega, joint_omega=1.5 * args.omega, seed=args.seed)
    if args.controller == "adaptive-slotine-li":
        from ..control import AdaptiveSlotineLi, wrong_parameters

        theta0 = wrong_parameters(robot.parameters().values, args.parameter_error, args.seed)
        return AdaptiveSlotineLi(robot, f, desired, theta0=theta0, Lambda=args.Lambda, rate=args.rate or 5.0)
    if args.parameter_error:
        raise InvalidOption("--parameter-error is for --controller adaptive-slotine-li", option="--parameter-error")
    return SlotineLi(robot, f, desired, Lambda=args.Lambda, rate=args.rate or 5.0)


def document(robot: Any, f: Any, args: argparse.Namespace, trajectory: Any, stopped: str | None,
             wall: float) -> dict[str, Any]:
    doc: dict[str, Any] = {"model": robot.name, "formulation": f.name, "integrator": args.integrator, "dt": args.dt,
                           "duration": args.duration,
                           "controller": None if args.controller == "none" else args.controller,
                           "thrusters": bool(args.thrusters),
                           "initial": args.initial, "seed": args.seed, "wall_seconds": wall,
                           "gravity": [float(x) for x in robot.model.gravity.linear],
                           "hydrodynamics": fluid_terms(robot),
                           "trajectory_file": args.trajectory, "stopped": stopped,
                           "checks": {"completed": {"holds": stopped is None, "reason": stopped}}}
    if trajectory is None:
        return doc
    doc["steps"] = len(trajectory) - 1
    doc["reached"] = float(trajectory.t[-1])
    ke, energy = trajectory.kinetic_energy, trajectory.energy
    summary = {"kinetic_energy": [float(ke[0]), float(ke[-1])], "energy": [float(energy[0]), float(energy[-1])],
               "sigma_min_min": float(np.min(trajectory.sigma_min)),
               "scaled_cond_max": float(np.max(trajectory.scaled_cond)),
               "step_error_max": float(np.max(trajectory.step_error))}
    for key in ("V", "tracking_error", "parameter_error"):
        if key in trajectory.records:
            summary[key] = [float(trajectory.records[key][0]), float(trajectory.records[key][-1])]
    if "thrusters_saturated" in trajectory.records:
        saturated = np.asarray(trajectory.records["thrusters_saturated"])
        summary["thrusters"] = {"count": len(robot.thrusters), "steps_saturated": int(np.count_nonzero(saturated)),
                                "max_saturated": int(saturated.max()),
                                "max_allocation_residual": float(np.max(trajectory.records["allocation_residual"]))}
    doc["summary"] = summary
    return doc


def text(doc: dict[str, Any]) -> str:
    head = (f"simulate {doc['model']}: {doc['formulation']}, {doc['integrator']}, dt {doc['dt']:g} s, "
            f"controller {doc['controller'] or 'none'} ({doc['wall_seconds']:.1f} s wall)")
    g = np.linalg.norm(doc["gravity"])
    water = f"; in water: {', '.join(doc['hydrodynamics'])}" if doc["hydrodynamics"] else ""
    lines = [head, f"  gravity {f'{g:.4g} m/s^2' if g else 'off'}{water}"]
    if "steps" in doc:
        s = doc["summary"]
        lines.append(f"  reached t = {doc['reached']:.6g} s in {doc['steps']} steps")
        lines.append(f"  energy (kinetic + potential) {s['energy'][0]:.6g} -> {s['energy'][1]:.6g}; "
                     f"kinetic {s['kinetic_energy'][0]:.6g} -> {s['kinetic_energy'][1]:.6g}")
        lines.append(f"  sigma_min(M) >= {s['sigma_min_min']:.3g}; "
                     f"cond(Jacobi-scaled M) <= {s['scaled_cond_max']:.3g}; step error <= {s['step_error_max']:.2g}")
        for key in ("V", "tracking_error", "parameter_error"):
            if key in s:
                lines.append(f"  {key}: {s[key][0]:.4g} -> {s[key][1]:.4g}")
        if "thrusters" in s:
            th = s["thrusters"]
            lines.append(f"  thrusters: {th['count']}, saturated in {th['steps_saturated']} of {doc['steps'] + 1} "
                         f"records (at most {th['max_saturated']} at once); allocation residual <= "
                         f"{th['max_allocation_residual']:.3g}")
    for name, check in doc["checks"].items():
        verdict = "holds" if check["holds"] else "FAILS"
        detail = ""
        if name == "completed" and not check["holds"]:
            detail = f": {check['reason']}"
        elif name == "reference":
            detail = f": deviation {check['deviation']:.3g}, tolerance {check['tolerance']:.3g}"
        elif name == "lyapunov":
            detail = (f": max V_dot {check['max_V_dot']:.3g} at t = {check['time']:.4g} s "
                      f"(scale {check['scale']:.3g}), "
                      f"max |skew term| {check['max_skew_term']:.3g}, {check['increasing_steps']} increasing steps; "
                      f"recorded V: largest rise {check['max_V_rise']:.3g} over a step (t = {check['rise_time']:.4g} s), "
                      f"{check['recorded_increases']} increasing steps")
        lines.append(f"  {name}: {verdict}{detail}")
    if doc["trajectory_file"]:
        lines.append(f"  trajectory: {doc['trajectory_file']}")
    return "\n".join(lines)
