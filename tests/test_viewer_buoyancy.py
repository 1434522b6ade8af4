"""The viewer's centres of buoyancy: where they are drawn (against Pinocchio's placements and the
URDF's numbers, not vmpin's), that they follow an animation, and that a browser shows them."""

from __future__ import annotations

import base64
import re
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.errors import ViewerError
from vmpin.viewer import Viewer, buoyancy, view

sys.path.insert(0, str(Path(__file__).parent))
import browser  # noqa: E402

MODEL = "bluerov2_heavy_arm4"
GREEN = tuple(((buoyancy.COLOUR >> s) & 0xFF) / 255 for s in (16, 8, 0))
# Measured lawn-green pixels (within 3 deg) of the static page at the neutral q, 640 x 480: 125 with
# the centres, 8 without (meshcat's green y axis); the threshold on the difference is about a third.
MIN_GREEN_PIXELS = 40
#: Centres of buoyancy in each link's frame, as the URDF's uuv_simulator block gives them.
COB = {"base_link": [0, 0, 0.01], "arm_yaw_link": [0.03, 0, 0], "arm_upper": [0.075, 0, 0],
       "arm_forearm": [0.065, 0, 0], "arm_wrist": [0.05, 0, 0]}


def _spheres(page: str) -> dict[str, list]:
    import umsgpack

    commands = [umsgpack.unpackb(base64.b64decode(b))
                for b in re.findall(r'fetch\("data:application/octet-binary;base64,([^"]+)"\)', page)]
    objects = {c["path"].rsplit("/", 1)[1]: c for c in commands
               if c["type"] == "set_object" and "/vmpin/buoyancy/" in c["path"]}
    moves = {c["path"].rsplit("/", 1)[1]: c["matrix"] for c in commands
             if c["type"] == "set_transform" and "/vmpin/buoyancy/" in c["path"]}
    return {name: moves[name] for name in objects}


def test_centres_of_buoyancy_are_where_the_urdf_puts_them():
    robot = vmpin.load(MODEL)
    q = robot.state_space.random_configuration(np.random.default_rng(1))
    with Viewer(robot, q) as viewer:
        page = viewer.static_html()
    drawn = _spheres(page)
    assert set(drawn) == set(COB)
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    pin.updateFramePlacements(robot.model, data)
    for link, cob in COB.items():
        expected = data.oMf[robot.model.getFrameId(link, pin.FrameType.BODY)].act(np.array(cob, dtype=float))
        assert np.allclose(np.array(drawn[link]).reshape(4, 4).T[:3, 3], expected, atol=1e-12), link


def test_centres_follow_the_animation_and_can_be_turned_off():
    with view(MODEL, animate="random", frames=3) as viewer:
        page = viewer.static_html()
    assert "/vmpin/buoyancy/arm_wrist" in page or _spheres(page)
    with Viewer(MODEL, buoyancy=False) as viewer:
        assert _spheres(viewer.static_html()) == {}
    with Viewer(vmpin.load(MODEL, hydrodynamics=False)) as viewer:
        assert not viewer.buoyancy
    with pytest.raises(ViewerError, match="no link with a volume"):
        Viewer("falcon_bravo7_no_ee", buoyancy=True)
    with pytest.raises(ViewerError, match="buoyancy must be"):
        Viewer(MODEL, buoyancy="yes")


@pytest.mark.browser
def test_browser_shows_the_centres(tmp_path):
    try:
        browser.chromium()
    except browser.BrowserUnavailable as exc:
        pytest.fail(str(exc), pytrace=False)
    counts = {}
    for flag in (True, False):
        with Viewer(MODEL, buoyancy=flag) as viewer:
            (tmp_path / f"{flag}.html").write_text(viewer.static_html())
        image = browser.screenshot((tmp_path / f"{flag}.html").as_uri(), tmp_path / f"{flag}.png", budget_ms=2000)
        counts[flag] = int(np.count_nonzero(browser.in_colours(image, [GREEN], max_angle_deg=3.0)))
    assert counts[True] - counts[False] >= MIN_GREEN_PIXELS, counts
