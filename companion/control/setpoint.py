"""Setpoints towards the autopilot, and the clamp every one of them passes through.

Two kinds, as the autopilot port offers them:

- ``ACCELERATION``: the paper's interface, a commanded NED acceleration r̈ᵈ (eq. 38 or the
  DDP's control u, eq. 17) that the attitude loop (eq. 41–46) or PX4's offboard
  ``set_acceleration_ned`` turns into attitude and thrust. Gravity is not included: zero means
  "keep the current velocity".
- ``PVA``: position, velocity and acceleration from the plan, for autopilots whose own position
  loop should close the gap.

:func:`clamp_setpoint` is the last thing between a core and the autopilot. Whatever comes in
(NaN, ±inf, 1e308), what goes out is finite and within ``profile.safety``'s limits; a setpoint
with any non-finite number is replaced as a whole by a safe hold and flagged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np
from numpy.typing import NDArray

from companion.frozen import positional_builder
from companion.geometry import wrap_angle
from companion.profile import Safety

FloatArray = NDArray[np.float64]


class SetpointKind(Enum):
    ACCELERATION = "acceleration"
    PVA = "pva"


@dataclass(frozen=True)
class Setpoint:
    """One setpoint at ``t_s``. ``pos_ned_m`` and ``vel_ned_mps`` are set for PVA only."""

    t_s: float
    kind: SetpointKind
    accel_ned_mps2: FloatArray
    yaw_rad: float
    pos_ned_m: FloatArray | None = None
    vel_ned_mps: FloatArray | None = None


class ClampFlag(Enum):
    """What :func:`clamp_setpoint` had to change."""

    NON_FINITE = "non_finite"  # replaced by a hold setpoint
    HORIZONTAL_ACCEL = "horizontal_accel"
    VERTICAL_ACCEL = "vertical_accel"
    HORIZONTAL_SPEED = "horizontal_speed"
    VERTICAL_SPEED = "vertical_speed"
    ALTITUDE = "altitude"


@dataclass(frozen=True)
class ClampedSetpoint:
    setpoint: Setpoint
    flags: frozenset[ClampFlag] = field(default_factory=frozenset)

    @property
    def replaced(self) -> bool:
        return ClampFlag.NON_FINITE in self.flags


_build_setpoint = positional_builder(Setpoint)
_build_clamped = positional_builder(ClampedSetpoint)


def new_setpoint(t_s: float, kind: SetpointKind, accel_ned_mps2: FloatArray, yaw_rad: float,
                 pos_ned_m: FloatArray | None = None,
                 vel_ned_mps: FloatArray | None = None) -> Setpoint:
    """``Setpoint(...)`` without the frozen dataclass's ``__init__`` (companion.frozen)."""
    return _build_setpoint(t_s, kind, accel_ned_mps2, yaw_rad, pos_ned_m, vel_ned_mps)


def _new_clamped(sp: Setpoint, flags: frozenset[ClampFlag]) -> ClampedSetpoint:
    """``ClampedSetpoint(sp, flags)`` as :func:`new_setpoint` builds a setpoint."""
    return _build_clamped(sp, flags)


def _all_finite(*values: object) -> bool:
    for v in values:
        if v is None:
            continue
        a = np.asarray(v, dtype=np.float64)
        if a.size == 0 or not np.isfinite(a).all():
            return False
    return True


def _vec3(v: FloatArray | None) -> FloatArray | None:
    if v is None:
        return None
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"a setpoint vector must have 3 entries (NED), got shape {a.shape}")
    return a


def limit_norm(x: float, y: float, limit: float) -> tuple[float, float, bool]:
    """(x, y) scaled down to norm ≤ ``limit``; overflow-safe for finite inputs up to 1.8e308."""
    m = max(abs(x), abs(y))
    if m == 0.0:
        return 0.0, 0.0, False
    ux, uy = x / m, y / m  # |u|∞ = 1: no overflow below
    n_u = math.hypot(ux, uy)
    if m * n_u <= limit:  # python float: overflows to inf, never raises
        return x, y, False
    s = limit / n_u * (1.0 - 1e-12)
    return ux * s, uy * s, True


_F64 = np.dtype(np.float64)  # NumPy's float64 dtype (the one its float arrays share)
_F64_NUM = _F64.num  # (an unpickled array has a dtype of its own, equal, not the same)
_NO_FLAGS: frozenset[ClampFlag] = frozenset()
_TWO_PI = 2.0 * math.pi  # the double wrap_angle computes


def floats3(v: object) -> list[float]:
    """A 3-vector (NED) as three floats, or ValueError naming its shape (setpoints, the chase)."""
    if type(v) is np.ndarray and (v.dtype is _F64 or v.dtype.num == _F64_NUM) and v.shape == (3,):
        return v.tolist()  # the common case: a fresh list
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"a setpoint vector must have 3 entries (NED), got shape {a.shape}")
    return list(a.tolist())


def _finite_scalars(*values: object) -> bool:
    """``math.isfinite`` for Python and NumPy floats and ints; NumPy's check for anything else."""
    for v in values:
        if isinstance(v, (float, int)):
            if not math.isfinite(v):
                return False
        elif not _all_finite(v):
            return False
    return True


def _limit_vertical(z: float, down_max: float, up_max: float) -> tuple[float, bool]:
    """NED z within [-up_max, down_max]."""
    zc = min(max(z, -up_max), down_max)
    return zc, zc != z


def hold_setpoint(
    t_s: float, kind: SetpointKind, yaw_rad: float, hold_pos_ned_m: FloatArray | None = None
) -> Setpoint:
    """The safe hold: zero acceleration, and for PVA the given position at rest.

    A PVA hold without a finite position to hold falls back to zero acceleration.
    """
    t = t_s if math.isfinite(t_s) else 0.0
    yaw = wrap_angle(yaw_rad) if math.isfinite(yaw_rad) else 0.0
    if kind is SetpointKind.PVA and hold_pos_ned_m is not None and _all_finite(hold_pos_ned_m):
        pos = _vec3(hold_pos_ned_m)
        return Setpoint(t, SetpointKind.PVA, np.zeros(3), yaw, pos, np.zeros(3))
    return Setpoint(t, SetpointKind.ACCELERATION, np.zeros(3), yaw)


def clamp_setpoint(
    sp: Setpoint,
    safety: Safety,
    *,
    hold_pos_ned_m: FloatArray | None = None,
    hold_yaw_rad: float = 0.0,
    vehicle_vel_ned_mps: FloatArray | None = None,
    ground_down_m: float | None = None,
) -> ClampedSetpoint:
    """``sp`` made safe: finite and within ``safety``'s limits.

    - any non-finite number (time, acceleration, position, velocity, yaw) → the whole setpoint
      is replaced by :func:`hold_setpoint` (at ``hold_pos_ned_m``, ``hold_yaw_rad``);
    - horizontal acceleration norm ≤ ``max_horizontal_accel_mps2`` (direction kept), vertical
      acceleration within ±``max_vertical_accel_mps2``;
    - PVA velocity: horizontal norm ≤ ``max_horizontal_speed_mps``, climb ≤ ``max_climb_mps``,
      descent ≤ ``max_descent_mps``;
    - with ``vehicle_vel_ned_mps`` (an acceleration setpoint's speed governor): no acceleration
      component that would push a speed already at its limit further beyond it;
    - with ``ground_down_m`` (NED z of the ground), a PVA position no higher than
      ``max_altitude_m`` above it.
    """
    # on Python floats: the same IEEE operations as NumPy's on 3-vectors, without a NumPy
    # call each (this runs every period); tests/test_period_fast_paths.py checks it against
    # the NumPy original, tests/test_control_period_speed.py against session 4's float code
    kind = sp.kind
    t_s, yaw = sp.t_s, sp.yaw_rad
    accel = floats3(sp.accel_ned_mps2)
    p_in, v_in = sp.pos_ned_m, sp.vel_ned_mps
    pos = None if p_in is None else floats3(p_in)
    vel = None if v_in is None else floats3(v_in)
    ax, ay, az = accel
    pva = kind is SetpointKind.PVA
    finite = not pva or (pos is not None and vel is not None)
    if finite:
        if type(t_s) is float and type(yaw) is float:
            # one sum: finite only if every term is (a non-finite term makes it ±inf or NaN);
            # finite terms may still overflow it, then they are checked one by one
            total = t_s + yaw + ax + ay + az
            if pos is not None:
                total += pos[0] + pos[1] + pos[2]
            if vel is not None:
                total += vel[0] + vel[1] + vel[2]
            finite = math.isfinite(total) or _finite_scalars(t_s, yaw, *accel, *(pos or ()),
                                                             *(vel or ()))
        else:
            finite = _finite_scalars(t_s, yaw, *accel, *(pos or ()), *(vel or ()))
    if not finite:
        hold = hold_setpoint(t_s, kind, hold_yaw_rad, hold_pos_ned_m)
        return _new_clamped(hold, frozenset({ClampFlag.NON_FINITE}))

    flags: set[ClampFlag] | None = None
    a_h = safety.max_horizontal_accel_mps2
    # within the limit with a margin (|x| + |y| ≥ the norm, 0.1 % ≫ the rounding of
    # limit_norm's test): limit_norm would give (x, y) back; (0, 0) it gives as +0.0
    if not 0.0 < abs(ax) + abs(ay) <= 0.999 * a_h:
        ax, ay, hit = limit_norm(ax, ay, a_h)
        if hit:
            flags = {ClampFlag.HORIZONTAL_ACCEL}
    a_v = safety.max_vertical_accel_mps2
    if not -a_v <= az <= a_v:  # (within, _limit_vertical gives az itself)
        az = a_v if az > a_v else -a_v
        flags = {ClampFlag.VERTICAL_ACCEL} if flags is None else flags | {ClampFlag.VERTICAL_ACCEL}

    if vehicle_vel_ned_mps is not None:
        v_veh = _governed_velocity(vehicle_vel_ned_mps)
        # the governor acts only at a speed limit (otherwise it changes nothing)
        if v_veh is not None and (
                math.hypot(v_veh[0], v_veh[1]) >= safety.max_horizontal_speed_mps
                or v_veh[2] >= safety.max_descent_mps or v_veh[2] <= -safety.max_climb_mps):
            # after the norm limits: the governor only removes components, so they still hold
            ax, ay, az, hit_h, hit_v = _speed_governor(ax, ay, az, v_veh, safety)
            flags = set() if flags is None else flags
            if hit_h:
                flags.add(ClampFlag.HORIZONTAL_SPEED)
            if hit_v:
                flags.add(ClampFlag.VERTICAL_SPEED)

    if pva:
        assert pos is not None and vel is not None
        flags = set() if flags is None else flags
        vx, vy, hit = limit_norm(vel[0], vel[1], safety.max_horizontal_speed_mps)
        if hit:
            flags.add(ClampFlag.HORIZONTAL_SPEED)
        vz, hit = _limit_vertical(vel[2], safety.max_descent_mps, safety.max_climb_mps)
        if hit:
            flags.add(ClampFlag.VERTICAL_SPEED)
        vel = [vx, vy, vz]
        if ground_down_m is not None and math.isfinite(ground_down_m):
            ceiling_z = ground_down_m - safety.max_altitude_m
            if pos[2] < ceiling_z:
                pos = [pos[0], pos[1], ceiling_z]
                flags.add(ClampFlag.ALTITUDE)

    # (an acceleration setpoint's position and velocity, if any, pass through unclamped);
    # the yaw wrapped as wrap_angle does
    out = new_setpoint(t_s, kind, np.array([ax, ay, az]), (yaw + math.pi) % _TWO_PI - math.pi,
                       None if pos is None else np.array(pos),
                       None if vel is None else np.array(vel))
    return _new_clamped(out, _NO_FLAGS if not flags else frozenset(flags))


def _governed_velocity(v: FloatArray | None) -> list[float] | None:
    """The vehicle's velocity for the speed governor: None when not given or not finite (any
    shape: then the governor is off), ValueError when finite but not 3 entries."""
    if v is None:
        return None
    if type(v) is np.ndarray and v.dtype == np.float64 and v.shape == (3,):
        f = v.tolist()
        return list(f) if all(map(math.isfinite, f)) else None
    return floats3(v) if _all_finite(v) else None


def _speed_governor(
    ax: float, ay: float, az: float, vel: list[float], safety: Safety
) -> tuple[float, float, float, bool, bool]:
    """Remove acceleration that would increase a speed already at or beyond its limit."""
    hit_h = False
    vx, vy = vel[0], vel[1]
    speed_h = math.hypot(vx, vy)
    if speed_h >= safety.max_horizontal_speed_mps and math.isfinite(speed_h):
        ex, ey = vx / speed_h, vy / speed_h
        along = ax * ex + ay * ey
        if along > 0.0:
            ax -= along * ex
            ay -= along * ey
            hit_h = True
    vz = vel[2]
    hit_v = (vz >= safety.max_descent_mps and az > 0.0) or (
        vz <= -safety.max_climb_mps and az < 0.0
    )
    if hit_v:
        az = 0.0
    return ax, ay, az, hit_h, hit_v
