"""``vmpin check MODEL``: Property 1 and Property 2 for every formulation, with verdicts."""

from __future__ import annotations

import argparse
import json
import sys

from .first_run import ensure_compiled
from ..checks import DEFAULT_SAMPLES, check
from ..models.loading import load
from . import ExitCode
from .arguments import add_model_options, model_options, plot_file, seed
from .progress import progress_printer


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("model", help="URDF/MJCF path, bundled model or example-robot-data name")
    parser.add_argument("--formulation", action="append", metavar="NAME",
                        help="check only this formulation (repeatable; default: all)")
    parser.add_argument("--samples", type=int, default=DEFAULT_SAMPLES, help="sampled states per check")
    parser.add_argument("--seed", type=int, default=0, help="seed of every sampled figure")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    parser.add_argument("--plot", metavar="FILE.png", help="sigma(M) against pitch and skew residuals")
    parser.add_argument("--progress", action="store_true", help="progress on stderr even when not a terminal")
    parser.add_argument("--no-refine", action="store_true", help="sampling only, no line searches for d1/d2")
    parser.add_argument("--root", choices=("free-flyer", "fixed"), default="free-flyer",
                        help="free-flyer (default): joint 1 is the vehicle; fixed: the model's own root")
    parser.add_argument("--massless", choices=("warn", "error", "lock"), default="warn",
                        help="joints with no inertia behind them (singular M): warn (default), error, "
                             "or lock them")
    parser.add_argument("--no-hydrodynamics", action="store_true",
                        help="ignore the file's hydrodynamic parameters (a rigid body in vacuum)")
    add_model_options(parser)
    parser.add_argument("--certify", action="store_true",
                        help="add certified bounds of d1 and d2 to the bounded verdict (vmpin certify)")
    parser.add_argument("--certify-gap", type=float, default=0.1, metavar="G",
                        help="with --certify: the relative gap to reach (default 0.1)")
    parser.add_argument("--certify-time-limit", type=float, default=120.0, metavar="S",
                        help="with --certify: seconds of branch and bound (default 120)")


def run(args: argparse.Namespace) -> int:
    if args.samples < 1:
        raise_bad(f"--samples must be positive, got {args.samples}")
    seed(args.seed)
    plot_file(args.plot)                     # before the run, not after it
    robot = load(args.model, root=args.root, massless=args.massless,
                 hydrodynamics=not args.no_hydrodynamics, **model_options(args))
    ensure_compiled("check")  # the first command of an installation: every kernel, once
    show = args.progress or sys.stderr.isatty()
    if args.certify and not (0 < args.certify_gap < 1 and args.certify_time_limit > 0):
        raise_bad(f"--certify-gap must be in (0, 1) and --certify-time-limit positive, got {args.certify_gap:g} and "
                  f"{args.certify_time_limit:g}")
    options = {"gap": args.certify_gap, "time_limit": args.certify_time_limit} if args.certify else None
    report = check(robot, args.formulation, samples=args.samples, seed=args.seed, refine=not args.no_refine,
                   progress=progress_printer("check " + robot.name) if show else None, certify=options)
    if args.plot:
        from ..checks.plot import plot_report

        plot_report(report, args.plot)
    if args.json:
        json.dump(report.to_dict(), sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
    else:
        print(report)
    return ExitCode.OK if report.ok else ExitCode.FAILED


def raise_bad(message: str) -> None:
    from ..errors import InvalidOption

    raise InvalidOption(message)
