"""Checks of the options a caller passes: counts, seeds, a formulation's keyword options.

Each returns the value to use or raises :class:`~vmpin.errors.InvalidOption` naming the
option and what was given, in one line, so that ``check(samples=0)``, ``seed=-1`` or an
unknown keyword never surface as a raw ``ValueError``/``TypeError`` from numpy or Python.
The command line (``vmpin.commands``) passes the option's flag as ``name``.
"""

from __future__ import annotations

import inspect
import numbers
from collections.abc import Mapping
from typing import Any

import numpy as np

from .errors import InvalidOption


def _integer(value: object) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def positive_int(value: object, name: str) -> int:
    """``value`` as an int >= 1 (``bool`` is refused: ``True`` is not a count)."""
    if not _integer(value) or int(value) < 1:
        raise InvalidOption(f"{name} must be a positive integer, got {value!r}", option=name, value=value)
    return int(value)


def seed(value: object, name: str = "seed") -> int:
    """``value`` as a seed for :func:`numpy.random.default_rng`: an int >= 0."""
    if not _integer(value) or int(value) < 0:
        raise InvalidOption(f"{name} must be a non-negative integer, got {value!r}", option=name, value=value)
    return int(value)


def generator(value: object, name: str = "rng") -> np.random.Generator:
    """A generator from ``None``, a :class:`numpy.random.Generator` or a seed (see :func:`seed`)."""
    if value is None or isinstance(value, np.random.Generator):
        return np.random.default_rng(value)
    return np.random.default_rng(seed(value, name))


def keyword_options(cls: type, options: Mapping[str, Any], what: str) -> None:
    """Refuse keyword ``options`` that ``cls(robot, **options)`` does not take, naming the ones it does.

    ``what`` names the receiver in the message (e.g. ``"formulation 'body'"``).
    """
    params = list(inspect.signature(cls.__init__).parameters.values())[2:]   # after self, robot
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        return
    accepted = [p.name for p in params if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)]
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        takes = f"it takes {', '.join(accepted)}" if accepted else "it takes no options"
        raise InvalidOption(f"{what} has no option {', '.join(map(repr, unknown))}; {takes}",
                            option=unknown[0], value=options[unknown[0]])
