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

- ``"compiled"``: forward kinematics and the sums in compiled code (``kernels/kinematics.py``,
  ``kernels/link_sums.py``), for models whose joints the kernel knows (free-flyer, revolute,
  continuous, prismatic, spherical, planar, translation);
- ``"pinocchio"``: Pinocchio's kinematics (one pass on the robot's own ``pin.Data``, placements
  read in bulk: ``pinocchio_kinematics.py``; ``forwardKinematics`` when every joint's motion
  subspace is constant, the kernel then forming J from each joint's ``S``, else
  ``computeJointJacobians``, ``...TimeVariation`` for the sums), then the compiled sums
  (``fast_paths.py``): every joint type;
- ``"numpy"``: Pinocchio's kinematics, then the sums in numpy (``link_sums.py``): the readable
  twin, and what runs without numba.

:meth:`LinkKinematics.compute_reference` asks Pinocchio for each link's ``LOCAL`` Jacobian
and its time variation one at a time: the straightforward route, kept for the tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .. import kernels
from ..kernels import layout
from ..kernels.layout import PASS_NEEDED, PASSED, PASSED_NORMALIZED, RENORMALIZE
from ..kernels.velocity_change import GIVEN, NONE
from ..spatial import motion_cross
from ..state import StateSpace
from . import fast_paths, link_model, link_sums
from .link_model import ROUTES, rigid_inertias  # noqa: F401 - part of this module's API
from .pinocchio_kinematics import PinocchioKinematics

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
        built = link_model.build(model, self.data, self.space, armature, route)
        self.route, self.origin, self.dj_from_pinocchio = built.route, built.origin, built.dj_from_pinocchio
        #: the Pinocchio route's pass is ``pin.forwardKinematics``: every joint's S is constant, and the
        #: kernel forms J from the placements (``layout.J_FROM_SUBSPACES``); else ``computeJointJacobians``
        self.j_from_subspaces = built.j_from_subspaces
        self.pinocchio = PinocchioKinematics(model, self.data)
        if built.route == "pinocchio":              # its kernels read Pinocchio's buffers at their addresses
            layout.bind_pinocchio(built.ints, self.pinocchio.rows, self.pinocchio.J, self.pinocchio.dJ)
        #: ``[q]``, the q object of the last Pinocchio-route call: a hint that the kernel's tables may
        #: hold it (the kernel compares the values), so that a call at the same q runs no pass
        self._last_q: list = [None]
        self._owner, self._support_t, self._armature = built.owner, built.support_t, built.armature
        self._ints, self._buf = built.ints, built.buf
        self._mask = built.support_t.T[:, None, :]
        self._composite = link_sums.CompositeSums(built.support_t, built.owner,
                                                  np.array([model.parents[i] - 1 for i in self.links]))
        self._link_inertias = layout.table(self._ints, self._buf, layout.LINK_CONST)[:, layout.INERTIA:layout.INERTIA + 36]
        self._oM = layout.table(self._ints, self._buf, layout.LINK_STATE)[:, layout.OM:layout.OM + 12]
        self._J = layout.table(self._ints, self._buf, layout.COLUMN_STATE)[:, layout.JAC:layout.JAC + 6].T
        self._T = layout.change(self._ints, self._buf)
        self._qn = layout.normalized_q(self._ints, self._buf)   # the renormalized q the kernels leave in buf
        self._square = (nv, nv)
        self._kernels = None
        #: the shortest path to M, the sums, or both (``fast_paths.py``): what the methods below call
        self.fast: fast_paths.FastPaths = fast_paths.numpy(self)
        if self.route in ("compiled", "pinocchio"):
            from ..kernels import links as compiled

            self._kernels = compiled
            self._inertia_fk, self._sums_fk, self._dynamics_fk = compiled.inertia_fk, compiled.sums_fk, \
                compiled.dynamics_fk
            if self.route == "compiled":
                self.fast = fast_paths.compiled(compiled, self._ints, self._buf, self._square)
            else:                                   # the placements read in place, or a copy (rest only)
                self.fast = fast_paths.pinocchio(compiled.given_entry_points(), model, self.data, self._ints,
                                                 self._buf, self._square, self._last_q, self._given_rest,
                                                 in_place=self.pinocchio.bulk,
                                                 dj_from_pinocchio=self.dj_from_pinocchio,
                                                 placements_only=self.j_from_subspaces)
        self._fk = self.route == "compiled"         # the compiled forward kinematics checks q itself
        #: the numpy route's M is Pinocchio's CRBA while the link inertias are the model's rigid bodies
        self._crba_exact = np.array_equal(self._armature, np.asarray(model.armature, dtype=float))
        if inertias is not None:
            self.set_inertias(inertias)

    def __reduce_ex__(self, protocol):
        """Not copied or pickled: the Pinocchio route's kernels read this object's ``pin.Data`` at
        addresses kept in its tables (``layout.OMI_ADDRESS``), which a copy would still point at."""
        raise TypeError(f"{type(self).__name__} cannot be copied or pickled: build another from the model")

    # --- the link inertias (the seam for added mass) ------------------------------------------
    @property
    def _inertias(self) -> np.ndarray:
        return self._link_inertias.reshape(self.n, 6, 6)

    @property
    def inertias(self) -> np.ndarray:
        """``I_i`` (n, 6, 6) in the joint frames, as the sums use them (a read-only copy)."""
        out = self._inertias.copy()
        out.flags.writeable = False
        return out

    def set_inertias(self, inertias: np.ndarray) -> None:
        """Use ``inertias`` (n, 6, 6), symmetric (to round-off), finite, in the joint frames."""
        I = link_sums.checked_inertias(inertias, [self.model.names[i] for i in self.links], SYMMETRY_TOLERANCE)
        self._link_inertias[:] = I.reshape(self.n, 36)
        layout.link_ints(self._ints)[:, layout.RIGID] = 0    # the general 6x6 form from now on
        self._crba_exact = False
        self._buf[self._ints[layout.KEY]] = 0.0            # world inertias are stale

    # --- kinematics ---------------------------------------------------------------------------
    def _pinocchio_pass(self, q: np.ndarray, v: np.ndarray | None) -> None:
        """Pinocchio's pass at a checked state (``v`` only when its dJ is needed)."""
        self.pinocchio.update(q, v if self.dj_from_pinocchio else None)

    def _given_rest(self, status: int, call, q: object, v: object) -> None:
        """The rest of a Pinocchio-route call whose first try ended in ``status`` (not 0; -1 when
        Pinocchio or the kernel's types refused the input): the pass the kernel asks for, or the
        checked path, which says what is wrong with the state (``vmpin.InvalidState``).
        ``call(q, v, mode)`` runs the kernel (``kernels/links.py`` ``_given_state``)."""
        if status == PASS_NEEDED:
            status = self._given_try(call, q, v)
        if status not in (0, RENORMALIZE):    # refused: checked, then as the kernel takes it
            q = _plain(self.space.check_q(q))
            v = None if v is None else _plain(self.space.check_v(v))
            status = self._given_try(call, q, v)
        if status == RENORMALIZE:          # a unit group off by more than round-off
            self._pinocchio_pass(self._qn, v)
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

    def _kinematics(self, q: np.ndarray, v: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Placements (n, 12) and Jacobian (6, nv) at a checked ``q`` (copies): compiled, in the origin
        link's frame (``kernels/kinematics.py``) and about its origin; else Pinocchio's (world).
        Either is a fixed frame: ``compute`` gives the same per-link objects."""
        if self.route == "compiled":
            status = self._kernels.kinematics_fk(q, self._ints, self._buf)
            if status != 0:
                raise AssertionError("a checked q was refused by the kinematics kernel")
            J = self._J.copy()                          # each column at its joint: about the origin link's origin
            J[:3] += np.cross(self._oM[self._owner, 9:], J[3:].T).T
            return self._oM.copy(), J
        self._pinocchio_pass(q, v)
        return self.pinocchio.placements()[1:].copy(), np.array(self.pinocchio.J)

    def _world(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``X_i``, ``J``, ``dJ`` and the world twists ``nu_i`` at a checked state."""
        oM, J = self._kinematics(q, v)
        nu = link_sums.twists(J, v, self._support_t)
        if self.dj_from_pinocchio:
            dJ = np.array(self.pinocchio.dJ)
        else:
            dJ = link_sums.jacobian_rate(J, nu, self._owner)
        return link_sums.inverse_actions(oM), J, dJ, nu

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

    # --- the sums: M, C, Mdot -----------------------------------------------------------------
    def _give(self, T: np.ndarray | None) -> int:
        """The change code of the kernels for ``T`` (None: none), ``T`` copied into ``buf``."""
        if T is None:
            return NONE
        self._T[:len(T)] = T
        return GIVEN

    def inertia(self, q: object, T: np.ndarray | None = None) -> np.ndarray:
        """``M = sum_i P_i^T I_i P_i + diag(armature)`` (eq. 6), or with ``T`` (``T[0] = T_b`` of a
        velocity change ``v_body = blockdiag(T_b, I) v'``) ``T^T M T``. ``q`` is checked here
        (in the kernel when compiled: a bad one then goes through :class:`StateSpace`'s check,
        which says what is wrong)."""
        change = NONE if T is None else self._give(T)
        if self._kernels is not None:               # compiled or Pinocchio route: fast_paths.py
            M = self.fast.inertia(q, change)
            if M is None:                           # refused by the compiled kernel: checked, then as it takes it
                M = np.empty(self._square)
                if self._inertia_fk(_plain(self.space.check_q(q)), self._ints, self._buf, change, M) != 0:
                    raise AssertionError("a checked q was refused by the link kernel")
            return M
        q = self.space.check_q(q)
        T = _NO_CHANGE if T is None else T
        if self._crba_exact:                        # rigid links, the model's armature: Pinocchio's CRBA
            M = pin.crba(self.model, self.data, q)
            return M if T.shape[0] == 0 else link_sums.congruence(M, T[0])
        self._pinocchio_pass(q, None)
        oM, J, _ = self._pinocchio_world(False)
        return link_sums.inertia(self._composite, self._inertias, self._armature, oM, J, T)

    def sums(self, q: object, v: object, kind: int, Tb: np.ndarray | None = None, Tb_dot: np.ndarray | None = None,
             *, T: np.ndarray | None = None) -> np.ndarray:
        """``sum_i J_i'^T (oI_i dJ_i' - B_i J_i')`` (nv x nv, a new array) with ``B_i`` of ``kind``
        (``vmpin.kernels.layout.BODY``: the paper's C, ``NEWTON_EULER``, ``MDOT_HALF``: Mdot =
        A + A^T) and ``J' = J T`` for ``T = blockdiag(Tb, I)`` (``Tb``, ``Tb_dot``, or both stacked
        in ``T``), plus the armature's ``T^T diag(a) Tdot``: ``T^T (C T + M Tdot)``. ``v`` is
        Pinocchio's (body) velocity; ``q``, ``v`` are checked here, as in :meth:`inertia`."""
        if T is None and Tb is not None:
            T = np.stack([Tb, Tb_dot])
        change = NONE if T is None else self._give(T)
        if self._kernels is not None:               # as in inertia
            out = self.fast.sums(q, v, kind, change)
            if out is None:
                out = np.empty(self._square)
                q, v = _plain(self.space.check_q(q)), _plain(self.space.check_v(v))
                if self._sums_fk(q, v, self._ints, self._buf, kind, change, out) != 0:
                    raise AssertionError("a checked state was refused by the link kernel")
            return out
        q, v = self.space.check_q(q), self.space.check_v(v)
        self._pinocchio_pass(q, v)
        return self._numpy_sums(q, v, kind, _NO_CHANGE if T is None else T)

    def inertia_and_sums(self, q: object, v: object, kind: int, T: np.ndarray | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
        """``(inertia(q, T), sums(q, v, kind, T=T))`` in one compiled call on the compiled and Pinocchio
        routes (one dispatch, one Pinocchio pass); checked as they are."""
        change = NONE if T is None else self._give(T)
        if self._kernels is not None:               # as in inertia
            both = self.fast.dynamics(q, v, kind, change)
            if both is None:
                M, out = np.empty(self._square), np.empty(self._square)
                q, v = _plain(self.space.check_q(q)), _plain(self.space.check_v(v))
                if self._dynamics_fk(q, v, self._ints, self._buf, kind, change, M, out) != 0:
                    raise AssertionError("a checked state was refused by the link kernel")
                both = M, out
            return both
        return self.inertia(q, T), self.sums(q, v, kind, T=T)

    def inertia_stack(self, qs, change: int = NONE) -> np.ndarray | None:
        """``(k, nv, nv)`` M (or with ``change`` that formulation's ``T^T M T``) at each configuration of
        ``qs``, one compiled call for the stack on the compiled route. With ``change`` None when
        the route is not compiled or a state is refused (the formulation's checks say why); else
        one :meth:`inertia` per configuration, which checks and says what is wrong."""
        Q = _stack(qs)
        if self._fk and Q is not None:
            out = np.empty((len(Q),) + self._square)
            if self._kernels.inertia_stack_fk(Q, self._ints, self._buf, change, out) == -1:
                return out
        if change != NONE:
            return None
        return np.array([self.inertia(q) for q in qs]).reshape((len(qs),) + self._square)

    # --- one compiled call from another formulation's own (q, v) ---------------------------------
    def changed_inertia(self, q: object, change: int) -> np.ndarray | None:
        """``T^T M T`` for the velocity change ``change`` (``vmpin.kernels.velocity_change.CHANGES``)
        at that formulation's ``q``, in one compiled call; None when the route is not
        ``"compiled"`` or the kernel refuses the state (the formulation's own checks then say why)."""
        return self.fast.inertia(q, change) if self._fk else None

    def changed_sums(self, q: object, v: object, kind: int, change: int) -> np.ndarray | None:
        """The sums of ``kind`` for the velocity change ``change`` at that formulation's ``(q, v)``,
        in one compiled call; None as in :meth:`changed_inertia`."""
        return self.fast.sums(q, v, kind, change) if self._fk else None

    def changed_dynamics(self, q: object, v: object, kind: int, change: int
                         ) -> tuple[np.ndarray, np.ndarray] | None:
        """:meth:`changed_inertia` and :meth:`changed_sums` in one compiled call; None as they are."""
        return self.fast.dynamics(q, v, kind, change) if self._fk else None

    def _pinocchio_world(self, with_dJ: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """Pinocchio's placements (n, 12), ``J`` and ``dJ`` of the last pass in the origin link's frame,
        each column at its own joint (as the kernels take them: ``link_sums.at_joints``)."""
        oM = self.pinocchio.placements()
        return link_sums.at_joints(oM[1:], np.array(self.pinocchio.J),
                                   np.array(self.pinocchio.dJ) if with_dJ else None, self.origin, self._owner)

    def _numpy_sums(self, q: np.ndarray, v: np.ndarray, kind: int, T: np.ndarray) -> np.ndarray:
        """The numpy twin of ``kernels.link_sums.velocity_sum`` after Pinocchio's pass."""
        oM, J, dJ = self._pinocchio_world(self.dj_from_pinocchio)
        return link_sums.sums(self._composite, self._inertias, self._armature, oM, J, dJ, v, kind, T, self._owner)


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
