"""The table of a check (``str(report)``, what ``vmpin check`` prints).

It takes the report as it is (robot, samples, seed, formulations with their
verdicts and numbers), without importing ``report.py``, which imports this file.
"""

from __future__ import annotations

from typing import Any

from .tolerances import SINGULAR_TOL

#: The checks the table's columns show (``report.PAPER_CHECKS``; not imported: report.py imports us).
_PAPER = ("consistency", "bounded", "skew")


def _mark(holds: bool) -> str:
    return "yes" if holds else "NO"


def format_report(report: Any) -> str:
    r = report.robot
    lines = [f"{r.name}: nq={r.nq} nv={r.nv}, {len(r.links)} links, {r.mass:.4g} kg  "
             f"(source {r.source}; {report.samples} samples, seed {report.seed})",
             r.hydrodynamics.summary() if r.hydrodynamics is not None else "no hydrodynamics (rigid body in vacuum)"]
    locked = list(getattr(r, "locked_joints", []))
    if locked:
        lines.append(f"locked (massless, --massless lock): {', '.join(locked)}")
    lines += [f"note: {note}" for note in getattr(r, "notes", ())] + [""]
    head = f"{'formulation':<14} {'paper':<16} {'consistent':<14} {'bounded (P1)':<14} {'skew (P2)':<14} " \
           f"{'|Ma+Cv-tau|':>11} {'|N+N^T|':>9} {'d1':>9} {'d2':>9} {'scaled d1':>9}  verdict"
    lines += [head, "-" * len(head)]
    for name, fr in report.formulations.items():
        e, m = fr.expected, fr.measured
        cells = [f"{_mark(m.consistent)} (exp {_mark(e.consistent)})", f"{_mark(m.bounded)} (exp {_mark(e.bounded)})",
                 f"{_mark(m.skew)} (exp {_mark(e.skew)})"]
        if fr.user:
            cells = [_mark(m.consistent), _mark(m.bounded), _mark(m.skew)]
        verdict = "as predicted" if fr.ok and not fr.user else ("holds" if fr.ok else
                                                                ("FAILS" if fr.user else "UNEXPECTED"))
        b = fr.bounded
        lines.append(f"{name:<14} {fr.section[:16]:<16} {cells[0]:<14} {cells[1]:<14} {cells[2]:<14} "
                     f"{fr.consistency.max_rel_error:>11.1e} {fr.skew.max_rel_residual:>9.1e} "
                     f"{b.d1:>9.2e} {b.d2:>9.2e} {b.d1_scaled:>9.2e}  {verdict}")
    failed = [f"  {name}: {check} {'FAILS' if getattr(result, 'refuted', True) else 'NOT PROVEN'}: "
              f"{getattr(result, 'reason', '')}" for name, fr in report.formulations.items()
              for check, result in fr.checks.items() if check not in _PAPER and not result.holds]
    others = sorted({check for fr in report.formulations.values() for check in fr.checks if check not in _PAPER})
    lines += ["", f"{', '.join(others)}: " + ("hold for every formulation" if not failed else "")] + failed
    lines += ["", "Property 1 (bounded M), why:"]
    shown: dict[str, str] = {}
    for name, fr in report.formulations.items():
        why = f" [prediction: {fr.expected_reason}]" if fr.expected_reason else ""
        b = fr.bounded
        if b.shared_with and b.shared_with in shown:
            lines.append(f"  {name}: the same singular values as {b.shared_with} (declared, verified to "
                         f"{b.pose_dependence['shared_spectrum']['max_rel_difference']:.1e}): its search, above{why}")
            continue
        shown[name] = b.reason
        lines.append(f"  {name}: [{b.argument}] {b.reason}{why}")
        if b.certificate is not None:
            lines.append(f"  {name}: {_certificate_words(b.certificate)}")
    failures = [f"  {name} {what}: {getattr(fr, what).failure['reason']}" for name, fr in report.formulations.items()
                for what in ("consistency", "skew") if getattr(getattr(fr, what), "failure", None)]
    if failures:
        lines += ["", "failures:"] + failures
    coverage = next(iter(report.formulations.values())).consistency.coverage if report.formulations else {}
    lines += ["", f"states: {report.samples} per formulation, {coverage.get('sampler', '')}"
              + (f"; {coverage['guarantee']}" if coverage.get("guarantee") else ""),
              f"tolerances (per equation / per scaled row): consistency {_first(report, 'consistency')}, skew "
              f"{_first(report, 'skew')}; singular M at scaled d1 <= {SINGULAR_TOL:g} (d1, d2 in model units)",
              "everything as predicted" if report.ok else "SOME VERDICTS DIFFER FROM THE PREDICTION"]
    return "\n".join(lines)


def _certificate_words(c: dict[str, Any]) -> str:
    if c["d1_lower"] is None:
        return f"certificate: nothing certified: {c['reason']}"
    verdict = "certified" if c["certified"] else "NOT certified"
    return (f"certificate ({verdict}, gap {c['gap']:g}, {c['boxes']} boxes, {c['seconds']:.1f} s): "
            f"d1 in [{c['d1_lower']:.4g}, {c['d1_upper']:.4g}], d2 in [{c['d2_lower']:.4g}, {c['d2_upper']:.4g}]"
            + ("" if c["certified"] else f"; {c['reason']}"))


def _first(report: Any, what: str) -> str:
    return ", ".join(sorted({f"{getattr(fr, what).tolerance:g}" for fr in report.formulations.values()}))
