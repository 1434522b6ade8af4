"""What a fresh process pays before the first M and C: importing vmpin, and the first calls
that load (or, with a cold cache, compile) numba's functions.

    python benchmarks/startup.py              # writes benchmarks/results/startup.json
    python benchmarks/startup.py --repeat 3

Every figure is a fresh ``python`` process. ``import``: ``import vmpin`` alone (numba route
and ``VMPIN_NO_NUMBA=1``), beside ``import numpy, pinocchio``. ``first call``: load
falcon_bravo7_no_ee, then building every formulation (the entry points compiled for fixed
types load, or compile, when the first one is built) and its first ``inertia`` and ``coriolis``,
and the extremes of a stack (``search.spectrum``), timed one by one, then the same again (the second
calls are the warm figure); with a cold cache (an empty ``NUMBA_CACHE_DIR``: numba compiles)
and a warm one (the same directory again: numba loads what it wrote). Medians over
``--repeat`` processes.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "startup.json"
MODEL = "falcon_bravo7_no_ee"


def child() -> dict:
    t0 = time.perf_counter()
    import numpy as np

    import vmpin
    from vmpin.search.spectrum import sample_extremes

    out = {"import_s": time.perf_counter() - t0}
    t1 = time.perf_counter()
    robot = vmpin.load(MODEL)
    out["load_s"] = time.perf_counter() - t1
    rng = np.random.default_rng(0)
    first = {}
    for attempt in ("first", "second"):
        times = {}
        for name in robot.formulations():
            t = time.perf_counter()
            f = robot.formulation(name)      # built here: the compiled entry points load (or compile) then
            q, v = f.random_state(rng)
            f.inertia(q)
            f.coriolis(q, v)
            times[name] = time.perf_counter() - t
        f = robot.formulation("body")
        qs = [f.random_state(rng)[0] for _ in range(4)]
        t = time.perf_counter()
        sample_extremes(f, qs)
        times["sample_extremes"] = time.perf_counter() - t
        first[attempt] = times
    out["calls_s"] = first
    out["total_first_calls_s"] = sum(first["first"].values())
    return out


def run(env: dict[str, str], code: list[str]) -> dict:
    proc = subprocess.run([sys.executable, *code], capture_output=True, text=True, env={**os.environ, **env},
                          timeout=1800)
    if proc.returncode != 0:
        raise SystemExit(proc.stderr.strip()[-500:])
    return json.loads(proc.stdout.strip().splitlines()[-1])


def timed_import(env: dict[str, str], statement: str) -> float:
    code = f"import time; t = time.perf_counter(); {statement}; import json; print(json.dumps(time.perf_counter() - t))"
    return run(env, ["-c", code])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        print(json.dumps(child()))
        return 0
    med = statistics.median
    doc = {"command": "python benchmarks/startup.py " + " ".join(argv or sys.argv[1:]), "repeat": args.repeat,
           "model": MODEL, "load_average": [round(x, 2) for x in os.getloadavg()]}
    with tempfile.TemporaryDirectory() as warm:
        base = {"NUMBA_CACHE_DIR": warm}
        run(base, [__file__, "--child"])                                   # fills the warm cache
        doc["import_s"] = {
            "numpy + pinocchio": round(med(timed_import(base, "import numpy, pinocchio") for _ in range(args.repeat)), 3),
            "vmpin (numba route)": round(med(timed_import(base, "import vmpin") for _ in range(args.repeat)), 3),
            "vmpin (numpy route)": round(med(timed_import({**base, "VMPIN_NO_NUMBA": "1"}, "import vmpin")
                                             for _ in range(args.repeat)), 3),
            "numba": round(med(timed_import(base, "import numba") for _ in range(args.repeat)), 3)}
        warm_runs = [run(base, [__file__, "--child"]) for _ in range(args.repeat)]
    cold_runs = []
    for _ in range(max(1, min(args.repeat, 2))):                          # compiling is slow: fewer runs
        with tempfile.TemporaryDirectory() as cold:
            cold_runs.append(run({"NUMBA_CACHE_DIR": cold}, [__file__, "--child"]))
    numpy_runs = [run({"VMPIN_NO_NUMBA": "1"}, [__file__, "--child"]) for _ in range(args.repeat)]
    for label, runs in (("warm cache", warm_runs), ("cold cache", cold_runs), ("numpy route", numpy_runs)):
        doc[label] = {"import_s": round(med(r["import_s"] for r in runs), 3),
                      "load_s": round(med(r["load_s"] for r in runs), 3),
                      "first_calls_s": round(med(r["total_first_calls_s"] for r in runs), 3),
                      "first_calls_by_formulation_s": {k: round(med(r["calls_s"]["first"][k] for r in runs), 4)
                                                       for k in runs[0]["calls_s"]["first"]},
                      "second_calls_by_formulation_s": {k: round(med(r["calls_s"]["second"][k] for r in runs), 6)
                                                        for k in runs[0]["calls_s"]["second"]}}
    doc["load_average_end"] = [round(x, 2) for x in os.getloadavg()]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
