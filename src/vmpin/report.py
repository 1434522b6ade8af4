"""Human-readable output of a check: the table, and the optional plot."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from .errors import VmpinError

if TYPE_CHECKING:
    from .check import Report


def _mark(holds: bool) -> str:
    return "yes" if holds else "NO"


def format_report(report: Report) -> str:
    r = report.robot
    lines = [f"{r.name}: nq={r.nq} nv={r.nv}, {len(r.links)} links, {r.mass:.4g} kg  "
             f"(source {r.source}; {report.samples} samples, seed {report.seed})", ""]
    head = f"{'formulation':<14} {'paper':<16} {'consistent':<14} {'bounded (P1)':<14} {'skew (P2)':<14} " \
           f"{'|Ma+Cv-tau|':>11} {'|N+N^T|':>9} {'d1':>9} {'d2':>9}  verdict"
    lines += [head, "-" * len(head)]
    for name, fr in report.formulations.items():
        e, m = fr.expected, fr.measured
        cells = [f"{_mark(m.consistent)} (exp {_mark(e.consistent)})", f"{_mark(m.bounded)} (exp {_mark(e.bounded)})",
                 f"{_mark(m.skew)} (exp {_mark(e.skew)})"]
        if fr.user:
            cells = [_mark(m.consistent), _mark(m.bounded), _mark(m.skew)]
        verdict = "as predicted" if fr.ok and not fr.user else ("holds" if fr.ok else
                                                                ("FAILS" if fr.user else "UNEXPECTED"))
        lines.append(f"{name:<14} {fr.section[:16]:<16} {cells[0]:<14} {cells[1]:<14} {cells[2]:<14} "
                     f"{fr.consistency.max_rel_error:>11.1e} {fr.skew.max_rel_residual:>9.1e} "
                     f"{fr.bounded.d1:>9.2e} {fr.bounded.d2:>9.2e}  {verdict}")
    lines += ["", "Property 1 (bounded M), why:"]
    for name, fr in report.formulations.items():
        why = f" [prediction: {fr.expected_reason}]" if fr.expected_reason else ""
        lines.append(f"  {name}: {fr.bounded.reason}{why}")
    lines += ["", f"tolerances: consistency {_first(report, 'consistency')}, skew {_first(report, 'skew')}, "
              f"singular M below sigma_min/sigma_max = 1e-10",
              "everything as predicted" if report.ok else "SOME VERDICTS DIFFER FROM THE PREDICTION"]
    return "\n".join(lines)


def _first(report: Report, what: str) -> str:
    return ", ".join(sorted({f"{getattr(fr, what).tolerance:g}" for fr in report.formulations.values()}))


def with_pitch(q_pin: np.ndarray, pitch: float) -> np.ndarray:
    """A Pinocchio q whose base has ZYX pitch ``pitch`` (roll and yaw kept)."""
    roll, _, yaw = pin.rpy.matrixToRpy(pin.XYZQUATToSE3(q_pin[:7]).rotation)
    q = q_pin.copy()
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(roll, pitch, yaw)).coeffs()
    return q


def plot_report(report: Report, path: str, pitches: np.ndarray | None = None) -> None:
    """sigma_min and sigma_max of M against base pitch (log scale, singular pitches marked),
    and the skew residual of each formulation."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise VmpinError("--plot needs matplotlib: pip install 'vmpin[plot]'") from None
    from .boundedness import extremes

    robot = report.robot
    pitches = np.linspace(-np.pi, np.pi, 721) if pitches is None else pitches
    pitches = np.union1d(pitches, [-np.pi / 2, np.pi / 2])
    q_pin, _ = robot.random_state(report.seed)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    for name in report.formulations:
        if name not in robot.formulations():
            continue
        f = robot.formulation(name)
        sig = [extremes(f.inertia(f.from_pinocchio(with_pitch(q_pin, pitch), None)[0])) for pitch in pitches]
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
        raise VmpinError(f"--plot {path}: cannot write ({exc.strerror})") from None
    finally:
        plt.close(fig)
