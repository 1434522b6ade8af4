"""The check layer behind ``vmpin.check``, one concept per file.

- ``run.py``: :func:`check` (the checks of :data:`run.CHECKS` on each formulation);
- ``consistency.py``, ``skew.py`` (Property 2), ``boundedness.py`` (Property 1),
  ``dissipativity.py`` and ``potential.py`` (the fluid's terms, gravity and buoyancy): the
  checks; ``why.py``: the reason's words;
- ``search/``: the numerical search the verdicts use (stratified states, eigenvalues of M,
  descent and box searches, rank loss, growth along unbounded coordinates);
- ``protocol.py``: what a plain protocol object gets derived, and the guard against NaN/inf;
- ``tolerances.py``: what they are judged with, and why (docs/verdicts.md);
- ``prediction.py``: what the theory predicts for a formulation on a robot;
- ``report.py``: :class:`Report` and its JSON document; ``text.py``: its table;
  ``plot.py``: its plot.

Each check returns its residual as a number, the tolerance it was judged with, the
verdict (``holds``), and the state that produced the worst number (design: qpsolvers'
``primal_residual`` / ``is_optimal(eps)``), with ``to_dict()`` for the JSON document.
Adding a check: one file here and one line in ``run.CHECKS``.
"""

from __future__ import annotations

from .report import FormulationReport, Report
from .run import DEFAULT_SAMPLES, check

__all__ = ["DEFAULT_SAMPLES", "FormulationReport", "Report", "check"]
