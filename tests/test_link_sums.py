"""The link sums (M, C, Mdot) on every route against independent references, and the
link-inertia seam (``LinkKinematics(model, inertias=...)``, ``BodyFormulation(robot, inertias=...)``).

References: Pinocchio's CRBA; the per-link route ``compute_reference`` (Pinocchio's LOCAL
Jacobians and their time variation, one link at a time) summed as the paper writes eq. 6,
7, 13; a recursive Newton-Euler with 6x6 link inertias written here from the textbook
(Featherstone's RNEA: ``f_i = I_i a_i + v_i x* I_i v_i``, forces passed to the parent), which
holds for any symmetric constant body-frame inertia, so it also checks a fluid's added mass.

Tolerances: 1e-12 relative between routes and against the per-link sums (each entry is a
sum of a few dozen products of 6x6 blocks: round-off ~1e-15 relative); 1e-10 against the
RNEA (a different recursion; its round-off grows with depth and mass ratios: ~1e-13 seen).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel, robot
from vmpin import kernels
from vmpin.bench.robot_set import chain, tree
from vmpin.formulations.body import BodyFormulation
from vmpin.linksums import LinkKinematics
from vmpin.linksums import layout
from vmpin.spatial import force_cross, momentum_skew

DATA = Path(__file__).parent / "data" / "performance"
ROUTES = ["compiled", "pinocchio", "numpy"] if kernels.ENABLED else ["numpy"]
KINDS = {"body": layout.BODY, "newton-euler": layout.NEWTON_EULER, "mdot-half": layout.MDOT_HALF}


def _robots():
    out = {name: robot(name) for name in ("falcon_bravo7_no_ee", "talos", "ball_wrist_rov", "planar_floating",
                                          "space_robot_arm7")}
    out.update({p.stem: vmpin.load(p) for p in sorted(DATA.iterdir())})
    out.update(chain_20=chain(20), tree_30=tree(4))
    return out


ROBOTS = _robots()


def _states(r: vmpin.Robot, count: int = 2, seed: int = 0):
    rng = np.random.default_rng(seed)
    return [r.random_state(rng) for _ in range(count)]


def reference_sums(lk: LinkKinematics, q: np.ndarray, v: np.ndarray, inertias: np.ndarray) -> dict[str, np.ndarray]:
    """eq. 6, 7 (corrected), the Newton-Euler C and sum P^T I Pdot, from Pinocchio's per-link objects."""
    s = lk.compute_reference(q, v)
    h = np.einsum("nab,nb->na", inertias, s.twist)
    return {"M": np.einsum("nai,nab,nbj->ij", s.P, inertias, s.P),
            "body": np.einsum("nai,naj->ij", s.P, inertias @ s.Pdot - momentum_skew(h) @ s.P),
            "newton-euler": np.einsum("nai,naj->ij", s.P, inertias @ s.Pdot + force_cross(s.twist) @ inertias @ s.P),
            "mdot-half": np.einsum("nai,naj->ij", s.P, inertias @ s.Pdot)}


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("name", list(ROBOTS))
def test_every_route_equals_the_per_link_sums(name, route):
    model = ROBOTS[name].model
    lk = LinkKinematics(model, route=route)
    for q, v in _states(ROBOTS[name]):
        ref = reference_sums(lk, q, v, lk.inertias)
        assert rel(lk.inertia(q), ref["M"]) <= 1e-12
        for kind, code in KINDS.items():
            assert rel(lk.sums(q, v, code), ref[kind]) <= 1e-12, kind


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "twin_arm_rov", "tree_30"])
def test_velocity_change_sums_are_the_congruence(name, route):
    """With J' = J T: T^T M T and T^T (C T + M Tdot), armature included (talos-like rotor inertias here)."""
    r = ROBOTS[name]
    armature = np.linspace(0.0, 0.3, r.nv)
    lk = LinkKinematics(r.model, armature=armature, route=route)
    mixed = r.formulation("mixed")
    for q, v_pin in _states(r):
        _, v = mixed.from_pinocchio(q, v_pin)
        T, Td = mixed.velocity_transform(q), mixed.velocity_transform_dot(q, v)
        stack = np.stack([T[:6, :6], Td[:6, :6]])
        ref = reference_sums(lk, q, v_pin, lk.inertias)
        M = ref["M"] + np.diag(armature)
        assert rel(lk.inertia(q, stack), T.T @ M @ T) <= 1e-12
        assert rel(lk.sums(q, v_pin, layout.BODY, T=stack), T.T @ (ref["body"] @ T + M @ Td)) <= 1e-12
        A = T.T @ ref["mdot-half"] @ T + T.T @ M @ Td
        assert rel(lk.sums(q, v_pin, layout.MDOT_HALF, T=stack), A) <= 1e-12


@pytest.mark.skipif(not kernels.ENABLED, reason="one route without numba: nothing to compare")
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "talos", "ball_wrist_rov", "planar_floating", "tree_30"])
def test_every_route_leaves_the_same_state_in_the_shared_tables(name):
    """One layout for every route (``layout.Views``): after the same call the numpy twin and the
    compiled routes hold the same placements, Jacobian and its rate, world and composite inertias
    and twists in the same slots. Reference: the numpy twin (Pinocchio's pass, then numpy). Each
    array within 1e-12 of its largest entry (a few dozen roundings of the same products in another
    order; a unit vehicle column is exact on the compiled route, round-off of Pinocchio's on the twin)."""
    r = ROBOTS[name]
    ks = {route: LinkKinematics(r.model, route=route) for route in ROUTES}
    for q, v in _states(r):
        for k in ks.values():
            k.sums(q, v, layout.BODY)
        twin = ks["numpy"].tables
        for route in ("compiled", "pinocchio"):
            tables = ks[route].tables
            for field in ("placements", "jacobian", "jacobian_rate", "world_inertias", "composite_inertias",
                          "twists"):
                ours, ref = getattr(tables, field), getattr(twin, field)
                assert np.isfinite(ours).all(), (route, field)
                assert np.abs(ours - ref).max() <= 1e-12 * max(np.abs(ref).max(), 1e-300), (route, field)


def rnea_6x6(model: pin.Model, inertias: np.ndarray, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """tau = M(q) a + C(q, v) v for link inertias ``inertias`` (any symmetric 6x6, joint frames):
    Pinocchio's forward kinematics gives each link's LOCAL twist and acceleration; the
    dynamics is the textbook recursion, here."""
    data = model.createData()
    pin.forwardKinematics(model, data, q, v, a)
    f = [np.zeros(6) for _ in range(model.njoints)]
    for i in range(1, model.njoints):
        I, nu, acc = inertias[i - 1], data.v[i].vector, data.a[i].vector
        f[i] = I @ acc + force_cross(nu) @ (I @ nu)
    tau = np.zeros(model.nv)
    for i in range(model.njoints - 1, 0, -1):
        joint = model.joints[i]
        tau[joint.idx_v:joint.idx_v + joint.nv] = data.joints[i].S.T @ f[i]
        if model.parents[i] > 0:
            f[model.parents[i]] = f[model.parents[i]] + data.liMi[i].act(pin.Force(f[i])).vector
    return tau


def added_mass(n: int, seed: int) -> np.ndarray:
    """Random symmetric positive definite 6x6 per link with no rigid-body structure (like a
    fluid's added mass: couples linear and angular motion, unequal translational terms)."""
    rng = np.random.default_rng(seed)
    G = rng.normal(size=(n, 6, 6))
    return 0.3 * G @ G.transpose(0, 2, 1) + 0.05 * np.eye(6)


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("name", ["rov_odd_axes", "twin_arm_rov", "ball_slide_drone", "talos"])
def test_added_mass_inertias_match_a_textbook_newton_euler(name, route):
    r = ROBOTS[name] if name in ROBOTS else robot(name)
    base = BodyFormulation(r)
    inertias = base.link_inertias + added_mass(len(base.link_inertias), 3)
    f = BodyFormulation(r, inertias=inertias, route=route)
    np.testing.assert_array_equal(f.link_inertias, 0.5 * (inertias + inertias.transpose(0, 2, 1)))
    rng = np.random.default_rng(7)
    for q, v in _states(r, seed=1):
        a = rng.normal(size=r.nv)
        tau = rnea_6x6(r.model, f.link_inertias, q, v, a) + f.armature * a
        assert rel(f.inertia(q) @ a + f.coriolis(q, v) @ v, tau) <= 1e-10
        ref = reference_sums(f.kinematics, q, v, f.link_inertias)
        assert rel(f.coriolis(q, v), ref["body"]) <= 1e-12
        # Property 2 with added mass: Mdot - 2C skew (Mdot by central differences on the manifold)
        h = 1e-6
        Mdot = (f.inertia(pin.integrate(r.model, q, h * v)) - f.inertia(pin.integrate(r.model, q, -h * v))) / (2 * h)
        N = Mdot - 2 * f.coriolis(q, v)
        assert np.abs(N + N.T).max() <= 1e-6 * (np.abs(Mdot).max() + 2 * np.abs(f.coriolis(q, v)).max())
        assert rel(f.inertia_dot(q, v), Mdot) <= 1e-6


def test_the_inertias_seam_refuses_what_is_not_a_symmetric_6x6_per_link():
    f = BodyFormulation(ROBOTS["rov_odd_axes"])
    n = len(f.link_inertias)
    good = f.link_inertias.copy()
    for bad, match in [(good[:-1], r"shape \(6, 6, 6\)"), (np.where(np.eye(6) > 0, np.nan, good), "not finite"),
                       (good + np.triu(np.ones((6, 6)), 1) * 1e-3, "not symmetric")]:
        with pytest.raises(vmpin.InvalidModel, match=match):
            f.kinematics.set_inertias(bad)
    assert n == 6
    q, v = ROBOTS["rov_odd_axes"].random_state(0)
    C0 = f.coriolis(q, v)
    f.kinematics.set_inertias(2.0 * good)                 # the cached world inertias are refreshed
    assert rel(f.coriolis(q, v), 2.0 * C0) <= 1e-14
    with pytest.raises(ValueError):
        f.link_inertias[0, 0, 0] = 1.0                    # a read-only copy: set_inertias is the way in


def test_one_pinocchio_data_per_robot_and_no_cubic_buffers():
    """pin.Data holds nv^3 tensors: formulations share the robot's, and the kernels' buffers grow
    like n (links) times nv, not (nv + 3 n)^3 as the probe model of earlier versions did."""
    r = chain(60)
    fs = [r.formulation(name) for name in r.formulations()]
    assert all(f.data is r.data for f in fs)
    assert all(f.body.data is r.data for f in fs if hasattr(f, "body"))
    lk = fs[0].kinematics
    assert lk.data is r.data and lk.model is r.model
    assert lk._buf.size <= 200 * (lk.n + lk.nv) + 2 * r.nq + 4


def far_carriage_arm(rail: float) -> vmpin.Robot:
    """A 40 kg vehicle with a flap (so that no sum may follow the rail to the carriage) and a 2 kg
    carriage on a rail along an oblique axis, carrying a 3-joint arm of 0.1 m, 0.05 kg links: at
    ``q_rail = rail`` the arm is ``rail / 0.1`` link lengths from the vehicle."""
    model = pin.Model()
    model.name = "far_carriage_arm"
    base = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(base, pin.Inertia(40.0, np.array([0.05, 0.0, 0.02]), np.diag([3.0, 5.6, 6.9])),
                            pin.SE3.Identity())
    flap = model.addJoint(base, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([0.6, 0, 0])), "flap")
    model.appendBodyToJoint(flap, pin.Inertia(1.5, np.array([0.3, 0, 0]), np.diag([6e-4, 0.045, 0.045])),
                            pin.SE3.Identity())
    axis = np.array([0.3, 1.0, -0.2]) / np.linalg.norm([0.3, 1.0, -0.2])
    rail_joint = model.addJoint(base, pin.JointModelPrismaticUnaligned(axis), pin.SE3(np.eye(3), np.array([0, 0.5, 0])),
                                "rail")
    model.appendBodyToJoint(rail_joint, pin.Inertia(2.0, np.zeros(3), np.diag([0.02, 0.02, 0.03])), pin.SE3.Identity())
    parent = rail_joint
    for k, joint in enumerate((pin.JointModelRZ(), pin.JointModelRY(), pin.JointModelRX())):
        placement = pin.SE3(pin.rpy.rpyToMatrix(0.1 * k, -0.2, 0.3), np.array([0.0, 0.0, 0.1]) if k == 0
                            else np.array([0.1, 0.0, 0.0]))
        parent = model.addJoint(parent, joint, placement, f"arm_{k + 1}")
        model.appendBodyToJoint(parent, pin.Inertia(0.05, np.array([0.05, 0.0, 0.0]),
                                                    np.diag([2e-5, 5e-5, 5e-5]) * (1 + 0.1 * k)), pin.SE3.Identity())
    lo, hi = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    lo[7:], hi[7:] = -3.0, 3.0
    lo[8], hi[8] = 0.0, rail
    model.lowerPositionLimit, model.upperPositionLimit = lo, hi
    return vmpin.Robot(model, name=model.name, source="tests/test_link_sums.py")


@pytest.mark.parametrize("given", [False, True])
@pytest.mark.parametrize("route", ROUTES)
def test_sums_keep_their_precision_thousands_of_link_lengths_from_the_vehicle(route, given):
    """M and C v at an arm 30 000 link lengths from the vehicle (a 3 km rail), the vehicle itself
    1 km from the world's origin in a random attitude, against the textbook Newton-Euler
    recursion above (Pinocchio's LOCAL twists: every quantity in the link's own frame, no far
    point): M column by column (``a = e_j``, ``v = 0``), then ``C v`` (``a = 0``).

    Sums about one point lose ``eps (|p_link - p| / r_link)^2``: the earlier version, which took
    them about the vehicle, was off by 5.4e-9 here (M, compiled). Taken about each column's joint
    in the vehicle's frame they lose ``eps |p_link - p| / r_link`` at most (differences of
    positions 3 km out, Pinocchio's world placements 1 km out on the routes that read them:
    ~1e-11); measured 7e-14 compiled, 8e-13 on Pinocchio's kinematics. Tolerance 1e-10, entry by
    entry in Jacobi-scaled units (``|dM_ij| / sqrt(M_ii M_jj)``, and row by row for C v against
    ``sum_j |C_ij v_j|``): ten times that linear bound, 50 times below the old figure.
    ``given``: the inertias passed in (the general 6x6 form; the numpy route's M is then its
    link sums, not Pinocchio's CRBA)."""
    r = far_carriage_arm(3000.0)
    model = r.model
    lk = LinkKinematics(model, route=route)
    if given:
        lk.set_inertias(lk.inertias)
    rng = np.random.default_rng(5)
    for rail in (2999.0, 1500.0, 0.4):
        q, v = r.random_state(rng)
        q[:3] = rng.normal(size=3) * 1000.0
        q[8] = rail
        M = lk.inertia(q)
        Mref = np.column_stack([rnea_6x6(model, lk.inertias, q, np.zeros(r.nv), e) for e in np.eye(r.nv)])
        s = 1.0 / np.sqrt(np.diag(Mref))
        C = lk.sums(q, v, layout.BODY)
        Cv_ref = rnea_6x6(model, lk.inertias, q, v, np.zeros(r.nv))
        assert (np.abs(M - Mref) * s[:, None] * s[None, :]).max() <= 1e-10
        assert (np.abs(C @ v - Cv_ref) / (np.abs(C) @ np.abs(v))).max() <= 1e-10
