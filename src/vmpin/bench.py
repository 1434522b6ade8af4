"""Timing harness of ``vmpin bench`` and ``benchmarks/``.

Every formulation's ``inertia``, ``coriolis`` and both together are timed on the
same seeded physical states as the raw Pinocchio calls (``pin.crba``,
``pin.computeCoriolisMatrix``), and reported as per-call median, p10 and p90
microseconds and as a ratio to the matching Pinocchio figure of the same run
(machines differ; ratios travel better). ``bounded`` is the boundedness check's
cost per sampled configuration (``inertia`` plus ``boundedness.sample_extremes``, batched) against
``pin.crba`` alone. Peers (adam-robotics, iDynTree, MuJoCo; extra ``bench``) run on
the same URDF and states; one that is not installed is reported as missing.

Each sample is one call timed with ``time.perf_counter_ns`` with the garbage
collector off, after a warm-up pass; states cycle so no call sees the state of the
call before (formulations cache the last state, which only ``both`` may reuse).
"""

from __future__ import annotations

import gc
import math
import os
import platform
import subprocess
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from .checks.boundedness import sample_extremes
from .loading import load
from .robot import Robot

QUANTITIES = ("inertia", "coriolis", "both", "bounded")
#: Which Pinocchio figure each quantity is a ratio to.
BASELINE_OF = {"inertia": "crba", "coriolis": "coriolis", "both": "both", "bounded": "crba"}
#: p90 / p10 above this: the run was noisy (warned on stderr).
NOISY_SPREAD = 2.0
#: The issue's targets: (formulation, quantity, max ratio, models it names or None for all).
RATIO_TARGETS = (
    ("body", "both", 4.0, ("falcon_bravo7_no_ee", "talos")),
    ("euler-zyx", "both", 5.0, ("falcon_bravo7_no_ee", "talos")),
    ("body", "bounded", 3.0, None),
)
SCALING_TARGET = 2.2          #: exponent of body C time against nv
PEER_SPEEDUP_TARGET = 100.0   #: adam mass matrix time / body inertia time


@dataclass
class Result:
    """One timed figure (the JSON rows)."""

    formulation: str
    quantity: str
    median_us: float | None
    p10_us: float | None
    p90_us: float | None
    ratio_to_pinocchio: float | None
    samples: int = 0
    status: str = "ok"          #: ok | missing | error | n/a
    note: str = ""


@dataclass
class ModelBench:
    name: str
    nv: int
    results: list[Result] = field(default_factory=list)

    def get(self, formulation: str, quantity: str) -> Result | None:
        for r in self.results:
            if r.formulation == formulation and r.quantity == quantity:
                return r
        return None

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "nv": self.nv, "results": [asdict(r) for r in self.results]}


# --- timing -----------------------------------------------------------------------------
def time_calls(fn: Callable[[Any], object], args: Sequence[Any], repeat: int, *,
               budget_s: float = 2.0, min_samples: int = 10) -> np.ndarray:
    """Per-call nanoseconds of ``fn(a)`` cycling over ``args``, ``repeat`` passes (fewer if a
    pass would exceed ``budget_s`` after ``min_samples``), after one warm-up pass."""
    for a in args:
        fn(a)
    samples: list[int] = []
    clock = time.perf_counter_ns
    deadline = time.monotonic() + budget_s
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeat):
            for a in args:
                t0 = clock()
                fn(a)
                samples.append(clock() - t0)
            if len(samples) >= min_samples and time.monotonic() > deadline:
                break
    finally:
        if enabled:
            gc.enable()
    return np.asarray(samples, dtype=float)


def summarize(ns: np.ndarray) -> tuple[float, float, float]:
    """(median, p10, p90) in microseconds."""
    p10, med, p90 = np.percentile(ns, [10, 50, 90]) / 1e3
    return float(med), float(p10), float(p90)


def _result(formulation: str, quantity: str, ns: np.ndarray, base: float | None, note: str = "") -> Result:
    med, p10, p90 = summarize(ns)
    return Result(formulation, quantity, round(med, 3), round(p10, 3), round(p90, 3),
                  None if base is None else round(med / base, 3), int(ns.size), "ok", note)


def _absent(formulation: str, quantity: str, status: str, note: str) -> Result:
    return Result(formulation, quantity, None, None, None, None, 0, status, note)


# --- one model ------------------------------------------------------------------------------
def pinocchio_states(robot: Robot, count: int, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``count`` seeded Pinocchio states ``(q, v)``: the states every figure is measured on."""
    rng = np.random.default_rng(seed)
    return [robot.random_state(rng) for _ in range(count)]


def bench_model(source: str | Robot, *, repeat: int = 50, states: int = 8, seed: int = 0,
                formulations: Sequence[str] | None = None, peers: bool = True) -> ModelBench:
    """Time every formulation (and the peers) of one robot; see the module docstring."""
    robot = load(source)
    pstates = pinocchio_states(robot, states, seed)
    model, data = robot.model, robot.model.createData()
    out = ModelBench(robot.name, robot.nv)

    def crba(s):
        return pin.crba(model, data, s[0])

    def coriolis(s):
        return pin.computeCoriolisMatrix(model, data, s[0], s[1])

    def both(s):
        pin.crba(model, data, s[0])
        return pin.computeCoriolisMatrix(model, data, s[0], s[1])

    base: dict[str, float] = {}
    for label, fn in (("crba", crba), ("coriolis", coriolis), ("both", both)):
        ns = time_calls(fn, pstates, repeat)
        base[label] = summarize(ns)[0]
        quantity = {"crba": "inertia", "coriolis": "coriolis", "both": "both"}[label]
        out.results.append(_result("pin", quantity, ns, base[label],
                                   {"crba": "pin.crba", "coriolis": "pin.computeCoriolisMatrix",
                                    "both": "pin.crba + pin.computeCoriolisMatrix"}[label]))
    for name in formulations or robot.formulations():
        out.results.extend(_bench_formulation(robot, name, pstates, repeat, base))
    if peers:
        from . import bench_peers

        out.results.extend(bench_peers.bench_peers(robot, pstates, repeat, base))
    return out


def _bench_formulation(robot: Robot, name: str, pstates, repeat: int, base: dict[str, float]) -> list[Result]:
    try:
        f = robot.formulation(name)
        fstates = [f.from_pinocchio(q, v) for q, v in pstates]
    except Exception as exc:  # noqa: BLE001 - reported, not raised: one formulation must not stop the run
        return [_absent(name, qty, "error", f"{type(exc).__name__}: {exc}") for qty in QUANTITIES]

    calls = {
        "inertia": lambda s: f.inertia(s[0]),
        "coriolis": lambda s: f.coriolis(s[0], s[1]),
        "both": lambda s: (f.inertia(s[0]), f.coriolis(s[0], s[1])),
    }
    configurations = [q for q, _ in fstates]
    results = []
    for qty, fn in (*calls.items(), ("bounded", None)):
        try:
            if qty == "bounded":   # the check samples configurations in a batch: cost per configuration
                ns = time_calls(lambda _: sample_extremes(f, configurations), [None], repeat) / len(configurations)
            else:
                ns = time_calls(fn, fstates, repeat)
        except Exception as exc:  # noqa: BLE001
            results.append(_absent(name, qty, "error", f"{type(exc).__name__}: {exc}"))
            continue
        results.append(_result(name, qty, ns, base[BASELINE_OF[qty]]))
    return results


# --- many models: scaling, targets, machine ------------------------------------------------
def fit_exponent(nv: Sequence[float], us: Sequence[float]) -> tuple[float, float]:
    """Least squares ``log t = log a + b log nv``: returns ``(b, a)``."""
    x, y = np.log(np.asarray(nv, float)), np.log(np.asarray(us, float))
    b, log_a = np.polyfit(x, y, 1)
    return float(b), float(math.exp(log_a))


def scaling(models: Sequence[ModelBench], formulation: str = "body", quantity: str = "coriolis") -> dict[str, Any]:
    """The exponent of ``formulation``'s ``quantity`` time against nv (needs >= 2 distinct nv)."""
    pts = [(m.nv, r.median_us) for m in models
           if (r := m.get(formulation, quantity)) is not None and r.median_us]
    out: dict[str, Any] = {"formulation": formulation, "quantity": quantity,
                           "points": [{"nv": n, "median_us": t} for n, t in pts]}
    if len({n for n, _ in pts}) >= 2:
        b, a = fit_exponent(*zip(*pts))
        out.update(exponent=round(b, 3), prefactor_us=round(a, 4))
        base = [(m.nv, r.median_us) for m in models if (r := m.get("pin", quantity)) is not None and r.median_us]
        if len({n for n, _ in base}) >= 2:
            out["pinocchio_exponent"] = round(fit_exponent(*zip(*base))[0], 3)
    return out


def evaluate_targets(models: Sequence[ModelBench], scale: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """The issue's targets that apply to these models, each with value, limit and verdict."""
    rows: list[dict[str, Any]] = []
    for m in models:
        for formulation, quantity, limit, names in RATIO_TARGETS:
            if names is not None and m.name not in names:
                continue
            r = m.get(formulation, quantity)
            value = None if r is None else r.ratio_to_pinocchio
            rows.append({"target": f"{formulation} {quantity} <= {limit:g}x pinocchio", "model": m.name,
                         "value": value, "limit": limit, "met": value is not None and value <= limit})
        adam, body = m.get("adam", "inertia"), m.get("body", "inertia")
        if adam is not None and adam.median_us and body is not None and body.median_us:
            speedup = adam.median_us / body.median_us
            rows.append({"target": f"adam mass_matrix / body inertia >= {PEER_SPEEDUP_TARGET:g}",
                         "model": m.name, "value": round(speedup, 1), "limit": PEER_SPEEDUP_TARGET,
                         "met": speedup >= PEER_SPEEDUP_TARGET})
    if scale is not None and "exponent" in scale:
        rows.append({"target": f"body coriolis scaling exponent <= {SCALING_TARGET:g}", "model": "all",
                     "value": scale["exponent"], "limit": SCALING_TARGET, "met": scale["exponent"] <= SCALING_TARGET})
    return rows


def noisy(models: Sequence[ModelBench], spread: float = NOISY_SPREAD) -> list[str]:
    """``model formulation quantity (p90/p10)`` for every figure whose spread exceeds ``spread``."""
    out = []
    for m in models:
        for r in m.results:
            if r.p10_us and r.p90_us and r.p90_us / r.p10_us > spread:
                out.append(f"{m.name} {r.formulation} {r.quantity} (p90/p10 = {r.p90_us / r.p10_us:.1f})")
    return out


def machine() -> dict[str, Any]:
    """What the figures were measured on."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).resolve().parent,
                                capture_output=True, text=True, timeout=5).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        commit = "unknown"
    from . import __version__, kernels

    try:
        import numba
        numba_version = numba.__version__ if kernels.ENABLED else None
    except ImportError:
        numba_version = None
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "pin": pin.__version__,
            "numpy": np.__version__, "vmpin": __version__, "vmpin_commit": commit,
            "backend": kernels.backend(), "numba": numba_version,
            "load_average": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None}


def run(sources: Sequence[str | Robot], *, repeat: int = 50, states: int = 8, seed: int = 0,
        peers: bool = True, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Benchmark ``sources``; the JSON document of ``vmpin bench --json`` (and benchmarks/)."""
    robots = [load(s) for s in sources]          # bad names fail before any timing
    start = machine()
    models = []
    for robot in robots:
        if progress:
            progress(f"bench {robot.name} (nv {robot.nv})")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            models.append(bench_model(robot, repeat=repeat, states=states, seed=seed, peers=peers))
    scale = scaling(models)
    doc = {"machine": start, "settings": {"repeat": repeat, "states": states, "seed": seed},
           "models": [m.to_dict() for m in models], "scaling": scale,
           "targets": evaluate_targets(models, scale), "noisy": noisy(models)}
    doc["machine"]["load_average_end"] = machine()["load_average"]
    return doc


def models_from_dict(doc: dict[str, Any]) -> list[ModelBench]:
    """The models of a JSON document, as :class:`ModelBench` again."""
    return [ModelBench(m["name"], m["nv"], [Result(**r) for r in m["results"]]) for m in doc["models"]]


def plot(doc: dict[str, Any], path: str | os.PathLike) -> None:
    """Log-log time against nv: body C (with its fitted exponent), pin C, pin crba, body inertia+coriolis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    models = sorted(models_from_dict(doc), key=lambda m: m.nv)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    series = (("body", "coriolis", "o-", "body C (eq. 7)"), ("body", "both", "s-", "body M + C"),
              ("pin", "coriolis", "^--", "pin.computeCoriolisMatrix"), ("pin", "inertia", "v--", "pin.crba"),
              ("euler-zyx", "both", "d:", "euler-zyx M + C"))
    for formulation, quantity, style, label in series:
        pts = [(m.nv, r.median_us) for m in models if (r := m.get(formulation, quantity)) and r.median_us]
        if pts:
            ax.plot(*zip(*pts), style, label=label, ms=4)
    scale = doc.get("scaling") or {}
    if "exponent" in scale:
        nv = np.array([m.nv for m in models], float)
        ax.plot(nv, scale["prefactor_us"] * nv ** scale["exponent"], "k-", lw=0.8, alpha=0.6,
                label=f"fit body C ~ nv^{scale['exponent']:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("nv (degrees of freedom, free-flyer included)")
    ax.set_ylabel("median time per call [us]")
    names = ", ".join(f"{m.name} ({m.nv})" for m in models)
    ax.set_title("vmpin bench: " + (names if len(names) < 70 else f"{len(models)} models"), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def warn(message: str) -> None:
    print(f"vmpin bench: warning: {message}", file=sys.stderr)
