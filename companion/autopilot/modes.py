"""MAVLink mode numbers of PX4 and ArduPilot Copter (../shared/AUTOPILOTS.md), both ways.

PX4: HEARTBEAT ``custom_mode = sub << 24 | main << 16``; ``MAV_CMD_DO_SET_MODE`` param1 = 1
(custom), param2 = main, param3 = sub. ArduPilot: ``custom_mode`` is the mode number;
``DO_SET_MODE`` param1 = 1, param2 = number.
"""

from __future__ import annotations

from dataclasses import dataclass

from companion.autopilot.port import FlightMode

# PX4 main modes
PX4_MANUAL, PX4_ALTCTL, PX4_POSCTL, PX4_AUTO, PX4_OFFBOARD, PX4_STABILIZED = 1, 2, 3, 4, 6, 7
# PX4 AUTO sub modes
PX4_AUTO_TAKEOFF, PX4_AUTO_LOITER, PX4_AUTO_MISSION, PX4_AUTO_RTL, PX4_AUTO_LAND = 2, 3, 4, 5, 6
PX4_AUTO_READY, PX4_AUTO_PRECLAND = 1, 9

# ArduPilot Copter modes
AP_STABILIZE, AP_ALT_HOLD, AP_AUTO, AP_GUIDED, AP_LOITER, AP_RTL, AP_LAND = 0, 2, 3, 4, 5, 6, 9
AP_POSHOLD, AP_BRAKE = 16, 17


@dataclass(frozen=True)
class Px4Mode:
    main: int
    sub: int = 0

    @property
    def custom_mode(self) -> int:
        return (self.sub << 24) | (self.main << 16)

    @staticmethod
    def from_custom_mode(custom_mode: int) -> Px4Mode:
        return Px4Mode((custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF)


PX4_MODES: dict[FlightMode, Px4Mode] = {
    FlightMode.MANUAL: Px4Mode(PX4_MANUAL),
    FlightMode.ALTITUDE: Px4Mode(PX4_ALTCTL),
    FlightMode.POSITION: Px4Mode(PX4_POSCTL),
    FlightMode.STABILIZED: Px4Mode(PX4_STABILIZED),
    FlightMode.OFFBOARD: Px4Mode(PX4_OFFBOARD),
    FlightMode.TAKEOFF: Px4Mode(PX4_AUTO, PX4_AUTO_TAKEOFF),
    FlightMode.HOLD: Px4Mode(PX4_AUTO, PX4_AUTO_LOITER),
    FlightMode.MISSION: Px4Mode(PX4_AUTO, PX4_AUTO_MISSION),
    FlightMode.RETURN: Px4Mode(PX4_AUTO, PX4_AUTO_RTL),
    FlightMode.LAND: Px4Mode(PX4_AUTO, PX4_AUTO_LAND),
}

AP_MODES: dict[FlightMode, int] = {
    FlightMode.STABILIZED: AP_STABILIZE,
    FlightMode.ALTITUDE: AP_ALT_HOLD,
    FlightMode.MISSION: AP_AUTO,
    FlightMode.OFFBOARD: AP_GUIDED,
    FlightMode.HOLD: AP_LOITER,
    FlightMode.RETURN: AP_RTL,
    FlightMode.LAND: AP_LAND,
    FlightMode.POSITION: AP_POSHOLD,
    FlightMode.BRAKE: AP_BRAKE,
}


def px4_flight_mode(custom_mode: int) -> FlightMode:
    m = Px4Mode.from_custom_mode(custom_mode)
    if m.main == PX4_AUTO and m.sub == PX4_AUTO_PRECLAND:
        return FlightMode.LAND
    for mode, px4 in PX4_MODES.items():
        if px4 == m or (px4.main == m.main and px4.main != PX4_AUTO):
            return mode
    return FlightMode.UNKNOWN


def ardupilot_flight_mode(custom_mode: int) -> FlightMode:
    for mode, number in AP_MODES.items():
        if number == custom_mode:
            return mode
    return FlightMode.UNKNOWN
