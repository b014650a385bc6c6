"""The receding-horizon planner: replan at the profile's rate, fly the first part, latch.

Every replanning period (1 / ``replan_rate_hz``, the paper's 10 Hz) the planner solves the
landing problem from the vehicle's current state towards the pad's prediction at t_f (eq. 20),
warm-started from the previous plan shifted by the elapsed time, and flies the new plan until
the next replan (the paper's first 10 %). Between replans :meth:`RecedingHorizonPlanner.step`
just reads the current plan. Once a fresh plan's end state lies within ε of the predicted pad
on every axis (eq. 32 as corrected in READING.md: |X(t_f) − x₁*| ≤ ε_x, |Y(t_f) − x₂*| ≤ ε_y,
|Z(t_f) − x₃*| ≤ ε_z) the planner *latches*: it stops replanning and flies that plan to its end.

Safety: commands are clamped to the profile's acceleration limits and are always finite; a
failed solve keeps the last good plan and reports the failure; bad input is reported and never
reaches the solver.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

import numpy as np

from companion.frozen import positional_builder
from companion.planning.casadi_ddp import CasadiPass
from companion.planning.ddp import DdpSolver, Pass, Plan, SolverOptions
from companion.planning.problem import (
    N_CONTROL,
    FloatArray,
    LandingProblem,
    PlanStatus,
    ProblemParams,
    problem_from_profile,
)
from companion.profile import Pad, Planner, Safety


@dataclass(frozen=True)
class TargetPrediction:
    """The tracker's pad, as the planner needs it (NED, the pad = platform top centre).

    ``pos_now``/``vel_now``: the pad at the planning time t_s (for the floor and side band along
    the horizon); ``pos_final``/``vel_final``: its prediction at t_s + horizon (eq. 20);
    ``heading_rad``: the platform's heading (the side band of eq. 51–52 is measured across it).
    """

    pos_now_ned_m: FloatArray
    vel_now_ned_mps: FloatArray
    pos_final_ned_m: FloatArray
    vel_final_ned_mps: FloatArray
    heading_rad: float

    @classmethod
    def constant_velocity(cls, pos_ned_m: FloatArray, vel_ned_mps: FloatArray,
                          heading_rad: float, horizon_s: float) -> TargetPrediction:
        """Eq. (20) for a pad moving at a constant velocity."""
        pos = np.asarray(pos_ned_m, dtype=np.float64)
        vel = np.asarray(vel_ned_mps, dtype=np.float64)
        return cls(pos, vel, pos + vel * horizon_s, vel, float(heading_rad))

    def is_finite(self) -> bool:
        return (_finite_vec3s(self.pos_now_ned_m, self.vel_now_ned_mps, self.pos_final_ned_m,
                              self.vel_final_ned_mps)
                and math.isfinite(self.heading_rad))


_F64 = np.dtype(np.float64)
_F64_NUM = _F64.num  # (an unpickled array has a dtype of its own, equal, not the same)


def _finite_vec3(a: object) -> bool:
    """A 3-vector of finite numbers. Arrays of numbers (every period's case) through
    math.isfinite on their list, ≈ 5× cheaper than NumPy's calls at this size; anything else
    (and arrays of other things: complex, strings, objects) through NumPy."""
    if type(a) is np.ndarray and a.shape == (3,):
        if a.dtype is _F64 or a.dtype.num == _F64_NUM:  # one sum: finite only if x, y, z are (or overflowing, see below)
            x, y, z = a.tolist()
            return math.isfinite(x + y + z) or all(map(math.isfinite, (x, y, z)))
        try:
            return all(map(math.isfinite, a.tolist()))
        except TypeError:
            pass
    try:
        arr = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return arr.shape == (3,) and bool(np.all(np.isfinite(arr)))


def _finite_vec3s(*vectors: object) -> bool:
    """``all(map(_finite_vec3, vectors))``; float64 3-vectors (every period's case) by one sum
    of all their numbers (finite only if every number is; one that overflows: one by one)."""
    total = 0.0
    try:
        for a in vectors:
            if not (type(a) is np.ndarray and (a.dtype is _F64 or a.dtype.num == _F64_NUM)):
                return all(map(_finite_vec3, vectors))
            # (no shape test: only a float64 array of shape (3,) gives three floats here;
            # another length fails to unpack, more dimensions give lists that cannot be added)
            x, y, z = a.tolist()
            total += x + y + z
    except (ValueError, TypeError):
        return all(map(_finite_vec3, vectors))
    return math.isfinite(total) or all(map(_finite_vec3, vectors))


class PlannerStatus(Enum):
    REPLANNED = "replanned"  # a new plan was solved this step
    FOLLOWING = "following"  # between replans, flying the current plan
    LATCHED = "latched"  # eq. (32) held: flying the final plan, no more replanning
    PLAN_ENDED = "plan_ended"  # past the end of the current plan (latched: touchdown due)
    SOLVE_FAILED = "solve_failed"  # the solve failed; the last good plan is kept
    INVALID_INPUT = "invalid_input"  # non-finite or badly shaped state or target
    NO_PLAN = "no_plan"  # nothing to fly (first solve failed): zero acceleration


@dataclass(frozen=True)
class SolveStats:
    status: PlanStatus
    iterations: int
    solve_time_s: float
    cost: float
    path: str
    message: str = ""


@dataclass(frozen=True)
class PlanSample:
    """The planned state and acceleration at one time (for a position-velocity-acceleration
    setpoint); exact for the zero-order-hold plan."""

    t_s: float
    pos_ned_m: FloatArray
    vel_ned_mps: FloatArray
    accel_ned_mps2: FloatArray


@dataclass(frozen=True)
class PlannerOutput:
    """What one :meth:`RecedingHorizonPlanner.step` gives.

    ``accel_cmd_ned_mps2`` is the acceleration to apply now (finite, clamped). ``plan`` is the
    plan being flown (None before the first good one), starting at ``plan_t0_s``; ``solve`` the
    statistics of the solve made in this step (None when none was due).
    """

    t_s: float
    accel_cmd_ned_mps2: FloatArray
    status: PlannerStatus
    latched: bool
    plan: Plan | None
    plan_t0_s: float
    solve: SolveStats | None

    @property
    def ok(self) -> bool:
        """False when this step's planning failed (the solve failed, the input was bad or there
        is no plan); a failed solve still leaves the last good ``plan`` to fly."""
        return self.status not in (PlannerStatus.SOLVE_FAILED, PlannerStatus.INVALID_INPUT,
                                   PlannerStatus.NO_PLAN)

    @property
    def plan_times_s(self) -> FloatArray | None:
        """Absolute times of the plan's nodes."""
        return None if self.plan is None else self.plan_t0_s + self.plan.times_s


def clamp_accel(a: FloatArray, safety: Safety) -> FloatArray:
    """Finite acceleration within the profile's limits (horizontal norm, vertical magnitude)."""
    # plain floats (a 3-vector each period): the same IEEE operations as on the array
    x, y, z = np.asarray(a, dtype=np.float64).tolist()
    return _clamp3(x, y, z, safety)


def _clamp3(x: float, y: float, z: float, safety: Safety) -> FloatArray:
    """:func:`clamp_accel` of (x, y, z)."""
    if not math.isfinite(x + y + z):  # (a finite sum: all three are)
        x, y, z = (v if math.isfinite(v) else 0.0 for v in (x, y, z))
    h = math.hypot(x, y)
    if h > safety.max_horizontal_accel_mps2:
        s = safety.max_horizontal_accel_mps2 / h
        x, y = x * s, y * s
    z = min(max(z, -safety.max_vertical_accel_mps2), safety.max_vertical_accel_mps2)
    return np.array([x, y, z])


class RecedingHorizonPlanner:
    """Receding-horizon DDP landing planner (pure core: time comes in as ``t_s``).

    ``pass_impl`` overrides the generated pass (e.g. the numpy reference); ``timer`` only feeds
    the solve-time statistics.
    """

    def __init__(self, planner_cfg: Planner, safety: Safety, pad: Pad, *,
                 pass_impl: Pass | None = None,
                 timer: Callable[[], float] = time.perf_counter) -> None:
        self.cfg = planner_cfg
        self.safety = safety
        self.problem: LandingProblem = problem_from_profile(planner_cfg, pad)
        if pass_impl is None:
            cache = Path(planner_cfg.codegen_cache_dir) if planner_cfg.codegen_cache_dir else None
            pass_impl = CasadiPass(self.problem, planner_cfg.codegen, cache)
        self.solver = DdpSolver(self.problem, pass_impl, SolverOptions.from_profile(planner_cfg),
                                timer)
        self.replan_period_s = 1.0 / planner_cfg.replan_rate_hz
        self._steps = (self.problem, self.problem.n_steps, self.problem.dt_s)
        self.reset()

    @property
    def path(self) -> str:
        return self.solver.pass_impl.path

    def reset(self) -> None:
        self._plan: Plan | None = None
        # the read-only plan's controls as floats, one list per step (see _command)
        self._controls_of: Plan | None = None
        self._controls_safety: Safety | None = None
        self._controls: list[FloatArray | None] = []
        self._plan_t0_s = math.nan
        self._last_solve_t_s = -math.inf
        self._latched = False

    @property
    def latched(self) -> bool:
        return self._latched

    # --- reading the plan --------------------------------------------------------------------

    def sample(self, t_s: float) -> PlanSample | None:
        """The current plan's state and acceleration at ``t_s`` (clamped to the plan's span)."""
        if self._plan is None or not math.isfinite(t_s):
            return None
        plan = self._plan
        dt = self.problem.dt_s
        N = self.problem.n_steps
        tau = min(max(t_s - self._plan_t0_s, 0.0), N * dt)
        if tau >= N * dt:
            x = plan.states[:, N]
            return PlanSample(t_s, x[0:3].copy(), x[3:6].copy(), np.zeros(3))
        k = min(int(tau / dt), N - 1)
        s = tau - k * dt
        x, u = plan.states[:, k], plan.controls[:, k]
        return PlanSample(t_s, x[0:3] + x[3:6] * s + 0.5 * u * s * s, x[3:6] + u * s,
                          clamp_accel(u, self.safety))

    def _command(self, t_s: float) -> tuple[FloatArray, bool]:
        """The plan's acceleration at t_s and whether t_s is past the plan's end."""
        if self._plan is None:
            return np.zeros(N_CONTROL), False
        tau = t_s - self._plan_t0_s
        problem = self.problem
        if self._steps[0] is not problem:  # (dt_s is a property: the problem's, kept)
            self._steps = (problem, problem.n_steps, problem.dt_s)
        _, N, dt = self._steps
        if tau >= N * dt - 1e-12:
            return np.zeros(N_CONTROL), True
        k = min(max(math.floor(tau / dt + 1e-9), 0), N - 1)
        plan = self._plan
        U = plan.controls
        if type(U) is not np.ndarray or U.dtype.num != _F64_NUM or U.flags.writeable:
            return clamp_accel(U[:, k], self.safety), False
        if self._controls_of is not plan or self._controls_safety is not self.safety:
            # a read-only plan's numbers (and frozen limits): each step clamped once, when asked
            self._controls = [None] * U.shape[1]
            self._controls_of, self._controls_safety = plan, self.safety
        u = self._controls[k]
        if u is None:
            x, y, z = U[:, k].tolist()
            u = self._controls[k] = _clamp3(x, y, z, self.safety)
        return u.copy(), False  # (a fresh array each time, as before)

    def _output(self, t_s: float, status: PlannerStatus, solve: SolveStats | None
                ) -> PlannerOutput:
        cmd, ended = self._command(t_s)
        if self._plan is None:
            status = PlannerStatus.NO_PLAN
        elif ended and status in (PlannerStatus.FOLLOWING, PlannerStatus.LATCHED):
            status = PlannerStatus.PLAN_ENDED
        return _planner_output(t_s, cmd, status, self._latched, self._plan, self._plan_t0_s,
                               solve)

    # --- the step ----------------------------------------------------------------------------

    def _warm_start(self, t_s: float) -> FloatArray | None:
        if self._plan is None:
            return None
        N = self.problem.n_steps
        shift = round((t_s - self._plan_t0_s) / self.problem.dt_s)
        U = self._plan.controls
        if shift <= 0:
            return U.copy()
        if shift >= N:
            return np.repeat(U[:, -1:], N, axis=1)
        return np.hstack([U[:, shift:], np.repeat(U[:, -1:], shift, axis=1)])

    def latch_holds(self, plan: Plan, target: TargetPrediction) -> bool:
        """Eq. (32), corrected: the plan's end position within ε of x* on every axis.

        Added for safety: where the plan first reaches the platform top's height (its
        touchdown, which may come before t_f when it ends up to ε below the top), it must also
        be within (ε_x, ε_y) of the pad, so the vehicle does not touch down off the mark.
        """
        eps = np.asarray(self.cfg.latch_tolerance_m)
        pos_now = np.asarray(target.pos_now_ned_m, dtype=np.float64)
        pos_final = np.asarray(target.pos_final_ned_m, dtype=np.float64)
        if not np.all(np.abs(plan.states[0:3, -1] - pos_final) <= eps):
            return False
        tau = plan.times_s / plan.times_s[-1]
        pads = pos_now[:, None] + tau[None, :] * (pos_final - pos_now)[:, None]
        reached = np.nonzero(plan.states[2] >= pads[2])[0]
        if reached.size == 0:
            return True
        k = int(reached[0])
        return bool(np.all(np.abs(plan.states[0:2, k] - pads[0:2, k]) <= eps[0:2]))

    def step(self, t_s: float, vehicle_pos_ned: FloatArray, vehicle_vel_ned: FloatArray,
             target: TargetPrediction) -> PlannerOutput:
        """Replan when due, then give the acceleration to apply at ``t_s``."""
        # (native float64 arrays, every period's case, are their own np.asarray)
        pos = (vehicle_pos_ned if type(vehicle_pos_ned) is np.ndarray
               and (vehicle_pos_ned.dtype is _F64 or vehicle_pos_ned.dtype == _F64)
               else np.asarray(vehicle_pos_ned, dtype=np.float64))
        vel = (vehicle_vel_ned if type(vehicle_vel_ned) is np.ndarray
               and (vehicle_vel_ned.dtype is _F64 or vehicle_vel_ned.dtype == _F64)
               else np.asarray(vehicle_vel_ned, dtype=np.float64))
        if not (math.isfinite(t_s)  # (target.is_finite() with pos and vel in the same sum)
                and _finite_vec3s(pos, vel, target.pos_now_ned_m, target.vel_now_ned_mps,
                                  target.pos_final_ned_m, target.vel_final_ned_mps)
                and math.isfinite(target.heading_rad)):
            cmd = self._command(t_s)[0] if math.isfinite(t_s) else np.zeros(N_CONTROL)
            return PlannerOutput(t_s, cmd, PlannerStatus.INVALID_INPUT, self._latched,
                                 self._plan, self._plan_t0_s, None)
        if self._latched:
            return self._output(t_s, PlannerStatus.LATCHED, None)
        since = t_s - self._last_solve_t_s
        if 0.0 <= since < self.replan_period_s - 1e-9:  # (time going backwards: replan)
            return self._output(t_s, PlannerStatus.FOLLOWING, None)

        params = ProblemParams(
            x0=np.concatenate([pos, vel]),
            pad_pos_now_ned_m=np.asarray(target.pos_now_ned_m, dtype=np.float64),
            pad_pos_final_ned_m=np.asarray(target.pos_final_ned_m, dtype=np.float64),
            pad_vel_final_ned_mps=np.asarray(target.vel_final_ned_mps, dtype=np.float64),
            heading_rad=float(target.heading_rad),
        )
        plan = self.solver.solve(params, self._warm_start(t_s))
        self._last_solve_t_s = t_s
        stats = SolveStats(plan.status, plan.iterations, plan.solve_time_s, plan.cost, plan.path,
                           plan.message)
        if not plan.usable:
            return self._output(t_s, PlannerStatus.SOLVE_FAILED, stats)
        plan.times_s.setflags(write=False)  # (states and controls are already): a plan is
        self._plan, self._plan_t0_s = plan, t_s  # shared with its readers, who may rely on it
        self._latched = self.latch_holds(plan, target)
        return self._output(t_s, PlannerStatus.LATCHED if self._latched else
                            PlannerStatus.REPLANNED, stats)


_build_output = positional_builder(PlannerOutput)


def _planner_output(t_s: float, cmd: FloatArray, status: PlannerStatus, latched: bool,
                    plan: Plan | None, plan_t0_s: float, solve: SolveStats | None
                    ) -> PlannerOutput:
    """``PlannerOutput(...)`` without the frozen dataclass's ``__init__``."""
    return _build_output(t_s, cmd, status, latched, plan, plan_t0_s, solve)
