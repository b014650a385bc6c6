"""Mission profile: everything a flight needs, validated once at the edge, then frozen.

A profile is a YAML file (``mission_profiles/*.yaml``) read by :func:`load_profile`. Every model
forbids unknown keys, checks types, ranges and finiteness, and the whole profile is checked for
physical sense (the rotors can lift the vehicle, the camera sees something, ...). Errors come out
as :class:`ProfileError` naming the file, the key path and the reason.

Units are SI and carry their unit in the key name. Frames: NED world, FRD body, OpenCV camera.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)

GRAVITY_MPS2 = 9.80665


def _finite(x: float) -> float:
    if not math.isfinite(x):
        raise ValueError("must be a finite number")
    return x


Finite = Annotated[float, AfterValidator(_finite)]
Pos = Annotated[float, AfterValidator(_finite), Field(gt=0.0)]
NonNeg = Annotated[float, AfterValidator(_finite), Field(ge=0.0)]
Vec3 = tuple[Finite, Finite, Finite]
PosVec3 = tuple[Pos, Pos, Pos]
NonNegVec3 = tuple[NonNeg, NonNeg, NonNeg]


class Model(BaseModel):
    """Base of every configuration model: strict keys, frozen, finite numbers."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Airframe(Model):
    """The multicopter: rigid body, rotors and their geometry."""

    mass_kg: Pos
    arm_length_m: Pos = Field(description="rotor centre distance from the centre of mass")
    inertia_kgm2: PosVec3 = Field(description="principal moments about body x, y, z (FRD)")
    k_f_n_per_rad2ps2: Pos = Field(description="rotor thrust k_F: T = k_F ω²")
    k_m_nm_per_rad2ps2: Pos = Field(description="rotor drag torque k_M: τ = k_M ω²")
    motor_time_constant_s: Pos = Field(le=1.0)
    rotor_speed_min_radps: NonNeg
    rotor_speed_max_radps: Pos
    configuration: Literal["+", "x"]
    linear_drag_n_per_mps: NonNegVec3 = (0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _physically_possible(self) -> Airframe:
        if self.rotor_speed_min_radps >= self.rotor_speed_max_radps:
            raise ValueError("rotor_speed_min_radps must be below rotor_speed_max_radps")
        weight_n = self.mass_kg * GRAVITY_MPS2
        max_thrust_n = 4.0 * self.k_f_n_per_rad2ps2 * self.rotor_speed_max_radps**2
        if max_thrust_n <= weight_n:
            raise ValueError(
                f"the rotors cannot lift the vehicle: 4·k_F·ω_max² = {max_thrust_n:.3g} N "
                f"≤ weight {weight_n:.3g} N"
            )
        if max_thrust_n < 1.3 * weight_n:
            raise ValueError(
                f"thrust-to-weight {max_thrust_n / weight_n:.2f} leaves no control margin "
                "(at least 1.3 is needed)"
            )
        min_thrust_n = 4.0 * self.k_f_n_per_rad2ps2 * self.rotor_speed_min_radps**2
        if min_thrust_n >= weight_n:
            raise ValueError("rotor_speed_min_radps gives more thrust than the weight: cannot descend")
        return self

    @property
    def hover_rotor_speed_radps(self) -> float:
        """ω_h: the rotor speed at which four rotors carry the weight."""
        return math.sqrt(self.mass_kg * GRAVITY_MPS2 / (4.0 * self.k_f_n_per_rad2ps2))

    @property
    def thrust_to_weight(self) -> float:
        return 4.0 * self.k_f_n_per_rad2ps2 * self.rotor_speed_max_radps**2 / (
            self.mass_kg * GRAVITY_MPS2
        )


class Camera(Model):
    """The downward camera. Intrinsics are either given or derived from the field of view (eq. 11)."""

    width_px: int = Field(gt=0, le=8192)
    height_px: int = Field(gt=0, le=8192)
    fov_x_deg: Pos | None = Field(default=None, lt=179.0)
    fov_y_deg: Pos | None = Field(default=None, lt=179.0)
    fx_px: Pos | None = None
    fy_px: Pos | None = None
    cx_px: Finite | None = None
    cy_px: Finite | None = None
    distortion: tuple[Finite, ...] = Field(
        default=(0.0, 0.0, 0.0, 0.0, 0.0), description="OpenCV k1 k2 p1 p2 k3"
    )
    mount_position_body_m: Vec3 = (0.0, 0.0, 0.0)
    mount_rpy_deg: Vec3 = Field(
        default=(0.0, 0.0, 0.0),
        description="rotation of the camera from straight down (image top = body forward)",
    )
    rate_hz: Pos = Field(default=50.0, le=1000.0)
    latency_s: NonNeg = Field(default=0.0, le=1.0)

    @model_validator(mode="after")
    def _intrinsics(self) -> Camera:
        if len(self.distortion) != 5:
            raise ValueError("distortion must have 5 entries: k1 k2 p1 p2 k3")
        if self.fx_px is None and self.fov_x_deg is None:
            raise ValueError("give either fx_px or fov_x_deg")
        if self.fy_px is None and self.fov_y_deg is None and self.fov_x_deg is None:
            raise ValueError("give either fy_px or fov_y_deg")
        for name in ("cx_px", "cy_px"):
            value = getattr(self, name)
            limit = self.width_px if name == "cx_px" else self.height_px
            if value is not None and not 0.0 <= value <= limit:
                raise ValueError(f"{name} = {value} lies outside the image")
        return self

    @property
    def fx(self) -> float:
        if self.fx_px is not None:
            return self.fx_px
        assert self.fov_x_deg is not None
        return self.width_px / (2.0 * math.tan(math.radians(self.fov_x_deg) / 2.0))  # eq. (11)

    @property
    def fy(self) -> float:
        if self.fy_px is not None:
            return self.fy_px
        if self.fov_y_deg is not None:
            return self.height_px / (2.0 * math.tan(math.radians(self.fov_y_deg) / 2.0))
        return self.fx  # square pixels

    @property
    def cx(self) -> float:
        return self.cx_px if self.cx_px is not None else (self.width_px - 1) / 2.0

    @property
    def cy(self) -> float:
        return self.cy_px if self.cy_px is not None else (self.height_px - 1) / 2.0


class Pad(Model):
    """The landing pad and the platform top it sits on."""

    size_m: Pos = Field(description="outer diameter of the pad's circle (or side of a square tag)")
    pattern: Literal["h_circle", "image", "aruco", "apriltag"] = "h_circle"
    image_path: str | None = Field(default=None, description="pad artwork when pattern = image")
    fiducial_dictionary: str = "DICT_APRILTAG_36h11"
    fiducial_id: int = Field(default=0, ge=0)
    platform_height_m: NonNeg = Field(description="height of the platform top above the ground")
    platform_length_m: Pos = Field(description="platform top extent along its heading")
    platform_width_m: Pos = Field(description="platform top extent across its heading")

    @model_validator(mode="after")
    def _fits(self) -> Pad:
        if self.pattern == "image" and not self.image_path:
            raise ValueError("pattern 'image' needs image_path")
        if self.size_m > min(self.platform_length_m, self.platform_width_m):
            raise ValueError("the pad is larger than the platform top")
        return self


class Target(Model):
    """What we know of the platform's motion."""

    expected_speed_mps: NonNeg = Field(le=100.0)
    speed_known: bool = False
    max_speed_mps: Pos = Field(default=20.0, le=100.0)
    max_turn_rate_dps: NonNeg = Field(default=30.0, le=360.0)


class Tracker(Model):
    """EKF bank (eq. 2–13); see docs/tracker.md for the meaning and tuning of each number.

    Process noise: each ``*_noise_*`` is the square root of a continuous white-noise intensity
    on a state's derivative (q = value²): heading rate in rad/√s, speed rate in m/s^1.5,
    turn-rate rate in rad/s^1.5, and an unmodelled horizontal velocity in m/√s.
    """

    model: Literal["known_speed", "estimated_speed", "turn_rate", "turn_rate_accel"] = "estimated_speed"
    max_filters: int = Field(default=3, ge=1, le=10)
    max_buffered_measurements: int = Field(default=20, ge=1, le=200)
    pixel_noise_px: Pos = 2.0
    pixel_noise_size_fraction: NonNeg = Field(
        default=0.0, le=1.0,
        description="extra pixel noise σ as a fraction of the pad's expected size in the image "
        "(close to the pad the detector's box, and its centre, jitter by a few % of its size)",
    )
    max_pad_image_fraction: Pos | None = Field(
        default=None, le=10.0,
        description="frames in which the pad's expected size exceeds this fraction of the "
        "image's height are not used (the pad is cut by the border and the detector's box is "
        "biased); None: all frames",
    )
    gate_probability: float = Field(default=0.997, gt=0.5, lt=1.0)
    accel_noise_mps2: Pos = 0.05
    jerk_noise_mps3: Pos = Field(
        default=0.5, description="turn_rate_accel: the along-track acceleration's white noise, "
        "m/s^2.5 (Singer: √(2σ_a²/τ) for accelerations of σ_a)")
    accel_decay_s: Pos = Field(
        default=2.0, le=60.0, description="turn_rate_accel: time constant τ of the acceleration "
        "state (ȧ = −a/τ + w): an unmeasured acceleration decays")
    init_accel_std_mps2: Pos = Field(
        default=1.0, description="turn_rate_accel: σ of a new filter's acceleration (starts at 0)")
    heading_rate_noise_radps: Pos = 0.05
    turn_rate_noise_radps2: Pos = 0.05
    velocity_noise_mps: NonNeg = 0.01
    init_min_measurements: int = Field(default=5, ge=2, le=100)
    init_agreement_m: Pos = 0.3
    init_window_s: Pos = 0.5
    confirm_updates: int = Field(default=10, ge=1, le=1000)
    drop_position_std_m: Pos = 3.0
    drop_unmeasured_s: Pos = 3.0
    confident_position_std_m: Pos = 0.15
    pose_history_s: Pos = Field(default=1.0, le=10.0)
    pose_max_extrapolation_s: NonNeg = Field(default=0.03, le=1.0)

    @model_validator(mode="after")
    def _consistent(self) -> Tracker:
        if self.confident_position_std_m >= self.drop_position_std_m:
            raise ValueError("confident_position_std_m must be below drop_position_std_m")
        if self.init_min_measurements > self.max_buffered_measurements:
            raise ValueError("init_min_measurements exceeds max_buffered_measurements")
        return self


class Constraints(Model):
    """Exterior quadratic penalties (eq. 33–37); None switches one off."""

    side_band_m: Pos | None = None
    side_band_weight: Pos = 8.0
    floor_enabled: bool = Field(
        default=True, description="stay above the platform top until horizontally over the pad"
    )
    floor_weight: Pos = 1.0e5
    floor_margin_m: NonNeg = 0.1
    max_speed_mps: Pos | None = None
    speed_weight: Pos = 100.0
    max_accel_mps2: Pos | None = None
    accel_weight: Pos = 100.0
    max_descent_mps: Pos | None = 0.5
    descent_weight: Pos = 100.0
    descent_zone_m: Pos = 1.0
    max_tilt_deg: Pos | None = Field(
        default=None, lt=90.0,
        description="thrust cone: |a_h| <= (g - a_D)·tan(max tilt), couples sideways and descent",
    )
    max_thrust_mps2: Pos | None = Field(
        default=None, description="thrust cone: |g·e_D - a| <= this (specific thrust, m/s²)"
    )
    min_thrust_mps2: Pos | None = Field(
        default=None, description="thrust cone: |g·e_D - a| >= this (the rotors' idle)"
    )
    thrust_weight: Pos = 1.0e4

    @model_validator(mode="after")
    def _thrust_range(self) -> Constraints:
        lo, hi = self.min_thrust_mps2, self.max_thrust_mps2
        if hi is not None and hi <= GRAVITY_MPS2:
            raise ValueError(f"max_thrust_mps2 {hi} cannot hover (g = {GRAVITY_MPS2} m/s²)")
        if lo is not None and lo >= GRAVITY_MPS2:
            raise ValueError(f"min_thrust_mps2 {lo} cannot hover (g = {GRAVITY_MPS2} m/s²)")
        return self


class DescentGuard(Model):
    """The hard bound on the descent near the platform, outside the optimiser
    (companion/planning/touchdown_guard.py): the DDP's ``max_descent`` is an exterior penalty
    (eq. 33–34) and can be exceeded; every approach and final setpoint is limited so that the
    vertical speed relative to the platform stays below √(v_td² + 2·b·h) at height h above the
    platform top, v_td = ``touchdown_speed_fraction`` × ``safety.touchdown_max_vertical_speed_mps``."""

    touchdown_speed_fraction: float = Field(default=0.8, gt=0.0, le=1.0)
    braking_mps2: Pos = Field(
        default=1.0, description="the deceleration the envelope assumes (≤ safety.max_vertical_accel_mps2)"
    )
    gain_per_s: Pos = Field(default=3.0, le=100.0, description="vertical-speed error gain")


class Planner(Model):
    """Receding-horizon DDP (eq. 14–37)."""

    horizon_s: Pos = Field(default=1.0, le=60.0)
    n_steps: int = Field(default=100, ge=1, le=2000)
    replan_rate_hz: Pos = Field(default=10.0, le=1000.0)
    apply_fraction: float = Field(default=0.1, gt=0.0, le=1.0)
    terminal_weights: tuple[NonNeg, NonNeg, NonNeg, NonNeg, NonNeg, NonNeg] = Field(
        default=(100.0, 100.0, 100.0, 50.0, 50.0, 0.0),
        description="terminal Q_w(t_f): position NED, velocity NED relative to the pad (eq. 53)",
    )
    running_weights: tuple[NonNeg, NonNeg, NonNeg, NonNeg, NonNeg, NonNeg] = (0.0,) * 6
    control_weights: PosVec3 = (40.0, 40.0, 400.0)
    line_search: Literal["backtracking", "fixed"] = "backtracking"
    step_size: float = Field(default=0.8, gt=0.0, le=1.0)
    max_rollouts: int = Field(default=40, ge=1, le=1000)
    max_iterations: int = Field(default=20, ge=1, le=1000)
    tolerance: Pos = 1e-9
    latch_tolerance_m: PosVec3 = (0.061, 0.061, 0.061)
    constraints: Constraints = Constraints()
    pad_accel_decay_s: Pos | None = Field(
        default=None, le=60.0,
        description="the pad's speed change (control.pad_accel_feedforward) extrapolated over the "
        "horizon as a Singer acceleration a·exp(−t/τ) with this τ; None: held constant")
    descent_guard: DescentGuard | None = Field(
        default=DescentGuard(), description="None: no hard descent bound outside the optimiser")
    codegen: Literal["auto", "compiled", "fallback"] = Field(
        default="auto",
        description="auto: compiled C when a compiler is present, else CasADi's virtual machine",
    )
    codegen_cache_dir: str | None = Field(
        default=None, description="None: $COMPANION_CACHE_DIR/planner or ~/.cache/companion/planner"
    )

    @property
    def dt_s(self) -> float:
        return self.horizon_s / self.n_steps


class ControlGains(Model):
    """Position (eq. 38–40) and attitude (eq. 47–49) loops."""

    position_rate_hz: Pos = 100.0
    attitude_rate_hz: Pos = 1000.0
    chase_kp: PosVec3 = (1.5, 1.5, 2.0)
    chase_kd: PosVec3 = (2.0, 2.0, 2.5)
    chase_ki: NonNegVec3 = (0.1, 0.1, 0.2)
    chase_integral_limit_m_s: Pos = 2.0
    chase_max_accel_mps2: Pos = Field(
        default=2.5,
        description="horizontal acceleration of the hover chase (tilt, and so camera swing)",
    )
    attitude_kp: PosVec3 = Field(description="roll, pitch, yaw proportional gains (rad/s per rad)")
    attitude_kd: PosVec3 = Field(description="roll, pitch, yaw derivative gains (rad/s per rad/s)")
    chase_offset_m: Vec3 = Field(
        default=(-1.5, 0.0, -2.0),
        description="hover-chase station relative to the pad, in the pad's heading frame (x ahead)",
    )
    pva_kp: PosVec3 = Field(
        default=(1.5, 1.5, 2.0),
        description="PVA setpoint mode: position error gain, NED (m/s² per m)",
    )
    pva_kd: PosVec3 = Field(
        default=(2.5, 2.5, 3.0),
        description="PVA setpoint mode: velocity error gain, NED (m/s² per m/s)",
    )
    drag_feedforward: bool = Field(
        default=False,
        description="acceleration setpoints: add the airframe's linear drag at the vehicle's "
        "velocity (airframe.linear_drag_n_per_mps / mass), so a fast chase does not lag",
    )
    pad_accel_feedforward: bool = Field(
        default=False,
        description="chase: feed the pad's acceleration (the tracker's velocity, differentiated "
        "and low-passed) forward, and move the station with the offset's turn",
    )
    pad_accel_filter_s: Pos = Field(
        default=0.3, le=10.0, description="time constant of the pad-acceleration low-pass"
    )
    pad_speed_change_filter_s: Pos = Field(
        default=0.6, le=10.0,
        description="time constant of the pad's rate of change of speed, extrapolated over the "
        "planner's horizon (pad_accel_feedforward)",
    )
    chase_tilt_compensation: bool = Field(
        default=False,
        description="chase: shift the station by height × a_pad / g towards the pad's "
        "acceleration, so the tilt that acceleration needs keeps the pad where the offset puts it",
    )


class Safety(Model):
    """Limits every setpoint is clamped to, and what counts as a good touchdown."""

    max_tilt_deg: Pos = Field(default=30.0, lt=80.0)
    max_horizontal_accel_mps2: Pos = 5.0
    max_vertical_accel_mps2: Pos = 3.0
    max_horizontal_speed_mps: Pos = 20.0
    max_climb_mps: Pos = 3.0
    max_descent_mps: Pos = 1.5
    min_altitude_m: NonNeg = Field(default=0.5, description="over ground, outside the final descent")
    max_altitude_m: Pos = 30.0
    touchdown_max_vertical_speed_mps: Pos = 1.0
    touchdown_max_relative_speed_mps: Pos = 0.5
    touchdown_max_tilt_deg: Pos = 15.0
    touchdown_max_offset_m: Pos = Field(default=0.2, description="from the pad centre")
    abort_climb_m: Pos = 2.0

    @model_validator(mode="after")
    def _consistent(self) -> Safety:
        if self.min_altitude_m >= self.max_altitude_m:
            raise ValueError("min_altitude_m must be below max_altitude_m")
        return self


class AutopilotLink(Model):
    """How setpoints reach the flight controller."""

    kind: Literal["px4", "ardupilot", "custom"]
    connection: str = "udpin://0.0.0.0:14540"
    setpoint: Literal["acceleration", "pva"] = "acceleration"
    setpoint_rate_hz: Pos = Field(default=50.0, le=1000.0)
    deadman_s: Pos = Field(
        default=0.2, le=5.0,
        description="no setpoint for this long while offboard: hold (docs/sitl.md: + 10 ms "
        "check + the command's trip, within 0.3 s of the control loop stopping)")
    offboard_loss_timeout_s: float | None = Field(
        default=1.0, ge=0.1, le=5.0,
        description="set on connect (PARAM_SET, confirmed by PARAM_VALUE): how long the autopilot "
        "flies the last setpoint after the companion dies before its own failsafe (PX4 "
        "COM_OF_LOSS_T: s, 0-60, default 1.0 -> Hold; ArduPilot GUID_TIMEOUT: s, 0.1-5, default 3 "
        "-> brake); null: leave the autopilot's value (docs/sitl.md)")
    takeoff_altitude_m: Pos = 3.0
    command_timeout_s: Pos = 1.0
    command_retries: int = Field(default=3, ge=0, le=20)
    custom_attitude_rate_hz: Pos = Field(
        default=100.0, le=1000.0,
        description="kind custom: the companion's attitude loop over MAVLink (a PX4 applies "
        "actuator setpoints at its own rate; the mock at its 10 ms step)")

    @model_validator(mode="after")
    def _deadman_first(self) -> AutopilotLink:
        # a stalled companion is caught by its own dead-man (a commanded hold) before the
        # autopilot's offboard-loss failsafe, which is for a companion that is gone
        t = self.offboard_loss_timeout_s
        if t is not None and t <= self.deadman_s:
            raise ValueError(f"offboard_loss_timeout_s ({t:g} s) must be longer than deadman_s "
                             f"({self.deadman_s:g} s)")
        return self


class Supervisor(Model):
    """Thresholds of the landing supervisor (companion/mission/supervisor.py, docs/supervisor.md)."""

    takeoff_tolerance_m: Pos = Field(default=0.15, description="height error at which takeoff ends")
    settled_speed_mps: Pos = Field(default=0.3, description="speed below which a climb has ended")
    min_confidence: float = Field(default=0.5, ge=0.0, le=1.0, description="tracker confidence")
    max_position_std_m: Pos = Field(
        default=1.0, description="a track with a larger position std is too uncertain: abort"
    )
    track_lost_after_s: Pos = Field(default=1.0, description="no measurement for this long: lost")
    final_blind_s: Pos = Field(
        default=1.5, description="in the final descent the pad may be out of view this long"
    )
    envelope_margin_mps: NonNeg = Field(
        default=0.5, description="the platform must be this much slower than the vehicle's limit"
    )
    no_pad_check_height_m: Pos = Field(
        default=0.5, description="below this height above the pad, descend only over the platform"
    )
    no_pad_check_horizon_s: Pos = Field(
        default=1.0, le=10.0, description="the no-pad check extrapolates the touchdown point at "
        "most this far ahead (a vehicle resting on the pad before the contact is reported "
        "descends at sensor noise: height / descent would reach a minute)")
    plan_max_age_s: Pos = Field(default=0.5, description="approach: newest plan older: failed")
    final_overrun_s: Pos = Field(
        default=1.0, description="final: no contact this long after the latched plan ends: failed"
    )
    final_press_m: NonNeg = Field(
        default=0.2, description="after the latched plan: aim this far below the pad top"
    )
    touchdown_settle_s: Pos = Field(default=0.5, description="touchdown to landed")


class Detector(Model):
    """The pad detector: size-gated Haar cascade search (eq. 1) or a fiducial (ArUco, AprilTag)."""

    cascade_path: str | None = Field(
        default=None, description="OpenCV cascade XML; None: the shipped cascade for the H pad"
    )
    size_margin_px: NonNeg = Field(default=6.0, description="k of the paper: a±k, b±k pixels")
    size_margin_fraction: NonNeg = Field(
        default=0.25, le=0.9, description="extra margin as a fraction of a and b (tilt, height error)"
    )
    size_margin_fraction_below: NonNeg | None = Field(
        default=None, le=0.9,
        description="the margin's fraction below a and b (None: size_margin_fraction); a pad near "
        "the edge of a 30°-tilted view is farther than the height and seen as small as 0.52 a",
    )
    scale_factor: float = Field(
        default=1.1, gt=1.0, le=2.0,
        description="window growth between the scales of a full search (no height known)",
    )
    gated_scale_factor: float = Field(
        default=1.2, gt=1.0, le=2.0,
        description="window growth between the scales searched inside the eq. (1) gate",
    )
    min_neighbors: int = Field(default=2, ge=0, le=100)
    max_candidates: int = Field(default=20, ge=1, le=200)
    roi_size_factor: Pos = Field(
        default=0.75, description="half-side of the search region around a predicted pad, in pad "
        "sizes, plus roi_margin_px (the window itself needs 0.56; predicted from the capture-time "
        "pose, the pad is found close to it: docs/results.md, session 5)"
    )
    roi_margin_px: NonNeg = 8.0
    full_search_every_frames: int = Field(
        default=50, ge=1, le=1000,
        description="search the whole frame every this many frames even while a track is fresh "
        "(a full search costs 4-10 region searches; docs/results.md, image-in-the-loop speed)",
    )
    roi_max_track_age_s: Pos = Field(
        default=0.2, description="search around the predicted pad only while the track is fresher"
    )
    untracked_full_search_every_frames: int = Field(
        default=5, ge=1, le=1000,
        description="with no fresh track, search the whole frame every this many frames and in "
        "between only around the previous frame's detection when it was the only candidate "
        "(1: every frame in full; docs/results.md, image-in-the-loop speed)",
    )
    max_upscale: float = Field(
        default=3.0, ge=1.0, le=8.0,
        description="enlarge the frame (or region) up to this much when the pad is below the window",
    )
    neighbors_upscale_power: NonNeg = Field(
        default=1.0, le=3.0,
        description="min_neighbors grows as upscale**power on enlarged frames (denser windows)",
    )
    far_cascade_path: str | None = Field(
        default=None,
        description="cascade for small pads; None: the shipped far-range one with the shipped "
        "main cascade, else none",
    )
    far_cascade_below_px: NonNeg = Field(
        default=14.0,
        description="use the far-range cascade when eq. (1)'s pad size is below this (0: never)",
    )
    far_max_upscale: float = Field(
        default=3.0, ge=1.0, le=8.0,
        description="max_upscale of the far-range cascade (its window is smaller; 3: pads down "
        "to 3.6 px, docs/detector.md session 4)",
    )
    far_gate: Literal["switch", "split"] = Field(
        default="split",
        description="switch: the far-range cascade alone when eq. (1)'s pad is below "
        "far_cascade_below_px; split: it searches the gate's pads below that size and the "
        "main cascade the rest",
    )
    verify: bool = Field(
        default=True,
        description="check each cascade candidate with the verifier (companion/vision/verify.py)",
    )
    verifier_path: str | None = Field(
        default=None, description="verifier JSON; None: verifier.json beside the cascade, if any"
    )
    far_verifier_path: str | None = Field(
        default=None,
        description="verifier JSON of the far-range cascade's candidates; None: with the shipped "
        "far-range cascade its verifier_rendered_s5.json (companion/vision/far_verify.py), else "
        "verifier.json beside the far-range cascade, if any",
    )
    verify_margin: float = Field(
        default=0.0, ge=-100.0, le=100.0,
        description="added to the verifier's threshold: > 0 stricter, < 0 more lenient",
    )
    far_verify_margin: float = Field(
        default=0.25, ge=-100.0, le=100.0,
        description="verify_margin for the far-range cascade's candidates (0.25 for the shipped "
        "verifier_rendered_s5.json; -0.5 suited session 4's verifier_rendered.json, 0.5 "
        "session 3's verifier.json)",
    )
    shrink_interpolation: Literal["linear", "area"] = Field(
        default="linear",
        description="resampling when the frame is shrunk for the gate (linear: as OpenCV's own "
        "pyramid; area: anti-aliased, slower)",
    )
    shrink_min_factor: float = Field(
        default=1.0, ge=1.0, le=100.0,
        description="shrink the frame (or region) so the gate's smallest window is the cascade's, "
        "when that shrinks it by at least this factor (inf-like values: never shrink)",
    )
    polarity: Literal["as_trained", "inverted", "both"] = Field(
        default="as_trained",
        description="search the frame (pad as on the cascade's training artwork), its inverse "
        "(the pad printed with the opposite contrast, e.g. black on white for the shipped "
        "white-on-dark cascade), or both",
    )


class Profile(Model):
    """One mission profile: everything a flight needs."""

    name: str = Field(min_length=1)
    description: str = ""
    airframe: Airframe
    camera: Camera
    pad: Pad
    target: Target
    tracker: Tracker = Tracker()
    planner: Planner = Planner()
    control: ControlGains
    safety: Safety = Safety()
    supervisor: Supervisor = Supervisor()
    autopilot: AutopilotLink
    detector: Detector = Detector()

    @model_validator(mode="after")
    def _whole(self) -> Profile:
        af, sf = self.airframe, self.safety
        tilt_accel = GRAVITY_MPS2 * math.tan(math.radians(sf.max_tilt_deg))
        if sf.max_horizontal_accel_mps2 > tilt_accel + 1e-9:
            raise ValueError(
                f"safety.max_horizontal_accel_mps2 = {sf.max_horizontal_accel_mps2} needs more "
                f"tilt than safety.max_tilt_deg allows ({tilt_accel:.2f} m/s²)"
            )
        climb_accel = GRAVITY_MPS2 * (af.thrust_to_weight - 1.0)
        if sf.max_vertical_accel_mps2 > climb_accel:
            raise ValueError(
                f"safety.max_vertical_accel_mps2 = {sf.max_vertical_accel_mps2} exceeds what the "
                f"rotors can give ({climb_accel:.2f} m/s² up)"
            )
        guard = self.planner.descent_guard
        if guard is not None and guard.braking_mps2 > sf.max_vertical_accel_mps2:
            raise ValueError(
                f"planner.descent_guard.braking_mps2 = {guard.braking_mps2} exceeds "
                f"safety.max_vertical_accel_mps2 = {sf.max_vertical_accel_mps2}"
            )
        if self.control.attitude_rate_hz < self.control.position_rate_hz:
            raise ValueError("control.attitude_rate_hz must not be below position_rate_hz")
        if self.target.expected_speed_mps > self.target.max_speed_mps:
            raise ValueError("target.expected_speed_mps exceeds target.max_speed_mps")
        return self


class ProfileError(ValueError):
    """A profile that cannot be used; the message names the file, the key path and the reason."""


def format_validation_error(source: str, err: ValidationError) -> str:
    """One line per problem: ``file: key.path: reason``."""
    lines = []
    for e in err.errors():
        loc = ".".join(str(p) for p in e["loc"]) or "(top level)"
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "unknown key"
        lines.append(f"{source}: {loc}: {msg}")
    return "\n".join(lines)


def read_yaml_mapping(path: str | Path) -> dict[str, Any]:
    """Safe-load a YAML file whose top level must be a mapping; errors name the file."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise ProfileError(f"{p}: cannot read: {e.strerror or e}") from e
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ProfileError(f"{p}: not valid YAML: {e}") from e
    if not isinstance(data, dict):
        raise ProfileError(f"{p}: (top level): must be a mapping of keys to values")
    return data


def load_profile(path: str | Path) -> Profile:
    """Load and validate a mission profile. Raises :class:`ProfileError`."""
    data = read_yaml_mapping(path)
    try:
        return Profile.model_validate(data)
    except ValidationError as e:
        raise ProfileError(format_validation_error(str(path), e)) from e


PROFILE_DIR = Path(__file__).resolve().parent.parent / "mission_profiles"


def resolve_profile_path(name_or_path: str) -> Path:
    """A path to a YAML file, or the name of a shipped profile (``paper``, ``px4_x500``)."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    for directory in (PROFILE_DIR, Path(__file__).resolve().parent / "data" / "profiles"):
        candidate = directory / f"{name_or_path}.yaml"
        if candidate.exists():
            return candidate
    raise ProfileError(f"{name_or_path}: no such profile file or shipped profile name")


def load_named_profile(name_or_path: str) -> Profile:
    return load_profile(resolve_profile_path(name_or_path))
