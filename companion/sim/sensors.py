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

import numpy as np
from pydantic import Field

from companion.geometry import quat_mul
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
        self._held_pos: np.ndarray | None = None
        self._held_vel: np.ndarray | None = None
        c = config
        self._pos_std = np.asarray(c.position_noise_std_m, dtype=np.float64)
        self._vel_std = np.asarray(c.velocity_noise_std_mps, dtype=np.float64)
        self._pos_bias = np.asarray(c.position_bias_m, dtype=np.float64)
        self._vel_bias = np.asarray(c.velocity_bias_mps, dtype=np.float64)
        self._gyro_bias = np.asarray(c.gyro_bias_radps, dtype=np.float64)
        self._att_std = math.radians(c.attitude_noise_std_deg)

    def _delayed(self, truth: VehicleState) -> VehicleState:
        self._history.append(truth)
        cutoff = truth.t_s - self.config.delay_s + 1e-9
        while len(self._history) > 1 and self._history[1].t_s <= cutoff:
            self._history.popleft()
        return self._history[0]

    def _noise(self, std: np.ndarray) -> np.ndarray:
        return np.asarray(std * self._rng.standard_normal(3), dtype=np.float64)

    def step(self, truth: VehicleState) -> VehicleState:
        c = self.config
        src = self._delayed(truth) if c.delay_s > 0.0 else truth
        if c.position_rate_hz is None or self._held_pos is None or (
            truth.t_s + 1e-9 >= self._next_sample_t
        ):
            self._held_pos = src.pos_ned_m + self._pos_bias + self._noise(self._pos_std)
            self._held_vel = src.vel_ned_mps + self._vel_bias + self._noise(self._vel_std)
            if c.position_rate_hz is not None:
                period = 1.0 / c.position_rate_hz
                while self._next_sample_t <= truth.t_s + 1e-9:
                    self._next_sample_t += period
        assert self._held_vel is not None
        q = src.q_world_body
        if self._att_std > 0.0:
            rv = self._att_std * self._rng.standard_normal(3)
            angle = float(np.linalg.norm(rv))
            if angle > 0.0:
                axis = rv / angle
                dq = np.array([math.cos(angle / 2), *(math.sin(angle / 2) * axis)])
                q = quat_mul(q, dq)
        omega = src.omega_body_radps + self._gyro_bias
        if c.gyro_noise_std_radps > 0.0:
            omega = omega + c.gyro_noise_std_radps * self._rng.standard_normal(3)
        return VehicleState(
            t_s=truth.t_s,
            pos_ned_m=self._held_pos.copy(),
            vel_ned_mps=self._held_vel.copy(),
            q_world_body=np.asarray(q, dtype=np.float64),
            omega_body_radps=np.asarray(omega, dtype=np.float64),
            armed=src.armed,
            landed=truth.landed,
        )
