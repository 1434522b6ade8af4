"""Errors raised by vmpin, and the warnings it gives.

Every error a user can cause is a :class:`VmpinError` subclass whose message
names what was wrong and where, in one line, and whose attributes hold the same
data for a program. The CLI prints that line and exits with code 2; anything
else is an internal error (code 3). The warnings are ``UserWarning`` subclasses:
a model loads, but something about it deserves a look.
"""

from __future__ import annotations

from collections.abc import Sequence


class VmpinError(Exception):
    """Root of all vmpin errors caused by input (models, states, options)."""


class ModelNotFound(VmpinError):
    """A model source is neither a file, an example-robot-data name nor a bundled model."""


class InvalidModel(VmpinError):
    """A model file was refused before or by the parser.

    Attributes ``file``, ``element`` and ``value`` locate the problem.
    """

    def __init__(self, message: str, *, file: str | None = None,
                 element: str | None = None, value: object = None) -> None:
        self.file = file
        self.element = element
        self.value = value
        where = ": ".join(str(x) for x in (file, element) if x)
        super().__init__(f"{where}: {message}" if where else message)


class InvalidHydrodynamics(InvalidModel):
    """Hydrodynamic parameters that vmpin refuses: a non-positive-semidefinite added mass, damping
    that creates energy near rest or at every high speed, a negative volume, a link the model
    does not have, an unknown model type, a malformed number.

    Attributes (beside ``file``, ``element``, ``value``): ``link`` (the link named, or None) and
    ``state`` (the twist at which damping creates energy, or None).
    """

    def __init__(self, message: str, *, file: str | None = None, element: str | None = None,
                 value: object = None, link: str | None = None, state: object = None) -> None:
        self.link = link
        self.state = state
        super().__init__(message, file=file, element=element, value=value)


class InvalidState(VmpinError):
    """A configuration or velocity has the wrong shape, a NaN/inf, or a bad quaternion.

    Attributes: ``what`` (the vector's name, e.g. ``"q"``), ``index`` (the first offending
    entry), ``value`` (what was found there: the entry, the unit group, or the shape),
    ``joint`` (the joint whose unit group is off); None when they do not apply.
    """

    def __init__(self, message: str, *, what: str | None = None, index: int | None = None,
                 value: object = None, joint: str | None = None) -> None:
        self.what = what
        self.index = index
        self.value = value
        self.joint = joint
        super().__init__(message)


class SingularConfiguration(VmpinError):
    """A quantity is undefined at this configuration (e.g. T_Theta at pitch = +-pi/2), or a
    simulation reached a state where M is singular to working precision.

    Attributes (set by ``vmpin.simulate``, else None): ``time`` (seconds), ``q`` and ``v``
    (the state, formulation coordinates; ``state`` is the pair), ``sigma_min`` (of M),
    ``condition`` (of the Jacobi-scaled M), ``trajectory`` (the steps before it).
    """

    def __init__(self, message: str, *, time: float | None = None, q: object = None, v: object = None,
                 sigma_min: float | None = None, condition: float | None = None,
                 trajectory: object = None) -> None:
        self.time, self.q, self.v = time, q, v
        self.sigma_min, self.condition = sigma_min, condition
        self.trajectory = trajectory
        super().__init__(message)

    @property
    def state(self) -> tuple[object, object]:
        return self.q, self.v


class StepTooLarge(VmpinError):
    """A fixed-step simulation took a step its own error estimate says it cannot resolve
    (e.g. Euler-angle rates spiking near pitch = +-pi/2, or a stiff closed loop).

    Attributes: ``time``, ``q``, ``v`` (the state at the start of the step), ``error`` (the
    estimate), ``tolerance``, ``trajectory`` (the steps before it).
    """

    def __init__(self, message: str, *, time: float, q: object, v: object, error: float, tolerance: float,
                 trajectory: object = None) -> None:
        self.time, self.q, self.v = time, q, v
        self.error, self.tolerance = error, tolerance
        self.trajectory = trajectory
        super().__init__(message)

    @property
    def state(self) -> tuple[object, object]:
        return self.q, self.v


class ReferenceUnavailable(VmpinError):
    """An independent reference cannot express what a run simulates (Pinocchio's ``aba`` and a
    robot's fluid: an added mass's force depends on the acceleration).

    Attributes: ``terms`` (what it cannot express, e.g. ``["added mass", "damping"]``).
    """

    def __init__(self, message: str, *, terms: Sequence[str] = ()) -> None:
        self.terms = list(terms)
        super().__init__(message)


class SingularInertia(VmpinError):
    """The inertia matrix is singular: a joint has no inertia behind it.

    Attributes: ``joints`` (names of the joints with no inertia behind them, or moving
    together with none), ``source`` (the model's label).
    """

    def __init__(self, message: str, *, joints: Sequence[str] = (), source: str | None = None) -> None:
        self.joints = list(joints)
        self.source = source
        super().__init__(message)


class UnknownFormulation(VmpinError):
    """A formulation name that vmpin does not know, or one that does not apply to the robot;
    the message lists the known ones.

    Attributes: ``name`` (the name asked for), ``known`` (the names that would have been accepted).
    """

    def __init__(self, message: str, *, name: str | None = None, known: Sequence[str] = ()) -> None:
        self.name = name
        self.known = list(known)
        super().__init__(message)


class InvalidFormulation(VmpinError):
    """A user formulation does not follow the formulation protocol."""


class NonFiniteOutput(InvalidFormulation):
    """A formulation returned NaN or inf (``what``: which method, e.g. ``"coriolis"``).
    ``vmpin.check`` reports it as a failed verdict with the state, not as an error."""

    def __init__(self, message: str, *, what: str | None = None) -> None:
        self.what = what
        super().__init__(message)


class ViewerError(VmpinError):
    """The meshcat viewer could not start or render."""


class MissingDependency(VmpinError):
    """An optional package a feature needs is not installed (``--plot`` needs matplotlib); the
    message names the package and the install command."""


class InvalidOption(VmpinError, ValueError):
    """An option of a call or a command is out of range or of the wrong type (``samples``,
    ``seed``, a formulation's options, ``--plot``): a usage error, not a fault of the model.

    Attributes: ``option`` (its name as the caller wrote it), ``value`` (what was given).
    """

    def __init__(self, message: str, *, option: str | None = None, value: object = None) -> None:
        self.option = option
        self.value = value
        super().__init__(message)


# --- warnings ---------------------------------------------------------------------------
class VmpinWarning(UserWarning):
    """The root of every warning vmpin gives (``warnings.filterwarnings("error", category=vmpin.VmpinWarning)``
    turns them all into errors)."""


class SingularInertiaWarning(VmpinWarning):
    """A loaded model's M is singular (massless bodies behind a joint); see ``load(massless=...)``."""


class MissingMeshWarning(VmpinWarning):
    """A mesh file named by the model does not exist, or the model's geometry could not be
    loaded (dynamics still load)."""


class NonPhysicalInertiaWarning(VmpinWarning):
    """An inertia breaks the triangle inequality (refused with ``strict=True``)."""


class NameConflictWarning(VmpinWarning):
    """:func:`vmpin.mount` renamed an arm's joints or frames that the vehicle also uses
    (``Robot.renamed`` maps the new names back)."""


class HydrodynamicsWarning(VmpinWarning):
    """Hydrodynamic parameters were read, but something about them deserves a look: an added
    mass that was not symmetric (symmetrized), damping that creates energy at some speeds (the
    state is in the message), a formula of the source that looks wrong, values the source ignores."""


class ModelWarning(VmpinWarning):
    """Part of a model file was not used (an SRDF's rotor parameters that could not be read, a
    joint locked at a value): the model loads without it, as the message says."""


class ViewerWarning(VmpinWarning):
    """The viewer showed less than asked (geometries meshcat could not draw, a run shown on
    another robot)."""
