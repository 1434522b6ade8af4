"""The bundled underwater models carry the numbers src/vmpin/urdf/README.md says they do: the
vehicles' published parameter sets (hard-coded here as the README lists them) and the arm
links' strip-theory cylinders, recomputed here from the README's formulas."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pinocchio as pin
import pytest

import vmpin

T6 = np.diag([1.0, -1, -1, 1, -1, -1])
CD_CROSS, CD_AXIAL = 1.1, 0.9
ARMS = {
    "uvms_rov_arm6": (1028.0, {"shoulder_yaw_link": (0.09, 0.2), "upper_arm": (0.07, 0.75), "forearm": (0.06, 0.6),
                               "wrist_roll_link": (0.055, 0.15), "wrist_pitch_link": (0.05, 0.15),
                               "gripper": (0.045, 0.2)}),
    "bluerov2_heavy_arm4": (1000.0, {"arm_yaw_link": (0.02, 0.06), "arm_upper": (0.02, 0.15),
                                     "arm_forearm": (0.02, 0.13), "arm_wrist": (0.02, 0.10)}),
}


def load(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")         # the bundled models load without a warning
        return vmpin.load(name)


@pytest.mark.parametrize("name", sorted(ARMS))
def test_arm_links_are_the_readme_cylinders(name):
    rho, arm = ARMS[name]
    h = load(name).hydrodynamics
    for link, (r, L) in arm.items():
        m_f = rho * math.pi * r ** 2 * L
        c = L / 2                                          # the centre, on the link's x axis
        A = np.zeros((6, 6))                               # at the origin: the centre's diag moved by c
        A[1, 1] = A[2, 2] = m_f
        A[1, 5] = A[5, 1] = m_f * c                        # sway from yaw: v_y = w_z c at the centre
        A[2, 4] = A[4, 2] = -m_f * c                       # heave from pitch: v_z = -w_y c
        A[4, 4] = A[5, 5] = m_f * L ** 2 / 12 + m_f * c ** 2
        Q = [0.5 * rho * CD_AXIAL * math.pi * r ** 2, rho * CD_CROSS * r * L, rho * CD_CROSS * r * L, 0.0,
             rho * CD_CROSS * r * L ** 4 / 4, rho * CD_CROSS * r * L ** 4 / 4]
        rec = h[link]
        assert np.allclose(rec.added_mass, A, rtol=1e-5, atol=1e-9), link          # 6 digits in the file
        assert np.allclose(rec.quadratic_damping[range(6), range(6), range(6)], Q, rtol=1e-5, atol=1e-12), link
        assert not np.any(rec.linear_damping) and not np.any(rec.signed_damping)
        assert rec.volume == pytest.approx(math.pi * r ** 2 * L, rel=1e-5)
        assert np.allclose(rec.center_of_buoyancy, [c, 0, 0])


def test_uvms_vehicle_is_rexrov():
    robot = load("uvms_rov_arm6")
    rec = robot.hydrodynamics["rov_body"]
    A_f = np.array([[779.79, -6.8773, -103.32, 8.5426, -165.54, -7.8033],
                    [-6.8773, 1222, 51.29, 409.44, -5.8488, 62.726],
                    [-103.32, 51.29, 3659.9, 6.1112, -386.42, 10.7745],
                    [8.5426, 409.44, 6.1112, 534.9, -10.027, 21.019],
                    [-165.54, -5.8488, -386.42, -10.027, 842.69, -1.1162],
                    [-7.8033, 62.726, 10.7745, 21.019, -1.1162, 224.32]])
    assert np.allclose(rec.added_mass, T6 @ A_f @ T6, rtol=0, atol=1e-12)
    assert np.allclose(np.diag(rec.linear_damping), [74.82, 69.48, 728.4, 268.8, 309.77, 105])
    assert np.allclose(rec.quadratic_damping[range(6), range(6), range(6)], [748.22, 992.53, 1821.01, 672, 774.44, 523.27])
    assert rec.volume == 1.83826 and np.allclose(rec.center_of_buoyancy, [0, 0, 0.3])
    assert robot.hydrodynamics.fluid_density == 1028.0
    assert robot.mass == pytest.approx(1862.87 + 12 + 63)


def test_bluerov2_vehicle_is_von_benzon():
    robot = load("bluerov2_heavy_arm4")
    rec = robot.hydrodynamics["base_link"]
    assert np.allclose(rec.added_mass, np.diag([6.36, 7.12, 18.69, 0.189, 0.135, 0.222]), rtol=0, atol=1e-15)
    assert np.allclose(np.diag(rec.linear_damping), [13.7, 0, 33.0, 0, 0.8, 0])
    assert np.allclose(rec.quadratic_damping[range(6), range(6), range(6)], [141, 217, 190, 1.19, 0.47, 1.5])
    assert rec.volume == 0.0134 and np.allclose(rec.center_of_buoyancy, [0, 0, 0.01])
    assert robot.hydrodynamics.fluid_density == 1000.0
    assert robot.mass == pytest.approx(14.65)


@pytest.mark.parametrize("name, heavy_kg", [("uvms_rov_arm6", 20.08), ("bluerov2_heavy_arm4", 0.70)])
def test_net_weight_in_water_is_the_readme_figure(name, heavy_kg):
    """The vertical restoring force at rest over g is the mass minus the displaced water (README)."""
    robot = load(name)
    q = pin.neutral(robot.model)
    net = robot.formulation("body").restoring(q)[2] / 9.81
    displaced = robot.hydrodynamics.fluid_density * sum(r.volume for r in robot.hydrodynamics.links.values())
    assert net == pytest.approx(robot.mass - displaced, rel=1e-12)
    assert net == pytest.approx(heavy_kg, abs=0.005)
