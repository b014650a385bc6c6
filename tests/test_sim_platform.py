"""The moving platform: paths and speeds as configured, consistent kinematics, bad configs refused."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from companion.sim.platform import Platform, PlatformConfig, PlatformState

HEIGHT_M = 0.1


def _platform(seed: int = 0, **kw: object) -> Platform:
    return Platform(PlatformConfig(**kw), HEIGHT_M, np.random.default_rng(seed))  # type: ignore[arg-type]


def _sample(p: Platform, t_end: float, dt: float = 0.01) -> list[PlatformState]:
    return [p.state(t) for t in np.arange(0.0, t_end, dt)]


def _arrays(states: list[PlatformState]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    pos = np.array([s.pos_ned_m for s in states])
    vel = np.array([s.vel_ned_mps for s in states])
    acc = np.array([s.accel_ned_mps2 for s in states])
    yaw = np.array([s.yaw_rad for s in states])
    return pos, vel, acc, yaw


def test_straight_line() -> None:
    p = _platform(pattern="straight", speed_mps=3.0, heading_deg=30.0, start_ned_m=(1.0, 2.0))
    s = p.state(10.0)
    h = math.radians(30.0)
    assert np.allclose(s.pos_ned_m, [1 + 30 * math.cos(h), 2 + 30 * math.sin(h), -HEIGHT_M])
    assert s.speed_mps == pytest.approx(3.0)
    assert s.yaw_rad == pytest.approx(h) and s.yaw_rate_radps == 0.0


@pytest.mark.parametrize("direction", ["right", "left"])
def test_circle_radius_speed_and_period(direction: str) -> None:
    R, v = 4.0, 2.0
    p = _platform(pattern="circle", speed_mps=v, radius_m=R, turn_direction=direction)
    pos, vel, _, _ = _arrays(_sample(p, 2 * math.pi * R / v))
    centre = np.array([0.0, R if direction == "right" else -R])  # heading north
    assert np.allclose(np.hypot(*(pos[:, :2] - centre).T), R, atol=1e-9)
    assert np.allclose(np.hypot(vel[:, 0], vel[:, 1]), v)
    assert np.allclose(p.state(2 * math.pi * R / v).pos_ned_m[:2], [0.0, 0.0], atol=1e-9)
    rate = p.state(1.0).yaw_rate_radps
    assert rate == pytest.approx((v / R) * (1 if direction == "right" else -1))


def test_figure8_is_two_tangent_circles() -> None:
    R, v = 3.0, 1.5
    lap = 2 * math.pi * R / v
    p = _platform(pattern="figure8", speed_mps=v, radius_m=R)
    pos, vel, _, _ = _arrays(_sample(p, 2 * lap))
    d_right = np.hypot(pos[:, 0], pos[:, 1] - R)
    d_left = np.hypot(pos[:, 0], pos[:, 1] + R)
    assert np.allclose(np.minimum(np.abs(d_right - R), np.abs(d_left - R)), 0.0, atol=1e-9)
    assert pos[:, 1].max() == pytest.approx(2 * R, abs=1e-3)
    assert pos[:, 1].min() == pytest.approx(-2 * R, abs=1e-3)
    assert np.allclose(np.hypot(vel[:, 0], vel[:, 1]), v)
    assert p.state(lap * 0.5).yaw_rate_radps > 0 > p.state(lap * 1.5).yaw_rate_radps


def test_reverse_box_on_the_spot_stays_in_the_box_and_reverses() -> None:
    L, v = 5.0, 2.0
    p = _platform(pattern="reverse_box", speed_mps=v, box_length_m=L, heading_deg=90.0,
                  accel_mps2=1.0, turn_rate_max_dps=90.0)
    pos, vel, acc, yaw = _arrays(_sample(p, 40.0))
    east, north = pos[:, 1], pos[:, 0]
    assert east.min() >= -1e-9 and east.max() <= L + 1e-9
    assert np.allclose(north, 0.0, atol=1e-9)
    assert east.max() == pytest.approx(L, abs=1e-6)
    speed = np.hypot(vel[:, 0], vel[:, 1])
    assert speed.max() == pytest.approx(v) and speed.min() == 0.0
    assert np.abs(acc).max() <= 1.0 + 1e-9
    # it drives east, then west: the velocity direction follows the heading
    moving = speed > 0.1
    heading_vel = np.arctan2(vel[moving, 1], vel[moving, 0])
    assert np.allclose(np.cos(heading_vel - yaw[moving]), 1.0, atol=1e-9)
    assert (vel[:, 1] > 0.5).any() and (vel[:, 1] < -0.5).any()


def test_reverse_box_with_arcs_is_a_stadium() -> None:
    L, v, r = 6.0, 2.0, 1.0
    p = _platform(pattern="reverse_box", speed_mps=v, box_length_m=L, reverse_turn="arc",
                  turn_radius_m=r)
    pos, vel, _, _ = _arrays(_sample(p, 30.0))
    assert pos[:, 0].min() >= -r - 1e-9 and pos[:, 0].max() <= L + r + 1e-9
    assert pos[:, 1].min() >= -1e-9 and pos[:, 1].max() <= 2 * r + 1e-9
    assert np.allclose(np.hypot(vel[:, 0], vel[:, 1]), v)
    period = 2 * L / v + 2 * math.pi * r / v
    assert np.allclose(p.state(period).pos_ned_m, p.state(0.0).pos_ned_m, atol=1e-9)


def test_random_turns_are_bounded_seeded_and_order_free() -> None:
    kw = {"pattern": "random_turns", "speed_mps": 5.0, "turn_rate_max_dps": 30.0}
    a = _sample(_platform(7, **kw), 60.0, 0.05)
    rates = np.array([s.yaw_rate_radps for s in a])
    assert np.abs(rates).max() <= math.radians(30.0) + 1e-12
    assert np.unique(np.round(rates, 12)).size > 5  # it does turn, in several segments
    assert np.allclose([s.speed_mps for s in a], 5.0)
    backwards = _platform(7, **kw)
    b = [backwards.state(t) for t in np.arange(0.0, 60.0, 0.05)[::-1]][::-1]
    assert all(np.array_equal(x.pos_ned_m, y.pos_ned_m) for x, y in zip(a, b, strict=True))
    c = _sample(_platform(8, **kw), 60.0, 0.05)
    assert not np.allclose(a[-1].pos_ned_m, c[-1].pos_ned_m)


def test_stop_and_go() -> None:
    v, acc, cruise, stop = 4.0, 2.0, 3.0, 1.5
    p = _platform(pattern="stop_and_go", speed_mps=v, accel_mps2=acc, cruise_s=cruise, stop_s=stop)
    period = 2 * v / acc + cruise + stop
    pos, vel, a, _ = _arrays(_sample(p, 3 * period, 0.005))
    speed = np.hypot(vel[:, 0], vel[:, 1])
    assert speed.max() == pytest.approx(v) and np.abs(a).max() <= acc + 1e-9
    assert np.all(np.diff(pos[:, 0]) >= -1e-12)  # never backwards
    stopped = speed == 0.0
    assert stopped.mean() == pytest.approx(stop / period, abs=0.01)
    leg_m = v * v / acc + v * cruise
    assert p.state(2 * period).pos_ned_m[0] == pytest.approx(2 * leg_m)


PATTERNS = [
    {"pattern": "straight"},
    {"pattern": "circle", "radius_m": 45.0},
    {"pattern": "figure8", "radius_m": 45.0},
    {"pattern": "reverse_box", "box_length_m": 50.0},
    {"pattern": "reverse_box", "box_length_m": 50.0, "reverse_turn": "arc", "turn_radius_m": 45.0},
    {"pattern": "random_turns", "turn_rate_max_dps": 20.0},
    {"pattern": "stop_and_go", "accel_mps2": 3.0},
]


@settings(max_examples=40, deadline=None)
# speeds 0 or ≥ 0.1 m/s: slower, a stop_and_go ramp lasts less than the finite-difference step
@given(st.sampled_from(PATTERNS), st.one_of(st.just(0.0), st.floats(0.1, 20.0)),
       st.floats(-180.0, 180.0))
def test_velocity_and_acceleration_are_derivatives(
    kw: dict[str, object], speed: float, heading: float
) -> None:
    p = _platform(3, speed_mps=speed, heading_deg=heading, **kw)
    dt = 1e-4
    for t in np.linspace(0.3, 40.0, 23):
        s0, s1 = p.state(t - dt), p.state(t + dt)
        s = p.state(t)
        # away from the instants where the pattern switches, finite differences agree
        if np.allclose(s0.accel_ned_mps2, s1.accel_ned_mps2, atol=1e-6):
            assert np.allclose((s1.pos_ned_m - s0.pos_ned_m) / (2 * dt), s.vel_ned_mps, atol=1e-5)
            assert np.allclose((s1.vel_ned_mps - s0.vel_ned_mps) / (2 * dt), s.accel_ned_mps2,
                               atol=1e-4)
        assert s.speed_mps <= speed + 1e-9
        assert s.pos_ned_m[2] == -HEIGHT_M and np.all(np.isfinite(s.pos_ned_m))


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"speed_mps": -1.0}, "greater than or equal"),
        ({"speed_mps": 25.0}, "less than or equal"),
        ({"pattern": "circle", "speed_mps": 1.0}, "needs radius_m"),
        ({"pattern": "circle", "speed_mps": 1.0, "radius_m": 0.0}, "greater than 0"),
        ({"pattern": "circle", "speed_mps": 20.0, "radius_m": 5.0}, "lateral acceleration"),
        ({"pattern": "reverse_box", "speed_mps": 1.0}, "needs box_length_m"),
        ({"pattern": "random_turns", "speed_mps": 20.0, "turn_rate_max_dps": 90.0}, "lateral"),
        ({"pattern": "stop_and_go", "speed_mps": 1.0, "accel_mps2": 15.0}, "ground vehicle"),
        ({"pattern": "straight", "speeed_mps": 1.0}, "Extra inputs"),
        ({"heading_deg": float("nan")}, "finite"),
    ],
)
def test_impossible_platforms_are_refused(kw: dict[str, object], match: str) -> None:
    with pytest.raises(ValidationError, match=match):
        PlatformConfig(**kw)  # type: ignore[arg-type]


def test_bad_times_and_heights_are_refused() -> None:
    p = _platform(pattern="straight", speed_mps=1.0)
    with pytest.raises(ValueError, match="time"):
        p.state(-1.0)
    with pytest.raises(ValueError, match="platform_height_m"):
        Platform(PlatformConfig(), -0.5, np.random.default_rng(0))
