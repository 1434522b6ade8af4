"""Reading hydrodynamic parameters: each format's signs and frames converted once (the expected
values are worked out here from the file's own numbers and each format's documented
convention), bad values refused or warned about, ``load(hydrodynamics=...)`` and edits."""

from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import vmpin
from vmpin.dynamics import Hydrodynamics, LinkHydrodynamics
from vmpin.errors import HydrodynamicsWarning, InvalidHydrodynamics

HYDRO = Path(__file__).resolve().parent / "data" / "hydro"
T6 = np.diag([1.0, -1, -1, 1, -1, -1])


def plugin_link(path: Path, link: str) -> ET.Element:
    return next(e for e in ET.parse(path).getroot().iter("link") if e.get("name") == link and e.find("hydrodynamic_model")
                is not None)


def values(element: ET.Element, tag: str) -> np.ndarray:
    return np.array([float(x) for x in element.find(tag).text.split()])


def load_quietly(path, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("error")              # these files must load without a warning
        return vmpin.load(path, **kw)


# --- uuv_simulator ---------------------------------------------------------------------------
def test_uuv_fossen_block_is_flipped_and_signed_once():
    """Fossen frame -> link frame by T = diag(1,-1,-1,1,-1,-1); damping given negative -> positive;
    the forward-speed term multiplies surge."""
    path = HYDRO / "rov_arm2_uuv.urdf"
    robot = load_quietly(path)
    hull, el = robot.hydrodynamics["hull"], plugin_link(path, "hull").find("hydrodynamic_model")
    A_f = values(el, "added_mass").reshape(6, 6)
    assert np.allclose(hull.added_mass, T6 @ A_f @ T6, rtol=0, atol=1e-12)
    assert hull.added_mass[1, 3] == pytest.approx(-A_f[1, 3])         # sway-roll: y flips, x does not
    assert hull.added_mass[0, 4] == pytest.approx(-A_f[0, 4])         # surge-pitch: pitch flips
    assert hull.added_mass[1, 5] == pytest.approx(A_f[1, 5])          # sway-yaw: both flip
    assert np.allclose(np.diag(hull.linear_damping), -values(el, "linear_damping"))
    assert np.allclose(hull.quadratic_damping[range(6), range(6), range(6)], -values(el, "quadratic_damping"))
    assert np.allclose(hull.signed_damping[:, :, 0], -np.diag(values(el, "linear_damping_forward_speed")))
    assert np.count_nonzero(hull.signed_damping[:, :, 1:]) == 0
    assert hull.volume == pytest.approx(0.0295) and np.allclose(hull.center_of_buoyancy, [0, 0, 0.05])
    # neutrally buoyant: V = m / rho with m the link's mass
    assert robot.hydrodynamics["arm_link2"].volume == pytest.approx(0.5 / 1028.0)
    nu = np.array([0.3, -0.2, 0.1, 0.05, -0.1, 0.2])
    D_f = -(np.diag(values(el, "linear_damping")) + (T6 @ nu)[0] * np.diag(values(el, "linear_damping_forward_speed"))
            + np.diag(values(el, "quadratic_damping") * np.abs(T6 @ nu)))
    assert np.allclose(hull.damping(nu), T6 @ D_f @ T6, rtol=0, atol=1e-12)   # uuv's D_F(T nu) seen in the link frame


def test_uuv_geometric_types_scaling_and_what_uuv_ignores():
    path = HYDRO / "uuv_shapes.urdf"
    with pytest.warns(HydrodynamicsWarning) as caught:
        robot = vmpin.load(path)
    text = " | ".join(str(w.message) for w in caught)
    for expected in ("only the diagonal of <quadratic_damping>", "never applies it", "units lack a length",
                     "scaling_added_mass", "offset_linear_damping", "ROS services"):
        assert expected in text
    base, arm = robot.hydrodynamics["base_link"], robot.hydrodynamics["arm_link"]
    assert np.allclose(np.diag(base.added_mass), 1.5 * np.array([10, 20, 30, 1, 2, 3.0]))      # scaling_added_mass 1.5
    assert np.allclose(np.diag(base.linear_damping), [6, 6, 6, 2, 2, 2])    # -(DLin + o I), DLin = -5/-1, o = -1
    assert np.allclose(base.quadratic_damping[range(6), range(6), range(6)], [10, 10, 10, 10, 10, 10])
    assert np.count_nonzero(base.quadratic_damping) == 6                    # off-diagonal ignored; box drag not applied
    rho, r, L = 1028.0, 0.02, 0.2
    assert np.allclose(np.diag(arm.added_mass), [rho * math.pi * r ** 2, rho * math.pi * r ** 2 * L,
                                                 rho * math.pi * r ** 2 * L, 0, rho * math.pi * r ** 2 * L ** 3 / 12,
                                                 rho * math.pi * r ** 2 * L ** 3 / 12])
    # L / 2r = 5: cd 0.99 along the axis, 0.74 across (uuv_simulator's tables), areas pi r^2 and r L
    assert np.allclose(arm.quadratic_damping[range(6), range(6), range(6)],
                       [0.5 * 0.99 * math.pi * r ** 2 * rho, 0.5 * 0.74 * r * L * rho, 0.5 * 0.74 * r * L * rho, 0, 0, 0])


def test_uuv_sphere_and_neutral_buoyancy():
    robot = load_quietly(HYDRO / "uuv_sphere.urdf")
    arm = robot.hydrodynamics["arm_link"]
    rho, r = 1028.0, 0.05
    assert np.allclose(np.diag(arm.added_mass), [2 / 3 * rho * math.pi * r ** 3] * 3 + [0, 0, 0])
    assert np.allclose(arm.quadratic_damping[range(3), range(3), range(3)], 0.5 * rho * 0.5 * math.pi * r ** 2)
    assert arm.volume == pytest.approx(0.8 / rho)


def test_rexrov_verbatim_is_symmetrized_with_a_warning():
    path = HYDRO / "rexrov_verbatim.urdf"
    with pytest.warns(HydrodynamicsWarning, match=r"A\[2,5\] = 10.774 but A\[5,2\] = 10.775"):
        robot = vmpin.load(path)
    A_f = values(plugin_link(path, "base_link").find("hydrodynamic_model"), "added_mass").reshape(6, 6)
    A = T6 @ A_f @ T6
    assert np.allclose(robot.hydrodynamics["base_link"].added_mass, (A + A.T) / 2, rtol=0, atol=1e-12)
    assert robot.hydrodynamics["base_link"].added_mass[2, 5] == pytest.approx(10.7745)    # heave-yaw: both flip
    assert robot.hydrodynamics["base_link"].added_mass[0, 4] == pytest.approx(165.54)     # surge-pitch: one flips


BAD = {
    "bad_non_psd": r"not positive semidefinite: eigenvalue -14\.39",
    "bad_positive_damping": r"creates energy near rest: .* at twist \[",
    "bad_missing_link": r"link 'base_lnk', which the model does not have; its links: base_link, arm_link",
    "bad_unknown_type": r"unknown <type> 'ellipsoid'",
    "bad_value_count": r"needs 36 values, got 35",
    "bad_not_a_number": r"link 'base_link' <linear_damping>: not a list of numbers",
    "bad_spheroid": r"negative added mass Ma\[1,1\]",
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_blocks_are_refused_with_what_and_where(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", HydrodynamicsWarning)
        with pytest.raises(InvalidHydrodynamics, match=BAD[name]) as info:
            vmpin.load(HYDRO / f"{name}.urdf")
    message = str(info.value)
    assert "\n" not in message and (name == "bad_missing_link" or f"{name}.urdf" in message)
    assert vmpin.load(HYDRO / f"{name}.urdf", hydrodynamics=False).hydrodynamics is None   # the rigid body still loads


def test_damping_refusal_carries_a_state_that_creates_energy():
    with pytest.raises(InvalidHydrodynamics) as info:
        vmpin.load(HYDRO / "bad_positive_damping.urdf")
    nu = np.array(info.value.state)
    el = plugin_link(HYDRO / "bad_positive_damping.urdf", "base_link").find("hydrodynamic_model")
    D = np.diag(-values(el, "linear_damping") - values(el, "quadratic_damping") * np.abs(nu))   # internal signs
    assert info.value.link == "base_link" and nu @ D @ nu < 0


def test_forward_speed_damping_warns_with_the_state():
    with pytest.warns(HydrodynamicsWarning, match=r"creates energy at speed: .*forward-speed"):
        robot = vmpin.load(HYDRO / "bad_forward_speed.urdf")
    r = robot.hydrodynamics["base_link"]
    for u in (-0.05, -0.2):                # backing up: 5 - 60 u ... - 10 |u| turns negative beyond 0.1 m/s
        nu = np.array([u, 0, 0, 0, 0, 0])
        assert (nu @ r.damping(nu) @ nu < 0) == (u < -0.1)


# --- gz-sim ---------------------------------------------------------------------------------
def test_gz_hydrodynamics_and_buoyancy():
    path = HYDRO / "gz_rov_arm.urdf"
    robot = load_quietly(path)
    h = robot.hydrodynamics
    base, arm = h["base_link"], h["arm_link"]
    assert np.allclose(np.diag(base.added_mass), [10, 20, 30, 1, 2, 3])       # -xDotU ...
    assert np.allclose(np.diag(base.linear_damping), [5, 6, 7, 1, 1.5, 1.2])  # -xU ...
    assert np.allclose(base.quadratic_damping[range(6), range(6), range(6)], [20, 30, 40, 2, 3, 2.5])
    assert base.quadratic_damping[0, 5, 4] == pytest.approx(0.5)              # -xRabsQ: force x from r |q|
    assert np.count_nonzero(base.quadratic_damping) == 7 and np.count_nonzero(base.signed_damping) == 0
    assert np.allclose(h.current, [0.2, -0.1, 0.0]) and h.fluid_density == 1025.0
    assert base.volume == pytest.approx(0.6 * 0.4 * 0.12) and np.allclose(base.center_of_buoyancy, [0, 0, 0.05])
    assert arm.volume == pytest.approx(math.pi * 0.02 ** 2 * 0.2) and np.allclose(arm.center_of_buoyancy, [0.1, 0, 0])
    assert any("gz-sim Buoyancy" in s for s in h.sources) and any("Hydrodynamics: base_link" in s for s in h.sources)


def test_gz_positive_added_mass_and_off_diagonal_warn(tmp_path):
    path = tmp_path / "gz.urdf"
    path.write_text('''<?xml version="1.0"?><robot name="gz"><link name="hull"><inertial><mass value="20"/>
<inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="1.5"/></inertial></link><gazebo>
<plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics"><link_name>hull</link_name>
<xDotU>-10</xDotU><yDotV>-10</yDotV><zDotW>-10</zDotW><kDotP>-1</kDotP><mDotQ>-1</mDotQ><nDotR>-1</nDotR>
<xDotQ>-0.5</xDotQ><mDotU>-0.5</mDotU></plugin></gazebo></robot>''')
    with pytest.warns(HydrodynamicsWarning, match="uses only the diagonal"):
        robot = vmpin.load(path)
    assert robot.hydrodynamics["hull"].added_mass[0, 4] == pytest.approx(0.5)


# --- dicts and load(hydrodynamics=...) -----------------------------------------------------------
def test_dict_in_fossen_frame_equals_the_same_numbers_in_uuv_format():
    """The BlueROV2's vehicle numbers as a dict in Fossen's frame give the record read from its URDF."""
    spec = {"fluid_density": 1000.0, "frame": "fossen",
            "links": {"base_link": {"added_mass": [6.36, 7.12, 18.69, 0.189, 0.135, 0.222],
                                    "linear_damping": [13.7, 0, 33.0, 0, 0.8, 0],
                                    "quadratic_damping": [141, 217, 190, 1.19, 0.47, 1.5],
                                    "volume": 0.0134, "center_of_buoyancy": [0, 0, -0.01]}}}
    from_file = vmpin.load("bluerov2_heavy_arm4").hydrodynamics["base_link"]
    from_dict = vmpin.load("bluerov2_heavy_arm4", hydrodynamics=spec)
    r = from_dict.hydrodynamics["base_link"]
    for field in ("added_mass", "linear_damping", "quadratic_damping", "signed_damping", "center_of_buoyancy"):
        assert np.allclose(getattr(r, field), getattr(from_file, field), rtol=0, atol=1e-15), field
    assert list(from_dict.hydrodynamics) == ["base_link"]          # the dict replaces the file's block


def test_dict_quadratic_matrix_means_column_speeds():
    Q = np.arange(36.0).reshape(6, 6) * 0 + np.eye(6) * 3
    Q[0, 5] = 0.5
    robot = vmpin.load("bluerov2_heavy_arm4", hydrodynamics={"links": {"base_link": {"quadratic_damping": Q}}})
    tensor = robot.hydrodynamics["base_link"].quadratic_damping
    assert tensor[0, 5, 5] == 0.5 and tensor[2, 2, 2] == 3 and np.count_nonzero(tensor) == 7


@pytest.mark.parametrize("spec, match", [
    ({"links": {"base_link": {"added_mas": [1] * 6}}}, "unknown key 'added_mas'"),
    ({"linkz": {}}, "unknown key 'linkz'"),
    ({"frame": "ned", "links": {}}, "frame must be one of"),
    ({"links": {"base_link": {"added_mass": [1, 2, 3]}}}, "needs 36 values, got 3"),
    ({"links": {"base_link": {"volume": -1.0}}}, "volume of link 'base_link' is negative"),
    ({"links": {"base_link": {"added_mass": [1, 1, 1, 1, 1, -1]}}}, "not positive semidefinite: eigenvalue -1"),
    ({"links": {"nowhere": {"volume": 0.1}}}, "link 'nowhere', which the model does not have"),
    ({"fluid_density": 0.0, "links": {}}, "fluid density must be positive"),
    ({"current": [1.0, 2.0], "links": {}}, "current .* needs 3 values"),
])
def test_bad_dicts(spec, match):
    with pytest.raises(InvalidHydrodynamics, match=match):
        vmpin.load("bluerov2_heavy_arm4", hydrodynamics=spec)


def test_asymmetric_dict_added_mass_warns_and_is_symmetrized():
    A = np.diag([1.0, 2, 3, 4, 5, 6])
    A[0, 5] = 0.5
    with pytest.warns(HydrodynamicsWarning, match=r"A\[0,5\] = 0.5 but A\[5,0\] = 0"):
        robot = vmpin.load("bluerov2_heavy_arm4", hydrodynamics={"links": {"base_link": {"added_mass": A}}})
    assert robot.hydrodynamics["base_link"].added_mass[5, 0] == 0.25


def test_load_options():
    assert vmpin.load("bluerov2_heavy_arm4", hydrodynamics=False).hydrodynamics is None
    assert vmpin.load("falcon_bravo7_no_ee").hydrodynamics is None            # no <gazebo> block: none
    assert vmpin.load("ball_wrist_rov").hydrodynamics is None                 # MJCF
    h = vmpin.load("uvms_rov_arm6").hydrodynamics
    assert "uuv_simulator plugin 'uuv_plugin'" in h.sources[0] and len(h) == 7
    with pytest.raises(vmpin.VmpinError, match="hydrodynamics must be True, False, a dict"):
        vmpin.load("uvms_rov_arm6", hydrodynamics="yes")


def test_edits_reach_every_formulation():
    robot = vmpin.load("bluerov2_heavy_arm4")
    f = robot.formulation("mixed")
    q, v = f.random_state(np.random.default_rng(0))
    M0 = f.inertia(q)
    robot.hydrodynamics.update("base_link", added_mass=np.zeros((6, 6)))
    M1 = f.inertia(q)
    assert np.linalg.norm(M0 - M1) > 1.0                          # the vehicle's 18.69 kg heave term is gone
    robot.hydrodynamics.current = [0.5, 0.0, 0.0]
    assert np.allclose(f.current_velocity(q)[:3], [0.5, 0, 0])
    robot.hydrodynamics = None
    assert np.allclose(f.damping(q, v), 0) and np.allclose(f.inertia(q), vmpin.load(
        "bluerov2_heavy_arm4", hydrodynamics=False).formulation("mixed").inertia(q))


def test_a_current_needs_a_free_flyer():
    with pytest.raises(InvalidHydrodynamics, match="current needs the vehicle's free-flyer"):
        vmpin.load("bluerov2_heavy_arm4", root="fixed",
                   hydrodynamics={"current": [0.1, 0, 0], "links": {"arm_upper": {"volume": 1e-4}}})


def test_records_are_read_only_and_checked():
    r = LinkHydrodynamics("hull", added_mass=np.eye(6))
    with pytest.raises(ValueError):
        r.added_mass[0, 0] = 5.0
    with pytest.raises(InvalidHydrodynamics, match="added mass of link 'hull' has nan"):
        LinkHydrodynamics("hull", added_mass=np.full((6, 6), np.nan))
    with pytest.raises(InvalidHydrodynamics, match="expected LinkHydrodynamics"):
        Hydrodynamics([{"link": "hull"}])


def test_formats_are_declared_by_their_own_files():
    """The registry finds each format in the file that reads it (a new format is one file)."""
    from vmpin.dynamics.readers import registry

    assert sorted(f.name for f in registry.plugin_formats()) == ["gz-sim", "uuv_simulator"]
    assert sorted(registry.model_file_formats()) == ["urdf"]
