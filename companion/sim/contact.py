"""Touchdown: when the vehicle meets the platform top or the ground, and how it went.

The vehicle's bottom is ``gear_height_m`` below its centre of mass (attitude ignored). Contact
with the platform happens when the bottom reaches the platform top (down = −platform height)
while the centre of mass is over the top's footprint, a ``platform_length_m`` ×
``platform_width_m`` rectangle centred on the pad and turned by the platform's yaw. Contact
with the ground happens at down = 0 anywhere else. A vehicle whose bottom was already below
the top level when it came over the footprint has hit the platform's side.

Classification against ``profile.safety``: landed when the offset from the pad centre, the
vertical and horizontal speeds relative to the platform and the tilt are all within the
touchdown limits; otherwise the first failing check names the crash, and the reason lists
every failing check with its numbers.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.profile import Pad, Safety

FloatArray = NDArray[np.float64]


class ContactOutcome(enum.Enum):
    LANDED = "landed"
    CRASH_VERTICAL_SPEED = "crash_vertical_speed"
    CRASH_HORIZONTAL_SPEED = "crash_horizontal_speed"
    CRASH_TILT = "crash_tilt"
    CRASH_OFF_PAD = "crash_off_pad"
    CRASH_PLATFORM_SIDE = "crash_platform_side"
    CRASH_GROUND = "crash_ground"

    @property
    def landed(self) -> bool:
        return self is ContactOutcome.LANDED


@dataclass(frozen=True)
class Touchdown:
    """The first contact. Offsets are in the pad frame (x along the platform heading, y right)."""

    t_s: float
    outcome: ContactOutcome
    reason: str
    on_platform: bool
    offset_pad_m: FloatArray
    vertical_speed_mps: float  # relative to the surface, positive downwards
    horizontal_speed_mps: float  # relative to the surface
    tilt_deg: float

    @property
    def offset_m(self) -> float:
        return float(math.hypot(self.offset_pad_m[0], self.offset_pad_m[1]))


class ContactModel:
    """Decides whether a vehicle state is a contact, and classifies it."""

    def __init__(self, pad: Pad, safety: Safety, gear_height_m: float) -> None:
        if not (math.isfinite(gear_height_m) and gear_height_m >= 0.0):
            raise ValueError(f"gear_height_m must be ≥ 0, got {gear_height_m}")
        self.pad = pad
        self.safety = safety
        self.gear_height_m = gear_height_m
        self.top_down_m = -pad.platform_height_m

    @staticmethod
    def pad_frame_offset(
        pos_ned_m: FloatArray, platform_pos_ned_m: FloatArray, platform_yaw_rad: float
    ) -> FloatArray:
        """Horizontal offset of a point from the pad centre in the pad frame (x ahead, y right)."""
        dn = float(pos_ned_m[0] - platform_pos_ned_m[0])
        de = float(pos_ned_m[1] - platform_pos_ned_m[1])
        c, s = math.cos(platform_yaw_rad), math.sin(platform_yaw_rad)
        return np.array([c * dn + s * de, -s * dn + c * de])

    def over_footprint(self, offset_pad_m: FloatArray) -> bool:
        """Whether a pad-frame offset lies over the platform top."""
        return bool(abs(offset_pad_m[0]) <= 0.5 * self.pad.platform_length_m
                    and abs(offset_pad_m[1]) <= 0.5 * self.pad.platform_width_m)

    def check(
        self,
        t_s: float,
        pos_ned_m: FloatArray,
        vel_ned_mps: FloatArray,
        tilt_rad: float,
        platform_pos_ned_m: FloatArray,
        platform_vel_ned_mps: FloatArray,
        platform_yaw_rad: float,
        previous_bottom_down_m: float,
    ) -> Touchdown | None:
        """The touchdown at this state, or None when the vehicle touches nothing."""
        bottom = float(pos_ned_m[2]) + self.gear_height_m
        offset = self.pad_frame_offset(pos_ned_m, platform_pos_ned_m, platform_yaw_rad)
        if bottom >= self.top_down_m and self.over_footprint(offset):
            rel = np.asarray(vel_ned_mps, dtype=np.float64) - platform_vel_ned_mps
            side = previous_bottom_down_m > self.top_down_m + 1e-9
            return self._classify(t_s, offset, rel, tilt_rad, on_platform=True, side=side)
        if bottom >= 0.0:
            rel = np.asarray(vel_ned_mps, dtype=np.float64)
            return self._classify(t_s, offset, rel, tilt_rad, on_platform=False, side=False)
        return None

    def _classify(
        self,
        t_s: float,
        offset: FloatArray,
        rel_vel: FloatArray,
        tilt_rad: float,
        *,
        on_platform: bool,
        side: bool,
    ) -> Touchdown:
        sf = self.safety
        v_down = float(rel_vel[2])
        v_horiz = float(math.hypot(rel_vel[0], rel_vel[1]))
        tilt_deg = math.degrees(tilt_rad)
        off = float(math.hypot(offset[0], offset[1]))
        failures: list[tuple[ContactOutcome, str]] = []
        if side:
            failures.append((ContactOutcome.CRASH_PLATFORM_SIDE, "hit the platform's side"))
        if not on_platform:
            failures.append((ContactOutcome.CRASH_GROUND, "touched the ground off the platform"))
        if v_down > sf.touchdown_max_vertical_speed_mps:
            failures.append((ContactOutcome.CRASH_VERTICAL_SPEED,
                             f"vertical speed {v_down:.3f} m/s > "
                             f"{sf.touchdown_max_vertical_speed_mps} m/s"))
        if v_horiz > sf.touchdown_max_relative_speed_mps:
            failures.append((ContactOutcome.CRASH_HORIZONTAL_SPEED,
                             f"horizontal speed relative to the platform {v_horiz:.3f} m/s > "
                             f"{sf.touchdown_max_relative_speed_mps} m/s"))
        if tilt_deg > sf.touchdown_max_tilt_deg:
            failures.append((ContactOutcome.CRASH_TILT,
                             f"tilt {tilt_deg:.1f}° > {sf.touchdown_max_tilt_deg}°"))
        if on_platform and off > sf.touchdown_max_offset_m:
            failures.append((ContactOutcome.CRASH_OFF_PAD,
                             f"{off:.3f} m from the pad centre > {sf.touchdown_max_offset_m} m"))
        if failures:
            outcome, reason = failures[0][0], "; ".join(r for _, r in failures)
        else:
            outcome = ContactOutcome.LANDED
            reason = (f"landed {off:.3f} m from the pad centre at {v_down:.2f} m/s down, "
                      f"{v_horiz:.2f} m/s across, tilt {tilt_deg:.1f}°")
        return Touchdown(
            t_s=t_s,
            outcome=outcome,
            reason=reason,
            on_platform=on_platform,
            offset_pad_m=offset,
            vertical_speed_mps=v_down,
            horizontal_speed_mps=v_horiz,
            tilt_deg=tilt_deg,
        )
