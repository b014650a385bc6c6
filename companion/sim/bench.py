"""``companion bench world``: how fast the lockstep world runs on one core.

The vehicle follows the platform (straight, 2 m/s) 3 m above it with a PVA setpoint: the
1000 Hz inner loop (attitude PD + mixer + motors + rigid body), 100 Hz outer steps, and, when
the renderer is importable, 50 Hz rendering. Figures are medians over repeats; OpenCV runs on
one thread.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
import timeit
from dataclasses import dataclass
from typing import Any

import numpy as np

from companion.control.attitude import (
    AttitudeController,
    AttitudeSetpoint,
    FlightStackParams,
    attitude_from_accel,
)
from companion.control.setpoint import Setpoint, SetpointKind
from companion.geometry import euler_to_quat
from companion.profile import Profile, load_named_profile
from companion.sim.platform import PlatformConfig
from companion.sim.vehicle import Vehicle
from companion.sim.world import World, WorldConfig

AXES = ("roll", "pitch", "yaw")


@dataclass(frozen=True)
class StepResponse:
    """An attitude step flown by the flight stack on the simulated vehicle at 1000 Hz."""

    axis: str
    step_deg: float
    overshoot_pct: float
    rise_90_s: float
    settle_5pct_s: float


def attitude_step_trace(profile: Profile, axis: int, step_deg: float = 10.0,
                        duration_s: float = 3.0, dt_s: float = 0.001) -> np.ndarray:
    """The angle (rad) on one axis, every inner step, after a step of its setpoint from hover."""
    params = FlightStackParams.from_profile(profile)
    ctl = AttitudeController(params)
    v = Vehicle(profile.airframe, pos_ned_m=(0.0, 0.0, -5.0))
    target = [0.0, 0.0, 0.0]
    target[axis] = math.radians(step_deg)
    sp = AttitudeSetpoint(target[0], target[1], target[2], 0.0)
    angles = []
    for _ in range(round(duration_s / dt_s)):
        e = v.euler()
        angles.append(e[axis])
        v.step(ctl.rotor_speeds(sp, e[0], e[1], e[2], v.p, v.q, v.r), dt_s)
    return np.array(angles)


def attitude_step_response(profile: Profile, axis: int, step_deg: float = 10.0,
                           duration_s: float = 3.0) -> StepResponse:
    """Overshoot, 90 % rise time and 5 % settling time of a step on one axis from hover."""
    dt = 0.001
    angles = attitude_step_trace(profile, axis, step_deg, duration_s, dt)
    tgt = math.radians(step_deg)
    outside = np.flatnonzero(np.abs(angles - tgt) > 0.05 * abs(tgt))
    reached = np.flatnonzero(angles >= 0.9 * tgt)
    return StepResponse(
        axis=AXES[axis],
        step_deg=step_deg,
        overshoot_pct=float(100.0 * (angles.max() - tgt) / tgt),
        rise_90_s=float(reached[0] * dt) if reached.size else duration_s,
        settle_5pct_s=float((outside[-1] + 1) * dt) if outside.size else 0.0,
    )


def plot_attitude_steps(profile: Profile, path: str) -> None:
    """The three 10° step responses in one figure (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for axis, name in enumerate(AXES):
        trace = np.degrees(attitude_step_trace(profile, axis, 10.0, 1.5))
        r = attitude_step_response(profile, axis, 10.0)
        ax.plot(np.arange(trace.size) * 1e-3, trace,
                label=f"{name}: overshoot {r.overshoot_pct:.1f} %, settles {r.settle_5pct_s:.2f} s")
    ax.axhline(10.0, color="k", lw=0.5, ls="--")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle (deg)")
    ax.set_title(f"10° attitude steps, profile {profile.name} (1000 Hz, eq. 47–50)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def tracked_acceleration(profile: Profile, accel_ned_mps2: tuple[float, float, float],
                         *, exact: bool, yaw_rad: float = 0.4) -> np.ndarray:
    """Mean NED acceleration over 0.5–1.5 s after a step acceleration command.

    Drag is switched off: this measures the flight stack (eq. 41–50), not the airframe's drag.
    """
    af = profile.airframe.model_copy(update={"linear_drag_n_per_mps": (0.0, 0.0, 0.0)})
    params = FlightStackParams.from_profile(profile)
    ctl = AttitudeController(params)
    v = Vehicle(af, pos_ned_m=(0.0, 0.0, -20.0),
                q_world_body=tuple(euler_to_quat(0.0, 0.0, yaw_rad)))
    sp = attitude_from_accel(params, *accel_ned_mps2, yaw_rad, exact=exact)
    vel = {}
    for k in range(1501):
        if k in (500, 1500):
            vel[k] = np.array([v.vn, v.ve, v.vd])
        e = v.euler()
        v.step(ctl.rotor_speeds(sp, e[0], e[1], e[2], v.p, v.q, v.r), 0.001)
    return np.asarray((vel[1500] - vel[500]) / 1.0, dtype=np.float64)


def _bench_config() -> WorldConfig:
    return WorldConfig(platform=PlatformConfig(pattern="straight", speed_mps=2.0))


def _run(profile: Profile, seconds: float, render: bool) -> float:
    """Wall seconds to simulate ``seconds`` of flight."""
    world = World(profile, _bench_config(), seed=0, render=render)
    n = max(1, round(seconds / world.dt_s))
    t0 = time.perf_counter()
    for _ in range(n):  # the loop a lockstep runner does: read the platform, step
        plat = world.platform.state(world.t_s)
        target = plat.pos_ned_m + np.array([0.0, 0.0, -3.0])
        sp = Setpoint(world.t_s, SetpointKind.PVA, np.zeros(3), 0.0, target, plat.vel_ned_mps)
        world.step(sp, world.t_s)
    return time.perf_counter() - t0


def _inner_step_us(profile: Profile, number: int = 20000) -> float:
    world = World(profile, _bench_config(), seed=0)
    v, ctl = world.vehicle, world._controller
    sp = attitude_from_accel(world._params, 0.1, -0.1, 0.0, 0.0)

    def inner() -> None:
        e = v.euler()
        v.step(ctl.rotor_speeds(sp, e[0], e[1], e[2], v.p, v.q, v.r), 0.001, 0.0, 0.0, 0.0)

    return timeit.timeit(inner, number=number) / number * 1e6


def bench_world(args: argparse.Namespace) -> dict[str, Any]:
    import cv2

    cv2.setNumThreads(1)
    profile = load_named_profile(args.profile)
    seconds = float(args.seconds)
    repeats = 5
    result: dict[str, Any] = {"profile": profile.name, "simulated_s": seconds, "repeats": repeats}
    result["attitude_steps"] = [
        {k: (round(x, 4) if isinstance(x, float) else x)
         for k, x in attitude_step_response(profile, axis).__dict__.items()}
        for axis in range(3)
    ]
    result["accel_tracking"] = [
        {"mapping": "exact" if exact else "paper", "command_ned_mps2": list(cmd),
         "measured_ned_mps2": [round(float(x), 4) for x in tracked_acceleration(
             profile, cmd, exact=exact)]}
        for exact in (False, True)
        for cmd in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, -1.0), (3.0, -2.0, -1.0))
    ]
    result["inner_step_us"] = round(statistics.median(
        _inner_step_us(profile) for _ in range(repeats)), 2)
    physics = statistics.median(_run(profile, seconds, render=False) for _ in range(repeats))
    result["physics_realtime_factor"] = round(seconds / physics, 1)
    try:
        from companion.sim.render import RenderOptions, measure_render_fps
    except ImportError:
        result["realtime_factor"] = result["physics_realtime_factor"]
        result["render_fps"] = None
        result["note"] = "renderer not importable: physics only"
        return result
    with_render = statistics.median(_run(profile, seconds, render=True) for _ in range(repeats))
    result["realtime_factor"] = round(seconds / with_render, 1)
    n_frames = seconds * profile.camera.rate_hz
    result["physics_ms_per_simulated_s"] = round(physics / seconds * 1e3, 2)
    result["render_ms_per_frame_in_world"] = round((with_render - physics) / n_frames * 1e3, 3)
    frames = max(3, min(int(getattr(args, "repeats", 60)), 300))
    result["render_fps"] = round(measure_render_fps(
        World(profile, _bench_config(), seed=0).camera, profile.pad, RenderOptions(), frames), 1)
    result["camera"] = f"{profile.camera.width_px}x{profile.camera.height_px}"
    return result


def main(argv: list[str] | None = None) -> int:
    """``python3 -m companion.sim.bench --plot out.png [--profile P]``: the step-response figure."""
    parser = argparse.ArgumentParser(prog="python3 -m companion.sim.bench")
    parser.add_argument("--profile", default="paper")
    parser.add_argument("--plot", required=True, help="PNG path for the attitude step responses")
    args = parser.parse_args(argv)
    plot_attitude_steps(load_named_profile(args.profile), args.plot)
    print(args.plot)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
