"""A simulated run: the states at every step, in the formulation's and in Pinocchio's
coordinates, what the solve saw of M, and the controller's records; and its JSON.

The JSON document is one object (strict JSON: a non-finite number is ``null``)::

    {"format": "vmpin-trajectory/1", "model": ..., "formulation": ..., "integrator": ..., "dt": ...,
     "t": [...],                      # seconds, one per recorded step
     "q": [[...]], "v": [[...]],      # Pinocchio's: q in its order, v = [base twist (base frame); joint rates]
     "q_formulation": [[...]], "v_formulation": [[...]], "tau": [[...]],   # the formulation's own coordinates
     "kinetic_energy": [...], "potential_energy": [...],     # J; potential null where unknown
     "sigma_min": [...], "cond": [...], "scaled_cond": [...], "step_error": [...],
     "controller": null | "slotine-li" | "pd-gravity", "V": [...], "V_dot": [...], "skew_term": [...],
     "tracking_error": [...], ...,    # one list per controller record
     "stopped": null | "the reason the run ended early"}
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InvalidState

FORMAT = "vmpin-trajectory/1"
_SERIES = ("kinetic_energy", "potential_energy", "sigma_min", "cond", "scaled_cond", "step_error")


@dataclass
class Trajectory:
    """States and per-step numbers of one run (arrays with one row per recorded step)."""

    model: str
    formulation: str
    integrator: str
    dt: float
    t: np.ndarray
    q: np.ndarray                     #: formulation coordinates
    v: np.ndarray
    q_pinocchio: np.ndarray
    v_pinocchio: np.ndarray
    tau: np.ndarray                   #: generalized force applied at each step (formulation coordinates)
    kinetic_energy: np.ndarray        #: 1/2 v^T M v
    potential_energy: np.ndarray      #: U(q) of the restoring forces (NaN where the formulation does not say)
    step_error: np.ndarray            #: the integrator's estimate for the step ending here (0 at the start)
    controller: str | None = None
    records: dict[str, np.ndarray] = field(default_factory=dict)   #: the controller's, by name
    stopped: str | None = None
    #: M at every step (k, nv, nv), as the run computed it (None for a trajectory read from JSON)
    inertia: np.ndarray | None = field(default=None, repr=False, compare=False)
    #: ``(sigma_min, cond, scaled_cond)`` when given (JSON), else computed from :attr:`inertia` when
    #: first read (``forward.stack_numbers``: one call for the whole run, not one per step)
    spectra: tuple[np.ndarray, np.ndarray, np.ndarray] | None = field(default=None, repr=False, compare=False)

    def __len__(self) -> int:
        return len(self.t)

    # --- what the solve saw of M, per step ---------------------------------------------------
    def _spectra(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if self.spectra is None:
            from .forward import stack_numbers

            if self.inertia is None:
                nan = np.full(len(self.t), np.nan)
                self.spectra = (nan, nan.copy(), nan.copy())
            else:
                self.spectra = stack_numbers(self.inertia)
        return self.spectra

    @property
    def sigma_min(self) -> np.ndarray:
        """``sigma_min(M)`` at each step."""
        return self._spectra()[0]

    @property
    def cond(self) -> np.ndarray:
        """``cond(M)`` at each step (as on the viewer's panel)."""
        return self._spectra()[1]

    @property
    def scaled_cond(self) -> np.ndarray:
        """The condition of the Jacobi-scaled M at each step (the solve's guard's number)."""
        return self._spectra()[2]

    def __repr__(self) -> str:
        end = f", stopped: {self.stopped}" if self.stopped else ""
        return (f"<Trajectory {self.model} {self.formulation} {self.integrator}: {len(self)} states, "
                f"t = {self.t[0]:g}..{self.t[-1]:g} s{end}>")

    # --- controller records --------------------------------------------------------------
    @property
    def V(self) -> np.ndarray | None:
        return self.records.get("V")

    @property
    def skew_term(self) -> np.ndarray | None:
        return self.records.get("skew_term")

    @property
    def tracking_error(self) -> np.ndarray | None:
        return self.records.get("tracking_error")

    @property
    def energy(self) -> np.ndarray:
        """``1/2 v^T M v + U(q)``: kept by a run without damping or forces (NaN where ``U`` is unknown)."""
        return self.kinetic_energy + self.potential_energy

    def V_dot_measured(self) -> np.ndarray:
        """``dV/dt`` by differences of the recorded ``V`` along the run (second order
        inside, first order at both ends; uneven steps allowed)."""
        if self.V is None:
            raise ValueError(f"trajectory of {self.formulation} has no V (no controller)")
        return np.gradient(self.V, self.t)

    # --- JSON ----------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"format": FORMAT, "model": self.model, "formulation": self.formulation,
                               "integrator": self.integrator, "dt": self.dt, "t": _list(self.t),
                               "q": _list(self.q_pinocchio), "v": _list(self.v_pinocchio),
                               "q_formulation": _list(self.q), "v_formulation": _list(self.v),
                               "tau": _list(self.tau)}
        for name in _SERIES:
            out[name] = _list(getattr(self, name))
        out["controller"] = self.controller
        for name, values in self.records.items():
            out[name] = _list(values)
        out["stopped"] = self.stopped
        return out

    def save(self, path: str | os.PathLike) -> None:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(self.to_dict(), f, allow_nan=False)

    @classmethod
    def from_dict(cls, raw: Any, where: str = "trajectory") -> Trajectory:
        """A trajectory from :meth:`to_dict`'s object; :class:`InvalidState` naming the key otherwise."""
        if not isinstance(raw, dict):
            raise InvalidState(f"{where}: expected a JSON object, got {type(raw).__name__}")
        missing = [k for k in ("t", "q", "v", "formulation", "model") if k not in raw]
        if missing:
            raise InvalidState(f"{where}: a trajectory object needs the key(s) {', '.join(missing)}")
        t = _array(raw, "t", where, 1)
        n = len(t)
        arrays = {"q_pinocchio": _array(raw, "q", where, 2, n), "v_pinocchio": _array(raw, "v", where, 2, n)}
        for key in ("q_formulation", "v_formulation", "tau"):
            arrays[key] = _array(raw, key, where, 2, n) if key in raw else np.zeros((n, 0))
        series = {name: _array(raw, name, where, 1, n) if name in raw else np.full(n, np.nan) for name in _SERIES}
        spectra = tuple(series.pop(name) for name in ("sigma_min", "cond", "scaled_cond"))
        known = {"format", "model", "formulation", "integrator", "dt", "t", "q", "v", "q_formulation",
                 "v_formulation", "tau", "controller", "stopped", *_SERIES}
        records = {k: _array(raw, k, where, 1, n) for k, x in raw.items() if k not in known and isinstance(x, list)}
        return cls(model=str(raw["model"]), formulation=str(raw["formulation"]),
                   integrator=str(raw.get("integrator", "")), dt=float(raw.get("dt") or math.nan), t=t,
                   q=arrays["q_formulation"], v=arrays["v_formulation"], q_pinocchio=arrays["q_pinocchio"],
                   v_pinocchio=arrays["v_pinocchio"], tau=arrays["tau"], controller=raw.get("controller"),
                   records=records, stopped=raw.get("stopped"), spectra=spectra, **series)

    @classmethod
    def load(cls, path: str | os.PathLike) -> Trajectory:
        return cls.from_dict(read_json(path, "the trajectory"), os.fspath(path))


def read_json(path: str | os.PathLike, what: str) -> Any:
    """The JSON document at ``path``; :class:`InvalidState` in one line naming the file otherwise."""
    where = os.fspath(path)
    try:
        with open(where, encoding="utf-8") as f:
            return json.load(f)
    except OSError as exc:
        raise InvalidState(f"{where}: cannot read {what}: {exc.strerror or exc}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InvalidState(f"{where}: not JSON: {exc}") from None


class Recorder:
    """Collects a run's rows, one step at a time (``add``) or in blocks of steps (``add_block``: the
    compiled loop's preallocated arrays), and makes the :class:`Trajectory` of them. ``sigma_min``,
    ``cond`` and ``scaled_cond`` are not computed step by step: the trajectory keeps every row's ``M``
    and computes them in one call when they are first read (``forward.stack_numbers``)."""

    _KEYS = ("t", "q", "v", "q_pinocchio", "v_pinocchio", "tau", "kinetic_energy", "potential_energy",
             "step_error", "inertia")

    def __init__(self, model: str, formulation: str, integrator: str, dt: float, controller: str | None) -> None:
        self.head = {"model": model, "formulation": formulation, "integrator": integrator, "dt": float(dt),
                     "controller": controller}
        self.rows: dict[str, list] = {k: [] for k in self._KEYS}     # blocks of rows (leading axis: steps)
        self.records: dict[str, list] = {}
        self.count = 0

    def __len__(self) -> int:
        return self.count

    def last(self, name: str) -> float:
        """The last row's ``name`` (a series of ``_SERIES``)."""
        if name in ("sigma_min", "cond", "scaled_cond"):
            from .forward import stack_numbers

            numbers = stack_numbers(self.rows["inertia"][-1][-1:])
            return float(numbers[("sigma_min", "cond", "scaled_cond").index(name)][0])
        return float(self.rows[name][-1][-1])

    def add(self, records: dict[str, float] | None = None, *, inertia: np.ndarray, **row: Any) -> None:
        """One row: the state's values by key (``Recorder._KEYS``) and its ``M`` (``inertia``)."""
        for key, value in row.items():
            self.rows[key].append(np.array(value, dtype=float)[None])
        self.rows["inertia"].append(np.array(inertia, dtype=float)[None])
        for key, value in (records or {}).items():
            self.records.setdefault(key, []).append(float(value))
        self.count += 1

    def add_block(self, **blocks: np.ndarray) -> None:
        """Several rows at once: every key of ``Recorder._KEYS`` as an array with one row per step."""
        sizes = {len(x) for x in blocks.values()}
        if len(sizes) != 1 or set(blocks) != set(self._KEYS):
            raise ValueError("a block needs every key, with one row per step each")
        for key, value in blocks.items():
            self.rows[key].append(np.asarray(value, dtype=float))
        self.count += sizes.pop()

    def trajectory(self, stopped: str | None = None) -> Trajectory:
        arrays = {k: np.concatenate(x) for k, x in self.rows.items()}
        return Trajectory(**self.head, **arrays, records={k: np.array(x) for k, x in self.records.items()},
                          stopped=stopped)


def _list(a: np.ndarray) -> list:
    """Nested lists of floats with NaN and inf as None (strict JSON)."""
    return [_list(row) for row in a] if a.ndim > 1 else [float(x) if math.isfinite(x) else None for x in a]


def _array(raw: dict, key: str, where: str, ndim: int, n: int | None = None) -> np.ndarray:
    value = raw[key]
    try:
        arr = np.array(value, dtype=float)     # None (null) becomes NaN
    except (TypeError, ValueError):
        raise InvalidState(f"{where}: '{key}' must be {'a list' if ndim == 1 else 'a list of lists'} of numbers")
    if arr.ndim != ndim or (n is not None and len(arr) != n) or (ndim == 1 and n is None and len(arr) == 0):
        count = "" if n is None else f" with {n} entries (one per t)"
        raise InvalidState(f"{where}: '{key}' must be {'a list' if ndim == 1 else 'a list of lists'} of "
                           f"{'numbers' if ndim == 1 else 'vectors'}{count}, got shape {arr.shape}")
    return arr
