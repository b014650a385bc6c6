"""The hard bound on the descent near the platform, applied outside the optimiser.

The DDP keeps to the paper's exterior penalty method (eq. 33–34): its ``max_descent`` term
w·max(0, σ(h)(v_D − v_d))² is soft, and against the terminal cost (eq. 19–20: the pad's
position at t_f, one horizon ahead) the plans descend faster than v_d near the platform
(touchdowns at 0.9–1.01 m/s with v_d = 0.6 in the fast sweep). A soft penalty cannot
guarantee the touchdown limit, so every approach and final setpoint passes this guard.

The envelope: at height h above the platform top (the vehicle's centre of mass, so the gear's
height is extra margin) a vertical speed relative to the platform of at most

    v_allow(h) = √(v_td² + 2·b·h)

can still be braked to v_td = ``touchdown_speed_fraction`` × the profile's touchdown limit by
the deceleration b (``braking_mps2``) before contact. The downward acceleration of a setpoint is
limited to

    a_D ≤ k·(v_allow − v) − b·max(0, v)/v_allow

(k = ``gain_per_s``): on the envelope (v = v_allow) that is the deceleration which keeps the
vehicle on it, dv/dt = (dv_allow/dh)·(dh/dt) = −b·v/v_allow; above it, more. Far above the
platform the bound is far above any setpoint and changes nothing. PVA setpoints get their
vertical velocity limited to v_allow and their position to where that velocity leads in 1/k.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.control.setpoint import Setpoint, SetpointKind, new_setpoint
from companion.frozen import positional_builder
from companion.profile import DescentGuard, Safety

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class GuardResult:
    """The setpoint after the guard; ``limited`` when it changed anything."""

    setpoint: Setpoint
    limited: bool
    allowed_descent_mps: float  # v_allow at the vehicle's height, relative to the platform


class TouchdownGuard:
    """Stateless: ``apply(setpoint, vehicle position/velocity, platform top)``."""

    def __init__(self, cfg: DescentGuard, safety: Safety) -> None:
        # braking_mps2 <= safety.max_vertical_accel_mps2: checked when the profile is loaded
        self.touchdown_speed_mps = cfg.touchdown_speed_fraction * safety.touchdown_max_vertical_speed_mps
        self.braking_mps2 = cfg.braking_mps2
        self.gain_per_s = cfg.gain_per_s
        self._a_v = safety.max_vertical_accel_mps2

    def allowed_descent_mps(self, height_m: float) -> float:
        """v_allow(h) = √(v_td² + 2·b·h); h below the top counts as 0."""
        h = max(0.0, height_m) if math.isfinite(height_m) else 0.0
        return math.sqrt(self.touchdown_speed_mps ** 2 + 2.0 * self.braking_mps2 * h)

    def max_down_accel_mps2(self, height_m: float, descent_mps: float) -> float:
        """The largest downward (NED +z) acceleration allowed at this height and relative descent."""
        v_allow = self.allowed_descent_mps(height_m)
        return (self.gain_per_s * (v_allow - descent_mps)
                - self.braking_mps2 * max(0.0, descent_mps) / v_allow)

    def apply(self, sp: Setpoint, vehicle_pos_ned_m: FloatArray, vehicle_vel_ned_mps: FloatArray,
              platform_top_down_m: float, platform_vel_down_mps: float = 0.0) -> GuardResult:
        """``sp`` with its descent limited; unchanged (and not limited) when any input is not
        finite (the setpoint clamp has already made ``sp`` finite)."""
        # on floats: the same operations as on the arrays (tests/test_control_period_speed.py
        # keeps the array version as the reference)
        p0, p1, p2 = _floats3(vehicle_pos_ned_m)
        u0, u1, u2 = _floats3(vehicle_vel_ned_mps)
        top, top_vel = platform_top_down_m, platform_vel_down_mps
        # one sum: finite only if every term is (finite terms that overflow it: one by one)
        if not (math.isfinite(p0 + p1 + p2 + u0 + u1 + u2 + top + top_vel)
                or all(map(math.isfinite, (p0, p1, p2, u0, u1, u2, top, top_vel)))):
            return _result(sp, False, math.nan)
        height_m = top - p2
        descent = u2 - top_vel
        v_allow = self.allowed_descent_mps(height_m)
        # max_down_accel_mps2(height_m, descent), with this v_allow
        a_max = max(self.gain_per_s * (v_allow - descent)
                    - self.braking_mps2 * max(0.0, descent) / v_allow, -self._a_v)
        a_in = sp.accel_ned_mps2
        if (type(a_in) is np.ndarray and (a_in.dtype is _F64 or a_in.dtype.num == _F64_NUM)
                and a_in.shape == (3,)):
            a0, a1, a2 = a_in.tolist()
            limited = a2 > a_max
            accel = np.array([a0, a1, a_max]) if limited else a_in
        else:
            accel = np.asarray(a_in, dtype=np.float64).copy()
            limited = bool(accel[2] > a_max)
            if limited:
                accel[2] = a_max
        new_pos, new_vel = sp.pos_ned_m, sp.vel_ned_mps
        if sp.kind is SetpointKind.PVA and new_pos is not None and new_vel is not None:
            v_max = top_vel + v_allow
            if float(new_vel[2]) > v_max:
                new_vel = np.array([new_vel[0], new_vel[1], v_max])
                limited = True
            z_max = p2 + v_max / self.gain_per_s
            if float(new_pos[2]) > z_max:
                new_pos = np.array([new_pos[0], new_pos[1], z_max])
                limited = True
        if not limited:
            return _result(sp, False, v_allow)
        if accel is a_in:  # (limited by the PVA part only: the acceleration as a fresh array)
            accel = np.array(a_in.tolist())
        return _result(new_setpoint(sp.t_s, sp.kind, accel, sp.yaw_rad, new_pos, new_vel),
                       True, v_allow)


_F64 = np.dtype(np.float64)
_F64_NUM = _F64.num  # (an unpickled array has a dtype of its own, equal, not the same)
_build_result = positional_builder(GuardResult)


def _floats3(v: FloatArray) -> list[float]:
    """``np.asarray(v, dtype=np.float64).reshape(3)`` as three floats (its errors for others)."""
    if type(v) is np.ndarray and (v.dtype is _F64 or v.dtype.num == _F64_NUM) and v.shape == (3,):
        return v.tolist()
    return np.asarray(v, dtype=np.float64).reshape(3).tolist()


def _result(sp: Setpoint, limited: bool, allowed_descent_mps: float) -> GuardResult:
    """``GuardResult(...)`` without the frozen dataclass's ``__init__``."""
    return _build_result(sp, limited, allowed_descent_mps)
