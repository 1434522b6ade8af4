"""``vmpin.identify``: base parameters from samples of the equations of motion, and a way to make them.

``identify(robot, samples, formulation="body")`` takes ``samples = (q, v, a, tau)`` (arrays with
one row per sample, in the formulation's coordinates) and returns an
:class:`~vmpin.identification.least_squares.Identification`. ``simulated_samples`` makes such
data from the robot's own model (random states and torques, ``a = M^-1 (tau - C v - D v - g)``;
with a current ``v_c``, ``a = vc_dot + M^-1 (tau - C(q, w) w - D w - g)``, ``w = v - v_c``: the
plant of ``simulation/forward.py``), with an optional Gaussian noise on tau (relative to its RMS),
seeded. In water the regressor is that of the same equations (``link_regressor.water_regressor``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import InvalidOption
from ..options import seed as valid_seed
from .least_squares import Identification, estimate
from .link_regressor import water_regressor


def simulated_samples(robot: Any, formulation: str = "body", count: int = 200, *, noise: float = 0.0,
                      seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    f = robot.formulation(formulation) if isinstance(formulation, str) else formulation
    if not noise >= 0:
        raise InvalidOption(f"noise must be >= 0, got {noise}", option="noise")
    rng = np.random.default_rng(valid_seed(seed))
    qs, vs, accs, taus = [], [], [], []
    for _ in range(count):
        q, v = f.random_state(rng)
        tau = rng.normal(size=f.nv) * np.sqrt(np.diag(f.inertia(q)))       # a torque of each coordinate's scale
        w, vc_dot = v, np.zeros(f.nv)
        if f.robot.hydrodynamics is not None and np.any(f.robot.environment.current):
            w, vc_dot = v - f.current_velocity(q), f.current_acceleration(q, v)
        a = vc_dot + np.linalg.solve(f.inertia(q), tau - (f.coriolis(q, w) + f.damping(q, v)) @ w - f.restoring(q))
        qs.append(q), vs.append(v), accs.append(a), taus.append(tau)
    taus = np.array(taus)
    if noise:
        taus = taus + noise * np.sqrt(np.mean(taus ** 2)) * rng.normal(size=taus.shape)
    return np.array(qs), np.array(vs), np.array(accs), taus


def identify(robot: Any, samples: tuple, formulation: str = "body", *, prior: np.ndarray | None = None) -> Identification:
    """Least squares of the base parameters on ``samples = (q, v, a, tau)`` (module docstring)."""
    f = robot.formulation(formulation) if isinstance(formulation, str) else formulation
    try:
        qs, vs, accs, taus = (np.asarray(x, dtype=float) for x in samples)
    except (TypeError, ValueError) as exc:
        raise InvalidOption(f"samples must be (q, v, a, tau) arrays: {exc}", option="samples") from None
    if not (len(qs) == len(vs) == len(accs) == len(taus)) or len(qs) == 0:
        raise InvalidOption("samples: q, v, a and tau need the same number of rows (at least one)", option="samples")
    Y = np.vstack([water_regressor(f, q, v, v, a) for q, v, a in zip(qs, vs, accs)])
    base = robot.base_parameters(f)
    theta = robot.parameters()
    return estimate(Y, taus.reshape(-1), base, theta.values if prior is None else np.asarray(prior, float),
                    theta.names)
