"""Timing: one call at a time with ``time.perf_counter_ns``, the garbage collector off,
after a warm-up pass (:func:`time_calls` for one call, :func:`time_interleaved` for many in
one run); the rows (:class:`Result`) every figure is reported as, and the rows of one
model (:class:`ModelBench`).
"""

from __future__ import annotations

import gc
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np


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


def time_interleaved(calls: dict[Any, tuple[Callable[[Any], object], Sequence[Any]]], repeat: int, *,
                     budget_s: float = 2.0, min_samples: int = 10) -> tuple[dict[Any, np.ndarray], dict[Any, str]]:
    """Per-call nanoseconds of every ``fn(a)``, ``a`` cycling over its ``args``, in one
    interleaved run: each of ``repeat`` passes times every call once per argument, one call
    after the other, so load changes on a shared machine reach all of them alike. A call stops
    being timed once it has ``min_samples`` and has spent ``budget_s`` (a slow peer). Returns
    the samples by key and, for a call that raised, its error (``Type: message``)."""
    errors: dict[Any, str] = {}
    live = {}
    for key, (fn, args) in calls.items():           # warm-up pass; a failing call is a result
        try:
            for a in args:
                fn(a)
            live[key] = (fn, args)
        except Exception as exc:  # noqa: BLE001
            errors[key] = f"{type(exc).__name__}: {exc}"[:200]
    samples: dict[Any, list[int]] = {key: [] for key in live}
    spent = {key: 0 for key in live}
    clock = time.perf_counter_ns
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeat):
            for key, (fn, args) in live.items():
                if len(samples[key]) >= min_samples and spent[key] > budget_s * 1e9:
                    continue
                for a in args:
                    t0 = clock()
                    fn(a)
                    dt = clock() - t0
                    samples[key].append(dt)
                    spent[key] += dt
    finally:
        if enabled:
            gc.enable()
    return {key: np.asarray(s, dtype=float) for key, s in samples.items()}, errors


def summarize(ns: np.ndarray) -> tuple[float, float, float]:
    """(median, p10, p90) in microseconds."""
    p10, med, p90 = np.percentile(ns, [10, 50, 90]) / 1e3
    return float(med), float(p10), float(p90)


def timed_result(formulation: str, quantity: str, ns: np.ndarray, base: float | None, note: str = "") -> Result:
    """The row of one timed figure: median, p10, p90 of ``ns`` and the ratio to ``base`` (us)."""
    med, p10, p90 = summarize(ns)
    return Result(formulation, quantity, round(med, 3), round(p10, 3), round(p90, 3),
                  None if base is None else round(med / base, 3), int(ns.size), "ok", note)


def absent_result(formulation: str, quantity: str, status: str, note: str) -> Result:
    """The row of a figure not timed (``status`` missing, error or n/a, and why)."""
    return Result(formulation, quantity, None, None, None, None, 0, status, note)


def models_from_dict(doc: dict[str, Any]) -> list[ModelBench]:
    """The models of a JSON document, as :class:`ModelBench` again."""
    return [ModelBench(m["name"], m["nv"], [Result(**r) for r in m["results"]]) for m in doc["models"]]
