"""Thrusters from Python dicts (``vmpin.load(..., thrusters=[...])``).

    [{"name": "t1",                        # optional (t1, t2, ... by default)
      "joint": "t1_joint",                 # either: a joint (locked), thrust along its axis at its origin
      "link": "base_link",                 # or: a link, with
      "position": [0.2, 0.1, 0.0],         #     the point and
      "direction": [1, 0, 0],              #     the direction in that link's frame (normalized)
      "min": -40.0, "max": 50.0}]          # N, optional (unbounded)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...errors import InvalidOption
from ..thrusters import ThrusterSpec

KEYS = ("name", "joint", "link", "position", "direction", "min", "max")


def from_dicts(items: Sequence[object]) -> list[ThrusterSpec]:
    out = []
    for k, item in enumerate(items):
        where = f"thrusters[{k}]"
        if not isinstance(item, Mapping):
            raise InvalidOption(f"{where} must be a dict, got {type(item).__name__}", option="thrusters")
        extra = [key for key in item if key not in KEYS]
        if extra:
            raise InvalidOption(f"{where}: unknown key {extra[0]!r}; known: {', '.join(KEYS)}", option="thrusters")
        name = str(item.get("name", f"t{k + 1}"))
        lo, hi = float(item.get("min", -np.inf)), float(item.get("max", np.inf))
        if "joint" in item and "link" not in item:
            out.append(ThrusterSpec(name, joint=str(item["joint"]), along="joint axis", thrust_min=lo,
                                    thrust_max=hi, source=where))
        elif "link" in item and "joint" not in item:
            try:
                position = tuple(float(x) for x in item.get("position", (0.0, 0.0, 0.0)))
                direction = tuple(float(x) for x in item["direction"])
            except (KeyError, TypeError, ValueError) as exc:
                raise InvalidOption(f"{where}: a link thruster needs 'position' and 'direction' (3 numbers "
                                    f"each): {exc}", option="thrusters") from None
            if len(position) != 3 or len(direction) != 3:
                raise InvalidOption(f"{where}: 'position' and 'direction' need 3 numbers each", option="thrusters")
            out.append(ThrusterSpec(name, link=str(item["link"]), along="given", position=position,
                                    direction=direction, thrust_min=lo, thrust_max=hi, source=where))
        else:
            raise InvalidOption(f"{where}: give either 'joint' or 'link' (with 'position' and 'direction')",
                                option="thrusters")
    return out
