"""One set of sampled states for the formulations in Pinocchio's own coordinates, and what they
compute alike there, computed once per check.

body (the paper's eq. 6-7), newton-euler (its counter-example, eq. 9-11) and pinocchio (CRBA and
Pinocchio's C) share Pinocchio's configurations and velocities exactly: no change of base velocity,
no coordinates of their own. A check draws their states from one generator
(:func:`states_seed`), so each is judged at the same states (a paired comparison: where body holds
and newton-euler fails, both were measured at the same ``(q, v)``); the draw itself (the Latin
hypercube, the rates) is made once, for the first of them (``sampling.sample_stack``), and each of the
others reads a copy. The stacks that are the same
function of the same arrays at those states are formed once (:class:`SharedStacks`): the robot's M at
the sampled configurations (the sampler's rates read its diagonal), Pinocchio's RNEA reference
there, and the central differences of M for the formulations whose M is body's own link sums
(newton-euler's is, by inheritance and ``shares_inertia_with``). Each formulation's own C, its own M
where it has one (pinocchio's CRBA), and every residual stay its own.

Only the robot's own instances share (``formulations.base.robots_own``): one made with other link
inertias has another M and draws its states as any other formulation does.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable
from typing import Any

import numpy as np

from ..formulations.base import Formulation, robots_own

#: The second word of the states' generator, ``[seed, PINOCCHIO_STATES]``: a name's checksum, as the
#: boundedness search's own generator (``checks/boundedness.py``), so that it is no formulation's index.
PINOCCHIO_STATES = zlib.crc32(b"states in pinocchio coordinates")


def in_pinocchio_coordinates(f: Any, robot: Any) -> bool:
    """Whether ``f`` is the robot's own instance of a built-in formulation whose states are Pinocchio's
    own ``(q, v)``: no change of base velocity, no configurations of its own."""
    from .state_stack import stacks_states

    cls = type(f)
    return (robots_own(f, robot) and stacks_states(f, robot) and f.nq == robot.model.nq
            and cls.velocity_transform is Formulation.velocity_transform
            and cls.configurations_from_pinocchio is Formulation.configurations_from_pinocchio
            and cls.from_pinocchio is Formulation.from_pinocchio and cls.to_pinocchio is Formulation.to_pinocchio)


def states_seed(f: Any, robot: Any, seed: int, index: int) -> list[int]:
    """The entropy of ``f``'s sampler in a check: one for every formulation in Pinocchio's coordinates
    (:func:`in_pinocchio_coordinates`), whatever their places in the check; else the formulation's
    own, by its place (``[seed, index]``, as before)."""
    return [seed, PINOCCHIO_STATES] if in_pinocchio_coordinates(f, robot) else [seed, index]


class SharedStacks:
    """Stacks a check computes once for every formulation that asks for the same thing: ``what``
    names the function, the arrays its arguments, compared byte for byte (the same bits in, the
    numbers computed the first time out). A check makes one when it checks two or more formulations
    in Pinocchio's coordinates and clears it after the last of them; only whole stacks of one part
    are put here (``state_stack.part_length``), so a check's memory stays bounded."""

    def __init__(self) -> None:
        self._held: dict[tuple, Any] = {}

    def get(self, what: Any, arrays: tuple[np.ndarray, ...], compute: Callable[[], Any]) -> Any:
        """The stack ``compute()`` gives for ``what`` at ``arrays`` (or a draw of states: ``what`` then
        names the generator's state), computed on the first request."""
        key = (what,) + tuple((a.dtype.str, a.shape, a.tobytes()) for a in arrays)
        if key not in self._held:
            self._held[key] = compute()
        return self._held[key]

    def clear(self) -> None:
        """Free every stack held (after the last formulation that reads them)."""
        self._held.clear()

    def __len__(self) -> int:
        return len(self._held)
