"""Closed loop of the receding-horizon planner with a point-mass vehicle (double integrator).

The vehicle flies the planner's acceleration exactly (zero-order hold at the position-loop
rate); the platform moves at a constant velocity and the planner is given its true state (a
perfect tracker). Used by the tests, the figure and the documentation of the planner; it is
not the simulator of ``companion.sim``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from companion.planning.problem import FloatArray
from companion.planning.receding import RecedingHorizonPlanner, TargetPrediction


@dataclass(frozen=True)
class PointMassRun:
    """One closed-loop run, sampled at the loop rate. Arrays have one row per sample."""

    t_s: FloatArray
    vehicle_pos_ned_m: FloatArray
    vehicle_vel_ned_mps: FloatArray
    accel_ned_mps2: FloatArray
    pad_pos_ned_m: FloatArray
    lateral_offset_m: FloatArray  # across the platform's heading
    latch_t_s: float  # nan if never latched
    touchdown_t_s: float  # first time the vehicle reached the platform top, nan if never
    touchdown_error_ned_m: FloatArray  # vehicle − pad at touchdown (nan if none)
    touchdown_vel_rel_mps: FloatArray  # vehicle − pad velocity at touchdown (nan if none)
    solve_times_s: FloatArray
    iterations: FloatArray
    failures: int


def lateral_offset(pos: FloatArray, pad: FloatArray, heading_rad: float) -> float:
    d = pos[0:2] - pad[0:2]
    return float(-math.sin(heading_rad) * d[0] + math.cos(heading_rad) * d[1])


def run_point_mass(planner: RecedingHorizonPlanner, start_offset_m: FloatArray, *,
                   pad_start_ned_m: FloatArray, pad_speed_mps: float, heading_rad: float,
                   rate_hz: float = 100.0, max_time_s: float = 15.0) -> PointMassRun:
    """Fly from ``start_offset_m`` (NED, relative to the pad, at rest relative to the ground)
    until the vehicle reaches the platform top's height (touchdown) or ``max_time_s``."""
    planner.reset()
    dt = 1.0 / rate_hz
    pad_vel = pad_speed_mps * np.array([math.cos(heading_rad), math.sin(heading_rad), 0.0])
    pad0 = np.asarray(pad_start_ned_m, dtype=np.float64)
    pos = pad0 + np.asarray(start_offset_m, dtype=np.float64)
    vel = np.zeros(3)
    rows: list[tuple[float, FloatArray, FloatArray, FloatArray, FloatArray]] = []
    solve_times, iterations = [], []
    failures = 0
    latch_t = touchdown_t = math.nan
    err = np.full(3, math.nan)
    vrel = np.full(3, math.nan)
    n_steps = round(max_time_s * rate_hz)
    for i in range(n_steps + 1):
        t = i * dt
        pad = pad0 + pad_vel * t
        target = TargetPrediction.constant_velocity(pad, pad_vel, heading_rad,
                                                    planner.problem.horizon_s)
        out = planner.step(t, pos, vel, target)
        if out.solve is not None:
            solve_times.append(out.solve.solve_time_s)
            iterations.append(out.solve.iterations)
            failures += not out.solve.status.usable
        if out.latched and math.isnan(latch_t):
            latch_t = t
        rows.append((t, pos.copy(), vel.copy(), out.accel_cmd_ned_mps2.copy(), pad.copy()))
        if pos[2] >= pad[2]:  # reached the platform top's height (NED z down)
            touchdown_t, err, vrel = t, pos - pad, vel - pad_vel
            break
        a = out.accel_cmd_ned_mps2
        pos = pos + vel * dt + 0.5 * a * dt * dt  # exact zero-order hold
        vel = vel + a * dt
    t_arr = np.array([r[0] for r in rows])
    P = np.array([r[1] for r in rows])
    pads = np.array([r[4] for r in rows])
    return PointMassRun(
        t_s=t_arr,
        vehicle_pos_ned_m=P,
        vehicle_vel_ned_mps=np.array([r[2] for r in rows]),
        accel_ned_mps2=np.array([r[3] for r in rows]),
        pad_pos_ned_m=pads,
        lateral_offset_m=np.array([lateral_offset(p, q, heading_rad) for p, q in zip(P, pads,
                                                                                   strict=True)]),
        latch_t_s=latch_t,
        touchdown_t_s=touchdown_t,
        touchdown_error_ned_m=err,
        touchdown_vel_rel_mps=vrel,
        solve_times_s=np.array(solve_times),
        iterations=np.array(iterations),
        failures=failures,
    )
