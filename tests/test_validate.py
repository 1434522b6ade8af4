"""vmpin.models.validate: bad models get one clear error; good models pass.

The bad corpus lives in tests/data/bad/, described by manifest.json (error
class, message fragment, and for some entries the stage or strict mode).
Good models: every free-floating example-robot-data robot, the bundled
models in src/vmpin/urdf/, and tests/data/good/.
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from vmpin import errors
from vmpin.models.validate import (
    MAX_FILE_BYTES,
    MissingMeshWarning,
    NonPhysicalInertiaWarning,
    check_model,
    singular_joints,
    validate_file,
)

DATA = Path(__file__).parent / "data"
BAD = DATA / "bad"
MANIFEST = json.loads((BAD / "manifest.json").read_text())["models"]
BUNDLED = Path(__file__).parent.parent / "src" / "vmpin" / "urdf"

#: example-robot-data robots that ship joints with nothing behind them (gripper
#: fingers without <inertial>, romeo's massless hand): M is exactly singular.
KNOWN_SINGULAR = {"falcon_bravo7_gripper", "bluevolta_bravo7_gripper", "romeo"}


def build(path: Path | str) -> pin.Model:
    """The model as the loader builds it: free-flyer root joint 1."""
    path = str(path)
    if path.endswith(".urdf"):
        return pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    model = pin.buildModelFromMJCF(path)
    if model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer":
        return model
    return pin.buildModelFromMJCF(path, pin.JointModelFreeFlyer())


def assert_clear(exc: BaseException, path: Path | str) -> None:
    """One line, naming the file."""
    message = str(exc)
    assert "\n" not in message, message
    assert Path(path).name in message, message


# --------------------------------------------------------------------------
# the bad corpus


def test_corpus_is_large_enough():
    assert len(MANIFEST) >= 30
    files = {e["file"] for e in MANIFEST}
    on_disk = {p.name for p in BAD.iterdir()} - {"manifest.json"}
    assert on_disk <= files, f"files missing from the manifest: {on_disk - files}"


@pytest.mark.parametrize("entry", MANIFEST, ids=[e["file"] for e in MANIFEST])
def test_bad_model_is_refused(entry):
    path = BAD / entry["file"]
    expected = getattr(errors, entry["error"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MissingMeshWarning)
        if entry.get("stage") == "check_model":
            validate_file(path)
            model = build(path)
            with pytest.raises(expected) as info:
                check_model(model, str(path))
        else:
            with pytest.raises(expected) as info:
                validate_file(path, strict=entry.get("strict", False))
    assert type(info.value) is expected
    assert entry["fragment"] in str(info.value), str(info.value)
    assert_clear(info.value, path)


def test_invalid_model_carries_file_and_element():
    with pytest.raises(errors.InvalidModel) as info:
        validate_file(BAD / "negative_mass.urdf")
    err = info.value
    assert err.file.endswith("negative_mass.urdf")
    assert err.element == "link 'arm_2' <inertial><mass value=\"-3\">"
    assert err.value == -3.0
    assert str(err).endswith("negative_mass.urdf: link 'arm_2' <inertial><mass value=\"-3\">: "
                             "mass must not be negative")


def test_triangle_inequality_warns_when_not_strict():
    with pytest.warns(NonPhysicalInertiaWarning, match="triangle inequality"):
        validate_file(BAD / "triangle_inequality.urdf")


def test_huge_file_is_refused_unread(tmp_path):
    path = tmp_path / "huge.urdf"
    with path.open("wb") as f:
        f.write(b'<robot name="huge">')
        f.truncate(30 * 2**20)  # sparse: 30 MiB without writing them
    assert path.stat().st_size > MAX_FILE_BYTES
    with pytest.raises(errors.InvalidModel, match="larger than the 20 MiB limit") as info:
        validate_file(path)
    assert_clear(info.value, path)


def test_deeply_nested_xml_is_refused_or_passes_cleanly(tmp_path):
    path = tmp_path / "deep.urdf"
    path.write_text('<robot name="d"><link name="a"/>' + "<x>" * 100_000 + "</x>" * 100_000 + "</robot>")
    validate_file(path)  # unknown elements are ignored, as urdfdom does; no RecursionError


def test_directory_is_refused(tmp_path):
    folder = tmp_path / "model.urdf"
    folder.mkdir()
    with pytest.raises(errors.InvalidModel, match="not a regular file"):
        validate_file(folder)


def test_missing_mesh_warns_and_names_link(tmp_path):
    path = tmp_path / "meshy.urdf"
    path.write_text('<robot name="m"><link name="hull"><visual><geometry>'
                    '<mesh filename="package://nowhere/meshes/hull.stl"/></geometry></visual>'
                    '</link></robot>')
    with pytest.warns(MissingMeshWarning, match=r"link 'hull' .*hull\.stl"):
        validate_file(path)


def test_relative_and_package_meshes_resolve(tmp_path):
    pkg = tmp_path / "my_robot"
    (pkg / "meshes").mkdir(parents=True)
    (pkg / "urdf").mkdir()
    (pkg / "meshes" / "hull.stl").write_text("solid x\nendsolid x\n")
    path = pkg / "urdf" / "r.urdf"
    path.write_text('<robot name="m"><link name="hull"><visual><geometry>'
                    '<mesh filename="package://my_robot/meshes/hull.stl"/></geometry></visual>'
                    '<collision><geometry><mesh filename="../meshes/hull.stl"/></geometry></collision>'
                    '</link></robot>')
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        validate_file(path)


def test_number_grammar_follows_urdfdom(tmp_path):
    """Accepted spellings load with the same mass in Pinocchio."""
    for text in ("5.", "+1", ".5", "1E0", "-0", "2e-3"):
        path = tmp_path / "n.urdf"
        path.write_text(f'<robot name="n"><link name="b"><inertial><mass value="{text}"/>'
                        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>')
        validate_file(path)
        assert build(path).inertias[1].mass == float(text)


# --------------------------------------------------------------------------
# good models


def _erd_free_flyers() -> dict[str, str]:
    """example-robot-data free-floating robots with a URDF -> path (no meshes loaded)."""
    from example_robot_data import ROBOTS, getModelPath

    paths = {}
    for name, loader in ROBOTS.items():
        if getattr(loader, "free_flyer", False) and loader.urdf_filename:
            rel = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
            paths[name] = os.path.join(getModelPath(rel), rel)
    return paths


ERD = _erd_free_flyers()


def test_known_singular_robots_are_still_shipped():
    assert KNOWN_SINGULAR <= set(ERD)


@pytest.mark.parametrize("name", sorted(ERD))
def test_example_robot_data_free_flyers_pass(name):
    path = ERD[name]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        validate_file(path)
    # package:// meshes resolve against example-robot-data; only odd inertias may warn
    assert {w.category for w in caught} <= {NonPhysicalInertiaWarning}, [str(w.message) for w in caught]
    model = build(path)
    if name not in KNOWN_SINGULAR:
        check_model(model, name)
        assert singular_joints(model) == []
        return
    # M really is singular: each named joint moves only massless, inertia-free bodies
    with pytest.raises(errors.SingularInertia) as info:
        check_model(model, name)
    assert_clear(info.value, name)
    locked = singular_joints(model)
    assert locked and 1 not in locked
    for j in locked:
        assert model.names[j] in str(info.value) or "more" in str(info.value)
        subtree = model.subtrees[j]
        assert all(model.inertias[k].mass == 0 for k in subtree)
        assert all(not np.any(model.inertias[k].inertia) for k in subtree)
    # locking them (what a loader could do) leaves a regular M
    check_model(pin.buildReducedModel(model, locked, pin.neutral(model)), name)


def _bundled() -> list[Path]:
    if not BUNDLED.is_dir():
        return []
    return sorted(p for p in BUNDLED.iterdir() if p.suffix in (".urdf", ".xml", ".mjcf"))


@pytest.mark.parametrize("path", _bundled() + sorted((DATA / "good").glob("*.urdf")),
                         ids=lambda p: p.name)
def test_bundled_and_good_models_pass(path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # ours must be clean: no missing mesh, no odd inertia
        validate_file(path)
    check_model(build(path), str(path))


def test_bundled_models_present_or_skip():
    if not _bundled():
        pytest.skip("src/vmpin/urdf/ has no bundled models yet")


# --------------------------------------------------------------------------
# check_model on hand-built models


def _chain(masses: list[float]) -> pin.Model:
    """Free-flyer vehicle (10 kg) + revolute-z joints each carrying a point mass
    0.3 m along x (no rotational inertia)."""
    model = pin.Model()
    parent = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    model.appendBodyToJoint(parent, pin.Inertia(10.0, np.zeros(3), np.eye(3)), pin.SE3.Identity())
    for i, m in enumerate(masses):
        placement = pin.SE3(np.eye(3), np.array([0.3, 0, 0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"q{i + 1}")
        model.appendBodyToJoint(parent, pin.Inertia(m, np.array([0.3, 0, 0]), np.zeros((3, 3))),
                                pin.SE3.Identity())
    return model


def test_check_model_accepts_a_regular_chain():
    check_model(_chain([1.0, 2.0]), "chain")


def test_check_model_names_the_massless_tip_joint():
    with pytest.raises(errors.SingularInertia, match=r"chain: joint 'q2' \(DoF 7\)"):
        check_model(_chain([1.0, 0.0]), "chain")
    assert singular_joints(_chain([1.0, 0.0])) == [3]


def test_check_model_names_the_free_flyer_of_a_massless_robot():
    model = _chain([0.0])
    model.inertias[1] = pin.Inertia.Zero()
    with pytest.raises(errors.SingularInertia, match="root_joint"):
        check_model(model, "ghost")


def test_singular_joints_never_lists_the_vehicle():
    model = _chain([0.0])
    model.inertias[1] = pin.Inertia.Zero()
    assert singular_joints(model) == [2]


def test_check_model_refuses_an_indefinite_M():
    model = _chain([1.0])
    model.inertias[2] = pin.Inertia(-1.0, np.array([0.3, 0, 0]), np.zeros((3, 3)))
    with pytest.raises(errors.InvalidModel, match="not positive definite"):
        check_model(model, "negative")


def test_check_model_armature_makes_M_regular():
    model = _chain([1.0, 0.0])
    model.armature = np.r_[np.zeros(6), 0.0, 0.1]
    check_model(model, "rotor")
