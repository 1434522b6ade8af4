"""Numbers and flags from the text of ``<gazebo>`` plugin elements (SDF parameters are text)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from ...errors import InvalidHydrodynamics


def _element(tag: str, link: str | None) -> str:
    return f"link '{link}' <{tag}>" if link else f"<{tag}>"


def numbers(element: ET.Element, where: str, link: str | None = None) -> np.ndarray:
    """The whitespace-separated numbers of ``element``'s text; a finite float array."""
    text = (element.text or "").split()
    try:
        values = np.array([float(t) for t in text])
    except ValueError as exc:
        raise InvalidHydrodynamics(f"not a list of numbers: {exc}", file=where, element=_element(element.tag, link),
                                   link=link, value=element.text) from None
    if not values.size or not np.all(np.isfinite(values)):
        raise InvalidHydrodynamics(f"needs finite numbers, got {element.text!r}", file=where,
                                   element=_element(element.tag, link), link=link, value=element.text)
    return values


def number(parent: ET.Element, tag: str, where: str, default: float, link: str | None = None) -> float:
    """The single number of ``parent``'s child ``tag`` (``default`` when absent)."""
    child = parent.find(tag)
    if child is None:
        return default
    values = numbers(child, where, link)
    if values.size != 1:
        raise InvalidHydrodynamics(f"needs one number, got {values.size}", file=where, element=_element(tag, link),
                                   link=link, value=child.text)
    return float(values[0])


def flag(parent: ET.Element, tag: str, where: str, link: str | None = None) -> bool:
    """An SDF boolean (``1``/``0``/``true``/``false``) child; False when absent."""
    child = parent.find(tag)
    if child is None:
        return False
    text = (child.text or "").strip().lower()
    if text in ("1", "true"):
        return True
    if text in ("0", "false"):
        return False
    raise InvalidHydrodynamics(f"must be 0, 1, true or false, got {child.text!r}", file=where,
                               element=_element(tag, link), link=link, value=child.text)
