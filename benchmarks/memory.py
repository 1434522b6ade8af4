"""Peak memory of vmpin beside Pinocchio's own ``pin.Data``, programmatic chains and trees nv 12 to 240.

    python benchmarks/memory.py                        # writes benchmarks/results/memory.json
    python benchmarks/memory.py --sizes 12 48 --before /path/to/an/older/src   # also an older vmpin

Each figure comes from a fresh process (peak RSS is per process): it builds the model
(``vmpin.bench.robot_set``), resets the kernel's peak-RSS counter (``/proc/self/clear_refs``)
and starts ``tracemalloc``, then does one thing and reports the peak RSS above the RSS it
started from (``VmHWM - VmRSS``, everything: Pinocchio's C++, numpy, numba) and tracemalloc's
peak (Python and numpy allocations only):

- ``pinocchio``: ``model.createData()``, the reference (its size is cubic in nv: Pinocchio
  allocates nv^3 tensors);
- ``load``: building the robot itself (``vmpin.bench.robot_set``: the model, the robot, its
  environment), counted from before it is built;
- ``vmpin``: every formulation's M, C and Mdot at two states and the extremes of M over ten
  (``search.spectrum.sample_extremes``), what ``vmpin check`` evaluates;
- ``check``: ``vmpin.check`` of the body formulation (20 samples, no line searches).

``--before SRC`` runs the ``vmpin`` step again with another source tree first on the path
(e.g. the version with a probe model), into ``"before"``, for nv 12 to 48 (that version's
memory grows like (nv + 3 n_links)^3). Every child runs under an 8 GB address-space limit:
a step that needs more fails (its row says so) instead of exhausting a shared machine.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"
SIZES = (12, 24, 48, 96, 144, 192, 240)
#: sizes measured with ``--before`` (the probe-model version needs ~1.3 GB at nv 48 and grows cubically)
BEFORE_SIZES = (12, 24, 48)
#: address-space limit of every child (bytes): an allocation beyond fails in the child, the machine is spared
LIMIT = 8 * 2 ** 30
STEPS = ("pinocchio", "load", "vmpin", "check")


def _status(field: str) -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) / 1024.0                 # MB
    raise RuntimeError(f"no {field} in /proc/self/status")


def _models():
    """``vmpin.bench.robot_set`` of this tree, bound to whichever vmpin is imported (an older one
    with ``--before`` has no such module)."""
    import importlib.util

    import vmpin.bench

    path = Path(__file__).resolve().parent.parent / "src" / "vmpin" / "bench" / "robot_set.py"
    spec = importlib.util.spec_from_file_location("vmpin.bench.robot_set", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _run(robot, step: str):
    import numpy as np

    import vmpin

    if step == "pinocchio":
        return robot.model.createData()
    if step == "check":
        return vmpin.check(robot, ["body"], samples=20, seed=0, refine=False)
    try:
        from vmpin.search.spectrum import sample_extremes
    except ImportError:                                            # an older vmpin
        from vmpin.checks.boundedness import sample_extremes
    rng = np.random.default_rng(0)
    kept = []
    for name in robot.formulations():
        f = robot.formulation(name)
        for _ in range(2):
            q, v = f.random_state(rng)
            kept += [f.inertia(q), f.coriolis(q, v), f.inertia_dot(q, v)]
        sample_extremes(f, [f.random_state(rng)[0] for _ in range(10)])
    return kept


def child(kind: str, nv: int, step: str) -> dict:
    """One measurement in this process (see the module docstring): the same step is run first
    on a small robot, so that loading numba's compiled functions is not counted."""
    import tracemalloc

    models = _models()

    def build():
        return models.chain(nv) if kind == "chain" else models.tree((nv - 6) // 6)

    _run(models.chain(8), "vmpin" if step == "load" else step)
    robot = None if step == "load" else build()
    Path("/proc/self/clear_refs").write_text("5")                 # VmHWM := VmRSS
    start = _status("VmRSS")
    tracemalloc.start()
    kept = build() if step == "load" else _run(robot, step)
    traced = tracemalloc.get_traced_memory()[1] / 2 ** 20
    peak = _status("VmHWM")
    del kept
    return {"peak_rss_mb": round(peak - start, 1), "tracemalloc_peak_mb": round(traced, 1)}


def measure(kind: str, nv: int, step: str, src: Path | None, cache: str) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": cache, "PYTHONDONTWRITEBYTECODE": "1"}
    if src is not None:
        env["PYTHONPATH"] = str(src) + os.pathsep + env.get("PYTHONPATH", "")
    import resource

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (LIMIT, LIMIT))

    out = subprocess.run([sys.executable, __file__, "--child", kind, str(nv), step], capture_output=True, text=True,
                         env=env, timeout=3600, preexec_fn=limit)
    if out.returncode != 0:
        lines = out.stderr.strip().splitlines()
        return {"error": lines[-1][:300] if lines else f"exit {out.returncode}"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="*", default=list(SIZES))
    parser.add_argument("--before", type=Path, default=None, help="another source tree (its src/) for 'before'")
    parser.add_argument("--out", type=Path, default=RESULTS / "memory.json")
    parser.add_argument("--child", nargs=3, metavar=("KIND", "NV", "STEP"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        kind, nv, step = args.child
        print(json.dumps(child(kind, int(nv), step)))
        return 0
    from vmpin import bench

    doc = {"machine": bench.machine(), "command": "python benchmarks/memory.py " + " ".join(argv or sys.argv[1:]),
           "steps": {"pinocchio": "model.createData()", "load": "building the robot (vmpin.bench.robot_set)", "vmpin": "every formulation's M, C, Mdot at 2 states and "
                     "sample_extremes over 10", "check": "vmpin.check(robot, ['body'], samples=20, refine=False)"},
           "rows": []}
    with tempfile.TemporaryDirectory() as cache:
        for kind in ("chain", "tree"):
            for nv in args.sizes:
                if kind == "tree" and ((nv - 6) % 6 or nv < 12):
                    continue
                row = {"kind": kind, "nv": nv}
                for step in STEPS:
                    row[step] = measure(kind, nv, step, None, cache)
                if args.before is not None and nv in BEFORE_SIZES:
                    row["before"] = measure(kind, nv, "vmpin", args.before, cache)
                print(json.dumps(row), file=sys.stderr, flush=True)
                doc["rows"].append(row)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
