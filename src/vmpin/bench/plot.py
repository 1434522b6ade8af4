"""The scaling plot of ``vmpin bench --plot`` and ``benchmarks/run.py``: log-log time against nv."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from .timing import models_from_dict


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
