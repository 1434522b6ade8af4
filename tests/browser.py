"""Headless Chromium for the viewer tests: screenshots, and pixel counts on them.

Debian's ``/usr/bin/chromium`` is a shell wrapper; the real binary is started in
its own session so that its whole process group (GPU and renderer processes
included) is ended afterwards, whatever happens. WebGL runs on SwiftShader
(the flags are in ``FLAGS`` below). A missing browser is an error with the reason,
never a skip: the viewer is only tested if a browser really draws it.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

#: Where Debian's ``chromium`` package puts the real binary (the wrapper is /usr/bin/chromium).
CANDIDATES = ("/usr/lib/chromium/chromium", "/usr/lib/chromium-browser/chromium-browser")
WINDOW = (640, 480)
# Headless Chromium with WebGL on SwiftShader, plus --disable-gpu-compositing: measured a third faster here, with
# the same pixels (WebGL still runs on SwiftShader; only the page compositing is in software).
FLAGS = ("--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--no-first-run", "--hide-scrollbars", "--disable-gpu-compositing")


class BrowserUnavailable(RuntimeError):
    """No usable headless Chromium; the message says how to get one."""


def chromium() -> str:
    """Path of the real Chromium binary, or :class:`BrowserUnavailable`."""
    override = os.environ.get("VMPIN_CHROMIUM")
    for path in ([override] if override else []) + list(CANDIDATES):
        if path and os.access(path, os.X_OK):
            return path
    wrapper = shutil.which("chromium")
    raise BrowserUnavailable(
        "no headless Chromium binary found in " + ", ".join(CANDIDATES)
        + (f" (the wrapper {wrapper} exists but not the binary it starts)" if wrapper else "")
        + ": run `make browser` (apt-get install chromium chromium-driver) or set VMPIN_CHROMIUM")


def screenshot(url: str, out: str | os.PathLike, *, budget_ms: int = 3000, timeout: float = 90.0,
               window: Sequence[int] = WINDOW, attempts: int = 2) -> np.ndarray:
    """Load ``url`` headless, let ``budget_ms`` of virtual time pass, return the RGB pixels (0..1).

    A Chromium that does not finish within ``timeout`` is killed and started again, up to
    ``attempts`` times in all: on this project's 2-core VM one of three concurrent Chromiums now and
    then never finished falcon_bravo7_no_ee's page (2026-12-24: twice in three runs of
    test_viewer.py in one clone, 7.5 s each alone), while a page that cannot render fails every
    attempt, and its screenshot is then missing as before."""
    unfinished = None
    for _ in range(max(attempts, 1)):
        try:
            return _screenshot(url, out, budget_ms, timeout, window)
        except BrowserUnavailable as exc:
            if "did not finish" not in str(exc):
                raise
            unfinished = exc
    raise unfinished


def _screenshot(url: str, out: str | os.PathLike, budget_ms: int, timeout: float,
                window: Sequence[int]) -> np.ndarray:
    """One attempt of :func:`screenshot`."""
    out = Path(out)
    out.unlink(missing_ok=True)
    with tempfile.TemporaryDirectory(prefix="vmpin-chromium-") as profile:
        cmd = [chromium(), *FLAGS, f"--user-data-dir={profile}",
               f"--window-size={window[0]},{window[1]}", f"--virtual-time-budget={budget_ms}",
               f"--screenshot={out}", url]
        with tempfile.TemporaryFile() as err:      # a file: a full stderr pipe would block chromium
            proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                    stderr=err, start_new_session=True)
            try:
                exited = _wait_unreaped(proc.pid, timeout)
            finally:
                # The leader is a zombie (not reaped) or still running: its group id is still ours.
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            err.seek(0)
            log = err.read().decode(errors="replace")
    if not exited:
        raise BrowserUnavailable(f"chromium did not finish {url} within {timeout:g} s")
    if not out.exists():
        tail = log.strip().splitlines()[-3:]
        raise BrowserUnavailable(f"chromium wrote no screenshot of {url} (exit {proc.returncode}): "
                                 + " | ".join(tail))
    return read_png(out)


def _wait_unreaped(pid: int, timeout: float) -> bool:
    """Wait for ``pid`` to exit without reaping it (so its pid cannot be reused yet)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        info = os.waitid(os.P_PID, pid, os.WEXITED | os.WNOHANG | os.WNOWAIT)
        if info is not None:
            return True
        time.sleep(0.05)
    return False


def read_png(path: str | os.PathLike) -> np.ndarray:
    """RGB floats in 0..1, shape (height, width, 3)."""
    import matplotlib.image

    return np.asarray(matplotlib.image.imread(os.fspath(path)), dtype=float)[..., :3]


def robot_pixels(image: np.ndarray, reference: np.ndarray, colours: Sequence[Sequence[float]], *,
                 min_change: float = 0.2, max_angle_deg: float = 10.0) -> int:
    """Pixels that the robot changed into one of its colours.

    ``reference`` is the same scene with the robot hidden, so the sky, grid, axes
    and panel cancel out. A pixel counts when it differs from the reference by
    more than ``min_change`` (sum over RGB in 0..1), its RGB direction is within
    ``max_angle_deg`` of one of ``colours`` (shading scales a colour, it keeps its
    direction) and the reference pixel is not of that colour already (a sky-blue
    link on the sky does not count).
    """
    changed = np.abs(image - reference).sum(axis=2) > min_change
    count = np.zeros(changed.shape, dtype=bool)
    for colour in colours:
        count |= in_colours(image, [colour], max_angle_deg, where=changed) \
            & ~in_colours(reference, [colour], max_angle_deg, where=changed)
    return int(np.count_nonzero(count))


def in_colours(image: np.ndarray, colours: Sequence[Sequence[float]], max_angle_deg: float = 10.0,
               where: np.ndarray | None = None) -> np.ndarray:
    """Mask of pixels (among ``where``, default all) whose RGB direction is within
    ``max_angle_deg`` of one of ``colours``; near-black pixels have no direction."""
    where = np.ones(image.shape[:2], dtype=bool) if where is None else where
    px = image[where]
    norms = np.linalg.norm(px, axis=1)
    hit = np.zeros(len(px), dtype=bool)
    cos_max = np.cos(np.radians(max_angle_deg))
    for colour in colours:
        c = np.asarray(colour[:3], dtype=float)
        hit |= (px @ (c / np.linalg.norm(c))) > cos_max * np.maximum(norms, 1e-9)
    mask = np.zeros(image.shape[:2], dtype=bool)
    mask[where] = hit & (norms > 0.05)
    return mask
