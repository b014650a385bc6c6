"""The per-period shortcuts of the setpoint clamp, the hover chase, the simulated sensors, the
vehicle state and the runner give the very doubles of the NumPy code they replace
(docs/results.md, "Session 4: control, messages, runner").

The NumPy versions are kept here as the references (as they were before the shortcuts) and
compared bit for bit, hypothesis choosing the inputs (absurd ones included: ±1e308, -0.0,
NaN, ±inf, wrong shapes); the whole pipeline is checked against the reference flight log by
tests/test_record_replay.py.
"""

from __future__ import annotations

import dataclasses
import gc
import math
import pickle
from collections import deque
from typing import Any

import numpy as np
import pytest
from bitwise import same_bits
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from companion.control.chase import ChaseInputs, ChaseOutput, HoverChase
from companion.control.setpoint import (
    ClampedSetpoint,
    ClampFlag,
    Setpoint,
    SetpointKind,
    clamp_setpoint,
    hold_setpoint,
    limit_norm,
)
from companion.geometry import PinholeCamera, quat_mul, quat_to_rot, wrap_angle
from companion.messages import VehicleState
from companion.profile import ControlGains, Profile, Safety, load_named_profile
from companion.sim.run import run_scenario
from companion.sim.scenario import load_scenario, load_scenario_profile
from companion.sim.sensors import SensorConfig, Sensors

FloatArray = NDArray[np.float64]


@pytest.fixture(scope="module")
def paper() -> Profile:
    return load_named_profile("paper")


# the numbers hypothesis draws: ordinary, tiny, huge, signed zeros and non-finite ones
_special = st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-300, math.inf, -math.inf, math.nan])
_ordinary = st.floats(-50.0, 50.0, allow_nan=False)
_num = st.one_of(_ordinary, _ordinary, _ordinary, _special)
_vec = st.lists(_num, min_size=3, max_size=3).map(lambda v: np.array(v, dtype=np.float64))
_finite_vec = st.lists(_ordinary, min_size=3, max_size=3).map(np.array)


# --- the setpoint clamp: the NumPy original ------------------------------------------------


def _ref_all_finite(*values: object) -> bool:
    for v in values:
        if v is None:
            continue
        a = np.asarray(v, dtype=np.float64)
        if a.size == 0 or not np.isfinite(a).all():
            return False
    return True


def _ref_vec3(v: FloatArray | None) -> FloatArray | None:
    if v is None:
        return None
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if a.shape != (3,):
        raise ValueError(f"a setpoint vector must have 3 entries (NED), got shape {a.shape}")
    return a


def _ref_limit_horizontal(v: FloatArray, limit: float) -> tuple[FloatArray, bool]:
    x, y, hit = limit_norm(float(v[0]), float(v[1]), limit)
    return np.array([x, y, float(v[2])]), hit


def _ref_limit_vertical(v: FloatArray, down_max: float, up_max: float) -> tuple[FloatArray, bool]:
    z = float(v[2])
    zc = min(max(z, -up_max), down_max)
    return np.array([float(v[0]), float(v[1]), zc]), zc != z


def _ref_governor(accel: FloatArray, vel: FloatArray, safety: Safety
                  ) -> tuple[FloatArray, bool, bool]:
    a = accel.copy()
    hit_h = False
    vx, vy = float(vel[0]), float(vel[1])
    speed_h = math.hypot(vx, vy)
    if speed_h >= safety.max_horizontal_speed_mps and math.isfinite(speed_h):
        ex, ey = vx / speed_h, vy / speed_h
        along = float(a[0]) * ex + float(a[1]) * ey
        if along > 0.0:
            a[0] -= along * ex
            a[1] -= along * ey
            hit_h = True
    vz = float(vel[2])
    hit_v = (vz >= safety.max_descent_mps and a[2] > 0.0) or (
        vz <= -safety.max_climb_mps and a[2] < 0.0)
    if hit_v:
        a[2] = 0.0
    return a, hit_h, hit_v


def _ref_clamp(sp: Setpoint, safety: Safety, *, hold_pos_ned_m: FloatArray | None = None,
               hold_yaw_rad: float = 0.0, vehicle_vel_ned_mps: FloatArray | None = None,
               ground_down_m: float | None = None) -> ClampedSetpoint:
    accel = _ref_vec3(sp.accel_ned_mps2)
    pos, vel = _ref_vec3(sp.pos_ned_m), _ref_vec3(sp.vel_ned_mps)
    flags: set[ClampFlag] = set()
    pva_complete = sp.kind is not SetpointKind.PVA or (pos is not None and vel is not None)
    if not (pva_complete and _ref_all_finite(sp.t_s, sp.yaw_rad, accel, pos, vel)):
        hold = hold_setpoint(sp.t_s, sp.kind, hold_yaw_rad, hold_pos_ned_m)
        return ClampedSetpoint(hold, frozenset({ClampFlag.NON_FINITE}))
    assert accel is not None
    accel, hit = _ref_limit_horizontal(accel, safety.max_horizontal_accel_mps2)
    if hit:
        flags.add(ClampFlag.HORIZONTAL_ACCEL)
    a_v = safety.max_vertical_accel_mps2
    accel, hit = _ref_limit_vertical(accel, a_v, a_v)
    if hit:
        flags.add(ClampFlag.VERTICAL_ACCEL)
    if vehicle_vel_ned_mps is not None and _ref_all_finite(vehicle_vel_ned_mps):
        v = _ref_vec3(vehicle_vel_ned_mps)
        assert v is not None
        accel, hit_h, hit_v = _ref_governor(accel, v, safety)
        if hit_h:
            flags.add(ClampFlag.HORIZONTAL_SPEED)
        if hit_v:
            flags.add(ClampFlag.VERTICAL_SPEED)
    if sp.kind is SetpointKind.PVA:
        assert pos is not None and vel is not None
        vel, hit = _ref_limit_horizontal(vel, safety.max_horizontal_speed_mps)
        if hit:
            flags.add(ClampFlag.HORIZONTAL_SPEED)
        vel, hit = _ref_limit_vertical(vel, safety.max_descent_mps, safety.max_climb_mps)
        if hit:
            flags.add(ClampFlag.VERTICAL_SPEED)
        if ground_down_m is not None and math.isfinite(ground_down_m):
            ceiling_z = ground_down_m - safety.max_altitude_m
            if pos[2] < ceiling_z:
                pos = np.array([pos[0], pos[1], ceiling_z])
                flags.add(ClampFlag.ALTITUDE)
    out = Setpoint(sp.t_s, sp.kind, accel, wrap_angle(sp.yaw_rad), pos, vel)
    return ClampedSetpoint(out, frozenset(flags))


def _outcome(f: Any, *args: Any, **kwargs: Any) -> Any:
    try:
        return f(*args, **kwargs)
    except (ValueError, TypeError, OverflowError) as e:
        return type(e), str(e)


_setpoints = st.builds(
    Setpoint,
    t_s=st.one_of(_ordinary, _special),
    kind=st.sampled_from(list(SetpointKind)),
    accel_ned_mps2=_vec,
    yaw_rad=st.one_of(_ordinary, _special),
    pos_ned_m=st.one_of(st.none(), _vec, _vec),
    vel_ned_mps=st.one_of(st.none(), _vec, _vec),
)


@settings(max_examples=400, deadline=None)
@given(sp=_setpoints, hold=st.one_of(st.none(), _vec), vehicle_vel=st.one_of(st.none(), _vec),
       ground=st.one_of(st.none(), _ordinary, _special), yaw=_ordinary)
def test_the_clamp_is_the_numpy_clamp(paper: Profile, sp: Setpoint, hold: Any, vehicle_vel: Any,
                                      ground: Any, yaw: float) -> None:
    kw = dict(hold_pos_ned_m=hold, hold_yaw_rad=yaw, vehicle_vel_ned_mps=vehicle_vel,
              ground_down_m=ground)
    got = clamp_setpoint(sp, paper.safety, **kw)
    want = _ref_clamp(sp, paper.safety, **kw)
    assert same_bits(got, want)
    assert got.flags == want.flags
    out = got.setpoint  # finite towards the autopilot, whatever came in
    assert all(np.isfinite(v).all() for v in (out.accel_ned_mps2, out.pos_ned_m, out.vel_ned_mps)
               if v is not None)


def test_the_clamp_limits_near_the_speed_limit_as_numpy(paper: Profile) -> None:
    """The governor's branches (at the speed limits), which random inputs rarely reach."""
    s = paper.safety
    n = 0
    for vh in (s.max_horizontal_speed_mps, 1.5 * s.max_horizontal_speed_mps):
        for vz in (s.max_descent_mps, -s.max_climb_mps, 0.0):
            for a in ([3.0, 1.0, 2.0], [-3.0, 1.0, -2.0], [1e308, -1e308, 5.0]):
                vel = np.array([0.6 * vh, -0.8 * vh, vz])
                sp = Setpoint(1.0, SetpointKind.ACCELERATION, np.array(a), 0.3)
                got = clamp_setpoint(sp, s, vehicle_vel_ned_mps=vel)
                want = _ref_clamp(sp, s, vehicle_vel_ned_mps=vel)
                assert same_bits(got, want) and got.flags == want.flags
                n += bool(got.flags & {ClampFlag.HORIZONTAL_SPEED, ClampFlag.VERTICAL_SPEED})
    assert n >= 12  # the governor acted in most of them


@pytest.mark.parametrize("bad", [
    np.zeros(2), np.zeros(4), np.zeros((3, 2)), [1.0, 2.0], np.zeros(0),
    np.array([1, 2, 3], dtype=np.int32), [1.0, 2.0, 3.0], np.zeros((1, 3)),
    np.array([1.0, 2.0, 3.0], dtype=np.float32), np.array(["1", "2", "x"]),
])
def test_odd_vectors_are_refused_or_taken_as_numpy_did(paper: Profile, bad: Any) -> None:
    for where in ("accel_ned_mps2", "pos_ned_m", "vel_ned_mps", "vehicle"):
        sp = Setpoint(0.5, SetpointKind.PVA, np.array([0.1, 0.2, 0.3]), 0.0,
                      np.array([1.0, 2.0, -3.0]), np.array([0.5, 0.0, 0.1]))
        kw: dict[str, Any] = {}
        if where == "vehicle":
            kw["vehicle_vel_ned_mps"] = bad
        else:
            sp = dataclasses.replace(sp, **{where: bad})
        got = _outcome(clamp_setpoint, sp, paper.safety, **kw)
        want = _outcome(_ref_clamp, sp, paper.safety, **kw)
        if isinstance(want, tuple):
            assert got == want  # the same error, the same message
        else:
            assert same_bits(got, want) and got.flags == want.flags


# --- the hover chase: the NumPy original ---------------------------------------------------


class _RefChase:
    def __init__(self, control: ControlGains, safety: Safety, *, brake: bool = False) -> None:
        self._kp = np.asarray(control.chase_kp, dtype=np.float64)
        self._kd = np.asarray(control.chase_kd, dtype=np.float64)
        self._ki = np.asarray(control.chase_ki, dtype=np.float64)
        self._i_limit = control.chase_integral_limit_m_s
        self._a_h = safety.max_horizontal_accel_mps2 if brake else min(
            safety.max_horizontal_accel_mps2, control.chase_max_accel_mps2)
        self._a_v = safety.max_vertical_accel_mps2
        self._a_h_max = safety.max_horizontal_accel_mps2
        self._integral = np.zeros(3)
        self._last_t_s: float | None = None

    def step(self, inputs: ChaseInputs, t_s: float) -> ChaseOutput:
        if not math.isfinite(t_s):
            raise ValueError(f"chase step: t_s = {t_s} is not finite")
        if self._last_t_s is not None and t_s < self._last_t_s:
            raise ValueError(f"chase step: t_s = {t_s} is before the last step {self._last_t_s}")
        dt = 0.0 if self._last_t_s is None else t_s - self._last_t_s
        self._last_t_s = t_s
        ff_in = inputs.station_accel_ned_mps2
        vectors = [np.asarray(v, dtype=np.float64).reshape(3) for v in (
            inputs.station_pos_ned_m, inputs.station_vel_ned_mps,
            inputs.vehicle_pos_ned_m, inputs.vehicle_vel_ned_mps,
            np.zeros(3) if ff_in is None else ff_in)]
        if not all(np.isfinite(v).all() for v in vectors):
            zero = np.zeros(3)
            return ChaseOutput(t_s, zero, zero, self._integral.copy(), False, False, False)
        station_pos, station_vel, pos, vel, ff = vectors
        with np.errstate(over="ignore", invalid="ignore"):
            e = station_pos - pos
            e_dot = station_vel - vel
            candidate = np.clip(self._integral + e * dt, -self._i_limit, self._i_limit)
            pd = self._kp * e + self._kd * e_dot
            raw = pd + self._ki * candidate
            sat_h = not math.hypot(float(raw[0]), float(raw[1])) <= self._a_h
            sat_v = not abs(float(raw[2])) <= self._a_v
            if not sat_h and np.isfinite(candidate[:2]).all():
                self._integral[:2] = candidate[:2]
            if not sat_v and math.isfinite(float(candidate[2])):
                self._integral[2] = candidate[2]
            u = pd + self._ki * self._integral
        if not np.isfinite(u).all():
            u = np.nan_to_num(u, nan=0.0, posinf=1e300, neginf=-1e300)
        ax, ay, _ = limit_norm(float(u[0]), float(u[1]), self._a_h)
        az = min(max(float(u[2]), -self._a_v), self._a_v)
        if ff.any():
            ax, ay, _ = limit_norm(ax + float(ff[0]), ay + float(ff[1]), self._a_h_max)
            az = min(max(az + float(ff[2]), -self._a_v), self._a_v)
        return ChaseOutput(t_s, np.array([ax, ay, az]), e, self._integral.copy(), sat_h, sat_v,
                           True)


_big = st.one_of(_ordinary, st.sampled_from([1e308, -1e308, 1e200, -0.0]))
_chase_vec = st.lists(st.one_of(_big, _big, _big, _big, _big, _big, _big, _special),
                      min_size=3, max_size=3).map(np.array)
_chase_inputs = st.builds(ChaseInputs, _chase_vec, _chase_vec, _chase_vec, _chase_vec,
                          st.one_of(st.none(), _chase_vec, st.just(np.zeros(3))))


@settings(max_examples=200, deadline=None)
@given(steps=st.lists(st.tuples(_chase_inputs, st.floats(0.0, 0.5)), min_size=1, max_size=12),
       brake=st.booleans())
def test_the_chase_is_the_numpy_chase(paper: Profile, steps: list[tuple[ChaseInputs, float]],
                                      brake: bool) -> None:
    got_c = HoverChase(paper.control, paper.safety, brake=brake)
    want_c = _RefChase(paper.control, paper.safety, brake=brake)
    t = 0.0
    for inputs, dt in steps:
        t += dt
        got, want = got_c.step(inputs, t), want_c.step(inputs, t)
        assert same_bits(got, want)
        assert np.isfinite(got.accel_ned_mps2).all()
        assert same_bits(got_c.integral_ned_m_s, want_c._integral)


def test_the_chase_integrates_and_saturates_as_numpy(paper: Profile) -> None:
    """A long ordinary chase: the integral winds up to its limit and the output saturates."""
    got_c, want_c = HoverChase(paper.control, paper.safety), _RefChase(paper.control, paper.safety)
    rng = np.random.default_rng(3)
    sat = 0
    for k in range(400):
        inputs = ChaseInputs(np.array([1.0, -0.6, -0.4]) * math.sin(k / 40), rng.normal(0, 0.3, 3),
                             rng.normal(0, 0.2, 3), rng.normal(0, 0.3, 3),
                             rng.normal(0, 0.2, 3) if k % 3 else None)
        got, want = got_c.step(inputs, 0.01 * k), want_c.step(inputs, 0.01 * k)
        assert same_bits(got, want)
        sat += got.saturated_horizontal
    assert 0 < sat < 400
    assert np.abs(got_c.integral_ned_m_s).max() > 0.1


def test_chase_inputs_of_another_shape_are_refused_as_numpy_did(paper: Profile) -> None:
    """What NumPy accepted (3 entries in any shape or type) flies the same; what it refused is
    refused (ValueError), now with a message that names the shape."""
    ok = np.array([1.0, 2.0, 3.0])
    bads: list[Any] = [np.zeros(2), np.zeros((1, 3)), [1, 2, 3], np.zeros(4)]
    for bad in bads:
        inputs = ChaseInputs(ok, bad, ok, ok, bad)
        got = _outcome(HoverChase(paper.control, paper.safety).step, inputs, 0.0)
        want = _outcome(_RefChase(paper.control, paper.safety).step, inputs, 0.0)
        if isinstance(want, tuple):
            assert isinstance(got, tuple) and got[0] is want[0] is ValueError
            assert "must have 3 entries" in got[1] and str(np.shape(bad)) in got[1]
        else:
            assert same_bits(got, want)


# --- the simulated sensors: the NumPy original ---------------------------------------------


class _RefSensors:
    def __init__(self, config: SensorConfig, rng: np.random.Generator) -> None:
        self.config, self._rng = config, rng
        self._history: deque[VehicleState] = deque()
        self._next_sample_t = 0.0
        self._held_pos: np.ndarray | None = None
        self._held_vel: np.ndarray | None = None
        c = config
        self._pos_std = np.asarray(c.position_noise_std_m, dtype=np.float64)
        self._vel_std = np.asarray(c.velocity_noise_std_mps, dtype=np.float64)
        self._pos_bias = np.asarray(c.position_bias_m, dtype=np.float64)
        self._vel_bias = np.asarray(c.velocity_bias_mps, dtype=np.float64)
        self._gyro_bias = np.asarray(c.gyro_bias_radps, dtype=np.float64)
        self._att_std = math.radians(c.attitude_noise_std_deg)

    def _delayed(self, truth: VehicleState) -> VehicleState:
        self._history.append(truth)
        cutoff = truth.t_s - self.config.delay_s + 1e-9
        while len(self._history) > 1 and self._history[1].t_s <= cutoff:
            self._history.popleft()
        return self._history[0]

    def _noise(self, std: np.ndarray) -> np.ndarray:
        return np.asarray(std * self._rng.standard_normal(3), dtype=np.float64)

    def step(self, truth: VehicleState) -> VehicleState:
        c = self.config
        src = self._delayed(truth) if c.delay_s > 0.0 else truth
        if c.position_rate_hz is None or self._held_pos is None or (
                truth.t_s + 1e-9 >= self._next_sample_t):
            self._held_pos = src.pos_ned_m + self._pos_bias + self._noise(self._pos_std)
            self._held_vel = src.vel_ned_mps + self._vel_bias + self._noise(self._vel_std)
            if c.position_rate_hz is not None:
                period = 1.0 / c.position_rate_hz
                while self._next_sample_t <= truth.t_s + 1e-9:
                    self._next_sample_t += period
        assert self._held_vel is not None
        q = src.q_world_body
        if self._att_std > 0.0:
            rv = self._att_std * self._rng.standard_normal(3)
            angle = float(np.linalg.norm(rv))
            if angle > 0.0:
                axis = rv / angle
                dq = np.array([math.cos(angle / 2), *(math.sin(angle / 2) * axis)])
                q = quat_mul(q, dq)
        omega = src.omega_body_radps + self._gyro_bias
        if c.gyro_noise_std_radps > 0.0:
            omega = omega + c.gyro_noise_std_radps * self._rng.standard_normal(3)
        return VehicleState(t_s=truth.t_s, pos_ned_m=self._held_pos.copy(),
                            vel_ned_mps=self._held_vel.copy(),
                            q_world_body=np.asarray(q, dtype=np.float64),
                            omega_body_radps=np.asarray(omega, dtype=np.float64),
                            armed=src.armed, landed=truth.landed)


_pos3 = st.tuples(_ordinary, _ordinary, _ordinary)
_sensor_configs = st.builds(
    SensorConfig,
    position_rate_hz=st.one_of(st.none(), st.sampled_from([10.0, 50.0, 100.0, 33.0])),
    position_noise_std_m=st.tuples(*[st.floats(0.0, 0.5)] * 3),
    position_bias_m=_pos3,
    velocity_noise_std_mps=st.tuples(*[st.floats(0.0, 0.5)] * 3),
    velocity_bias_mps=_pos3,
    attitude_noise_std_deg=st.sampled_from([0.0, 0.2, 3.0]),
    gyro_noise_std_radps=st.sampled_from([0.0, 0.01]),
    gyro_bias_radps=_pos3,
    delay_s=st.sampled_from([0.0, 0.02, 0.055]),
)


@settings(max_examples=60, deadline=None)
@given(config=_sensor_configs, seed=st.integers(0, 2**32 - 1))
def test_the_sensors_draw_and_report_as_the_numpy_sensors(config: SensorConfig,
                                                          seed: int) -> None:
    got_s = Sensors(config, np.random.default_rng(seed))
    want_s = _RefSensors(config, np.random.default_rng(seed))
    rng = np.random.default_rng(seed + 1)
    for k in range(60):
        q = rng.normal(size=4)
        truth = VehicleState(0.01 * k, rng.normal(0, 10, 3), rng.normal(0, 2, 3),
                             q / np.linalg.norm(q), rng.normal(0, 1, 3), bool(k % 2), k > 50)
        got, want = got_s.step(truth), want_s.step(truth)
        assert same_bits(got, want)
    # the Generator is where the NumPy sensors left it: the same draws, in the same order
    assert got_s._rng.bit_generator.state == want_s._rng.bit_generator.state


# --- the vehicle state's cached rotation and finiteness, the camera's distortion flag ------


def test_the_vehicle_state_keeps_its_rotation_and_finiteness() -> None:
    q = np.array([0.9, 0.1, -0.3, 0.2])
    q /= np.linalg.norm(q)
    s = VehicleState(1.0, np.array([1.0, 2.0, -3.0]), np.zeros(3), q)
    r = s.R_world_body
    assert same_bits(r, quat_to_rot(q)) and s.R_world_body is r  # built once
    assert not r.flags.writeable  # the cache cannot be corrupted through the returned array
    with pytest.raises(ValueError):
        r[0, 0] = 2.0
    assert s.is_finite() and s.is_finite()
    # the cache is not a field: replace, pickling and the fields see the state only
    assert [f.name for f in dataclasses.fields(s)] == [
        "t_s", "pos_ned_m", "vel_ned_mps", "q_world_body", "omega_body_radps", "armed", "landed"]
    flipped = dataclasses.replace(s, q_world_body=np.array([0.0, 1.0, 0.0, 0.0]))
    assert same_bits(flipped.R_world_body, quat_to_rot(np.array([0.0, 1.0, 0.0, 0.0])))
    back = pickle.loads(pickle.dumps(s))
    assert same_bits(back.R_world_body, r) and back.is_finite()
    fresh = pickle.loads(pickle.dumps(VehicleState(1.0, np.zeros(3), np.zeros(3), q)))
    assert same_bits(fresh.R_world_body, r)
    bad = VehicleState(1.0, np.array([1.0, math.nan, 0.0]), np.zeros(3), q)
    assert not bad.is_finite() and not bad.is_finite()
    assert not VehicleState(math.inf, np.zeros(3), np.zeros(3), q).is_finite()
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.t_s = 2.0  # type: ignore[misc]


def test_the_camera_scans_its_distortion_once(paper: Profile) -> None:
    cam = PinholeCamera.from_config(paper.camera)
    assert cam.has_distortion == any(c != 0.0 for c in cam.dist)
    distorted = dataclasses.replace(cam, dist=(0.0, 0.0, 0.0, 1e-3, 0.0))
    assert distorted.has_distortion and not dataclasses.replace(cam, dist=(0.0,) * 5).has_distortion
    assert "has_distortion" in distorted.__dict__  # kept after the first call


# --- the runner: the garbage collector frozen for the loop, nothing kept from run to run ---


def _short(name: str = "paper_unconstrained", duration_s: float = 0.6) -> Any:
    sc = load_scenario(name).model_copy(update={"duration_s": duration_s})
    return sc, load_scenario_profile(sc, name)


def test_the_runner_freezes_the_gc_for_the_loop_only(monkeypatch: pytest.MonkeyPatch) -> None:
    from companion.mission.pipeline import LandingPipeline

    seen: list[int] = []
    step = LandingPipeline.step

    def spy(self: LandingPipeline, inputs: Any) -> Any:
        seen.append(gc.get_freeze_count())
        return step(self, inputs)

    monkeypatch.setattr(LandingPipeline, "step", spy)
    sc, prof = _short()
    assert gc.get_freeze_count() == 0
    run_scenario(sc, prof)
    assert seen and min(seen) > 10_000  # the set-up's objects: modules, cascade, world
    assert gc.get_freeze_count() == 0  # given back at the end
    seen.clear()
    run_scenario(sc, prof, freeze_gc=False)
    assert seen and max(seen) == 0
    # someone else's freeze is left alone (an unfreeze would undo it)
    gc.freeze()
    try:
        n = gc.get_freeze_count()
        seen.clear()
        run_scenario(sc, prof)
        # (objects freed meanwhile leave the permanent generation: the count only falls)
        assert min(seen) > n - 1000 and max(seen) <= n
        assert gc.get_freeze_count() > n - 1000
    finally:
        gc.unfreeze()


def test_a_run_that_raises_gives_the_gc_back(monkeypatch: pytest.MonkeyPatch) -> None:
    from companion.mission.pipeline import LandingPipeline

    def boom(self: LandingPipeline, inputs: Any) -> Any:
        raise RuntimeError("boom")

    monkeypatch.setattr(LandingPipeline, "step", boom)
    sc, prof = _short()
    with pytest.raises(RuntimeError, match="boom"):
        run_scenario(sc, prof)
    assert gc.get_freeze_count() == 0


def test_runs_in_one_process_keep_nothing_and_fly_thesame_bits() -> None:
    """A campaign worker flies many runs in one process: the tracked objects after each run
    (and a collection) do not grow with the freeze beyond what they do without it."""
    sc, prof = _short(duration_s=0.4)
    counts: dict[bool, list[int]] = {True: [], False: []}
    logs: dict[bool, list[Any]] = {True: [], False: []}
    for _ in range(4):
        for freeze in (True, False):
            run = run_scenario(sc, prof, freeze_gc=freeze)
            logs[freeze].append((run.log.t_s, run.log.vehicle_true_ned_m, run.log.pad_est_ned_m,
                                 run.log.accel_cmd_ned_mps2, run.result.tracking))
            del run
            gc.collect()
            counts[freeze].append(len(gc.get_objects()))
    for freeze in (True, False):
        growth = counts[freeze][-1] - counts[freeze][1]
        assert growth < 200, (freeze, counts)
    assert all(a == logs[False][0] for a in logs[True] + logs[False])
    # the flight log holds Python floats (what the recorder's reader gives back too)
    t = logs[True][0]
    assert all(type(x) is float for row in t[1] for x in row)
