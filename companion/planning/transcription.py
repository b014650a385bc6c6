"""An independent solver of the same penalised problem: direct transcription with IPOPT.

Decision variables are every state and control; the dynamics are equality constraints and the
cost is the problem's own (the penalties max(0, g)² are C1, which IPOPT handles). Used to check
the DDP's optimal cost, not in flight.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from companion.planning.problem import (
    N_CONTROL,
    N_STATE,
    FloatArray,
    LandingProblem,
    ProblemParams,
)


@dataclass(frozen=True)
class TranscriptionResult:
    states: FloatArray  # (6, N+1)
    controls: FloatArray  # (3, N)
    cost: float
    success: bool
    return_status: str


def solve_with_ipopt(problem: LandingProblem, params: ProblemParams, *, tol: float = 1e-12,
                     U_init: FloatArray | None = None) -> TranscriptionResult:
    """Minimise the problem's cost by IPOPT over (X, U) subject to x_{k+1} = f(x_k, u_k)."""
    N = problem.n_steps
    p = params.vector()
    opti = ca.Opti()
    X = opti.variable(N_STATE, N + 1)
    U = opti.variable(N_CONTROL, N)
    dyn = problem.function("dynamics")
    run = problem.function("running_cost")
    term = problem.function("terminal_cost")
    opti.subject_to(X[:, 0] == p[0:N_STATE])
    cost = term(X[:, N], p)
    for k in range(N):
        opti.subject_to(X[:, k + 1] == dyn(X[:, k], U[:, k]))
        cost += run(X[:, k], U[:, k], p, k / N)
    opti.minimize(cost)
    U0 = np.zeros((N_CONTROL, N)) if U_init is None else U_init
    opti.set_initial(U, U0)
    opti.set_initial(X, problem.rollout(p[0:N_STATE], U0))
    opti.solver("ipopt", {"print_time": False},
                {"print_level": 0, "tol": tol, "acceptable_tol": tol, "max_iter": 500,
                 "sb": "yes"})
    try:
        sol = opti.solve()
        stats = sol.stats()
        return TranscriptionResult(np.asarray(sol.value(X)), np.asarray(sol.value(U)).reshape(
            N_CONTROL, N), float(sol.value(cost)), bool(stats["success"]),
            str(stats["return_status"]))
    except RuntimeError:
        stats = opti.stats()
        return TranscriptionResult(np.asarray(opti.debug.value(X)),
                                   np.asarray(opti.debug.value(U)).reshape(N_CONTROL, N),
                                   float(opti.debug.value(cost)), False,
                                   str(stats.get("return_status", "failed")))
