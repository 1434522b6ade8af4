"""A vehicle-manipulator as vmpin holds it: a Pinocchio model plus what vmpin knows of its source.

Joint 1 is a ``JointModelFreeFlyer``, the vehicle (the paper's ``i = b``), unless the robot
was loaded with ``root="fixed"``. :func:`vmpin.load` (``loading.py``) and :func:`vmpin.mount`
(``mount.py``) make one; geometry (meshes) is loaded only when asked for. The viewer shows
one with ``vmpin.viewer.view(robot)``.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from .errors import UnknownFormulation
from .formulations import FORMULATIONS, Formulation
from .state import StateSpace, has_free_flyer_root


class Robot:
    """A Pinocchio model (joint 1 the vehicle) plus what vmpin knows of its source."""

    def __init__(self, model: pin.Model, *, name: str, source: str, path: Path | None = None,
                 package_dirs: tuple[str, ...] = (),
                 geometry: Callable[[pin.GeometryType], pin.GeometryModel | None] | None = None) -> None:
        self.model = model
        self.name = name
        self.source = source
        self.path = path
        self.package_dirs = list(package_dirs)
        self._geometry = geometry
        self._formulations: dict[str, Formulation] = {}
        #: Joints the loader found with no inertia behind them (M singular everywhere; ``load``).
        self.massless_joints: list[str] = []
        #: Joints ``load(massless="lock")`` removed (locked at their neutral position).
        self.locked_joints: list[str] = []

    def __repr__(self) -> str:
        return f"<Robot '{self.name}' nq={self.nq} nv={self.nv} links={len(self.links)} mass={self.mass:.4g} kg>"

    # --- model facts ------------------------------------------------------------------
    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    @cached_property
    def data(self) -> pin.Data:
        return self.model.createData()

    @cached_property
    def links(self) -> list[str]:
        """Body names carried by joints 1..njoints-1, in order (link 1 is the vehicle)."""
        first_body: dict[int, str] = {}
        for frame in self.model.frames:
            if frame.type == pin.FrameType.BODY and frame.parentJoint not in first_body:
                first_body[frame.parentJoint] = frame.name
        return [first_body.get(j, self.model.names[j]) for j in range(1, self.model.njoints)]

    @property
    def mass(self) -> float:
        return float(sum(inertia.mass for inertia in self.model.inertias))

    @property
    def has_free_flyer(self) -> bool:
        return has_free_flyer_root(self.model)

    @cached_property
    def state_space(self) -> StateSpace:
        return StateSpace(self.model)

    def random_state(self, rng: np.random.Generator | int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """A Pinocchio state ``(q, v)``: see :meth:`StateSpace.random_configuration`."""
        rng = np.random.default_rng(rng)
        return self.state_space.random_configuration(rng), self.state_space.random_velocity(rng)

    # --- geometry (lazy) --------------------------------------------------------------
    @cached_property
    def visual_model(self) -> pin.GeometryModel | None:
        return self._load_geometry(pin.GeometryType.VISUAL)

    @cached_property
    def collision_model(self) -> pin.GeometryModel | None:
        return self._load_geometry(pin.GeometryType.COLLISION)

    def _load_geometry(self, kind: pin.GeometryType) -> pin.GeometryModel | None:
        if self._geometry is None:
            return None
        try:
            geom = self._geometry(kind)
        except (RuntimeError, ValueError, OSError) as exc:
            warnings.warn(f"{self.source}: no {kind.name.lower()} geometry ({exc})", stacklevel=3)
            return None
        return geom if geom is not None and geom.ngeoms > 0 else None

    # --- formulations -----------------------------------------------------------------
    def formulations(self) -> list[str]:
        """Names of the registered formulations that apply to this robot (each class says,
        :meth:`Formulation.applies_to`), in the registry's order."""
        return [name for name, cls in FORMULATIONS.items() if cls.applies_to(self)]

    def formulation(self, name: str, **options: Any) -> Formulation:
        """The formulation ``name`` of this robot (one instance per name without options)."""
        cls = FORMULATIONS.get(name)
        if cls is None:
            raise UnknownFormulation(f"unknown formulation '{name}'; known: {', '.join(FORMULATIONS)}",
                                     name=name, known=list(FORMULATIONS))
        if not cls.applies_to(self):
            raise UnknownFormulation(f"formulation '{name}' needs a free-flyer base; {self.name} is fixed-base",
                                     name=name, known=self.formulations())
        if options:
            return cls(self, **options)
        if name not in self._formulations:
            self._formulations[name] = cls(self)
        return self._formulations[name]
