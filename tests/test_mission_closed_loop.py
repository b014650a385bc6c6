"""The supervisor flying a double integrator: a whole landing, and an abort, in closed loop.

The tracker is the truth; the "planner" is the minimum-energy double-integrator guidance law
(a stand-in for the DDP, which another test suite covers): it lands within its 1 s horizon
once the time-to-go drops to 1 s, and then says the plan is latched.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from companion.messages import VehicleState
from companion.mission.events import Command, Reason, State
from companion.mission.supervisor import Supervisor, SupervisorInputs
from companion.profile import load_named_profile

P = load_named_profile("paper")
DT = 0.01  # the position loop's 100 Hz


@dataclass(frozen=True)
class Truth:
    t_s: float
    pos_ned_m: np.ndarray
    vel_ned_mps: np.ndarray
    heading_rad: float
    speed_mps: float
    covariance: np.ndarray = field(default_factory=lambda: np.diag([1e-4, 1e-4, 1e-4]))
    confidence: float = 1.0
    since_update_s: float = 0.0


@dataclass(frozen=True)
class GuidancePlan:
    times_s: np.ndarray
    states: np.ndarray
    controls: np.ndarray


@dataclass(frozen=True)
class GuidanceOutput:
    t_s: float
    ok: bool
    latched: bool
    plan_t0_s: float
    plan: GuidancePlan


def guidance_plan(t: float, pos: np.ndarray, vel: np.ndarray, pad: Truth,
                  horizon_s: float = 1.0, n: int = 100, approach_mps: float = 0.6) -> GuidanceOutput:
    """Rendezvous with the pad at rest relative to it, time-to-go from the distance."""
    e = pos - pad.pos_ned_m
    t_go = max(horizon_s, float(np.linalg.norm(e)) / approach_mps)
    dt = horizon_s / n
    states, controls = np.zeros((6, n + 1)), np.zeros((3, n))
    x, v = pos.copy(), vel.copy()
    states[:, 0] = np.r_[x, v]
    for k in range(n):
        tg = max(t_go - k * dt, dt)
        rel, rel_v = x - (pad.pos_ned_m + pad.vel_ned_mps * k * dt), v - pad.vel_ned_mps
        u = -6.0 * rel / tg**2 - 4.0 * rel_v / tg  # minimum ∫u² to (0, 0) at tg
        controls[:, k] = u
        v = v + u * dt
        x = x + v * dt
        states[:, k + 1] = np.r_[x, v]
    end = pad.pos_ned_m + pad.vel_ned_mps * horizon_s
    latched = bool(np.all(np.abs(x - end) <= np.array(P.planner.latch_tolerance_m)))
    arrays = GuidancePlan(np.linspace(0.0, horizon_s, n + 1), states, controls)
    return GuidanceOutput(t, True, latched, t, arrays)


@dataclass
class Run:
    states: list[State]
    transitions: list
    pos: np.ndarray
    vel: np.ndarray
    pad: np.ndarray
    peak_accel: float
    touchdown_offset_m: float | None
    abort_pos: np.ndarray | None


def fly(pad_speed_of_t, seconds: float = 40.0, land: bool = True) -> Run:
    """Arm, take off, track at once in hover, land once tracking; the pad moves north."""
    sup = Supervisor(P)
    pos, vel = np.zeros(3), np.zeros(3)
    pad_pos = np.array([3.0, 0.0, -P.pad.platform_height_m])
    plan, states, transitions = None, [], []
    peak, offset, abort_pos = 0.0, None, None
    for k in range(round(seconds / DT)):
        t = k * DT
        speed = pad_speed_of_t(t)
        pad_vel = np.array([speed, 0.0, 0.0])
        pad_pos = pad_pos + pad_vel * DT
        est = Truth(t, pad_pos.copy(), pad_vel, 0.0, speed)
        on_pad = pos[2] >= pad_pos[2] - 1e-9 and np.all(
            np.abs(pos[:2] - pad_pos[:2]) <= 0.5 * P.pad.platform_length_m)
        on_ground = pos[2] >= 0.0
        contact = bool(on_pad or (on_ground and k > 0 and sup.state is not State.TAKEOFF))
        commands: list[Command] = []
        if k == 0:
            commands = [Command.ARM, Command.TAKEOFF]
        if sup.state is State.HOVER:
            commands.append(Command.TRACK)
        if land and sup.state is State.TRACKING and not states.count(State.APPROACH):
            commands.append(Command.LAND)
        veh = VehicleState(t, pos.copy(), vel.copy(), np.array([1.0, 0.0, 0.0, 0.0]))
        out = sup.step(SupervisorInputs(veh, est, plan, contact, commands=tuple(commands)), t)
        transitions += out.transitions
        if out.state is State.ABORTING and abort_pos is None:
            abort_pos = pos.copy()
        states.append(out.state)
        if out.run_planner and (plan is None or t - plan.plan_t0_s >= 0.1 - 1e-9):
            plan = guidance_plan(t, pos, vel, est)  # 10 Hz
        if out.state is State.TOUCHDOWN and offset is None:
            offset = float(np.linalg.norm(pos[:2] - pad_pos[:2]))
        if out.state in (State.TOUCHDOWN, State.LANDED):
            pos, vel = pos.copy(), pad_vel.copy() if on_pad else np.zeros(3)
            pos = pos + vel * DT
            continue
        a = np.zeros(3) if out.setpoint is None else out.setpoint.accel_ned_mps2
        peak = max(peak, math.hypot(a[0], a[1]))
        vel = vel + a * DT
        pos = pos + vel * DT
        if pos[2] > 0.0:  # the ground
            pos[2], vel = 0.0, np.zeros(3)
    return Run(states, transitions, pos, vel, pad_pos, peak, offset, abort_pos)


def test_a_whole_landing_on_a_moving_platform() -> None:
    run = fly(lambda t: 0.335, seconds=25.0)
    path = [tr.to_state for tr in run.transitions]
    assert path == [State.ARMED, State.TAKEOFF, State.HOVER, State.TRACKING, State.APPROACH,
                    State.FINAL, State.TOUCHDOWN, State.LANDED], run.transitions
    assert run.touchdown_offset_m is not None and run.touchdown_offset_m < 0.10
    assert run.peak_accel <= P.safety.max_horizontal_accel_mps2 + 1e-9
    assert run.states[-1] is State.LANDED


def test_platform_speeding_up_beyond_the_envelope_aborts_and_holds_high() -> None:
    envelope = Supervisor(P).envelope_mps
    # the pad accelerates after the vehicle has reached its chase station
    run = fly(lambda t: 0.335 if t < 12.0 else min(envelope + 0.5, 0.335 + (t - 12.0)),
              seconds=30.0, land=False)
    reasons = [tr.reason for tr in run.transitions]
    assert Reason.PLATFORM_OUT_OF_ENVELOPE in reasons, run.transitions
    assert run.states[-1] is State.ABORT_HOLD
    assert run.abort_pos is not None
    climbed_m = run.abort_pos[2] - run.pos[2]  # NED: up is negative
    assert abs(climbed_m - P.safety.abort_climb_m) <= P.supervisor.takeoff_tolerance_m
    # braked, did not chase on: v²/(2 a_max) = 2.0 m from 4.5 m/s at 5 m/s², plus the PD tail
    assert np.linalg.norm(run.pos[:2] - run.abort_pos[:2]) < 3.0
    assert np.linalg.norm(run.vel) < 0.1
