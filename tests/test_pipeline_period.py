"""The per-period shortcuts of the tracker, supervisor and planner give the very doubles of the
plain computations they replace (docs/results.md, "Pipeline per period").

Each fast path is checked bit for bit against the straightforward NumPy code it stands for (kept
here as the reference); the whole pipeline's outputs are checked against the reference flight
log by tests/test_record_replay.py.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import chi2

from companion.control.setpoint import Setpoint, SetpointKind, limit_norm
from companion.messages import VehicleState
from companion.mission import supervisor as sup
from companion.mission.supervisor import PadAccelFilter, StartMode, Supervisor, SupervisorInputs
from companion.planning.ddp import Plan
from companion.planning.problem import PlanStatus
from companion.planning.receding import PlannerOutput, PlannerStatus, TargetPrediction, clamp_accel
from companion.profile import Profile, load_named_profile
from companion.tracking.bank import EKFBank, TargetEstimate
from companion.tracking.ekf import position_std_m
from companion.tracking.montecarlo import tracker_profile
from companion.tracking.synth import ctrv_truth, scenario


@pytest.fixture(scope="module")
def paper() -> Profile:
    return load_named_profile("paper")


def _same(a: Any, b: Any) -> bool:
    """Equal to the bit: arrays by bytes and dtype, floats by value (NaN equal to NaN)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        return type(a) is type(b) and all(
            _same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a):
        return math.isnan(b)
    return bool(a == b)


# --- the bank ----------------------------------------------------------------------------


@pytest.mark.parametrize("model", ["known_speed", "turn_rate", "turn_rate_accel"])
def test_the_bank_predicts_now_as_its_step_did_and_as_a_fresh_estimate(paper: Profile,
                                                                       model: str) -> None:
    bank = EKFBank(tracker_profile(paper, model=model, pixel_noise_px=1.0))
    truth = ctrv_truth(2.0, 0.02, 0.335, 0.2, heading_rad=0.6)
    steps = with_primary = 0
    for ev in scenario(bank.camera, truth, bank.pad_down_m, np.random.default_rng(3)):
        if ev.pose is not None:
            bank.add_pose(ev.pose)
            continue
        out = bank.step(ev.detections, ev.t_s)
        steps += 1
        now = bank.predict(ev.t_s)
        assert now is out.primary  # the step's own estimate, not a second prediction
        for est in out.tracks:  # every track's estimate is the plain _estimate's
            tr = next(t for t in bank._tracks if t.track_id == est.track_id)
            assert _same(est, bank._estimate(tr, ev.t_s))
            assert _same(est, _reference_estimate(bank, tr, ev.t_s))
        if now is not None:
            with_primary += 1
            # another time is predicted afresh, and predicting changes nothing
            later = bank.predict(ev.t_s + 1.0)
            assert later is not None and later.t_s == ev.t_s + 1.0
            assert bank.predict(ev.t_s) is now
            tr = next(t for t in bank._tracks if t.track_id == now.track_id)
            assert _same(later, _reference_estimate(bank, tr, ev.t_s + 1.0))
            assert out.confident == (now.confirmed and now.position_std_m
                                     <= bank.cfg.confident_position_std_m)
            # the motion alone: the same numbers as the estimate's, now and later
            for t, e in ((ev.t_s, now), (ev.t_s + 1.0, later), (ev.t_s - 0.05, None)):
                m = bank.predict_motion(t)
                e = bank.predict(t) if e is None else e
                assert m is not None and e is not None and m.t_s == t
                assert _same(m.pos_ned_m, e.pos_ned_m) and _same(m.vel_ned_mps, e.vel_ned_mps)
                assert m.since_update_s == e.since_update_s
        else:
            assert bank.predict_motion(ev.t_s) is None
    assert steps > 50 and with_primary > 20


def _reference_estimate(bank: EKFBank, tr: Any, t_s: float) -> TargetEstimate:
    """EKFBank._estimate as written in session 4: the prior's arrays, then the estimate."""
    x_a, P = tr.prior(t_s, bank.kernel)
    x = x_a.tolist()
    n = len(x)
    psi = (x[2] + math.pi) % (2.0 * math.pi) - math.pi
    speed = x[3] if n > 3 else bank._known_speed_mps
    confirmed = tr.n_updates >= bank._confirm_updates
    std = position_std_m(P)
    conf = min(1.0, bank._confident_std_m / std) if confirmed and std > 0 else 0.0
    return TargetEstimate(
        t_s=t_s, pos_ned_m=np.array([x[0], x[1], bank.pad_down_m]),
        vel_ned_mps=np.array([speed * math.cos(psi), speed * math.sin(psi), 0.0]),
        heading_rad=psi, speed_mps=speed, turn_rate_radps=x[4] if n > 4 else 0.0,
        covariance=0.5 * (P + P.T), state_names=bank._state_names, track_id=tr.track_id,
        age_s=t_s - tr.created_t_s, since_update_s=t_s - tr.last_update_t_s, confidence=conf,
        confirmed=confirmed, accel_mps2=x[5] if n > 5 else 0.0)


def test_a_step_back_in_time_does_not_serve_the_newer_estimate(paper: Profile) -> None:
    bank = EKFBank(tracker_profile(paper, model="known_speed", pixel_noise_px=1.0))
    truth = ctrv_truth(1.5, 0.02, 0.335, 0.0, heading_rad=0.6)
    last = None
    for ev in scenario(bank.camera, truth, bank.pad_down_m, np.random.default_rng(0)):
        if ev.pose is not None:
            bank.add_pose(ev.pose)
        else:
            last = (ev.t_s, bank.step(ev.detections, ev.t_s))
    assert last is not None and last[1].primary is not None
    t, out = last
    earlier = bank.predict(t - 0.1)
    assert earlier is not None and earlier.t_s == t - 0.1 and earlier is not out.primary
    assert bank.predict(math.nan) is None


@pytest.mark.parametrize("dof", [2, 4, 6, 10, 40])
def test_the_line_gate_is_scipys_threshold(paper: Profile, dof: int) -> None:
    bank = EKFBank(paper)
    g = bank._line_gate(dof)
    assert g == chi2.ppf(paper.tracker.gate_probability, dof)
    assert bank._line_gate(dof) == g


# --- the supervisor ----------------------------------------------------------------------


class _ReferencePadAccelFilter:
    """PadAccelFilter.update as it was written on 3-element arrays (session 3)."""

    def __init__(self, tau_s: float, limit_mps2: float, along_tau_s: float) -> None:
        self._tau_s, self._along_tau_s, self._limit = tau_s, along_tau_s, limit_mps2
        self.accel_ned_mps2 = np.zeros(3)
        self.along_mps2 = 0.0
        self._prev: tuple[float, np.ndarray] | None = None

    def update(self, t_s: float, vel_ned_mps: np.ndarray) -> None:
        v = np.array([float(vel_ned_mps[0]), float(vel_ned_mps[1]), 0.0])
        prev = self._prev
        if prev is None or t_s < prev[0]:
            self._prev = (t_s, v)
            return
        dt = t_s - prev[0]
        if dt <= 1e-6:
            return
        raw = (v - prev[1]) / dt
        alpha = dt / (self._tau_s + dt)
        a = self.accel_ned_mps2 + alpha * (raw - self.accel_ned_mps2)
        ax, ay, _ = limit_norm(float(a[0]), float(a[1]), self._limit)
        self.accel_ned_mps2 = np.array([ax, ay, 0.0])
        speed = math.hypot(float(v[0]), float(v[1]))
        if speed > 1e-6:
            raw_along = float(raw[0] * v[0] + raw[1] * v[1]) / speed
            beta = dt / (self._along_tau_s + dt)
            along = self.along_mps2 + beta * (raw_along - self.along_mps2)
            self.along_mps2 = min(max(along, -self._limit), self._limit)
        self._prev = (t_s, v)


_speeds = st.floats(-30.0, 30.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-0.05, 0.2), _speeds, _speeds), min_size=1, max_size=40),
       st.floats(0.05, 2.0), st.floats(0.5, 8.0))
def test_the_pad_accel_filter_is_the_array_computation(rows: list[tuple[float, float, float]],
                                                       tau_s: float, limit: float) -> None:
    fast, ref = PadAccelFilter(tau_s, limit, 2 * tau_s), _ReferencePadAccelFilter(tau_s, limit,
                                                                                  2 * tau_s)
    t = 0.0
    for dt, vn, ve in rows:
        t += dt  # steps back in time and repeated times included
        vel = np.array([vn, ve, 0.3])
        fast.update(t, vel)
        ref.update(t, vel)
        assert _same(fast.accel_ned_mps2, ref.accel_ned_mps2)
        assert fast.along_mps2 == ref.along_mps2


def _reference_sample(states: np.ndarray, times: np.ndarray, k: int, tau: float
                      ) -> np.ndarray:
    span = float(times[k + 1] - times[k])
    w = 0.0 if span <= 0.0 else min(1.0, max(0.0, (tau - float(times[k])) / span))
    return (1.0 - w) * states[:, k] + w * states[:, k + 1]


@dataclasses.dataclass(frozen=True)
class _Out:
    t_s: float
    ok: bool
    latched: bool
    plan_t0_s: float
    plan: Plan | None


def _plan_of(states: np.ndarray, controls: np.ndarray, times: np.ndarray,
             read_only: bool) -> Plan:
    """A plan of copies of these arrays, read-only (the planner's) or writeable."""
    plan = Plan(states.copy(), controls.copy(), times.copy(), 1.0, 3, PlanStatus.CONVERGED,
                0.0, "test")
    if read_only:
        for a in (plan.times_s, plan.states, plan.controls):
            a.setflags(write=False)
    return plan


def _plan(rng: np.random.Generator, n: int = 20, read_only: bool = True) -> Plan:
    return _plan_of(rng.normal(size=(6, n + 1)), rng.normal(size=(3, n)),
                    np.arange(n + 1, dtype=np.float64) * 0.05, read_only)


def _sample_plan(
    out: Any, t_s: float, kind: SetpointKind, yaw: float
) -> Setpoint | None:
    """The supervisor's sampling of a plan before session 5's single float path (the reference
    its columns are checked against). The plan at ``t_s``: the control of the step containing it (zero-order hold) and, for
    PVA, the state interpolated linearly. None past the plan's end."""
    plan = out.plan
    if plan is None:
        return None
    times = np.asarray(plan.times_s, dtype=np.float64)
    controls = np.asarray(plan.controls, dtype=np.float64)
    states = np.asarray(plan.states, dtype=np.float64)
    tau = t_s - out.plan_t0_s
    n = controls.shape[1]
    if tau >= float(times[n]):
        return None
    # a step boundary reached up to 1 µs early (sums of 0.01 s) counts as reached
    k = min(max(int(np.searchsorted(times, tau + 1e-6, side="right")) - 1, 0), n - 1)
    accel = controls[:, k].copy()
    if kind is SetpointKind.ACCELERATION:
        return Setpoint(t_s, kind, accel, yaw)
    span = float(times[k + 1] - times[k])
    w = 0.0 if span <= 0.0 else min(1.0, max(0.0, (tau - float(times[k])) / span))
    # (1 − w) x_k + w x_k+1 in plain floats: the same IEEE operations as on the columns
    x = [(1.0 - w) * a + w * b for a, b in zip(states[:, k].tolist(), states[:, k + 1].tolist(),
                                               strict=True)]
    return Setpoint(t_s, kind, accel, yaw, np.array(x[:3]), np.array(x[3:6]))


def _follow_plan_arrays(s: Supervisor, plan: Any, vehicle: VehicleState, t_s: float,
                        yaw: float) -> Setpoint | None:
    """Session 4's Supervisor._follow_plan on arrays (the reference of the float path)."""
    sp = _sample_plan(plan, t_s, SetpointKind.PVA, yaw)
    if sp is None or sp.pos_ned_m is None or sp.vel_ned_mps is None:
        return None
    pos, vel = sp.pos_ned_m, sp.vel_ned_mps
    pad = s._pad_now(t_s)
    if s.state is sup.State.FINAL and pad is not None and s._latch_pad is not None:
        p0, v0, a0, t0 = s._latch_pad
        dt = t_s - t0
        shift = pad.pos_ned_m - (p0 + v0 * dt + 0.5 * a0 * dt * dt)
        pos = pos + np.array([shift[0], shift[1], 0.0])
        vel = vel + sup._flat(pad.vel_ned_mps - v0 - a0 * dt)
    if s._kind is SetpointKind.PVA:
        return Setpoint(t_s, SetpointKind.PVA, sp.accel_ned_mps2, yaw, pos, vel)
    c = s.profile.control
    accel = (sp.accel_ned_mps2 + np.asarray(c.pva_kp) * (pos - vehicle.pos_ned_m)
             + np.asarray(c.pva_kd) * (vel - vehicle.vel_ned_mps))
    return Setpoint(t_s, SetpointKind.ACCELERATION, accel, yaw)


def test_sampling_a_plan_interpolates_as_the_array_expression() -> None:
    rng = np.random.default_rng(5)
    plan = _plan(rng)
    out = _Out(1.0, True, False, 10.0, plan)
    for u in rng.uniform(0.0, 0.999, 200):
        sp = _sample_plan(out, 10.0 + u, SetpointKind.PVA, 0.0)
        tau = (10.0 + u) - 10.0  # as _sample_plan has it
        assert sp is not None and sp.pos_ned_m is not None and sp.vel_ned_mps is not None
        k = min(max(int(np.searchsorted(plan.times_s, tau + 1e-6, side="right")) - 1, 0), 19)
        x = _reference_sample(plan.states, plan.times_s, k, tau)
        assert _same(sp.pos_ned_m, x[:3]) and _same(sp.vel_ned_mps, x[3:6])
        assert _same(sp.accel_ned_mps2, plan.controls[:, k].copy())


def test_a_read_only_plan_is_checked_once_a_writeable_one_every_time(
        monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(1)
    calls: list[object] = []
    real = sup._finite_array

    def counting(a: object) -> bool:
        calls.append(a)
        return real(a)

    monkeypatch.setattr(sup, "_finite_array", counting)
    for read_only, checks in ((True, 1), (False, 5)):
        plan = _plan(rng, read_only=read_only)
        out = _Out(1.0, True, False, 1.0, plan)
        memo = None
        n_before = len(calls)
        for _ in range(5):
            assert sup._plan_usable(out, 0.5, memo)
            memo = plan if sup._read_only(plan) else None
        array_checks = sum(1 for a in calls[n_before:] if isinstance(a, np.ndarray))
        assert array_checks == 3 * checks
    # a read-only plan with a non-finite number is refused (and never remembered)
    bad = _plan(rng, read_only=False)
    bad.states[2, 4] = math.nan
    for a in (bad.states, bad.controls, bad.times_s):
        a.setflags(write=False)
    assert not sup._plan_usable(_Out(1.0, True, False, 1.0, bad), 0.5, None)
    # the plan's start before the approach still refuses a remembered plan
    good = _plan(rng)
    assert not sup._plan_usable(_Out(1.0, True, False, 0.1, good), 0.5, good)


def test_the_supervisor_flies_a_read_only_and_a_writeable_plan_the_same(paper: Profile) -> None:
    """The same approach with the plan's arrays read-only (remembered) and writeable (checked
    every period): the same outputs, bit for bit."""
    rng = np.random.default_rng(2)
    base = _plan(rng, n=40, read_only=False)
    outs = []
    for read_only in (True, False):
        plan = _plan_of(base.states, base.controls, base.times_s, read_only)
        s = Supervisor(paper, start=StartMode.HOVER)
        s.state = sup.State.APPROACH
        s._entered_t_s = 0.0
        vehicle = VehicleState(0.0, np.array([0.0, 0.0, -2.0]), np.zeros(3),
                               np.array([1.0, 0.0, 0.0, 0.0]))
        est = TargetEstimate(0.0, np.array([0.5, 0.0, -0.3]), np.array([0.3, 0.0, 0.0]), 0.0,
                             0.3, 0.0, np.eye(3) * 1e-4, ("north_m", "east_m", "heading_rad"),
                             1, 3.0, 0.0, 1.0, True)
        run = []
        for k in range(30):
            t = 0.01 * k
            est_k = dataclasses.replace(est, t_s=t)
            v_k = dataclasses.replace(vehicle, t_s=t)
            out = PlannerOutput(t, np.zeros(3), PlannerStatus.FOLLOWING, False, plan, 0.0, None)
            run.append(s.step(SupervisorInputs(v_k, est_k, out), t))
        outs.append(run)
    assert all(_same(a.setpoint, b.setpoint) and a.state is b.state and a.events == b.events
               for a, b in zip(*outs, strict=True))
    assert outs[0][-1].setpoint is not None


# --- the planner ---------------------------------------------------------------------------


def _reference_clamp(a: np.ndarray, h_max: float, v_max: float) -> np.ndarray:
    out = np.where(np.isfinite(a), a, 0.0).astype(np.float64)
    h = math.hypot(out[0], out[1])
    if h > h_max:
        out[0:2] *= h_max / h
    out[2] = min(max(out[2], -v_max), v_max)
    return out


_accels = st.one_of(st.floats(-50.0, 50.0), st.sampled_from([math.nan, math.inf, -math.inf,
                                                              -0.0, 0.0]))


@settings(max_examples=200, deadline=None)
@given(st.tuples(_accels, _accels, _accels))
def test_the_command_clamp_is_the_array_computation(paper: Profile,
                                                    a: tuple[float, float, float]) -> None:
    arr = np.array(a)
    s = paper.safety
    got = clamp_accel(arr, s)
    assert _same(got, _reference_clamp(arr, s.max_horizontal_accel_mps2,
                                       s.max_vertical_accel_mps2))
    assert np.all(np.isfinite(got))


@pytest.mark.parametrize("bad", [
    np.array([1.0, math.nan, 0.0]), np.array([1.0, 2.0]), np.array([[1.0, 2.0, 3.0]]),
    [1.0, math.inf, 0.0], np.array([1, 2, 3], dtype=np.int64), [1.0, 2.0, 3.0], None,
])
def test_a_target_prediction_is_finite_as_numpy_says(bad: Any) -> None:
    def reference(a: Any) -> bool:
        arr = np.asarray(a, dtype=np.float64)
        return bool(np.all(np.isfinite(arr)) and np.shape(a) == (3,))

    good = np.array([1.0, 2.0, 3.0])
    pred = TargetPrediction(good, good, bad, good, 0.5)
    assert pred.is_finite() is reference(bad)
    assert TargetPrediction(good, good, good, good, math.nan).is_finite() is False


# --- the pose history ------------------------------------------------------------------------


def _reference_pose_at(states: list[VehicleState], t_s: float) -> tuple[np.ndarray, np.ndarray]:
    """PoseHistory.at's interpolation and extrapolation as written on arrays (session 3)."""
    from companion.geometry import quat_mul, quat_to_rot

    times = [s.t_s for s in states]
    if t_s > times[-1]:
        s = states[-1]
        dt = t_s - times[-1]
        half = 0.5 * dt * np.asarray(s.omega_body_radps, dtype=np.float64)
        dq = np.array([1.0, half[0], half[1], half[2]])
        q = quat_mul(np.asarray(s.q_world_body, dtype=np.float64), dq)
        q /= np.linalg.norm(q)
        pos = np.asarray(s.pos_ned_m, dtype=np.float64) + dt * np.asarray(s.vel_ned_mps)
        return pos, quat_to_rot(q)
    i = next(k for k, t in enumerate(times) if t >= t_s)
    a, b = states[i - 1], states[i]
    f = (t_s - times[i - 1]) / (times[i] - times[i - 1])
    qa = [float(v) for v in a.q_world_body]
    qb = [float(v) for v in b.q_world_body]
    sign = 1.0 if sum(x * y for x, y in zip(qa, qb, strict=True)) >= 0.0 else -1.0
    qf = [(1.0 - f) * x + f * sign * y for x, y in zip(qa, qb, strict=True)]
    norm = math.sqrt(sum(v * v for v in qf))
    pa, pb = a.pos_ned_m, b.pos_ned_m
    pos = np.array([(1.0 - f) * float(pa[k]) + f * float(pb[k]) for k in range(3)])
    return pos, quat_to_rot(np.array(qf) / norm)


_unit = st.floats(-1.0, 1.0, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(_unit, _unit, _unit, _unit), min_size=2, max_size=6),
       st.floats(0.0, 1.0), st.floats(0.0, 0.03))
def test_the_pose_history_interpolates_and_extrapolates_as_the_array_code(
        quats: list[tuple[float, float, float, float]], frac: float, ahead_s: float) -> None:
    from companion.tracking.pose_history import PoseHistory

    hist = PoseHistory(10.0, 0.05)
    states = []
    rng = np.random.default_rng(len(quats))
    for k, q in enumerate(quats):
        qa = np.array([1.0 + abs(q[0]), q[1], q[2], q[3]])
        s = VehicleState(0.02 * k, rng.normal(size=3), rng.normal(size=3), qa / np.linalg.norm(qa),
                         rng.normal(size=3))
        hist.add(s)
        states.append(s)
    for t in (0.02 * frac * (len(quats) - 1) + 1e-9, states[-1].t_s + ahead_s + 1e-6):
        got = hist.at(t)
        pos, R = _reference_pose_at(states, t)
        assert _same(got.pos_ned_m, pos) and _same(got.R_world_body, R)


# --- session 5: the pipeline's and the simulator's per-period glue on floats -----------------


def _uneven_plan(rng: np.random.Generator, n: int, read_only: bool) -> Plan:
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.005, 0.05, n))])
    return _plan_of(rng.normal(size=(6, n + 1)), rng.normal(size=(3, n)), times, read_only)


def test_a_plans_columns_sample_as_the_array_code() -> None:
    rng = np.random.default_rng(11)
    for read_only in (True, False):
        plan = _uneven_plan(rng, 30, read_only)
        cols = sup._PlanColumns.of(plan)
        assert cols is not None
        times = plan.times_s
        taus = [*rng.uniform(-0.1, float(times[-1]) + 0.1, 300), *(times - 1e-6), *times,
                -0.0, float(times[-1]), math.nextafter(float(times[-1]), -math.inf)]
        out = _Out(1.0, True, False, 2.0, plan)
        for tau in taus:
            t = 2.0 + float(tau)
            ref = _sample_plan(out, t, SetpointKind.PVA, 0.0)
            got = cols.sample(t - 2.0)
            if ref is None:
                assert got is None
                continue
            assert got is not None and ref.pos_ned_m is not None and ref.vel_ned_mps is not None
            assert _same(np.array(got[0]), ref.accel_ned_mps2)
            assert _same(np.array(got[1]), np.concatenate([ref.pos_ned_m, ref.vel_ned_mps]))
    # times that do not increase, or numbers that are not finite: not taken as columns
    for bad in ("repeat", "nan"):
        plan = _uneven_plan(rng, 10, False)
        if bad == "repeat":
            plan.times_s[4] = plan.times_s[3]
        else:
            plan.controls[1, 2] = math.nan
        for a in (plan.times_s, plan.states, plan.controls):
            a.setflags(write=False)
        assert sup._PlanColumns.of(plan) is None
        # and the supervisor does not take such a plan at all (nothing to follow)
        assert not sup._plan_usable(_Out(1.0, True, False, 2.0, plan), 0.0)


@pytest.mark.parametrize("kind", [SetpointKind.ACCELERATION, SetpointKind.PVA])
@pytest.mark.parametrize("state", [sup.State.APPROACH, sup.State.FINAL])
def test_following_a_plan_on_floats_is_the_array_code(paper: Profile, kind: SetpointKind,
                                                      state: sup.State) -> None:
    """_follow_plan with a read-only plan (its columns made once) and with the same plan
    writeable (read every period): the same setpoints to the bit, the latch's shift in final
    included, and the same as session 4's array code (below)."""
    rng = np.random.default_rng(3)
    base = _uneven_plan(rng, 40, False)
    runs = []
    for read_only in (True, False):
        plan = _plan_of(base.states, base.controls, base.times_s, read_only)
        s = Supervisor(paper, start=StartMode.HOVER)
        s.state, s._kind = state, kind
        s._latch_pad = (np.array([0.4, -0.2, -0.3]), np.array([0.3, 0.1, 0.0]),
                        np.array([0.05, -0.02, 0.0]), 0.2)
        out = PlannerOutput(0.1, np.zeros(3), PlannerStatus.FOLLOWING, True, plan, 0.1, None)
        sps = []
        r = np.random.default_rng(4)
        for k in range(120):
            t = 0.1 + 0.01 * k
            s._last_pad = TargetEstimate(t - 0.02, r.normal(size=3), r.normal(size=3), 0.3, 0.3,
                                         0.0, np.eye(3) * 1e-4, ("north_m", "east_m", "heading_rad"),
                                         1, 3.0, 0.0, 1.0, True)
            v = VehicleState(t, r.normal(size=3), r.normal(size=3), np.array([1.0, 0, 0, 0]))
            sps.append(s._follow_plan(out, v, t, 0.25))
            assert _same(sps[-1], _follow_plan_arrays(s, out, v, t, 0.25))
        runs.append(sps)
    assert sum(sp is not None for sp in runs[0]) > 50 and runs[0][-1] is None
    assert all(_same(a, b) for a, b in zip(*runs, strict=True))


def _reference_pad_now(est: TargetEstimate, t_s: float) -> np.ndarray:
    vel = np.asarray(est.vel_ned_mps, dtype=np.float64)
    return np.asarray(est.pos_ned_m, dtype=np.float64) + vel * max(0.0, t_s - est.t_s)


def _reference_would_miss(s: Supervisor, vehicle: VehicleState, pad: Any) -> bool:
    from companion.geometry import rot_z

    height_m = float(pad.pos_ned_m[2] - vehicle.pos_ned_m[2])
    descent_mps = float(vehicle.vel_ned_mps[2] - pad.vel_ned_mps[2])
    if height_m >= s._cfg.no_pad_check_height_m or descent_mps <= 0.0:
        return False
    t_touch = min(max(0.0, height_m) / descent_mps, s._cfg.no_pad_check_horizon_s)
    rel = (vehicle.pos_ned_m - pad.pos_ned_m) + (vehicle.vel_ned_mps - pad.vel_ned_mps) * t_touch
    rel_pad = rot_z(pad.heading_rad).T @ rel
    return bool(abs(rel_pad[0]) > 0.5 * s.profile.pad.platform_length_m
                or abs(rel_pad[1]) > 0.5 * s.profile.pad.platform_width_m)


def test_the_pad_now_and_the_miss_check_are_the_array_code(paper: Profile) -> None:
    s = Supervisor(paper, start=StartMode.HOVER)
    rng = np.random.default_rng(8)
    misses = 0
    for k in range(400):
        t = 0.01 * k
        scale = 10.0 ** rng.uniform(-3, 1)
        est = TargetEstimate(t - rng.uniform(-0.05, 0.2), scale * rng.normal(size=3),
                             scale * rng.normal(size=3), rng.uniform(-3, 3), 0.3, 0.0,
                             np.eye(3) * 1e-4, ("north_m", "east_m", "heading_rad"), 1, 3.0, 0.0,
                             1.0, True)
        s._last_pad = est
        pad = s._pad_now(t)
        assert pad is not None and _same(pad.pos_ned_m, _reference_pad_now(est, t))
        v = VehicleState(t, pad.pos_ned_m + rng.normal(0, 0.3, 3) - [0, 0, rng.uniform(0, 1)],
                         rng.normal(0, 1, 3), np.array([1.0, 0, 0, 0]))
        got = s._would_miss_platform(v, pad)
        assert got is _reference_would_miss(s, v, pad)
        misses += got
    assert 0 < misses < 400


def test_the_estimates_position_sigma_is_the_array_code() -> None:
    rng = np.random.default_rng(9)
    for n in (2, 3, 5, 6):
        for dtype in (np.float64, np.float32, np.int64):
            A = rng.normal(size=(n, n))
            c = (A @ A.T * 3).astype(dtype)
            est = TargetEstimate(0.0, np.zeros(3), np.zeros(3), 0.0, 0.0, 0.0, c, (), 1, 0.0,
                                 0.0, 1.0, True)
            ref = np.asarray(c, dtype=np.float64)
            a, d, b = float(ref[0, 0]), float(ref[1, 1]), 0.5 * float(ref[0, 1] + ref[1, 0])
            want = math.sqrt(max(0.0, 0.5 * (a + d) + math.hypot(0.5 * (a - d), b)))
            assert sup.position_std_m(est) == want
    flat = TargetEstimate(0.0, np.zeros(3), np.zeros(3), 0.0, 0.0, 0.0, np.zeros(3), (), 1, 0.0,
                          0.0, 1.0, True)
    assert sup.position_std_m(flat) == math.inf


_coords = st.one_of(st.floats(-5.0, 5.0), st.sampled_from([math.nan, math.inf, -math.inf, 0.0,
                                                            -0.0, 0.05, 1e-300]))


@settings(max_examples=300, deadline=None)
@given(st.tuples(_coords, _coords, _coords))
def test_a_pixel_in_view_is_the_cameras_projection(paper: Profile,
                                                   p: tuple[float, float, float]) -> None:
    from companion.geometry import PinholeCamera
    from companion.mission.pipeline import pixel_in_view

    cam = PinholeCamera.from_config(paper.camera)
    assert not cam.has_distortion
    p_cam = np.array(p)
    want = None
    if not p_cam[2] <= 0.05:
        with np.errstate(all="ignore"):
            uv = cam.project(p_cam)
        if cam.in_image(uv):
            want = (float(uv[0]), float(uv[1]))
    assert pixel_in_view(cam, p_cam) == want
    # the image's border pixels, exactly
    for u, v in ((-0.5, -0.5), (cam.width_px - 0.5, cam.height_px - 0.5)):
        q = np.array([(u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0])
        with np.errstate(all="ignore"):
            uv = cam.project(q)
        assert (pixel_in_view(cam, q) is not None) == bool(cam.in_image(uv))


def test_the_world_reports_the_platform_at_each_steps_end_and_frames_see_the_same(
        paper: Profile) -> None:
    """World._platform_at keeps the last state it made: every step's platform is the
    platform's state at the step's end, and a frame captured at a step's start is drawn with
    the state of that time (the same doubles as a fresh call)."""
    from companion.sim.platform import Platform
    from companion.sim.render import Renderer
    from companion.sim.run import DEFAULT_SENSORS, world_config
    from companion.sim.scenario import load_scenario, load_scenario_profile
    from companion.sim.world import World

    sc = load_scenario("paper_unconstrained")
    prof = sc.apply_to(load_scenario_profile(sc, "paper_unconstrained"))
    world = World(prof, world_config(sc, prof, DEFAULT_SENSORS), sc.seed, render=True,
                  lazy_frames=True)
    fresh = Platform(sc.platform, prof.pad.platform_height_m, np.random.default_rng(0))
    seen: list[tuple[float, Any]] = []
    assert isinstance(world.renderer, Renderer)
    real = world.renderer.render

    def spy(*args: Any, **kw: Any) -> Any:
        seen.append((kw["t_s"], args[2]))
        return real(*args, **kw)

    world.renderer.render = spy  # type: ignore[method-assign]
    t = world.t_s
    for _ in range(12):
        ws = world.step(None, t)
        t = ws.t_s
        want = fresh.state(t)
        assert _same(ws.platform, want)
        for f in ws.frames:
            f.region_image((0, 0, 8, 8))  # draws it
    assert len(seen) >= 4
    for t_f, pos in seen:
        assert _same(pos, fresh.state(t_f).pos_ned_m)
    p = world._platform_at(0.5)
    assert world._platform_at(0.5) is p and world._platform_at(0.51) is not p
