"""Where a sample of ``vmpin.check`` goes: the computing calls against the rest, as ratios to ``pin.crba``.

    python benchmarks/check_floor.py                        # writes benchmarks/results/check_floor.json
    python benchmarks/check_floor.py --models talos --repeat 3 --out /tmp/check_floor.json

Each call that computes a quantity of the check's states is timed (the process's CPU time) while
``vmpin.check(robot, samples=n, refine=False)`` runs, at ``LOW`` and ``HIGH`` samples as
``check_cost.py`` does, and the marginal per sample of each is its time at ``HIGH`` less at ``LOW``
over ``HIGH - LOW`` (the best of ``--repeat`` runs at each count), over ``pin.crba`` timed in the
same process. The calls (each group computes something the verdicts read, once per formulation
and state, or once for the formulations that share it):

- ``link sums``: the compiled link sums (``LinkKinematics.inertia_batch``, ``sums_batch``,
  ``inertia_difference_batch``): M, C, M at ``q +- h qdot`` (the skew check's central difference);
- ``pin.crba``, ``pin.computeCoriolisMatrix``: the pinocchio formulation's own M (at q and q +- h qdot)
  and C (``PinocchioFormulation.inertia_stack``, ``coriolis_stack``);
- ``pin.rnea``: the consistency check's reference torques (``StateStack._reference_torques``);
- ``eigen extremes``: sigma_min, sigma_max and the Jacobi-scaled lambda_min of every M
  (``kernels/spectrum.stack_extremes_keeping``, ``scaled_minima``);
- ``residual rows``: the row sums of the skew and consistency residuals (``kernels/residuals``).

``rest`` is the check's marginal less their sum: sampling, the maps to Pinocchio's coordinates,
the moved configurations, numpy's stacking and reductions, Python. Reported, never asserted.
The timers wrap Python-level calls that each take a whole stack (a few hundred calls a check), so
what they add is far below the figures' spread on this machine.
"""

from __future__ import annotations

import json
import os
import platform
import time
from collections import defaultdict
from pathlib import Path

import vmpin
from vmpin.formulations.pinocchio_native import PinocchioFormulation
from vmpin.kernels import ENABLED
from vmpin.linksums.engine import LinkKinematics
from vmpin.search.state_stack import StateStack

from check_cost import HIGH, LOW, _crba_seconds, arguments      # the same sample counts and options (run from benchmarks/)

RESULTS = Path(__file__).resolve().parent / "results" / "check_floor.json"


def _timed(group: str, function, clock: dict[str, float]):
    """``function`` whose CPU time is added to ``clock[group]``."""
    def timed(*args, **kwargs):
        start = time.process_time()
        try:
            return function(*args, **kwargs)
        finally:
            clock[group] += time.process_time() - start
    timed.__wrapped__ = function
    return timed


def instrument(clock: dict[str, float]) -> list[tuple[object, str, object]]:
    """Wrap the computing calls (module docstring); the originals, to restore."""
    targets = [(LinkKinematics, name, "link sums") for name in ("inertia_batch", "sums_batch", "inertia_difference_batch")]
    targets += [(PinocchioFormulation, "inertia_stack", "pin.crba"),
                (PinocchioFormulation, "coriolis_stack", "pin.computeCoriolisMatrix"),
                (StateStack, "_reference_torques", "pin.rnea")]
    if ENABLED:
        from vmpin.kernels import residuals, spectrum
        targets += [(spectrum, "stack_extremes_keeping", "eigen extremes"), (spectrum, "scaled_minima", "eigen extremes"),
                    (residuals, "skew_rows", "residual rows"), (residuals, "consistency_rows", "residual rows")]
    originals = []
    for owner, name, group in targets:
        original = owner.__dict__[name] if isinstance(owner, type) else getattr(owner, name)
        originals.append((owner, name, original))
        setattr(owner, name, _timed(group, original, clock))
    return originals


def restore(originals) -> None:
    for owner, name, original in originals:
        setattr(owner, name, original)


def measure(name: str, repeat: int) -> dict:
    """The marginal per sample of each group and of the whole check (all formulations), over crba."""
    robot = vmpin.load(name)
    vmpin.check(robot, samples=8, refine=False)          # warm: kernels loaded
    runs: dict[int, list[dict[str, float]]] = {LOW: [], HIGH: []}
    crba = []
    for _ in range(repeat):
        for n in (LOW, HIGH):
            crba.append(_crba_seconds(robot)[1])        # CPU time
            clock: dict[str, float] = defaultdict(float)
            originals = instrument(clock)
            try:
                start = time.process_time()
                vmpin.check(robot, samples=n, refine=False)
                clock["whole check"] = time.process_time() - start
            finally:
                restore(originals)
            runs[n].append(dict(clock))
    c = min(crba)
    groups = sorted({g for run in runs[LOW] + runs[HIGH] for g in run})
    best = {n: {g: min(run.get(g, 0.0) for run in runs[n]) for g in groups} for n in (LOW, HIGH)}
    per_sample = {g: (best[HIGH][g] - best[LOW][g]) / (HIGH - LOW) / c for g in groups}
    computing = sum(x for g, x in per_sample.items() if g != "whole check")
    return {"model": name, "nv": robot.nv, "crba_s_cpu": c, "low_samples": LOW, "high_samples": HIGH,
            "per_sample_over_crba": per_sample, "computing_over_crba": computing,
            "rest_over_crba": per_sample["whole check"] - computing}


def main() -> None:
    args = arguments(__doc__, RESULTS)
    load0 = os.getloadavg()
    rows = []
    for name in args.models:
        row = measure(name, args.repeat)
        rows.append(row)
        print(f"{name:22s} nv {row['nv']:3d}  whole check {row['per_sample_over_crba']['whole check']:6.1f}x crba a sample: "
              f"computing {row['computing_over_crba']:.1f}x, rest {row['rest_over_crba']:.1f}x", flush=True)
        for group, x in sorted(row["per_sample_over_crba"].items(), key=lambda kv: -kv[1]):
            if group != "whole check":
                print(f"    {group:28s} {x:6.1f}x", flush=True)
    out = {"command": f"python benchmarks/check_floor.py --repeat {args.repeat}",
           "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "machine": platform.processor() or platform.machine(), "cores": os.cpu_count(),
           "load_average_start": load0, "load_average_end": os.getloadavg(),
           "numba": os.environ.get("VMPIN_NO_NUMBA") != "1", "rows": rows}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
