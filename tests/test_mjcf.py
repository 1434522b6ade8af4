"""MJCF models as MuJoCo model sets ship them: without a free joint, with features Pinocchio's
parser reads differently from MuJoCo (refused, with the reason), and the parser's own refusals.

Reference: MuJoCo's compiler and dynamics on the same file (``tests/mujoco_reference.py``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel
from mujoco_reference import MujocoReference, agreement, compile_mjcf
from vmpin.models.loading import parser_reason

MODELS = Path(__file__).parent / "data" / "models"
ARM = MODELS / "mjcf_arm_no_freejoint.xml"
#: MuJoCo and vmpin compute M and C v in double precision by different recursions from the same
#: compiled model: measured 1e-16..1e-15; 1e-12 leaves room for other BLAS kernels and still
#: catches any modelling difference (they were >= 1e-2).
MUJOCO_TOL = 1e-12


def test_arm_without_free_joint_gets_a_free_flyer_vehicle():
    """The base body (welded to the world in MJCF) becomes the vehicle, as for URDF."""
    r = vmpin.load(ARM)
    assert r.model.joints[1].shortname() == "JointModelFreeFlyer"
    assert r.links[0] == "base" and r.nv == 6 + 3
    assert r.model.inertias[1].mass == pytest.approx(3.0)
    np.testing.assert_array_equal(r.model.armature[6:], [0.01] * 3)      # appendModel drops it; vmpin keeps it
    m, tau = agreement(r, MujocoReference(compile_mjcf(ARM, free_root=True), r.model))
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL


def test_arm_without_free_joint_on_its_fixed_base():
    r = vmpin.load(ARM, root="fixed")
    assert [r.model.names[j] for j in range(1, r.model.njoints)] == ["yaw", "pitch", "elbow"]
    m, tau = agreement(r, MujocoReference(compile_mjcf(ARM), r.model))
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL


def test_a_model_with_its_own_free_joint_keeps_it():
    r = vmpin.load(MODELS / "mjcf_humanoid_hinges.xml")
    assert r.model.names[1] == "root" and r.model.joints[1].shortname() == "JointModelFreeFlyer"
    assert sum(j.shortname() == "JointModelFreeFlyer" for j in r.model.joints) == 1


def test_planar_root_under_a_free_flyer_says_why_m_is_singular():
    """A torso on slides and a hinge of its own: the free-flyer carries the massless world body."""
    with pytest.warns(vmpin.SingularInertiaWarning, match="root_joint"):
        r = vmpin.load(MODELS / "mjcf_planar_root.xml")
    assert any("world body, which has no mass" in note and "root='fixed'" in note for note in r.notes)
    fixed = vmpin.load(MODELS / "mjcf_planar_root.xml", root="fixed")
    assert [fixed.model.names[j] for j in (1, 2, 3)] == ["rootx", "rootz", "rooty"]
    m, tau = agreement(fixed, MujocoReference(compile_mjcf(MODELS / "mjcf_planar_root.xml"), fixed.model))
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL


# --- what Pinocchio's parser refuses, and what vmpin refuses before it ---------------------
def test_a_height_field_scene_loads_with_its_free_body():
    """Pinocchio's MJCF parser refused height fields; MuJoCo's compiler reads the scene."""
    r = vmpin.load(MODELS / "mjcf_height_field.xml")
    assert r.nv == 6 and r.mass == pytest.approx(2.0)
    m, tau = agreement(r, MujocoReference(compile_mjcf(MODELS / "mjcf_height_field.xml"), r.model))
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL


def test_mujoco_refusal_shows_the_reason_line(tmp_path):
    path = tmp_path / "missing_mesh.xml"
    path.write_text(mjcf("<body name='a'><joint/><geom type='mesh' mesh='hull'/></body>",
                         "<asset><mesh name='hull' file='hull.stl'/></asset>"))
    with pytest.raises(vmpin.InvalidModel) as info:
        vmpin.load(path)
    message = str(info.value)
    assert "MuJoCo's compiler refused it" in message and "hull.stl" in message
    assert "\n" not in message and "missing_mesh.xml" in message


def test_parser_reason_of_a_cpp_exception():
    cpp = ("From file: /project/src/parsers/mjcf/mjcf-graph.cpp\nin function: void f()\nat line: 726\n"
           "message:\nhfields are not supported yet\n")
    assert parser_reason(ValueError(cpp)) == "hfields are not supported yet"
    assert parser_reason(RuntimeError("No such node (body)")) == "No such node (body)"
    assert parser_reason(RuntimeError("")) == "RuntimeError"


def test_a_directory_says_it_is_one(tmp_path):
    (tmp_path / "robot.xml").write_text("<mujoco/>")
    with pytest.raises(vmpin.InvalidModel, match=r"is a directory, not a model file \(it holds robot.xml\)"):
        vmpin.load(tmp_path)


W = '<inertial pos="0.05 0.01 0.1" mass="1" diaginertia="0.01 0.012 0.008"/>'
ARM2 = (f"<body name='a'><joint name='j1' axis='0 0 1'/>{W}"
        f"<body name='b' pos='0.1 0 0.2'><joint name='j2' axis='0 1 0'/>{W}</body></body>")


def mjcf(world: str, head: str = "", tail: str = "") -> str:
    return f"<mujoco>{head}<worldbody>{world}</worldbody>{tail}</mujoco>"


#: What MuJoCo compiles but is not a rigid tree, each a file of that kind and the refusal's words
#: (the other features are read by MuJoCo's compiler: test_mjcf_compiled.py).
REFUSED = {
    "tendon_armature": (mjcf(ARM2, tail="<tendon><fixed name='t' armature='0.3'><joint joint='j1' coef='1'/>"
                                        "</fixed></tendon>"), "tendon 't' armature 0.3"),
    "flexcomp": (mjcf(f"{ARM2}<flexcomp name='f' type='grid' count='2 2 1' spacing='.1 .1 .1' dim='2'/>"),
                 "deformable"),
}


@pytest.mark.parametrize("kind", sorted(REFUSED))
def test_refused_features_say_why(tmp_path, kind):
    text, words = REFUSED[kind]
    path = tmp_path / f"{kind}.xml"
    path.write_text(text)
    with pytest.raises(vmpin.InvalidModel) as info:
        vmpin.load(path)
    assert words in str(info.value) and "\n" not in str(info.value) and path.name in str(info.value)


#: Features that load, in one file each, checked against MuJoCo.
SUPPORTED = {
    "defaults_and_childclass": mjcf("<body name='a' childclass='big'><joint name='j1'/><geom type='sphere' size='.1'/>"
                                    f"<body name='b' pos='.1 0 .2'><joint name='j2' class='big'/>{W}</body></body>",
                                    "<default><joint axis='0 1 0' armature='0.2'/><default class='big'>"
                                    "<joint axis='1 0 0'/><geom density='2000'/></default></default>"),
    "orientations": mjcf("<body name='a' quat='0.9 0.1 0.2 0.3'><joint name='j1' axis='0 0 1'/>" + W +
                         "<body name='b' pos='.1 0 .2' axisangle='0.6 0.8 0 40'><joint name='j2' axis='0 1 0'/>" + W +
                         "<body name='c' pos='.1 0 .2' xyaxes='0 1 0 -1 0 0.5'><joint name='j3' axis='1 0 0'/>" + W +
                         "<body name='d' zaxis='1 1 1'><joint name='j4' axis='1 0 0'/>" + W +
                         "<body name='e' euler='10 20 30'><joint name='j5' axis='0 1 0'/>" + W +
                         "</body></body></body></body></body>"),
    "lower_case_eulerseq": mjcf(ARM2.replace("pos='0.1 0 0.2'", "pos='0.1 0 0.2' euler='10 20 30'"),
                                "<compiler eulerseq='zyx'/>"),
    "geom_inertia": mjcf("<body name='a'><joint name='j1' axis='0 0 1'/><joint name='j1b' axis='1 0 0'/>"
                         "<geom type='box' size='.1 .2 .3' pos='.1 0 0' euler='0 30 40'/>"
                         "<geom type='ellipsoid' size='.1 .2 .3' pos='0 .2 0' mass='2'/>"
                         "<geom type='cylinder' fromto='0 0 0 .3 0 0' size='.05'/>"
                         "<geom type='box' size='.1 .1 .1' contype='0' conaffinity='0' density='0'/>"
                         "<geom type='capsule' size='.04 .1' pos='0 0 .3' group='4'/></body>"),
    "inertial_frames": mjcf("<body name='a'><joint name='j1' axis='0 0 1'/><inertial pos='.1 0 0' "
                            "quat='0.9 0.1 0.2 0.3' mass='2' diaginertia='0.1 0.2 0.25'/><body name='b' pos='.1 0 .2'>"
                            "<joint name='j2' axis='0 1 0'/><inertial pos='0 0 .1' mass='1' "
                            "fullinertia='0.1 0.2 0.25 0.01 0.02 0.03'/></body></body>"),
    "joints_off_origin_slide_ball_ref": mjcf("<body name='a' pos='.3 .1 0'><joint name='j1' axis='0 0 1' pos='.1 .2 .3' "
                                             f"ref='30' armature='0.5'/>{W}<body name='b' pos='.1 0 .2'>"
                                             f"<joint name='j2' type='slide' axis='0 1 1' pos='0 .1 0' range='-1 1'/>{W}"
                                             f"<body name='c' pos='0 0 .2'><joint name='j3' type='ball'/>{W}"
                                             "</body></body></body>"),
    "world_geoms_static_body_tendon_site": mjcf("<geom type='plane' size='1 1 .1'/>"
                                                + ARM2.replace("</body></body>", "<site name='tip'/></body></body>")
                                                + "<body name='table' pos='0 1 0'><geom type='box' size='.5 .5 .1'/>"
                                                  "</body>",
                                                tail="<tendon><fixed name='t'><joint joint='j1' coef='1'/>"
                                                     "</fixed></tendon><actuator><motor joint='j1'/></actuator>"),
    "visual_mesh_beside_inertial": mjcf(f"<body name='a'><joint name='j1' axis='0 0 1'/>{W}<geom type='mesh' mesh='m' "
                                        "contype='0' conaffinity='0' density='0'/></body>",
                                        "<asset><mesh name='m' vertex='0 0 0 1 0 0 0 1 0 0 0 1'/></asset>"),
}


@pytest.mark.parametrize("kind", sorted(SUPPORTED))
def test_supported_features_agree_with_mujoco(tmp_path, kind):
    """On the model's own (fixed) root: the free-flyer above it is tested on the arm and the humanoid."""
    path = tmp_path / f"{kind}.xml"
    path.write_text(SUPPORTED[kind])
    r = vmpin.load(path, root="fixed")
    m, tau = agreement(r, MujocoReference(compile_mjcf(path), r.model), states=3)
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL, (m, tau)
