"""The controllers' compiled torques (``vmpin/control/compiled_law.py``) against their Python path
(the same controller with the compiled law switched off: ``pin.difference``, ``pin.dDifference``,
M and C from the link sums, the regressor) and against an independent reference,
``rnea`` with the polarization identity (``test_control.passivity_reference``).

Tolerances are relative to the norm of the compared torque: both sides sum the same terms in
another order (1e-15 measured), but the pinocchio formulation's Python path is Pinocchio's own
``computeCoriolisMatrix`` times ``v_r``, measured 1.1e-13 from the recursion on talos (nv 38)
at states far from the desired motion: 1e-12.
"""

from __future__ import annotations

import contextlib
import functools
import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from test_control import passivity_reference
from vmpin.control import AdaptiveSlotineLi, PDGravity, ScrewMotion, SlotineLi, screw_motion
from vmpin.kernels import ENABLED

MODELS = Path(__file__).parent / "data" / "models"
TOLERANCE = 1e-12
pytestmark = pytest.mark.skipif(not ENABLED, reason="the compiled law needs numba (the numpy route is the Python path)")


@functools.lru_cache(maxsize=None)
def dry(name: str, gravity: bool, root: str = "free-flyer") -> vmpin.Robot:
    r = vmpin.load(name, root=root, hydrodynamics=False)
    if not gravity:
        r.model.gravity.setZero()
    return r


@contextlib.contextmanager
def python_path(controller):
    """The controller with its compiled law off: the Python path of ``torque`` (the adaptive law's
    regressor of the last state forgotten: it is kept across an edit of the model's gravity)."""
    law, controller._law = controller._law, None
    if hasattr(controller, "_last"):
        controller._last = None
    try:
        yield controller
    finally:
        controller._law = law


def both(controller, t, q, v) -> tuple[np.ndarray, np.ndarray]:
    assert controller._law is not None                  # the compiled route is the one tested
    compiled = controller.torque(t, q, v)
    with python_path(controller):
        return compiled, controller.torque(t, q, v)


def close(a: np.ndarray, b: np.ndarray, tol: float = TOLERANCE) -> bool:
    return np.linalg.norm(a - b) <= tol * np.linalg.norm(b)


def controllers(r: vmpin.Robot, name: str, rng) -> list:
    desired = screw_motion(r, base_twist=(0.3, -0.2, 0.1, 0.4, 0.3, -0.5), joint_amplitude=0.5)
    adaptive = AdaptiveSlotineLi(r, name, screw_motion(r), Lambda=2.0, rate=3.0)
    adaptive.state = adaptive.state * (1.0 + 0.3 * rng.uniform(-1.0, 1.0, adaptive.state.size))   # not the model's
    return [SlotineLi(r, name, desired, Lambda=2.0, rate=3.0), adaptive, PDGravity(r, name, pin.neutral(r.model))]


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "talos", "ball_wrist_rov"])
@pytest.mark.parametrize("formulation", ["body", "newton-euler", "pinocchio"])
@pytest.mark.parametrize("gravity", [True, False], ids=["gravity", "weightless"])
def test_compiled_torques_equal_the_python_path(name, formulation, gravity):
    """Continuous joints (falcon), many revolute ones (talos), a spherical wrist (ball_wrist_rov);
    states far from the desired motion (random configurations: errors of order 1 rad)."""
    r = dry(name, gravity)
    rng = np.random.default_rng(3)
    laws = controllers(r, formulation, rng)
    for k in range(4):
        q = r.state_space.random_configuration(rng)
        v = rng.normal(size=r.nv)
        for law in laws:
            ours, python = both(law, 0.2 + 0.41 * k, q, v)
            assert close(ours, python), (law.name, k, np.linalg.norm(ours - python) / np.linalg.norm(python))


@pytest.mark.parametrize("name,root", [("falcon_bravo7_no_ee", "free-flyer"), ("talos", "free-flyer"),
                                       ("ball_wrist_rov", "free-flyer"), ("falcon_bravo7_no_ee", "fixed")])
@pytest.mark.parametrize("gravity", [True, False], ids=["gravity", "weightless"])
def test_compiled_feedforward_equals_the_passivity_rnea(name, root, gravity):
    """``tau + K s`` of the compiled pinocchio-formulation law is ``M a_r + C(q, v) v_r + g`` with
    Pinocchio's C, built from ``rnea`` and ``crba`` alone (``v_r``, ``a_r`` of the Python path:
    ``pin.difference`` and ``pin.dDifference``); the fixed base's screw has no vehicle part."""
    r = dry(name, gravity, root)
    model = r.model.copy()
    data = model.createData()
    rng = np.random.default_rng(5)
    if r.has_free_flyer:
        desired = screw_motion(r, base_twist=(0.3, -0.2, 0.1, 0.4, 0.3, -0.5), joint_amplitude=0.5)
    else:
        desired = ScrewMotion(r.model, pin.neutral(r.model), np.zeros(0), 1.0, 0.5 * np.ones(r.nv),
                              1.5 * np.ones(r.nv), rng.uniform(0, 6, r.nv))
    controller = SlotineLi(r, "pinocchio", desired, Lambda=2.0, rate=3.0)
    for k in range(4):
        q, v = r.random_state(rng)
        t = 0.3 * k
        v_r, a_r, _ = controller.reference(t, q, v)
        assert controller._law is not None
        ours = controller.torque(t, q, v) + controller.K @ (v - v_r)
        theirs = passivity_reference(model, data, q, v, v_r, a_r)
        assert close(ours, theirs, 1e-11), (name, k)


def test_the_adaptive_law_is_the_regressor_times_theta_hat_with_rotor_inertias():
    """``Y theta_hat - K s`` with rotor inertias among the parameters (armature on the mimic model's
    joints would take the Python path: here on falcon's arm) and a theta_hat that is no physical
    body (negative masses)."""
    r = vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)
    r.model.armature[6:] = 0.05 * (1 + np.arange(r.nv - 6))
    rng = np.random.default_rng(2)
    law = AdaptiveSlotineLi(r, "body", screw_motion(r))
    assert law.state.size == 10 * (r.model.njoints - 1) + r.nv - 6
    law.state = rng.normal(size=law.state.size)
    for k in range(3):
        q, v = r.random_state(rng)
        ours, python = both(law, 0.5 * k, q, v)
        assert close(ours, python)
        Y = r.formulation("body").regressor(q, v, *law.reference(0.5 * k, q, v)[:2])
        assert close(ours, Y @ law.state - law.K @ (v - law.reference(0.5 * k, q, v)[0]))


def test_gravity_edited_after_construction_is_read_at_the_call():
    """The laws hold a view of ``model.gravity.linear``: an edit of the model's gravity after the
    controller was built (``setZero``, an assignment) changes the compiled torque as it changes the
    Python path's."""
    r = vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)
    rng = np.random.default_rng(4)
    laws = controllers(r, "body", rng)
    q, v = r.random_state(rng)
    before = [law.torque(0.3, q, v) for law in laws]
    for edit in (lambda m: m.gravity.setZero(), lambda m: setattr(m, "gravity", pin.Motion(np.array([1.0, -2, -5, 0, 0, 0])))):
        edit(r.model)
        for law, old in zip(laws, before):
            ours, python = both(law, 0.3, q, v)
            assert close(ours, python) and not close(ours, old, 1e-6), law.name


def test_a_screw_motion_edited_after_construction_is_tracked():
    """The compiled law reads the screw's packed parameters at every call: a field assigned anew, or
    an array edited in place, moves it as it moves the Python path."""
    r = dry("falcon_bravo7_no_ee", True)
    rng = np.random.default_rng(6)
    motion = screw_motion(r)
    law = SlotineLi(r, "body", motion)
    q, v = r.random_state(rng)
    before = law.torque(0.7, q, v)
    motion.omega = 2.5
    motion.joint_phase[2] += 1.0
    motion.q_c[0] = 0.4
    for t in (1.7, 1.9):                        # new times (the Python path remembers the last four)
        ours, python = both(law, t, q, v)
        assert close(ours, python)
    assert not close(law.torque(0.7, q, v), before, 1e-6)


def outcome(law, *args):
    """``law.torque(*args)``'s result, or the type and message of what it raised."""
    try:
        return law.torque(*args)
    except Exception as exc:            # noqa: BLE001 - compared, not handled
        return type(exc), str(exc)


def test_bad_states_get_the_python_paths_errors():
    """A state of the wrong length, with a NaN, or a quaternion far from unit: the compiled law
    declines and the Python path answers as it does with the law off (an error, or for PD's
    unchecked error a number)."""
    r = dry("falcon_bravo7_no_ee", True)
    laws = controllers(r, "body", np.random.default_rng(0))
    q, v = r.random_state(np.random.default_rng(1))
    bad_q = q.copy()
    bad_q[3:7] *= 1.5
    raised = 0
    for law in laws:
        for args in ((q[:-1], v), (q, np.full(r.nv, np.nan)), (bad_q, v)):
            ours = outcome(law, 0.1, *args)
            with python_path(law):
                python = outcome(law, 0.1, *args)
            if isinstance(python, tuple):
                assert ours == python
                raised += 1
            else:
                np.testing.assert_array_equal(ours, python)
    assert raised >= 6


@pytest.mark.parametrize("case", ["mimic", "planar", "wet", "euler-zyx", "set-point"])
def test_where_the_kernel_does_not_apply_the_python_path_answers(case):
    """Mimic joints (the reduced formulation), a planar joint, a formulation with its own coordinates,
    a desired motion that is no screw: no compiled law. In water the law is built (the robot may
    leave the water) but every call with hydrodynamics takes the Python path; dry again, the
    compiled one."""
    rng = np.random.default_rng(8)
    if case == "wet":
        r = vmpin.load("bluerov2_heavy_arm4")
        law = SlotineLi(r, "body", screw_motion(r))
        assert law._law is not None
        q, v = r.random_state(rng)
        ours, python = both(law, 0.4, q, v)
        np.testing.assert_array_equal(ours, python)
        r.hydrodynamics = None
        assert law._compiled(0.4, q, v, law._no_theta) is not None
        ours, python = both(law, 0.5, q, v)
        assert close(ours, python)
        return
    source = {"mimic": MODELS / "urdf_mimic_elbow.urdf", "planar": "planar_floating"}.get(case, "falcon_bravo7_no_ee")
    r = vmpin.load(source, hydrodynamics=False)
    name = "euler-zyx" if case == "euler-zyx" else "body"
    desired = (lambda t: (r.neutral(), np.zeros(0), np.zeros(0))) if case == "set-point" else screw_motion(r)
    law = SlotineLi(r, name, desired)
    assert law._law is None
    q, v = law.formulation.random_state(rng)
    assert np.all(np.isfinite(law.torque(0.1, q, v)))
    if case in ("mimic", "planar"):
        assert PDGravity(r, name, r.neutral())._law is None


def test_a_model_term_replaced_after_construction_takes_the_python_path():
    """``controller.terms.restoring`` replaced (the PD test's arm without its gravity term): the
    compiled law, built with the model's gravity, declines and the Python path answers (the adaptive
    law's ``Y theta_hat`` holds gravity in Y whatever ``terms`` says: the same torque)."""
    r = dry("falcon_bravo7_no_ee", True)
    q, v = r.random_state(np.random.default_rng(9))
    for law in controllers(r, "body", np.random.default_rng(0)):
        with_gravity = law.torque(0.2, q, v)
        law.terms.restoring = None
        without = law.torque(0.2, q, v)
        with python_path(law):
            assert close(without, law.torque(0.2, q, v))
        assert close(without, with_gravity) if law.name == "adaptive-slotine-li" else \
            not close(without, with_gravity, 1e-6), law.name


def test_a_copied_screw_motion_keeps_its_fields_packed():
    """``copy.deepcopy`` (and pickling) of a screw motion: the copy's array fields are views of its own
    ``packed`` again, so an edit in place of the copy reaches what the compiled law reads."""
    import copy

    motion = screw_motion(dry("falcon_bravo7_no_ee", True))
    twin = copy.deepcopy(motion)
    twin.joint_phase[0] += 1.0
    assert twin.packed[-twin.joint_phase.size] == twin.joint_phase[0] != motion.joint_phase[0]
    assert np.shares_memory(twin.q_c, twin.packed) and not np.shares_memory(twin.packed, motion.packed)
