"""Synthetic measurements for testing the tracker on its own (no renderer, no detector).

Truth: a platform on a straight line or a constant turn (exact CTRV, eq. 2), or the filter's
own stochastic model (for the model-matched consistency test). The vehicle hovers at a
height above the pad, following it with a slow lateral weave and a small attitude wobble.
Measurements: the true pad centre projected through the camera at the true pose, with
Gaussian pixel noise, dropouts, clutter uniform over the image, and a capture-to-arrival
latency. Every random draw comes from the ``numpy.random.Generator`` passed in.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.geometry import PinholeCamera, euler_to_quat
from companion.messages import Candidate, Detections, VehicleState
from companion.tracking.models import ctrv_step

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Truth:
    """Sampled truth of the platform: times (k,), full state [X, Y, ψ, V, ω] (k, 5)."""

    t_s: FloatArray
    state: FloatArray


def ctrv_truth(
    duration_s: float,
    dt_s: float,
    speed_mps: float,
    turn_rate_radps: float = 0.0,
    heading_rad: float = 0.0,
    start_ned_m: tuple[float, float] = (0.0, 0.0),
) -> Truth:
    """A platform at constant speed and turn rate (straight when the turn rate is 0)."""
    k = round(duration_s / dt_s) + 1
    t = np.arange(k) * dt_s
    X = np.array([start_ned_m[0], start_ned_m[1], heading_rad, speed_mps, turn_rate_radps])
    states = np.empty((k, 5))
    for i in range(k):
        states[i] = X
        X, _ = ctrv_step(float(X[0]), float(X[1]), float(X[2]), float(X[3]), float(X[4]), dt_s)
    return Truth(t.astype(np.float64), states)


def vehicle_pose(
    t_s: float,
    pad_ned_m: FloatArray,
    height_above_pad_m: float,
    weave_m: float = 0.3,
    wobble_deg: float = 2.0,
    yaw_rad: float = 0.3,
) -> VehicleState:
    """The vehicle above the pad (with a lateral weave) and a small roll/pitch wobble."""
    off = np.array([weave_m * math.sin(0.7 * t_s), weave_m * math.cos(0.5 * t_s), 0.0])
    pos = np.array([pad_ned_m[0], pad_ned_m[1], pad_ned_m[2] - height_above_pad_m]) + off
    w = math.radians(wobble_deg)
    roll, pitch = w * math.sin(2.1 * t_s), w * math.cos(1.7 * t_s)
    vel = np.array([0.7 * weave_m * math.cos(0.7 * t_s), -0.5 * weave_m * math.sin(0.5 * t_s), 0.0])
    omega = np.array([2.1 * w * math.cos(2.1 * t_s), -1.7 * w * math.sin(1.7 * t_s), 0.0])
    return VehicleState(t_s=t_s, pos_ned_m=pos, vel_ned_mps=vel,
                        q_world_body=euler_to_quat(roll, pitch, yaw_rad), omega_body_radps=omega)


def observe(
    camera: PinholeCamera,
    pad_ned_m: FloatArray,
    pose: VehicleState,
    frame_id: int,
    rng: np.random.Generator,
    noise_px: float,
    n_clutter: int = 0,
    p_detect: float = 1.0,
    pad_size_m: float = 0.3,
) -> Detections:
    """One frame's candidates: the pad (if in view and detected) plus clutter, shuffled."""
    cands: list[Candidate] = []
    p_cam = camera.world_to_cam(pad_ned_m, pose.pos_ned_m, pose.R_world_body)
    size = camera.fx * pad_size_m / max(float(p_cam[2]), 0.1)
    if p_cam[2] > 0.1 and rng.random() < p_detect:
        uv = camera.project(p_cam) + rng.normal(0.0, noise_px, 2)
        if bool(camera.in_image(uv)):
            cands.append(Candidate(float(uv[0]), float(uv[1]), size, size, 1.0))
    for _ in range(n_clutter):
        u = rng.uniform(0.0, camera.width_px - 1.0)
        v = rng.uniform(0.0, camera.height_px - 1.0)
        cands.append(Candidate(u, v, size, size, float(rng.uniform(0.2, 1.0))))
    order = rng.permutation(len(cands))
    return Detections(t_s=pose.t_s, frame_id=frame_id, candidates=tuple(cands[i] for i in order))


@dataclass(frozen=True)
class Event:
    """One input to the bank in arrival order: a pose, or a frame arriving at ``t_s``."""

    t_s: float
    pose: VehicleState | None = None
    detections: Detections | None = None


def scenario(
    camera: PinholeCamera,
    truth: Truth,
    pad_down_m: float,
    rng: np.random.Generator,
    height_above_pad_m: float = 5.0,
    noise_px: float = 1.0,
    n_clutter: int = 0,
    p_detect: float = 1.0,
    latency_s: float = 0.0,
    pose_rate_hz: float = 100.0,
    dropouts: tuple[tuple[float, float], ...] = (),
    frame_every: int = 1,
) -> Iterator[Event]:
    """Poses at ``pose_rate_hz`` and frames at every ``frame_every``-th truth sample, in the
    order they arrive at the companion (a frame arrives ``latency_s`` after its capture)."""
    dt = float(truth.t_s[1] - truth.t_s[0])
    t_end = float(truth.t_s[-1])
    pending: list[tuple[float, Detections]] = []
    n_pose = math.floor(t_end * pose_rate_hz) + 1
    frame_k = 0

    def pad_at(t: float) -> FloatArray:
        i = min(int(t / dt), truth.t_s.size - 2)
        f = (t - truth.t_s[i]) / dt
        xy = (1 - f) * truth.state[i, :2] + f * truth.state[i + 1, :2]
        return np.array([xy[0], xy[1], pad_down_m])

    for ip in range(n_pose):
        t = ip / pose_rate_hz
        pose = vehicle_pose(t, pad_at(t), height_above_pad_m)
        # frames captured up to now
        while frame_k < truth.t_s.size and truth.t_s[frame_k] <= t + 1e-12:
            tf = float(truth.t_s[frame_k])
            if frame_k % frame_every == 0 and not any(a <= tf < b for a, b in dropouts):
                cap_pose = vehicle_pose(tf, pad_at(tf), height_above_pad_m)
                det = observe(camera, np.array([*truth.state[frame_k, :2], pad_down_m]),
                              cap_pose, frame_k, rng, noise_px, n_clutter, p_detect)
                pending.append((tf + latency_s, det))
            frame_k += 1
        yield Event(t, pose=pose)
        while pending and pending[0][0] <= t + 1e-12:
            yield Event(t, detections=pending.pop(0)[1])
