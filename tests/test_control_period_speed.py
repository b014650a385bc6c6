"""Session 5's shortcuts in control, the planner's per-period step, the touchdown guard, the
platform, the inner loop's wrapper and the quaternion helpers give the very doubles of the
code they replace (docs/results.md, "Session 5: control, planner step, vehicle glue (H5)").

The code as it was before (session 4) is kept here as the reference and compared bit for bit,
hypothesis choosing the inputs (±1e308, -0.0, NaN, ±inf, the limits' edges, other dtypes and
shapes, unpickled arrays); tests/test_period_fast_paths.py compares the clamp and the chase
with their NumPy originals as well, and tests/test_record_replay.py the whole pipeline.
"""

from __future__ import annotations

import ctypes
import dataclasses
import math
import pickle
from typing import Any

import numpy as np
import pytest
from bitwise import same_bits
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from companion.control.attitude import (
    AttitudeSetpoint,
    FlightStackParams,
    _sane,
    attitude_from_accel,
)
from companion.control.chase import ChaseInputs, ChaseOutput, HoverChase
from companion.control.mixer import RotorSpeeds
from companion.control.setpoint import (
    ClampedSetpoint,
    ClampFlag,
    Setpoint,
    SetpointKind,
    _finite_scalars,
    _governed_velocity,
    _limit_vertical,
    _speed_governor,
    clamp_setpoint,
    floats3,
    hold_setpoint,
    limit_norm,
    new_setpoint,
)
from companion.geometry import quat_mul, quat_to_rot, wrap_angle
from companion.planning.receding import (
    PlannerOutput,
    PlannerStatus,
    RecedingHorizonPlanner,
    TargetPrediction,
    _finite_vec3,
    _finite_vec3s,
    clamp_accel,
)
from companion.planning.touchdown_guard import GuardResult, TouchdownGuard
from companion.profile import GRAVITY_MPS2, DescentGuard, Profile, Safety, load_named_profile
from companion.sim.inner_kernel import N_PAR, N_STATE, InnerKernel, _library
from companion.sim.platform import Platform, PlatformConfig, PlatformState
from companion.sim.world import World, WorldConfig

FloatArray = NDArray[np.float64]


@pytest.fixture(scope="module")
def paper() -> Profile:
    return load_named_profile("paper")


def _outcome(f: Any, *args: Any, **kwargs: Any) -> Any:
    try:
        return f(*args, **kwargs)
    except (ValueError, TypeError, OverflowError, IndexError) as e:
        return type(e)


_special = st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-300, math.inf, -math.inf, math.nan])
_ordinary = st.floats(-50.0, 50.0, allow_nan=False)
_num = st.one_of(_ordinary, _ordinary, _ordinary, _special)
_vec = st.lists(_num, min_size=3, max_size=3).map(lambda v: np.array(v, dtype=np.float64))
# an unpickled array has a dtype object of its own (equal to float64, not the same object)
_any_vec = st.one_of(_vec, _vec, _vec.map(lambda v: pickle.loads(pickle.dumps(v))))


# --- the fast constructors ------------------------------------------------------------------


def test_the_fast_constructors_build_what_the_constructors_build() -> None:
    a, p, v = np.array([0.1, -0.2, 0.3]), np.array([1.0, 2.0, -3.0]), np.zeros(3)
    for got, want in (
        (new_setpoint(1.5, SetpointKind.PVA, a, 0.2, p, v),
         Setpoint(1.5, SetpointKind.PVA, a, 0.2, p, v)),
        (new_setpoint(1.5, SetpointKind.ACCELERATION, a, 0.2),
         Setpoint(1.5, SetpointKind.ACCELERATION, a, 0.2)),
    ):
        assert same_bits(got, want) and got == want
        assert vars(got).keys() == vars(want).keys()
        assert same_bits(pickle.loads(pickle.dumps(got)), want)
        assert same_bits(dataclasses.replace(got, yaw_rad=0.5), dataclasses.replace(want, yaw_rad=0.5))
        with pytest.raises(dataclasses.FrozenInstanceError):
            got.t_s = 2.0  # type: ignore[misc]


# --- the setpoint clamp: session 4's float code ---------------------------------------------


def _ref4_floats3(v: object) -> list[float]:
    if type(v) is np.ndarray and v.dtype == np.float64 and v.shape == (3,):
        return list(v.tolist())
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"a setpoint vector must have 3 entries (NED), got shape {a.shape}")
    return list(a.tolist())


def _ref4_clamp(sp: Setpoint, safety: Safety, *, hold_pos_ned_m: FloatArray | None = None,
                hold_yaw_rad: float = 0.0, vehicle_vel_ned_mps: FloatArray | None = None,
                ground_down_m: float | None = None) -> ClampedSetpoint:
    accel = _ref4_floats3(sp.accel_ned_mps2)
    pos = None if sp.pos_ned_m is None else _ref4_floats3(sp.pos_ned_m)
    vel = None if sp.vel_ned_mps is None else _ref4_floats3(sp.vel_ned_mps)
    flags: set[ClampFlag] = set()
    pva_complete = sp.kind is not SetpointKind.PVA or (pos is not None and vel is not None)
    if not (pva_complete and _finite_scalars(sp.t_s, sp.yaw_rad, *accel, *(pos or ()),
                                             *(vel or ()))):
        hold = hold_setpoint(sp.t_s, sp.kind, hold_yaw_rad, hold_pos_ned_m)
        return ClampedSetpoint(hold, frozenset({ClampFlag.NON_FINITE}))
    ax, ay, hit = limit_norm(accel[0], accel[1], safety.max_horizontal_accel_mps2)
    if hit:
        flags.add(ClampFlag.HORIZONTAL_ACCEL)
    a_v = safety.max_vertical_accel_mps2
    az, hit = _limit_vertical(accel[2], a_v, a_v)
    if hit:
        flags.add(ClampFlag.VERTICAL_ACCEL)
    v_veh = _governed_velocity(vehicle_vel_ned_mps)
    if v_veh is not None:
        ax, ay, az, hit_h, hit_v = _speed_governor(ax, ay, az, v_veh, safety)
        if hit_h:
            flags.add(ClampFlag.HORIZONTAL_SPEED)
        if hit_v:
            flags.add(ClampFlag.VERTICAL_SPEED)
    if sp.kind is SetpointKind.PVA:
        assert pos is not None and vel is not None
        vx, vy, hit = limit_norm(vel[0], vel[1], safety.max_horizontal_speed_mps)
        if hit:
            flags.add(ClampFlag.HORIZONTAL_SPEED)
        vz, hit = _limit_vertical(vel[2], safety.max_descent_mps, safety.max_climb_mps)
        if hit:
            flags.add(ClampFlag.VERTICAL_SPEED)
        vel = [vx, vy, vz]
        if ground_down_m is not None and math.isfinite(ground_down_m):
            ceiling_z = ground_down_m - safety.max_altitude_m
            if pos[2] < ceiling_z:
                pos = [pos[0], pos[1], ceiling_z]
                flags.add(ClampFlag.ALTITUDE)
    out = Setpoint(sp.t_s, sp.kind, np.array([ax, ay, az]), wrap_angle(sp.yaw_rad),
                   None if pos is None else np.array(pos), None if vel is None else np.array(vel))
    return ClampedSetpoint(out, frozenset(flags))


def _near_limit(safety: Safety) -> st.SearchStrategy[FloatArray]:
    """Accelerations around the horizontal and vertical limits (the margin of the shortcut)."""
    a_h, a_v = safety.max_horizontal_accel_mps2, safety.max_vertical_accel_mps2
    return st.tuples(st.floats(0.99, 1.01), st.floats(-math.pi, math.pi),
                     st.floats(-1.01 * a_v, 1.01 * a_v), st.sampled_from([1.0, 0.0, -0.0])).map(
        lambda r: np.array([r[3] * r[0] * a_h * math.cos(r[1]), r[0] * a_h * math.sin(r[1]),
                            r[2]]))


@settings(max_examples=500, deadline=None)
@given(data=st.data(), kind=st.sampled_from(list(SetpointKind)),
       t=st.one_of(_ordinary, _special, st.integers(0, 5)), yaw=st.one_of(_ordinary, _special),
       pos=st.one_of(st.none(), _any_vec), vel=st.one_of(st.none(), _any_vec),
       vehicle_vel=st.one_of(st.none(), _any_vec), ground=st.one_of(st.none(), _ordinary))
def test_the_clamp_is_session_4s_clamp(paper: Profile, data: st.DataObject, kind: SetpointKind,
                                       t: Any, yaw: float, pos: Any, vel: Any, vehicle_vel: Any,
                                       ground: Any) -> None:
    s = paper.safety
    accel = data.draw(st.one_of(_any_vec, _near_limit(s)))
    if vehicle_vel is not None and data.draw(st.booleans()):  # at the speed limits
        vehicle_vel = vehicle_vel * 0.0 + np.array([
            s.max_horizontal_speed_mps * data.draw(st.floats(0.95, 1.05)), 0.0,
            data.draw(st.sampled_from([s.max_descent_mps, -s.max_climb_mps, 0.0]))])
    sp = Setpoint(t, kind, accel, yaw, pos, vel)
    kw = dict(hold_pos_ned_m=pos, hold_yaw_rad=0.3, vehicle_vel_ned_mps=vehicle_vel,
              ground_down_m=ground)
    got, want = clamp_setpoint(sp, s, **kw), _ref4_clamp(sp, s, **kw)
    assert same_bits(got, want) and got.flags == want.flags


def test_floats3_is_session_4s() -> None:
    for v in (np.array([1.0, -0.0, 3.0]), pickle.loads(pickle.dumps(np.array([1.0, 2.0, 3.0]))),
              np.array([1.0, 2.0, 3.0]).astype(">f8"), np.array([1, 2, 3], dtype=np.int32),
              [1.0, 2.0, 3.0], np.zeros((1, 3)), np.arange(6.0)[::2]):
        assert same_bits(floats3(v), _ref4_floats3(v))
    for bad in (np.zeros(2), np.zeros((3, 2)), [1.0]):
        with pytest.raises(ValueError, match="3 entries"):
            floats3(bad)


# --- the chase: session 4's loops -----------------------------------------------------------


class _Ref4Chase(HoverChase):
    """HoverChase.step as in session 4 (list comprehensions, one isfinite per number)."""

    def step(self, inputs: ChaseInputs, t_s: float) -> ChaseOutput:
        if not math.isfinite(t_s):
            raise ValueError(f"chase step: t_s = {t_s} is not finite")
        if self._last_t_s is not None and t_s < self._last_t_s:
            raise ValueError(f"chase step: t_s = {t_s} is before the last step {self._last_t_s}")
        dt = 0.0 if self._last_t_s is None else t_s - self._last_t_s
        self._last_t_s = t_s
        ff_in = inputs.station_accel_ned_mps2
        vectors = [_ref4_floats3(v) for v in (
            inputs.station_pos_ned_m, inputs.station_vel_ned_mps,
            inputs.vehicle_pos_ned_m, inputs.vehicle_vel_ned_mps)]
        ff = [0.0, 0.0, 0.0] if ff_in is None else _ref4_floats3(ff_in)
        if not all(map(math.isfinite, (*vectors[0], *vectors[1], *vectors[2], *vectors[3], *ff))):
            zero = np.zeros(3)
            return ChaseOutput(t_s, zero, zero, self.integral_ned_m_s, False, False, False)
        station_pos, station_vel, pos, vel = vectors
        kp, kd, ki, lim, integral = self._kp, self._kd, self._ki, self._i_limit, self._integral
        e = [station_pos[i] - pos[i] for i in range(3)]
        e_dot = [station_vel[i] - vel[i] for i in range(3)]
        candidate = [min(max(integral[i] + e[i] * dt, -lim), lim) for i in range(3)]
        pd = [kp[i] * e[i] + kd[i] * e_dot[i] for i in range(3)]
        raw = [pd[i] + ki[i] * candidate[i] for i in range(3)]
        sat_h = not math.hypot(raw[0], raw[1]) <= self._a_h
        sat_v = not abs(raw[2]) <= self._a_v
        if not sat_h and math.isfinite(candidate[0]) and math.isfinite(candidate[1]):
            integral[0], integral[1] = candidate[0], candidate[1]
        if not sat_v and math.isfinite(candidate[2]):
            integral[2] = candidate[2]
        u = [_ref4_saturated(pd[i] + ki[i] * integral[i]) for i in range(3)]
        ax, ay, _ = limit_norm(u[0], u[1], self._a_h)
        az = min(max(u[2], -self._a_v), self._a_v)
        if ff[0] or ff[1] or ff[2]:
            ax, ay, _ = limit_norm(ax + ff[0], ay + ff[1], self._a_h_max)
            az = min(max(az + ff[2], -self._a_v), self._a_v)
        return ChaseOutput(
            t_s, np.array([ax, ay, az]), np.array(e), self.integral_ned_m_s, sat_h, sat_v, True)


def _ref4_saturated(x: float) -> float:
    if math.isfinite(x):
        return x
    if math.isnan(x):
        return 0.0
    return 1e300 if x > 0.0 else -1e300


_big = st.one_of(_num, st.sampled_from([1e200, -1e200, 3e307, -3e307]))
_chase_vec = st.lists(_big, min_size=3, max_size=3).map(np.array)


@settings(max_examples=300, deadline=None)
@given(steps=st.lists(st.tuples(st.tuples(_chase_vec, _chase_vec, _chase_vec, _chase_vec,
                                          st.one_of(st.none(), _chase_vec)),
                                st.floats(0.0, 0.5)), min_size=1, max_size=10),
       brake=st.booleans())
def test_the_chase_is_session_4s_chase(paper: Profile, steps: list[Any], brake: bool) -> None:
    new = HoverChase(paper.control, paper.safety, brake=brake)
    ref = _Ref4Chase(paper.control, paper.safety, brake=brake)
    t = 0.0
    for vectors, dt in steps:
        t += dt
        inputs = ChaseInputs(*vectors)
        assert same_bits(new.step(inputs, t), ref.step(inputs, t))
        assert new._integral == ref._integral


# --- the touchdown guard: the array code as it was --------------------------------------------


def _ref4_guard(g: TouchdownGuard, sp: Setpoint, vehicle_pos_ned_m: Any, vehicle_vel_ned_mps: Any,
                platform_top_down_m: float, platform_vel_down_mps: float = 0.0) -> GuardResult:
    pos = np.asarray(vehicle_pos_ned_m, dtype=np.float64).reshape(3)
    vel = np.asarray(vehicle_vel_ned_mps, dtype=np.float64).reshape(3)
    if not (np.isfinite(pos).all() and np.isfinite(vel).all()
            and math.isfinite(platform_top_down_m) and math.isfinite(platform_vel_down_mps)):
        return GuardResult(sp, False, math.nan)
    height_m = platform_top_down_m - float(pos[2])
    descent = float(vel[2]) - platform_vel_down_mps
    v_allow = g.allowed_descent_mps(height_m)
    a_max = max(g.max_down_accel_mps2(height_m, descent), -g._a_v)
    accel = np.asarray(sp.accel_ned_mps2, dtype=np.float64).copy()
    limited = bool(accel[2] > a_max)
    if limited:
        accel[2] = a_max
    new_pos, new_vel = sp.pos_ned_m, sp.vel_ned_mps
    if sp.kind is SetpointKind.PVA and new_pos is not None and new_vel is not None:
        v_max = platform_vel_down_mps + v_allow
        if float(new_vel[2]) > v_max:
            new_vel = np.array([new_vel[0], new_vel[1], v_max])
            limited = True
        z_max = float(pos[2]) + v_max / g.gain_per_s
        if float(new_pos[2]) > z_max:
            new_pos = np.array([new_pos[0], new_pos[1], z_max])
            limited = True
    if not limited:
        return GuardResult(sp, False, v_allow)
    return GuardResult(dataclasses.replace(sp, accel_ned_mps2=accel, pos_ned_m=new_pos,
                                           vel_ned_mps=new_vel), True, v_allow)


_guard_vec = st.lists(st.one_of(st.floats(-5.0, 5.0), _num), min_size=3, max_size=3).map(np.array)
_guard_any = st.one_of(_guard_vec, _guard_vec, _guard_vec.map(lambda v: pickle.loads(pickle.dumps(v))),
                       _guard_vec.map(list), _guard_vec.map(lambda v: v.reshape(1, 3)),
                       _guard_vec.map(lambda v: v.astype(np.float32)))


@settings(max_examples=500, deadline=None)
@given(kind=st.sampled_from(list(SetpointKind)), accel=_guard_any, pos=_guard_any,
       vel=_guard_any, vehicle_pos=_guard_any, vehicle_vel=_guard_any,
       top=st.one_of(st.floats(-3.0, 0.0), _special), top_vel=st.one_of(st.floats(-1.0, 1.0),
                                                                       _special))
def test_the_guard_is_the_array_guard(paper: Profile, kind: SetpointKind, accel: Any, pos: Any,
                                      vel: Any, vehicle_pos: Any, vehicle_vel: Any, top: float,
                                      top_vel: float) -> None:
    g = TouchdownGuard(DescentGuard(), paper.safety)
    sp = Setpoint(1.0, kind, accel, 0.1, pos, vel)
    got = _outcome(g.apply, sp, vehicle_pos, vehicle_vel, top, top_vel)
    want = _outcome(_ref4_guard, g, sp, vehicle_pos, vehicle_vel, top, top_vel)
    assert same_bits(got, want)
    if isinstance(got, GuardResult) and got.limited:  # never the caller's arrays
        assert got.setpoint.accel_ned_mps2 is not accel


def test_the_guard_limits_a_descent_near_the_top(paper: Profile) -> None:
    """The limiting branches, which random inputs reach only now and then."""
    g = TouchdownGuard(DescentGuard(), paper.safety)
    n = 0
    for kind in SetpointKind:
        for az in (0.0, 1.5, 4.0):
            for vz in (0.2, 1.0, 2.5):
                sp = Setpoint(1.0, kind, np.array([0.1, -0.2, az]), 0.0,
                              np.array([0.0, 0.0, -0.2]), np.array([0.0, 0.0, vz]))
                args = (np.array([0.0, 0.0, -0.6]), np.array([0.1, 0.0, vz]), -0.1, 0.05)
                got, want = g.apply(sp, *args), _ref4_guard(g, sp, *args)
                assert same_bits(got, want)
                n += got.limited
    assert n >= 9


# --- the planner's per-period step ------------------------------------------------------------


@settings(max_examples=300, deadline=None)
@given(vectors=st.lists(st.one_of(_any_vec, _vec.map(list), _vec.map(lambda v: v.reshape(3, 1)),
                                  st.just(np.array(["1", "2", "x"])), st.just(np.zeros(2)),
                                  _vec.map(lambda v: v.astype(np.complex128))),
                        min_size=1, max_size=6))
def test_the_finiteness_of_several_vectors_is_each_ones(vectors: list[Any]) -> None:
    assert _finite_vec3s(*vectors) == all(map(_finite_vec3, vectors))


def _ref4_clamp_accel(a: FloatArray, safety: Safety) -> FloatArray:
    x, y, z = (v if math.isfinite(v) else 0.0 for v in np.asarray(a, dtype=np.float64).tolist())
    h = math.hypot(x, y)
    if h > safety.max_horizontal_accel_mps2:
        s = safety.max_horizontal_accel_mps2 / h
        x, y = x * s, y * s
    z = min(max(z, -safety.max_vertical_accel_mps2), safety.max_vertical_accel_mps2)
    return np.array([x, y, z])


@settings(max_examples=300, deadline=None)
@given(a=st.one_of(_vec, st.lists(_big, min_size=3, max_size=3).map(np.array)))
def test_clamp_accel_is_session_4s(paper: Profile, a: FloatArray) -> None:
    assert same_bits(clamp_accel(a, paper.safety), _ref4_clamp_accel(a, paper.safety))


@pytest.fixture(scope="module")
def planner(paper: Profile) -> RecedingHorizonPlanner:
    return RecedingHorizonPlanner(paper.planner, paper.safety, paper.pad)


def test_the_planners_step_between_solves_is_session_4s(paper: Profile,
                                                       planner: RecedingHorizonPlanner) -> None:
    """Following a read-only plan (its commands taken apart and clamped once) and a writeable
    one (every period through clamp_accel) gives session 4's command at every time; a bad
    input is reported as before."""
    planner.reset()
    pos, vel = np.array([-1.0, 0.3, -1.6]), np.array([0.2, 0.0, 0.0])
    target = TargetPrediction.constant_velocity(np.array([0.0, 0.0, -0.1]),
                                                np.array([1.0, 0.0, 0.0]), 0.0, 1.0)
    first = planner.step(2.0, pos, vel, target)
    assert first.status is PlannerStatus.REPLANNED and first.plan is not None
    plan = first.plan
    dt, n = planner.problem.dt_s, planner.problem.n_steps
    # a second, writeable plan with odd numbers in it: huge, NaN, inf
    odd = plan.controls.copy()
    odd[:, 3] = (1e308, -1e308, 7.0)
    odd[:, 4] = (math.nan, 1.0, math.inf)
    writeable = dataclasses.replace(plan, controls=odd)
    checked = 0
    for p in (plan, writeable, plan):
        planner._plan = p
        for i in range(3 * n + 5):
            t = 2.0 + i * dt / 3.0
            planner._last_solve_t_s = t  # (no solve due: every k of the plan, and its end)
            got = planner.step(t, pos, vel, target)
            tau = t - 2.0
            if tau >= n * dt - 1e-12:
                want_cmd = np.zeros(3)
                want_status = PlannerStatus.PLAN_ENDED
            else:
                k = min(max(math.floor(tau / dt + 1e-9), 0), n - 1)
                want_cmd = _ref4_clamp_accel(p.controls[:, k], paper.safety)
                want_status = PlannerStatus.FOLLOWING
            want = PlannerOutput(t, want_cmd, want_status, False, p, 2.0, None)
            assert same_bits(got, want), (i, got.status)
            checked += 1
    assert checked == 3 * (3 * n + 5)
    planner._plan, planner._last_solve_t_s = plan, 2.0
    for bad in (np.array([math.nan, 0.0, 0.0]), np.array([1e308, 1e308, 1e308]) * 10):
        assert planner.step(2.01, bad, vel, target).status is PlannerStatus.INVALID_INPUT
        assert planner.step(2.01, pos, bad, target).status is PlannerStatus.INVALID_INPUT
        bad_target = dataclasses.replace(target, vel_final_ned_mps=bad)
        assert planner.step(2.01, pos, vel, bad_target).status is PlannerStatus.INVALID_INPUT
    # other float64 arrays (unpickled, big-endian) and lists are taken as before
    for other in (pickle.loads(pickle.dumps(pos)), pos.astype(">f8"), pos.tolist()):
        assert same_bits(planner.step(2.01, other, vel, target), planner.step(2.01, pos, vel, target))
    # and a replan from them solves the same problem
    plans = []
    for other in (pos, pos.astype(">f8")):
        planner.reset()
        out = planner.step(5.0, other, vel, target)
        assert out.status is PlannerStatus.REPLANNED and out.plan is not None
        plans.append(out)
    assert same_bits(plans[0].accel_cmd_ned_mps2, plans[1].accel_cmd_ned_mps2)
    assert same_bits(plans[0].plan.states, plans[1].plan.states)  # type: ignore[union-attr]
    planner._plan, planner._plan_t0_s, planner._last_solve_t_s = plan, 2.0, 2.0
    # three finite numbers whose sum overflows are finite
    huge = np.array([1e308, 1e308, 0.0])
    assert planner.step(2.01, huge, vel, target).status is PlannerStatus.FOLLOWING


# --- the platform -----------------------------------------------------------------------------


_patterns = [
    PlatformConfig(pattern="straight", speed_mps=2.0, heading_deg=30.0, start_ned_m=(1.0, -2.0)),
    PlatformConfig(pattern="straight", speed_mps=0.0, heading_deg=-170.0),
    PlatformConfig(pattern="circle", speed_mps=3.0, radius_m=5.0, turn_direction="left"),
    PlatformConfig(pattern="figure8", speed_mps=2.0, radius_m=4.0),
    PlatformConfig(pattern="reverse_box", speed_mps=1.5, box_length_m=6.0),
    PlatformConfig(pattern="reverse_box", speed_mps=2.0, box_length_m=6.0, reverse_turn="arc"),
    PlatformConfig(pattern="random_turns", speed_mps=2.0, turn_rate_max_dps=30.0),
    PlatformConfig(pattern="stop_and_go", speed_mps=2.0, cruise_s=1.0, stop_s=0.5),
]


def _ref4_platform_state(p: Platform, t_s: float) -> PlatformState:
    k = p._planar(t_s)
    return PlatformState(t_s, np.array([k.n, k.e, p.down_m]), np.array([k.vn, k.ve, 0.0]),
                         wrap_angle(k.yaw), k.yaw_rate, np.array([k.an, k.ae, 0.0]))


@pytest.mark.parametrize("config", _patterns, ids=lambda c: f"{c.pattern}_{c.speed_mps}")
def test_the_platform_state_is_session_4s(config: PlatformConfig) -> None:
    a = Platform(config, 0.5, np.random.default_rng(3))
    b = Platform(config, 0.5, np.random.default_rng(3))
    times = [*np.random.default_rng(1).uniform(0.0, 40.0, 300).tolist(), 0.0, 0.005, 12.3]
    for t in times:
        assert same_bits(a.state(t), _ref4_platform_state(b, t))
    with pytest.raises(ValueError, match="finite and ≥ 0"):
        a.state(math.nan)


# --- the inner loop's wrapper -----------------------------------------------------------------


class _Ref4Kernel:
    """InnerKernel as in session 4: NumPy buffers and inner_fly with argtypes."""

    def __init__(self, new: InnerKernel, lib: ctypes.CDLL) -> None:
        self._fly = lib.inner_fly
        self._par = np.array(new._par[:], dtype=np.float64)
        self._lo = new._lo
        self._state = np.zeros(N_STATE)
        self._sp = np.zeros(7)
        self._ptrs = [a.ctypes.data for a in (self._state, self._par, self._sp)]

    def fly(self, v: Any, sp: AttitudeSetpoint | None, rotor_cmd: RotorSpeeds, n: int,
            dt_s: float, wind_n: float, wind_e: float, wind_d: float,
            prev_bottom_m: float) -> tuple[int, float]:
        par = self._par
        par[5] = self._lo if v.armed else 0.0
        par[7] = v.motor_alpha(dt_s)
        if sp is not None:
            self._sp[:] = (sp.roll_rad, sp.pitch_rad, sp.yaw_rad, sp.collective_radps,
                           sp.p_radps, sp.q_radps, sp.r_radps)
        else:
            self._sp[:4] = rotor_cmd
        self._state[:] = (v.pn, v.pe, v.pd, v.vn, v.ve, v.vd, v.qw, v.qx, v.qy, v.qz, v.p, v.q,
                          v.r, v.w1, v.w2, v.w3, v.w4, v.accel_n, v.accel_e, v.accel_d,
                          prev_bottom_m)
        done = self._fly(*self._ptrs, sp is not None, n, dt_s, wind_n, wind_e, wind_d)
        (v.pn, v.pe, v.pd, v.vn, v.ve, v.vd, v.qw, v.qx, v.qy, v.qz, v.p, v.q, v.r,
         v.w1, v.w2, v.w3, v.w4, v.accel_n, v.accel_e, v.accel_d, prev) = self._state.tolist()
        return int(done), prev


_VEHICLE_FIELDS = ("pn", "pe", "pd", "vn", "ve", "vd", "qw", "qx", "qy", "qz", "p", "q", "r",
                   "w1", "w2", "w3", "w4", "accel_n", "accel_e", "accel_d")


def test_the_inner_wrapper_flies_as_session_4s(paper: Profile) -> None:
    lib = _library()
    if lib is None:
        pytest.skip("no C compiler here: the world runs the Python inner loop")
    wa, wb = World(paper, WorldConfig(), seed=0), World(paper, WorldConfig(), seed=0)
    new = InnerKernel(lib, wa.vehicle, wa._params, 0.05, -0.1)
    ref = _Ref4Kernel(new, lib)
    assert len(new._par) == N_PAR
    rng = np.random.default_rng(7)
    va, vb = wa.vehicle, wb.vehicle
    for i in range(200):
        state = rng.normal(0.0, 1.0, len(_VEHICLE_FIELDS)).tolist()
        state[6:10] = (np.array(state[6:10]) / np.linalg.norm(state[6:10])).tolist()
        state[13:17] = (600.0 + 50.0 * np.array(state[13:17])).tolist()
        state[2] = -abs(state[2]) - 0.5 if i % 4 else 0.08  # now and then at the top
        for v in (va, vb):
            for name, x in zip(_VEHICLE_FIELDS, state, strict=True):
                setattr(v, name, x)
            v.armed = bool(i % 5)
        if i % 3:
            sp: AttitudeSetpoint | None = AttitudeSetpoint(*rng.normal(0.0, 0.2, 4).tolist(),
                                                           *rng.normal(0.0, 0.1, 3).tolist())
            rotors = RotorSpeeds(0.0, 0.0, 0.0, 0.0)
        else:
            sp, rotors = None, RotorSpeeds(*(600.0 + rng.normal(0.0, 30.0, 4)).tolist())
        n = int(rng.integers(1, 30))
        dt = 0.001 if i % 7 else 0.0005
        wn, we, wd = rng.normal(0.0, 2.0, 3).tolist()
        prev = float(rng.normal(-0.5, 0.3))
        got = new.fly(va, sp, rotors, n, dt, wn, we, wd, prev)
        want = ref.fly(vb, sp, rotors, n, dt, wn, we, wd, prev)
        assert same_bits(got, want)
        assert same_bits([getattr(va, f) for f in _VEHICLE_FIELDS],
                     [getattr(vb, f) for f in _VEHICLE_FIELDS])


# --- the flight stack's attitude --------------------------------------------------------------


def _ref4_attitude(params: FlightStackParams, a_n_mps2: float, a_e_mps2: float, a_d_mps2: float,
                   yaw_rad: float, *, exact: bool = False) -> AttitudeSetpoint:
    """attitude_from_accel as in session 4 (_sane on each component, the constructor)."""
    a_n, a_e, a_d = _sane(a_n_mps2), _sane(a_e_mps2), _sane(a_d_mps2)
    yaw = yaw_rad if math.isfinite(yaw_rad) else 0.0
    g = GRAVITY_MPS2
    c, s = math.cos(yaw), math.sin(yaw)
    max_tilt = params.max_tilt_rad
    w_h = params.hover_rotor_speed_radps
    if not exact:
        theta = -(a_n * c + a_e * s) / g
        phi = (-a_n * s + a_e * c) / g
        tilt = math.hypot(phi, theta)
        if tilt > max_tilt:
            phi, theta = phi * max_tilt / tilt, theta * max_tilt / tilt
        d_w_f = -params.mass_kg * a_d / (8.0 * params.k_f_n_per_rad2ps2 * w_h)
        return AttitudeSetpoint(phi, theta, yaw, d_w_f)
    fx = -(a_n * c + a_e * s)
    fy = -(-a_n * s + a_e * c)
    fz = max(g - a_d, 0.05 * g)
    horiz = math.hypot(fx, fy)
    max_horiz = fz * math.tan(max_tilt)
    if horiz > max_horiz:
        fx, fy = fx * max_horiz / horiz, fy * max_horiz / horiz
    norm = math.sqrt(fx * fx + fy * fy + fz * fz)
    theta = math.atan2(fx, fz)
    phi = math.asin(-fy / norm)
    thrust_n = params.mass_kg * norm
    w_total = math.sqrt(thrust_n / (4.0 * params.k_f_n_per_rad2ps2))
    return AttitudeSetpoint(phi, theta, yaw, w_total - w_h)


_accel = st.one_of(_num, st.sampled_from([1000.0, -1000.0, 999.9999999999999, 1000.0000000000001,
                                          1e4, -1e4]), st.integers(-1200, 1200))


@settings(max_examples=400, deadline=None)
@given(a=st.tuples(_accel, _accel, _accel), yaw=st.one_of(_ordinary, _special),
       exact=st.booleans(), numpy_scalars=st.booleans())
def test_the_attitude_is_session_4s(paper: Profile, a: tuple[Any, Any, Any], yaw: float,
                                    exact: bool, numpy_scalars: bool) -> None:
    params = FlightStackParams.from_profile(paper)
    if numpy_scalars:
        a = tuple(np.float64(x) for x in a)  # type: ignore[assignment]
    got = attitude_from_accel(params, *a, yaw, exact=exact)
    want = _ref4_attitude(params, *a, yaw, exact=exact)
    assert same_bits(got, want)
    assert all(math.isfinite(getattr(got, f.name)) for f in dataclasses.fields(got))


# --- quaternions ------------------------------------------------------------------------------


def _ref4_quat_to_rot(q: Any) -> FloatArray:
    w, x, y, z = (float(v) for v in q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def _ref4_quat_mul(a: Any, b: Any) -> FloatArray:
    aw, ax, ay, az = (float(v) for v in a)
    bw, bx, by, bz = (float(v) for v in b)
    return np.array([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


_q = st.lists(st.one_of(st.floats(-1.0, 1.0), _num), min_size=4, max_size=4)
_quats = st.one_of(_q.map(np.array), _q.map(np.array), _q, _q.map(tuple),
                   _q.map(lambda v: pickle.loads(pickle.dumps(np.array(v)))),
                   _q.map(lambda v: np.array(v, dtype=np.float32)),
                   st.lists(st.integers(-3, 3), min_size=4, max_size=4).map(np.array),
                   _q.map(lambda v: np.array(v).reshape(4, 1)),
                   st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=5))


@settings(max_examples=500, deadline=None)
@given(a=_quats, b=_quats)
def test_the_quaternion_helpers_are_session_4s(a: Any, b: Any) -> None:
    with np.errstate(all="ignore"):
        for got, want in ((_outcome(quat_mul, a, b), _outcome(_ref4_quat_mul, a, b)),
                          (_outcome(quat_to_rot, a), _outcome(_ref4_quat_to_rot, a))):
            assert same_bits(got, want)
    r = _outcome(quat_to_rot, a)
    if isinstance(r, np.ndarray):
        assert r.flags.c_contiguous and r.flags.writeable
