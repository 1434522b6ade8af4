"""Physical rotational inertia, shared by the URDF and MJCF checks.

Drake's test: principal moments non-negative and obeying the triangle
inequality, with a small relative tolerance. Several example-robot-data
robots ship inertias that break the triangle inequality (pr2, anymal, hyq,
...), so that one check warns by default and raises only with ``strict=True``.
Zero masses and zero rotational inertias are allowed: they are common and
harmless unless they make M singular, which :func:`~vmpin.models.validate.check_model`
detects.
"""

from __future__ import annotations

import numpy as np

from vmpin.errors import NonPhysicalInertiaWarning

from .limits import INERTIA_ABS_TOL, INERTIA_REL_TOL
from .messages import _Where


def _check_inertia(inertia: np.ndarray, where: _Where, tags: str, strict: bool) -> None:
    """Refuse an indefinite rotational inertia; warn (or raise) on the triangle rule."""
    moments = np.linalg.eigvalsh(inertia)
    tol = INERTIA_REL_TOL * float(np.max(np.abs(moments))) + INERTIA_ABS_TOL
    if moments[0] < -tol:
        raise where.fail(tags, "rotational inertia is not positive semi-definite "
                         f"(principal moments {_moments(moments)})", moments.tolist())
    low, mid, high = moments
    if low + mid < high - tol:
        message = (f"principal moments {_moments(moments)} break the triangle "
                   f"inequality ({low:.6g} + {mid:.6g} < {high:.6g}): no rigid body has them")
        if strict:
            raise where.fail(tags, message, moments.tolist())
        where.warn(tags, message, NonPhysicalInertiaWarning)


def _moments(moments: np.ndarray) -> str:
    return "[" + ", ".join(f"{m:.6g}" for m in moments) + "]"
