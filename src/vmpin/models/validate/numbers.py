"""The number grammar: scalars, vectors and ``<origin>`` as urdfdom reads them.

urdfdom drops an element it cannot read silently, so the grammar mirrors
its own: no surrounding blanks, no hex, no NaN or inf, vector components
separated by spaces only; magnitudes are bounded by :data:`LIMITS`.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable

import numpy as np

from .limits import LIMITS
from .messages import _show, _tag, _Where

# urdfdom's grammar for a double: no blanks, no hex, no nan/inf.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_NON_FINITE = re.compile(r"[+-]?(?:nan|inf|infinity)\Z", re.IGNORECASE)


def _number(token: str, where: _Where, tags: str | Callable[[], str], kind: str | None) -> float:
    """Parse one number as urdfdom does; refuse NaN, inf and absurd magnitudes."""
    if _NUMBER.match(token) is None:
        if _NON_FINITE.match(token):
            raise where.fail(tags, f"{_show(token)} is not a finite number", token)
        hint = " (unexpanded xacro?)" if "$" in token else ""
        raise where.fail(tags, f"{_show(token)!r} is not a number{hint}", token)
    x = float(token)
    if not math.isfinite(x):
        raise where.fail(tags, f"{_show(token)} overflows to inf", token)
    if kind is not None and abs(x) > LIMITS[kind]:
        raise where.fail(tags, f"|{x:g}| exceeds the {kind} limit {LIMITS[kind]:g}", x)
    return x


def _scalar(elem: ET.Element, attr: str, where: _Where, kind: str | None = None,
            prefix: str = "", required: bool = False) -> float | None:
    """The attribute ``attr`` of ``elem`` as a float, or None when absent."""
    text = elem.get(attr)

    def tags() -> str:
        return prefix + _tag(elem, attr)

    if text is None:
        if required:
            raise where.fail(prefix + _tag(elem), f"missing attribute {attr!r}")
        return None
    return _number(text, where, tags, kind)


def _vector(elem: ET.Element, attr: str, n: int | None, where: _Where,
            kind: str | None = None, prefix: str = "") -> np.ndarray | None:
    """A space-separated vector attribute (urdfdom splits on spaces only)."""
    text = elem.get(attr)
    if text is None:
        return None
    def tags() -> str:
        return prefix + _tag(elem, attr)

    if re.search(r"[\t\n\r]", text):
        raise where.fail(tags, "numbers must be separated by spaces only (urdfdom does not "
                         "split on tabs or newlines)", text)
    tokens = [t for t in text.split(" ") if t]
    if n is not None and len(tokens) != n:
        raise where.fail(tags, f"expected {n} numbers, got {len(tokens)}", text)
    return np.array([_number(t, where, tags, kind) for t in tokens])


def _origin(parent: ET.Element, where: _Where, prefix: str) -> None:
    """Check ``<origin xyz rpy>`` under ``parent``."""
    for origin in parent.findall("origin"):
        _vector(origin, "xyz", 3, where, "length", prefix)
        _vector(origin, "rpy", 3, where, "angle", prefix)
