"""The meshcat viewer, drawn by a real headless Chromium (``tests/browser.py``).

Pixel thresholds were measured once at 640 x 480 (numbers in each test) and set
at about a third of the measurement: far above what an empty or half-loaded
scene gives (0 robot pixels when the robot is hidden), far enough below to
survive small rendering changes. A missing browser fails these tests with the
reason; it never skips them.
"""

from __future__ import annotations

import base64
import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.cli import ExitCode, main
from vmpin.errors import InvalidState, ViewerError, VmpinError
from vmpin.viewer import Viewer, inertia_geometry, load_states, pitch_sweep, view

sys.path.insert(0, str(Path(__file__).parent))
import browser  # noqa: E402

# Measured robot pixels (robot-coloured pixels that differ from the robot-hidden page, of
# 307200): falcon_bravo7_no_ee 15618, uvms_rov_arm6 15964, its inertia ellipsoids 12799.
MIN_ROBOT_PIXELS = {("falcon_bravo7_no_ee", "auto"): 5000, ("uvms_rov_arm6", "auto"): 5000,
                    ("uvms_rov_arm6", "inertia"): 4000}
BUNDLED = "uvms_rov_arm6"


def _alive(pid: int) -> bool:
    """True while ``pid`` exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _gone(pid: int, timeout: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if not _alive(pid):
            return True
        time.sleep(0.05)
    return False


def _colours(viewer: Viewer) -> list[np.ndarray]:
    """The distinct colours of the drawn geometry."""
    return [np.array(c) for c in sorted({tuple(np.round(g.meshColor[:3], 3))
                                         for g in viewer.geometry_model.geometryObjects})]


# --- static pages, rendered once per module in parallel -----------------------------------
@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> dict:
    """Screenshots of each model's static page, of the same scene with the robot hidden (one
    per model: the bundled model's camera and panel do not depend on the geometry drawn),
    and of two moments of a pitch sweep. Fails, not skips, without a browser."""
    try:
        browser.chromium()
    except browser.BrowserUnavailable as exc:
        pytest.fail(str(exc), pytrace=False)
    out = tmp_path_factory.mktemp("viewer")
    pages, colours = {}, {}
    for name, geometry in MIN_ROBOT_PIXELS:
        with Viewer(name, geometry=geometry) as viewer:
            pages[f"{name}-{geometry}"] = viewer.static_html()
            if f"{name}-hidden" not in pages:
                viewer.show_robot(False)
                pages[f"{name}-hidden"] = viewer.static_html()
            colours[(name, geometry)] = _colours(viewer)
    with view(BUNDLED, animate="pitch-sweep") as viewer:
        pages["sweep"] = viewer.static_html()
    for key, page in pages.items():
        (out / f"{key}.html").write_text(page)
    jobs = {key: (key, 2000) for key in pages if key != "sweep"}
    jobs["sweep-early"], jobs["sweep-late"] = ("sweep", 1000), ("sweep", 4000)
    with ThreadPoolExecutor(3) as pool:
        futures = {key: pool.submit(browser.screenshot, (out / f"{page}.html").as_uri(), out / f"{key}.png",
                                    budget_ms=ms) for key, (page, ms) in jobs.items()}
        images = {key: f.result() for key, f in futures.items()}
    return {"images": images, "colours": colours, "dir": out}


def test_a_chromium_that_does_not_finish_is_started_again_once(monkeypatch):
    """browser.screenshot retries a Chromium that hung (killed at its timeout), not one that failed."""
    calls = []

    def hangs_then_works(url, out, budget_ms, timeout, window):
        calls.append(url)
        if len(calls) == 1:
            raise browser.BrowserUnavailable(f"chromium did not finish {url} within {timeout:g} s")
        return np.zeros((2, 2, 3))

    monkeypatch.setattr(browser, "_screenshot", hangs_then_works)
    assert browser.screenshot("file:///page.html", "/tmp/x.png").shape == (2, 2, 3) and len(calls) == 2
    def raising(message):
        def attempt(*args):
            calls.append(1)
            raise browser.BrowserUnavailable(message)
        return attempt

    # always hangs: two attempts, then the failure; fails: a page that fails is not tried again
    for message, tries in (("chromium did not finish file:///page.html within 90 s", 2),
                           ("chromium wrote no screenshot of file:///page.html (exit 1)", 1)):
        calls.clear()
        monkeypatch.setattr(browser, "_screenshot", raising(message))
        with pytest.raises(browser.BrowserUnavailable, match=message.split(" file")[0]):
            browser.screenshot("file:///page.html", "/tmp/x.png")
        assert len(calls) == tries, message


@pytest.mark.browser
def test_headless_chromium_is_installed():
    try:
        path = browser.chromium()
    except browser.BrowserUnavailable as exc:
        pytest.fail(str(exc), pytrace=False)
    assert os.access(path, os.X_OK)


@pytest.mark.browser
@pytest.mark.parametrize("name,geometry", list(MIN_ROBOT_PIXELS))
def test_static_page_shows_the_robot(shots, name, geometry):
    image = shots["images"][f"{name}-{geometry}"]
    hidden = shots["images"][f"{name}-hidden"]
    colours = shots["colours"][(name, geometry)]
    assert browser.robot_pixels(hidden, hidden, colours) == 0
    count = browser.robot_pixels(image, hidden, colours)
    assert count >= MIN_ROBOT_PIXELS[(name, geometry)], (
        f"{name} ({geometry}): only {count} robot-coloured pixels in {shots['dir']}/{name}-{geometry}.png")


@pytest.mark.browser
def test_panel_with_numbers_is_on_screen(shots):
    # Measured on the robot-hidden pages: 100 % near-white and ~1800 near-black (text) pixels
    # in the panel's box; the sky there has red 0.53, so it is not near-white.
    for name in ("falcon_bravo7_no_ee", BUNDLED):
        box = shots["images"][f"{name}-hidden"][5:120, 140:500]
        white = np.mean(box.min(axis=2) > 0.85)
        dark = np.count_nonzero(box.sum(axis=2) < 0.6)
        assert white > 0.5 and dark > 500, f"{name}: panel white fraction {white:.2f}, {dark} text pixels"


@pytest.mark.browser
def test_static_page_plays_the_pitch_sweep(shots):
    early, late = shots["images"]["sweep-early"], shots["images"]["sweep-late"]
    hidden = shots["images"][f"{BUNDLED}-hidden"]
    colours = shots["colours"][(BUNDLED, "auto")]
    for image in (early, late):
        assert browser.robot_pixels(image, hidden, colours) >= 1000
    # The page animates with no server: the robot (and the panel's numbers) move between moments.
    moved = np.count_nonzero(np.abs(early - late).sum(axis=2) > 0.2)
    assert moved > 500, f"only {moved} pixels changed between 1 s and 4 s of the sweep"


# --- what the static page holds -----------------------------------------------------------
def _commands(page: str) -> list[dict]:
    import umsgpack

    blobs = re.findall(r'fetch\("data:application/octet-binary;base64,([^"]+)"\)', page)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


def test_static_html_holds_the_animation_and_panel():
    with view(BUNDLED, animate="pitch-sweep") as viewer:
        page = viewer.static_html()
        frames = len(viewer.trajectory.qs)
    assert "<title>vmpin view uvms_rov_arm6</title>" in page
    commands = _commands(page)
    animations = [c for c in commands if c["type"] == "set_animation"]
    assert len(animations) == 1
    clips = {a["path"]: a["clip"] for a in animations[0]["animations"]}
    robot = [p for p in clips if "/vmpin/robot/visuals/" in p]
    assert len(robot) == 8                                       # every visual of the URDF moves
    track = {t["name"]: t for t in clips[robot[0]]["tracks"]}
    assert len(track[".quaternion"]["keys"]) == frames
    texts = [p for p, clip in clips.items() if "vmpin_hud" in p
             and any(t["name"] == ".visible" for t in clip["tracks"])]
    assert texts, "the panel's numbers are not animated"
    drawn = [c["object"]["textures"][0]["text"] for c in commands
             if c["type"] == "set_object" and c["object"].get("textures")]
    assert "euler-zyx" in drawn and "body" in drawn and "sigma_min(M)" in drawn


def test_pitch_sweep_numbers_show_the_euler_singularity():
    robot = vmpin.load(BUNDLED)
    sweep = pitch_sweep(robot)
    from vmpin.viewer import inertia_numbers

    numbers = inertia_numbers(robot, ["euler-zyx", "body"], sweep.qs)
    pitches = np.array([pin.rpy.matrixToRpy(pin.Quaternion(q[3:7]).matrix())[1] for q in sweep.qs])
    singular = np.isclose(np.abs(pitches), np.pi / 2, atol=1e-9)
    assert singular.sum() == 2 and np.max(sweep.durations) > 1.0
    body = numbers["body"][:, 0]
    np.testing.assert_allclose(body, body[0], rtol=1e-9)       # body M does not depend on the pose
    # Singular there: sigma_min is round-off (a computed eigenvalue is good to ~n eps sigma_max,
    # 3e-15 sigma_max), so it is compared with bounds well above that, never with its digits.
    assert np.all(numbers["euler-zyx"][singular, 0] < 1e-6 * body[0])    # body: sigma_min = 1.7e-6 sigma_max
    assert np.all(numbers["euler-zyx"][singular, 1] > 1e12)


# --- the live server ----------------------------------------------------------------------
@pytest.mark.browser
def test_live_server_page_shows_the_scene(shots, tmp_path):
    hidden = shots["images"][f"{BUNDLED}-hidden"]
    colours = shots["colours"][(BUNDLED, "auto")]
    with Viewer(BUNDLED) as viewer:
        assert re.fullmatch(r"http://127\.0\.0\.1:\d+/static/", viewer.url)
        # The scene comes over a websocket in real time, which virtual time does not wait
        # for: give a slow machine more budget before failing.
        for budget in (3000, 8000, 20000):
            image = browser.screenshot(viewer.url, tmp_path / "live.png", budget_ms=budget)
            count = browser.robot_pixels(image, hidden, colours)
            if count >= MIN_ROBOT_PIXELS[(BUNDLED, "auto")]:
                break
    assert count >= MIN_ROBOT_PIXELS[(BUNDLED, "auto")], f"live page: {count} robot pixels"


def _listening(pid: int) -> list[tuple[str, int]]:
    """(address, port) of the TCP sockets ``pid`` listens on, from /proc."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        target = os.readlink(f"/proc/{pid}/fd/{fd}")
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    found = []
    for table, size in (("/proc/net/tcp", 4), ("/proc/net/tcp6", 16)):
        with open(table) as f:
            for line in f.readlines()[1:]:
                fields = line.split()
                if fields[3] == "0A" and fields[9] in inodes:      # 0A: LISTEN
                    address, port = fields[1].split(":")
                    raw = bytes.fromhex(address)
                    # /proc prints each 32-bit word in host (little-endian) order
                    raw = b"".join(raw[i:i + 4][::-1] for i in range(0, len(raw), 4))
                    family = socket.AF_INET if size == 4 else socket.AF_INET6
                    found.append((socket.inet_ntop(family, raw), int(port, 16)))
    return found


def _non_loopback_address() -> str | None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect(("10.255.255.255", 1))       # no packet is sent; it picks the outgoing address
            address = s.getsockname()[0]
        except OSError:
            return None
    return None if address.startswith("127.") else address


def test_server_listens_on_loopback_only():
    with Viewer(BUNDLED) as viewer:
        sockets = _listening(viewer.server_pid)
        ports = {port for _, port in sockets}
        http_port = int(viewer.url.split(":")[2].split("/")[0])
        zmq_port = int(viewer.server.zmq_url.rsplit(":", 1)[1])
        assert {http_port, zmq_port} <= ports, sockets
        assert all(address == "127.0.0.1" for address, _ in sockets), sockets
        other = _non_loopback_address()
        if other is not None:
            for port in (http_port, zmq_port):
                with socket.socket() as s, pytest.raises(OSError):
                    s.settimeout(2)
                    s.connect((other, port))


# --- the server always ends ---------------------------------------------------------------
def test_close_and_with_end_the_server():
    viewer = Viewer(BUNDLED)
    pid = viewer.server_pid
    assert _alive(pid) and os.getpgid(pid) == pid               # leader of its own group
    viewer.close()
    assert _gone(pid)
    viewer.close()                                              # idempotent
    with pytest.raises(RuntimeError, match="boom"):
        with Viewer(BUNDLED) as viewer:
            pid = viewer.server_pid
            raise RuntimeError("boom")
    assert _gone(pid)


def test_server_ends_when_its_parent_dies():
    code = ("import os, vmpin.viewer as v; w = v.Viewer('uvms_rov_arm6'); "
            "print(w.server_pid, flush=True); os._exit(0)")     # no close, no atexit
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    pid = int(out.stdout.split()[-1])
    assert _gone(pid, timeout=10), f"orphaned meshcat server {pid} is still running"


def test_cli_ends_the_server_on_sigint():
    port = _free_port()
    proc = subprocess.Popen([sys.executable, "-m", "vmpin", "view", "borinot", "--port", str(port), "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        line = proc.stdout.readline()                           # printed once serving
        info = json.loads(line)
        assert info["url"] == f"http://127.0.0.1:{port}/static/"
        pid = info["server_pid"]
        assert _alive(pid)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=30) == ExitCode.OK
        assert _gone(pid)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_busy_port_is_a_viewer_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(ViewerError, match=f"port {port} is in use"):
            Viewer(BUNDLED, port=port)


# --- CLI and inputs -----------------------------------------------------------------------
def test_cli_static_only_writes_the_page_and_exits(tmp_path, capsys):
    out = tmp_path / "page.html"
    assert main(["view", BUNDLED, "--animate", "random", "--frames", "3", "--static", str(out)]) == ExitCode.OK
    assert out.stat().st_size > 500_000 and "set_animation" in json.dumps([c["type"] for c in
                                                                          _commands(out.read_text())])
    assert f"wrote {out}" in capsys.readouterr().out


def _write(tmp_path: Path, content: object) -> Path:
    path = tmp_path / "states.json"
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return path


def test_states_file(tmp_path):
    robot = vmpin.load(BUNDLED)
    q = pin.neutral(robot.model)
    assert len(load_states(robot, _write(tmp_path, [q.tolist(), q.tolist()])).qs) == 2
    assert len(load_states(robot, _write(tmp_path, q.tolist())).qs) == 1       # one vector: one state
    bad_quaternion = q.copy()
    bad_quaternion[3:7] = [0, 0, 0, 2]
    for content, message in [("[1, 2", "not JSON"), ([], "non-empty list"), ({"q": 1}, "a trajectory object needs the key"),
                             ([q.tolist()[:-1]], r"state 0 must have shape \(13,\)"),
                             ([[1, "x"]], "state 0 must be a list of 13 numbers"),
                             ([bad_quaternion.tolist()], "norm 2")]:
        with pytest.raises(InvalidState, match=message) as info:
            load_states(robot, _write(tmp_path, content))
        assert "\n" not in str(info.value) and str(tmp_path) in str(info.value)
    with pytest.raises(InvalidState, match="cannot read"):
        load_states(robot, tmp_path / "missing.json")


def test_cli_bad_input_is_one_line(tmp_path, capsys):
    path = _write(tmp_path, [[0.0] * 5])
    assert main(["view", BUNDLED, "--animate", str(path), "--no-wait"]) == ExitCode.BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "shape (13,)" in err
    assert main(["view", BUNDLED, "--animate", "wobble", "--no-wait"]) == ExitCode.BAD_INPUT
    assert "pitch-sweep, random or a FILE.json" in capsys.readouterr().err
    assert main(["view", BUNDLED, "--formulation", "nope", "--no-wait"]) == ExitCode.BAD_INPUT


def test_fixed_base_robot_has_no_pitch_sweep():
    robot = vmpin.load(BUNDLED, root="fixed")
    with pytest.raises(ViewerError, match="free-flyer"):
        pitch_sweep(robot)


def test_view_of_a_loaded_robot_returns_the_viewer():
    robot = vmpin.load(BUNDLED)
    with view(robot, formulation="mixed") as viewer:
        assert isinstance(viewer, Viewer) and viewer.formulations == ["mixed"]
        assert viewer.geometry_kind == "meshes" and "<iframe srcdoc=" in viewer._repr_html_()[:20]


def test_inertia_ellipsoids_reproduce_each_links_inertia():
    import coal

    model = vmpin.load(BUNDLED).model
    geom = inertia_geometry(model)
    ellipsoids = [g for g in geom.geometryObjects if isinstance(g.geometry, coal.Ellipsoid)]
    assert len(ellipsoids) == sum(1 for i in model.inertias[1:] if i.mass > 1e-9)
    for g in ellipsoids:
        inertia = model.inertias[g.parentJoint]
        a2 = np.square(g.geometry.radii)
        principal = inertia.mass / 5 * (a2.sum() - a2)            # solid ellipsoid
        R = g.placement.rotation
        np.testing.assert_allclose(R @ np.diag(principal) @ R.T, inertia.inertia, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(g.placement.translation, inertia.lever, atol=1e-12)


def test_geometry_option_is_checked():
    with pytest.raises(ViewerError, match="geometry must be one of"):
        Viewer(BUNDLED, geometry="wire")
    mounted = vmpin.mount(BUNDLED, {"mass": 10.0, "inertia": np.eye(3)})
    with pytest.raises(ViewerError, match="no visual geometry"):
        Viewer(mounted, geometry="meshes")
    assert isinstance(VmpinError(), Exception)


def test_geometry_meshcat_cannot_draw_falls_back_to_inertia():
    import coal

    robot = vmpin.load(BUNDLED)
    unsupported = pin.GeometryModel()
    triangle = coal.TriangleP(np.zeros(3), np.ones(3), np.array([1.0, 0.0, 0.0]))
    unsupported.addGeometryObject(pin.GeometryObject("triangle", 1, pin.SE3.Identity(), triangle))
    robot.__dict__["visual_model"] = unsupported                # what Robot.visual_model caches
    with pytest.warns(UserWarning, match="drew none of its 1 visual geometries"):
        with Viewer(robot) as viewer:
            assert viewer.geometry_kind == "inertia"
            assert viewer.geometry_model.ngeoms > robot.model.njoints


# --- momentum arrows h_i ------------------------------------------------------------------
MAGENTA = (1.0, 0.0, 1.0)                                       # momenta.COLOURS["linear"]
# Measured magenta pixels (within 10 deg of pure magenta) of the bundled model's static page,
# neutral q, seed 0: 938 with momenta=True, 0 without (no geometry, sky or panel is magenta).
MIN_ARROW_PIXELS = 300


def _momentum_paths(page: str) -> list[str]:
    return [c["path"] for c in _commands(page) if c["type"] == "set_object" and "/vmpin/momenta/" in c["path"]]


@pytest.mark.browser
def test_static_page_shows_the_momentum_arrows(shots, tmp_path):
    with view(BUNDLED, momenta=True) as viewer:
        page = viewer.static_html()
        nlinks = viewer.robot.model.njoints - 1
    paths = _momentum_paths(page)
    assert len(paths) == 2 * nlinks and all("/momenta/linear/" in p for p in paths)   # shaft + head
    (tmp_path / "momenta.html").write_text(page)
    image = browser.screenshot((tmp_path / "momenta.html").as_uri(), tmp_path / "momenta.png", budget_ms=2000)
    without = shots["images"][f"{BUNDLED}-auto"]
    assert np.count_nonzero(browser.in_colours(without, [MAGENTA])) == 0
    count = np.count_nonzero(browser.in_colours(image, [MAGENTA]))
    assert count >= MIN_ARROW_PIXELS, f"only {count} arrow pixels in {tmp_path}/momenta.png"


def test_momenta_off_draws_no_arrows():
    with Viewer(BUNDLED) as viewer:
        assert viewer.arrows is None and _momentum_paths(viewer.static_html()) == []
    with pytest.raises(ViewerError, match="momenta must be one of"):
        Viewer(BUNDLED, momenta="spin")


def _independent_momenta(model: pin.Model, q: np.ndarray, v: np.ndarray):
    """Centres of mass, R_i p_i and R_i l_i from Pinocchio's local twists, not from vmpin."""
    data = model.createData()
    pin.forwardKinematics(model, data, q, v)
    feet, linear, angular = [], [], []
    for i in range(1, model.njoints):
        twist = pin.getVelocity(model, data, i, pin.LOCAL)
        h = model.inertias[i] * pin.Motion(twist.vector)
        R = data.oMi[i].rotation
        feet.append(data.oMi[i].translation + R @ model.inertias[i].lever)
        linear.append(R @ h.linear)
        angular.append(R @ h.angular)
    return np.array(feet), np.array(linear), np.array(angular)


def test_momentum_arrows_are_world_frame_link_momenta():
    from vmpin.viewer import momenta

    robot = vmpin.load(BUNDLED)
    rng = np.random.default_rng(3)
    q, v = robot.state_space.random_configuration(rng), rng.normal(size=robot.nv)
    with Viewer(robot, q, momenta="both", v=v) as viewer:
        arrows = viewer.arrows
    feet, linear, angular = _independent_momenta(robot.model, q, v)
    np.testing.assert_allclose(arrows.feet[0], feet, atol=1e-12)
    np.testing.assert_allclose(arrows.vectors["linear"][0], linear, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(arrows.vectors["angular"][0], angular, rtol=1e-10, atol=1e-10)
    # Drawn lengths are proportional to |p_i|, the longest FRACTION of the robot's size.
    lengths = momenta.lengths(arrows, "linear")[0]
    np.testing.assert_allclose(lengths / lengths.max(), np.linalg.norm(linear, axis=1) / np.linalg.norm(
        linear, axis=1).max(), rtol=1e-12)
    assert lengths.max() == pytest.approx(momenta.FRACTION * momenta.size(arrows.feet))
    # The default velocity is the seeded normal(0, 1) one.
    np.testing.assert_array_equal(momenta.velocities(robot, None, None, 5)[0],
                                  np.random.default_rng(5).normal(size=robot.nv))


def test_pitch_sweep_momenta_follow_the_states():
    robot = vmpin.load(BUNDLED)
    with view(robot, animate="pitch-sweep", momenta=True) as viewer:
        page = viewer.static_html()
        qs, arrows = viewer.trajectory.qs, viewer.arrows
        durations = viewer.trajectory.durations
    # The sweep's own velocity: the base pitching about its y axis at the mean rate, joints still.
    pitches = [pin.rpy.matrixToRpy(pin.Quaternion(q[3:7]).matrix())[1] for q in qs]
    v = np.zeros(robot.nv)
    v[4] = (pitches[-1] - pitches[0]) / (sum(durations[:-1]) / 8.0)
    for k in (0, len(qs) // 2, len(qs) - 1):
        np.testing.assert_allclose(arrows.vectors["linear"][k], _independent_momenta(robot.model, qs[k], v)[1],
                                   rtol=1e-10, atol=1e-10)
    animations = [c for c in _commands(page) if c["type"] == "set_animation"]
    clips = {a["path"]: a["clip"] for a in animations[0]["animations"] if "/vmpin/momenta/" in a["path"]}
    assert len(clips) == 3 * (robot.model.njoints - 1)          # arrow, shaft and head of each link
    for clip in clips.values():
        assert all(len(t["keys"]) == len(qs) for t in clip["tracks"])


def test_cli_momenta_static_page(tmp_path):
    out = tmp_path / "page.html"
    assert main(["view", BUNDLED, "--momenta", "--momenta-angular", "--static", str(out)]) == ExitCode.OK
    paths = _momentum_paths(out.read_text())
    assert any("/momenta/linear/" in p for p in paths) and any("/momenta/angular/" in p for p in paths)


# --- a simulated run (vmpin simulate --trajectory) ------------------------------------------
@pytest.fixture(scope="module")
def tumbling_run(tmp_path_factory) -> Path:
    """uvms_rov_arm6 pitching at 1 rad/s for 3 s (body, 301 states), written as vmpin simulate does."""
    robot = vmpin.load(BUNDLED)
    v0 = np.zeros(robot.nv)
    v0[4], v0[6:] = 1.0, 0.3
    path = tmp_path_factory.mktemp("run") / "tumble.json"
    vmpin.simulate(robot, "body", pin.neutral(robot.model), v0, 3.0, 0.01).save(path)
    return path


def test_simulated_run_file_becomes_frames_in_real_time(tumbling_run):
    robot = vmpin.load(BUNDLED)
    frames = load_states(robot, tumbling_run)
    raw = json.loads(tumbling_run.read_text())
    assert len(raw["t"]) == 301 and len(frames.qs) == 120
    np.testing.assert_array_equal(frames.qs[0], raw["q"][0])
    np.testing.assert_array_equal(frames.qs[-1], raw["q"][-1])            # the last state is kept
    assert frames.labels[0].startswith("body t = 0.000 s") and "t = 3.000 s" in frames.labels[-1]
    # real time at the viewer's 8 frames per second, the last state held 2 s
    assert sum(frames.durations[:-1]) == pytest.approx(3.0 * 8.0) and frames.durations[-1] == 16.0
    assert frames.vs is not None and len(frames.vs) == 120                 # momenta use the run's v


def test_simulated_run_with_a_controller_labels_v_and_the_error(tmp_path):
    from vmpin.control import PDGravity

    robot = vmpin.load(BUNDLED)
    q0 = pin.neutral(robot.model)
    q0[7:] = 0.3
    path = tmp_path / "pd.json"
    vmpin.simulate(robot, "body", q0, np.zeros(robot.nv), 0.2, 0.004,
                   PDGravity(robot, "body", pin.neutral(robot.model))).save(path)
    labels = load_states(robot, path).labels
    assert "V " in labels[0] and "error " in labels[0]
    raw = json.loads(path.read_text())
    raw["t"] = raw["t"][:-1]
    path.write_text(json.dumps(raw))
    with pytest.raises(InvalidState, match="'q' must be"):
        load_states(robot, path)


def test_static_page_of_a_simulated_run_animates_every_frame(tumbling_run, tmp_path):
    out = tmp_path / "page.html"
    assert main(["view", BUNDLED, "--animate", str(tumbling_run), "--static", str(out)]) == ExitCode.OK
    page = out.read_text()
    commands = _commands(page)
    animations = [c for c in commands if c["type"] == "set_animation"]
    clips = {a["path"]: a["clip"] for a in animations[0]["animations"]}
    robot = [p for p in clips if "/vmpin/robot/visuals/" in p]
    track = {t["name"]: t for t in clips[robot[0]]["tracks"]}
    assert len(track[".quaternion"]["keys"]) == 120
    drawn = {c["object"]["textures"][0]["text"] for c in commands
             if c["type"] == "set_object" and c["object"].get("textures")}
    assert "sigma_min(M)" in drawn and any(t.startswith("body t = 1.") for t in drawn)
    assert "tumble.json (body)" in " ".join(drawn)


@pytest.mark.browser
def test_browser_plays_the_simulated_run(shots, tumbling_run, tmp_path):
    with view(BUNDLED, animate=tumbling_run) as viewer:
        page = tmp_path / "run.html"
        viewer.save_static(page)
    early = browser.screenshot(page.as_uri(), tmp_path / "early.png", budget_ms=500)
    late = browser.screenshot(page.as_uri(), tmp_path / "late.png", budget_ms=2500)
    hidden = shots["images"][f"{BUNDLED}-hidden"]
    colours = shots["colours"][(BUNDLED, "auto")]
    for image in (early, late):
        assert browser.robot_pixels(image, hidden, colours) >= 1000
    # the vehicle pitches 1 rad/s: between 0.5 s and 2.5 s the drawing moves
    moved = np.count_nonzero(np.abs(early - late).sum(axis=2) > 0.2)
    assert moved > 500, f"only {moved} pixels changed between 0.5 s and 2.5 s of the run"
