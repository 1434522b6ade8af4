"""How time grows with nv: programmatic chains and trees from nv 12 to 240, fitted t = a + c nv^p.

    python benchmarks/scaling.py                 # writes benchmarks/results/scaling.json and scaling.png
    python benchmarks/scaling.py --repeat 5 --sizes 12 24 48 --out /tmp/s   # a quick look elsewhere

A vehicle with one serial arm (``chain_<nv>``) and a vehicle with several 6-joint arms
(``tree_<nv>``), ``vmpin.bench.robot_set``. For each model one interleaved run
(``vmpin.bench.timing.time_interleaved``) times Pinocchio's ``crba``, ``computeCoriolisMatrix``
and both, and the body formulation's M, C and both, on the compiled route and on Pinocchio's
kinematics; then ``t = a + c nv^p`` is fitted to each series (``vmpin.bench.fit_power``:
relative least squares, ``a`` the fixed cost per call, ``p`` the growth). Medians of per-call
times; the whole sweep over sizes is repeated (``--sweeps``) and each figure is the smallest of
its medians, because load on a shared machine only adds time and a model measured during a
busy minute would bend the fit; the load average at the start and the end is recorded.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import pinocchio as pin

from vmpin import bench
from vmpin.bench.robot_set import chain, tree
from vmpin.bench.targets import PINOCCHIO_KINEMATICS, SCALING_TARGET
from vmpin.bench.timing import summarize, time_interleaved
from vmpin.formulations import BodyFormulation

RESULTS = Path(__file__).resolve().parent / "results"
SIZES = (12, 18, 24, 36, 48, 72, 96, 144, 192, 240)
#: (series label, formulation row, quantity)
SERIES = (("pin M+C", "pin", "both"), ("body M+C", "body", "both"),
          ("body M+C, Pinocchio kinematics", PINOCCHIO_KINEMATICS, "both"),
          ("pin C", "pin", "coriolis"), ("body C", "body", "coriolis"),
          ("pin M", "pin", "inertia"), ("body M", "body", "inertia"))


def measure(robot, repeat: int, states: int, seed: int) -> dict[str, float]:
    """Median microseconds per call of every series on ``robot``, one interleaved run."""
    pstates = bench.pinocchio_states(robot, states, seed)
    model, data = robot.model, robot.data
    routes = {"body": robot.formulation("body"), PINOCCHIO_KINEMATICS: BodyFormulation(robot, route="pinocchio")}
    calls = {("pin", "inertia"): (lambda s: pin.crba(model, data, s[0]), pstates),
             ("pin", "coriolis"): (lambda s: pin.computeCoriolisMatrix(model, data, s[0], s[1]), pstates),
             ("pin", "both"): (lambda s: (pin.crba(model, data, s[0]),
                                          pin.computeCoriolisMatrix(model, data, s[0], s[1])), pstates)}
    for name, f in routes.items():
        calls[(name, "inertia")] = (lambda s, f=f: f.inertia(s[0]), pstates)
        calls[(name, "coriolis")] = (lambda s, f=f: f.coriolis(s[0], s[1]), pstates)
        calls[(name, "both")] = (lambda s, f=f: (f.inertia(s[0]), f.coriolis(s[0], s[1])), pstates)
    timed, errors = time_interleaved(calls, repeat)
    if errors:
        raise SystemExit(f"{robot.name}: {errors}")
    return {f"{name} {quantity}": round(summarize(ns)[0], 3) for (name, quantity), ns in timed.items()}


def fits(points: list[dict]) -> dict[str, dict]:
    out = {}
    for label, name, quantity in SERIES:
        pts = [(p["nv"], p["median_us"][f"{name} {quantity}"]) for p in points]
        out[label] = bench.fit_power(*zip(*pts)) if len(pts) >= 3 else None
    return out


def plot(doc: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True)
    styles = {"pin M+C": "k^--", "body M+C": "o-", "body M+C, Pinocchio kinematics": "s-", "pin C": "kv:",
              "body C": "d-"}
    for ax, kind in zip(axes, ("chain", "tree")):
        points = doc[kind]["points"]
        nv = np.array([p["nv"] for p in points], float)
        for label, name, quantity in SERIES:
            if label not in styles:
                continue
            t = [p["median_us"][f"{name} {quantity}"] for p in points]
            fit = doc[kind]["fits"][label]
            ax.plot(nv, t, styles[label], ms=4, label=f"{label}: {fit['a_us']:.1f} + {fit['c_us']:.3g} nv^{fit['p']:.2f}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{kind}s (a vehicle with {'one arm' if kind == 'chain' else '6-joint arms'})", fontsize=9)
        ax.set_xlabel("nv")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("median time per call [us]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30, help="interleaved passes over the states")
    parser.add_argument("--states", type=int, default=4, help="seeded states per model")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sweeps", type=int, default=3, help="sweeps over the sizes (the smallest median is kept)")
    parser.add_argument("--sizes", type=int, nargs="*", default=list(SIZES), help="nv of the models (6 + 6 k for trees)")
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    t0 = time.monotonic()
    doc = {"machine": bench.machine(), "settings": {"repeat": args.repeat, "states": args.states, "seed": args.seed,
                                                    "sweeps": args.sweeps,
                                                    "command": "python benchmarks/scaling.py " + " ".join(argv or sys.argv[1:])}}
    for kind, build in (("chain", chain), ("tree", lambda nv: tree((nv - 6) // 6))):
        points = []
        for nv in args.sizes:
            if kind == "tree" and (nv - 6) % 6:
                continue
            robot = build(nv)
            points.append({"nv": robot.nv, "median_us": {}})
        for sweep in range(args.sweeps):
            for point in points:
                robot = build(point["nv"])
                print(f"sweep {sweep + 1}: {kind} nv {robot.nv}", file=sys.stderr, flush=True)
                for key, us in measure(robot, args.repeat, args.states, args.seed).items():
                    point["median_us"][key] = min(us, point["median_us"].get(key, us))
        doc[kind] = {"points": points, "fits": fits(points)}
    doc["target"] = {"what": f"body M+C exponent p <= {SCALING_TARGET:g} (chains and trees)", "limit": SCALING_TARGET,
                     "values": {kind: doc[kind]["fits"]["body M+C"]["p"] for kind in ("chain", "tree")
                                if doc[kind]["fits"]["body M+C"]}}
    doc["target"]["met"] = all(p <= SCALING_TARGET for p in doc["target"]["values"].values())
    doc["machine"]["load_average_end"] = bench.machine()["load_average"]
    doc["settings"]["wall_s"] = round(time.monotonic() - t0, 1)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "scaling.json").write_text(json.dumps(doc, indent=1) + "\n")
    plot(doc, args.out / "scaling.png")
    for kind in ("chain", "tree"):
        for label, fit in doc[kind]["fits"].items():
            if fit:
                print(f"{kind:5} {label:32} t = {fit['a_us']:.2f} + {fit['c_us']:.4g} nv^{fit['p']:.2f} us "
                      f"(rms residual {100 * fit['rms_relative_residual']:.1f} %)")
    print(f"wrote {args.out / 'scaling.json'} and scaling.png in {doc['settings']['wall_s']} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
