"""The optional plot of a run (``vmpin simulate --plot``): with a controller ``V``, the skew
term and the tracking error against time; without one the drift of the energy (kinetic plus
potential, relative to the largest kinetic energy; the kinetic energy alone where the potential
is unknown); and ``sigma_min(M)`` with the condition of the Jacobi-scaled M. Needs matplotlib
(extra ``plot``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import MissingDependency


def plot_trajectory(trajectories: Any, path: str) -> None:
    """One column of panels per quantity, one line per trajectory (a Trajectory or a list)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise MissingDependency("--plot needs matplotlib: pip install 'vmpin[plot]'") from None
    runs = trajectories if isinstance(trajectories, (list, tuple)) else [trajectories]
    controlled = all(run.V is not None for run in runs)
    rows = ([("V", "V = 1/2 s^T M s", "log"), ("skew_term", "|1/2 s^T (Mdot - 2C) s|", "log"),
             ("tracking_error", "tracking error |pin.difference|", "log")] if controlled else
            [("energy", "|E - E(0)| / max E_kin", "log")]) + [("sigma_min", "sigma_min(M)", "log"),
                                                                ("scaled_cond", "cond(Jacobi-scaled M)", "log")]
    fig, axes = plt.subplots(len(rows), 1, figsize=(7, 2.1 * len(rows)), sharex=True)
    for ax, (key, label, scale) in zip(axes, rows):
        for run in runs:
            values = run.records.get(key) if controlled and key in run.records else getattr(run, key)
            if key == "energy":
                values = values if np.all(np.isfinite(values)) else run.kinetic_energy
                values = np.abs(values - values[0]) / max(float(np.max(run.kinetic_energy)), 1e-300)
            if key == "skew_term":
                values = np.abs(values)
            ax.plot(run.t, np.maximum(values, 1e-300), label=run.formulation)
        ax.set_yscale(scale)
        ax.set_ylabel(label, fontsize=8)
    axes[0].legend(fontsize=8)
    axes[0].set_title(f"{runs[0].model}: {runs[0].controller or 'no controller'}, {runs[0].integrator}, "
                      f"dt {runs[0].dt:g} s", fontsize=9)
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
