"""``vmpin bench MODEL...``: every formulation timed beside the raw Pinocchio calls and the peers.

Exit code: 0 when the run completed (a measurement: the project's speed targets are
reported, and a missed one is marked, but they are the project's, not the user's); with
``--fail-on-targets`` (the project's own benchmark run) 1 when a target that applies is
missed; 2 for a bad model name or option. Tests never assert times.
"""

from __future__ import annotations

import argparse
import json
import sys

from .first_run import ensure_compiled
from .. import bench
from ..errors import InvalidOption
from . import ExitCode
from .arguments import plot_file, seed


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("models", nargs="+", metavar="MODEL",
                        help="URDF/MJCF path, bundled model or example-robot-data name")
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    parser.add_argument("--repeat", type=int, default=50, help="timed passes over the states (default 50)")
    parser.add_argument("--states", type=int, default=8, help="seeded states per model (default 8)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the states")
    parser.add_argument("--plot", metavar="FILE.png", help="log-log time against nv")
    parser.add_argument("--no-peers", action="store_true", help="skip adam-robotics, iDynTree and MuJoCo")
    parser.add_argument("--fail-on-targets", action="store_true",
                        help="exit 1 when one of the project's speed targets is missed (the project's own run)")
    parser.add_argument("--no-targets", action="store_true", help=argparse.SUPPRESS)   # the default now
    parser.add_argument("--progress", action="store_true", help="progress on stderr even when not a terminal")


def run(args: argparse.Namespace) -> int:
    if args.repeat < 1 or args.states < 1:
        raise InvalidOption(f"--repeat and --states must be positive, got {args.repeat} and {args.states}")
    seed(args.seed)
    plot_file(args.plot)                     # before the run, not after it
    ensure_compiled("bench")                 # the first command of an installation: every kernel, once
    show = args.progress or sys.stderr.isatty()
    doc = bench.run(args.models, repeat=args.repeat, states=args.states, seed=args.seed,
                    peers=not args.no_peers, progress=(lambda m: print(m, file=sys.stderr)) if show else None)
    for item in doc["noisy"]:
        bench.warn(f"noisy run: {item}")
    if args.plot:
        bench.plot(doc, args.plot)
    if args.json:
        json.dump(doc, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        print(format_text(doc))
    missed = [t for t in doc["targets"] if not t["met"]]
    return ExitCode.FAILED if missed and args.fail_on_targets else ExitCode.OK


def format_text(doc: dict) -> str:
    """Per model: one line per formulation with the medians and ratios of each quantity
    (``bench.QUANTITIES``), in columns as wide as the longest figure."""
    lines = []
    m = doc["machine"]
    lines.append(f"machine: {m['cpu']}, {m['cores']} cores, python {m['python']}, pin {m['pin']}, "
                 f"numpy {m['numpy']}, vmpin {m['vmpin_commit']}, route {m.get('backend')}, "
                 f"load {m.get('load_average')}")
    for model in doc["models"]:
        lines.append(f"\n{model['name']} (nv {model['nv']}): median us (x pinocchio) [p10-p90]")
        rows: dict[str, dict[str, dict]] = {}
        for r in model["results"]:
            rows.setdefault(r["formulation"], {})[r["quantity"]] = r
        table = {name: [("" if r is None else r["status"] if r["status"] != "ok" else _fmt(r))
                        for r in (by_quantity.get(q) for q in bench.QUANTITIES)]
                 for name, by_quantity in rows.items()}
        label = max([13, *map(len, table)])
        width = 2 + max([len(q) for q in bench.QUANTITIES] + [len(c) for cells in table.values() for c in cells])
        lines.append(f"  {'':{label}} " + "".join(f"{q:>{width}}" for q in bench.QUANTITIES))
        for name, cells in table.items():
            lines.append(f"  {name:{label}} " + "".join(f"{c:>{width}}" for c in cells))
        notes = [f"  {r['formulation']} {r['quantity']}: {r['note']}" for r in model["results"]
                 if r["status"] != "ok"]
        lines.extend(notes)
    s = doc.get("scaling") or {}
    if "exponent" in s:
        lines.append(f"\nscaling: body coriolis ~ nv^{s['exponent']:.2f}"
                     + (f" (pin.computeCoriolisMatrix ~ nv^{s['pinocchio_exponent']:.2f})"
                        if "pinocchio_exponent" in s else ""))
    if doc["targets"]:
        lines.append("\ntargets:")
        for t in doc["targets"]:
            lines.append(f"  [{'met' if t['met'] else 'MISSED'}] {t['target']} on {t['model']}: {t['value']}")
    return "\n".join(lines)


def _fmt(r: dict) -> str:
    ratio = f" (x{r['ratio_to_pinocchio']:.1f})" if r["ratio_to_pinocchio"] is not None else ""
    return f"{r['median_us']:.1f}{ratio} [{r['p10_us']:.0f}-{r['p90_us']:.0f}]"
