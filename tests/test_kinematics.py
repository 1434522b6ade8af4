"""Forward kinematics: the compiled kernel (``linksums/compiled_kinematics.py``) and the bulk read of
Pinocchio's own (``linksums/pinocchio_binding.py``) against Pinocchio's
``forwardKinematics`` / ``computeJointJacobians`` / ``computeJointJacobiansTimeVariation``.

Tolerance 1e-13 relative to the largest entry: a placement is a product of at most ~10
rotations and translations (one per joint on the path), each exact to a few ulps, so the
round-off is ~10 eps ~ 2e-15; 1e-13 leaves room for the different order of operations.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin import kernels, linksums
from vmpin.bench.robot_set import chain, tree
from vmpin.linksums import LinkKinematics, layout, pinocchio_binding
from vmpin.linksums.compiled_kinematics import joint_code

DATA = Path(__file__).parent / "data" / "performance"
TOL = 1e-13
needs_numba = pytest.mark.skipif(not kernels.ENABLED, reason="numba is off: the numpy route is in use")


def every_joint(tree_shaped: bool = False) -> pin.Model:
    """A free-flyer carrying every joint type the compiled kernel knows (the unaligned continuous one
    comes from a URDF: rov_odd_axes), at odd placements
    (a chain, or each joint on its own branch)."""
    rng = np.random.default_rng(5)
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(base, pin.Inertia.Random(), pin.SE3.Identity())
    axis = np.array([0.36, -0.48, 0.8])
    joints = [pin.JointModelTranslation(), pin.JointModelSpherical(), pin.JointModelPlanar(), pin.JointModelPX(),
              pin.JointModelPrismaticUnaligned(axis), pin.JointModelRUBY(),
              pin.JointModelRUBZ(), pin.JointModelRX(),
              pin.JointModelRevoluteUnaligned(np.array([0.6, 0.0, 0.8])), pin.JointModelFreeFlyer()]
    parent = base
    for k, joint in enumerate(joints):
        placement = pin.SE3(pin.rpy.rpyToMatrix(*rng.uniform(-1, 1, 3)), rng.uniform(-0.5, 0.5, 3))
        j = model.addJoint(base if tree_shaped else parent, joint, placement, f"j{k}")
        model.appendBodyToJoint(j, pin.Inertia.Random(), pin.SE3.Identity())
        parent = j
    return model


def _models():
    out = {name: robot(name).model for name in ("falcon_bravo7_no_ee", "talos", "ball_wrist_rov", "planar_floating",
                                                  "borinot", "centauro")}
    out.update({p.stem: vmpin.load(p).model for p in sorted(DATA.iterdir())})
    out.update(every_joint_chain=every_joint(), every_joint_tree=every_joint(True), chain_30=chain(30).model,
               tree_42=tree(6).model)
    return out


MODELS = _models()


def _configurations(model: pin.Model, count: int = 3) -> list[np.ndarray]:
    space = vmpin.state.StateSpace(model)
    rng = np.random.default_rng(1)
    return [space.random_configuration(rng) for _ in range(count)]


def _about_origin(lk: LinkKinematics, data: pin.Data, J: np.ndarray, dJ: np.ndarray):
    """Pinocchio's placements, J and dJ in the origin link's frame ``F``, as the compiled kinematics
    give them (written out here with Pinocchio's SE3: ``F^-1 oM_k``, twists ``F^-1.act``)."""
    F = data.oMi[lk.origin + 1].copy()
    Finv = F.inverse()
    placements = [Finv * data.oMi[i] for i in range(1, lk.model.njoints)]
    oM = np.array([np.concatenate([np.asarray(M.rotation).ravel(order="F"), M.translation]) for M in placements])
    act = lambda A: np.column_stack([Finv.act(pin.Motion(A[:, b])).vector for b in range(A.shape[1])])   # noqa: E731
    return oM, act(J), act(dJ)


@needs_numba
@pytest.mark.parametrize("name", list(MODELS))
def test_compiled_placements_and_jacobians_equal_pinocchio(name):
    model = MODELS[name]
    lk, data = LinkKinematics(model, route="compiled"), model.createData()
    rng = np.random.default_rng(2)
    for q in _configurations(model):
        v = rng.normal(size=model.nv)
        oM, J = lk._kinematics(q)
        _, _, dJ, _ = lk._world(q, v)                 # dJ = nu x J (constant motion subspaces)
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        ref, J_ref, dJ_ref = _about_origin(lk, data, np.array(data.J), np.array(data.dJ))
        assert np.abs(oM - ref).max() <= TOL * max(1.0, np.abs(ref).max())
        assert np.abs(J - J_ref).max() <= TOL * np.abs(J_ref).max()
        assert np.abs(dJ - dJ_ref).max() <= TOL * (np.abs(dJ_ref).max() + np.abs(J_ref).max())


@pytest.mark.parametrize("name", list(MODELS))
def test_bulk_view_of_pinocchio_placements_is_pinocchio_element_by_element(name):
    model = MODELS[name]
    data = model.createData()
    view = pinocchio_binding.placement_view(model, data)
    assert view is not None, "the layout check failed on this build: the element-by-element route runs"
    assert not view.flags.writeable
    for q in _configurations(model):
        pin.forwardKinematics(model, data, q)
        np.testing.assert_array_equal(view, pinocchio_binding.element_copy(data))


@pytest.mark.parametrize("route", ["numpy", "pinocchio"] if kernels.ENABLED else ["numpy"])
def test_placements_element_by_element_when_the_layout_check_fails(monkeypatch, route):
    """Another Pinocchio build may lay data.oMi out differently: then the copy route, same numbers
    (on the Pinocchio-kinematics route the kernels read the copy, refreshed after every pass)."""
    model = MODELS["rov_odd_axes"]
    v = np.random.default_rng(3).normal(size=model.nv)
    bulk = LinkKinematics(model, route=route)
    monkeypatch.setattr(pinocchio_binding, "placement_view", lambda model, data: None)
    copied = LinkKinematics(model, route=route)
    assert bulk.pinocchio.bulk and not copied.pinocchio.bulk
    for q in _configurations(model)[:3]:
        np.testing.assert_array_equal(copied.inertia(q), bulk.inertia(q))
        np.testing.assert_array_equal(copied.sums(q, v, layout.BODY), bulk.sums(q, v, layout.BODY))
        for a, b in zip(copied.inertia_and_sums(q, v, layout.BODY), bulk.inertia_and_sums(q, v, layout.BODY)):
            np.testing.assert_array_equal(a, b)


def unknown_joints() -> pin.Model:
    """Joints the compiled kernel does not know: spherical ZYX, universal, helical."""
    model = pin.Model()
    base = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(base, pin.Inertia.Random(), pin.SE3.Identity())
    parent = base
    for k, joint in enumerate([pin.JointModelSphericalZYX(), pin.JointModelUniversal(np.array([1.0, 0, 0]),
                                                                                      np.array([0, 1.0, 0])),
                               pin.JointModelHX(0.05), pin.JointModelRZ()]):
        parent = model.addJoint(parent, joint, pin.SE3(np.eye(3), np.array([0.2, 0.0, 0.1])), f"j{k}")
        model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3.Identity())
    return model


def test_unknown_joint_types_take_pinocchio_kinematics_never_a_wrong_number():
    model = unknown_joints()
    assert [joint_code(model.joints[i])[0] for i in range(2, 5)] == [-1, -1, -1]
    lk = LinkKinematics(model, armature=model.armature)
    assert lk.route == ("pinocchio" if kernels.ENABLED else "numpy") and lk.dj_from_pinocchio
    if kernels.ENABLED:
        with pytest.raises(ValueError, match="JointModelSphericalZYX"):
            LinkKinematics(model, route="compiled")
    data = model.createData()
    rng = np.random.default_rng(4)
    for q in _configurations(model):
        v = rng.normal(size=model.nv)
        np.testing.assert_allclose(lk.inertia(q), pin.crba(model, data, q), rtol=0,
                                   atol=1e-13 * np.abs(pin.crba(model, data, q)).max())
        ref = lk.compute_reference(q, v)                 # Pinocchio's per-link LOCAL Jacobians and dJ
        C = np.einsum("nai,naj->ij", ref.P, lk.inertias @ ref.Pdot
                      - vmpin.spatial.momentum_skew(np.einsum("nab,nb->na", lk.inertias, ref.twist)) @ ref.P)
        assert np.abs(lk.sums(q, v, layout.BODY) - C).max() <= 1e-12 * np.abs(C).max()


@pytest.mark.parametrize("route", ["compiled", "pinocchio", "numpy"] if kernels.ENABLED else ["numpy"])
def test_far_from_the_world_origin_M_and_C_keep_their_accuracy(route):
    """M and C of the body formulation do not depend on the vehicle's position. Taken about the
    vehicle (``LinkKinematics.origin``) the compiled route gets the same numbers at 2000 km
    (the translation never enters); Pinocchio's kinematics are about the world origin, so its
    Jacobians carry eps |p| of round-off (relative, for a robot ~1 m across), and the sums no
    more (world-origin sums would lose |p|^2 eps: 3e-3 relative in C at 1000 km, measured on
    the probe-model version)."""
    model = MODELS["rov_odd_axes"]
    lk = LinkKinematics(model, route=route)
    q = _configurations(model)[0]
    v = np.random.default_rng(8).normal(size=model.nv)
    M, C = lk.inertia(q), lk.sums(q, v, layout.BODY)
    for distance in (1e3, 1e6):
        far = q.copy()
        far[:3] += distance * np.array([1.0, -2.0, 0.5])
        tol = 1e-15 if route == "compiled" else np.finfo(float).eps * np.abs(far[:3]).max()
        assert np.abs(lk.inertia(far) - M).max() <= tol * np.abs(M).max()
        assert np.abs(lk.sums(far, v, layout.BODY) - C).max() <= tol * np.abs(C).max()


def test_the_origin_follows_a_fixed_base_s_root_slides():
    model = pin.Model()
    parent = 0
    for k, joint in enumerate([pin.JointModelPX(), pin.JointModelPZ(), pin.JointModelRY(), pin.JointModelRY()]):
        parent = model.addJoint(parent, joint, pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.1])), f"j{k}")
        model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3.Identity())
    assert LinkKinematics(model).origin == 1
    assert LinkKinematics(MODELS["falcon_bravo7_no_ee"]).origin == 0


def test_routes_are_chosen_by_joint_types_and_numba():
    assert LinkKinematics(MODELS["every_joint_tree"]).route == ("compiled" if kernels.ENABLED else "numpy")
    with pytest.raises(ValueError, match="route must be one of"):
        LinkKinematics(MODELS["chain_30"], route="fast")
    assert set(linksums.ROUTES) == {"auto", "compiled", "pinocchio", "numpy"}
