"""``vmpin models``: the names ``vmpin.load`` accepts besides file paths."""

from __future__ import annotations

import argparse
import json

from ..models.sources import bundled_models, example_robot_data_models
from . import ExitCode


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")


def run(args: argparse.Namespace) -> int:
    bundled = {name: str(path) for name, path in bundled_models().items()}
    erd = {name: loader.urdf_filename for name, loader in sorted(example_robot_data_models().items())}
    if args.json:
        print(json.dumps({"bundled": bundled, "example-robot-data": erd}, indent=1))
        return ExitCode.OK
    print("bundled (vmpin/urdf/):")
    for name, path in bundled.items():
        print(f"  {name:<28} {path}")
    print("example-robot-data (free-flyer root added to fixed-base arms):")
    for name, urdf in erd.items():
        print(f"  {name:<28} {urdf}")
    return ExitCode.OK
