"""The lockstep runner: one landing, image in the loop, far faster than real time.

Every position-loop period (100 Hz by default) the runner

1. hands the frames the world delivered (rendered at 50 Hz, stamped with their capture time,
   late by the camera latency) to the real pad detector, and the detections with the vehicle's
   reported pose to the EKF bank;
2. asks the supervisor what to do, with the operator commands of the scenario's script, the
   track and, in approach, the receding-horizon DDP planner's output (replanned at 10 Hz);
3. applies the supervisor's setpoint to the world for one period (1000 Hz inside).

Only the adapters differ from the service on the drone: the cores are the same objects.
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from companion.geometry import PinholeCamera
from companion.messages import VehicleState
from companion.mission.events import Command, State
from companion.mission.pipeline import LandingPipeline, PipelineInputs, PipelineOutput
from companion.mission.supervisor import StartMode
from companion.planning.receding import PlannerStatus
from companion.profile import Profile, load_named_profile
from companion.record.log import NAN3, FlightLog, PlanRecord
from companion.record.recorder import FlightRecorder
from companion.sim.contact import ContactOutcome
from companion.sim.platform import Platform
from companion.sim.render import RenderOptions
from companion.sim.result import (
    Outcome,
    PlannerStats,
    RunResult,
    SideBandExcess,
    Touchdown,
    TrackingStats,
)
from companion.sim.scenario import Scenario, ScriptPlayer, load_scenario, load_scenario_profile
from companion.sim.sensors import SensorConfig
from companion.sim.world import CameraFrame, VehicleInit, World, WorldConfig
from companion.tracking.bank import TargetEstimate

# What the companion sees of its own vehicle: an autopilot's state estimate (GPS/IMU fused), at
# 50 Hz with centimetre noise; the paper's GPS at 10 Hz feeds that estimator, not the companion.
DEFAULT_SENSORS = SensorConfig(
    position_rate_hz=50.0,
    position_noise_std_m=(0.01, 0.01, 0.01),
    velocity_noise_std_mps=(0.02, 0.02, 0.02),
    attitude_noise_std_deg=0.2,
)

@dataclass
class RunOutput:
    result: RunResult
    log: FlightLog
    frames_seen: int = 0
    detections: int = 0
    extra: dict[str, float] = field(default_factory=dict)


def world_config(scenario: Scenario, profile: Profile, sensors: SensorConfig) -> WorldConfig:
    """The world a scenario describes: the vehicle placed relative to the pad at t = 0.

    A ``hover`` start holds station relative to the platform: it moves with the platform's
    initial velocity, as a vehicle that has been following it would.
    """
    start = scenario.platform.start_ned_m
    rel = scenario.vehicle.start_relative_ned_m
    pad_down = -profile.pad.platform_height_m
    ground = scenario.vehicle.start == "ground"
    vel = (0.0, 0.0, 0.0)
    if not ground:
        v0 = Platform(scenario.platform, profile.pad.platform_height_m,
                      np.random.default_rng(0)).state(0.0).vel_ned_mps
        vel = (float(v0[0]), float(v0[1]), 0.0)
    init = VehicleInit(
        pos_ned_m=(start[0] + rel[0], start[1] + rel[1], 0.0 if ground else pad_down + rel[2]),
        vel_ned_mps=vel,
        yaw_deg=scenario.vehicle.yaw_deg,
        resting=ground,
        armed=not ground,
    )
    return WorldConfig(initial=init, platform=scenario.platform, wind=scenario.wind, sensors=sensors)


def run_scenario(
    scenario: Scenario,
    profile: Profile,
    *,
    seed: int | None = None,
    frame_sink: FrameSink | None = None,
    sensors: SensorConfig = DEFAULT_SENSORS,
    recorder: FlightRecorder | None = None,
) -> RunOutput:
    """Fly one scenario in the lockstep world; deterministic for (scenario, profile, seed).

    ``recorder`` (opened by the caller with the scenario's profile, ``scenario.apply_to``)
    records every pipeline step, the frames and the truth."""
    seed = scenario.seed if seed is None else seed
    wall0 = time.perf_counter()
    profile = scenario.apply_to(profile)
    world = World(profile, world_config(scenario, profile, sensors), seed, render=True,
                  render_options=RenderOptions(distractors=scenario.clutter.distractors))
    camera = world.camera
    start = StartMode(scenario.vehicle.start)
    pipeline = LandingPipeline(profile, start=start)
    if recorder is not None and (recorder.profile != profile or recorder.start is not start):
        raise ValueError("the recorder was opened with another profile or start mode than the "
                         "run's (open it with scenario.apply_to(profile))")

    def step(inputs: PipelineInputs) -> PipelineOutput:
        o = pipeline.step(inputs)
        if recorder is not None:
            recorder.period(inputs, o)
        return o
    script = ScriptPlayer(scenario.script)
    band = profile.planner.constraints.side_band_m
    excess = SideBandExcess(band) if band is not None else None

    log = FlightLog(side_band_m=band, scenario=scenario.name)
    state = world.truth()
    frames: tuple[CameraFrame, ...] = ()
    platform = world.platform.state(0.0)
    solve_times: list[float] = []
    failures = 0
    land_t: float | None = None
    touchdown_t: float | None = None
    peak_accel = 0.0
    pos_err2: list[float] = []
    head_err2: list[float] = []
    n_frames = n_dets = 0
    outcome: Outcome | None = None
    reason = "timeout"
    touchdown: Touchdown | None = None
    t = world.t_s

    def record(o: PipelineOutput) -> None:
        for tr in o.supervisor.transitions:
            log.transitions.append((tr.t_s, tr.from_state.value, tr.to_state.value, tr.reason.value))

    while t < scenario.duration_s - 1e-9:
        # 1. perception: frames captured during a dropout never reach the detector
        live = [f for f in frames if not scenario.camera.dropped(f.t_s)]
        dets = tuple(pipeline.detect(f.image, f.t_s, f.frame_id, state) for f in live)
        n_frames += len(live)
        n_dets += sum(len(d.candidates) for d in dets)
        # 2. the cores
        po = step(PipelineInputs(
            t_s=t, vehicle=state, detections=dets, commands=script.step(t, pipeline.state),
            contact=world.resting and world.touchdown is not None))
        out, est = po.supervisor, po.estimate
        record(po)
        for tr in out.transitions:  # an abort's reason is its cause, not how it ended
            if tr.to_state is State.ABORTING:
                reason = "abort: " + tr.reason.value
        pout = po.planner
        if pout is not None and pout.solve is not None:
            solve_times.append(pout.solve.solve_time_s)
            failures += pout.status is PlannerStatus.SOLVE_FAILED
            if pout.plan is not None and pout.status is not PlannerStatus.SOLVE_FAILED:
                log.plans.append(PlanRecord(pout.plan_t0_s, pout.plan_t0_s + pout.plan.times_s,
                                            pout.plan.states[0:3, :].T.copy(), pout.latched))
        if land_t is None and any(cr.command is Command.LAND and cr.accepted
                                  for cr in out.command_results):
            land_t = t

        # 3. the world
        command = out.setpoint if out.motors_armed else None
        ws = world.step(command, t)
        t = ws.t_s
        truth, platform = ws.truth, ws.platform
        accel = (np.asarray(command.accel_ned_mps2, dtype=np.float64) if command is not None
                 else np.zeros(3))
        if out.state in (State.APPROACH, State.FINAL):
            peak_accel = max(peak_accel, float(math.hypot(accel[0], accel[1])))
            if excess is not None:
                excess.update(truth.pos_ned_m.tolist(), platform.pos_ned_m.tolist(), platform.yaw_rad)
        if est is not None:
            pos_err2.append(float(np.sum((est.pos_ned_m[:2] - platform.pos_ned_m[:2]) ** 2)))
            dpsi = math.remainder(est.heading_rad - platform.yaw_rad, 2 * math.pi)
            if platform.speed_mps >= 0.3:
                head_err2.append(dpsi * dpsi)
        log.t_s.append(t)
        log.vehicle_true_ned_m.append(tuple(truth.pos_ned_m))
        log.vehicle_est_ned_m.append(tuple(ws.state.pos_ned_m))
        log.pad_true_ned_m.append(tuple(platform.pos_ned_m))
        log.pad_true_yaw_rad.append(platform.yaw_rad)
        log.pad_est_ned_m.append(tuple(est.pos_ned_m) if est is not None else NAN3)
        log.pad_est_yaw_rad.append(est.heading_rad if est is not None else math.nan)
        log.accel_cmd_ned_mps2.append(tuple(accel))
        log.state.append(out.state.value)
        if frame_sink is not None:
            for frame, d in zip(live, dets, strict=True):
                frame_sink.add(frame, d, est, camera, state)
        if recorder is not None:
            for frame, d in zip(live, dets, strict=True):
                recorder.frame(frame.image, frame.t_s, d, est, state)
            recorder.truth(t, truth, platform)
        state, frames = ws.state, ws.frames

        if ws.touchdown is not None and touchdown is None:
            td = ws.touchdown
            touchdown = Touchdown(
                pad_offset_m=td.offset_m,
                vertical_speed_mps=max(0.0, td.vertical_speed_mps),
                relative_horizontal_speed_mps=td.horizontal_speed_mps,
                tilt_deg=td.tilt_deg,
            )
            touchdown_t = td.t_s
            outcome = Outcome.LANDED if td.outcome is ContactOutcome.LANDED else Outcome.CRASHED
            reason = td.reason
            # let the supervisor see the contact and cut the motors, then stop
            record(step(PipelineInputs(t_s=t, vehicle=ws.state, contact=True)))
            break
        if out.state is State.ABORT_HOLD:
            outcome = Outcome.ABORTED
            break

    if outcome is None:
        outcome, reason = Outcome.TIMEOUT, f"timeout in {pipeline.state.value}"
    result = RunResult(
        scenario=scenario.name,
        seed=seed,
        outcome=outcome,
        reason=reason,
        sim_time_s=t,
        wall_time_s=time.perf_counter() - wall0,
        touchdown=touchdown,
        time_to_land_s=(touchdown_t - land_t
                        if touchdown_t is not None and land_t is not None else None),
        max_side_band_excess_m=excess.value if excess is not None else None,
        peak_horizontal_accel_mps2=peak_accel if land_t is not None else None,
        tracking=TrackingStats(
            position_rmse_m=math.sqrt(float(np.mean(pos_err2))) if pos_err2 else None,
            heading_rmse_deg=math.degrees(math.sqrt(float(np.mean(head_err2)))) if head_err2 else None,
        ),
        planner=PlannerStats.from_solves(solve_times, failures),
    )
    return RunOutput(result, log, n_frames, n_dets)


class FrameSink:
    """Writes the onboard frames with the detections and the tracked pad drawn on them."""

    def __init__(self, path: str | Path, width_px: int, height_px: int, fps: float) -> None:
        import cv2

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter.fourcc(*"mp4v"), fps,
                                       (width_px, height_px))
        if not self._writer.isOpened():
            raise OSError(f"{self.path}: cannot open a video writer")
        self.frames = 0

    def add(self, frame: CameraFrame, dets: object, est: TargetEstimate | None,
            camera: PinholeCamera, state: VehicleState) -> None:
        import cv2

        img = cv2.cvtColor(frame.image, cv2.COLOR_GRAY2BGR)
        for c in getattr(dets, "candidates", ()):
            x0, y0 = round(c.u_px - c.width_px / 2), round(c.v_px - c.height_px / 2)
            x1, y1 = round(c.u_px + c.width_px / 2), round(c.v_px + c.height_px / 2)
            cv2.rectangle(img, (x0, y0), (x1, y1), (0, 0, 255), 1)
        if est is not None:
            p_cam = camera.world_to_cam(est.pos_ned_m, state.pos_ned_m, state.R_world_body)
            if p_cam[2] > 0.05:
                u, v = camera.project(p_cam)
                if camera.in_image(np.array([u, v])):
                    cv2.circle(img, (round(u), round(v)), 6, (0, 255, 0), 2)
                    d = np.array([math.cos(est.heading_rad), math.sin(est.heading_rad), 0.0])
                    q_cam = camera.world_to_cam(est.pos_ned_m + 0.3 * d, state.pos_ned_m,
                                                state.R_world_body)
                    if q_cam[2] > 0.05:
                        u2, v2 = camera.project(q_cam)
                        cv2.arrowedLine(img, (round(u), round(v)), (round(u2), round(v2)),
                                        (0, 255, 0), 2, tipLength=0.3)
        cv2.putText(img, f"t={frame.t_s:5.2f}s", (8, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5,
                    (255, 255, 0), 1)
        self._writer.write(img)
        self.frames += 1

    def close(self) -> None:
        self._writer.release()


def simulate_command(args: argparse.Namespace) -> int:
    """``companion simulate``: one run, writing result.json, summary.png and (--video) the video."""
    import cv2

    from companion.record.plot import summary_figure

    cv2.setNumThreads(1)  # the image-in-the-loop run on one core
    scenario_path = args.scenario or "paper_unconstrained"
    scenario = load_scenario(scenario_path)
    if args.duration_s is not None:
        scenario = scenario.model_copy(update={"duration_s": args.duration_s})
    profile = (load_named_profile(args.profile) if args.profile
               else load_scenario_profile(scenario, scenario_path))
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    sink = (FrameSink(out_dir / "onboard.mp4", profile.camera.width_px, profile.camera.height_px,
                      profile.camera.rate_hz) if args.video else None)
    recorder = FlightRecorder(out_dir / "flight.mcap", scenario.apply_to(profile),
                              start=StartMode(scenario.vehicle.start), scenario=scenario.name,
                              seed=scenario.seed if args.seed is None else args.seed)
    try:
        run = run_scenario(scenario, profile, seed=args.seed, frame_sink=sink, recorder=recorder)
    finally:
        recorder.close()
        if sink is not None:
            sink.close()
    run.result.write(out_dir / "result.json")
    summary_figure(run.log, out_dir / "summary.png")
    r = run.result
    td = (f"pad offset {r.touchdown.pad_offset_m:.3f} m, vertical {r.touchdown.vertical_speed_mps:.2f} m/s"
          if r.touchdown else "no touchdown")
    print(f"{r.scenario} seed {r.seed}: {r.outcome.value if r.outcome else 'error'} ({r.reason}); "
          f"{td}; sim {r.sim_time_s:.1f} s in {r.wall_time_s:.1f} s wall "
          f"({r.sim_time_s / max(r.wall_time_s, 1e-9):.1f}x real time)")
    print(f"wrote {out_dir / 'result.json'}, {out_dir / 'summary.png'}, {out_dir / 'flight.mcap'}"
          + (f", {out_dir / 'onboard.mp4'}" if sink else ""))
    return 0 if r.outcome is Outcome.LANDED else 1
