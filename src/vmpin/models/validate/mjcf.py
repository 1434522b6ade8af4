"""XML-level MJCF checks (MuJoCo's compiler checks the rest when it loads)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from .inertia import _check_inertia
from .messages import _name, _show, _tag, _Where
from .numbers import _NON_FINITE, _NUMBER, _number, _vector


def _check_mjcf(root: ET.Element, top: _Where, strict: bool) -> None:
    """XML-level MJCF checks: finite numbers, plausible magnitudes, masses, inertias.

    Each element is reported under its nearest named ancestor
    (``body 'hull' <inertial mass="-5">``).
    """
    kinds = {"pos": "length", "mass": "mass", "diaginertia": "inertia",
             "fullinertia": "inertia", "size": "length"}
    stack: list[tuple[ET.Element, str]] = [(root, "")]
    while stack:  # iterative: deeply nested input cannot exhaust the Python stack
        elem, owner = stack.pop()
        if elem.get("name") is not None:
            owner = f"{elem.tag} {_name(elem.get('name'))}"
        stack.extend((child, owner) for child in elem if isinstance(child.tag, str))
        where = top.at(owner)
        for attr, text in elem.attrib.items():
            tokens = text.split()
            bad = next((t for t in tokens if _NON_FINITE.match(t)), None)
            if bad is not None:
                raise where.fail(_tag(elem, attr), f"{_show(bad)} is not a finite number", bad)
            if attr in kinds and tokens and all(_NUMBER.match(t) for t in tokens):
                for t in tokens:
                    _number(t, where, _tag(elem, attr), kinds[attr])
        if elem.tag in ("inertial", "geom", "body"):
            for attr in ("mass", "density"):
                text = elem.get(attr)
                if text is not None and _NUMBER.match(text) and float(text) < 0:
                    raise where.fail(_tag(elem, attr), f"{attr} must not be negative", float(text))
        if elem.tag == "inertial":
            _check_mjcf_inertia(elem, where, strict)


def _check_mjcf_inertia(inertial: ET.Element, where: _Where, strict: bool) -> None:
    diag = _vector(inertial, "diaginertia", 3, where, "inertia") \
        if inertial.get("diaginertia") is not None else None
    full = _vector(inertial, "fullinertia", 6, where, "inertia") \
        if inertial.get("fullinertia") is not None else None
    if diag is not None:
        _check_inertia(np.diag(diag), where, _tag(inertial, "diaginertia"), strict)
    if full is not None:
        ixx, iyy, izz, ixy, ixz, iyz = full
        matrix = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        _check_inertia(matrix, where, _tag(inertial, "fullinertia"), strict)
