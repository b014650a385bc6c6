"""Differential dynamic programming (eq. 18–31) over a :class:`LandingProblem`.

The solver is split in two:

- a *pass*: from controls U, roll out the states from x0, run the backward pass (eq. 21–29,
  with the corrections of READING.md) and one forward rollout at step α (eq. 30–31). Two
  implementations exist, this module's plain numpy :class:`NumpyPass` (the reference) and the
  generated one in :mod:`companion.planning.casadi_ddp` (the fast path). Both take the same
  inputs and return a :class:`PassResult`;
- the *driver* :class:`DdpSolver`, which owns the iteration: regularisation of Q_uu, the line
  search (backtracking with a convergence test by default, or the paper's fixed step γ with up
  to 40 rollouts keeping the cheapest) and the typed result :class:`Plan`.

Backward pass, at node k with V' = V(t_{k+1}) (READING.md for eq. 26, 28–29):

    Q_x  = l_x  + f_xᵀ V_x'                         (21)
    Q_u  = l_u  + f_uᵀ V_x'                         (22)
    Q_xx = l_xx + f_xᵀ V_xx' f_x + V_x'·f_xx        (23)
    Q_ux = l_ux + f_uᵀ V_xx' f_x + V_x'·f_ux        (24)
    Q_uu = l_uu + f_uᵀ V_xx' f_u + V_x'·f_uu + μI   (25) + regularisation
    k = −Q_uu⁻¹ Q_u,  K = −Q_uu⁻¹ Q_ux              (28)–(29)
    V_x  = Q_x  + Kᵀ Q_uu k + Kᵀ Q_u + Q_uxᵀ k      (26) (= Q_x − Q_uxᵀ Q_uu⁻¹ Q_u at μ = 0)
    V_xx = Q_xx + Kᵀ Q_uu K + Kᵀ Q_ux + Q_uxᵀ K     (27)

Forward: û_k = u_k + α k_k + K_k (x̂_k − x_k), x̂_{k+1} = f(x̂_k, û_k) (eq. 30–31; α scales
the feed-forward only, the usual DDP line search). The expected cost change at step α is
α·d1 + α²·d2 with d1 = Σ kᵀQ_u and d2 = ½ Σ kᵀQ_uu k.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np

from companion.planning.problem import (
    N_CONTROL,
    N_STATE,
    FloatArray,
    LandingProblem,
    PlanStatus,
    ProblemParams,
)
from companion.profile import Planner


@dataclass(frozen=True)
class PassResult:
    """One pass: the rollout of the given controls and the trial trajectory at step α."""

    cost_before: float
    states_before: FloatArray  # (6, N+1)
    states: FloatArray  # (6, N+1)
    controls: FloatArray  # (3, N)
    cost: float
    d1: float  # Σ kᵀ Q_u   (expected change, linear in α)
    d2: float  # ½ Σ kᵀ Q_uu k (quadratic in α)
    min_pivot: float  # smallest Cholesky pivot of Q_uu over the horizon (≤ 0: not PD)


class Pass(Protocol):
    """One DDP pass; ``path`` names the implementation (reference, compiled, fallback)."""

    path: str

    def run(self, U: FloatArray, p: FloatArray, mu: float, alpha: float) -> PassResult: ...


@dataclass(frozen=True)
class SolverOptions:
    line_search: Literal["backtracking", "fixed"] = "backtracking"
    step_size: float = 0.8  # γ of eq. (31), fixed mode
    max_rollouts: int = 40  # fixed mode: rollouts per solve, the cheapest is kept
    max_iterations: int = 20  # backtracking mode: backward passes per solve
    tolerance: float = 1e-9  # relative, on the expected and the actual cost change
    armijo: float = 1e-4
    min_step: float = 2.0**-20
    reg_min: float = 1e-8
    reg_factor: float = 10.0
    reg_max: float = 1e8

    @classmethod
    def from_profile(cls, planner: Planner) -> SolverOptions:
        return cls(
            line_search=planner.line_search,
            step_size=planner.step_size,
            max_rollouts=planner.max_rollouts,
            max_iterations=planner.max_iterations,
            tolerance=planner.tolerance,
        )


@dataclass(frozen=True)
class Plan:
    """A solved (or failed) plan. Arrays: states (6, N+1), controls (3, N), times_s (N+1,)
    relative to the plan's start."""

    states: FloatArray
    controls: FloatArray
    times_s: FloatArray
    cost: float
    iterations: int
    status: PlanStatus
    solve_time_s: float
    path: str
    regularisation: float = 0.0
    message: str = ""

    @property
    def usable(self) -> bool:
        return self.status.usable


class DdpSolver:
    """DDP over one problem with one pass implementation.

    ``timer`` only measures the solve time for the statistics (inject a fake one for replay).
    """

    def __init__(self, problem: LandingProblem, pass_impl: Pass, options: SolverOptions,
                 timer: Callable[[], float] = time.perf_counter) -> None:
        self.problem = problem
        self.pass_impl = pass_impl
        self.options = options
        self._timer = timer

    def _failed(self, status: PlanStatus, message: str, t0: float, U: FloatArray | None = None,
                iterations: int = 0) -> Plan:
        N = self.problem.n_steps
        return Plan(
            states=np.zeros((N_STATE, N + 1)),
            controls=np.zeros((N_CONTROL, N)) if U is None else U,
            times_s=self.problem.times_s,
            cost=math.inf,
            iterations=iterations,
            status=status,
            solve_time_s=self._timer() - t0,
            path=self.pass_impl.path,
            message=message,
        )

    def solve(self, params: ProblemParams, U_init: FloatArray | None = None) -> Plan:
        """Minimise the problem's cost from ``params.x0``; ``U_init`` (3, N) warm-starts."""
        t0 = self._timer()
        N = self.problem.n_steps
        bad = params.problem_with_input()
        if bad is not None:
            return self._failed(PlanStatus.INVALID_INPUT, bad, t0)
        if U_init is None:
            U = np.zeros((N_CONTROL, N))
        else:
            U = np.array(U_init, dtype=np.float64, copy=True)
            if U.shape != (N_CONTROL, N) or not np.all(np.isfinite(U)):
                return self._failed(PlanStatus.INVALID_INPUT,
                                    f"U_init must be finite with shape {(N_CONTROL, N)}", t0)
        p = params.vector()
        if self.options.line_search == "fixed":
            return self._solve_fixed(U, p, t0)
        return self._solve_backtracking(U, p, t0)

    def _regularised_pass(self, U: FloatArray, p: FloatArray, mu: float, alpha: float
                          ) -> tuple[PassResult | None, float, PlanStatus | None]:
        """A pass whose Q_uu is positive definite, raising μ until it is."""
        o = self.options
        while True:
            r = self.pass_impl.run(U, p, mu, alpha)
            if not (math.isfinite(r.cost_before) and np.all(np.isfinite(r.states_before))):
                return None, mu, PlanStatus.NON_FINITE
            if r.min_pivot > 0.0 and math.isfinite(r.d1) and math.isfinite(r.d2):
                return r, mu, None
            mu = max(mu * o.reg_factor, o.reg_min)
            if mu > o.reg_max:
                return None, mu, PlanStatus.REGULARISATION_FAILED

    def _plan(self, X: FloatArray, U: FloatArray, cost: float, iterations: int,
              status: PlanStatus, t0: float, mu: float, message: str = "") -> Plan:
        if status.usable and not (np.all(np.isfinite(X)) and np.all(np.isfinite(U))
                                  and math.isfinite(cost)):
            status, message = PlanStatus.NON_FINITE, "the solver produced non-finite values"
        X, U = X.copy(), U.copy()
        X.setflags(write=False)  # a plan is shared with its readers: keep it immutable
        U.setflags(write=False)
        return Plan(states=X, controls=U, times_s=self.problem.times_s, cost=cost,
                    iterations=iterations, status=status, solve_time_s=self._timer() - t0,
                    path=self.pass_impl.path, regularisation=mu, message=message)

    def _solve_backtracking(self, U: FloatArray, p: FloatArray, t0: float) -> Plan:
        """Default mode: full Newton step first, halve until the Armijo test holds.

        Converged when the expected change is below tolerance, or when a full unregularised
        step changed the cost exactly as the quadratic model predicted (the model was exact,
        so its minimiser is the optimum): on this nearly quadratic problem a warm start
        converges in one pass.
        """
        o = self.options
        mu = 0.0
        X: FloatArray | None = None
        J = math.inf
        iterations = 0
        while iterations < o.max_iterations:
            r, mu, fail = self._regularised_pass(U, p, mu, 1.0)
            iterations += 1
            if r is None:
                assert fail is not None
                return self._failed(fail, f"pass failed at iteration {iterations}", t0, U,
                                    iterations)
            X, J = r.states_before, r.cost_before
            scale = o.tolerance * (1.0 + abs(J))
            expected = -(r.d1 + r.d2)
            if expected <= scale:
                return self._plan(X, U, J, iterations, PlanStatus.CONVERGED, t0, mu)
            alpha, trial = 1.0, r
            while not (math.isfinite(trial.cost)
                       and J - trial.cost >= o.armijo * -(alpha * r.d1 + alpha**2 * r.d2)):
                alpha *= 0.5
                if alpha < o.min_step:
                    return self._plan(X, U, J, iterations, PlanStatus.LINE_SEARCH_FAILED, t0,
                                      mu, "no step decreased the cost")
                trial = self.pass_impl.run(U, p, mu, alpha)
            exact_model = alpha == 1.0 and mu == 0.0 and abs((J - trial.cost) - expected) <= scale
            U, X, J = trial.controls, trial.states, trial.cost
            mu = 0.0 if mu <= o.reg_min else mu / o.reg_factor
            if exact_model:
                return self._plan(X, U, J, iterations, PlanStatus.CONVERGED, t0, mu)
        assert X is not None
        return self._plan(X, U, J, iterations, PlanStatus.MAX_ITERATIONS, t0, mu)

    def _solve_fixed(self, U: FloatArray, p: FloatArray, t0: float) -> Plan:
        """The paper's mode: u ← u + γ δu (eq. 31) for up to ``max_rollouts`` rollouts; the
        cheapest trajectory seen is the plan. Stops early once the expected change is below
        tolerance."""
        o = self.options
        mu = 0.0
        best: tuple[FloatArray, FloatArray, float] | None = None
        status = PlanStatus.MAX_ITERATIONS
        iterations = 0
        while iterations < o.max_rollouts:
            r, mu, fail = self._regularised_pass(U, p, mu, o.step_size)
            iterations += 1
            if r is None:
                assert fail is not None
                if best is None:
                    return self._failed(fail, f"pass failed at rollout {iterations}", t0, U,
                                        iterations)
                status = fail
                break
            if best is None or r.cost_before < best[2]:
                best = (r.states_before, U, r.cost_before)
            if -(r.d1 + r.d2) <= o.tolerance * (1.0 + abs(r.cost_before)):
                status = PlanStatus.CONVERGED
                break
            if math.isfinite(r.cost) and r.cost < best[2]:
                best = (r.states, r.controls, r.cost)
            U = r.controls
            mu = 0.0 if mu <= o.reg_min else mu / o.reg_factor
        assert best is not None
        return self._plan(best[0], best[1], best[2], iterations, status, t0, mu)


class NumpyPass:
    """The reference pass: plain numpy linear algebra, derivatives from the problem's
    per-node CasADi functions (mapped over the horizon)."""

    path = "reference"

    def __init__(self, problem: LandingProblem) -> None:
        self.problem = problem
        N = problem.n_steps
        self._tau = (np.arange(N) / N)[None, :]
        self._dyn = problem.function("dynamics")
        self._jac = problem.function("dynamics_jac").map(N)
        self._run = problem.function("running_derivs").map(N)
        self._run_cost = problem.function("running_cost").map(N)
        self._term = problem.function("terminal_derivs")
        self._term_cost = problem.function("terminal_cost")
        self._hess = problem.function("dynamics_hess")

    def _rollout_cost(self, X: FloatArray, U: FloatArray, p: FloatArray) -> float:
        N = self.problem.n_steps
        run = np.asarray(self._run_cost(X[:, :N], U, np.tile(p[:, None], (1, N)), self._tau))
        return float(np.sum(run) + float(self._term_cost(X[:, N], p)))

    def run(self, U: FloatArray, p: FloatArray, mu: float, alpha: float) -> PassResult:
        N, n, m = self.problem.n_steps, N_STATE, N_CONTROL
        X = np.empty((n, N + 1))
        X[:, 0] = p[0:n]
        for k in range(N):
            X[:, k + 1] = np.asarray(self._dyn(X[:, k], U[:, k])).ravel()
        cost_before = self._rollout_cost(X, U, p)
        fx_all, fu_all = (np.asarray(a) for a in self._jac(X[:, :N], U))
        run = self._run(X[:, :N], U, np.tile(p[:, None], (1, N)), self._tau)
        g_all, H_all = np.asarray(run[1]), np.asarray(run[2])
        term = self._term(X[:, N], p)
        Vx, Vxx = np.asarray(term[1]).ravel(), np.asarray(term[2])
        kff = np.zeros((m, N))
        Kfb = np.zeros((N, m, n))
        d1 = d2 = 0.0
        min_pivot = math.inf
        for k in range(N - 1, -1, -1):
            fx = fx_all[:, k * n:(k + 1) * n]
            fu = fu_all[:, k * m:(k + 1) * m]
            g = g_all[:, k]
            H = H_all[:, k * (n + m):(k + 1) * (n + m)]
            Hf = np.asarray(self._hess(X[:, k], U[:, k], Vx))
            H = H + Hf  # V_x'·∇²f terms of eq. (23)–(25)
            Q_x = g[:n] + fx.T @ Vx  # (21)
            Q_u = g[n:] + fu.T @ Vx  # (22)
            Q_xx = H[:n, :n] + fx.T @ Vxx @ fx  # (23)
            Q_ux = H[n:, :n] + fu.T @ Vxx @ fx  # (24)
            Q_uu = H[n:, n:] + fu.T @ Vxx @ fu + mu * np.eye(m)  # (25) + μI
            try:
                L = np.linalg.cholesky(Q_uu)
            except np.linalg.LinAlgError:
                min_pivot = -1.0
                break
            min_pivot = min(min_pivot, float(np.min(np.diag(L) ** 2)))
            sol = np.linalg.solve(Q_uu, np.column_stack([Q_u, Q_ux]))
            k_ff, K = -sol[:, 0], -sol[:, 1:]  # (28)–(29)
            d1 += float(k_ff @ Q_u)
            d2 += 0.5 * float(k_ff @ Q_uu @ k_ff)
            Vx = Q_x + K.T @ Q_uu @ k_ff + K.T @ Q_u + Q_ux.T @ k_ff  # (26)
            Vxx = Q_xx + K.T @ Q_uu @ K + K.T @ Q_ux + Q_ux.T @ K  # (27)
            Vxx = 0.5 * (Vxx + Vxx.T)
            kff[:, k], Kfb[k] = k_ff, K
        if min_pivot <= 0.0:
            return PassResult(cost_before, X, X, U, math.nan, math.nan, math.nan, min_pivot)
        Xn = np.empty_like(X)
        Un = np.empty_like(U)
        Xn[:, 0] = X[:, 0]
        for k in range(N):
            Un[:, k] = U[:, k] + alpha * kff[:, k] + Kfb[k] @ (Xn[:, k] - X[:, k])  # (30)–(31)
            Xn[:, k + 1] = np.asarray(self._dyn(Xn[:, k], Un[:, k])).ravel()
        return PassResult(cost_before, X, Xn, Un, self._rollout_cost(Xn, Un, p), d1, d2,
                          min_pivot)
