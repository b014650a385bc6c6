"""The moving platform that carries the pad.

Every pattern is a closed-form function of time (``random_turns`` draws its turn segments from
a seeded Generator, lazily, and is closed-form within a segment), so ``state(t_s)`` can be
asked for any time in any order and is the same for the same seed.

Patterns (``PlatformConfig.pattern``), all starting at ``start_ned_m`` with ``heading_deg``:

- ``straight``: constant speed and heading.
- ``circle``: constant speed on a circle of ``radius_m``, turning ``turn_direction``.
- ``figure8``: a full circle to the right, then a full circle to the left (two tangent
  circles of ``radius_m`` meeting at the start point).
- ``reverse_box``: the paper's test. Drives ``box_length_m`` along the heading and back,
  forever. ``reverse_turn: spot``: brakes at ``accel_mps2``, stops, turns 180° on the spot at
  ``turn_rate_max_dps``, accelerates back (stays on the segment [0, box_length_m] along the
  heading). ``reverse_turn: arc``: keeps its speed and makes a U-turn of ``turn_radius_m``
  (a stadium track: straight legs of box_length_m, 2·turn_radius_m apart).
- ``random_turns``: constant speed, turn rate piecewise constant, drawn uniformly in
  ±``turn_rate_max_dps`` for segments of 0.5–1.5 ``segment_s``.
- ``stop_and_go``: along the heading: accelerate at ``accel_mps2`` to ``speed_mps``, cruise
  ``cruise_s``, brake at ``accel_mps2``, stand ``stop_s``, repeat.

The pad centre is at down = −``platform_height_m`` (the ground is z = 0).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import Annotated, Literal, NamedTuple

import numpy as np
from numpy.typing import NDArray
from pydantic import Field, model_validator

from companion.frozen import positional_builder
from companion.profile import GRAVITY_MPS2, Finite, Model, NonNeg, Pos

FloatArray = NDArray[np.float64]

MAX_PLATFORM_SPEED_MPS = 20.0
MAX_GROUND_ACCEL_MPS2 = GRAVITY_MPS2  # a ground vehicle's tyres give at most about 1 g

Speed = Annotated[float, Field(ge=0.0, le=MAX_PLATFORM_SPEED_MPS)]
_TWO_PI = 2.0 * math.pi  # the double wrap_angle computes


class PlatformConfig(Model):
    """How the platform moves (embedded in the world and scenario configuration)."""

    pattern: Literal["straight", "reverse_box", "circle", "figure8", "random_turns", "stop_and_go"] = (
        "straight"
    )
    speed_mps: Speed = 0.0
    heading_deg: Finite = 0.0
    start_ned_m: tuple[Finite, Finite] = Field(
        default=(0.0, 0.0), description="north, east of the pad centre at t = 0 (down is fixed)"
    )
    radius_m: Pos | None = Field(default=None, description="circle and figure8")
    turn_direction: Literal["right", "left"] = "right"
    box_length_m: Pos | None = Field(default=None, description="reverse_box: straight leg length")
    reverse_turn: Literal["spot", "arc"] = "spot"
    turn_radius_m: Pos = Field(default=1.0, description="reverse_box with reverse_turn: arc")
    turn_rate_max_dps: Pos = Field(default=90.0, le=720.0)
    accel_mps2: Pos = Field(default=1.0, description="reverse_box (spot) and stop_and_go")
    segment_s: Pos = Field(default=2.0, description="random_turns: mean segment duration")
    cruise_s: Pos = 5.0
    stop_s: NonNeg = 2.0

    @model_validator(mode="after")
    def _physical(self) -> PlatformConfig:
        v = self.speed_mps
        if self.pattern in ("circle", "figure8"):
            if self.radius_m is None:
                raise ValueError(f"pattern '{self.pattern}' needs radius_m")
            self._lateral_ok(v * v / self.radius_m, "speed_mps²/radius_m")
        if self.pattern == "reverse_box":
            if self.box_length_m is None:
                raise ValueError("pattern 'reverse_box' needs box_length_m")
            if self.reverse_turn == "arc":
                self._lateral_ok(v * v / self.turn_radius_m, "speed_mps²/turn_radius_m")
        if self.pattern == "random_turns":
            self._lateral_ok(v * math.radians(self.turn_rate_max_dps), "speed_mps·turn_rate_max")
        if self.pattern in ("reverse_box", "stop_and_go") and self.accel_mps2 > MAX_GROUND_ACCEL_MPS2:
            raise ValueError(
                f"accel_mps2 = {self.accel_mps2} exceeds what a ground vehicle can do "
                f"({MAX_GROUND_ACCEL_MPS2:.2f} m/s²)"
            )
        return self

    @staticmethod
    def _lateral_ok(a_mps2: float, what: str) -> None:
        if a_mps2 > MAX_GROUND_ACCEL_MPS2:
            raise ValueError(
                f"lateral acceleration {what} = {a_mps2:.3g} m/s² exceeds what a ground vehicle "
                f"can do ({MAX_GROUND_ACCEL_MPS2:.2f} m/s²): lower the speed or widen the turn"
            )


@dataclass(frozen=True)
class PlatformState:
    """The pad centre at ``t_s``: NED position (down = −platform height), velocity, heading."""

    t_s: float
    pos_ned_m: FloatArray
    vel_ned_mps: FloatArray
    yaw_rad: float
    yaw_rate_radps: float
    accel_ned_mps2: FloatArray

    @property
    def speed_mps(self) -> float:
        return float(math.hypot(self.vel_ned_mps[0], self.vel_ned_mps[1]))


class _Planar(NamedTuple):
    """Horizontal kinematics: position, velocity, acceleration (north, east) and heading (a
    named tuple: built several times a period, ≈ 4× cheaper than a frozen dataclass)."""

    n: float
    e: float
    vn: float
    ve: float
    an: float
    ae: float
    yaw: float
    yaw_rate: float


def _arc(n0: float, e0: float, yaw0: float, v: float, omega: float, t: float) -> _Planar:
    """Constant speed v and turn rate ω from (n0, e0, yaw0), after t seconds."""
    yaw = yaw0 + omega * t
    c, s = math.cos(yaw), math.sin(yaw)
    if abs(omega) < 1e-12:
        return _Planar(n0 + v * t * c, e0 + v * t * s, v * c, v * s, 0.0, 0.0, yaw, 0.0)
    k = v / omega
    n = n0 + k * (s - math.sin(yaw0))
    e = e0 - k * (c - math.cos(yaw0))
    return _Planar(n, e, v * c, v * s, -v * omega * s, v * omega * c, yaw, omega)


def _line(n0: float, e0: float, yaw: float, s: float, ds: float, dds: float) -> _Planar:
    c, sn = math.cos(yaw), math.sin(yaw)
    return _Planar(n0 + s * c, e0 + s * sn, ds * c, ds * sn, dds * c, dds * sn, yaw, 0.0)


@dataclass(frozen=True)
class _Trapezoid:
    """Rest-to-rest motion over a distance with a speed limit and an acceleration."""

    distance_m: float
    v_max: float
    accel: float

    @property
    def t_accel(self) -> float:
        return min(self.v_max / self.accel, math.sqrt(self.distance_m / self.accel))

    @property
    def t_cruise(self) -> float:
        v_peak = self.accel * self.t_accel
        return max(0.0, (self.distance_m - v_peak * self.t_accel) / v_peak) if v_peak > 0 else 0.0

    @property
    def duration_s(self) -> float:
        return 2.0 * self.t_accel + self.t_cruise

    def at(self, t: float) -> tuple[float, float, float]:
        """Distance, speed and acceleration along the path at t in [0, duration]."""
        a, ta, tc = self.accel, self.t_accel, self.t_cruise
        vp = a * ta
        if t < ta:
            return 0.5 * a * t * t, a * t, a
        if t < ta + tc:
            return 0.5 * a * ta * ta + vp * (t - ta), vp, 0.0
        tb = min(t - ta - tc, ta)
        return 0.5 * a * ta * ta + vp * tc + vp * tb - 0.5 * a * tb * tb, vp - a * tb, -a


_build_state = positional_builder(PlatformState)


class Platform:
    """The platform's motion; ``state(t_s)`` for any t_s ≥ 0."""

    def __init__(
        self, config: PlatformConfig, platform_height_m: float, rng: np.random.Generator
    ) -> None:
        if not (math.isfinite(platform_height_m) and platform_height_m >= 0.0):
            raise ValueError(f"platform_height_m must be ≥ 0, got {platform_height_m}")
        self.config = config
        self.down_m = -platform_height_m
        self._rng = rng
        self._yaw0 = math.radians(config.heading_deg)
        self._n0, self._e0 = config.start_ned_m
        # random_turns: segment start times and their start poses (t, n, e, yaw, ω)
        self._seg_t: list[float] = []
        self._seg_end: list[float] = []
        self._seg: list[tuple[float, float, float, float]] = []
        # (the configuration is frozen) a straight line: _planar's first case, every time
        self._straight = config.pattern == "straight" or config.speed_mps == 0.0

    def state(self, t_s: float) -> PlatformState:
        if not (math.isfinite(t_s) and t_s >= 0.0):
            raise ValueError(f"platform time must be finite and ≥ 0, got {t_s}")
        k = (_arc(self._n0, self._e0, self._yaw0, self.config.speed_mps, 0.0, t_s)
             if self._straight else self._planar(t_s))
        # PlatformState(...) without the frozen dataclass's __init__; the heading as
        # wrap_angle wraps
        return _build_state(t_s, np.array([k.n, k.e, self.down_m]), np.array([k.vn, k.ve, 0.0]),
                            (k.yaw + math.pi) % _TWO_PI - math.pi, k.yaw_rate,
                            np.array([k.an, k.ae, 0.0]))

    # -- patterns --

    def _planar(self, t: float) -> _Planar:
        c = self.config
        v, n0, e0, yaw0 = c.speed_mps, self._n0, self._e0, self._yaw0
        side = 1.0 if c.turn_direction == "right" else -1.0
        if c.pattern == "straight" or v == 0.0:
            return _arc(n0, e0, yaw0, v, 0.0, t)
        if c.pattern == "circle":
            assert c.radius_m is not None
            return _arc(n0, e0, yaw0, v, side * v / c.radius_m, t)
        if c.pattern == "figure8":
            assert c.radius_m is not None
            lap = 2.0 * math.pi * c.radius_m / v
            tau = math.fmod(t, 2.0 * lap)
            omega = v / c.radius_m
            if tau < lap:
                return _arc(n0, e0, yaw0, v, side * omega, tau)
            return _arc(n0, e0, yaw0, v, -side * omega, tau - lap)
        if c.pattern == "reverse_box":
            return self._reverse_box(t, side)
        if c.pattern == "random_turns":
            return self._random_turns(t)
        return self._stop_and_go(t)

    def _reverse_box(self, t: float, side: float) -> _Planar:
        c = self.config
        assert c.box_length_m is not None
        L, v, n0, e0, yaw0 = c.box_length_m, c.speed_mps, self._n0, self._e0, self._yaw0
        if c.reverse_turn == "arc":
            r = c.turn_radius_m
            t_leg, t_turn = L / v, math.pi * r / v
            tau = math.fmod(t, 2.0 * (t_leg + t_turn))
            omega = side * v / r
            if tau < t_leg:
                return _arc(n0, e0, yaw0, v, 0.0, tau)
            end = _arc(n0, e0, yaw0, v, 0.0, t_leg)
            if tau < t_leg + t_turn:
                return _arc(end.n, end.e, yaw0, v, omega, tau - t_leg)
            back = _arc(end.n, end.e, yaw0, v, omega, t_turn)
            if tau < 2.0 * t_leg + t_turn:
                return _arc(back.n, back.e, back.yaw, v, 0.0, tau - t_leg - t_turn)
            home = _arc(back.n, back.e, back.yaw, v, 0.0, t_leg)
            return _arc(home.n, home.e, home.yaw, v, omega, tau - 2.0 * t_leg - t_turn)
        leg = _Trapezoid(L, v, c.accel_mps2)
        rate = math.radians(c.turn_rate_max_dps)
        t_leg, t_turn = leg.duration_s, math.pi / rate
        tau = math.fmod(t, 2.0 * (t_leg + t_turn))
        half = 0 if tau < t_leg + t_turn else 1
        tau -= half * (t_leg + t_turn)
        yaw = yaw0 + half * math.pi
        far_n, far_e = n0 + L * math.cos(yaw0), e0 + L * math.sin(yaw0)
        start_n, start_e = (n0, e0) if half == 0 else (far_n, far_e)
        end_n, end_e = (far_n, far_e) if half == 0 else (n0, e0)
        if tau < t_leg:
            s, ds, dds = leg.at(tau)
            return _line(start_n, start_e, yaw, s, ds, dds)
        turn = (tau - t_leg) * rate
        return _Planar(end_n, end_e, 0.0, 0.0, 0.0, 0.0, yaw + turn, rate)

    def _random_turns(self, t: float) -> _Planar:
        c = self.config
        v, rate_max = c.speed_mps, math.radians(c.turn_rate_max_dps)
        # segments are drawn in order (duration, then turn rate), so any query order gives
        # the same path for the same seed
        if not self._seg_t:
            self._new_segment(0.0, self._n0, self._e0, self._yaw0, rate_max)
        while self._seg_end[-1] <= t:
            n, e, yaw, omega = self._seg[-1]
            end = _arc(n, e, yaw, v, omega, self._seg_end[-1] - self._seg_t[-1])
            self._new_segment(self._seg_end[-1], end.n, end.e, end.yaw, rate_max)
        i = bisect.bisect_right(self._seg_t, t) - 1
        n, e, yaw, omega = self._seg[i]
        return _arc(n, e, yaw, v, omega, t - self._seg_t[i])

    def _new_segment(self, t0: float, n: float, e: float, yaw: float, rate_max: float) -> None:
        duration = self.config.segment_s * float(self._rng.uniform(0.5, 1.5))
        omega = float(self._rng.uniform(-rate_max, rate_max))
        self._seg_t.append(t0)
        self._seg_end.append(t0 + duration)
        self._seg.append((n, e, yaw, omega))

    def _stop_and_go(self, t: float) -> _Planar:
        c = self.config
        v, a = c.speed_mps, c.accel_mps2
        leg = _Trapezoid(v * v / a + v * c.cruise_s, v, a)
        period = leg.duration_s + c.stop_s
        k = math.floor(t / period)
        tau = t - k * period
        s, ds, dds = leg.at(tau) if tau < leg.duration_s else (leg.distance_m, 0.0, 0.0)
        return _line(self._n0, self._e0, self._yaw0, k * leg.distance_m + s, ds, dds)
