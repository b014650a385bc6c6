"""The companion's cores joined: detector → EKF bank → supervisor → planner → setpoint.

One object that both runners drive, so a landing that works in the lockstep simulator is the
same code on the drone: the simulator calls it from its loop, the service from its tasks, and
replay from a flight log. Pure: time comes in as arguments, no clock, no I/O.

Per position-loop period (``step``): the vehicle's reported state goes into the tracker's pose
history; each new frame's detections update the EKF bank (at the frame's capture time); the
planner replans (10 Hz) while the supervisor is in approach; the supervisor turns the operator
commands, the track, the plan and the contact into a clamped setpoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from companion.control.setpoint import ClampFlag
from companion.geometry import PinholeCamera
from companion.messages import Detections, VehicleState
from companion.mission.events import Command, State
from companion.mission.supervisor import StartMode, Supervisor, SupervisorInputs, SupervisorOutput
from companion.planning.receding import PlannerOutput, RecedingHorizonPlanner, TargetPrediction
from companion.planning.touchdown_guard import TouchdownGuard
from companion.profile import Profile
from companion.tracking.bank import BankOutput, EKFBank, TargetEstimate
from companion.tracking.models import singer_terms
from companion.tracking.pose_history import PoseError
from companion.vision.detect import PadDetector, make_detector


@dataclass(frozen=True)
class PipelineInputs:
    """Everything the cores read in one period; recorded for replay."""

    t_s: float
    vehicle: VehicleState | None
    detections: tuple[Detections, ...] = ()
    commands: tuple[Command, ...] = ()
    contact: bool = False
    link_ok: bool = True
    camera_ok: bool = True


@dataclass(frozen=True)
class PipelineOutput:
    """What the cores decided in one period."""

    t_s: float
    supervisor: SupervisorOutput
    estimate: TargetEstimate | None
    bank: BankOutput | None
    planner: PlannerOutput | None  # a new planner output this period, or None

    @property
    def state(self) -> State:
        return self.supervisor.state


@dataclass(frozen=True)
class DetectGate:
    """What the detector is told about a frame: the camera's height above the pad (None:
    unknown) and the pad's predicted pixel position (None: search the whole frame)."""

    height_m: float | None
    predicted_px: tuple[float, float] | None


def camera_height_above_pad_m(state: VehicleState, camera: PinholeCamera,
                              pad_down_m: float) -> float | None:
    """The camera's height above the pad's plane (for the detector's size gate, eq. 1)."""
    cam_down = float(state.pos_ned_m[2] + (state.R_world_body @ camera.t_body_cam_m)[2])
    h = pad_down_m - cam_down
    return h if h > 0.05 else None


def pixel_in_view(camera: PinholeCamera, p_cam: NDArray[np.float64]) -> tuple[float, float] | None:
    """The pixel of a camera-frame point (eq. 4) when it is more than 5 cm in front of the
    camera and inside the image, else None. Without lens distortion on floats: the operations
    of ``PinholeCamera.project`` and ``in_image``, without their NumPy calls (NaN fails every
    comparison there as here)."""
    if not camera.has_distortion and type(p_cam) is np.ndarray and p_cam.shape == (3,):
        x, y, z = p_cam.tolist()
        if z <= 0.05:
            return None
        u, v = camera.fx * (x / z) + camera.cx, camera.fy * (y / z) + camera.cy
        if not (-0.5 <= u <= camera.width_px - 0.5 and -0.5 <= v <= camera.height_px - 0.5):
            return None
        return u, v
    if p_cam[2] <= 0.05:
        return None
    uv = camera.project(p_cam)
    if not camera.in_image(uv):
        return None
    return float(uv[0]), float(uv[1])


def speed_change_decayed(change: tuple[NDArray[np.float64], NDArray[np.float64]], horizon_s: float,
                         decay_s: float | None) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The constant-acceleration speed change (½ a t², a t) over ``horizon_s`` turned into
    that of a Singer acceleration a·exp(−t/τ): a·τ·(t − τ(1 − e^(−t/τ))) and a·τ(1 − e^(−t/τ))
    (an acceleration the platform may already have stopped is not extrapolated in full)."""
    dp, dv = change
    t = horizon_s
    if decay_s is None or t <= 0.0:
        return dp, dv
    _, g, m = singer_terms(t, decay_s)  # V' = V + g·a, mean speed V + m·a
    a = dv / t
    return a * (m * t), a * g


class LandingPipeline:
    """The detector, the EKF bank, the planner and the supervisor of one flight."""

    def __init__(self, profile: Profile, *, start: StartMode = StartMode.GROUND,
                 detector: PadDetector | None = None, ground_down_m: float = 0.0) -> None:
        self.profile = profile
        self.camera = PinholeCamera.from_config(profile.camera)
        self.detector = detector if detector is not None else make_detector(
            self.camera, profile.pad, profile.detector)
        self.bank = EKFBank(profile)
        self.planner = RecedingHorizonPlanner(profile.planner, profile.safety, profile.pad)
        self.supervisor = Supervisor(profile, start=start, ground_down_m=ground_down_m)
        self.pad_down_m = -profile.pad.platform_height_m
        guard = profile.planner.descent_guard
        self.guard = None if guard is None else TouchdownGuard(guard, profile.safety)
        self._plan: PlannerOutput | None = None
        self._last: SupervisorOutput | None = None
        # the newest frame's detection (t_s, u, v) when it was that frame's only candidate
        self._lone: tuple[float, float, float] | None = None

    @property
    def state(self) -> State:
        return self.supervisor.state

    def detect(self, image: NDArray[np.uint8], t_s: float, frame_id: int,
               vehicle: VehicleState | None) -> Detections:
        """The pad candidates of one frame (the service runs this off the event loop).

        The search is gated by the pad's expected size at the camera's height (eq. 1) and, while
        a track is fresh, by the region around the pad's predicted pixel position; every
        ``detector.full_search_every_frames`` frames the whole frame is searched, so clutter that
        captured the track cannot hide the pad. With no fresh track the whole frame is searched
        every ``detector.untracked_full_search_every_frames`` frames, and in between only around
        the previous frame's detection when it was that frame's only candidate (fresher than
        ``roi_max_track_age_s``); else the whole frame.
        """
        return self.detect_gated(image, t_s, frame_id, self.detect_gate(t_s, frame_id, vehicle))

    def detect_gate(self, t_s: float, frame_id: int, vehicle: VehicleState | None) -> DetectGate:
        """The gates of :meth:`detect` for one frame: the part that reads the tracker. The
        service computes it on the event loop (where the tracker lives) and runs
        :meth:`detect_gated` in a worker thread."""
        if vehicle is None:
            return DetectGate(None, None)
        h = camera_height_above_pad_m(vehicle, self.camera, self.pad_down_m)
        cfg = self.profile.detector
        predicted = None
        if h is not None and frame_id % cfg.full_search_every_frames != 0:
            predicted = self.predicted_pixel(t_s, vehicle)
            lone = self._lone
            if predicted is None and lone is not None \
                    and frame_id % cfg.untracked_full_search_every_frames != 0 \
                    and 0.0 <= t_s - lone[0] <= cfg.roi_max_track_age_s:
                predicted = (lone[1], lone[2])
        return DetectGate(h, predicted)

    def detect_gated(self, image: NDArray[np.uint8], t_s: float, frame_id: int,
                     gate: DetectGate) -> Detections:
        """The detector alone, with gates from :meth:`detect_gate` (touches no tracker state)."""
        return self.detector.detect(image, t_s, frame_id, height_m=gate.height_m,
                                    predicted_px=gate.predicted_px)

    def predicted_pixel(self, t_s: float, vehicle: VehicleState) -> tuple[float, float] | None:
        """Where the primary track expects the pad in a frame taken at ``t_s`` (None: unknown,
        stale or out of view): seen from the pose the vehicle had then (the pose history the
        tracker measures frames with), ``vehicle`` when the history does not cover ``t_s``. A
        frame arrives the camera's latency after it was taken: the newest pose would move the
        search region by the attitude change since (0.3 pad sizes at 50 ms, docs/results.md)."""
        est = self.bank.predict_motion(t_s)
        if est is None or est.since_update_s > self.profile.detector.roi_max_track_age_s:
            return None
        try:
            pose = self.bank.poses.at(t_s)
            pos, R_wb = pose.pos_ned_m, pose.R_world_body
        except PoseError:
            pos, R_wb = vehicle.pos_ned_m, vehicle.R_world_body
        return pixel_in_view(self.camera, self.camera.world_to_cam(est.pos_ned_m, pos, R_wb))

    def prediction(self, t_s: float, now: TargetEstimate | None = None) -> TargetPrediction | None:
        """Eq. (20): the pad now and at t_s + t_f, from the primary track; the final point
        with the supervisor's
        :meth:`~companion.mission.supervisor.Supervisor.speed_change_over` the horizon (a
        platform speeding up or braking, which no motion model's state carries). ``now``: the
        bank's prediction to ``t_s`` when the caller has it already (the same estimate)."""
        horizon_s = self.profile.planner.horizon_s
        now = self.bank.predict(t_s) if now is None else now
        final = self.bank.predict_motion(t_s + horizon_s)
        if now is None or final is None:
            return None
        # a tracker with the acceleration state predicts the speed change itself (Singer decay)
        dp, dv = ((np.zeros(3), np.zeros(3)) if now.carries_accel
                  else speed_change_decayed(self.supervisor.speed_change_over(now, horizon_s),
                                            horizon_s, self.profile.planner.pad_accel_decay_s))
        return TargetPrediction(now.pos_ned_m, now.vel_ned_mps, final.pos_ned_m + dp,
                                final.vel_ned_mps + dv, now.heading_rad)

    def step(self, inputs: PipelineInputs) -> PipelineOutput:
        t = inputs.t_s
        vehicle = inputs.vehicle
        # the tracker: poses first, so each frame finds the pose at its capture time
        if vehicle is not None:
            self.bank.add_pose(vehicle)
        bank_out: BankOutput | None = None
        for dets in inputs.detections:
            bank_out = self.bank.step(dets, t)
            c = dets.candidates
            self._lone = ((dets.t_s, c[0].u_px, c[0].v_px) if len(c) == 1
                          and math.isfinite(c[0].u_px) and math.isfinite(c[0].v_px) else None)
        if not inputs.detections:
            bank_out = self.bank.step(None, t)
        est = self.bank.predict(t)

        # the planner: only while the supervisor asked for it (approach)
        pout: PlannerOutput | None = None
        last = self._last
        if last is not None and last.run_planner and vehicle is not None:
            pred = self.prediction(t, est)
            if pred is not None:
                pout = self.planner.step(t, vehicle.pos_ned_m, vehicle.vel_ned_mps, pred)
                self._plan = pout
        elif last is not None and last.state not in (State.APPROACH, State.FINAL) \
                and self._plan is not None:
            self.planner.reset()  # a new approach starts from scratch
            self._plan = None

        out = self.supervisor.step(
            SupervisorInputs(vehicle=vehicle, target=est, plan=self._plan,
                             contact=inputs.contact, link_ok=inputs.link_ok,
                             camera_ok=inputs.camera_ok, commands=inputs.commands),
            t,
        )
        out = self._guard_descent(out, vehicle, est)
        self._last = out
        return PipelineOutput(t, out, est, bank_out, pout)

    def _guard_descent(self, out: SupervisorOutput, vehicle: VehicleState | None,
                       est: TargetEstimate | None) -> SupervisorOutput:
        """Approach and final: the hard descent bound near the platform
        (:mod:`companion.planning.touchdown_guard`), after the supervisor's clamp (it only
        lowers the downward acceleration, so the clamp's limits still hold)."""
        if (self.guard is None or vehicle is None or out.setpoint is None
                or out.state not in (State.APPROACH, State.FINAL)):
            return out
        top_m = float(est.pos_ned_m[2]) if est is not None else self.pad_down_m
        vel_m = float(est.vel_ned_mps[2]) if est is not None else 0.0
        g = self.guard.apply(out.setpoint, vehicle.pos_ned_m, vehicle.vel_ned_mps, top_m, vel_m)
        if not g.limited:
            return out
        return replace(out, setpoint=g.setpoint,
                       setpoint_flags=out.setpoint_flags | {ClampFlag.VERTICAL_SPEED})
