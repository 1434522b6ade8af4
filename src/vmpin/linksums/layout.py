"""The two packed arrays every route of the link-sum engine reads and writes: ``ints`` (int64)
and ``buf`` (float64), each a short header of offsets followed by tables with one row per link
or per velocity column, and a scratch region of named slots. One layout for every route: the
compiled kernels reach the tables through :class:`Tables` (made by :func:`tables` in each call),
the numpy twin through :class:`Views` (:func:`views`, numpy views of the same slots by name).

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

from typing import NamedTuple

import numpy as np

from ..joints import is_free_flyer
from ..kernels import ENABLED, njit

#: What a link sum computes (``compiled_sums.py``; ``vmpin/linksums/numpy_twin.py``): ``B_i`` of
#: ``sum_i J_i^T (oI_i dJ_i - B_i J_i)``: the paper's C (eq. 7), the Newton-Euler C, half of Mdot.
BODY, NEWTON_EULER, MDOT_HALF = 0, 1, 2

# --- ints header: sizes, flags, offsets (into ints, then into buf) ----------------------------
N, NV, NQ, NGROUPS, DJ_GIVEN = range(5)
LINK_INTS, OWNER, SUP_IDX, GROUP_PTR, GROUP_IDX = range(5, 10)        # offsets into ints
LINK_CONST, COLUMN_CONST, KEY, QN, LINK_STATE, COLUMN_STATE, SCRATCH, F_KEY, CHANGE = range(10, 19)  # into buf
BRANCHED = 19           #: 1 when some link's parent is not the link before it (a tree: M, C have zero blocks)
ORIGIN = 20             #: the link whose position is the origin of the kernels' world frame (compiled_kinematics.py)
#: 1 when the origin link is a free-flyer vehicle (link 0, columns 0-5): in its own frame its placement
#: is the identity and its Jacobian columns are the unit twists ``e_0 .. e_5`` exactly, which the link
#: sums read as such (``compiled_sums.py``: an entry with a vehicle column is one component of a wrench)
UNIT_BASE = 21
#: The Pinocchio-kinematics route (``entry_points.py`` ``*_given``): addresses of the robot's ``pin.Data``
#: buffers its kernels read, so that they are not three more arguments of every call (~0.05-0.1 us
#: each in numba's dispatch, measured): ``data.oMi`` as (njoints, 12) rows (rotation column-major, translation),
#: ``data.J`` and ``data.dJ`` (6 x nv, column-major: (nv, 6) rows). 0 on the compiled route.
#: ``pinocchio_binding.PinocchioBinding.bind`` writes them.
OMI_ADDRESS, J_ADDRESS, DJ_ADDRESS = 22, 23, 24
#: 1 on the Pinocchio-kinematics route when every joint's motion subspace is constant in its own
#: frame (``model_tables.py``): its pass is ``pin.forwardKinematics`` (placements only) and the kernel
#: forms each Jacobian column from the placement and the joint's ``S`` (Pinocchio's ``data.joints[i].S``,
#: in ``S_LOCAL``), as ``computeJointJacobians`` does; 0 otherwise (``data.J`` is read)
J_FROM_SUBSPACES = 25
HEADER = 26

class Tables(NamedTuple):
    """The views a compiled kernel works on, made once per call (:func:`tables`): one argument
    instead of eight (numba passes a named tuple of arrays to an inlined function at no cost)."""

    li: np.ndarray       #: link ints (n, LINK_INTS_WIDTH): PARENT, JTYPE, IDX_Q, IDX_V, NV_J, SUP_START, ...
    owner: np.ndarray    #: (nv,) the link whose joint has column b
    sup: np.ndarray      #: the support columns of every link (``li[k, SUP_START:SUP_END]`` indexes it)
    lc: np.ndarray       #: link constants (n, LINK_CONST_WIDTH): PLACEMENT, AXIS, INERTIA, MASS, COM, ICOM
    cc: np.ndarray       #: column constants (nv, COLUMN_CONST_WIDTH): S_LOCAL, ARMATURE
    ls: np.ndarray       #: link state (n, LINK_STATE_WIDTH): OM, OI, IC, NU, BC
    cs: np.ndarray       #: column state (nv, COLUMN_STATE_WIDTH): JAC, DJAC, JL, JR, F
    sc: np.ndarray       #: scratch (SCRATCH_SIZE): the slots BLOCK ... ORIGIN_PLACEMENT


#: ``mode`` of the entry points (``entry_points.py``): where the state's kinematics come from.
#: ``COMPILED_KINEMATICS``: computed in the call (the compiled route). The Pinocchio route
#: (``entry_points._given_state``): whether Pinocchio's pass was run just before the call
#: (``PASSED``: on ``q`` as given; ``PASSED_NORMALIZED``: on ``buf[QN]``, which the kernel left there
#: from this ``q``) or not (``HELD``: the tables may hold ``q``'s kinematics already).
HELD, PASSED, PASSED_NORMALIZED, COMPILED_KINEMATICS = 0, 1, 2, 3
#: Statuses of the Pinocchio route's calls beside 0..3: ``PASS_NEEDED`` (``HELD``, and the tables do not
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
# --- scratch slots (offsets into the scratch region). Slots that overlap are never live at once:
#     the kinematics' (joint transform, placed transform) are done before the inertias' block is used
BLOCK = 0                   #: a 6x6 (36): ``compiled_inertias``' ``I R^T`` and the copy a shift works on
JOINT_ROTATION, JOINT_TRANSLATION = 0, 9       #: ``X_J = (R, p)`` of one joint (9 row-major, 3)
PLACED_ROTATION, PLACED_TRANSLATION = 12, 21   #: ``jM * X_J = (A, a)`` (9 row-major, 3)
WRENCH = 36                 #: a wrench carried up the tree (6): ``inertia_sum``'s ``F_b``, ``velocity_sum``'s ``f``
WRENCH_PAIR = 42            #: ``velocity_sum``'s ``g = [Ic J'_b; -Bc^T J'_b]`` (12), carried with ``f``
PINOCCHIO_ORIGIN = 100      #: the origin link's world placement read from Pinocchio's pass (12, SE3 layout)
ORIGIN_PLACEMENT = 112      #: the origin link's world placement of the compiled kinematics (12, SE3 layout)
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
    ``joint_types`` (n,) codes of ``compiled_kinematics.py`` (-1: Pinocchio computes the kinematics);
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


class Views(NamedTuple):
    """numpy views of the tables, by name: what the numpy twin (``numpy_twin.py``) reads and
    writes, the same floats the compiled kernels reach through :class:`Tables` (one layout for
    every route; tests compare the state the routes leave here)."""

    link_inertias: np.ndarray       #: (n, 6, 6) ``I_i`` in the joint frames (``LINK_CONST`` ``INERTIA``)
    armature: np.ndarray            #: (nv,) (``COLUMN_CONST`` ``ARMATURE``)
    placements: np.ndarray          #: (n, 12) ``oM_i`` in the origin link's frame (``LINK_STATE`` ``OM``)
    world_inertias: np.ndarray      #: (n, 6, 6) ``oI_i`` about each joint (``OI``)
    composite_inertias: np.ndarray  #: (n, 6, 6) ``Ic_i`` about each joint (``IC``)
    twists: np.ndarray              #: (n, 6) ``nu_i`` at each joint (``NU``)
    jacobian: np.ndarray            #: (nv, 6) column b of ``J`` at its joint (``COLUMN_STATE`` ``JAC``)
    jacobian_rate: np.ndarray       #: (nv, 6) column b of ``dJ`` (``DJAC``)
    change: np.ndarray              #: (2, 6, 6) ``T = [T_b, d/dt T_b]`` (``CHANGE``)
    normalized_q: np.ndarray        #: (nq,) ``q`` with its unit groups renormalized (``QN``)


def views(ints: np.ndarray, buf: np.ndarray) -> Views:
    """The :class:`Views` of ``(ints, buf)`` (no copy: every view is checked to share ``buf``)."""
    def part(slot: int, start: int, width: int, shape: tuple[int, ...]) -> np.ndarray:
        out = table(ints, buf, slot)[:, start:start + width].view()
        out.shape = shape                          # raises rather than copy
        return out

    n, nv = int(ints[N]), int(ints[NV])
    return Views(part(LINK_CONST, INERTIA, 36, (n, 6, 6)), part(COLUMN_CONST, ARMATURE, 1, (nv,)),
                 part(LINK_STATE, OM, 12, (n, 12)), part(LINK_STATE, OI, 36, (n, 6, 6)),
                 part(LINK_STATE, IC, 36, (n, 6, 6)), part(LINK_STATE, NU, 6, (n, 6)),
                 part(COLUMN_STATE, JAC, 6, (nv, 6)), part(COLUMN_STATE, DJAC, 6, (nv, 6)),
                 change(ints, buf), normalized_q(ints, buf))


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
        """The compiled twin of :func:`table`: one view per table (:class:`Tables`), made once per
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
        return Tables(li, owner, sup, lc, cc, ls, cs, sc)
