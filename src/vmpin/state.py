"""Valid states of a Pinocchio model: checking and sampling.

Pinocchio does not check its inputs in release builds: an unnormalized
quaternion changes C while M stays the same (``docs/conventions.md``), a wrong shape can read
out of bounds. Every state entering vmpin passes through :class:`StateSpace`.

Unit-norm groups (free-flyer and spherical quaternions, the (cos, sin) pairs of
continuous and planar joints) are renormalized when their norm is within
``UNIT_TOLERANCE`` of 1 (float round-off from a user's integrator) and refused
beyond it (a wrong state, not round-off).

Also here: the model facts every layer asks (is a joint a free-flyer, is joint 1 the
vehicle's free-flyer) and the vehicle's pose in a Pinocchio ``q`` (free-flyer at
``q[0:7]``: position, quaternion x y z w), its ZYX Euler angles, and ``q`` with a given
roll, pitch, yaw.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from .errors import InvalidState
from .joints import is_free_flyer, kind_of
from .spatial import quaternion_rotations

#: Largest | |quaternion| - 1 | that is silently renormalized.
UNIT_TOLERANCE = 1e-6
#: Norms within this of 1 are left as they are (renormalizing changes them by round-off only).
ROUND_OFF = 4.0 * np.finfo(float).eps


# --- model facts and the vehicle's pose ----------------------------------------------------
def has_free_flyer_root(model: pin.Model) -> bool:
    """Whether joint 1 is a free-flyer: the vehicle (the paper's ``i = b``)."""
    return model.njoints > 1 and is_free_flyer(model, 1)


def base_placement(q: np.ndarray) -> pin.SE3:
    """World-from-base placement of a Pinocchio free-flyer ``q`` (position, quaternion x y z w)."""
    return pin.XYZQUATToSE3(q[:7])


def base_rotation(q: np.ndarray) -> np.ndarray:
    """World-from-base rotation of a Pinocchio free-flyer ``q``, C-ordered (``SE3.rotation`` is
    a Fortran-ordered view: the same numbers, but products with it round differently)."""
    return np.ascontiguousarray(base_placement(q).rotation)


def base_rpy(q: np.ndarray) -> np.ndarray:
    """ZYX Euler angles ``(roll, pitch, yaw)`` of the base, ``R = Rz(yaw) Ry(pitch) Rx(roll)``."""
    return pin.rpy.matrixToRpy(base_rotation(q))


def rpy_quaternion(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The quaternion (x y z w) of ``Rz(yaw) Ry(pitch) Rx(roll)``, with the sign ``pin.Quaternion``
    gives it."""
    return pin.Quaternion(pin.rpy.rpyToMatrix(roll, pitch, yaw)).coeffs()


def with_base_rpy(q: np.ndarray, roll: float, pitch: float, yaw: float) -> np.ndarray:
    """A copy of the Pinocchio ``q`` whose base has these ZYX Euler angles (position and joints kept)."""
    q = q.copy()
    q[3:7] = rpy_quaternion(roll, pitch, yaw)
    return q


def with_pitch(q: np.ndarray, pitch: float) -> np.ndarray:
    """A Pinocchio q whose base has ZYX pitch ``pitch`` (roll and yaw kept)."""
    roll, _, yaw = base_rpy(q)
    return with_base_rpy(q, roll, pitch, yaw)


def _finite(x: np.ndarray) -> bool:
    """All entries finite (numba: one compiled call; numpy: a finite sum implies it, and an
    overflowing one only sends a finite x down the slow path)."""
    global _all_finite
    if _all_finite is None:
        from .kernels import states as kernels   # imported on first use: ``import vmpin`` stays light

        _all_finite = kernels.all_finite if kernels.ENABLED else (lambda a: math.isfinite(a.sum()))
    return _all_finite(x)


_all_finite = None


def as_vector(x: object, size: int, what: str) -> np.ndarray:
    """``x`` as a finite float vector of length ``size``, or :class:`InvalidState`."""
    if type(x) is np.ndarray and x.dtype == np.float64 and x.shape == (size,) and _finite(x):
        return x                                   # the common case, as np.asarray would return it
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidState(f"{what} must be a vector of {size} numbers, got {type(x).__name__}: {exc}",
                           what=what, value=x) from None
    if arr.shape != (size,):
        raise InvalidState(f"{what} must have shape ({size},), got shape {arr.shape}", what=what, value=arr.shape)
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise InvalidState(f"{what}[{bad[0]}] is {arr[bad[0]]}: states must be finite",
                           what=what, index=int(bad[0]), value=float(arr[bad[0]]))
    return arr


class StateSpace:
    """Checks and samples Pinocchio states ``(q, v)`` of one model."""

    def __init__(self, model: pin.Model, *, base_box: float = 2.0) -> None:
        self.model = model
        self.base_box = base_box
        quats, circles, self._sample_lo, self._sample_hi = [], [], [], []
        lo, hi = model.lowerPositionLimit, model.upperPositionLimit
        for jid in range(1, model.njoints):
            joint = model.joints[jid]
            kind, iq, nv = kind_of(joint), joint.idx_q, joint.nv
            if kind.quaternion is not None:
                quats.append((model.names[jid], iq + kind.quaternion))
            if kind.circle is not None:
                circles.append((model.names[jid], iq + kind.circle))
            # Tangent-space sampling ranges: finite 1-DoF limits where Pinocchio has them.
            for k in range(nv):
                if nv == 1 and joint.nq == 1 and np.isfinite(lo[iq]) and np.isfinite(hi[iq]) \
                        and float(hi[iq]) - float(lo[iq]) < 1e3:     # Python floats: +-1.8e308 gives inf, no warning
                    self._sample_lo.append(lo[iq]), self._sample_hi.append(hi[iq])
                else:
                    self._sample_lo.append(-np.pi), self._sample_hi.append(np.pi)
        self._quats = quats
        self._circles = circles
        self._quat_idx = np.array([i for _, i in quats], dtype=int).reshape(-1)
        self._quat_slices = np.array([np.arange(i, i + 4) for _, i in quats], dtype=int).reshape(-1, 4)
        self._circle_slices = np.array([np.arange(i, i + 2) for _, i in circles], dtype=int).reshape(-1, 2)
        self._neutral = pin.neutral(model)
        self._free_flyers = [(model.joints[j].idx_q, model.joints[j].idx_v) for j in range(1, model.njoints)
                             if is_free_flyer(model, j)]
        self._spherical = [model.joints[j].idx_q + kind_of(model.joints[j]).quaternion for j in range(1, model.njoints)
                           if kind_of(model.joints[j]).quaternion is not None and not is_free_flyer(model, j)]
        # Fast check: every unit group's squared norm is one product with a 0/1 matrix.
        groups = [row for slices in (self._quat_slices, self._circle_slices) for row in slices]
        self._unit_groups = np.zeros((len(groups) + 1, model.nq))
        for g, row in enumerate(groups):
            self._unit_groups[g, row] = 1.0
        self._unit_groups[-1] = 1.0
        self._unit_spread = self._unit_groups.copy()     # group norms (and 1) -> one per entry of q
        self._unit_spread[-1] = 1.0 - self._unit_groups[:-1].sum(axis=0)
        self._last_key: bytes | None = None
        self._last_q = np.zeros(0)
        from .kernels import states as kernels

        self._normalize = kernels.normalize_units if kernels.ENABLED else None
        self._group_ptr = np.concatenate([[0], np.cumsum([len(row) for row in groups])]).astype(np.int64)
        self._group_idx = np.array([i for row in groups for i in row], dtype=np.int64)
        self._scratch = np.empty(model.nq)

    # --- checking -----------------------------------------------------------------
    def check_q(self, q: object, what: str = "q") -> np.ndarray:
        """A finite configuration of shape ``(nq,)`` with unit quaternions (renormalized copy).

        The common case (a float64 array of the right shape, unit groups within
        tolerance) takes a few numpy calls, and the last one is remembered by its
        bytes; anything else goes through :meth:`_check_q_slow`, which says what is wrong.
        """
        nq = self.model.nq
        if not (type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (nq,)):
            return self._check_q_slow(q, what)
        key = q.tobytes()
        if key == self._last_key:
            return self._last_q.copy()
        if self._normalize is not None:                 # numba: the same check in one call
            out = np.empty(nq)
            if self._normalize(q, out, self._group_ptr, self._group_idx, UNIT_TOLERANCE, ROUND_OFF) != -1:
                return self._check_q_slow(q, what)
            self._last_key, self._last_q = key, out.copy()
            return out
        out = q.copy()
        # squared norm of every unit group, and of all of q (last entry): finite iff q is
        n2 = self._unit_groups @ (out * out)
        if not math.isfinite(n2[-1]):
            return self._check_q_slow(q, what)
        if len(n2) > 1:
            norms = np.sqrt(n2)
            norms[-1] = 1.0
            worst = max(abs(x - 1.0) for x in norms.tolist())
            if worst > UNIT_TOLERANCE:
                return self._check_q_slow(q, what)
            if worst > ROUND_OFF:                  # else unit already, as renormalizing would leave it
                out /= norms @ self._unit_spread   # each entry by its group's norm (others by 1)
        self._last_key, self._last_q = key, out.copy()
        return out

    def units_after(self, start: int) -> list[np.ndarray]:
        """The unit groups (quaternions, (cos, sin) pairs) lying in ``q[start:]``, each as its indices
        counted from ``start``: for coordinates that keep Pinocchio's tail of q after a head of their
        own (euler-zyx's vehicle)."""
        return [np.flatnonzero(row[start:]) for row in self._unit_groups[:-1] if not row[:start].any()]

    def check_q_stack(self, qs: object, what: str = "q") -> np.ndarray:
        """:meth:`check_q` of each row of ``qs`` (k, nq) in a few numpy calls over the stack; a row
        that is not valid is checked alone, which says what is wrong."""
        Q = np.array(qs, dtype=float) if isinstance(qs, np.ndarray) or len(qs) else np.zeros((0, self.model.nq))
        if Q.ndim != 2 or Q.shape[1] != self.model.nq:
            return np.array([self.check_q(q, what) for q in qs])
        n2 = (Q * Q) @ self._unit_groups.T                 # unit groups' squared norms, all of q last
        bad = ~np.isfinite(n2[:, -1])
        norms = np.sqrt(n2[:, :-1])
        if norms.shape[1]:
            bad |= np.abs(norms - 1.0).max(axis=1) > UNIT_TOLERANCE
        if bad.any():
            self._check_q_slow(Q[np.flatnonzero(bad)[0]], what)        # raises, naming the joint
        if norms.shape[1]:
            spread = np.concatenate([norms, np.ones((len(Q), 1))], axis=1) @ self._unit_spread
            off = np.abs(norms - 1.0).max(axis=1) > ROUND_OFF
            Q[off] /= spread[off]
        return Q

    def _check_q_slow(self, q: object, what: str) -> np.ndarray:
        """Group by group, with the message naming the joint and the norm."""
        q = as_vector(q, self.model.nq, what).copy()
        for slices, groups, kind in ((self._quat_slices, self._quats, "quaternion"),
                                     (self._circle_slices, self._circles, "(cos, sin) pair")):
            if not len(slices):
                continue
            norms = np.linalg.norm(q[slices], axis=1)
            bad = np.flatnonzero(np.abs(norms - 1.0) > UNIT_TOLERANCE)
            if bad.size:
                name, i = groups[bad[0]]
                raise InvalidState(
                    f"{what}[{i}:{i + slices.shape[1]}] = {np.round(q[slices[bad[0]]], 6).tolist()} is the "
                    f"{kind} of joint '{name}' and has norm {norms[bad[0]]:.6g}; it must be 1 "
                    f"(within {UNIT_TOLERANCE:g}, which vmpin renormalizes)",
                    what=what, index=int(i), value=q[slices[bad[0]]].tolist(), joint=name)
            q[slices] /= norms[:, None]
        return q

    def check_v(self, v: object, what: str = "v") -> np.ndarray:
        """A finite velocity (or acceleration) of shape ``(nv,)``."""
        return as_vector(v, self.model.nv, what)

    # --- sampling -----------------------------------------------------------------
    def random_configuration(self, rng: np.random.Generator) -> np.ndarray:
        """A configuration from ``rng``: joints within finite limits (else +-pi on the tangent
        space, via ``pin.integrate``), free-flyer positions in a box of half-width
        ``base_box``, quaternions uniform on the unit sphere."""
        xi = rng.uniform(self._sample_lo, self._sample_hi)
        for _, iv in self._free_flyers:
            xi[iv:iv + 6] = 0.0
        q = pin.integrate(self.model, self._neutral, xi)
        for iq, _ in self._free_flyers:
            q[iq:iq + 3] = rng.uniform(-self.base_box, self.base_box, 3)
            q[iq + 3:iq + 7] = _unit(rng.normal(size=4))
        for iq in self._spherical:
            q[iq:iq + 4] = _unit(rng.normal(size=4))
        return q

    def random_velocity(self, rng: np.random.Generator, scale: float = 1.0) -> np.ndarray:
        return scale * rng.normal(size=self.model.nv)


def _unit(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x)


# --- integrating stacks of states --------------------------------------------------------
def integrate_stack(model: pin.Model, qs: np.ndarray, steps: np.ndarray) -> np.ndarray | None:
    """``pin.integrate(model, qs[k], steps[k])`` for every row (k, nq), in numpy over the stack, for
    models whose joints are free-flyers, spherical joints, (cos, sin) revolute joints and joints
    with one coordinate per velocity (revolute with limits, prismatic, helical, translation): the
    exponential maps Pinocchio uses (``M exp6(nu)`` in the joint's frame, ``quat * exp3(omega)``, an
    added angle), to round-off. None for a model with another joint (the caller loops)."""
    Q = np.array(qs, dtype=float)
    D = np.asarray(steps, dtype=float)
    flat_q, flat_v = [], []                     # the vector-space coordinates, added in one numpy call
    for j in range(1, model.njoints):
        joint = model.joints[j]
        kind = kind_of(joint)
        iq, iv, nq, nv = joint.idx_q, joint.idx_v, joint.nq, joint.nv
        if kind.shortname == "JointModelFreeFlyer":
            nu = D[:, iv:iv + 6]
            R = quaternion_rotations(Q[:, iq + 3:iq + 7])
            Q[:, iq:iq + 3] += np.einsum("nij,nj->ni", R, _exp_translation(nu[:, 3:], nu[:, :3]))
            Q[:, iq + 3:iq + 7] = _quaternion_product(Q[:, iq + 3:iq + 7], _exp_quaternion(nu[:, 3:]))
        elif kind.shortname == "JointModelSpherical":
            Q[:, iq:iq + 4] = _quaternion_product(Q[:, iq:iq + 4], _exp_quaternion(D[:, iv:iv + 3]))
        elif kind.circle is not None and nq == 2 and nv == 1:
            c, s, d = Q[:, iq], Q[:, iq + 1], D[:, iv]
            Q[:, iq], Q[:, iq + 1] = c * np.cos(d) - s * np.sin(d), s * np.cos(d) + c * np.sin(d)
        elif nq == nv and kind.quaternion is None and kind.circle is None and kind.shortname in _VECTOR_SPACES:
            flat_q.extend(range(iq, iq + nq))
            flat_v.extend(range(iv, iv + nv))
        else:
            return None
    if flat_q:
        Q[:, flat_q] += D[:, flat_v]
    return Q


#: Joints whose configuration space is a vector space (Pinocchio integrates ``q + v``).
_VECTOR_SPACES = {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned", "JointModelPX",
                  "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned", "JointModelTranslation",
                  "JointModelHX", "JointModelHY", "JointModelHZ", "JointModelHelicalUnaligned"}


def _exp_quaternion(omega: np.ndarray) -> np.ndarray:
    """The unit quaternion (x y z w) of the rotation ``exp3(omega)``."""
    theta = np.linalg.norm(omega, axis=1)
    small = theta < 1e-4
    half = np.where(small, 0.5 - theta * theta / 48.0, np.sin(0.5 * theta) / np.where(small, 1.0, theta))
    return np.concatenate([half[:, None] * omega, np.cos(0.5 * theta)[:, None]], axis=1)


def _exp_translation(omega: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``V(omega) v`` of SE(3)'s exponential: ``(I + (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2) v``."""
    theta = np.linalg.norm(omega, axis=1)
    small = theta < 1e-4
    t = np.where(small, 1.0, theta)
    a = np.where(small, 0.5 - theta * theta / 24.0, (1 - np.cos(theta)) / (t * t))
    b = np.where(small, 1.0 / 6.0 - theta * theta / 120.0, (theta - np.sin(theta)) / (t * t * t))
    wv = np.cross(omega, v)
    return v + a[:, None] * wv + b[:, None] * np.cross(omega, wv)


def _quaternion_product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """``p * q`` of unit quaternions (x y z w), renormalized as Pinocchio keeps them."""
    pv, pw, qv, qw = p[:, :3], p[:, 3:], q[:, :3], q[:, 3:]
    out = np.concatenate([pw * qv + qw * pv + np.cross(pv, qv), pw * qw - np.sum(pv * qv, axis=1, keepdims=True)],
                         axis=1)
    return out / np.linalg.norm(out, axis=1)[:, None]
