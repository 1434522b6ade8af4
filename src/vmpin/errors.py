"""Errors raised by vmpin.

Every error a user can cause is a :class:`VmpinError` subclass whose message
names what was wrong and where, in one line. The CLI prints that line and
exits with code 2; anything else is an internal error (code 3).
"""

from __future__ import annotations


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


class InvalidState(VmpinError):
    """A configuration or velocity has the wrong shape, a NaN/inf, or a bad quaternion."""


class SingularConfiguration(VmpinError):
    """A quantity is undefined at this configuration (e.g. T_Theta at pitch = +-pi/2)."""


class SingularInertia(VmpinError):
    """The inertia matrix is singular: a joint has no inertia behind it."""


class UnknownFormulation(VmpinError):
    """A formulation name that vmpin does not know; the message lists the known ones."""


class InvalidFormulation(VmpinError):
    """A user formulation does not follow the formulation protocol."""


class ViewerError(VmpinError):
    """The meshcat viewer could not start or render."""
