"""The landing supervisor: a small state machine with a pure ``step(inputs, t_s)``.

Each step: apply the operator's commands (:func:`~companion.mission.events.command_decision`),
categorise the inputs into :class:`~companion.mission.events.Event` s, take the first one (in
priority order) that the event table (:data:`~companion.mission.events.EVENT_TRANSITIONS`) maps
to a transition, then produce the setpoint of the state it is in: the hover chase (eq. 38–40)
while taking off, hovering, tracking and aborting, the planner's command in approach and final,
nothing on the ground. Every setpoint passes :func:`~companion.control.setpoint.clamp_setpoint`.

It imports no tracker, planner or simulator: it reads their outputs through the Protocols
:class:`TargetEstimateLike` and :class:`PlannerOutputLike`. States, events and reasons:
docs/supervisor.md.
"""

from __future__ import annotations

import bisect
import itertools
import math
from dataclasses import dataclass
from enum import Enum
from functools import cached_property
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from companion.control.chase import ChaseInputs, HoverChase, pad_station
from companion.control.setpoint import (
    ClampFlag,
    Setpoint,
    SetpointKind,
    clamp_setpoint,
    floats3,
    limit_norm,
)
from companion.geometry import PinholeCamera, quat_to_euler, rot_z
from companion.messages import VehicleState
from companion.mission.events import (
    EVENT_PRIORITY,
    TRACKED,
    Command,
    CommandDecision,
    Conditions,
    Event,
    Reason,
    Refusal,
    State,
    TrackingPhase,
    command_decision,
    event_transition,
)
from companion.profile import GRAVITY_MPS2, Profile

FloatArray = NDArray[np.float64]


# --- what the supervisor reads -----------------------------------------------------------


class TargetEstimateLike(Protocol):
    """The tracker's primary estimate (companion.tracking.bank.TargetEstimate has these)."""

    @property
    def t_s(self) -> float: ...
    @property
    def pos_ned_m(self) -> FloatArray: ...
    @property
    def vel_ned_mps(self) -> FloatArray: ...
    @property
    def heading_rad(self) -> float: ...
    @property
    def speed_mps(self) -> float: ...
    @property
    def covariance(self) -> FloatArray:
        """State covariance whose top-left 2×2 block is the (north, east) position, m²."""
    @property
    def confidence(self) -> float: ...
    @property
    def since_update_s(self) -> float: ...


class PlanArraysLike(Protocol):
    """A plan's arrays (companion.planning.ddp.Plan): ``times_s`` (N+1,) relative to the plan's
    start, ``states`` (6, N+1) NED position and velocity, ``controls`` (3, N) NED accelerations
    held over each step."""

    @property
    def times_s(self) -> FloatArray: ...
    @property
    def states(self) -> FloatArray: ...
    @property
    def controls(self) -> FloatArray: ...


class PlannerOutputLike(Protocol):
    """The receding-horizon planner's output (companion.planning.receding.PlannerOutput has
    all but ``ok``): produced at ``t_s``; ``plan`` (None before the first good solve) starts
    at the absolute time ``plan_t0_s``; ``ok`` is False when planning failed; ``latched`` once
    the plan lands within its horizon (eq. 32) and is to be flown to the end."""

    @property
    def t_s(self) -> float: ...
    @property
    def ok(self) -> bool: ...
    @property
    def latched(self) -> bool: ...
    @property
    def plan_t0_s(self) -> float: ...
    @property
    def plan(self) -> PlanArraysLike | None: ...


class StartMode(Enum):
    GROUND = "ground"  # idle, waiting for arm and takeoff
    HOVER = "hover"  # already flying: hover where the first vehicle state is


@dataclass(frozen=True)
class SupervisorInputs:
    """One step's inputs. ``vehicle`` None means no telemetry; ``target`` None no track;
    ``plan`` is the newest planner output (or None); ``contact`` from the landing-gear /
    landed detector; ``link_ok`` the autopilot link, ``camera_ok`` frames arriving."""

    vehicle: VehicleState | None
    target: TargetEstimateLike | None = None
    plan: PlannerOutputLike | None = None
    contact: bool = False
    link_ok: bool = True
    camera_ok: bool = True
    commands: tuple[Command, ...] = ()


# --- what it says ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Transition:
    t_s: float
    from_state: State
    to_state: State
    reason: Reason


@dataclass(frozen=True)
class CommandResult:
    t_s: float
    command: Command
    accepted: bool
    refusal: Refusal | None = None
    pending: bool = False


@dataclass(frozen=True)
class SupervisorOutput:
    """``setpoint`` is None on the ground and after touchdown (then ``motors_armed`` is False:
    cut the motors). ``run_planner`` tells the runner to call the planner (approach only)."""

    t_s: float
    state: State
    phase: TrackingPhase | None
    setpoint: Setpoint | None
    setpoint_flags: frozenset[ClampFlag]
    motors_armed: bool
    run_planner: bool
    land_pending: bool
    events: tuple[Event, ...]
    transitions: tuple[Transition, ...]
    command_results: tuple[CommandResult, ...]


# --- helpers -----------------------------------------------------------------------------

# an event's place in EVENT_PRIORITY (sorting a period's one or two events by it is cheaper
# than testing every event of the priority list for membership)
_EVENT_RANK: dict[Event, int] = {e: i for i, e in enumerate(EVENT_PRIORITY)}


def _finite_array(a: object) -> bool:
    """Non-empty and finite everywhere. Small float arrays (the vectors and covariances read
    every period) through math.isfinite, ≈ 2–4× faster than NumPy's call at this size."""
    if type(a) is float:
        return math.isfinite(a)
    if type(a) is np.ndarray and 0 < a.size <= 64:
        try:
            return all(map(math.isfinite, a.ravel().tolist()))
        except TypeError:  # not numbers (object, str, complex): the general check decides
            pass
    try:
        arr = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return bool(arr.size > 0 and np.isfinite(arr).all())


def estimate_usable(est: TargetEstimateLike | None) -> bool:
    """An estimate with finite numbers everywhere the supervisor reads."""
    if est is None:
        return False
    try:
        scalars_ok = all(map(math.isfinite, (est.t_s, est.heading_rad, est.speed_mps,
                                             est.confidence, est.since_update_s)))
    except TypeError:  # None or not a number
        return False
    return (scalars_ok and _finite_array(est.pos_ned_m) and _finite_array(est.vel_ned_mps)
            and _finite_array(est.covariance))


def position_std_m(est: TargetEstimateLike) -> float:
    """√ of the largest eigenvalue of the horizontal position covariance (closed form, 2×2)."""
    c = est.covariance
    if not (type(c) is np.ndarray and c.dtype == np.float64):
        c = np.asarray(c, dtype=np.float64)
    if c.ndim != 2 or c.shape[0] < 2 or c.shape[1] < 2:
        return math.inf
    (a, b0), (b1, d) = c[:2, :2].tolist()  # (one NumPy call instead of four)
    b = 0.5 * (b0 + b1)
    largest = 0.5 * (a + d) + math.hypot(0.5 * (a - d), b)
    return math.sqrt(max(0.0, largest))


@dataclass(frozen=True)
class _PadNow:
    pos_ned_m: FloatArray
    vel_ned_mps: FloatArray
    heading_rad: float


# below this speed a platform's direction of travel, and with it the along-track part of its
# acceleration, is the tracker's noise: no speed change is extrapolated
MIN_TRAVEL_SPEED_MPS = 0.5


class PadAccelFilter:
    """The pad's horizontal acceleration: the tracker's velocity differentiated and low-passed
    (first order, time constant ``tau_s``), limited to ``limit_mps2`` (the airframe cannot
    follow more anyway). The turn-rate model's velocity turns between frames (its centripetal
    part) and jumps at updates (a change of speed no model state carries): both show up here.
    ``along_mps2`` is the along-track part (the rate of change of speed) low-passed again with
    ``along_tau_s``: it is extrapolated over the planner's horizon, where noise costs more."""

    def __init__(self, tau_s: float, limit_mps2: float, along_tau_s: float) -> None:
        self._tau_s = tau_s
        self._along_tau_s = along_tau_s
        self._limit = limit_mps2
        self.reset()

    def reset(self) -> None:
        self.accel_ned_mps2 = np.zeros(3)
        self._accel_xy = (0.0, 0.0)  # accel_ned_mps2's horizontal part as floats
        self.along_mps2 = 0.0
        self._prev: tuple[float, float, float] | None = None  # t, north, east velocity

    def update(self, t_s: float, vel_ned_mps: FloatArray) -> FloatArray:
        # plain floats: the same IEEE operations as on the arrays, without ~10 NumPy calls
        vx, vy = float(vel_ned_mps[0]), float(vel_ned_mps[1])
        prev = self._prev
        if prev is None or t_s < prev[0]:
            self._prev = (t_s, vx, vy)
            return self.accel_ned_mps2
        dt = t_s - prev[0]
        if dt <= 1e-6:
            return self.accel_ned_mps2
        rx, ry = (vx - prev[1]) / dt, (vy - prev[2]) / dt
        alpha = dt / (self._tau_s + dt)
        a0, a1 = self._accel_xy
        ax, ay, _ = limit_norm(a0 + alpha * (rx - a0), a1 + alpha * (ry - a1), self._limit)
        self._accel_xy = (ax, ay)
        self.accel_ned_mps2 = np.array([ax, ay, 0.0])
        speed = math.hypot(vx, vy)
        if speed > 1e-6:
            raw_along = (rx * vx + ry * vy) / speed
            beta = dt / (self._along_tau_s + dt)
            along = self.along_mps2 + beta * (raw_along - self.along_mps2)
            self.along_mps2 = min(max(along, -self._limit), self._limit)
        self._prev = (t_s, vx, vy)
        return self.accel_ned_mps2


class Supervisor:
    """The landing state machine. Holds its state, timers and the chase integral; takes time
    from its inputs only."""

    def __init__(
        self, profile: Profile, start: StartMode = StartMode.GROUND, ground_down_m: float = 0.0
    ) -> None:
        self.profile = profile
        self._cfg = profile.supervisor
        self._kind = (
            SetpointKind.PVA if profile.autopilot.setpoint == "pva" else SetpointKind.ACCELERATION
        )
        self._chase = HoverChase(profile.control, profile.safety)
        self._brake = HoverChase(profile.control, profile.safety, brake=True)  # aborting
        self._envelope_mps = min(
            profile.target.max_speed_mps,
            profile.safety.max_horizontal_speed_mps - self._cfg.envelope_margin_mps,
        )
        self.state = State.HOVER if start is StartMode.HOVER else State.IDLE
        self._ground_z = ground_down_m
        self._entered_t_s: float | None = None
        self._yaw_hold_rad: float | None = None
        self._home_ned_m: FloatArray | None = None
        self._hold_ned_m: FloatArray | None = None  # hover / abort-hold station
        self._search_ned_m: FloatArray | None = None  # the search's moving station
        self._search_vel_ned_mps: FloatArray = np.zeros(3)
        self._search_t0_s = 0.0
        # the pad at the latch: position, velocity, acceleration, time
        self._latch_pad: tuple[FloatArray, FloatArray, FloatArray, float] | None = None
        self._abort_z_m: float | None = None
        self._land_pending = False
        self._track_established = False  # confident once since entering tracking
        self._last_pad: TargetEstimateLike | None = None  # newest usable estimate
        self._last_pad_update_t_s: float | None = None  # time of its last measurement
        self._latched: PlannerOutputLike | None = None  # final: the plan flown to the end
        self._approach_plan: PlannerOutputLike | None = None  # approach: the newest usable plan
        # the newest plan whose (read-only) arrays were found finite and well shaped: a plan
        # is read every period and new at the replanning rate
        self._checked_plan: PlanArraysLike | None = None
        self._fresh_latched: PlannerOutputLike | None = None  # this step's latched plan, if any
        self._chase_key: object = None
        self._est_confident = False  # this step's estimate is confident
        self._est_std_m = math.inf  # this step's estimate's position σ (position_std_m)
        self._pad_now_memo: tuple[float, TargetEstimateLike, _PadNow] | None = None
        c = profile.control
        self._pad_accel = PadAccelFilter(c.pad_accel_filter_s,
                                         profile.safety.max_horizontal_accel_mps2,
                                         c.pad_speed_change_filter_s)
        # (as floats, once: the profile does not change)
        self._pva_kp_f, self._pva_kd_f = np.asarray(c.pva_kp).tolist(), np.asarray(c.pva_kd).tolist()
        self._columns: _PlanColumns | None = None  # the plan being followed, as floats
        af = profile.airframe
        self._drag_per_kg = (np.asarray(af.linear_drag_n_per_mps, dtype=np.float64) / af.mass_kg
                             if c.drag_feedforward else None)
        self._last_t_s: float | None = None

    def speed_change_over(self, est: TargetEstimateLike, horizon_s: float
                          ) -> tuple[FloatArray, FloatArray]:
        """What a speed change adds over ``horizon_s`` to an estimate's constant-speed
        prediction (position, velocity, NED): with ``control.pad_accel_feedforward``, the
        along-track part a of the pad's acceleration (:class:`PadAccelFilter`): ½ a t² and
        a t along the velocity. The motion models hold the speed constant; the turn is already
        in the turn-rate model."""
        zero = np.zeros(3)
        v = _flat(np.asarray(est.vel_ned_mps, dtype=np.float64))
        speed = math.hypot(float(v[0]), float(v[1]))
        if not self.profile.control.pad_accel_feedforward or speed < MIN_TRAVEL_SPEED_MPS:
            return zero, zero
        along = v / speed
        a = self._pad_accel.along_mps2
        t = max(0.0, horizon_s)
        return 0.5 * a * t * t * along, a * t * along

    @cached_property
    def blind_height_m(self) -> float:
        """The vehicle's height above the pad below which the pad's image is taller than the
        tracker uses (``tracker.max_pad_image_fraction``, or the whole image): the pad is
        bound to leave the view there (eq. 1: size = s f / depth). Computed once: the profile
        does not change."""
        cam = self.profile.camera
        frac = self.profile.tracker.max_pad_image_fraction or 1.0
        fy = PinholeCamera.from_config(cam).fy
        return (self.profile.pad.size_m * fy / (frac * cam.height_px)
                + float(cam.mount_position_body_m[2]))

    @property
    def envelope_mps(self) -> float:
        """The fastest platform this airframe follows (profile.target, profile.safety)."""
        return self._envelope_mps

    # --- the step ------------------------------------------------------------------------

    def step(self, inputs: SupervisorInputs, t_s: float) -> SupervisorOutput:
        if not math.isfinite(t_s):
            raise ValueError(f"supervisor step: t_s = {t_s} is not finite")
        if self._last_t_s is not None and t_s < self._last_t_s:
            raise ValueError(f"supervisor step: t_s = {t_s} is before the last step {self._last_t_s}")
        self._last_t_s = t_s
        if self._entered_t_s is None:
            self._entered_t_s = t_s

        vehicle = inputs.vehicle if inputs.vehicle is not None and inputs.vehicle.is_finite() else None
        est = inputs.target if estimate_usable(inputs.target) else None
        self._est_std_m = position_std_m(est) if est is not None else math.inf
        self._est_confident = est is not None and self._confident(est)
        self._anchor(vehicle)
        if est is not None:
            self._remember(est, t_s)
            self._pad_accel.update(float(est.t_s), est.vel_ned_mps)
        else:
            self._pad_accel.reset()
        transitions: list[Transition] = []

        results = []
        for command in inputs.commands:
            decision = command_decision(self.state, command, self._conditions(inputs, vehicle, est))
            results.append(self._apply_command(command, decision, t_s, vehicle, transitions))

        events = self._events(inputs, vehicle, est, t_s)
        for event in events:
            to = event_transition(self.state, event, self._land_pending)
            if to is not None:
                self._enter(to, Reason.of(event), t_s, vehicle, transitions)
                break

        setpoint, flags, phase = self._setpoint(vehicle, est, t_s)
        return SupervisorOutput(
            t_s=t_s,
            state=self.state,
            phase=phase,
            setpoint=setpoint,
            setpoint_flags=flags,
            motors_armed=self.state not in (State.IDLE, State.TOUCHDOWN, State.LANDED),
            run_planner=self.state is State.APPROACH,
            land_pending=self._land_pending,
            events=events,
            transitions=tuple(transitions),
            command_results=tuple(results),
        )

    # --- commands and transitions ----------------------------------------------------------

    def _conditions(
        self, inputs: SupervisorInputs, vehicle: VehicleState | None, est: TargetEstimateLike | None
    ) -> Conditions:
        return Conditions(
            link_ok=inputs.link_ok,
            camera_ok=inputs.camera_ok,
            telemetry_ok=vehicle is not None,
            track_confident=self._est_confident,
            land_pending=self._land_pending,
        )

    def _apply_command(
        self,
        command: Command,
        d: CommandDecision,
        t_s: float,
        vehicle: VehicleState | None,
        transitions: list[Transition],
    ) -> CommandResult:
        if d.accepted and d.pending:
            self._land_pending = True
        if d.accepted and d.to is not None and d.reason is not None:
            self._enter(d.to, d.reason, t_s, vehicle, transitions)
        return CommandResult(t_s, command, d.accepted, d.refusal, d.pending)

    def _enter(
        self,
        to: State,
        reason: Reason,
        t_s: float,
        vehicle: VehicleState | None,
        transitions: list[Transition],
    ) -> None:
        transitions.append(Transition(t_s, self.state, to, reason))
        came_from = self.state
        self.state = to
        self._entered_t_s = t_s
        self._chase_key = None  # a new station: a fresh integral
        if to is not State.TRACKING:
            self._land_pending = False
        if to is State.TRACKING and came_from not in TRACKED:
            self._track_established = False
        if to is State.TRACKING and vehicle is not None:
            # the search keeps the horizontal motion the vehicle had (a vehicle that was
            # following the platform keeps following it, instead of braking and tilting the
            # camera away from the pad)
            self._search_ned_m = vehicle.pos_ned_m.astype(np.float64).copy()
            self._search_vel_ned_mps = _flat(vehicle.vel_ned_mps)
            self._search_t0_s = t_s
        if to is State.ARMED and vehicle is not None:
            self._home_ned_m = vehicle.pos_ned_m.astype(np.float64).copy()
            self._ground_z = float(vehicle.pos_ned_m[2])
            self._yaw_hold_rad = quat_to_euler(vehicle.q_world_body)[2]
        if to is State.HOVER:
            self._hold_ned_m = self._takeoff_station() if came_from is State.TAKEOFF else (
                None if vehicle is None else vehicle.pos_ned_m.astype(np.float64).copy()
            )
        if to is State.ABORT_HOLD:
            self._hold_ned_m = None if vehicle is None else vehicle.pos_ned_m.astype(float).copy()
        if to is State.ABORTING:
            self._abort_z_m = None
            self._anchor(vehicle)
        if to is State.APPROACH:
            self._approach_plan = None
        if to is State.FINAL:
            self._latched = self._fresh_latched
            pad = self._pad_now(t_s)
            moving = pad is not None and math.hypot(
                float(pad.vel_ned_mps[0]), float(pad.vel_ned_mps[1])) >= MIN_TRAVEL_SPEED_MPS
            acc = (self._pad_accel.accel_ned_mps2.copy()
                   if self.profile.control.pad_accel_feedforward and moving else np.zeros(3))
            self._latch_pad = None if pad is None else (
                pad.pos_ned_m.copy(), _flat(pad.vel_ned_mps), acc, t_s)
        elif to is not State.TOUCHDOWN:
            self._latched = None

    def _anchor(self, vehicle: VehicleState | None) -> None:
        """Fill in the references a state needs once telemetry is there."""
        if vehicle is None:
            return
        if self._yaw_hold_rad is None:
            self._yaw_hold_rad = quat_to_euler(vehicle.q_world_body)[2]
        if self._hold_ned_m is None and self.state in (State.HOVER, State.ABORT_HOLD):
            self._hold_ned_m = vehicle.pos_ned_m.astype(np.float64).copy()
        if self._home_ned_m is None:
            self._home_ned_m = vehicle.pos_ned_m.astype(np.float64).copy()
        if self.state is State.ABORTING and self._abort_z_m is None:
            climb_z = float(vehicle.pos_ned_m[2]) - self.profile.safety.abort_climb_m
            ceiling_z = self._ground_z - self.profile.safety.max_altitude_m
            self._abort_z_m = max(climb_z, ceiling_z)

    def _remember(self, est: TargetEstimateLike, t_s: float) -> None:
        self._last_pad = est
        self._last_pad_update_t_s = t_s - est.since_update_s

    # --- events ------------------------------------------------------------------------------

    def _confident(self, est: TargetEstimateLike) -> bool:
        return (
            est.confidence >= self._cfg.min_confidence
            and self._est_std_m <= self.profile.tracker.confident_position_std_m
            and est.since_update_s <= self._cfg.track_lost_after_s
        )

    def _events(
        self,
        inputs: SupervisorInputs,
        vehicle: VehicleState | None,
        est: TargetEstimateLike | None,
        t_s: float,
    ) -> tuple[Event, ...]:
        cfg, found = self._cfg, set()
        if inputs.contact:
            found.add(Event.CONTACT)
        if vehicle is None:
            found.add(Event.TELEMETRY_INVALID)
        if not inputs.link_ok:
            found.add(Event.LINK_LOST)
        if not inputs.camera_ok:
            found.add(Event.CAMERA_LOST)

        if self.state in TRACKED:
            if self._est_confident:
                found.add(Event.TRACK_CONFIDENT)
                self._track_established = True
            if self._track_established:
                found |= self._track_events(est, t_s, vehicle)

        pad = self._pad_now(t_s)
        descending = self.state in (State.APPROACH, State.FINAL)
        if descending and vehicle is not None and pad is not None and self._would_miss_platform(
            vehicle, pad
        ):
            found.add(Event.NO_PAD_BELOW)
        found |= self._plan_events(inputs.plan, t_s)

        if vehicle is not None:
            z, speed = float(vehicle.pos_ned_m[2]), math.hypot(*floats3(vehicle.vel_ned_mps))
            settled = speed <= cfg.settled_speed_mps
            tol = cfg.takeoff_tolerance_m
            if self.state is State.TAKEOFF and settled and abs(
                z - float(self._takeoff_station()[2])
            ) <= tol:
                found.add(Event.TAKEOFF_REACHED)
            abort_z = self._abort_z_m
            if self.state is State.ABORTING and settled and abort_z is not None and z <= abort_z + tol:
                found.add(Event.ABORT_CLIMB_DONE)
        entered = self._entered_t_s if self._entered_t_s is not None else t_s
        if self.state is State.TOUCHDOWN and t_s - entered >= cfg.touchdown_settle_s:
            found.add(Event.TOUCHDOWN_SETTLED)
        if len(found) == 1:  # (most periods: one event, nothing to sort)
            return tuple(found)
        return tuple(sorted(found, key=_EVENT_RANK.__getitem__)) if found else ()

    def _blind(self, vehicle: VehicleState | None) -> bool:
        """Final, or an approach so low over the pad that the camera cannot see it whole (see
        ``blind_height_m``): the pad is expected to leave the view, the prediction carries on."""
        if self.state is State.FINAL:
            return True
        pad = self._last_pad
        if self.state is not State.APPROACH or vehicle is None or pad is None:
            return False
        height_m = float(pad.pos_ned_m[2]) - float(vehicle.pos_ned_m[2])
        return height_m < self.blind_height_m

    def _track_events(self, est: TargetEstimateLike | None, t_s: float,
                      vehicle: VehicleState | None = None) -> set[Event]:
        cfg = self._cfg
        blind = self._blind(vehicle)
        lost_after_s = cfg.final_blind_s if blind else cfg.track_lost_after_s
        found: set[Event] = set()
        if est is None:
            # final (or a blind approach): fly on the last prediction until the blind time ends
            last = self._last_pad_update_t_s
            if not blind or last is None or t_s - last > lost_after_s:
                found.add(Event.TRACK_LOST)
            return found
        if est.since_update_s > lost_after_s:
            found.add(Event.TRACK_LOST)
        # coasting blind (no measurement for track_lost_after_s), the covariance grows by the
        # model's noise as it must: then the blind time bound rules, not the covariance
        coasting = blind and est.since_update_s > cfg.track_lost_after_s
        if not coasting and self._est_std_m > cfg.max_position_std_m:
            found.add(Event.TRACK_UNCERTAIN)
        if est.speed_mps > self._envelope_mps:
            found.add(Event.PLATFORM_OUT_OF_ENVELOPE)
        return found

    def _plan_events(self, out: PlannerOutputLike | None, t_s: float) -> set[Event]:
        cfg, found = self._cfg, set()
        entered = self._entered_t_s if self._entered_t_s is not None else t_s
        self._fresh_latched = None
        if self.state is State.APPROACH:
            # outputs made before this approach began are not about it
            current = out is not None and _finite_array(out.t_s) and out.t_s >= entered - 1e-9
            if out is not None and current and not out.ok:
                found.add(Event.PLAN_FAILED)
            elif out is not None and current and _plan_usable(out, entered, self._checked_plan):
                self._approach_plan = out
                self._checked_plan = out.plan if _read_only(out.plan) else None
                if t_s - out.plan_t0_s > cfg.plan_max_age_s:
                    found.add(Event.PLAN_FAILED)  # the planner stopped delivering new plans
                elif out.latched:
                    self._fresh_latched = out
                    found.add(Event.PLAN_LATCHED)
            elif t_s - entered > cfg.plan_max_age_s:
                found.add(Event.PLAN_FAILED)  # no usable plan since the approach began
        latched = self._latched
        if self.state is State.FINAL and latched is not None and latched.plan is not None:
            end_s = latched.plan_t0_s + float(latched.plan.times_s[-1])
            if t_s > end_s + cfg.final_overrun_s:
                found.add(Event.PLAN_FAILED)  # the latched plan ended long ago, no contact
        return found

    def _pad_now(self, t_s: float) -> _PadNow | None:
        """The newest estimate, predicted at constant velocity to ``t_s`` (once per estimate and
        time: the events and the setpoint of a step ask for the same; nobody writes into it)."""
        est = self._last_pad
        if est is None:
            return None
        memo = self._pad_now_memo
        if memo is not None and memo[0] == t_s and memo[1] is est:
            return memo[2]
        vel = np.asarray(est.vel_ned_mps, dtype=np.float64)
        dt = max(0.0, t_s - est.t_s)
        p, v = floats3(est.pos_ned_m), floats3(vel)  # floats: the same operations as on arrays
        pos = np.array([p[0] + v[0] * dt, p[1] + v[1] * dt, p[2] + v[2] * dt])
        pad = _PadNow(pos, vel, float(est.heading_rad))
        self._pad_now_memo = (t_s, est, pad)
        return pad

    def _would_miss_platform(self, vehicle: VehicleState, pad: _PadNow) -> bool:
        """Descending below ``no_pad_check_height_m`` over the pad, where would it touch down?"""
        # on floats (floats3: float64 3-vectors as they are, anything else converted by NumPy):
        # the same operations as on the arrays, without their NumPy calls
        vp, vv, pp, pv = (floats3(a) for a in (vehicle.pos_ned_m, vehicle.vel_ned_mps,
                                                pad.pos_ned_m, pad.vel_ned_mps))
        height_m = pp[2] - vp[2]  # NED: above is positive
        descent_mps = vv[2] - pv[2]
        if height_m >= self._cfg.no_pad_check_height_m or descent_mps <= 0.0:
            return False
        t_touch = min(max(0.0, height_m) / descent_mps, self._cfg.no_pad_check_horizon_s)
        rel = np.array([(vp[i] - pp[i]) + (vv[i] - pv[i]) * t_touch for i in range(3)])
        rel_pad = rot_z(pad.heading_rad).T @ rel  # in the platform's heading frame
        half_length = 0.5 * self.profile.pad.platform_length_m
        half_width = 0.5 * self.profile.pad.platform_width_m
        return bool(abs(rel_pad[0]) > half_length or abs(rel_pad[1]) > half_width)

    # --- setpoints -----------------------------------------------------------------------

    def _takeoff_station(self) -> FloatArray:
        home = self._home_ned_m if self._home_ned_m is not None else np.zeros(3)
        return home + np.array([0.0, 0.0, -self.profile.autopilot.takeoff_altitude_m])

    def _setpoint(
        self, vehicle: VehicleState | None, est: TargetEstimateLike | None, t_s: float
    ) -> tuple[Setpoint | None, frozenset[ClampFlag], TrackingPhase | None]:
        state = self.state
        phase = None
        if state is State.TRACKING:
            phase = TrackingPhase.CHASE if est is not None else TrackingPhase.SEARCH
        if state in (State.IDLE, State.ARMED, State.TOUCHDOWN, State.LANDED):
            return None, frozenset(), phase
        yaw = self._yaw_hold_rad if self._yaw_hold_rad is not None else 0.0
        if vehicle is None:
            clamped = clamp_setpoint(
                Setpoint(t_s, SetpointKind.ACCELERATION, np.full(3, np.nan), yaw), self.profile.safety,
                hold_yaw_rad=yaw,
            )
            return clamped.setpoint, clamped.flags, phase

        raw = None
        if state in (State.APPROACH, State.FINAL):
            plan = self._latched if state is State.FINAL else self._approach_plan
            if plan is not None:
                raw = self._follow_plan(plan, vehicle, t_s, yaw)
        if raw is None:
            station, station_vel, station_acc, key = self._station(vehicle, t_s, phase)
            raw = self._chase_setpoint(station, station_vel, station_acc, key, vehicle, t_s, yaw)
        if raw.kind is SetpointKind.ACCELERATION and self._drag_per_kg is not None:
            raw = Setpoint(raw.t_s, raw.kind, raw.accel_ned_mps2 + self._drag_accel(vehicle),
                           raw.yaw_rad)
        clamped = clamp_setpoint(
            raw,
            self.profile.safety,
            hold_pos_ned_m=vehicle.pos_ned_m,
            hold_yaw_rad=yaw,
            vehicle_vel_ned_mps=vehicle.vel_ned_mps if raw.kind is SetpointKind.ACCELERATION else None,
            ground_down_m=self._ground_z,
        )
        return clamped.setpoint, clamped.flags, phase

    def _follow_plan(self, plan: PlannerOutputLike, vehicle: VehicleState, t_s: float,
                     yaw: float) -> Setpoint | None:
        """The plan's setpoint at ``t_s``, following it in closed loop.

        The plan is relative to where the pad was predicted when it was solved. In final (the
        latched plan, flown for up to its whole horizon) the plan is shifted by how far the
        tracker's pad has moved from that prediction since, so a pad that drifts from its
        constant-velocity prediction is still met (constant acceleration with
        ``control.pad_accel_feedforward``: the plan already ends on a turning pad's predicted
        position, which a straight-line reference would count twice). With acceleration
        setpoints the companion closes the position loop on the plan itself (``control.pva_kp``/``pva_kd``, as an
        autopilot does for a PVA setpoint): the plan's acceleration alone, flown open loop
        through the vehicle's attitude lag and drag, lands behind a moving pad.
        """
        cols = self._plan_columns(plan.plan)
        if cols is None:
            return None
        vp, vv = floats3(vehicle.pos_ned_m), floats3(vehicle.vel_ned_mps)
        pad = self._pad_now(t_s)
        shift: tuple[list[float], list[float], float] | None = None
        if self.state is State.FINAL and pad is not None and self._latch_pad is not None:
            p0, v0, a0, t0 = self._latch_pad
            pp, pv = floats3(pad.pos_ned_m), floats3(pad.vel_ned_mps)
            f0, g0, h0 = floats3(p0), floats3(v0), floats3(a0)
            dt = t_s - t0
            # pad − (p0 + v0 dt + ½ a0 dt²) and pad velocity − v0 − a0 dt, as on the arrays
            shift = ([pp[i] - (f0[i] + g0[i] * dt + 0.5 * h0[i] * dt * dt) for i in range(2)],
                     [pv[i] - g0[i] - h0[i] * dt for i in range(2)], 0.0)
        sampled = cols.sample(t_s - plan.plan_t0_s)
        if sampled is None:
            return None
        accel, x = sampled
        pos, vel = x[:3], x[3:6]
        if shift is not None:
            (s0, s1), (w0, w1), zero = shift
            pos = [pos[0] + s0, pos[1] + s1, pos[2] + zero]
            vel = [vel[0] + w0, vel[1] + w1, vel[2] + zero]
        if self._kind is SetpointKind.PVA:
            return Setpoint(t_s, SetpointKind.PVA, np.array(accel), yaw, np.array(pos),
                            np.array(vel))
        kp, kd = self._pva_kp_f, self._pva_kd_f
        return Setpoint(t_s, SetpointKind.ACCELERATION, np.array(
            [accel[i] + kp[i] * (pos[i] - vp[i]) + kd[i] * (vel[i] - vv[i]) for i in range(3)]),
            yaw)

    def _plan_columns(self, plan: PlanArraysLike | None) -> _PlanColumns | None:
        """The plan's arrays as floats: made once per read-only plan (the planner's, every
        period's case), read again every period from a writeable one (it may have changed)."""
        memo = self._columns
        if memo is not None and memo.plan is plan and _read_only(plan):
            return memo
        self._columns = _PlanColumns.of(plan)
        return self._columns

    def _drag_accel(self, vehicle: VehicleState) -> FloatArray:
        """The horizontal acceleration the airframe's linear drag takes away at the vehicle's
        velocity (drag in body axes, still air assumed: the integral takes up the wind). Not
        the vertical: the descent's speed is the plan's, and adding drag there speeds up the
        touchdown."""
        assert self._drag_per_kg is not None
        r = vehicle.R_world_body
        v_body = r.T @ np.asarray(vehicle.vel_ned_mps, dtype=np.float64)
        return _flat(r @ (self._drag_per_kg * v_body))

    def _chase_station(self, pad: _PadNow) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The chase station beside the pad (eq. 39), its velocity (eq. 40) and acceleration.

        With ``control.pad_accel_feedforward`` the station moves as a point fixed in the pad's
        heading frame does: its velocity gains ω × offset and its acceleration is the pad's
        minus ω² offset, with ω = (v × a)_z / |v|² the pad's turn rate. With
        ``control.chase_tilt_compensation`` it is shifted by h a / g towards the acceleration:
        a vehicle accelerating by a tilts its fixed camera by atan(a / g) away from a, which
        moves the view's centre by h a / g on the pad's plane, h the height above the pad.
        """
        c = self.profile.control
        station = pad_station(pad.pos_ned_m, pad.heading_rad, c.chase_offset_m)
        off = station - np.asarray(pad.pos_ned_m, dtype=np.float64)
        vel = _flat(pad.vel_ned_mps)
        acc = np.zeros(3)
        if c.pad_accel_feedforward:
            a = self._pad_accel.accel_ned_mps2
            v2 = float(vel[0] ** 2 + vel[1] ** 2)
            w_max = math.radians(self.profile.target.max_turn_rate_dps)
            w = 0.0 if v2 < 0.01 else float(vel[0] * a[1] - vel[1] * a[0]) / v2
            w = min(max(w, -w_max), w_max)
            off_h = _flat(off)
            vel = vel + w * np.array([-off_h[1], off_h[0], 0.0])
            acc = a - w * w * off_h
        if c.chase_tilt_compensation:
            height_m = max(0.0, -float(c.chase_offset_m[2]))
            station = station + height_m / GRAVITY_MPS2 * _flat(acc)
        return station, vel, acc

    def _station(
        self, vehicle: VehicleState, t_s: float, phase: TrackingPhase | None
    ) -> tuple[FloatArray, FloatArray, FloatArray, object]:
        """Where the chase loop should hold the vehicle now, how fast that point moves and
        accelerates, and a key that changes whenever the station's kind changes (to reset the
        integral)."""
        state, zero = self.state, np.zeros(3)
        pad = self._pad_now(t_s)
        if state is State.TAKEOFF:
            return self._takeoff_station(), zero, zero, state
        if state is State.ABORTING:
            abort_z = self._abort_z_m if self._abort_z_m is not None else float(vehicle.pos_ned_m[2])
            # horizontally the station follows the vehicle: the loop only brakes (k_d term)
            station = np.array([vehicle.pos_ned_m[0], vehicle.pos_ned_m[1], abort_z])
            return station, zero, zero, state
        if state in (State.APPROACH, State.FINAL) and pad is not None:
            if state is State.FINAL:  # past the latched plan's end: settle onto the pad
                station = pad.pos_ned_m + np.array([0.0, 0.0, self._cfg.final_press_m])
                return station, _flat(pad.vel_ned_mps), zero, (state, "press")
            return (*self._chase_station(pad), (state, "chase"))
        if state is State.TRACKING and phase is TrackingPhase.CHASE and pad is not None:
            return (*self._chase_station(pad), (state, "chase"))
        if state is State.TRACKING and self._search_ned_m is not None:
            station = self._search_ned_m + self._search_vel_ned_mps * (t_s - self._search_t0_s)
            return station, self._search_vel_ned_mps, zero, (state, "search")
        hold = self._hold_ned_m if self._hold_ned_m is not None else vehicle.pos_ned_m
        return np.asarray(hold, dtype=np.float64), zero, zero, (state, "hold")

    def _chase_setpoint(
        self,
        station: FloatArray,
        station_vel: FloatArray,
        station_acc: FloatArray,
        key: object,
        vehicle: VehicleState,
        t_s: float,
        yaw: float,
    ) -> Setpoint:
        loop = self._brake if self.state is State.ABORTING else self._chase
        if key != self._chase_key:
            loop.reset()
            self._chase_key = key
        out = loop.step(
            ChaseInputs(station, station_vel, vehicle.pos_ned_m, vehicle.vel_ned_mps, station_acc),
            t_s,
        )
        if self._kind is SetpointKind.PVA:  # the autopilot's position loop closes the gap
            return Setpoint(t_s, SetpointKind.PVA, np.zeros(3), yaw, station, station_vel)
        return Setpoint(t_s, SetpointKind.ACCELERATION, out.accel_ned_mps2, yaw)


def _flat(v: FloatArray) -> FloatArray:
    """Eq. 40: the station moves horizontally with the pad; its vertical velocity is zero."""
    return np.array([float(v[0]), float(v[1]), 0.0])


@dataclass(frozen=True)
class _PlanColumns:
    """A plan's times, controls (one list per step) and states (one per knot) as Python
    floats: the plan is sampled every period and new at the replanning rate."""

    plan: PlanArraysLike
    times: list[float]
    controls: list[list[float]]
    states: list[list[float]]

    @staticmethod
    def of(plan: PlanArraysLike | None) -> _PlanColumns | None:
        """None unless the arrays are consistently shaped and finite, with strictly increasing
        times (as :func:`_plan_usable` requires)."""
        if plan is None:
            return None
        times, states, controls = (np.asarray(a, dtype=np.float64)
                                   for a in (plan.times_s, plan.states, plan.controls))
        n = controls.shape[-1] if controls.ndim == 2 else 0
        if not (n > 0 and controls.shape == (3, n) and states.shape == (6, n + 1)
                and times.shape == (n + 1,)):
            return None
        t = times.tolist()
        if not (all(map(math.isfinite, t)) and all(a < b for a, b in itertools.pairwise(t))
                and np.isfinite(states).all()
                and np.isfinite(controls).all()):
            return None
        return _PlanColumns(plan, t, controls.T.tolist(), states.T.tolist())

    def sample(self, tau_s: float) -> tuple[list[float], list[float]] | None:
        """The control of the step containing ``tau_s`` after the plan's start (zero-order
        hold) and the state interpolated linearly there; None past the plan's end. A step
        boundary reached up to 1 µs early (sums of 0.01 s) counts as reached."""
        times = self.times
        n = len(times) - 1
        if tau_s >= times[n]:
            return None
        k = min(max(bisect.bisect_right(times, tau_s + 1e-6) - 1, 0), n - 1)
        span = times[k + 1] - times[k]
        w = 0.0 if span <= 0.0 else min(1.0, max(0.0, (tau_s - times[k]) / span))
        a, b = self.states[k], self.states[k + 1]
        return list(self.controls[k]), [(1.0 - w) * a[i] + w * b[i] for i in range(6)]


def _read_only(plan: PlanArraysLike | None) -> bool:
    """The plan's arrays cannot change (NumPy arrays that are not writeable)."""
    return plan is not None and all(
        type(a) is np.ndarray and not a.flags.writeable
        for a in (plan.times_s, plan.states, plan.controls))


def _plan_usable(out: PlannerOutputLike, entered_t_s: float,
                 checked: PlanArraysLike | None = None) -> bool:
    """A plan made during this approach, with finite, consistently shaped arrays (``checked``:
    a read-only plan whose arrays passed already)."""
    plan = out.plan
    if plan is None or not _finite_array(out.plan_t0_s) or out.plan_t0_s < entered_t_s - 1e-9:
        return False
    if plan is checked:
        return True
    if not (_finite_array(plan.times_s) and _finite_array(plan.states)
            and _finite_array(plan.controls)):
        return False
    n = np.shape(plan.controls)[-1]
    return bool(np.shape(plan.controls) == (3, n) and np.shape(plan.states) == (6, n + 1)
                and np.shape(plan.times_s) == (n + 1,) and n > 0
                and np.all(np.diff(np.asarray(plan.times_s, dtype=np.float64)) > 0.0))
