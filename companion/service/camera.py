"""The camera adapter: OpenCV ``VideoCapture`` read off the event loop, every frame timestamped.

Sources (:func:`capture_args`): a V4L2 device (``0`` or ``/dev/video0``), a video file, a
network stream (``rtsp://``, ``http://`` such as the mock autopilot's MJPEG stream, ``udp://``)
through FFmpeg, or a GStreamer pipeline (``gst:`` prefix, or any string with ``!``).

A reader thread grabs frames as fast as the source gives them (a video file: at its own frame
rate, as if it were a camera) and keeps only the newest: a slow consumer sees ``dropped`` grow
instead of a growing delay. Each frame is stamped on the
monotonic clock at reception; ``t_s`` is that minus the configured ``latency_s`` (the capture
time estimate the tracker's latency compensation uses). A frame identical to the previous one
(a frozen camera, a stuck driver) counts as ``stale`` and is not delivered. After a read failure
or end of stream the capture is reopened every ``reconnect_s`` (files: with ``loop_file``).
Errors are typed: :class:`CameraOpenError` when the first frame never comes, and
:class:`CameraStalledError` when no new frame arrives within the timeout of ``next_frame``.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray


class CameraError(Exception):
    """Base of the camera adapter's errors."""


class CameraOpenError(CameraError):
    """The source could not be opened, or gave no frame in time."""


class CameraStalledError(CameraError):
    """No new frame within the time allowed."""


@dataclass(frozen=True)
class Frame:
    """One image. ``t_s``: estimated capture time (monotonic clock, ``received_s − latency``).

    ``source_t_s`` and ``source_frame_id``: the capture time and frame number the source itself
    stamped (the mock's ``X-Capture-Time-S`` / ``X-Frame-Id`` on the autopilot's boot clock),
    when read with :class:`MjpegReader`; None otherwise.
    """

    frame_id: int
    t_s: float
    received_s: float
    image: NDArray[np.uint8]
    source_t_s: float | None = None
    source_frame_id: int | None = None


@dataclass(frozen=True)
class CameraStats:
    frames: int  # new frames delivered
    dropped: int  # new frames replaced before anybody took them
    stale: int  # frames identical to the previous one: not delivered
    failures: int  # failed opens and reads
    reconnects: int  # successful reopenings after the first


@dataclass(frozen=True)
class CaptureArgs:
    source: str | int
    api: int


def capture_args(source: str | int) -> CaptureArgs:
    """What ``cv2.VideoCapture`` gets for ``source``."""
    if isinstance(source, int) or (isinstance(source, str) and source.isdigit()):
        return CaptureArgs(int(source), cv2.CAP_V4L2)
    if source.startswith("/dev/video"):
        return CaptureArgs(source, cv2.CAP_V4L2)
    if source.startswith("gst:"):
        return CaptureArgs(source[4:].strip(), cv2.CAP_GSTREAMER)
    if "!" in source:
        return CaptureArgs(source, cv2.CAP_GSTREAMER)
    return CaptureArgs(source, cv2.CAP_FFMPEG)


class MjpegReader:
    """An MJPEG-over-HTTP (``multipart/x-mixed-replace``) reader with the ``VideoCapture``
    interface used here (``isOpened``, ``read``, ``release``) that also keeps each part's
    headers: the mock's capture stamps, which ``VideoCapture`` cannot expose."""

    def __init__(self, url: str, timeout_s: float) -> None:
        import urllib.request

        self.headers: dict[str, str] = {}
        self._stream: Any = None
        try:
            self._stream = urllib.request.urlopen(url, timeout=timeout_s)
        except (OSError, ValueError):
            self._stream = None

    def isOpened(self) -> bool:
        return self._stream is not None

    def read(self) -> tuple[bool, NDArray[np.uint8] | None]:
        if self._stream is None:
            return False, None
        try:
            headers: dict[str, str] = {}
            line = self._stream.readline()
            while line and not line.startswith(b"--"):  # to the next boundary
                line = self._stream.readline()
            while True:
                line = self._stream.readline()
                if not line:
                    return False, None
                text = line.decode("latin-1").strip()
                if not text:
                    break
                key, _, value = text.partition(":")
                headers[key.strip().lower()] = value.strip()
            data = self._stream.read(int(headers["content-length"]))
        except (OSError, ValueError, KeyError):
            return False, None
        image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
        if image is None:
            return False, None
        self.headers = headers
        return True, np.asarray(image, dtype=np.uint8)

    def release(self) -> None:
        if self._stream is not None:
            with contextlib.suppress(OSError):
                self._stream.close()
            self._stream = None


def _header_float(headers: dict[str, str], key: str) -> float | None:
    try:
        value = float(headers[key])
    except (KeyError, ValueError):
        return None
    return value if math.isfinite(value) else None


class OpenCvCamera:
    """``await open()``, then ``await next_frame()`` or ``latest()``; ``await close()``."""

    def __init__(self, source: str | int, *, latency_s: float = 0.0, grayscale: bool = True,
                 reconnect_s: float = 0.5, read_timeout_s: float = 2.0, loop_file: bool = False,
                 source_stamps: bool = False,
                 clock: Callable[[], float] = time.monotonic) -> None:
        """``source_stamps``: read an ``http://`` MJPEG stream with :class:`MjpegReader`
        instead of ``VideoCapture``, keeping the source's capture stamps (the mock's)."""
        if not (math.isfinite(latency_s) and latency_s >= 0.0):
            raise ValueError(f"latency_s must be a non-negative number, got {latency_s!r}")
        if isinstance(source, str) and not source.strip():
            raise ValueError("camera source is empty")
        self.source = source
        self.args = capture_args(source)
        self.latency_s = latency_s
        self.grayscale = grayscale
        self.reconnect_s = reconnect_s
        self.read_timeout_s = read_timeout_s
        self.loop_file = loop_file
        self.source_stamps = source_stamps
        if source_stamps and not (isinstance(source, str) and source.startswith("http://")):
            raise ValueError("source_stamps needs an http:// MJPEG stream")
        self._clock = clock
        self._is_file = isinstance(source, str) and self.args.api == cv2.CAP_FFMPEG and Path(source).is_file()
        self._lock = threading.Lock()
        self._new = threading.Condition(self._lock)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._latest: Frame | None = None
        self._taken_id = -1
        self._next_id = 0
        self._frames = self._dropped = self._stale = self._failures = self._opens = 0
        self._ended = False
        self._last_error = ""

    # -- the reader thread -------------------------------------------------------------------

    def _open_capture(self) -> Any:
        if self.source_stamps:
            assert isinstance(self.source, str)
            reader = MjpegReader(self.source, self.read_timeout_s)
            if not reader.isOpened():
                self._last_error = f"cannot open {self.source!r}"
                return None
            return reader
        timeout_ms = int(self.read_timeout_s * 1000)
        params = [cv2.CAP_PROP_OPEN_TIMEOUT_MSEC, timeout_ms, cv2.CAP_PROP_READ_TIMEOUT_MSEC,
                  timeout_ms]
        try:
            cap = cv2.VideoCapture(self.args.source, self.args.api, params)
        except cv2.error as e:
            self._last_error = str(e)
            return None
        if not cap.isOpened():
            cap.release()
            self._last_error = f"cannot open {self.source!r}"
            return None
        return cap

    def _run(self) -> None:
        previous: NDArray[np.uint8] | None = None
        while not self._stop.is_set():
            cap = self._open_capture()
            if cap is None:
                self._failures += 1
                self._stop.wait(self.reconnect_s)
                continue
            self._opens += 1
            fps = float(cap.get(cv2.CAP_PROP_FPS)) if self._is_file else 0.0
            period = 1.0 / fps if math.isfinite(fps) and fps > 0.0 else 0.0
            next_t = self._clock()
            try:
                while not self._stop.is_set():
                    if period:  # a recorded file plays at its own frame rate, on a deadline
                        next_t += period
                        if self._stop.wait(max(0.0, next_t - self._clock())):
                            break
                    ok, image = cap.read()
                    if not ok or image is None:
                        self._failures += 1
                        self._last_error = f"read failed on {self.source!r}"
                        break
                    received = self._clock()
                    if self.grayscale and image.ndim == 3:
                        image = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
                    if previous is not None and np.array_equal(previous, image):
                        self._stale += 1
                        continue
                    previous = image
                    headers = getattr(cap, "headers", {})
                    stamp = _header_float(headers, "x-capture-time-s")
                    number = _header_float(headers, "x-frame-id")
                    self._deliver(np.ascontiguousarray(image, dtype=np.uint8), received, stamp,
                                  None if number is None else int(number))
            finally:
                cap.release()
            if self._is_file and not self.loop_file:
                with self._lock:
                    self._ended = True
                    self._new.notify_all()
                return
            self._stop.wait(self.reconnect_s)

    def _deliver(self, image: NDArray[np.uint8], received_s: float, source_t_s: float | None,
                 source_frame_id: int | None) -> None:
        with self._lock:
            if self._latest is not None and self._latest.frame_id != self._taken_id:
                self._dropped += 1
            self._latest = Frame(self._next_id, received_s - self.latency_s, received_s, image,
                                 source_t_s, source_frame_id)
            self._next_id += 1
            self._frames += 1
            self._new.notify_all()

    # -- the asyncio side --------------------------------------------------------------------

    async def open(self, timeout_s: float = 5.0) -> None:
        """Start reading; :class:`CameraOpenError` if no frame arrives within ``timeout_s``."""
        self._thread = threading.Thread(target=self._run, name="camera", daemon=True)
        self._thread.start()
        try:
            await self.next_frame(timeout_s, take=False)
        except CameraStalledError as e:
            await self.close()
            detail = f" ({self._last_error})" if self._last_error else ""
            raise CameraOpenError(f"camera {self.source!r}: no frame within {timeout_s:g} s{detail}") from e

    def _wait_new(self, timeout_s: float, take: bool) -> Frame | None:
        deadline = time.monotonic() + timeout_s
        with self._lock:
            while self._latest is None or self._latest.frame_id == self._taken_id:
                remaining = deadline - time.monotonic()
                if remaining <= 0 or self._ended or self._stop.is_set():
                    return None
                self._new.wait(min(remaining, 0.1))
            if take:
                self._taken_id = self._latest.frame_id
            return self._latest

    async def next_frame(self, timeout_s: float = 1.0, *, take: bool = True) -> Frame:
        """The next frame not taken yet (waiting in a worker thread, never on the loop)."""
        frame = await asyncio.to_thread(self._wait_new, timeout_s, take)
        if frame is None:
            why = "the stream ended" if self._ended else f"no new frame within {timeout_s:g} s"
            raise CameraStalledError(f"camera {self.source!r}: {why}")
        return frame

    def latest(self) -> Frame | None:
        with self._lock:
            return self._latest

    @property
    def stats(self) -> CameraStats:
        with self._lock:
            return CameraStats(self._frames, self._dropped, self._stale, self._failures,
                               max(0, self._opens - 1))

    async def close(self) -> None:
        self._stop.set()
        with self._lock:
            self._new.notify_all()
        if self._thread is not None:
            with contextlib.suppress(RuntimeError):
                await asyncio.to_thread(self._thread.join, self.read_timeout_s + 1.0)
