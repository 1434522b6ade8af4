"""SDF models read by vmpin's SDF reader (``models/sdf_files.py``).

Reference: a URDF twin written by hand (``tests/data/sdf/sdf_rov_twin.urdf``: the same robot,
each pose worked out the URDF way), loaded by the URDF path: M, damping and restoring forces of
the two must agree at random states; and the refusals, each with its message.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import vmpin
from conftest import rel

DATA = Path(__file__).parent / "data" / "sdf"
ROV = DATA / "sdf_rov" / "model.sdf"
MODELS = DATA / "models"
#: The reader composes poses in double precision (1e-17 m of round-off on 0.1 m offsets) where the
#: twin writes the exact decimals: measured 1e-16 relative; 1e-12 catches any frame mistake.
TWIN_TOL = 1e-12


@pytest.fixture(scope="module")
def pair():
    return vmpin.load(ROV, package_dirs=[MODELS]), vmpin.load(DATA / "sdf_rov_twin.urdf")


def test_the_sdf_model_is_its_urdf_twin(pair):
    sdf, twin = pair
    assert list(sdf.model.names) == list(twin.model.names)
    assert sdf.name == "sdf_rov" and sdf.source == str(ROV)
    assert set(sdf.hydrodynamics.links) == {"hull", "upper"} and sdf.hydrodynamics.fluid_density == 1025
    f, g = sdf.formulation("body"), twin.formulation("body")
    rng = np.random.default_rng(0)
    for _ in range(4):
        q, v = g.random_state(rng)
        assert rel(f.inertia(q), g.inertia(q)) <= TWIN_TOL
        assert rel(f.damping(q, v), g.damping(q, v)) <= TWIN_TOL
        assert rel(f.restoring(q), g.restoring(q)) <= TWIN_TOL
        assert rel(f.coriolis(q, v), g.coriolis(q, v)) <= TWIN_TOL
    np.testing.assert_allclose(sdf.model.lowerPositionLimit, twin.model.lowerPositionLimit, rtol=0, atol=0)
    np.testing.assert_allclose(sdf.model.damping, twin.model.damping)


def test_the_include_resolves_from_the_resource_path(monkeypatch):
    monkeypatch.setenv("GZ_SIM_RESOURCE_PATH", str(MODELS))
    r = vmpin.load(ROV)
    assert "gripper::finger" in r.links


def _model(tmp_path, inner: str, name: str = "m.sdf") -> Path:
    path = tmp_path / name
    path.write_text(f'<sdf version="1.9"><model name="m"><link name="a"><inertial><mass>1</mass></inertial></link>'
                    f'{inner}</model></sdf>')
    return path


@pytest.mark.parametrize("inner, words", [
    ('<link name="b"/><joint name="j" type="ball"><parent>a</parent><child>b</child></joint>',
     "joint 'j' is a ball joint"),
    ('<link name="b"/><joint name="j" type="screw"><parent>a</parent><child>b</child></joint>',
     "joint 'j' has type 'screw'"),
    ('<include><uri>model://nowhere</uri></include>', "no model 'nowhere' in package_dirs"),
    ('<link name="b"><pose relative_to="nothing">0 0 0 0 0 0</pose></link>', "frame 'nothing' is not in the model"),
    ('<link name="b"><pose>0 0 1</pose></link>', "link 'b' <pose>: 3 numbers, expected 6"),
])
def test_sdf_refusals_say_what_and_where(tmp_path, inner, words):
    path = _model(tmp_path, inner)
    with pytest.raises(vmpin.InvalidModel) as info:
        vmpin.load(path)
    assert words in str(info.value) and "m.sdf" in str(info.value) and "\n" not in str(info.value)


def test_a_world_file_says_one_model_is_read(tmp_path):
    path = tmp_path / "world.sdf"
    path.write_text('<sdf version="1.9"><world name="w"/></sdf>')
    with pytest.raises(vmpin.InvalidModel, match="one <model> is read; this one has a <world>"):
        vmpin.load(path)


def test_the_written_urdf_is_removed_when_the_process_ends():
    import subprocess
    import sys

    code = ("import vmpin, warnings; warnings.simplefilter('ignore'); "
            f"r = vmpin.load({str(ROV)!r}, package_dirs=[{str(MODELS)!r}]); print(r.path)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    written = Path(out.stdout.strip().splitlines()[-1])
    assert written.name.endswith(".urdf") and "vmpin-sdf-" in str(written)
    assert not written.exists() and not written.parent.exists()
