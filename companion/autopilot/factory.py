"""The adapter for a profile's ``autopilot.kind`` (the service's one entry point)."""

from __future__ import annotations

from companion.autopilot.port import AutopilotPort
from companion.profile import AutopilotLink


def make_autopilot(link: AutopilotLink) -> AutopilotPort:
    """``px4`` → :class:`~companion.autopilot.mavsdk_px4.MavsdkPx4`; ``ardupilot`` →
    :class:`~companion.autopilot.pymavlink_ardupilot.PymavlinkArduPilot`; ``custom`` → the raw
    PX4 link :class:`~companion.autopilot.custom_airframe.PymavlinkPx4` (wrap it in a
    :class:`~companion.autopilot.custom_airframe.CustomAirframe` to fly rotor commands)."""
    if link.kind == "px4":
        from companion.autopilot.mavsdk_px4 import MavsdkPx4

        return MavsdkPx4(link)
    if link.kind == "ardupilot":
        from companion.autopilot.pymavlink_ardupilot import PymavlinkArduPilot

        return PymavlinkArduPilot(link)
    from companion.autopilot.custom_airframe import PymavlinkPx4

    return PymavlinkPx4(link)
