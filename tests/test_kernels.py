"""The compiled twins of the formulations' numpy code (``vmpin/kernels/``) against it: the
velocity-change kernels against ``base_transform``, ``base_transform_dot`` and ``to_pinocchio``
of euler-zyx, mixed and inertial; the state check against the group-by-group one; and bad
states through the compiled hot paths, which must say what is wrong as the slow path does.

Tolerances: 1e-15 absolute on rotations and unit quaternions (entries of size 1, a few
roundings each); 1e-14 relative to |v| on the time derivatives (one product more).
"""

from __future__ import annotations

import copy
import pickle
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin import kernels
from vmpin.state import StateSpace

ROBOTS = ["falcon_bravo7_no_ee", "talos", "ball_wrist_rov", "planar_floating", "space_robot_arm7"]
CHANGES = ["euler-zyx", "mixed", "inertial"]
SOUNDNESS = str(Path(__file__).parent / "data" / "soundness") + "/"
pytestmark = pytest.mark.skipif(not kernels.ENABLED, reason="numba is off: the numpy route is in use")


def _state_kernel(change: str):
    from vmpin.kernels.euler_zyx import euler_zyx_state
    from vmpin.kernels.velocity_change import inertial_state, mixed_state

    return {"mixed": mixed_state, "inertial": inertial_state, "euler-zyx": euler_zyx_state}[change]


def _run(f, q, v):
    """The compiled state kernel of ``f``: ``(q_pin, v_body, T)``."""
    T, q_pin = np.empty((2, 6, 6)), (q.copy() if f.nq == f.model.nq else np.empty(f.model.nq))
    v_body = np.empty(f.nv) if v is not None else np.zeros(0)
    assert _state_kernel(f.name)(q, np.zeros(0) if v is None else v, q_pin, T, v_body, v is not None)
    return q_pin, v_body, T


@pytest.mark.parametrize("change", CHANGES)
@pytest.mark.parametrize("name", ROBOTS)
def test_compiled_base_transforms_equal_the_numpy_ones(name, change):
    f = robot(name).formulation(change)
    assert f.change_code is not None
    rng = np.random.default_rng(4)
    for _ in range(3):
        q, v = f.random_state(rng)
        q_pin, v_body, T = _run(f, q, v)
        q_ref, v_ref = f.to_pinocchio(q, v)
        np.testing.assert_allclose(q_pin, q_ref, rtol=0, atol=1e-15)
        np.testing.assert_allclose(T[0], f.base_transform(f.check_q(q)), rtol=0, atol=1e-15 * (1 + np.abs(q[:3]).max()))
        np.testing.assert_allclose(T[1], f.base_transform_dot(f.check_q(q), v), rtol=0,
                                   atol=1e-14 * (1 + np.abs(v).max()) * (1 + np.abs(q[:3]).max()))
        np.testing.assert_allclose(v_body, v_ref, rtol=0, atol=1e-14 * (1 + np.abs(v).max()) * (1 + np.abs(q[:3]).max()))
        np.testing.assert_array_equal(_run(f, q, None)[2][0], T[0])
        bad = q.copy()
        bad[4] = np.nan
        assert not _state_kernel(change)(bad, v, q_pin, T, v_body, True)


@pytest.mark.parametrize("name", ROBOTS)
def test_compiled_state_check_equals_the_group_by_group_one(name):
    space, plain = StateSpace(robot(name).model), StateSpace(robot(name).model)
    plain._normalize = None
    rng = np.random.default_rng(4)
    for _ in range(3):
        q = space.random_configuration(rng)
        q[3:7] *= 1 + 1e-9                            # within the tolerance: renormalized
        assert np.abs(space.check_q(q) - plain.check_q(q)).max() <= 1e-15
        assert np.abs(space.check_q(q) - space._check_q_slow(q, "q")).max() <= 1e-15


@pytest.mark.parametrize("formulation", ["body", "body on Pinocchio's kinematics", *CHANGES])
@pytest.mark.parametrize("name", ROBOTS)
def test_bad_states_through_the_compiled_paths_say_what_is_wrong(name, formulation):
    r = robot(name)
    if formulation == "body on Pinocchio's kinematics":       # the state check of prepare_given
        f = type(r.formulation("body"))(r, route="pinocchio")
    else:
        f = r.formulation(formulation)
    q, v = f.random_state(np.random.default_rng(5))
    bad = q.copy()
    bad[0] = np.nan
    for call in (lambda: f.inertia(bad), lambda: f.coriolis(bad, v), lambda: f.inertia_dot(bad, v),
                 lambda: f.inertia_and_coriolis(bad, v)):
        with pytest.raises(vmpin.InvalidState, match=r"q\[0\] is nan"):
            call()
    v_bad = v.copy()
    v_bad[-1] = np.inf
    for call in (f.coriolis, f.inertia_and_coriolis):
        with pytest.raises(vmpin.InvalidState, match=rf"v\[{f.nv - 1}\] is inf"):
            call(q, v_bad)
        with pytest.raises(vmpin.InvalidState, match="shape"):
            call(q, v[:-1])
    if formulation != "euler-zyx":                   # a quaternion of norm 1.1 is refused, by joint
        q2 = q.copy()
        q2[3:7] *= 1.1
        with pytest.raises(vmpin.InvalidState, match="quaternion of joint"):
            f.inertia(q2)
    if r.state_space._circles:                        # a (cos, sin) pair of norm 2 is refused, by name
        joint, i = r.state_space._circles[0]
        q3 = q.copy()
        shift = 1 if formulation == "euler-zyx" else 0   # euler-zyx q has one entry less than Pinocchio's
        q3[i - shift:i - shift + 2] *= 2.0
        with pytest.raises(vmpin.InvalidState, match=joint):
            f.coriolis(q3, v)
    # inputs that are not float64 C vectors take the checked path and give the same numbers (to
    # round-off: the group-by-group check renormalizes even a unit quaternion, changing last bits)
    M = f.inertia(q)
    assert np.abs(f.inertia(list(q)) - M).max() <= 1e-14 * np.abs(M).max()
    Q = np.stack([q, q], axis=1)                      # a non-contiguous column
    C = f.coriolis(q, v)
    assert np.abs(f.coriolis(Q[:, 0], v) - C).max() <= 1e-14 * np.abs(C).max()


def test_the_hot_entry_points_never_compile_another_version():
    """The entry points inertia and sums are compiled for float64 C vectors only (linksums/entry_points.py): other
    inputs (lists, float32, non-contiguous, read-only) are refused at once and take the checked
    path, with the same numbers, instead of compiling a new version for tens of seconds."""
    from vmpin.linksums import entry_points as compiled

    f = robot("falcon_bravo7_no_ee").formulation("body")
    q, v = f.random_state(np.random.default_rng(2))
    M, C = f.inertia(q), f.coriolis(q, v)
    frozen = q.copy()
    frozen.flags.writeable = False
    Q = np.stack([q, q], axis=1)
    for q_in, v_in in ((list(q), list(v)), (frozen, v.astype(np.float32).astype(float)), (Q[:, 0], v),
                       (q.astype(np.float32), v.astype(np.float32))):
        scale = 1e-6 if np.asarray(q_in).dtype == np.float32 else 1e-14      # float32 rounds q itself
        assert np.abs(f.inertia(q_in) - M).max() <= scale * np.abs(M).max()
        assert np.abs(f.coriolis(q_in, v_in) - C).max() <= max(scale, 1e-7 if v_in is not v else 0) * np.abs(C).max()
    assert len(compiled.inertia.signatures) == 1 and len(compiled.sums.signatures) == 1


def test_the_pinocchio_route_entry_points_never_compile_another_version():
    """The Pinocchio route calls the same entry points (inertia, sums, inertia_and_sums), compiled
    for float64 C vectors only: other inputs take the checked path (the same numbers) instead."""
    from vmpin.linksums import entry_points as compiled

    r = robot("falcon_bravo7_no_ee")
    f, ref = type(r.formulation("body"))(r, route="pinocchio"), r.formulation("body")
    q, v = f.random_state(np.random.default_rng(2))
    M, C = ref.inertia(q), ref.coriolis(q, v)
    frozen = q.copy()
    frozen.flags.writeable = False
    Q = np.stack([q, q], axis=1)
    for q_in, v_in in ((list(q), list(v)), (frozen, v), (Q[:, 0], v), (q.astype(np.float32), v)):
        scale = 1e-6 if np.asarray(q_in).dtype == np.float32 else 1e-14
        assert np.abs(f.inertia(q_in) - M).max() <= scale * np.abs(M).max()
        assert np.abs(f.coriolis(q_in, v_in) - C).max() <= scale * np.abs(C).max()
        both = f.inertia_and_coriolis(q_in, v_in)
        assert np.abs(both[0] - M).max() <= scale * np.abs(M).max()
        assert np.abs(both[1] - C).max() <= scale * np.abs(C).max()
    for kernel in (compiled.inertia, compiled.sums, compiled.inertia_and_sums):
        assert len(kernel.signatures) == 1


class _CountingPasses:
    """Counts Pinocchio's passes of one (model, data) while letting them run."""

    def __init__(self, monkeypatch, data):
        self.count, self.data = 0, data
        for name in ("forwardKinematics", "computeJointJacobians", "computeJointJacobiansTimeVariation"):
            original = getattr(pin, name)

            def counted(model, d, *args, _original=original):
                if d is self.data:
                    self.count += 1
                return _original(model, d, *args)

            monkeypatch.setattr(pin, name, counted)


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "anymal_kinova", "space_robot_arm7"])
def test_the_pinocchio_route_runs_a_pass_only_when_its_tables_cannot_hold_q(name, monkeypatch):
    """The Pinocchio-kinematics route runs its pass on a new q object before the kernel, and skips it
    when q is the object of the call before, whose kinematics the tables may hold: the kernel
    compares q with its key entry by entry and asks for the pass when they differ. So M then C at
    one q run one pass, and every way of changing q gives that q's numbers: the same object
    changed in place, a copy, a quaternion off by 1e-9 (renormalized: the pass then runs on the
    renormalized q, as the compiled route uses it), another pass on the robot's pin.Data in
    between, new link inertias. Reference: the compiled route, to round-off (1e-14 of |M|, of
    |M| |v| for C: a few roundings of the same sums in another frame)."""
    r = robot(name)
    ref = r.formulation("body")
    passes = _CountingPasses(monkeypatch, r.data)     # before the route is built: its paths hold the functions
    f = type(ref)(r, route="pinocchio")
    k = f.kinematics
    assert k.route == "pinocchio" and k.pinocchio.bulk and not k.dj_from_pinocchio and k.data is r.data
    assert k.j_from_subspaces                         # every joint's S is constant: forwardKinematics passes
    passes.count = 0                                  # (building it ran three, reading joint axes and the layout)
    rng = np.random.default_rng(11)
    states = [f.random_state(rng) for _ in range(3)]

    def same(q, v, M, C):
        M_ref, C_ref = ref.inertia(np.array(q)), ref.coriolis(np.array(q), v)
        scale = np.abs(M_ref).max()
        assert np.abs(M - M_ref).max() <= 1e-14 * scale
        assert np.abs(C - C_ref).max() <= 1e-14 * scale * (1 + np.abs(v).max())

    q, v = states[0][0].copy(), states[0][1]
    same(q, v, f.inertia(q), f.coriolis(q, v))
    assert passes.count == 1                          # one pass for M and C at one q
    same(q, v, *f.inertia_and_coriolis(q, v))
    assert passes.count == 1
    q[:] = states[1][0]                               # the same object, changed in place
    same(q, v, f.inertia(q), f.coriolis(q, v))
    assert passes.count == 2
    q2 = q.copy()                                     # equal values, another object: a pass, the same numbers
    same(q2, v, f.inertia(q2), f.coriolis(q2, v))
    pin.computeJointJacobians(r.model, k.data, states[2][0])   # someone else's pass on the shared Data
    same(q2, v, f.inertia(q2), f.coriolis(q2, v))     # the tables still hold q2's kinematics
    off = states[2][0].copy()
    off[3:7] *= 1 + 1e-9                              # within the tolerance: renormalized
    before = passes.count
    M, C = f.inertia_and_coriolis(off, v)
    assert passes.count == before + 2                 # on q as given, then on the renormalized q
    same(off, v, M, C)
    f.coriolis(off, v)
    assert passes.count == before + 2                 # held: the key is the q as given
    for copy_or_pickle in (copy.deepcopy, pickle.dumps):   # a copy would read this Data's addresses
        with pytest.raises(TypeError, match="cannot be copied or pickled"):
            copy_or_pickle(k)
    ref = type(ref)(r, route="compiled")              # (not the shared robot's own formulation)
    k.set_inertias(k.inertias * 2.0)                  # the tables' world inertias are stale now
    ref.kinematics.set_inertias(ref.kinematics.inertias * 2.0)
    same(off, v, f.inertia(off), f.coriolis(off, v))


def _helical_chain() -> pin.Model:
    """A vehicle with helical joints (unknown to the compiled kinematics, constant motion subspace
    ``[pitch * axis; axis]``), a revolute and a prismatic one, off-axis links."""
    model = pin.Model()
    parent = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3.Identity())
    joints = [pin.JointModelHX(0.05), pin.JointModelHelicalUnaligned(np.array([0.0, 0.6, 0.8]), -0.1),
              pin.JointModelRZ(), pin.JointModelPY()]
    for k, joint in enumerate(joints):
        placement = pin.SE3(pin.rpy.rpyToMatrix(0.3 * k, -0.2, 0.1), np.array([0.2, 0.05 * k, 0.1]))
        parent = model.addJoint(parent, joint, placement, f"j{k}")
        model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3(np.eye(3), np.array([0.0, 0.1, 0.0])))
    return model


@pytest.mark.parametrize("route", ["pinocchio", "numpy"])
def test_helical_joints_take_placements_only_and_their_own_motion_subspaces(route, monkeypatch):
    """Joints whose motion subspace is constant but unknown to the compiled kinematics (helical) take
    the Pinocchio route with ``forwardKinematics`` as its pass: the kernel forms J from Pinocchio's
    placements and each joint's ``data.joints[i].S``, and dJ = nu x J (on the numpy route too, from
    Pinocchio's J). References independent of both:
    Pinocchio's CRBA for M, ``rnea(q, v, 0) - g(q)`` for C v, and central differences of M along v
    (on the manifold) for Mdot = A + A^T (MDOT_HALF), which tests dJ. Tolerances: 1e-12 of |M| (a few
    roundings of the same sums in other frames), 1e-6 relative for the differences (h = 1e-5:
    truncation h^2 |d3M| and round-off eps |M| / h, both below it here)."""
    from vmpin.linksums import LinkKinematics
    from vmpin.linksums import layout as L

    if route == "pinocchio" and not kernels.ENABLED:
        pytest.skip("the Pinocchio-kinematics route is compiled")
    model = _helical_chain()
    data = model.createData()
    passes = _CountingPasses(monkeypatch, data)
    k = LinkKinematics(model, armature=np.array(model.armature), data=data, route=route)
    assert k.route == route and k.j_from_subspaces == (route == "pinocchio") and not k.dj_from_pinocchio
    passes.count = 0
    ref = model.createData()
    rng = np.random.default_rng(21)
    for _ in range(4):
        q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        v = rng.normal(size=model.nv)
        before = passes.count
        M, C = k.inertia(q), k.sums(q, v, L.BODY)
        if route == "pinocchio":
            assert passes.count == before + 1           # one forwardKinematics for M then C at one q
        M_ref = pin.crba(model, ref, q)
        M_ref = np.triu(M_ref) + np.triu(M_ref, 1).T
        scale = np.abs(M_ref).max()
        assert np.abs(M - M_ref).max() <= 1e-12 * scale
        Cv_ref = pin.rnea(model, ref, q, v, np.zeros(model.nv)) - pin.computeGeneralizedGravity(model, ref, q)
        assert np.abs(C @ v - Cv_ref).max() <= 1e-12 * scale * (1 + np.abs(v).max()) ** 2
        h = 1e-5
        dM = (k.inertia(pin.integrate(model, q, h * v)) - k.inertia(pin.integrate(model, q, -h * v))) / (2 * h)
        A = k.sums(q, v, L.MDOT_HALF)
        assert np.abs(A + A.T - dM).max() <= 1e-6 * scale * (1 + np.abs(v).max())


def test_a_pinocchio_dj_is_never_held_across_velocities():
    """Joints whose motion subspace varies (helical, universal) take dJ from Pinocchio's pass with
    v: at the same q object with another v the pass runs again (the numpy route's numbers)."""
    from test_kinematics import unknown_joints
    from vmpin.linksums import LinkKinematics
    from vmpin.linksums import layout as L

    model = unknown_joints()
    given, plain = LinkKinematics(model, route="pinocchio"), LinkKinematics(model, route="numpy")
    assert given.dj_from_pinocchio
    rng = np.random.default_rng(5)
    q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
    for _ in range(3):
        v = rng.normal(size=model.nv)
        C, C_ref = given.sums(q, v, L.BODY), plain.sums(q, v, L.BODY)
        assert np.abs(C - C_ref).max() <= 1e-13 * np.abs(C_ref).max()
        M, C = given.inertia_and_sums(q, v, L.BODY)
        assert np.abs(C - C_ref).max() <= 1e-13 * np.abs(C_ref).max()
        assert np.abs(M - plain.inertia(q)).max() <= 1e-13 * np.abs(M).max()


@pytest.mark.parametrize("name", ROBOTS + ["anymal_kinova", SOUNDNESS + "heavy_rov_light_arm.urdf"])
def test_tables_fit_in_their_arrays(name):
    """layout.view builds the kernels' tables on a raw pointer (no bounds check): every table
    pack lays out must lie inside ints / buf and no two may overlap."""
    from vmpin.linksums import layout as L

    k = robot(name).formulation("body").kinematics
    ints, buf = k._ints, k._buf
    n, nv, nq = int(ints[L.N]), int(ints[L.NV]), int(ints[L.NQ])
    spans = sorted([(int(ints[L.LINK_CONST]), n * L.LINK_CONST_WIDTH), (int(ints[L.COLUMN_CONST]), nv * L.COLUMN_CONST_WIDTH),
                    (int(ints[L.KEY]), 1 + nq), (int(ints[L.QN]), nq), (int(ints[L.LINK_STATE]), n * L.LINK_STATE_WIDTH),
                    (int(ints[L.COLUMN_STATE]), nv * L.COLUMN_STATE_WIDTH), (int(ints[L.SCRATCH]), L.SCRATCH_SIZE),
                    (int(ints[L.F_KEY]), L.F_KEY_SIZE), (int(ints[L.CHANGE]), 72 + nq + nv)])
    assert spans[0][0] >= 2 and spans[-1][0] + spans[-1][1] == len(buf)
    for (a, la), (b, _) in zip(spans, spans[1:]):
        assert a + la <= b
    assert int(ints[L.LINK_INTS]) >= L.HEADER and int(ints[L.LINK_INTS]) + n * L.LINK_INTS_WIDTH <= int(ints[L.OWNER])


@pytest.mark.parametrize("formulation, route", [("body", "compiled"), ("body", "pinocchio"),
                                                ("newton-euler", "compiled"), ("newton-euler", "pinocchio"),
                                                *((change, "compiled") for change in CHANGES)])
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "anymal_kinova", SOUNDNESS + "heavy_rov_light_arm.urdf"])
def test_unit_vehicle_columns_give_the_general_sums(name, formulation, route):
    """layout.UNIT_BASE: the vehicle's Jacobian columns read as e_0..e_5 give the numbers of the
    general products (a product with an exact 0 or 1 adds nothing): the same M, C, Mdot with the
    flag turned off, to round-off of the summation order: 1e-13 of the size of the terms summed,
    |M| for M and |M| |v| for C and Mdot (a 1e5 kg hull's terms cancel to an arm's 0.2 in C's
    vehicle block: 1e-11 apart there, each 1e-16 of the terms)."""
    from vmpin.linksums import layout as L

    r = robot(name)
    f = r.formulation(formulation)
    body = type(r.formulation("body"))(r, route=route)
    if formulation == "body":
        f = body
    elif formulation == "newton-euler":
        f = type(r.formulation("newton-euler"))(r, route=route)
    ints = f.body.kinematics._ints if hasattr(f, "body") else f.kinematics._ints
    assert ints[L.UNIT_BASE] == 1
    rng = np.random.default_rng(8)
    for _ in range(3):
        q, v = f.random_state(rng)
        ints[L.UNIT_BASE] = 1
        unit = f.inertia(q), f.coriolis(q, v), f.inertia_dot(q, v)
        ints[L.UNIT_BASE] = 0
        general = f.inertia(q), f.coriolis(q, v), f.inertia_dot(q, v)
        ints[L.UNIT_BASE] = 1
        size = np.abs(general[0]).max()
        for a, b, scale in zip(unit, general, (size, size * np.abs(v).max(), size * np.abs(v).max())):
            assert np.abs(a - b).max() <= 1e-13 * scale


def test_numba_cache_is_emptied_when_any_kernel_source_changes(tmp_path):
    """numba keys a cached entry point on its own file only; the stamp covers every kernel file."""
    from vmpin.kernels import _invalidate_stale_cache

    (tmp_path / "entry.py").write_text("def f(): pass\n")
    (tmp_path / "callee.py").write_text("def g(): return 1\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "entry.f-1.py311.nbi").write_bytes(b"index")
    (cache / "entry.f-1.py311.1.nbc").write_bytes(b"code")
    (cache / "entry.cpython-311.pyc").write_bytes(b"python's own")
    assert _invalidate_stale_cache(tmp_path)                 # no stamp yet: emptied, stamped
    assert sorted(p.name for p in cache.iterdir()) == ["entry.cpython-311.pyc", "vmpin-kernels.sha256"]
    (cache / "entry.f-1.py311.nbi").write_bytes(b"index")    # numba writes its cache again
    assert not _invalidate_stale_cache(tmp_path)             # nothing changed: kept
    assert (cache / "entry.f-1.py311.nbi").exists()
    (tmp_path / "callee.py").write_text("def g(): return 2\n")   # only the callee changes
    assert _invalidate_stale_cache(tmp_path)
    assert not (cache / "entry.f-1.py311.nbi").exists()
    # with the sources named (linksums/: its compiled files and another folder's): a listed file in
    # another folder empties the cache, an unlisted one of the folder (Python only) does not
    other = tmp_path / "other"
    other.mkdir()
    (other / "inlined.py").write_text("def h(): return 1\n")
    (tmp_path / "python_only.py").write_text("x = 1\n")
    sources = [tmp_path / "entry.py", tmp_path / "callee.py", other / "inlined.py"]
    (cache / "entry.f-1.py311.nbi").write_bytes(b"index")
    assert _invalidate_stale_cache(tmp_path, sources)          # another set of sources: a new stamp, emptied
    (cache / "entry.f-1.py311.nbi").write_bytes(b"index")
    (tmp_path / "python_only.py").write_text("x = 2\n")
    assert not _invalidate_stale_cache(tmp_path, sources)
    (other / "inlined.py").write_text("def h(): return 2\n")
    assert _invalidate_stale_cache(tmp_path, sources)
    assert not (cache / "entry.f-1.py311.nbi").exists()
