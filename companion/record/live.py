"""The live view: a Foxglove WebSocket server (foxglove-sdk) serving the flight recorder's
channels as they are logged, so a person can watch a flight in Foxglove as it happens
(``companion run --foxglove``, ``companion sitl --foxglove``; open Foxglove, "Open connection",
``ws://127.0.0.1:8765``).

The channels are :class:`~companion.record.recorder.FlightRecorder`'s own (same topics,
schemas and encoders as the MCAP file, docs/recording.md): the server is started on the
recorder's foxglove context, so everything the recorder logs goes to the file (if any) and to
every connected client. A recorder made with ``path=None`` writes no file and only serves.

- :class:`LiveView`: the server on a recorder (the service: every period, the detections, the
  camera frames at the recorder's image rate).
- :class:`MockLiveView`: ``companion sitl --foxglove``: a thread that logs the mock's world
  (``/companion/truth`` and the ``/tf`` of the true vehicle and pad, 20 Hz; the onboard camera,
  ``/camera/image``, at the recorder's image rate) through a file-less recorder.
"""

from __future__ import annotations

import logging
import threading
from typing import TYPE_CHECKING

import foxglove

from companion.messages import Detections
from companion.record.recorder import FlightRecorder, RecorderOptions

if TYPE_CHECKING:
    from companion.sim.mock_autopilot import MockAutopilot

log = logging.getLogger("companion.record.live")

DEFAULT_HOST = "127.0.0.1"  # loopback: reach it from elsewhere through an SSH tunnel
DEFAULT_PORT = 8765  # Foxglove's default


class LiveViewError(RuntimeError):
    """The server could not start (its port is taken, the address is not ours)."""


class LiveView:
    """``LiveView(recorder, host, port)`` serves until :meth:`close`. ``port=0``: any free port
    (:attr:`port` says which)."""

    def __init__(self, recorder: FlightRecorder, *, host: str = DEFAULT_HOST,
                 port: int = DEFAULT_PORT, name: str = "companion") -> None:
        if not 0 <= port < 65536:
            raise ValueError(f"foxglove port must be in 0..65535, got {port}")
        self.recorder = recorder
        try:
            self._server: foxglove.WebSocketServer | None = foxglove.start_server(
                name=name, host=host, port=port, context=recorder.context)
        except RuntimeError as e:  # foxglove's own error: "Failed to bind port: ..."
            raise LiveViewError(f"live view on ws://{host}:{port}: {e}") from e
        self.host = host
        recorder.write_at_once()  # clients see each period as it happens, not in batches
        log.info("live view (Foxglove WebSocket) on ws://%s:%d", host, self.port)

    @property
    def port(self) -> int:
        assert self._server is not None, "the live view is closed"
        return int(self._server.port)

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def close(self) -> None:
        if self._server is not None:
            self._server.stop()
            self._server = None


class MockLiveView:
    """The mock autopilot's world, live: a thread polling :meth:`MockAutopilot.last_step`."""

    def __init__(self, mock: MockAutopilot, *, host: str = DEFAULT_HOST,
                 port: int = DEFAULT_PORT, rate_hz: float = 20.0,
                 options: RecorderOptions | None = None) -> None:
        self.mock = mock
        self.recorder = FlightRecorder(None, mock.profile, scenario="sitl", options=options)
        self.view = LiveView(self.recorder, host=host, port=port, name="companion sitl")
        self.period_s = 1.0 / rate_hz
        self.steps_logged = 0
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._run, name="foxglove-mock", daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        return self.view.url

    def _run(self) -> None:
        last_t = -1.0
        while not self._stop.wait(self.period_s):
            step = self.mock.last_step()
            if step is None or step.t_s <= last_t:
                continue
            last_t = step.t_s
            with self._lock:
                if self._stop.is_set():
                    return
                self.recorder.truth(step.t_s, step.truth, step.platform)
                for f in step.frames[-1:]:
                    self.recorder.frame(f.image, f.t_s, Detections(f.t_s, f.frame_id, ()), None,
                                        step.truth)
                self.steps_logged += 1

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
        with self._lock:
            self.view.close()
            self.recorder.close()
