"""The paper's per-link objects: ``P_i``, ``Pdot_i``, ``I_i``, ``h_i``, ``W_i``, and the sums over
links that M and C are made of.

``P_i(q)`` (eq. 19) maps the velocity ``v = [nu_b^b; qdot]`` to the twist of link ``i`` in
its own frame; it is Pinocchio's joint Jacobian in ``LOCAL`` frame. Link ``i`` is the body
carried by joint ``i`` (``i = 1`` is the vehicle); ``I_i`` its 6x6 inertia in the joint frame.

The link inertias are an input (:class:`LinkKinematics` ``inertias=``, or
:meth:`LinkKinematics.set_inertias`): any symmetric 6x6 per link, by default the rigid
bodies' ``model.inertias[i].matrix()``; a fluid's added mass ``A_i`` enters as ``I_i + A_i``
and every sum below (M, C, Mdot) and the momenta ``h_i = I_i P_i v`` use it.

Three routes compute the same numbers (``docs/performance.md``):

- ``"compiled"``: forward kinematics and the sums in compiled code (``compiled_kinematics.py``,
  ``compiled_sums.py``), for models whose joints the kernel knows (free-flyer, revolute,
  continuous, prismatic, spherical, planar, translation);
- ``"pinocchio"``: Pinocchio's kinematics (one pass on the robot's own ``pin.Data``, placements
  read in bulk: ``pinocchio_binding.py``; ``forwardKinematics`` when every joint's motion
  subspace is constant, the kernel then forming J from each joint's ``S``, else
  ``computeJointJacobians``, ``...TimeVariation`` for the sums), then the compiled sums:
  every joint type;
- ``"numpy"``: Pinocchio's kinematics, then the sums in numpy (``numpy_twin.py``) on the same
  tables: the readable twin, and what runs without numba.

The route is chosen once (``routes.choose``, when the model's tables are built) and its paths
made once (``routes.build``): every entry point below is one call of them.

:meth:`LinkKinematics.compute_reference` asks Pinocchio for each link's ``LOCAL`` Jacobian
and its time variation one at a time: the straightforward route, kept for the tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..kernels.velocity_change import GIVEN, NONE
from ..spatial import motion_cross
from ..state import StateSpace
from . import layout, model_tables, numpy_twin, routes
from .layout import PASS_NEEDED, PASSED, PASSED_NORMALIZED, RENORMALIZE
from .model_tables import rigid_inertias  # noqa: F401 - part of this module's API
from .pinocchio_binding import PinocchioBinding
from .routes import ROUTES  # noqa: F401 - part of this module's API

_NO_CHANGE = np.zeros((0, 6, 6))
_FLOAT = np.dtype(np.float64)
#: Largest |I - I^T| / |I| of an input link inertia (round-off of a user's sum I + A).
SYMMETRY_TOLERANCE = 1e-12


@dataclass
class LinkState:
    """Per-link quantities at one state, stacked over links 1..n (axis 0)."""

    P: np.ndarray        #: (n, 6, nv) eq. (19)
    Pdot: np.ndarray     #: (n, 6, nv), zero when no velocity was given
    twist: np.ndarray    #: (n, 6) body twists P_i v


class LinkKinematics:
    """:class:`LinkState` and the sums over links (M, C, Mdot) for one Pinocchio model.

    ``inertias`` (n, 6, 6): the link inertias in the joint frames (default: the model's rigid
    bodies); ``armature`` (nv,): added to M's diagonal (default none); ``data``: the
    ``pin.Data`` Pinocchio's passes write into (default: a new one; formulations pass the
    robot's, so a robot holds one); ``route``: ``"auto"`` (compiled when numba is there and
    every joint is one the kernel knows, else ``"pinocchio"``; ``"numpy"`` without numba) or
    one of :data:`ROUTES` to force it.
    """

    def __init__(self, model: pin.Model, inertias: np.ndarray | None = None, *, armature: np.ndarray | None = None,
                 data: pin.Data | None = None, space: StateSpace | None = None, route: str = "auto") -> None:
        self.model = model
        self.data = model.createData() if data is None else data
        self.space = StateSpace(model) if space is None else space
        self.links = list(range(1, model.njoints))
        n, nv = len(self.links), model.nv
        self.n, self.nv = n, nv
        built = model_tables.build(model, self.data, self.space, armature, route)
        self.route, self.origin, self.dj_from_pinocchio = built.route, built.origin, built.dj_from_pinocchio
        #: the Pinocchio route's pass is ``pin.forwardKinematics``: every joint's S is constant, and the
        #: kernel forms J from the placements (``layout.J_FROM_SUBSPACES``); else ``computeJointJacobians``
        self.j_from_subspaces = built.j_from_subspaces
        #: Pinocchio's buffers, read in place; on the Pinocchio route its kernels read them at their addresses
        self.pinocchio = PinocchioBinding(model, self.data)
        if built.route == "pinocchio":
            self.pinocchio.bind(built.ints)
        #: ``[q]``, the q object of the last Pinocchio-route call: a hint that the kernel's tables may
        #: hold it (the kernel compares the values), so that a call at the same q runs no pass
        self._last_q: list = [None]
        self._owner, self._support_t = built.owner, built.support_t
        self._ints, self._buf = built.ints, built.buf
        #: the tables every route reads and writes, by name (``layout.Views``)
        self.tables = layout.views(self._ints, self._buf)
        self._mask = built.support_t.T[:, None, :]
        self._composite = numpy_twin.CompositeSums(built.support_t, built.owner,
                                                   np.array([model.parents[i] - 1 for i in self.links]))
        self._square = (nv, nv)
        #: the numpy route's M is Pinocchio's CRBA while the link inertias are the model's rigid bodies
        self._crba_exact = np.array_equal(self.tables.armature, np.asarray(model.armature, dtype=float))
        #: the shortest path to M, the sums, or both on this route (``routes.py``): what the methods call
        self.fast: routes.FastPaths = routes.build(self)
        if inertias is not None:
            self.set_inertias(inertias)

    def __reduce_ex__(self, protocol):
        """Not copied or pickled: the Pinocchio route's kernels read this object's ``pin.Data`` at
        addresses kept in its tables (``layout.OMI_ADDRESS``), which a copy would still point at."""
        raise TypeError(f"{type(self).__name__} cannot be copied or pickled: build another from the model")

    # --- the link inertias (the seam for added mass) ------------------------------------------
    @property
    def _inertias(self) -> np.ndarray:
        return self.tables.link_inertias

    @property
    def inertias(self) -> np.ndarray:
        """``I_i`` (n, 6, 6) in the joint frames, as the sums use them (a read-only copy)."""
        out = self._inertias.copy()
        out.flags.writeable = False
        return out

    def set_inertias(self, inertias: np.ndarray) -> None:
        """Use ``inertias`` (n, 6, 6), symmetric (to round-off), finite, in the joint frames."""
        I = numpy_twin.checked_inertias(inertias, [self.model.names[i] for i in self.links], SYMMETRY_TOLERANCE)
        self.tables.link_inertias[:] = I
        layout.link_ints(self._ints)[:, layout.RIGID] = 0    # the general 6x6 form from now on
        self._crba_exact = False
        self._buf[self._ints[layout.KEY]] = 0.0            # world inertias are stale

    # --- the state check and Pinocchio's pass -------------------------------------------------
    def _checked(self, q: object, v: object | None) -> tuple[np.ndarray, np.ndarray | None]:
        """``(q, v)`` checked (``vmpin.InvalidState`` says what is wrong), as the kernels take them."""
        return _plain(self.space.check_q(q)), None if v is None else _plain(self.space.check_v(v))

    def _pinocchio_pass(self, q: np.ndarray, v: np.ndarray | None) -> None:
        """Pinocchio's pass at a checked state (``v`` only when its dJ is needed)."""
        self.pinocchio.update(q, v if self.dj_from_pinocchio else None)

    def _given_rest(self, status: int, call, q: object, v: object) -> None:
        """The rest of a Pinocchio-route call whose first try ended in ``status`` (not 0; -1 when
        Pinocchio or the kernel's types refused the input): the pass the kernel asks for, or the
        checked path, which says what is wrong with the state (``vmpin.InvalidState``).
        ``call(q, v, mode)`` runs the kernel (``entry_points._given_state``)."""
        if status == PASS_NEEDED:
            status = self._given_try(call, q, v)
        if status not in (0, RENORMALIZE):    # refused: checked, then as the kernel takes it
            q, v = self._checked(q, v)
            status = self._given_try(call, q, v)
        if status == RENORMALIZE:          # a unit group off by more than round-off
            self._pinocchio_pass(self.tables.normalized_q, v)
            status = call(q, v, PASSED_NORMALIZED)
        if status != 0:
            raise AssertionError("a checked state was refused by the link kernel")
        self._last_q[0] = q

    def _given_try(self, call, q: object, v: object) -> int:
        """Pinocchio's pass on ``q`` as given, then the kernel; -1 when either refuses the input."""
        try:
            self._pinocchio_pass(q, v)
            return call(q, v, PASSED)
        except Exception:                           # noqa: BLE001 - the checked path says what is wrong
            return -1

    # --- the per-link objects (eq. 19) ------------------------------------------------------------
    def _kinematics(self, q: np.ndarray, v: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Placements (n, 12) and Jacobian (6, nv) at a checked ``q`` (copies): compiled, in the origin
        link's frame (``compiled_kinematics.py``) and about its origin; else Pinocchio's (world).
        Either is a fixed frame: ``compute`` gives the same per-link objects."""
        if self.route == "compiled":
            from . import entry_points

            if entry_points.kinematics(q, self._ints, self._buf) != 0:
                raise AssertionError("a checked q was refused by the kinematics kernel")
            oM = self.tables.placements.copy()
            J = self.tables.jacobian.T.copy()           # each column at its joint: about the origin link's origin
            J[:3] += np.cross(oM[self._owner, 9:], J[3:].T).T
            return oM, J
        self._pinocchio_pass(q, v)
        return self.pinocchio.placements()[1:].copy(), np.array(self.pinocchio.J)

    def _world(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``X_i``, ``J``, ``dJ`` and the world twists ``nu_i`` at a checked state."""
        oM, J = self._kinematics(q, v)
        nu = numpy_twin.twists(J, v, self._support_t)
        if self.dj_from_pinocchio:
            dJ = np.array(self.pinocchio.dJ)
        else:
            dJ = numpy_twin.jacobian_rate(J, nu, self._owner)
        return numpy_twin.inverse_actions(oM), J, dJ, nu

    def compute(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """``P_i``, ``Pdot_i``, twists at ``(q, v)`` (checked): ``P_i = X_i J_i``,
        ``Pdot_i = X_i dJ_i - (P_i v) x P_i`` with ``X_i = Ad(oM_i^-1)``."""
        v0 = np.zeros(self.nv) if v is None else v
        X, J, dJ, _ = self._world(q, v0)
        P = X @ (J * self._mask)
        if v is None:
            return LinkState(P, np.zeros_like(P), np.zeros(P.shape[:2]))
        twist = P @ v
        Pdot = X @ (dJ * self._mask) - motion_cross(twist) @ P
        return LinkState(P, Pdot, twist)

    def compute_reference(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """Straightforward route: Pinocchio's LOCAL Jacobian and its time variation per link."""
        model, data = self.model, self.data
        v0 = np.zeros(model.nv) if v is None else v
        pin.computeJointJacobiansTimeVariation(model, data, q, v0)
        P = np.array([pin.getJointJacobian(model, data, i, pin.LOCAL) for i in self.links])
        Pdot = np.array([pin.getJointJacobianTimeVariation(model, data, i, pin.LOCAL) for i in self.links])
        return LinkState(P, Pdot, P @ v0)

    # --- the entry points, one per quantity: M, the sums (C, Mdot), both, and stacks of them ----------
    def _give(self, T: np.ndarray | None) -> int:
        """The change code of the kernels for ``T`` (None: none), ``T`` copied into the tables."""
        if T is None:
            return NONE
        self.tables.change[:len(T)] = T
        return GIVEN

    def inertia(self, q: object, T: np.ndarray | None = None) -> np.ndarray:
        """``M = sum_i P_i^T I_i P_i + diag(armature)`` (eq. 6), or with ``T`` (``T[0] = T_b`` of a
        velocity change ``v_body = blockdiag(T_b, I) v'``) ``T^T M T``. ``q`` is checked in the same
        call (a bad one goes through :class:`StateSpace`'s check, which says what is wrong)."""
        return self.fast.inertia(q, self._give(T))

    def sums(self, q: object, v: object, kind: int, Tb: np.ndarray | None = None, Tb_dot: np.ndarray | None = None,
             *, T: np.ndarray | None = None) -> np.ndarray:
        """``sum_i J_i'^T (oI_i dJ_i' - B_i J_i')`` (nv x nv, a new array) with ``B_i`` of ``kind``
        (``layout.BODY``: the paper's C, ``NEWTON_EULER``, ``MDOT_HALF``: Mdot = A + A^T) and
        ``J' = J T`` for ``T = blockdiag(Tb, I)`` (``Tb``, ``Tb_dot``, or both stacked in ``T``), plus
        the armature's ``T^T diag(a) Tdot``: ``T^T (C T + M Tdot)``. ``v`` is Pinocchio's (body)
        velocity; ``q``, ``v`` are checked as in :meth:`inertia`."""
        if T is None and Tb is not None:
            T = np.stack([Tb, Tb_dot])
        return self.fast.sums(q, v, kind, self._give(T))

    def inertia_and_sums(self, q: object, v: object, kind: int, T: np.ndarray | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
        """``(inertia(q, T), sums(q, v, kind, T=T))`` in one call (one compiled dispatch, one
        Pinocchio pass on the Pinocchio route); checked as they are."""
        return self.fast.dynamics(q, v, kind, self._give(T))

    def inertia_batch(self, qs, change: int = NONE) -> np.ndarray | None:
        """``(k, nv, nv)`` M (or with ``change`` that formulation's ``T^T M T``) at each configuration of
        ``qs``, one compiled call for the stack on the compiled route. With ``change`` None when
        the route does not compute it or a state is refused (the formulation's checks say why);
        else one :meth:`inertia` per configuration, which checks and says what is wrong."""
        Q = _stack(qs)
        if Q is not None:
            out = self.fast.inertia_batch(Q, change)
            if out is not None:
                return out
        if change != NONE:
            return None
        return np.array([self.inertia(q) for q in qs]).reshape((len(qs),) + self._square)

    def sums_batch(self, qs, vs, kind: int, change: int = NONE) -> np.ndarray | None:
        """``(k, nv, nv)`` sums of ``kind`` at each state ``(qs[k], vs[k])``, one compiled call for the
        stack on the compiled route; ``change`` and ``None`` as in :meth:`inertia_batch`."""
        Q, V = _stack(qs), _stack(vs)
        if Q is not None and V is not None and len(Q) == len(V):
            out = self.fast.sums_batch(Q, V, kind, change)
            if out is not None:
                return out
        if change != NONE:
            return None
        return np.array([self.sums(q, v, kind) for q, v in zip(qs, vs, strict=True)]).reshape(
            (len(qs),) + self._square)

    def inertia_difference_batch(self, qa, qb, denominators, change: int = NONE) -> np.ndarray | None:
        """``(inertia_batch(qa) - inertia_batch(qb)) / denominators[:, None, None]`` with ``change``, in
        one compiled call on the compiled route (one stack written, the same numbers), else from the
        two stacks; None as in :meth:`inertia_batch`."""
        A, B = _stack(qa), _stack(qb)
        d = np.ascontiguousarray(denominators, dtype=float)
        if A is not None and B is not None and len(A) == len(B) == len(d) and self.fast.inertia_difference_batch:
            out = self.fast.inertia_difference_batch(A, B, d, change)
            if out is not None:
                return out
        first = self.inertia_batch(qa, change)
        second = None if first is None else self.inertia_batch(qb, change)
        if second is None:
            return None
        first -= second
        first /= d[:, None, None]
        return first

    # --- one compiled call from another formulation's own (q, v) ---------------------------------
    def changed_inertia(self, q: object, change: int) -> np.ndarray | None:
        """``T^T M T`` for the velocity change ``change`` (``vmpin.kernels.velocity_change.CHANGES``)
        at that formulation's ``q``, in one compiled call; None when the route does not compute it
        (only the compiled one does) or the kernel refuses the state (the formulation's own checks
        then say why)."""
        return self.fast.inertia(q, change) if self.fast.computes_changes else None

    def changed_sums(self, q: object, v: object, kind: int, change: int) -> np.ndarray | None:
        """The sums of ``kind`` for the velocity change ``change`` at that formulation's ``(q, v)``,
        in one compiled call; None as in :meth:`changed_inertia`."""
        return self.fast.sums(q, v, kind, change) if self.fast.computes_changes else None

    def changed_dynamics(self, q: object, v: object, kind: int, change: int
                         ) -> tuple[np.ndarray, np.ndarray] | None:
        """:meth:`changed_inertia` and :meth:`changed_sums` in one compiled call; None as they are."""
        return self.fast.dynamics(q, v, kind, change) if self.fast.computes_changes else None

    # --- the numpy route (routes.numpy): the twin on the same tables ------------------------------
    def _change(self, change: int) -> np.ndarray:
        """``T`` of a change code ``NONE`` or ``GIVEN`` (in the tables), as the twin takes it."""
        return _NO_CHANGE if change == NONE else self.tables.change

    def _load(self, with_dJ: bool) -> None:
        """Pinocchio's last pass into the tables, as the kernels load it (``numpy_twin.load``)."""
        oM, J, dJ = numpy_twin.at_joints(self.pinocchio.placements()[1:], np.array(self.pinocchio.J),
                                         np.array(self.pinocchio.dJ) if with_dJ else None, self.origin, self._owner)
        numpy_twin.load(self._composite, self.tables, oM, J, dJ)

    def _numpy_inertia(self, q: object, change: int) -> np.ndarray:
        """The numpy twin of ``entry_points.inertia``: checked, Pinocchio's pass, the sums."""
        q = self.space.check_q(q)
        T = self._change(change)
        if self._crba_exact:                        # rigid links, the model's armature: Pinocchio's CRBA
            M = pin.crba(self.model, self.data, q)
            return M if T.shape[0] == 0 else numpy_twin.congruence(M, T[0])
        self._pinocchio_pass(q, None)
        self._load(False)
        return numpy_twin.inertia(self._composite, self.tables, T)

    def _numpy_sums(self, q: object, v: object, kind: int, change: int) -> np.ndarray:
        """The numpy twin of ``entry_points.sums``: checked, Pinocchio's pass, the sums."""
        q, v = self.space.check_q(q), self.space.check_v(v)
        self._pinocchio_pass(q, v)
        self._load(self.dj_from_pinocchio)
        return numpy_twin.sums(self._composite, self.tables, v, kind, self._change(change), self.dj_from_pinocchio)


def _plain(x: np.ndarray) -> np.ndarray:
    """A checked vector as the kernels take it: float64, C-contiguous, writable (a copy if not)."""
    return x if x.flags.c_contiguous and x.flags.writeable and x.dtype == _FLOAT else np.array(x, dtype=float)


def _stack(qs) -> np.ndarray | None:
    """``qs`` as a float64 C-contiguous (k, n) array, or None when it is not a stack of vectors."""
    try:
        Q = np.ascontiguousarray(qs, dtype=float)
    except (TypeError, ValueError):
        return None
    return Q if Q.ndim == 2 and len(Q) > 0 else None
