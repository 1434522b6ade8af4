"""The check layer behind ``vmpin.check``, one concept per file.

- ``run.py``: :func:`check` (the checks of :data:`run.CHECKS` on each formulation);
- ``consistency.py``, ``skew.py`` (Property 2), ``boundedness.py`` (Property 1): the checks;
- ``tolerances.py``: what they are judged with, and why;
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
