"""A vehicle-manipulator as vmpin holds it: a Pinocchio model plus what vmpin knows of its source.

Joint 1 is a ``JointModelFreeFlyer``, the vehicle (the paper's ``i = b``), unless the robot
was loaded with ``root="fixed"``. :func:`vmpin.load` (``loading.py``) and :func:`vmpin.mount`
(``mounting.py``) make one; geometry (meshes) is loaded only when asked for. The viewer shows
one with ``vmpin.viewer.view(robot)``.

Besides the model a Robot keeps what loading did to it: ``notes`` (one line each: composite
joints split, mimic joints coupled, an example-robot-data name resolved), ``split_joints``
(``composite.py``), ``renamed`` (names that :func:`vmpin.mount` prefixed, new -> original) and
``mimic`` (``mimic.py``): with mimic joints, ``nq``/``nv`` count the independent coordinates,
``model.nq``/``model.nv`` Pinocchio's, and every formulation is reduced by ``G``
(``formulations/reduced.py``). ``robot.hydrodynamics`` holds the fluid's parameters
(or None); ``robot.environment`` binds them, with gravity, to the model for the formulations.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from .composite import Split, composite_joints, split_composite_joints, split_note
from ..dynamics import Environment, Hydrodynamics
from ..dynamics.readers.python_dict import from_dict
from ..dynamics.readers.lumped_masses import link_masses
from ..dynamics.thrusters import Thruster, vehicle_matrix
from ..errors import InvalidHydrodynamics, InvalidOption, MissingMeshWarning, UnknownFormulation
from ..formulations import FORMULATIONS, Formulation
from ..formulations.reduced import MimicReduced
from .mimic import MimicJoint, MimicMap
from ..options import generator, keyword_options
from ..state import StateSpace, has_free_flyer_root


class Robot:
    """A Pinocchio model (joint 1 the vehicle) plus what vmpin knows of its source."""

    def __init__(self, model: pin.Model, *, name: str, source: str, path: Path | None = None,
                 package_dirs: tuple[str, ...] = (),
                 geometry: Callable[[pin.GeometryType], pin.GeometryModel | None] | None = None,
                 notes: Sequence[str] = (), mimic_joints: Sequence[MimicJoint] = (),
                 split_joints: Sequence[Split] = (), renamed: Mapping[str, str] | None = None,
                 hydrodynamics: Hydrodynamics | dict | None = None) -> None:
        notes, split_joints = list(notes), list(split_joints)
        if composite_joints(model):                 # a model built by hand: the formulations need simple joints
            model, more = split_composite_joints(model)
            notes.append(split_note(more))
            split_joints += more
        self.model = model
        self.name = name
        self.source = source
        self.path = path
        self.package_dirs = list(package_dirs)
        self._geometry = geometry
        self._formulations: dict[str, Formulation] = {}
        #: What loading did to the model, one line each (shown by ``vmpin check``).
        self.notes: list[str] = notes
        #: Composite joints of the parsed model, each split into simple joints (``composite.py``).
        self.split_joints: list[Split] = split_joints
        #: Names changed by :func:`vmpin.mount` on a conflict: new name -> original name.
        self.renamed: dict[str, str] = dict(renamed or {})
        #: The mimic constraints (``mimic.py``), or None.
        self.mimic: MimicMap | None = MimicMap(model, mimic_joints, source) if mimic_joints else None
        self._environment: Environment | None = None
        self.hydrodynamics = hydrodynamics
        #: Joints the loader found with no inertia behind them (M singular everywhere; ``load``).
        self.massless_joints: list[str] = []
        #: Joints ``load(massless="lock")`` removed (locked at their neutral position).
        self.locked_joints: list[str] = []
        #: The thrusters (``dynamics/thrusters.py``): actuators whose joints the loader locked.
        self.thrusters: list[Thruster] = []

    def __repr__(self) -> str:
        return f"<Robot '{self.name}' nq={self.nq} nv={self.nv} links={len(self.links)} mass={self.mass:.4g} kg>"

    # --- model facts ------------------------------------------------------------------
    @property
    def nq(self) -> int:
        """Configuration size: Pinocchio's, less the mimic joints' coordinates."""
        return self.model.nq - (self.mimic.count if self.mimic else 0)

    @property
    def nv(self) -> int:
        """Degrees of freedom: Pinocchio's, less the mimic joints'."""
        return self.model.nv - (self.mimic.count if self.mimic else 0)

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

    def parameters(self) -> "Parameters":  # noqa: F821 - vmpin.identification.parameters.Parameters
        """The parameters ``theta`` (ten per body, Pinocchio's order; rotor inertias; in water the
        fluid's added mass, damping and buoyancy: ``identification/fluid_parameters.py``), named:
        ``Y theta = M a_r + C v_r + D v_r + g`` for every formulation's :meth:`regressor`."""
        from ..identification.parameters import parameters_of

        return parameters_of(self.model, self.environment)

    def base_parameters(self, formulation: str = "body", *, samples: int | None = None, seed: int = 0):
        """The identifiable combinations of :meth:`parameters` in the equations of motion
        (``identification/base_parameters.py``): the regressor ``Y(q, v, v, a)`` stacked at
        random states of ``formulation``. (With ``v_r != v`` a factorization's ``C v_r`` can
        depend on more parameters than the torques do.)"""
        from ..identification.base_parameters import base_parameters

        f = self.formulation(formulation) if isinstance(formulation, str) else formulation
        p = len(self.parameters())
        count = samples if samples is not None else max(20, 4 * p // max(f.nv, 1))
        rng = np.random.default_rng(seed)
        rows = []
        for _ in range(count):
            q, v = f.random_state(rng)
            rows.append(f.regressor(q, v, v, rng.normal(size=f.nv)))
        return base_parameters(np.vstack(rows), self.parameters().names)

    def thruster_matrix(self, q: np.ndarray | None = None) -> np.ndarray:
        """The 6 x n thrust configuration matrix: the wrench (force then moment, Pinocchio's
        order) of each unit thrust on the vehicle, in its body frame, at Pinocchio's ``q``
        (the neutral configuration by default: thrusters on the vehicle do not depend on it)."""
        if not self.has_free_flyer:
            raise InvalidOption(f"{self.name}: a thruster matrix on the vehicle needs a free-flyer base",
                                option="thrusters")
        q = self.neutral() if q is None else self.state_space.check_q(q)
        return vehicle_matrix(self.model, self.data, self.thrusters, q)

    @property
    def mass(self) -> float:
        return float(sum(inertia.mass for inertia in self.model.inertias))

    @property
    def has_free_flyer(self) -> bool:
        return has_free_flyer_root(self.model)

    @cached_property
    def state_space(self) -> StateSpace:
        return StateSpace(self.model)

    def neutral(self) -> np.ndarray:
        """Pinocchio's neutral configuration; with mimic joints, their coordinates set from the
        joints they mimic (their offsets)."""
        return self._constrained_q(pin.neutral(self.model))

    def random_configuration(self, rng: np.random.Generator) -> np.ndarray:
        """A Pinocchio ``q`` (:meth:`StateSpace.random_configuration`) that keeps the mimic constraints."""
        return self._constrained_q(self.state_space.random_configuration(rng))

    def random_state(self, rng: np.random.Generator | int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """A Pinocchio state ``(q, v)``: see :meth:`StateSpace.random_configuration`; with mimic
        joints, one that keeps their constraints."""
        rng = generator(rng)
        q, v = self.random_configuration(rng), self.state_space.random_velocity(rng)
        if self.mimic is None:
            return q, v
        red = self.mimic.reduction()
        return q, red.expand_v(red.reduce_v(v))

    def pinocchio_velocity(self, v: np.ndarray) -> np.ndarray:
        """Pinocchio's velocity (``model.nv``) of ``nv`` independent velocities: ``G v`` with mimic
        joints, else ``v`` itself."""
        return v if self.mimic is None else self.mimic.reduction().expand_v(v)

    def _constrained_q(self, q: np.ndarray) -> np.ndarray:
        if self.mimic is None:
            return q
        red = self.mimic.reduction()
        return red.expand_q(red.reduce_q(q))

    # --- the environment: gravity and the fluid ---------------------------------------------
    @property
    def hydrodynamics(self) -> Hydrodynamics | None:
        """The fluid's per-link parameters, density and current (None: a rigid body in vacuum).
        Edit it in place (``set_link``, ``update``, ``current``, ``fluid_density``) or assign a
        :class:`~vmpin.dynamics.Hydrodynamics`, a dict (``dynamics/readers/python_dict.py``) or None."""
        return self._hydrodynamics

    @hydrodynamics.setter
    def hydrodynamics(self, value: Hydrodynamics | dict | None) -> None:
        if isinstance(value, dict):
            value = from_dict(value, link_masses(self.model))
        if value is not None and not isinstance(value, Hydrodynamics):
            raise InvalidHydrodynamics(f"hydrodynamics must be a Hydrodynamics, a dict or None, got "
                                       f"{type(value).__name__}")
        environment = Environment(self.model, value, self.data)            # checks the link names now
        self._hydrodynamics, self._environment = value, environment
        #: False while ``hydrodynamics`` is None (a rigid body in vacuum): a plain attribute, set here
        #: only, which the formulations read on every M and C (the property costs ~0.1 us a read)
        self.in_fluid = value is not None

    @property
    def environment(self) -> Environment:
        """Gravity and hydrodynamics bound to the model (rebuilt after every edit)."""
        if not self._environment.is_current(self.model, self._hydrodynamics):
            self._environment = Environment(self.model, self._hydrodynamics, self.data)
        return self._environment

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
            warnings.warn(f"{self.source}: no {kind.name.lower()} geometry ({exc})", MissingMeshWarning, stacklevel=3)
            return None
        return geom if geom is not None and geom.ngeoms > 0 else None

    # --- formulations -----------------------------------------------------------------
    def formulations(self) -> list[str]:
        """Names of the registered formulations that apply to this robot (each class says,
        :meth:`Formulation.applies_to`), in the registry's order."""
        return [name for name, cls in FORMULATIONS.items() if cls.applies_to(self)]

    def formulation(self, name: str, **options: Any) -> Formulation:
        """The formulation ``name`` of this robot (one instance per name without options).

        ``options`` go to the formulation's constructor; one it does not take is an
        :class:`~vmpin.errors.InvalidOption` that lists those it does."""
        cls = FORMULATIONS.get(name)
        if cls is None:
            raise UnknownFormulation(f"unknown formulation '{name}'; known: {', '.join(FORMULATIONS)}",
                                     name=name, known=list(FORMULATIONS))
        if not cls.applies_to(self):
            raise UnknownFormulation(f"formulation '{name}' needs a free-flyer base; {self.name} is fixed-base "
                                     f"(these apply: {', '.join(self.formulations())})",
                                     name=name, known=self.formulations())
        if options:
            keyword_options(cls, options, f"formulation '{name}'")
            return self._constrained(cls(self, **options))
        if name not in self._formulations:
            self._formulations[name] = self._constrained(cls(self))
        return self._formulations[name]

    def _constrained(self, f: Formulation) -> Formulation:
        """``f`` on the independent coordinates when the robot has mimic joints."""
        return MimicReduced(f) if self.mimic is not None else f
