"""Joints locked at a value on the user's request (``load(..., lock={...})``, ``--lock J[=V]``).

A locked joint is removed from the model at its value (``pin.buildReducedModel``): what
it carries becomes part of its parent body, as if the joint were welded there. This lets
the rest be checked when part of a model cannot be (a gripper's linkage that closes a loop,
the loop joints of a leg). A joint given without a value is locked at its home position: its
MJCF ``ref`` (``qpos0``), else 0; joints with several coordinates (ball, free) only there,
at the neutral configuration.

Couplings (mimic joints, MJCF ``<equality><joint>``) follow: locking either end of
``q_m = k q_a + c`` locks the other at the value the coupling gives it.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin

from ..errors import InvalidModel, InvalidOption
from .mimic import MimicJoint
from .rebuild import lock_joints

Locks = Mapping[str, float | None]


def parse_lock(text: str) -> tuple[str, float | None]:
    """``"JOINT"`` or ``"JOINT=VALUE"`` (the CLI's ``--lock``)."""
    name, sep, value = text.partition("=")
    if not name.strip():
        raise InvalidOption(f"--lock {text!r}: give JOINT or JOINT=VALUE")
    if not sep:
        return name.strip(), None
    try:
        number = float(value)
    except ValueError:
        raise InvalidOption(f"--lock {text!r}: {value!r} is not a number") from None
    if not np.isfinite(number):
        raise InvalidOption(f"--lock {text!r}: the value must be finite")
    return name.strip(), number


def lock_values(model: pin.Model, lock: Locks, couplings: list[MimicJoint], home: Mapping[str, float],
                label: str) -> dict[str, float | None]:
    """Each joint to lock -> its value (None: neutral, joints with several coordinates), the
    coupled partners of the locked joints included."""
    out: dict[str, float | None] = {}
    for name, value in lock.items():
        if not model.existJointName(name):
            known = ", ".join(model.names[j] for j in range(1, min(model.njoints, 13)))
            raise InvalidModel(f"lock: joint '{name}' is not in the model (its joints: {known}"
                               f"{', ...' if model.njoints > 13 else ''})", file=label)
        joint = model.joints[model.getJointId(name)]
        if joint.nq != 1 and value is not None:
            raise InvalidModel(f"lock: joint '{name}' is a {joint.shortname()} with {joint.nq} coordinates; "
                               "it can be locked only at its neutral configuration (give no value)", file=label)
        out[name] = (float(value) if value is not None else float(home.get(name, 0.0))) if joint.nq == 1 else None
    changed = True
    while changed:                          # follow couplings, also through chains of them
        changed = False
        for m in couplings:
            if m.joint in out and m.mimicked not in out:
                out[m.mimicked], changed = (out[m.joint] - m.offset) / m.multiplier, True
            elif m.mimicked in out and m.joint not in out:
                out[m.joint], changed = m.multiplier * out[m.mimicked] + m.offset, True
    return out


def apply_locks(model: pin.Model, values: Mapping[str, float | None]) -> pin.Model:
    """``model`` with the joints of ``values`` removed at those values."""
    if not values:
        return model
    q = pin.neutral(model)
    for name, value in values.items():
        if value is not None:
            q[model.joints[model.getJointId(name)].idx_q] = value
    return lock_joints(model, sorted(model.getJointId(name) for name in values), q)


def describe(values: Mapping[str, float | None]) -> str:
    return ", ".join(f"'{n}'" + ("" if v is None else f" = {v:g}") for n, v in values.items())
