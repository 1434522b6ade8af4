"""``vmpin certify MODEL``: certified bounds of Property 1's constants d1 and d2 (``vmpin.certify``)."""

from __future__ import annotations

import argparse
import json
import sys

from .first_run import ensure_compiled
from ..certification import certify
from ..errors import InvalidOption
from ..models.loading import load
from . import ExitCode
from .arguments import add_model_options, model_options


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("model", help="URDF/MJCF path, bundled model or example-robot-data name")
    parser.add_argument("--formulation", default="body", metavar="NAME",
                        help="whose M (default body; pinocchio, newton-euler and mixed share its eigenvalues)")
    parser.add_argument("--gap", type=float, default=0.1, help="relative gap of d1 and d2 to reach (default 0.1)")
    parser.add_argument("--time-limit", type=float, default=120.0, metavar="S",
                        help="seconds of branch and bound (default 120); the bounds reached are valid either way")
    parser.add_argument("--scaled", action="store_true",
                        help="certify the dimensionless S M S / m (lengths in robot lengths, per unit mass)")
    parser.add_argument("--workers", type=int, default=1, metavar="N",
                        help="processes evaluating the boxes (default 1; 2 on a 2-core machine)")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    parser.add_argument("--root", choices=("free-flyer", "fixed"), default="free-flyer",
                        help="free-flyer (default): joint 1 is the vehicle; fixed: the model's own root")
    parser.add_argument("--no-hydrodynamics", action="store_true",
                        help="ignore the file's hydrodynamic parameters (a rigid body in vacuum)")
    add_model_options(parser)


def run(args: argparse.Namespace) -> int:
    if not 0 < args.gap < 1:
        raise InvalidOption(f"--gap must be in (0, 1), got {args.gap:g}", option="--gap", value=args.gap)
    if not args.time_limit > 0:
        raise InvalidOption(f"--time-limit must be positive, got {args.time_limit:g}", option="--time-limit",
                            value=args.time_limit)
    robot = load(args.model, root=args.root, hydrodynamics=not args.no_hydrodynamics, **model_options(args))
    ensure_compiled("certify")  # the first command of an installation: every kernel, once
    result = certify(robot, args.formulation, gap=args.gap, time_limit=args.time_limit, scaled=args.scaled,
                     workers=args.workers)
    if args.json:
        json.dump({"model": robot.name, **result.to_dict()}, sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
    else:
        print(f"{robot.name}: {result}")
    return ExitCode.OK if result.certified else ExitCode.FAILED
