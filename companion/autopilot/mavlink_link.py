"""pymavlink connections speaking MAVLink 2 (the mock autopilot and the ArduPilot adapter).

pymavlink chooses its wire protocol from the ``MAVLINK20`` environment variable when a
connection picks its dialect; without it, it speaks MAVLink 1 and drops MAVLink 2 extension
fields (COMMAND_ACK's target, for one). Setting the variable is pymavlink's documented way.
"""

from __future__ import annotations

import os
from typing import Any


def mavlink2_connection(url: str, *, source_system: int, source_component: int) -> Any:
    """``mavutil.mavlink_connection(url)`` with MAVLink 2 and the common dialect.

    ``url`` is pymavlink's (``udpin:0.0.0.0:14550``, ``udpout:127.0.0.1:14540``) or MAVSDK's
    (``udpin://0.0.0.0:14550``) form.
    """
    os.environ["MAVLINK20"] = "1"
    from pymavlink import mavutil

    return mavutil.mavlink_connection(
        pymavlink_url(url), source_system=source_system, source_component=source_component,
        dialect="common", autoreconnect=False,
    )


def pymavlink_url(url: str) -> str:
    """MAVSDK's ``udpin://host:port`` → pymavlink's ``udpin:host:port``; others unchanged."""
    for scheme in ("udpin", "udpout", "udp", "tcp", "tcpin", "serial"):
        prefix = f"{scheme}://"
        if url.startswith(prefix):
            return f"{scheme}:{url[len(prefix):]}"
    return url
