"""Wall time of the main job: ``vmpin.check`` on falcon_bravo7_no_ee with default samples.

    python benchmarks/check_time.py            # writes benchmarks/results/check_time.json

Each run is a fresh process (``python -m vmpin check``), so import and model
loading count, as they do for a user. Reported, never asserted.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "check_time.json"


def main(repeat: int = 5) -> None:
    runs = {}
    for route, env in (("numba", {}), ("numpy", {"VMPIN_NO_NUMBA": "1"})):
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            out = subprocess.run([sys.executable, "-m", "vmpin", "check", "falcon_bravo7_no_ee"],
                                 capture_output=True, text=True, env={**os.environ, **env})
            times.append(time.perf_counter() - start)
            if out.returncode != 0:
                raise SystemExit(f"vmpin check failed ({out.returncode}): {out.stderr.strip()}")
        runs[route] = {"median_s": statistics.median(times), "min_s": min(times), "max_s": max(times)}
    doc = {"command": "python -m vmpin check falcon_bravo7_no_ee", "repeat": repeat,
           "machine": {"cores": os.cpu_count(), "python": platform.python_version(),
                       "load_average": os.getloadavg()}, "routes": runs}
    RESULTS.write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
