"""The vehicle state an autopilot would report, made from the simulator's truth.

A simple, honest model:

- everything is delayed by ``delay_s`` (the truth as it was delay_s ago, from a short history);
- position and velocity are sampled and held at ``position_rate_hz`` (the paper's GPS runs at
  10 Hz; ``None`` samples at every step), each sample with Gaussian noise and a constant bias;
- attitude gets a small random rotation (``attitude_noise_std_deg`` per axis) and the body
  rates gyro noise and bias, at every step.

Noise comes from a seeded Generator; all-zero noise and bias with ``position_rate_hz: null``
and no delay gives the truth itself (:meth:`SensorConfig.ideal`).
"""

from __future__ import annotations

import math
from collections import deque
from typing import cast

import numpy as np
from pydantic import Field

from companion.geometry import FloatArray, quat_mul
from companion.messages import VehicleState
from companion.profile import Model, NonNeg, NonNegVec3, Pos, Vec3


class SensorConfig(Model):
    position_rate_hz: Pos | None = Field(default=10.0, le=1000.0)
    position_noise_std_m: NonNegVec3 = (0.0, 0.0, 0.0)
    position_bias_m: Vec3 = (0.0, 0.0, 0.0)
    velocity_noise_std_mps: NonNegVec3 = (0.0, 0.0, 0.0)
    velocity_bias_mps: Vec3 = (0.0, 0.0, 0.0)
    attitude_noise_std_deg: NonNeg = Field(default=0.0, le=30.0)
    gyro_noise_std_radps: NonNeg = 0.0
    gyro_bias_radps: Vec3 = (0.0, 0.0, 0.0)
    delay_s: NonNeg = Field(default=0.0, le=2.0)

    @staticmethod
    def ideal() -> SensorConfig:
        return SensorConfig(position_rate_hz=None)


class Sensors:
    """``step(truth)`` returns the reported state at truth.t_s (call once per world step)."""

    def __init__(self, config: SensorConfig, rng: np.random.Generator) -> None:
        self.config = config
        self._rng = rng
        self._history: deque[VehicleState] = deque()
        self._next_sample_t = 0.0
        self._held_pos: list[float] | None = None
        self._held_vel: list[float] | None = None
        c = config
        # Python floats: every period's arithmetic is the same IEEE operations as on NumPy
        # 3-vectors (the same numbers, the Generator's draws in the same order), without a
        # NumPy call each
        self._pos_std = [float(x) for x in c.position_noise_std_m]
        self._vel_std = [float(x) for x in c.velocity_noise_std_mps]
        self._pos_bias = [float(x) for x in c.position_bias_m]
        self._vel_bias = [float(x) for x in c.velocity_bias_mps]
        self._gyro_bias = [float(x) for x in c.gyro_bias_radps]
        self._att_std = math.radians(c.attitude_noise_std_deg)

    def _delayed(self, truth: VehicleState) -> VehicleState:
        self._history.append(truth)
        cutoff = truth.t_s - self.config.delay_s + 1e-9
        while len(self._history) > 1 and self._history[1].t_s <= cutoff:
            self._history.popleft()
        return self._history[0]

    def step(self, truth: VehicleState) -> VehicleState:
        c = self.config
        src = self._delayed(truth) if c.delay_s > 0.0 else truth
        sample = c.position_rate_hz is None or self._held_pos is None or (
            truth.t_s + 1e-9 >= self._next_sample_t)
        gyro = c.gyro_noise_std_radps
        # the period's normal draws in one call, in the order they are used (position,
        # velocity, attitude, gyro): the Generator's stream fills an array element by element,
        # so these are the numbers three-at-a-time calls draw
        n_draw = (6 if sample else 0) + (3 if self._att_std > 0.0 else 0) + (3 if gyro > 0.0 else 0)
        draws = self._rng.standard_normal(n_draw) if n_draw else None
        n = [] if draws is None else draws.tolist()
        k = 0
        if sample:  # value + bias + std · n per axis
            p = np.asarray(src.pos_ned_m, dtype=np.float64).tolist()
            v = np.asarray(src.vel_ned_mps, dtype=np.float64).tolist()
            pb, ps, vb, vs = self._pos_bias, self._pos_std, self._vel_bias, self._vel_std
            self._held_pos = [p[i] + pb[i] + ps[i] * n[i] for i in range(3)]
            self._held_vel = [v[i] + vb[i] + vs[i] * n[3 + i] for i in range(3)]
            k = 6
            if c.position_rate_hz is not None:
                period = 1.0 / c.position_rate_hz
                while self._next_sample_t <= truth.t_s + 1e-9:
                    self._next_sample_t += period
        assert self._held_pos is not None and self._held_vel is not None
        q = src.q_world_body
        if self._att_std > 0.0:
            assert draws is not None
            rv = self._att_std * draws[k:k + 3]
            k += 3
            # np.linalg.norm of a flat array is sqrt(x·x): the same dot product, the same sqrt
            angle = math.sqrt(float(rv.dot(rv)))
            if angle > 0.0:
                s, r = math.sin(angle / 2), rv.tolist()
                # floats in (quat_mul reads its arguments element by element): the same
                # product, without converting two arrays' elements to floats
                a = cast(FloatArray, np.asarray(q, dtype=np.float64).ravel().tolist())
                q = quat_mul(a, cast(FloatArray, (math.cos(angle / 2), s * (r[0] / angle),
                                                  s * (r[1] / angle), s * (r[2] / angle))))
        omega = np.asarray(src.omega_body_radps, dtype=np.float64).tolist()
        b = self._gyro_bias
        omega = [omega[i] + b[i] for i in range(3)]
        if gyro > 0.0:
            omega = [omega[i] + gyro * n[k + i] for i in range(3)]
        return VehicleState(
            t_s=truth.t_s,
            pos_ned_m=np.array(self._held_pos),
            vel_ned_mps=np.array(self._held_vel),
            q_world_body=np.asarray(q, dtype=np.float64),
            omega_body_radps=np.array(omega),
            armed=src.armed,
            landed=truth.landed,
        )
