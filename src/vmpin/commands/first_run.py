"""The first command after an install compiles every command's kernels, once, and says so.

numba compiles a kernel the first time it is called with a given kind of arguments and keeps the
machine code in its disk cache (``vmpin/kernels``). Left to themselves, the commands would each
compile their own on first use (a first ``vmpin check`` compiles the link sums and the spectrum,
a first ``vmpin bench`` every formulation's variants, a first ``vmpin view --momenta`` the link
kinematics), so every first command of another kind would wait again. Instead the first command
of any kind that computes (``check``, ``certify``, ``bench``, ``view``, ``simulate``) runs
:func:`compile_kernels`: a small workload on two bundled robots (a dry aerial arm and an ROV with
an arm in water) through the same public calls the commands make, so the same signatures get
compiled, with a progress line on stderr. A stamp beside numba's cache (the sources' digests that
``vmpin.kernels``, ``vmpin.linksums`` and ``vmpin.simulation.compiled_stepping`` stamp their caches
with) records that it ran: an edit of
a kernel empties those caches and the stamp no longer matches, so the next command compiles again.

Nothing happens on the numpy route (``VMPIN_NO_NUMBA=1``) or when the cache folder cannot be
written (numba then caches elsewhere and compiles lazily, as before).
"""

from __future__ import annotations

import sys
import time
import warnings
from pathlib import Path

STAMP = "vmpin-first-run.txt"
#: The commands whose first run compiles the kernels (``models`` computes nothing).
COMPUTING = ("check", "certify", "bench", "view", "simulate")


def _cache_folders() -> list[Path]:
    """The folders of numba's caches, each stamped by its package when imported (``vmpin.kernels``,
    ``vmpin.linksums``, the compiled stepping loop of ``vmpin.simulation``)."""
    from .. import kernels, linksums
    from ..simulation import compiled_stepping

    return [Path(module.__file__).resolve().parent / "__pycache__" for module in (kernels, linksums, compiled_stepping)]


def _fingerprint() -> str | None:
    """The stamps of the kernels' caches (None when a cache has none yet: it was never stamped)."""
    from .. import kernels

    parts = []
    for folder in _cache_folders():
        stamp = folder / kernels._STAMP
        if not stamp.is_file():
            return None
        parts.append(stamp.read_text().strip())
    return f"python {sys.version_info[0]}.{sys.version_info[1]} " + " ".join(parts)


def compiled() -> bool:
    """Whether :func:`compile_kernels` ran since the kernels' caches were last emptied."""
    fingerprint = _fingerprint()
    stamp = _cache_folders()[0] / STAMP
    return fingerprint is not None and stamp.is_file() and stamp.read_text() == fingerprint


def compile_kernels() -> None:
    """Run every command's compiled calls once on two small bundled robots (module docstring)."""
    import numpy as np

    from .. import check, load, simulate
    from ..search.spectrum import sample_extremes

    rng = np.random.default_rng(0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in ("aerial_arm3", "bluerov2_heavy_arm4"):
            robot = load(name)
            for fname in robot.formulations():
                f = robot.formulation(fname)
                q, v = f.random_state(rng)
                qs = np.array([f.random_state(rng)[0] for _ in range(3)])
                vs = rng.normal(size=(3, f.nv))
                f.inertia(q), f.coriolis(q, v), f.inertia_and_coriolis(q, v), f.inertia_dot(q, v), f.bias(q, v)
                f.inertia_stack(qs), f.coriolis_stack(qs, vs), f.inertia_dot_stack(qs, vs)
                sample_extremes(f, list(qs))
                if hasattr(f, "momenta"):
                    f.momenta(q, v)
            check(robot, samples=8)
            for fname in ("body", "euler-zyx"):
                f = robot.formulation(fname)
                q, v = f.random_state(rng)
                simulate(robot, fname, q, 0.1 * v, 0.004, 0.002)


def ensure_compiled(command: str) -> None:
    """Before ``command``: compile every command's kernels if this installation has not yet
    (:func:`compiled`), with a progress line on stderr; afterwards stamp the cache."""
    from .. import kernels

    if command not in COMPUTING or not kernels.ENABLED:
        return
    try:
        if compiled():                                 # (importing the kernels' packages stamps their caches)
            return
        folder = _cache_folders()[0]
        folder.mkdir(exist_ok=True)
        probe = folder / STAMP
        probe.touch()                                  # writable? else numba caches elsewhere: skip
    except OSError:
        return
    print("vmpin: compiling the kernels of every command, once for this installation (a few minutes; "
          "later commands load them from numba's cache) ...", file=sys.stderr, flush=True)
    start = time.perf_counter()
    compile_kernels()
    fingerprint = _fingerprint()
    if fingerprint is not None:
        probe.write_text(fingerprint)
    print(f"vmpin: kernels compiled in {time.perf_counter() - start:.0f} s", file=sys.stderr, flush=True)
