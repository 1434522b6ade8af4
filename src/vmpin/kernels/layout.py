"""The two packed arrays every link kernel reads: ``ints`` (int64) and ``buf`` (float64), each
a short header of offsets followed by tables with one row per link or per velocity column.

Why tables in two arrays: numba's dispatcher costs ~0.1 us per array argument and each
array view made inside a kernel ~0.03 us (measured: 0.16 us for one argument, 0.63 us for
eight), against ~5 us for a whole C on a 12-DoF robot. A kernel makes one 2-D view per
table, once, and indexes rows by link or column. :func:`pack` is plain numpy (no numba
needed), so the layout is the same on every route. Nothing here is cubic in ``nv``: the
widest rows are 126 floats per link and 30 per column.

Link ``k`` (0-based) is Pinocchio joint ``k + 1``; parents come before children
(Pinocchio's order), so one forward pass computes placements and one backward pass the
subtree (composite) sums.
"""

from __future__ import annotations

import numpy as np

from ..joints import is_free_flyer
from . import ENABLED, njit

#: What a link sum computes (``link_sums.py``; ``vmpin/formulations/link_sums.py``): ``B_i`` of
#: ``sum_i J_i^T (oI_i dJ_i - B_i J_i)``: the paper's C (eq. 7), the Newton-Euler C, half of Mdot.
BODY, NEWTON_EULER, MDOT_HALF = 0, 1, 2

# --- ints header: sizes, flags, offsets (into ints, then into buf) ----------------------------
N, NV, NQ, NGROUPS, DJ_GIVEN = range(5)
LINK_INTS, OWNER, SUP_IDX, GROUP_PTR, GROUP_IDX = range(5, 10)        # offsets into ints
LINK_CONST, COLUMN_CONST, KEY, QN, LINK_STATE, COLUMN_STATE, SCRATCH, F_KEY, CHANGE = range(10, 19)  # into buf
BRANCHED = 19           #: 1 when some link's parent is not the link before it (a tree: M, C have zero blocks)
ORIGIN = 20             #: the link whose position is the origin of the kernels' world frame (kinematics.py)
#: 1 when the origin link is a free-flyer vehicle (link 0, columns 0-5): in its own frame its placement
#: is the identity and its Jacobian columns are the unit twists ``e_0 .. e_5`` exactly, which the link
#: sums read as such (``link_sums.py``: an entry with a vehicle column is one component of a wrench)
UNIT_BASE = 21
#: The Pinocchio-kinematics route (``links.py`` ``*_given``): addresses of the robot's ``pin.Data``
#: buffers its kernels read, so that they are not three more arguments of every call (~0.05-0.1 us
#: each in numba's dispatch, measured): ``data.oMi`` as (njoints, 12) rows (rotation column-major, translation),
#: ``data.J`` and ``data.dJ`` (6 x nv, column-major: (nv, 6) rows). 0 on the compiled route.
#: ``vmpin.formulations.links.LinkKinematics`` writes them (:func:`bind_pinocchio`).
OMI_ADDRESS, J_ADDRESS, DJ_ADDRESS = 22, 23, 24
#: 1 on the Pinocchio-kinematics route when every joint's motion subspace is constant in its own
#: frame (``link_model.py``): its pass is ``pin.forwardKinematics`` (placements only) and the kernel
#: forms each Jacobian column from the placement and the joint's ``S`` (Pinocchio's ``data.joints[i].S``,
#: in ``S_LOCAL``), as ``computeJointJacobians`` does; 0 otherwise (``data.J`` is read)
J_FROM_SUBSPACES = 25
HEADER = 26

#: ``mode`` of the ``*_given`` kernels (``links.py`` ``_given_state``): whether Pinocchio's pass was
#: run just before the call (``PASSED``: on ``q`` as given; ``PASSED_NORMALIZED``: on ``buf[QN]``,
#: which the kernel left there from this ``q``) or not (``HELD``: the tables may hold ``q``'s
#: kinematics already).
HELD, PASSED, PASSED_NORMALIZED = 0, 1, 2
#: Statuses of the ``*_given`` kernels beside 0..3: ``PASS_NEEDED`` (``HELD``, and the tables do not
#: hold this ``q``: run the pass on ``q``, call with ``PASSED``); ``RENORMALIZE`` (``PASSED``, and a
#: unit group of ``q`` is off by more than round-off: ``buf[QN]`` holds it renormalized; run the
#: pass on that, call with ``PASSED_NORMALIZED``). Nothing is written to the outputs then.
PASS_NEEDED, RENORMALIZE = 4, 5

# --- link int table (n rows); RIGID: the inertia is the model's rigid body (mass, com, inertia) --
PARENT, JTYPE, IDX_Q, IDX_V, NV_J, SUP_START, SUP_END, RIGID = range(8)
LINK_INTS_WIDTH = 8
# --- link constants (n rows): placement jM (rotation column-major, translation), axis, the 6x6
#     inertia in the joint frame, and for a rigid body its mass, centre of mass, rotational
#     inertia about it (row-major): the same inertia, 13 numbers instead of 36
PLACEMENT, AXIS, INERTIA, MASS, COM, ICOM = 0, 12, 15, 51, 52, 55
LINK_CONST_WIDTH = 64
# --- column constants (nv rows): motion subspace column in the joint frame, armature ------------
S_LOCAL, ARMATURE = 0, 6
COLUMN_CONST_WIDTH = 7
# --- link state (n rows): world placement, world inertia oI, its subtree sum, world twist, the
#     subtree sum of -B ---------------------------------------------------------------------------
OM, OI, IC, NU, BC = 0, 12, 48, 84, 90
LINK_STATE_WIDTH = 126
# --- column state (nv rows): J, dJ (world), then for the six base columns of a velocity change
#     J' = J T and dJ' = dJ T + J Tdot (the other columns are J, dJ), F = Ic_owner J'_b ----------
JAC, DJAC, JL, JR, F = 0, 6, 12, 18, 24
COLUMN_STATE_WIDTH = 30
#: buf[0:2]: the unit-norm tolerance and round-off of ``vmpin.state``
TOLERANCE, ROUND_OFF = 0, 1
#: floats of the scratch region: a kernel's small temporaries (3x3 and 6x6 blocks), no allocation
SCRATCH_SIZE = 128
#: buf[F_KEY]: 0 stale, 1 the F column of the state holds ``Ic J' `` for the ``T_b`` stored after
#: it (36 floats), 2 for no velocity change (``inertia_sum`` sets it, ``velocity_sum`` reuses F)
F_KEY_SIZE = 37
#: buf[CHANGE]: a velocity change ``T = [T_b, d/dt T_b]`` (72), Pinocchio's q of the formulation's
#: q (nq), the body velocity (nv), as ``velocity_change.py``'s kernels leave them


def pack(model, inertias: np.ndarray, armature: np.ndarray, joint_types: np.ndarray, axes: np.ndarray,
         motion_subspaces: np.ndarray, unit_groups: list[list[int]], tolerance: float, round_off: float,
         dj_given: bool, rigid: bool, origin: int = 0, j_from_subspaces: bool = False
         ) -> tuple[np.ndarray, np.ndarray]:
    """``(ints, buf)`` for ``model`` (a ``pin.Model``).

    ``inertias`` (n, 6, 6) link inertias in the joint frames; ``armature`` (nv,);
    ``joint_types`` (n,) codes of ``kinematics.py`` (-1: Pinocchio computes the kinematics);
    ``axes`` (n, 3) joint axes (revolute, prismatic); ``motion_subspaces`` (nv, 6): column
    ``b`` of its joint's constant motion subspace ``S`` in the joint frame; ``unit_groups``
    the indices of q of each unit-norm group (quaternions, (cos, sin) pairs); ``tolerance``,
    ``round_off`` as in ``vmpin.state``; ``dj_given``: Pinocchio's ``dJ`` is copied in
    (joints whose motion subspace is not constant) instead of ``nu x J``; ``rigid``: the
    inertias are the model's rigid bodies (``model.inertias``), so their mass, centre of mass
    and rotational inertia are stored too; ``origin``: the link whose position is the origin
    of the kernels' world frame (``kinematics.origin_link``); ``j_from_subspaces``: see
    :data:`J_FROM_SUBSPACES`.
    """
    n, nv, nq = model.njoints - 1, model.nv, model.nq
    links = range(1, model.njoints)
    link_ints = np.zeros((n, LINK_INTS_WIDTH), dtype=np.int64)
    owner = np.zeros(nv, dtype=np.int64)
    support: list[int] = []             # per link: the columns that move it (its ancestors' and its own)
    for k, i in enumerate(links):
        joint = model.joints[i]
        link_ints[k, [PARENT, JTYPE, IDX_Q, IDX_V, NV_J]] = (model.parents[i] - 1, joint_types[k], joint.idx_q,
                                                            joint.idx_v, joint.nv)
        owner[joint.idx_v:joint.idx_v + joint.nv] = k
        cols = [c for j in model.supports[i] if j > 0
                for c in range(model.joints[j].idx_v, model.joints[j].idx_v + model.joints[j].nv)]
        link_ints[k, SUP_START], link_ints[k, SUP_END] = len(support), len(support) + len(cols)
        support += cols
    link_ints[:, RIGID] = int(rigid)
    group_ptr = np.concatenate([[0], np.cumsum([len(g) for g in unit_groups])]).astype(np.int64)
    group_idx = np.array([i for g in unit_groups for i in g], dtype=np.int64)
    int_parts = (link_ints.ravel(), owner, np.array(support, dtype=np.int64), group_ptr, group_idx)

    link_const = np.zeros((n, LINK_CONST_WIDTH))
    for k, i in enumerate(links):
        M = model.jointPlacements[i]
        link_const[k, PLACEMENT:PLACEMENT + 9] = np.asarray(M.rotation).ravel(order="F")  # as Pinocchio's SE3
        link_const[k, PLACEMENT + 9:PLACEMENT + 12] = M.translation
    link_const[:, AXIS:AXIS + 3] = axes
    link_const[:, INERTIA:INERTIA + 36] = np.asarray(inertias, float).reshape(n, 36)
    if rigid:
        for k, i in enumerate(links):
            Y = model.inertias[i]
            link_const[k, MASS], link_const[k, COM:COM + 3] = Y.mass, Y.lever
            link_const[k, ICOM:ICOM + 9] = np.asarray(Y.inertia).ravel()
    column_const = np.zeros((nv, COLUMN_CONST_WIDTH))
    column_const[:, S_LOCAL:S_LOCAL + 6] = motion_subspaces
    column_const[:, ARMATURE] = armature
    parts = [np.array([tolerance, round_off]), link_const.ravel(), column_const.ravel(), np.zeros(1 + nq),
             np.zeros(nq), np.zeros(n * LINK_STATE_WIDTH), np.zeros(nv * COLUMN_STATE_WIDTH), np.zeros(SCRATCH_SIZE),
             np.zeros(F_KEY_SIZE), np.zeros(72 + nq + nv)]

    ints = np.zeros(HEADER + sum(len(a) for a in int_parts), dtype=np.int64)
    ints[N], ints[NV], ints[NQ], ints[NGROUPS], ints[DJ_GIVEN] = n, nv, nq, len(unit_groups), int(dj_given)
    ints[BRANCHED] = int(any(link_ints[k, PARENT] != k - 1 for k in range(n)))
    ints[ORIGIN] = origin
    ints[J_FROM_SUBSPACES] = int(j_from_subspaces)
    ints[UNIT_BASE] = int(origin == 0 and n > 0 and is_free_flyer(model, 1)
                          and model.joints[1].idx_v == 0)
    offset = HEADER
    for slot, part in zip(range(LINK_INTS, GROUP_IDX + 1), int_parts):
        ints[slot] = offset
        ints[offset:offset + len(part)] = part
        offset += len(part)
    starts = np.concatenate([[0], np.cumsum([len(p) for p in parts])[:-1]]).astype(np.int64)
    ints[LINK_CONST:CHANGE + 1] = starts[1:]
    return ints, np.concatenate(parts)


def link_ints(ints: np.ndarray) -> np.ndarray:
    """A numpy view of the link int table (n rows of ``LINK_INTS_WIDTH``)."""
    start, n = int(ints[LINK_INTS]), int(ints[N])
    return ints[start:start + n * LINK_INTS_WIDTH].reshape(n, LINK_INTS_WIDTH)


def change(ints: np.ndarray, buf: np.ndarray) -> np.ndarray:
    """A numpy view of the ``T = [T_b, d/dt T_b]`` slot (2, 6, 6) of ``buf[CHANGE]``."""
    start = int(ints[CHANGE])
    return buf[start:start + 72].reshape(2, 6, 6)


def normalized_q(ints: np.ndarray, buf: np.ndarray) -> np.ndarray:
    """A numpy view of ``buf[QN]``: the q with its unit groups renormalized, as the kernels leave it."""
    start = int(ints[QN])
    return buf[start:start + int(ints[NQ])]


def bind_pinocchio(ints: np.ndarray, placements: np.ndarray, J: np.ndarray, dJ: np.ndarray) -> None:
    """Write the addresses of Pinocchio's ``placements`` ((njoints, 12), C-contiguous), ``J`` and
    ``dJ`` ((6, nv), Fortran-contiguous) into ``ints`` (:data:`OMI_ADDRESS`). The arrays must live
    as long as ``ints`` is used, at the same address: the kernels read them there."""
    n, nv = int(ints[N]), int(ints[NV])
    if placements.shape != (n + 1, 12) or not placements.flags.c_contiguous or placements.dtype != np.float64:
        raise ValueError("placements must be a C-contiguous float64 (njoints, 12) array")
    for M in (J, dJ):
        if M.shape != (6, nv) or not M.flags.f_contiguous or M.dtype != np.float64:
            raise ValueError("J and dJ must be Fortran-contiguous float64 (6, nv) arrays")
    ints[OMI_ADDRESS] = placements.__array_interface__["data"][0]
    ints[J_ADDRESS], ints[DJ_ADDRESS] = J.__array_interface__["data"][0], dJ.__array_interface__["data"][0]


def table(ints: np.ndarray, buf: np.ndarray, slot: int) -> np.ndarray:
    """A numpy view of one table of ``buf`` (``LINK_CONST``, ``COLUMN_CONST``, ``LINK_STATE``,
    ``COLUMN_STATE``): the Python side reads what the kernels leave there."""
    rows, width = {LINK_CONST: (ints[N], LINK_CONST_WIDTH), COLUMN_CONST: (ints[NV], COLUMN_CONST_WIDTH),
                   LINK_STATE: (ints[N], LINK_STATE_WIDTH), COLUMN_STATE: (ints[NV], COLUMN_STATE_WIDTH)}[slot]
    start = int(ints[slot])
    return buf[start:start + int(rows * width)].reshape(int(rows), width)


if ENABLED:
    from numba import carray, types
    from numba.extending import intrinsic

    @intrinsic
    def _address(typingctx, arr, offset):  # pragma: no cover - compiled
        """The address of ``arr[offset]`` (a typed pointer; no bounds check, no reference kept)."""
        if not isinstance(arr, types.Array) or not isinstance(offset, types.Integer):
            return None

        def codegen(context, builder, signature, args):
            ary = context.make_array(signature.args[0])(context, builder, args[0])
            return builder.gep(ary.data, [args[1]])

        return types.CPointer(arr.dtype)(arr, offset), codegen

    @njit(inline="always", cache=True, nogil=True)
    def view(arr, start, rows, width):  # pragma: no cover - compiled
        """``arr[start:start + rows * width]`` as a (rows, width) C array. Built on the pointer
        (``numba.carray``): ~1 ns where ``reshape`` of a slice costs ~20 ns (measured), which was
        0.2 us of every kernel call for the eight tables. Sound only inside one kernel call
        on a table that fits: ``pack`` lays every table out inside ``buf``/``ints``
        (``tests/test_kernels.py`` checks the extents) and no kernel returns a view."""
        return carray(_address(arr, start), (rows, width))

    @intrinsic
    def _float_pointer(typingctx, address):  # pragma: no cover - compiled
        """An int64 address as a typed float64 pointer."""
        if not isinstance(address, types.Integer):
            return None

        def codegen(context, builder, signature, args):
            return builder.inttoptr(args[0], context.get_value_type(types.CPointer(types.float64)))

        return types.CPointer(types.float64)(address), codegen

    @njit(inline="always", cache=True, nogil=True)
    def address_view(address, rows, width):  # pragma: no cover - compiled
        """The (rows, width) float64 C array at ``address`` (:data:`OMI_ADDRESS`: Pinocchio's buffers,
        read inside one kernel call; :func:`bind_pinocchio` checked their shapes and layout)."""
        return carray(_float_pointer(address), (rows, width))

    @njit(inline="always", cache=True, nogil=True)
    def change_view(buf, start):  # pragma: no cover - compiled
        """The ``T = [T_b, d/dt T_b]`` slot (2, 6, 6) at ``buf[start]`` (as :func:`view`)."""
        return carray(_address(buf, start), (2, 6, 6))

    @njit(inline="always", cache=True, nogil=True)
    def tables(ints, buf):  # pragma: no cover - compiled
        """The compiled twin of :func:`table`: one view per table (link ints, column owners,
        supports, link and column constants, link and column state, scratch), made once per
        kernel call (:func:`view`)."""
        n, nv = ints[N], ints[NV]
        li = view(ints, ints[LINK_INTS], n, LINK_INTS_WIDTH)
        owner = ints[ints[OWNER]:ints[OWNER] + nv]
        sup = ints[ints[SUP_IDX]:]
        lc = view(buf, ints[LINK_CONST], n, LINK_CONST_WIDTH)
        cc = view(buf, ints[COLUMN_CONST], nv, COLUMN_CONST_WIDTH)
        ls = view(buf, ints[LINK_STATE], n, LINK_STATE_WIDTH)
        cs = view(buf, ints[COLUMN_STATE], nv, COLUMN_STATE_WIDTH)
        sc = buf[ints[SCRATCH]:ints[SCRATCH] + SCRATCH_SIZE]
        return li, owner, sup, lc, cc, ls, cs, sc
