"""Wall time of the main job: ``vmpin check MODEL`` with default samples, per model and route.

    python benchmarks/check_time.py                         # falcon_bravo7_no_ee and talos, 5 runs each
    python benchmarks/check_time.py --repeat 3 iris talos   # other models
    python benchmarks/check_time.py --no-write ...          # print only

Each run is a fresh process (``python -m vmpin check``), so import and model loading count,
as they do for a user. Writes benchmarks/results/check_time.json. Reported, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "check_time.json"
MODELS = ("falcon_bravo7_no_ee", "talos")


def time_model(model: str, repeat: int) -> dict[str, dict[str, float]]:
    routes = {}
    for route, env in (("numba", {}), ("numpy", {"VMPIN_NO_NUMBA": "1"})):
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            out = subprocess.run([sys.executable, "-m", "vmpin", "check", model],
                                 capture_output=True, text=True, env={**os.environ, **env})
            times.append(time.perf_counter() - start)
            if out.returncode != 0:
                raise SystemExit(f"vmpin check {model} failed ({out.returncode}): {out.stderr.strip()}")
        routes[route] = {"median_s": statistics.median(times), "min_s": min(times), "max_s": max(times)}
    return routes


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", default=list(MODELS))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--no-write", action="store_true")
    args = parser.parse_args(argv)
    start_load = os.getloadavg()
    doc = {"command": "python -m vmpin check MODEL", "repeat": args.repeat,
           "models": {model: time_model(model, args.repeat) for model in args.models},
           "machine": {"cores": os.cpu_count(), "python": platform.python_version(),
                       "load_average_start": start_load, "load_average_end": os.getloadavg()}}
    if not args.no_write:
        RESULTS.write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
