"""Per-sample cost of ``vmpin.check`` as a ratio to ``pin.crba`` measured in the same run.

    python benchmarks/check_cost.py                       # writes benchmarks/results/check_cost.json
    python benchmarks/check_cost.py --repeat 5 --out /tmp/check_cost.json

The marginal cost of a sample is ``(t(HIGH) - t(LOW)) / (HIGH - LOW)`` with ``t(n)`` the wall time
of ``vmpin.check(robot, formulations, samples=n)`` in a warm process (the robot loaded, the kernels
loaded), the best of ``--repeat`` interleaved runs; the fixed part (the restoring and structure checks)
cancels. Twice: as users run it ("search": the boundedness search's descents on, whose work
depends on where the best samples lie, so the difference carries their variation: a figure of a
few runs, noisy), and with ``refine=False`` ("samples": the work per sample alone: sampling,
consistency, skew, the sampled spectra, the same at every run). ``crba`` is ``pin.crba`` at one configuration,
timed in the same process between the checks (the best of as many rounds), so a change of the
machine's load reaches both. Each figure twice: by the wall clock (``per_sample_over_crba``) and by
the process's CPU time (``..._cpu``: what other processes on a shared machine take is not in it,
so it is the steadier of the two under load). Both the six formulations ("all") and ``body`` alone, on
falcon_bravo7_no_ee (nv 12) and talos (nv 38). Reported, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import vmpin

RESULTS = Path(__file__).resolve().parent / "results" / "check_cost.json"
MODELS = ("falcon_bravo7_no_ee", "talos")
#: the sample counts differenced: 240 samples on a 1-2 s fixed part moved the marginal by up to 2x
#: between runs minutes apart, 880 do not
LOW, HIGH = 80, 960
#: The issue's targets (per-sample cost over crba): all six formulations, body alone.
TARGETS = {"falcon_bravo7_no_ee": {"all": 150, "body": 25}, "talos": {"all": 60, "body": 15}}


def _crba_seconds(robot, rounds: int = 2000) -> tuple[float, float]:
    """(wall, cpu) seconds of one ``pin.crba`` call."""
    model, data = robot.model, robot.model.createData()
    q = robot.neutral() if hasattr(robot, "neutral") else pin.neutral(model)
    q = np.asarray(q, dtype=float)
    start, cpu = time.perf_counter(), time.process_time()
    for _ in range(rounds):
        pin.crba(model, data, q)
    return (time.perf_counter() - start) / rounds, (time.process_time() - cpu) / rounds


def _check_seconds(robot, formulations, samples: int, refine: bool) -> tuple[float, float]:
    """(wall, cpu) seconds of one check."""
    start, cpu = time.perf_counter(), time.process_time()
    vmpin.check(robot, formulations, samples=samples, refine=refine)
    return time.perf_counter() - start, time.process_time() - cpu


def measure(name: str, which: str, repeat: int, refine: bool) -> dict:
    robot = vmpin.load(name)
    formulations = None if which == "all" else [which]
    vmpin.check(robot, formulations, samples=8, refine=refine)   # warm: kernels loaded, caches built
    low, high, crba = [], [], []
    for _ in range(repeat):
        crba.append(_crba_seconds(robot))
        low.append(_check_seconds(robot, formulations, LOW, refine))
        crba.append(_crba_seconds(robot))
        high.append(_check_seconds(robot, formulations, HIGH, refine))
    row = {"model": name, "formulations": which, "refine": refine, "nv": robot.nv, "low_samples": LOW,
           "high_samples": HIGH}
    for clock, i, suffix in (("wall", 0, ""), ("cpu", 1, "_cpu")):
        lo, hi, c = min(t[i] for t in low), min(t[i] for t in high), min(t[i] for t in crba)
        per_sample = (hi - lo) / (HIGH - LOW)
        row.update({f"check_low_s{suffix}": lo, f"check_high_s{suffix}": hi, f"per_sample_s{suffix}": per_sample,
                    f"crba_s{suffix}": c, f"per_sample_over_crba{suffix}": per_sample / c})
    row["target"] = TARGETS.get(name, {}).get(which)
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    args = parser.parse_args()
    rows = []
    load0 = os.getloadavg()
    for name in args.models:
        for which, refine in (("all", True), ("body", True), ("all", False), ("body", False)):
            row = measure(name, which, args.repeat, refine)
            rows.append(row)
            print(f"{name:22s} {which:5s} {'search' if refine else 'samples':7s} nv {row['nv']:3d}  per sample {row['per_sample_s'] * 1e6:8.1f} us  "
                  f"crba {row['crba_s'] * 1e6:6.2f} us  ratio {row['per_sample_over_crba']:7.1f}x  "
                  f"cpu ratio {row['per_sample_over_crba_cpu']:7.1f}x  (target <= {row['target']}x)", flush=True)
    out = {"command": "python benchmarks/check_cost.py " + " ".join(f"--{k} {v}" for k, v in
                                                                    (("repeat", args.repeat),)),
           "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "machine": platform.processor()
           or platform.machine(), "cores": os.cpu_count(), "load_average_start": load0,
           "load_average_end": os.getloadavg(), "numba": os.environ.get("VMPIN_NO_NUMBA") != "1", "rows": rows}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
