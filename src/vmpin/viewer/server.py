"""The meshcat server: a subprocess on 127.0.0.1, leader of its own process group.

meshcat's own ``zmqserver`` listens for HTTP on every interface; this one binds
both its ZMQ and its HTTP socket to the loopback. The process is ended (its
process group) by :meth:`MeshcatServer.stop`, at interpreter exit, and it ends
itself when its parent process dies. Every request to it has a timeout
(:meth:`MeshcatServer.request`); ``get_image`` and ``wait`` are never used: they
block forever without a browser.
"""

from __future__ import annotations

import atexit
import contextlib
import io
import os
import queue
import signal
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator
from typing import Any

from ..errors import ViewerError

#: Seconds to wait for the server to start, and for any answer from it.
SERVER_TIMEOUT = 20.0
REQUEST_TIMEOUT = 20.0

# The server process: meshcat's bridge with its HTTP socket on the loopback only,
# ending itself when the process that started it is gone (argv: port or 0, parent pid).
_SERVER_SCRIPT = """
import os, sys
import tornado.ioloop
import meshcat.servers.zmqserver as z

class Bridge(z.ZMQWebSocketBridge):
    def make_app(self):
        app = super().make_app()
        listen = app.listen
        app.listen = lambda port, **kw: listen(port, address="127.0.0.1", **kw)
        return app

port, parent = int(sys.argv[1]) or None, int(sys.argv[2])
bridge = Bridge(host="127.0.0.1", port=port)
print("zmq_url=" + bridge.zmq_url, flush=True)
print("web_url=" + bridge.web_url, flush=True)
tornado.ioloop.PeriodicCallback(lambda: os.getppid() != parent and os._exit(0), 1000).start()
bridge.run()
"""


class MeshcatServer:
    """A meshcat server subprocess on 127.0.0.1, leader of its own process group."""

    def __init__(self, port: int | None = None, timeout: float = SERVER_TIMEOUT) -> None:
        if port is not None and not 0 < port < 65536:
            raise ViewerError(f"--port must be in 1..65535, got {port}")
        self._stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen(
            [sys.executable, "-u", "-c", _SERVER_SCRIPT, str(port or 0), str(os.getpid())],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=self._stderr,
            start_new_session=True)
        atexit.register(self.stop)
        lines: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=_drain, args=(self.process.stdout, lines), daemon=True).start()
        urls: dict[str, str] = {}
        try:
            while len(urls) < 2:
                line = lines.get(timeout=timeout)
                if line is None:
                    raise ViewerError(f"the meshcat server exited at start{self._why(port)}")
                key, _, value = line.partition("=")
                if key in ("zmq_url", "web_url"):
                    urls[key] = value
        except queue.Empty:
            self.stop()
            raise ViewerError(f"the meshcat server printed no URL within {timeout:g} s") from None
        except BaseException:                      # ViewerError, KeyboardInterrupt: no server left
            self.stop()
            raise
        self.zmq_url, self.web_url = urls["zmq_url"], urls["web_url"]

    @property
    def pid(self) -> int:
        return self.process.pid

    @property
    def running(self) -> bool:
        return self.process.poll() is None

    def _why(self, port: int | None) -> str:
        self._stderr.seek(0)
        lines = self._stderr.read().decode(errors="replace").strip().splitlines()
        last = lines[-1] if lines else ""
        if port is not None and "Address already in use" in last:
            return f": port {port} is in use"
        return f": {last}" if last else ""

    def stop(self, timeout: float = 5.0) -> None:
        """End the server's process group (SIGTERM, then SIGKILL); idempotent."""
        atexit.unregister(self.stop)
        if self.process.poll() is None:
            # The child is not reaped yet, so its pid (= its group id) cannot have been reused.
            for sig in (signal.SIGTERM, signal.SIGKILL):
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self.process.pid, sig)
                try:
                    self.process.wait(timeout)
                    break
                except subprocess.TimeoutExpired:
                    continue
        if self.process.stdout is not None:
            self.process.stdout.close()
        self._stderr.close()

    # --- talking to it ------------------------------------------------------------------
    def connect(self) -> Any:
        """A ``meshcat.Visualizer`` on this server whose requests time out."""
        import meshcat
        from meshcat.visualizer import ViewerWindow

        with contextlib.redirect_stdout(io.StringIO()), self.request("connect"):
            window = ViewerWindow(zmq_url=self.zmq_url, start_server=False, server_args=[])
        _set_timeouts(window)
        return meshcat.Visualizer(window=window)

    @contextlib.contextmanager
    def request(self, what: str) -> Iterator[None]:
        """Turn a server that does not answer into a ViewerError (the REQ socket has timeouts)."""
        import zmq

        try:
            yield
        except zmq.ZMQError as exc:
            alive = "" if self.running else " (the server process has exited)"
            raise ViewerError(f"meshcat server did not answer '{what}' within "
                              f"{REQUEST_TIMEOUT:g} s{alive}: {exc}") from None


def _set_timeouts(window: Any) -> None:
    import zmq

    ms = int(REQUEST_TIMEOUT * 1000)
    for opt, value in ((zmq.RCVTIMEO, ms), (zmq.SNDTIMEO, ms), (zmq.LINGER, 0)):
        window.zmq_socket.setsockopt(opt, value)


def _drain(stream: io.BufferedReader, lines: queue.Queue[str | None]) -> None:
    """Read the server's stdout for good (a full pipe would block it); None at its end."""
    with contextlib.suppress(ValueError, OSError):
        for raw in stream:
            lines.put(raw.decode(errors="replace").strip())
    lines.put(None)
