"""Per-sample cost of ``vmpin.check`` as a ratio to ``pin.crba`` measured in the same run, and the
fixed cost of the boundedness search's descents.

    python benchmarks/check_cost.py                       # writes benchmarks/results/check_cost.json
    python benchmarks/check_cost.py --repeat 5 --out /tmp/check_cost.json

The marginal cost of a sample is ``(t(HIGH) - t(LOW)) / (HIGH - LOW)`` with ``t(n)`` the time of
``vmpin.check(robot, formulations, samples=n, refine=False)`` in a warm process (the robot loaded,
the kernels loaded), the best of ``--repeat`` interleaved runs; the fixed part (the restoring and
structure checks) cancels. That is the work per sample: sampling, consistency, skew, the sampled
spectra, the same at every run.

The descents (``refine=True``, as users run it: 32 short descents from the best samples of each
side, then 4 to convergence) start from a fixed number of samples, so their work is a fixed cost of
the check, not a cost per sample: ``t_refine(n) - t(n)`` at both sample counts, reported in seconds
and in ``crba`` calls (``descents_s``, ``descents_over_crba``). Differencing the checks with descents
on across sample counts (``search_per_sample_over_crba``, kept for comparison with earlier runs)
divides the variation of the descents' work (where the best samples lie) by ``HIGH - LOW``: a
figure of a few runs, noisy.

``crba`` is ``pin.crba`` at one configuration, timed in the same process between the checks (the best
of as many rounds), so a change of the machine's load reaches both. Each figure twice: by the wall
clock and by the process's CPU time (``..._cpu``: what other processes on a shared machine take is
not in it, so it is the steadier of the two under load). Both the six formulations ("all") and
``body`` alone, on falcon_bravo7_no_ee (nv 12) and talos (nv 38); for the six, each formulation's own
marginal too (``per_formulation_over_crba``: its report's wall seconds). Reported, never asserted.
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


def _check_seconds(robot, formulations, samples: int, refine: bool) -> tuple[float, float, dict[str, float]]:
    """(wall, cpu) seconds of one check, and each formulation's wall seconds (its report's ``seconds``)."""
    start, cpu = time.perf_counter(), time.process_time()
    report = vmpin.check(robot, formulations, samples=samples, refine=refine)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return wall, cpu, {f: row.seconds for f, row in report.formulations.items()}


def measure(name: str, which: str, repeat: int) -> dict:
    """One row: the per-sample marginal (``refine=False``), the descents' fixed cost and the marginal
    with descents on, for ``which`` ("all" or one formulation) on model ``name``."""
    robot = vmpin.load(name)
    formulations = None if which == "all" else [which]
    for refine in (False, True):
        vmpin.check(robot, formulations, samples=8, refine=refine)   # warm: kernels loaded, caches built
    runs = {(n, refine): [] for n in (LOW, HIGH) for refine in (False, True)}
    crba = []
    for _ in range(repeat):
        for n in (LOW, HIGH):
            crba.append(_crba_seconds(robot))
            for refine in (False, True):
                runs[n, refine].append(_check_seconds(robot, formulations, n, refine))
    row = {"model": name, "formulations": which, "nv": robot.nv, "low_samples": LOW, "high_samples": HIGH}
    for clock, i, suffix in (("wall", 0, ""), ("cpu", 1, "_cpu")):
        best = {key: min(t[i] for t in times) for key, times in runs.items()}
        c = min(t[i] for t in crba)
        per_sample = (best[HIGH, False] - best[LOW, False]) / (HIGH - LOW)
        search = (best[HIGH, True] - best[LOW, True]) / (HIGH - LOW)
        descents = [float(np.median([a[i] - b[i] for a, b in zip(runs[n, True], runs[n, False])])) for n in (LOW, HIGH)]
        row.update({f"check_low_s{suffix}": best[LOW, False], f"check_high_s{suffix}": best[HIGH, False],
                    f"per_sample_s{suffix}": per_sample, f"crba_s{suffix}": c,
                    f"per_sample_over_crba{suffix}": per_sample / c,
                    f"descents_s{suffix}": descents, f"descents_over_crba{suffix}": [d / c for d in descents],
                    f"search_per_sample_over_crba{suffix}": search / c})
    # each formulation's own marginal (its report's wall seconds, the best of the runs at each count):
    # where the work per sample goes among the six
    own = {f: (min(t[2][f] for t in runs[HIGH, False]) - min(t[2][f] for t in runs[LOW, False])) / (HIGH - LOW)
           for f in runs[LOW, False][0][2]}
    row["per_formulation_over_crba"] = {f: x / min(t[0] for t in crba) for f, x in own.items()}
    row["target"] = TARGETS.get(name, {}).get(which)
    return row


def arguments(doc: str, out: Path) -> argparse.Namespace:
    """``--repeat``, ``--out`` (default ``out``), ``--models`` (default :data:`MODELS`): this script's
    and ``check_floor.py``'s."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--out", type=Path, default=out)
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    return parser.parse_args()


def main() -> None:
    args = arguments(__doc__, RESULTS)
    rows = []
    load0 = os.getloadavg()
    for name in args.models:
        for which in ("all", "body"):
            row = measure(name, which, args.repeat)
            rows.append(row)
            print(f"{name:22s} {which:5s} nv {row['nv']:3d}  per sample {row['per_sample_s_cpu'] * 1e6:8.1f} us cpu  "
                  f"crba {row['crba_s_cpu'] * 1e6:6.2f} us  ratio {row['per_sample_over_crba_cpu']:7.1f}x cpu "
                  f"({row['per_sample_over_crba']:.1f}x wall; target <= {row['target']}x); descents "
                  f"{row['descents_s_cpu'][0]:.3f} / {row['descents_s_cpu'][1]:.3f} s cpu at {LOW} / {HIGH} samples "
                  f"({row['descents_over_crba_cpu'][1]:.0f} crba); with descents differenced "
                  f"{row['search_per_sample_over_crba_cpu']:.1f}x", flush=True)
            if which == "all":
                print("    per formulation (wall): " + ", ".join(
                    f"{f} {x:.1f}x" for f, x in row["per_formulation_over_crba"].items()), flush=True)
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
