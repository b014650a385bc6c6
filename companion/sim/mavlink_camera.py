"""The mock autopilot's camera: the rendered onboard frames as an MJPEG stream over HTTP.

``http://127.0.0.1:PORT/camera.mjpg`` serves ``multipart/x-mixed-replace`` JPEG parts, which
``cv2.VideoCapture(url)`` opens through FFmpeg (checked in tests/test_camera_adapter.py). Each
part carries two extra headers, the side channel for latency compensation:

- ``X-Capture-Time-S``: the frame's capture time on the autopilot's boot clock (the clock of
  every telemetry ``time_boot_ms``), in seconds;
- ``X-Frame-Id``: the world's frame counter.

A frozen camera (fault injection) keeps serving its last frame, same image and same stamp.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import cv2
import numpy as np
from numpy.typing import NDArray

BOUNDARY = "companionframe"


@dataclass(frozen=True)
class EncodedFrame:
    frame_id: int
    capture_t_s: float
    jpeg: bytes


class MjpegServer:
    """Serve the newest frame to every client; ``publish`` from any thread."""

    def __init__(self, host: str = "127.0.0.1", port: int = 0, quality: int = 85) -> None:
        self._cond = threading.Condition()
        self._frame: EncodedFrame | None = None
        self._closed = False
        self.quality = quality
        self._frozen = False
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, format: str, *args: object) -> None:
                return

            def do_GET(self) -> None:
                if self.path.split("?")[0] != "/camera.mjpg":
                    self.send_error(404, "the stream is /camera.mjpg")
                    return
                self.send_response(200)
                self.send_header("Content-Type", f"multipart/x-mixed-replace; boundary={BOUNDARY}")
                self.send_header("Cache-Control", "no-cache")
                self.end_headers()
                last_id = -1
                try:
                    while True:
                        frame = server._next_frame(last_id, timeout_s=1.0)
                        if frame is None:
                            if server._closed:
                                return
                            continue
                        last_id = frame.frame_id
                        head = (
                            f"--{BOUNDARY}\r\nContent-Type: image/jpeg\r\n"
                            f"Content-Length: {len(frame.jpeg)}\r\n"
                            f"X-Capture-Time-S: {frame.capture_t_s:.6f}\r\n"
                            f"X-Frame-Id: {frame.frame_id}\r\n\r\n"
                        )
                        self.wfile.write(head.encode("ascii") + frame.jpeg + b"\r\n")
                        self.wfile.flush()
                except (BrokenPipeError, ConnectionResetError, OSError):
                    return

        self._httpd = ThreadingHTTPServer((host, port), Handler)
        self._httpd.daemon_threads = True
        self._thread = threading.Thread(target=self._httpd.serve_forever, name="mjpeg", daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        host, port = self._httpd.server_address[:2]
        return f"http://{host!s}:{port}/camera.mjpg"

    @property
    def frozen(self) -> bool:
        return self._frozen

    @frozen.setter
    def frozen(self, value: bool) -> None:
        with self._cond:
            self._frozen = value
            self._cond.notify_all()

    def publish(self, frame_id: int, capture_t_s: float, image: NDArray[np.uint8]) -> None:
        """A new frame (ignored while frozen: the last one stays)."""
        if self.frozen:
            return
        ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, self.quality])
        if not ok:
            return
        with self._cond:
            self._frame = EncodedFrame(frame_id, capture_t_s, buf.tobytes())
            self._cond.notify_all()

    def _next_frame(self, last_id: int, timeout_s: float) -> EncodedFrame | None:
        """The newest frame if newer than ``last_id``; while frozen, the last frame again at
        the nominal pace (a frozen camera keeps delivering the same picture)."""
        with self._cond:
            if self._frame is None or (self._frame.frame_id == last_id and not self._frozen):
                self._cond.wait(timeout_s)
            if self._closed or self._frame is None:
                return None
            if self._frame.frame_id == last_id:
                if not self._frozen:
                    return None
                self._cond.wait(0.05)
                return self._frame if self._frozen else None
            return self._frame

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify_all()
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=2.0)
