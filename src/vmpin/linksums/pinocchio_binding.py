"""The one object through which the link-sum engine reads Pinocchio's buffers in place:
:class:`PinocchioBinding`. Pinocchio's forward kinematics are the route for every joint type,
and the reference the compiled kinematics (``compiled_kinematics.py``) is tested against.

One call, ``pin.computeJointJacobians(model, data, q)`` (or
``computeJointJacobiansTimeVariation`` when ``dJ`` is needed from Pinocchio), leaves the
world Jacobian in ``data.J`` (a numpy view of Pinocchio's buffer) and the placements in
``data.oMi``, a ``std::vector`` of ``SE3``. Reading that vector element by element costs
~1.5 us per joint (a Python object each). Pinocchio's bindings return
``data.oMi[i].rotation`` and ``.translation`` as views into the vector itself, whose
elements are contiguous: 96 bytes each, the rotation column-major (9 floats), then the
translation (3). :func:`placement_view` builds one strided numpy view over all of them,
but only after checking that layout (addresses of every element, and values at two
configurations against element access); when a build differs, :meth:`placements`
copies element by element instead. Either way the numbers are Pinocchio's.

No second model and no second ``pin.Data``: the ``data`` passed in (the robot's own,
shared by its formulations) is the only Pinocchio memory used. The Pinocchio route's kernels
read the placements, ``data.J`` and ``data.dJ`` at their addresses, which
:meth:`PinocchioBinding.bind` writes into the tables (``layout.OMI_ADDRESS``) after checking
their shapes and layout; the binding keeps the arrays alive (the engine holds the binding).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from . import layout

#: Bytes of one ``SE3`` in ``data.oMi`` and of its rotation (9 doubles before the translation).
SE3_BYTES, ROTATION_BYTES = 96, 72


def _address(a: np.ndarray) -> int:
    return a.__array_interface__["data"][0]


def placement_view(model: pin.Model, data: pin.Data) -> np.ndarray | None:
    """A read-only ``(njoints, 12)`` view of ``data.oMi`` (rotation column-major, translation),
    updated in place by every Pinocchio pass on ``data``; None when the layout is not the
    one checked for. Keep ``data`` alive as long as the view."""
    first = data.oMi[0].rotation
    if first.dtype != np.float64 or first.strides != (8, 24) or first.flags.owndata:
        return None
    start = _address(first)
    for i in range(model.njoints):
        M = data.oMi[i]
        if _address(M.rotation) != start + SE3_BYTES * i or _address(M.translation) != start + SE3_BYTES * i \
                + ROTATION_BYTES:
            return None
    view = np.lib.stride_tricks.as_strided(first, shape=(model.njoints, 12), strides=(SE3_BYTES, 8),
                                           writeable=False)
    rng = np.random.default_rng(0)
    for _ in range(2):              # two configurations: the view follows Pinocchio's passes
        q = pin.integrate(model, pin.neutral(model), rng.uniform(-1.0, 1.0, model.nv))
        pin.forwardKinematics(model, data, q)
        if not np.array_equal(view, element_copy(data)):
            return None
    return view


def element_copy(data: pin.Data) -> np.ndarray:
    """``(njoints, 12)`` copy of ``data.oMi``, element by element (the portable way)."""
    return np.array([np.concatenate([M.rotation.ravel(order="F"), M.translation]) for M in data.oMi])


class PinocchioBinding:
    """Placements and world Jacobians of ``model`` from Pinocchio's own passes on ``data``, as
    views of its buffers (:attr:`rows`, :attr:`J`, :attr:`dJ`), and their addresses for the kernels
    (:meth:`bind`)."""

    def __init__(self, model: pin.Model, data: pin.Data) -> None:
        self.model, self.data = model, data
        self.view = placement_view(model, data)
        #: (njoints, 12) placements of the last pass at a fixed address: the view, or (another layout)
        #: a copy that :meth:`update` refreshes
        self.rows = self.view if self.view is not None else element_copy(data)
        # views of Pinocchio's buffers, updated in place; (6, nv) also for nv = 1, where the
        # bindings return a (6,) vector
        self.J, self.dJ = data.J.reshape(6, model.nv), data.dJ.reshape(6, model.nv)
        if not (np.shares_memory(self.J, data.J) and np.shares_memory(self.dJ, data.dJ)):
            raise RuntimeError("Pinocchio's data.J is not a view of its buffer: the kinematics would go stale")

    @property
    def bulk(self) -> bool:
        """Whether placements are read through the strided view (else element by element)."""
        return self.view is not None

    def update(self, q: np.ndarray, v: np.ndarray | None = None) -> None:
        """One pass at a checked ``q``: ``computeJointJacobians``, or with ``v``
        ``computeJointJacobiansTimeVariation`` (``dJ`` too)."""
        if v is None:
            pin.computeJointJacobians(self.model, self.data, q)
        else:
            pin.computeJointJacobiansTimeVariation(self.model, self.data, q, v)
        if self.view is None:
            self.rows[:] = element_copy(self.data)

    def placements(self) -> np.ndarray:
        """``(njoints, 12)`` placements of the last pass (the view, or a copy)."""
        return self.rows

    def bind(self, ints: np.ndarray) -> None:
        """Write the addresses of :attr:`rows` ((njoints, 12), C-contiguous), :attr:`J` and :attr:`dJ`
        ((6, nv), Fortran-contiguous) into the tables ``ints`` (``layout.OMI_ADDRESS``, ``J_ADDRESS``,
        ``DJ_ADDRESS``): the Pinocchio route's kernels read them there, so this binding (and its
        ``data``) must live as long as ``ints`` is used."""
        n, nv = int(ints[layout.N]), int(ints[layout.NV])
        rows = self.rows
        if rows.shape != (n + 1, 12) or not rows.flags.c_contiguous or rows.dtype != np.float64:
            raise ValueError("placements must be a C-contiguous float64 (njoints, 12) array")
        for M in (self.J, self.dJ):
            if M.shape != (6, nv) or not M.flags.f_contiguous or M.dtype != np.float64:
                raise ValueError("J and dJ must be Fortran-contiguous float64 (6, nv) arrays")
        ints[layout.OMI_ADDRESS] = _address(rows)
        ints[layout.J_ADDRESS], ints[layout.DJ_ADDRESS] = _address(self.J), _address(self.dJ)
