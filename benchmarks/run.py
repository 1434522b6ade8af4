"""Run the committed benchmark: every formulation and peer on eight real robots (nv 6 to 45).

    python benchmarks/run.py                 # writes benchmarks/results/bench.json and bench.png
    VMPIN_NO_NUMBA=1 python benchmarks/run.py   # the numpy route: bench_numpy.json, bench_numpy.png
    python benchmarks/run.py --repeat 5 --out /tmp/b   # a quick look elsewhere
    python benchmarks/run.py --fail-on-targets  # exit 1 when a target of the project is missed
    python benchmarks/make_table.py          # then regenerate the README table from the JSON

The models span 6 to 45 DoF (free-flyer included). Figures are medians of per-call times
from one interleaved run per model (``vmpin.bench.harness``); ratios to the Pinocchio calls
of the same run are what to compare. How time grows with nv is ``benchmarks/scaling.py``'s
(programmatic chains and trees). The load average at the start and the end is recorded:
the machine may be shared.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from vmpin import bench, kernels

#: (name, why it is here); nv from vmpin.load with a free-flyer root.
MODELS = (
    ("iris", "quadrotor, 6"),
    ("borinot", "aerial manipulator, 8"),
    ("hextilt", "tilted-rotor hexacopter, 11"),
    ("falcon_bravo7_no_ee", "ROV + 6-DoF arm (the paper's class), 12"),
    ("anymal_kinova", "quadruped + arm, 24"),
    ("b1_z1", "quadruped + arm, 25"),
    ("talos", "humanoid, 38"),
    ("centauro", "quadruped-humanoid, 45"),
)
RESULTS = Path(__file__).resolve().parent / "results"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=100, help="timed passes over the states")
    parser.add_argument("--states", type=int, default=8, help="seeded states per model")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=RESULTS, help="folder for bench.json and bench.png")
    parser.add_argument("--models", nargs="*", help="override the model list")
    parser.add_argument("--fail-on-targets", action="store_true", help="exit 1 when a target is missed")
    parser.add_argument("--name", default=None,
                        help="result file stem (default bench, or bench_numpy when VMPIN_NO_NUMBA is set)")
    args = parser.parse_args(argv)
    names = args.models or [name for name, _ in MODELS]
    t0 = time.monotonic()
    doc = bench.run(names, repeat=args.repeat, states=args.states, seed=args.seed,
                    progress=lambda m: print(m, file=sys.stderr, flush=True))
    doc["settings"]["command"] = "python benchmarks/run.py " + " ".join(argv if argv is not None else sys.argv[1:])
    doc["settings"]["wall_s"] = round(time.monotonic() - t0, 1)
    stem = args.name or ("bench_numpy" if doc["machine"]["backend"] == "numpy" and kernels.numba_installed()
                         else "bench")
    args.out.mkdir(parents=True, exist_ok=True)
    json_path, png_path = args.out / f"{stem}.json", args.out / f"{stem}.png"
    json_path.write_text(json.dumps(doc, indent=1) + "\n")
    bench.plot(doc, png_path)
    for item in doc["noisy"]:
        bench.warn(f"noisy run: {item}")
    for t in doc["targets"]:
        print(f"[{'met' if t['met'] else 'MISSED'}] {t['target']} on {t['model']}: {t['value']}")
    print(f"wrote {json_path} and {png_path} in {doc['settings']['wall_s']} s")
    missed = [t for t in doc["targets"] if not t["met"]]
    return 1 if missed and args.fail_on_targets else 0


if __name__ == "__main__":
    sys.exit(main())
