"""``companion bench tracker [--json] [--repeats N]``: the cost of one bank step.

The bank runs on synthetic frames with 20 candidates each (the pad and 19 clutter points
uniform over the image, 5 m above a pad moving at 0.5 m/s); after 2 s of warm-up (the pad's
track confirmed) each of ``repeats`` frames is timed as one ``EKFBank.step``. Figures are
medians (the machine is shared and noisy) in microseconds. ``bank_step_us`` is the compiled
path (``kernel.py``) when a C compiler is available, ``bank_step_numpy_us`` the same frames
through the numpy reference.
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np

from companion.profile import Profile, load_named_profile
from companion.tracking.bank import EKFBank
from companion.tracking.ekf import FrameGeometry, TargetEKF, inv2, predict_pixel
from companion.tracking.pose_history import FramePose
from companion.tracking.synth import ctrv_truth, scenario, vehicle_pose

WARMUP_S = 2.0
CANDIDATES = 20


def _time_steps(profile: Profile, n_clutter: int, repeats: int, compiled: bool = True
                ) -> tuple[list[int], list[int]]:
    """Per-step times (ns) and filter counts over ``repeats`` frames after the warm-up."""
    bank = EKFBank(profile, compiled=compiled)
    dt = 1.0 / profile.camera.rate_hz
    truth = ctrv_truth(WARMUP_S + (repeats + 1) * dt, dt, 0.5, 0.0, heading_rad=0.3)
    events = list(scenario(bank.camera, truth, bank.pad_down_m, np.random.default_rng(7),
                           noise_px=1.0, n_clutter=n_clutter))
    step_ns: list[int] = []
    tracks: list[int] = []
    for ev in events:
        if ev.pose is not None:
            bank.add_pose(ev.pose)
            continue
        assert ev.detections is not None
        t0 = time.perf_counter_ns()
        out = bank.step(ev.detections, ev.t_s)
        elapsed = time.perf_counter_ns() - t0
        if ev.t_s >= WARMUP_S and len(ev.detections.candidates) == n_clutter + 1:
            step_ns.append(elapsed)
            tracks.append(len(out.tracks))
    return step_ns, tracks


def bench_tracker(args: argparse.Namespace) -> dict[str, Any]:
    profile = load_named_profile(getattr(args, "profile", "paper"))
    repeats = max(1, int(getattr(args, "repeats", 200)))
    bank = EKFBank(profile)
    step_ns, tracks = _time_steps(profile, CANDIDATES - 1, repeats)
    one_ns, _ = _time_steps(profile, 0, repeats)
    numpy_ns, _ = _time_steps(profile, CANDIDATES - 1, repeats, compiled=False)
    dt = 1.0 / profile.camera.rate_hz
    pose_ns: list[int] = []
    for k in range(repeats):
        state = vehicle_pose(k * 0.01, np.zeros(3), 5.0)
        t0 = time.perf_counter_ns()
        bank.add_pose(state)
        pose_ns.append(time.perf_counter_ns() - t0)
    # one filter alone, the numpy reference: predict, measure, update (eq. 2, 4, 5-7)
    ekf = TargetEKF(bank.model, np.array([0.0, 0.0, 0.3, 0.5][: bank.model.n]),
                    np.eye(bank.model.n) * 0.01, 0.0)
    ekf_ns: list[int] = []
    for k in range(repeats):
        t = (k + 1) * dt
        pose = vehicle_pose(t, np.array([0.5 * t, 0.0, bank.pad_down_m]), 5.0)
        frame = FrameGeometry.of(bank.camera, FramePose(t, pose.pos_ned_m, pose.R_world_body))
        z = np.array([320.0, 240.0])
        t0 = time.perf_counter_ns()
        x_p, P_p = ekf.prior(t)
        pred = predict_pixel(bank.camera, x_p, bank.pad_down_m, frame)
        if pred is not None:
            S_inv = inv2(ekf.innovation_covariance(pred.H, P_p, bank.R))
            if S_inv is not None:
                ekf.update(t, x_p, P_p, z - pred.uv_px, pred.H, bank.R, S_inv)
        ekf_ns.append(time.perf_counter_ns() - t0)
    # the machine's speed at small numpy work, to read the figures above against
    a3 = np.eye(3)
    ref_ns = []
    for _ in range(2000):
        t0 = time.perf_counter_ns()
        a3 @ a3
        ref_ns.append(time.perf_counter_ns() - t0)
    arr = np.array(step_ns) / 1e3
    return {
        "profile": profile.name,
        "model": profile.tracker.model,
        "candidates_per_frame": CANDIDATES,
        "steps_timed": len(step_ns),
        "bank_step_us": round(float(np.median(arr)), 1),
        "bank_step_p90_us": round(float(np.percentile(arr, 90)), 1),
        "mean_filters": round(float(np.mean(tracks)), 2),
        "bank_step_1_candidate_us": round(float(np.median(one_ns)) / 1e3, 1),
        "bank_step_numpy_us": round(float(np.median(numpy_ns)) / 1e3, 1),
        "bank_path": "compiled" if bank.kernel is not None else "numpy (no C compiler)",
        "ekf_predict_update_us": round(float(np.median(ekf_ns)) / 1e3, 1),
        "add_pose_us": round(float(np.median(pose_ns)) / 1e3, 1),
        "numpy_matmul_3x3_us": round(float(np.median(ref_ns)) / 1e3, 2),
    }
