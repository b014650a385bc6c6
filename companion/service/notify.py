"""systemd's notify protocol: ``KEY=VALUE`` lines in one datagram to ``$NOTIFY_SOCKET``.

``READY=1`` once the service is up (``Type=notify``), ``WATCHDOG=1`` at least every half
``WatchdogSec`` (:func:`watchdog_period_s` reads ``$WATCHDOG_USEC``), ``STATUS=...`` for
``systemctl status``, ``STOPPING=1`` on the way out. ``$NOTIFY_SOCKET`` is a filesystem path or,
starting with ``@``, a Linux abstract socket. Without it (not under systemd) every call does
nothing. Sending never blocks and never raises: a lost datagram is logged once.
"""

from __future__ import annotations

import asyncio
import logging
import os
import socket
import time
from collections.abc import Awaitable, Callable, Mapping

log = logging.getLogger(__name__)

MAX_STATUS_CHARS = 200


def _address(notify_socket: str) -> str | bytes:
    if notify_socket.startswith("@"):
        return b"\0" + notify_socket[1:].encode()  # abstract namespace
    return notify_socket


def watchdog_period_s(environ: Mapping[str, str] | None = None, pid: int | None = None
                      ) -> float | None:
    """The watchdog period systemd expects (``$WATCHDOG_USEC``), or None when there is none or
    it is meant for another process (``$WATCHDOG_PID``). Ping at half of it."""
    env = os.environ if environ is None else environ
    usec = env.get("WATCHDOG_USEC", "")
    if not usec:
        return None
    owner = env.get("WATCHDOG_PID", "")
    if owner and owner.strip() != str(os.getpid() if pid is None else pid):
        return None
    try:
        value = int(usec)
    except ValueError:
        log.warning("ignoring WATCHDOG_USEC=%r: not an integer", usec)
        return None
    return value / 1e6 if value > 0 else None


class Notifier:
    """``Notifier.from_environ()``; ``enabled`` is False (and every call a no-op) off systemd."""

    def __init__(self, notify_socket: str | None) -> None:
        self.notify_socket = notify_socket or None
        self._sock: socket.socket | None = None
        self._warned = False
        self.sent = 0
        self.lost = 0
        if self.notify_socket is not None:
            if not (self.notify_socket.startswith(("@", "/"))):
                log.warning("ignoring NOTIFY_SOCKET=%r: not a path or an abstract socket",
                            self.notify_socket)
                self.notify_socket = None
                return
            self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM | socket.SOCK_CLOEXEC)
            self._sock.setblocking(False)

    @classmethod
    def from_environ(cls, environ: Mapping[str, str] | None = None) -> Notifier:
        env = os.environ if environ is None else environ
        return cls(env.get("NOTIFY_SOCKET"))

    @property
    def enabled(self) -> bool:
        return self._sock is not None

    def send(self, *lines: str) -> bool:
        """Send ``KEY=VALUE`` lines in one datagram; True if it went out."""
        if self._sock is None or self.notify_socket is None:
            return False
        try:
            self._sock.sendto("\n".join(lines).encode("utf-8"), _address(self.notify_socket))
        except OSError as e:  # full queue (BlockingIOError), manager gone, ...
            self.lost += 1
            if not self._warned:
                log.warning("notify: cannot send to %s: %s", self.notify_socket, e)
                self._warned = True
            return False
        self.sent += 1
        return True

    def ready(self, status: str | None = None) -> bool:
        return self.send("READY=1", *([f"STATUS={_one_line(status)}"] if status else []))

    def watchdog(self) -> bool:
        return self.send("WATCHDOG=1")

    def status(self, text: str) -> bool:
        return self.send(f"STATUS={_one_line(text)}")

    def stopping(self, status: str | None = None) -> bool:
        return self.send("STOPPING=1", *([f"STATUS={_one_line(status)}"] if status else []))

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None


class WatchdogPinger:
    """``await pinger.run(alive)``: ``WATCHDOG=1`` every half watchdog period while ``alive()``
    says the control loop is healthy (e.g. its last step is recent). When it is not, no ping
    goes out and systemd kills and restarts the service at the end of the period: the event
    loop being alive is not enough. Without a watchdog period it returns at once."""

    def __init__(self, notifier: Notifier, period_s: float | None, *,
                 clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], Awaitable[object]] = asyncio.sleep) -> None:
        self.notifier = notifier
        self.interval_s = None if period_s is None else period_s / 2.0
        self._clock = clock
        self._sleep = sleep
        self.pings = 0
        self.withheld = 0

    async def run(self, alive: Callable[[], bool]) -> None:
        if self.interval_s is None or not self.notifier.enabled:
            return
        next_s = self._clock()
        while True:
            if alive():
                self.notifier.watchdog()
                self.pings += 1
            else:
                self.withheld += 1
                if self.withheld == 1 or self.withheld % 10 == 0:
                    log.error("watchdog: the control loop is not healthy; not pinging systemd")
            next_s += self.interval_s  # a deadline schedule: pings do not drift late
            await self._sleep(max(0.0, next_s - self._clock()))


def _one_line(text: str) -> str:
    """STATUS is one line: a newline would start another assignment."""
    return " ".join(text.split())[:MAX_STATUS_CHARS]
