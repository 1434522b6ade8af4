"""The optional plot of a check (``vmpin check --plot``): sigma(M) against the base pitch
(``state.with_pitch``), and the skew residual of each formulation. Needs matplotlib (extra
``plot``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import InvalidOption, MissingDependency
from ..state import with_pitch


def plot_report(report: Any, path: str, pitches: np.ndarray | None = None) -> None:
    """sigma_min and sigma_max of M against base pitch (log scale, singular pitches marked),
    and the skew residual of each formulation."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise MissingDependency("--plot needs matplotlib: pip install 'vmpin[plot]'") from None
    from ..search.spectrum import extremes

    robot = report.robot
    pitches = np.linspace(-np.pi, np.pi, 721) if pitches is None else pitches
    pitches = np.union1d(pitches, [-np.pi / 2, np.pi / 2])
    q_pin, _ = robot.random_state(report.seed)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    for name in report.formulations:
        if name not in robot.formulations():
            continue
        f = robot.formulation(name)
        sig = [extremes(f.inertia(f.from_pinocchio(with_pitch(q_pin, pitch), None)[0]))[:2] for pitch in pitches]
        sig = np.maximum(np.array(sig), 1e-18)
        line, = ax.semilogy(pitches, sig[:, 0], label=f"{name} sigma_min")
        ax.semilogy(pitches, sig[:, 1], "--", color=line.get_color(), alpha=0.6)
    for p in (-np.pi / 2, np.pi / 2):
        ax.axvline(p, color="k", lw=0.8, ls=":")
    ax.set_xlabel("base pitch [rad] (dotted: +-pi/2)")
    ax.set_ylabel("singular values of M (solid min, dashed max)")
    ax.set_title(f"{robot.name}: Property 1 along the pitch")
    ax.legend(fontsize=7)
    names = list(report.formulations)
    res = [max(report.formulations[n].skew.max_rel_residual, 1e-18) for n in names]
    bx.bar(range(len(names)), res, color=["tab:green" if report.formulations[n].skew.holds else "tab:red" for n in names])
    bx.set_yscale("log")
    bx.axhline(report.formulations[names[0]].skew.tolerance, color="k", ls="--", lw=0.8)
    bx.set_xticks(range(len(names)), names, rotation=45, ha="right")
    bx.set_title("Property 2: |N + N^T| / (|Mdot| + 2|C|)")
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=100)
    except OSError as exc:
        raise InvalidOption(f"--plot {path}: cannot write ({exc.strerror})") from None
    finally:
        plt.close(fig)
