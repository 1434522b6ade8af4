"""Cost of M and C with the fluid's added mass against without, one interleaved run.

    python benchmarks/hydro_cost.py        # writes benchmarks/results/hydro_cost.{json,md}

For each underwater model and formulation, ``inertia(q)`` + ``coriolis(q, v)`` is timed on the
same seeded states for the robot loaded with its hydrodynamics ("wet") and without ("dry"),
the two calls alternating state by state (the order swapped every pass), so both see the same
machine load; the ratio is wet / dry of the medians. ``damping`` and ``restoring`` are timed
beside Pinocchio's ``computeGeneralizedGravity`` of the same model. Reported, never asserted.
"""

from __future__ import annotations

import gc
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import vmpin
from vmpin.kernels import ENABLED as NUMBA

RESULTS = Path(__file__).resolve().parent / "results"
MODELS = ("uvms_rov_arm6", "bluerov2_heavy_arm4")
FORMULATIONS = ("body", "pinocchio", "euler-zyx", "mixed")
STATES, PASSES = 8, 300


def interleaved(calls: dict[str, object], states, passes: int) -> dict[str, np.ndarray]:
    """Per-call ns of each callable on each state, the callables alternating, order swapped each pass."""
    names = list(calls)
    for q, v in states:                        # warm-up
        for name in names:
            calls[name](q, v)
    out = {name: [] for name in names}
    clock = time.perf_counter_ns
    gc.disable()
    try:
        for k in range(passes):
            for q, v in states:
                for name in (names if k % 2 == 0 else names[::-1]):
                    t0 = clock()
                    calls[name](q, v)
                    out[name].append(clock() - t0)
    finally:
        gc.enable()
    return {name: np.asarray(ns, dtype=float) for name, ns in out.items()}


def stats(ns: np.ndarray) -> dict[str, float]:
    p10, med, p90 = np.percentile(ns, [10, 50, 90]) / 1e3
    return {"median_us": round(float(med), 2), "p10_us": round(float(p10), 2), "p90_us": round(float(p90), 2)}


def main(passes: int = PASSES) -> dict:
    rows = []
    load_start = os.getloadavg()
    for name in MODELS:
        wet, dry = vmpin.load(name), vmpin.load(name, hydrodynamics=False)
        for fname in FORMULATIONS:
            fw, fd = wet.formulation(fname), dry.formulation(fname)
            rng = np.random.default_rng(0)
            states = [fw.random_state(rng) for _ in range(STATES)]
            ns = interleaved({"wet": lambda q, v: (fw.inertia(q), fw.coriolis(q, v)),
                              "dry": lambda q, v: (fd.inertia(q), fd.coriolis(q, v))}, states, passes)
            w, d = stats(ns["wet"]), stats(ns["dry"])
            rows.append({"model": name, "nv": wet.nv, "formulation": fname, "quantity": "M+C", "wet": w, "dry": d,
                         "ratio": round(w["median_us"] / d["median_us"], 2)})
        f, model = wet.formulation("body"), wet.model
        data = model.createData()
        rng = np.random.default_rng(0)
        states = [f.random_state(rng) for _ in range(STATES)]
        ns = interleaved({"restoring": lambda q, v: f.restoring(q), "damping": lambda q, v: f.damping(q, v),
                          "pin gravity": lambda q, v: pin.computeGeneralizedGravity(model, data, q)}, states, passes)
        base = stats(ns["pin gravity"])
        for quantity in ("restoring", "damping"):
            s = stats(ns[quantity])
            rows.append({"model": name, "nv": wet.nv, "formulation": "body", "quantity": quantity, "wet": s,
                         "dry": None, "pin_gravity": base, "ratio_to_pin_gravity": round(s["median_us"] / base["median_us"], 2)})
    doc = {"script": "benchmarks/hydro_cost.py", "states": STATES, "passes": passes, "rows": rows,
           "machine": {"cores": os.cpu_count(), "python": platform.python_version(), "pin": pin.__version__,
                       "numpy": np.__version__, "route": "numba" if NUMBA else "numpy",
                       "load_average": [load_start, os.getloadavg()]}}
    RESULTS.mkdir(exist_ok=True)
    suffix = "" if NUMBA else "_numpy"
    (RESULTS / f"hydro_cost{suffix}.json").write_text(json.dumps(doc, indent=1) + "\n")
    (RESULTS / f"hydro_cost{suffix}.md").write_text(table(doc))
    print(table(doc))
    return doc


def table(doc: dict) -> str:
    lines = [f"Median microseconds per call ({doc['machine']['route']} route, {doc['states']} seeded states x "
             f"{doc['passes']} interleaved passes; p10-p90 in brackets).", "",
             "| model | nv | formulation | M+C wet | M+C dry | wet / dry |", "| --- | ---: | --- | ---: | ---: | ---: |"]
    for r in doc["rows"]:
        if r["quantity"] == "M+C":
            w, d = r["wet"], r["dry"]
            lines.append(f"| {r['model']} | {r['nv']} | {r['formulation']} | {w['median_us']} [{w['p10_us']}-{w['p90_us']}] "
                         f"| {d['median_us']} [{d['p10_us']}-{d['p90_us']}] | x{r['ratio']} |")
    lines += ["", "| model | quantity (body) | median | pin.computeGeneralizedGravity | ratio |", "| --- | --- | ---: | ---: | ---: |"]
    for r in doc["rows"]:
        if r["quantity"] != "M+C":
            lines.append(f"| {r['model']} | {r['quantity']} | {r['wet']['median_us']} | {r['pin_gravity']['median_us']} "
                         f"| x{r['ratio_to_pin_gravity']} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else PASSES)
