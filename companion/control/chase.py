"""The hover chase: a PID on position with the target's velocity as feed-forward (eq. 38–40).

    r̈ᵈ = k_p (ᵗr − ᵇr) + k_d (ᵗṙ − ᵇṙ) + k_i ∫ (ᵗr − ᵇr)              (38)

plus, optionally, the station's acceleration ᵗr̈ as feed-forward (not in the paper: without it a
turning or accelerating pad is followed with a steady error of ᵗr̈ / k_p). The chase's gentle
limit (``control.chase_max_accel_mps2``) applies to the PID; the feed-forward comes on top,
within the airframe's ``safety.max_horizontal_accel_mps2``.

The paper chases the pad itself; we chase a *station* beside it: the pad's position plus
``profile.control.chase_offset_m`` turned into the pad's heading frame (x ahead, y right, z down;
negative z is above the pad). The station moves with the pad's velocity
ᵗṙ = [V cos ψ, V sin ψ, 0] (eq. 40), which enters through the derivative term as feed-forward.
With a fixed station and zero velocity the same loop holds a position (takeoff, hover, abort).

Gains are per NED axis (north, east, down). Command limits come from ``profile.safety``: the
horizontal norm and the vertical component are limited separately (direction kept). Anti-windup:
the integral is clamped to ±``chase_integral_limit_m_s`` per axis, and it does not integrate
while the output saturates (horizontal and vertical judged separately).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.control.setpoint import floats3, limit_norm
from companion.frozen import positional_builder
from companion.geometry import rot_z
from companion.profile import ControlGains, Safety

FloatArray = NDArray[np.float64]


def pad_station(
    pad_pos_ned_m: FloatArray, pad_heading_rad: float, offset_m: tuple[float, float, float]
) -> FloatArray:
    """The chase station: the pad plus the offset given in the pad's heading frame (eq. 39)."""
    return np.asarray(pad_pos_ned_m, dtype=np.float64) + rot_z(pad_heading_rad) @ np.asarray(
        offset_m, dtype=np.float64
    )


def pad_velocity(speed_mps: float, heading_rad: float) -> FloatArray:
    """ᵗṙ = [V cos ψ, V sin ψ, 0] (eq. 40)."""
    return np.array([speed_mps * math.cos(heading_rad), speed_mps * math.sin(heading_rad), 0.0])


@dataclass(frozen=True)
class ChaseInputs:
    """Where to be (how fast it moves, and optionally how it accelerates), and where the vehicle
    is. The station's acceleration is added to the PID's output as feed-forward."""

    station_pos_ned_m: FloatArray
    station_vel_ned_mps: FloatArray
    vehicle_pos_ned_m: FloatArray
    vehicle_vel_ned_mps: FloatArray
    station_accel_ned_mps2: FloatArray | None = None  # feed-forward (None: zero)


@dataclass(frozen=True)
class ChaseOutput:
    """``accel_ned_mps2`` is within the safety limits and finite; ``valid`` is False when the
    inputs were not finite (the command is then zero and the integral untouched)."""

    t_s: float
    accel_ned_mps2: FloatArray
    error_ned_m: FloatArray
    integral_ned_m_s: FloatArray
    saturated_horizontal: bool
    saturated_vertical: bool
    valid: bool


class HoverChase:
    """The PID of eq. 38 with explicit time: ``step(inputs, t_s)``; ``reset()`` on a new station."""

    def __init__(self, control: ControlGains, safety: Safety, *, brake: bool = False) -> None:
        """``brake``: the full safety limit on horizontal acceleration (an abort brakes as hard
        as allowed); otherwise the chase's own, gentler limit."""
        self._i_limit = control.chase_integral_limit_m_s
        # the chase keeps the tilt small so that the pad stays in the fixed camera's view
        self._a_h = safety.max_horizontal_accel_mps2 if brake else min(
            safety.max_horizontal_accel_mps2, control.chase_max_accel_mps2)
        self._a_v = safety.max_vertical_accel_mps2
        self._a_h_max = safety.max_horizontal_accel_mps2
        # the gains as floats for the per-period arithmetic
        self._kp = [float(k) for k in control.chase_kp]
        self._kd = [float(k) for k in control.chase_kd]
        self._ki = [float(k) for k in control.chase_ki]
        self._integral = [0.0, 0.0, 0.0]
        self._last_t_s: float | None = None

    @property
    def integral_ned_m_s(self) -> FloatArray:
        return np.array(self._integral)

    def reset(self) -> None:
        self._integral = [0.0, 0.0, 0.0]
        self._last_t_s = None

    def step(self, inputs: ChaseInputs, t_s: float) -> ChaseOutput:
        if not math.isfinite(t_s):
            raise ValueError(f"chase step: t_s = {t_s} is not finite")
        if self._last_t_s is not None and t_s < self._last_t_s:
            raise ValueError(f"chase step: t_s = {t_s} is before the last step {self._last_t_s}")
        dt = 0.0 if self._last_t_s is None else t_s - self._last_t_s
        self._last_t_s = t_s

        # on Python floats, axis by axis: the same IEEE operations as the NumPy version on
        # 3-vectors (an overflow gives ±inf, inf − inf NaN, silently, as under np.errstate),
        # without a NumPy call each; tests/test_period_fast_paths.py checks the two agree,
        # tests/test_control_period_speed.py this unrolled form against session 4's loops
        ff_in = inputs.station_accel_ned_mps2
        s0, s1, s2 = floats3(inputs.station_pos_ned_m)
        w0, w1, w2 = floats3(inputs.station_vel_ned_mps)
        p0, p1, p2 = floats3(inputs.vehicle_pos_ned_m)
        v0, v1, v2 = floats3(inputs.vehicle_vel_ned_mps)
        f0, f1, f2 = (0.0, 0.0, 0.0) if ff_in is None else floats3(ff_in)
        # one sum: finite only if every term is; finite terms that overflow it are checked
        # one by one
        if not (math.isfinite(s0 + s1 + s2 + w0 + w1 + w2 + p0 + p1 + p2 + v0 + v1 + v2
                              + f0 + f1 + f2)
                or all(map(math.isfinite, (s0, s1, s2, w0, w1, w2, p0, p1, p2, v0, v1, v2,
                                           f0, f1, f2)))):
            zero = np.zeros(3)
            return _output(t_s, zero, zero, self.integral_ned_m_s, False, False, False)
        kp, kd, ki, lim, integral = self._kp, self._kd, self._ki, self._i_limit, self._integral

        e0, e1, e2 = s0 - p0, s1 - p1, s2 - p2  # ᵗr − ᵇr
        # ᵗṙ − ᵇṙ: the target velocity as feed-forward (eq. 40)
        d0, d1, d2 = w0 - v0, w1 - v1, w2 - v2
        # np.clip's NaN passes through min/max as well (max(nan, x) is nan)
        c0 = min(max(integral[0] + e0 * dt, -lim), lim)
        c1 = min(max(integral[1] + e1 * dt, -lim), lim)
        c2 = min(max(integral[2] + e2 * dt, -lim), lim)
        pd0 = kp[0] * e0 + kd[0] * d0
        pd1 = kp[1] * e1 + kd[1] * d1
        pd2 = kp[2] * e2 + kd[2] * d2
        k0, k1, k2 = ki
        # eq. 38
        sat_h = not math.hypot(pd0 + k0 * c0, pd1 + k1 * c1) <= self._a_h
        sat_v = not abs(pd2 + k2 * c2) <= self._a_v
        # anti-windup: integrate only where the output does not saturate
        if not sat_h and math.isfinite(c0) and math.isfinite(c1):
            integral[0], integral[1] = c0, c1
        if not sat_v and math.isfinite(c2):
            integral[2] = c2
        # an overflowed axis saturates towards its sign (inf − inf: that axis commands nothing)
        u0 = pd0 + k0 * integral[0]
        u1 = pd1 + k1 * integral[1]
        u2 = pd2 + k2 * integral[2]
        if not math.isfinite(u0 + u1 + u2):
            u0, u1, u2 = _saturated(u0), _saturated(u1), _saturated(u2)
        ax, ay, _ = limit_norm(u0, u1, self._a_h)
        az = min(max(u2, -self._a_v), self._a_v)
        if f0 or f1 or f2:
            # the station's own acceleration on top of the (gently limited) PID: a steady turn
            # is flown as the station turns; only the whole airframe limit applies to the sum
            ax, ay, _ = limit_norm(ax + f0, ay + f1, self._a_h_max)
            az = min(max(az + f2, -self._a_v), self._a_v)
        return _output(t_s, np.array([ax, ay, az]), np.array([e0, e1, e2]),
                       np.array(integral), sat_h, sat_v, True)


_build_output = positional_builder(ChaseOutput)


def _output(t_s: float, accel: FloatArray, error: FloatArray, integral: FloatArray,
            sat_h: bool, sat_v: bool, valid: bool) -> ChaseOutput:
    """``ChaseOutput(...)`` without the frozen dataclass's ``__init__``."""
    return _build_output(t_s, accel, error, integral, sat_h, sat_v, valid)


def _saturated(x: float) -> float:
    """np.nan_to_num(x, nan=0.0, posinf=1e300, neginf=-1e300) of one float."""
    if math.isfinite(x):
        return x
    if math.isnan(x):
        return 0.0
    return 1e300 if x > 0.0 else -1e300
