"""The hover chase (eq. 38–40) and the setpoint clamp: limits, anti-windup, finiteness."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from companion.control.chase import ChaseInputs, HoverChase, pad_station, pad_velocity
from companion.control.setpoint import (
    ClampFlag,
    Setpoint,
    SetpointKind,
    clamp_setpoint,
    limit_norm,
)
from companion.profile import load_named_profile

PROFILE = load_named_profile("paper")
SAFETY = PROFILE.safety
TOL = 1e-9


def _inputs(station, station_vel, pos, vel) -> ChaseInputs:
    return ChaseInputs(*(np.asarray(v, dtype=float) for v in (station, station_vel, pos, vel)))


# --- chase --------------------------------------------------------------------------------


def test_station_is_offset_in_the_pads_heading_frame() -> None:
    pad = np.array([10.0, 5.0, -0.1])
    # heading east (ψ = 90°): "1 m behind" is 1 m west, "1.5 m up" is z − 1.5
    s = pad_station(pad, math.pi / 2, (-1.0, 0.0, -1.5))
    assert s == pytest.approx([10.0, 4.0, -1.6], abs=1e-12)
    s = pad_station(pad, 0.0, (0.0, 0.5, 0.0))  # 0.5 m to the right of a north-going pad
    assert s == pytest.approx([10.0, 5.5, -0.1], abs=1e-12)
    assert pad_velocity(2.0, math.pi / 2) == pytest.approx([0.0, 2.0, 0.0], abs=1e-12)


def test_pid_terms_match_eq38() -> None:
    chase = HoverChase(PROFILE.control, SAFETY)
    kp, kd, ki = (np.array(g) for g in (PROFILE.control.chase_kp, PROFILE.control.chase_kd,
                                       PROFILE.control.chase_ki))
    e = np.array([0.2, -0.1, 0.05])
    ev = np.array([0.1, 0.05, 0.0])
    out0 = chase.step(_inputs(e, ev, np.zeros(3), np.zeros(3)), 0.0)  # first step: dt = 0
    assert out0.accel_ned_mps2 == pytest.approx(kp * e + kd * ev, abs=1e-12)
    out1 = chase.step(_inputs(e, ev, np.zeros(3), np.zeros(3)), 0.01)
    assert out1.integral_ned_m_s == pytest.approx(e * 0.01, abs=1e-12)
    assert out1.accel_ned_mps2 == pytest.approx(kp * e + kd * ev + ki * e * 0.01, abs=1e-12)


def _chase_a_moving_pad(feed_forward: bool, seconds: float = 10.0) -> float:
    """Double integrator chasing a pad at 2 m/s; the station error at the end, m."""
    chase = HoverChase(PROFILE.control, SAFETY)
    dt, pos, vel = 0.01, np.array([-3.0, 1.0, -2.0]), np.zeros(3)
    pad_vel = pad_velocity(2.0, 0.3)
    for k in range(round(seconds / dt) + 1):
        t = k * dt
        pad = np.array([0.0, 0.0, -0.1]) + pad_vel * t
        station = pad_station(pad, 0.3, PROFILE.control.chase_offset_m)
        ff = pad_vel if feed_forward else np.zeros(3)
        a = chase.step(_inputs(station, ff, pos, vel), t).accel_ned_mps2
        vel = vel + a * dt
        pos = pos + vel * dt
    return float(np.linalg.norm(station - pos))


def test_feed_forward_of_the_target_velocity_removes_the_lag() -> None:
    """Without eq. 40's feed-forward a PD lags by about k_d·V/k_p (2.7 m here)."""
    kd, kp = PROFILE.control.chase_kd[0], PROFILE.control.chase_kp[0]
    assert _chase_a_moving_pad(True) < 0.2
    assert _chase_a_moving_pad(False) > 0.8 * kd * 2.0 / kp


def test_output_limited_and_no_windup_while_saturated() -> None:
    chase = HoverChase(PROFILE.control, SAFETY)
    far = _inputs([100.0, 100.0, -50.0], np.zeros(3), np.zeros(3), np.zeros(3))
    for k in range(500):
        out = chase.step(far, k * 0.01)
        a = out.accel_ned_mps2
        assert math.hypot(a[0], a[1]) <= SAFETY.max_horizontal_accel_mps2 + TOL
        assert abs(a[2]) <= SAFETY.max_vertical_accel_mps2 + TOL
        assert out.saturated_horizontal and out.saturated_vertical
    assert out.integral_ned_m_s == pytest.approx(np.zeros(3))  # nothing integrated


def test_integral_is_clamped() -> None:
    chase = HoverChase(PROFILE.control, SAFETY)
    limit = PROFILE.control.chase_integral_limit_m_s
    small = _inputs([0.5, -0.5, 0.3], np.zeros(3), np.zeros(3), [1.0, -1.0, 0.5])  # not saturated
    for k in range(2000):
        out = chase.step(small, k * 0.01)
        assert not out.saturated_horizontal
    assert np.abs(out.integral_ned_m_s) == pytest.approx([limit] * 3)


def test_chase_refuses_time_going_back_and_survives_nan() -> None:
    chase = HoverChase(PROFILE.control, SAFETY)
    chase.step(_inputs(np.ones(3), np.zeros(3), np.zeros(3), np.zeros(3)), 1.0)
    with pytest.raises(ValueError, match="before the last step"):
        chase.step(_inputs(np.ones(3), np.zeros(3), np.zeros(3), np.zeros(3)), 0.5)
    out = chase.step(_inputs([np.nan, 0, 0], np.zeros(3), np.zeros(3), np.zeros(3)), 1.1)
    assert not out.valid and np.all(out.accel_ned_mps2 == 0.0)


# --- setpoints ----------------------------------------------------------------------------


def test_limit_norm_keeps_direction() -> None:
    x, y, hit = limit_norm(30.0, 40.0, 5.0)
    assert hit and math.hypot(x, y) == pytest.approx(5.0) and x / y == pytest.approx(0.75)
    assert limit_norm(3.0, 4.0, 5.0) == (3.0, 4.0, False)
    x, y, hit = limit_norm(1e308, -1e308, 5.0)  # would overflow a plain hypot
    assert hit and math.hypot(x, y) <= 5.0 and x == pytest.approx(-y)


def test_clamp_limits_an_acceleration() -> None:
    sp = Setpoint(1.0, SetpointKind.ACCELERATION, np.array([8.0, 6.0, -9.0]), 0.2)
    c = clamp_setpoint(sp, SAFETY)
    a = c.setpoint.accel_ned_mps2
    assert math.hypot(a[0], a[1]) == pytest.approx(SAFETY.max_horizontal_accel_mps2)
    assert a[0] / a[1] == pytest.approx(8.0 / 6.0)
    assert a[2] == pytest.approx(-SAFETY.max_vertical_accel_mps2)
    assert c.flags == {ClampFlag.HORIZONTAL_ACCEL, ClampFlag.VERTICAL_ACCEL}


def test_clamp_limits_pva_speeds_and_altitude() -> None:
    sp = Setpoint(0.0, SetpointKind.PVA, np.zeros(3), 0.0, np.array([0.0, 0.0, -50.0]),
                  np.array([10.0, 0.0, 5.0]))
    c = clamp_setpoint(sp, SAFETY, ground_down_m=0.0)
    v = c.setpoint.vel_ned_mps
    assert v is not None and c.setpoint.pos_ned_m is not None
    assert v[0] == pytest.approx(SAFETY.max_horizontal_speed_mps)
    assert v[2] == pytest.approx(SAFETY.max_descent_mps)
    assert c.setpoint.pos_ned_m[2] == pytest.approx(-SAFETY.max_altitude_m)
    assert {ClampFlag.HORIZONTAL_SPEED, ClampFlag.VERTICAL_SPEED, ClampFlag.ALTITUDE} <= c.flags


def test_speed_governor_stops_accelerating_beyond_the_speed_limit() -> None:
    v_max = SAFETY.max_horizontal_speed_mps
    sp = Setpoint(0.0, SetpointKind.ACCELERATION, np.array([2.0, 1.0, 0.0]), 0.0)
    c = clamp_setpoint(sp, SAFETY, vehicle_vel_ned_mps=np.array([v_max + 0.1, 0.0, 0.0]))
    assert c.setpoint.accel_ned_mps2 == pytest.approx([0.0, 1.0, 0.0])  # sideways is kept
    c = clamp_setpoint(sp, SAFETY, vehicle_vel_ned_mps=np.array([v_max - 0.1, 0.0, 0.0]))
    assert c.setpoint.accel_ned_mps2 == pytest.approx([2.0, 1.0, 0.0])


def test_nonfinite_is_replaced_by_a_hold() -> None:
    sp = Setpoint(2.0, SetpointKind.PVA, np.array([0.0, np.nan, 0.0]), 0.0,
                  np.array([1.0, 2.0, -3.0]), np.zeros(3))
    c = clamp_setpoint(sp, SAFETY, hold_pos_ned_m=np.array([4.0, 5.0, -6.0]), hold_yaw_rad=0.5)
    assert c.replaced and c.setpoint.kind is SetpointKind.PVA
    assert c.setpoint.pos_ned_m == pytest.approx([4.0, 5.0, -6.0])
    assert c.setpoint.vel_ned_mps == pytest.approx(np.zeros(3))
    assert c.setpoint.yaw_rad == 0.5
    acc = Setpoint(2.0, SetpointKind.ACCELERATION, np.array([np.inf, 0.0, 0.0]), 0.0)
    c = clamp_setpoint(acc, SAFETY)
    assert c.replaced and np.all(c.setpoint.accel_ned_mps2 == 0.0)


def test_bad_shape_is_a_clear_error() -> None:
    sp = Setpoint(0.0, SetpointKind.ACCELERATION, np.zeros(2), 0.0)
    with pytest.raises(ValueError, match="3 entries"):
        clamp_setpoint(sp, SAFETY)


anything = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [1e308, -1e308, 1e-320, 0.0]
)
vec = st.lists(anything, min_size=3, max_size=3)


@settings(max_examples=300, deadline=None)
@given(
    t=anything, yaw=anything, accel=vec, pos=vec, vel=vec, hold=vec, hold_yaw=anything,
    vehicle_vel=vec, pva=st.booleans(), ground=anything,
)
def test_clamped_setpoint_is_always_finite_and_within_limits(
    t, yaw, accel, pos, vel, hold, hold_yaw, vehicle_vel, pva, ground
) -> None:
    kind = SetpointKind.PVA if pva else SetpointKind.ACCELERATION
    sp = Setpoint(t, kind, np.array(accel), yaw, np.array(pos) if pva else None,
                  np.array(vel) if pva else None)
    out = clamp_setpoint(sp, SAFETY, hold_pos_ned_m=np.array(hold), hold_yaw_rad=hold_yaw,
                         vehicle_vel_ned_mps=np.array(vehicle_vel), ground_down_m=ground).setpoint
    values = [out.t_s, out.yaw_rad, *out.accel_ned_mps2]
    a = out.accel_ned_mps2
    assert math.hypot(a[0], a[1]) <= SAFETY.max_horizontal_accel_mps2 + TOL
    assert abs(a[2]) <= SAFETY.max_vertical_accel_mps2 + TOL
    assert -math.pi <= out.yaw_rad < math.pi
    if out.kind is SetpointKind.PVA:
        assert out.pos_ned_m is not None and out.vel_ned_mps is not None
        values += [*out.pos_ned_m, *out.vel_ned_mps]
        v = out.vel_ned_mps
        assert math.hypot(v[0], v[1]) <= SAFETY.max_horizontal_speed_mps + TOL
        assert -SAFETY.max_climb_mps - TOL <= v[2] <= SAFETY.max_descent_mps + TOL
    assert all(math.isfinite(x) for x in values)


@settings(max_examples=200, deadline=None)
@given(station=vec, station_vel=vec, pos=vec, vel=vec)
def test_chase_output_is_always_finite_and_within_limits(station, station_vel, pos, vel) -> None:
    chase = HoverChase(PROFILE.control, SAFETY)
    for k in range(3):
        out = chase.step(_inputs(station, station_vel, pos, vel), 0.01 * k)
        a = out.accel_ned_mps2
        assert np.all(np.isfinite(a))
        assert math.hypot(a[0], a[1]) <= SAFETY.max_horizontal_accel_mps2 + TOL
        assert abs(a[2]) <= SAFETY.max_vertical_accel_mps2 + TOL
