"""Wall time of the main job: ``vmpin check MODEL`` with the default sample count.

    python benchmarks/check_time.py                    # writes benchmarks/results/check_time.json
    python benchmarks/check_time.py --repeat 3 --out /tmp/check_time.json
    python benchmarks/check_time.py --before /path/to/older/src   # also an older vmpin, interleaved

Each run is a fresh process (``python -m vmpin check``), so import, model loading and
(with numba) loading the compiled functions from numba's disk cache count, as they do
for a user. Both routes: numba (the default) and numpy (``VMPIN_NO_NUMBA=1``). The
default sample count is ``vmpin.checks.DEFAULT_SAMPLES`` at the commit measured (it is
recorded). With ``--before SRC`` every run of this tree alternates with one of the tree at
``SRC`` (first on ``PYTHONPATH``, its own numba cache): a change of load reaches both alike.
Reported, never asserted.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "check_time.json"
SRC = Path(__file__).resolve().parent.parent / "src"
MODELS = ("falcon_bravo7_no_ee", "talos")


def _run(model: str, env: dict[str, str]) -> float:
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "vmpin", "check", model], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": str(SRC), **env})
    elapsed = time.perf_counter() - start
    if out.returncode != 0:
        raise SystemExit(f"vmpin check {model} failed ({out.returncode}): {out.stderr.strip()[-400:]}")
    return elapsed


def _default_samples(env: dict[str, str]) -> int | None:
    """The default sample count of the tree on ``env``'s ``PYTHONPATH`` (None where it has none)."""
    probe = ("try:\n from vmpin.checks import DEFAULT_SAMPLES\nexcept ImportError:\n"
             " from vmpin.check import DEFAULT_SAMPLES\nprint(DEFAULT_SAMPLES)")    # vmpin.check, before the checks package
    out = subprocess.run([sys.executable, "-c", probe],
                         capture_output=True, text=True, env={**os.environ, **env})
    return int(out.stdout) if out.returncode == 0 and out.stdout.strip().isdigit() else None


def _summary(times: list[float]) -> dict[str, float]:
    return {"median_s": round(statistics.median(times), 3), "min_s": round(min(times), 3),
            "max_s": round(max(times), 3)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="fresh processes per model and route")
    parser.add_argument("--models", nargs="*", default=list(MODELS))
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--before", type=Path, default=None, help="an older source tree, timed interleaved")
    parser.add_argument("--before-label", default=None, help="what --before is (a commit), for the README line")
    args = parser.parse_args(argv)
    from vmpin.checks import DEFAULT_SAMPLES

    load_start = os.getloadavg()
    runs: dict[str, dict[str, dict[str, float]]] = {}
    before: dict[str, dict[str, dict[str, float]]] = {}
    cache = tempfile.mkdtemp(prefix="vmpin-before-numba-")
    old = None if args.before is None else {"PYTHONPATH": str(args.before), "NUMBA_CACHE_DIR": cache,
                                            "PYTHONDONTWRITEBYTECODE": "1"}
    for model in args.models:
        runs[model], before[model] = {}, {}
        for route, env in (("numba", {}), ("numpy", {"VMPIN_NO_NUMBA": "1"})):
            _run(model, env)                              # warms the OS file cache and numba's disk cache
            if old is not None:
                _run(model, {**env, **old})
            times, times_before = [], []
            for _ in range(args.repeat):
                times.append(_run(model, env))
                if old is not None:
                    times_before.append(_run(model, {**env, **old}))
            runs[model][route] = _summary(times)
            if old is not None:
                before[model][route] = _summary(times_before)
            print(f"{model} {route}: {runs[model][route]}" + (f", before {before[model][route]}" if old else ""),
                  file=sys.stderr, flush=True)
    doc = {"command": "python -m vmpin check MODEL", "default_samples": DEFAULT_SAMPLES, "repeat": args.repeat,
           "machine": {"cores": os.cpu_count(), "python": platform.python_version(),
                       "load_average": [round(x, 2) for x in load_start],
                       "load_average_end": [round(x, 2) for x in os.getloadavg()]},
           "models": runs}
    if old is not None:
        doc["before"] = {"src": str(args.before), "label": args.before_label or args.before.name,
                         "default_samples": _default_samples(old), "models": before}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
