"""The fast path: one DDP pass (rollout, backward pass, forward rollout) as ONE CasADi Function.

A call from Python into any CasADi Function costs tens of microseconds, so the pass is built
as a single SX graph over the whole horizon (the same algorithm as
:class:`companion.planning.ddp.NumpyPass`, eq. 21–31; Q_uu is factorised by an unrolled
Cholesky whose smallest pivot is an output, so the driver can raise the regularisation).

The graph is turned into C (CasADi code generation), compiled once with the system C compiler
(``gcc -O3 -shared -fPIC``) into a cache directory, keyed by a hash of the problem's structure,
CasADi's version and this package's planning sources, and loaded with ``casadi.external``.
Without a compiler (or when compiling fails) the same Function runs on CasADi's virtual machine.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import casadi as ca
import numpy as np

from companion.planning.ddp import PassResult
from companion.planning.problem import (
    N_CONTROL,
    N_PARAM,
    N_STATE,
    FloatArray,
    LandingProblem,
)

CodegenMode = Literal["auto", "compiled", "fallback"]
_SOURCES = ("problem.py", "ddp.py", "casadi_ddp.py")


def default_cache_dir() -> Path:
    """``$COMPANION_CACHE_DIR/planner`` if set, else ``~/.cache/companion/planner``."""
    root = os.environ.get("COMPANION_CACHE_DIR")
    base = Path(root) if root else Path.home() / ".cache" / "companion"
    return base / "planner"


def _cholesky(A: ca.SX) -> tuple[list[list[ca.SX]], ca.SX]:
    """Unrolled Cholesky A = L Lᵀ of a symmetric SX matrix; also the smallest pivot."""
    n = A.shape[0]
    L = [[ca.SX(0.0)] * n for _ in range(n)]
    pivots = []
    for j in range(n):
        d = A[j, j] - sum((L[j][k] * L[j][k] for k in range(j)), ca.SX(0.0))
        pivots.append(d)
        L[j][j] = ca.sqrt(ca.fmax(d, 1e-300))
        for i in range(j + 1, n):
            s = A[i, j] - sum((L[i][k] * L[j][k] for k in range(j)), ca.SX(0.0))
            L[i][j] = s / L[j][j]
    min_pivot = pivots[0]
    for d in pivots[1:]:
        min_pivot = ca.fmin(min_pivot, d)
    return L, min_pivot


def _lower_solve(L: list[list[ca.SX]], B: ca.SX) -> ca.SX:
    """L⁻¹ B by forward substitution."""
    n = len(L)
    rows: list[ca.SX] = []
    for i in range(n):
        acc = B[i, :] - sum((L[i][k] * rows[k] for k in range(i)), ca.SX.zeros(1, B.shape[1]))
        rows.append(acc / L[i][i])
    return ca.vertcat(*rows)


def _upper_solve(L: list[list[ca.SX]], B: ca.SX) -> ca.SX:
    """L⁻ᵀ B by back substitution."""
    n = len(L)
    rows: list[ca.SX] = [ca.SX()] * n
    for i in range(n - 1, -1, -1):
        acc = B[i, :] - sum((L[k][i] * rows[k] for k in range(i + 1, n)),
                            ca.SX.zeros(1, B.shape[1]))
        rows[i] = acc / L[i][i]
    return ca.vertcat(*rows)


def _symmetric(entries: ca.SX, n: int) -> ca.SX:
    """The symmetric matrix whose upper triangle is that of ``entries`` (half the operations)."""
    cols = [[entries[min(i, j), max(i, j)] for i in range(n)] for j in range(n)]
    return ca.horzcat(*[ca.vertcat(*c) for c in cols])


def node_functions(problem: LandingProblem) -> dict[str, ca.Function]:
    """The SX functions of one node the pass is assembled from.

    ``backward(x, u, p, tau, Vx, Vxx, mu) -> (Vx_prev, Vxx_prev, k, K, dV, min_pivot)`` is one
    step of eq. (21)–(29) in Cholesky form: with Q_uu = L Lᵀ, W = L⁻¹ Q_ux and w = L⁻¹ Q_u,
    K = −L⁻ᵀ W, k = −L⁻ᵀ w, V_xx = Q_xx − WᵀW, V_x = Q_x − Wᵀw (eq. 26–27 with the
    regularised Q_uu), and the expected decrease at a full step is dV = ½ wᵀw
    (d1 = −wᵀw, d2 = ½ wᵀw).
    """
    n, m = N_STATE, N_CONTROL
    x, u = ca.SX.sym("x", n), ca.SX.sym("u", m)
    p, tau = ca.SX.sym("p", N_PARAM), ca.SX.sym("tau")
    Vx, Vxx_u = ca.SX.sym("Vx", n), ca.SX.sym("Vxx", n, n)
    mu, alpha = ca.SX.sym("mu"), ca.SX.sym("alpha")
    xhat, k_in, K_in = ca.SX.sym("xhat", n), ca.SX.sym("k", m), ca.SX.sym("K", m, n)
    Vxx = _symmetric(Vxx_u, n)

    fx, fu = problem.function("dynamics_jac")(x, u)
    _, g, H = problem.function("running_derivs")(x, u, p, tau)
    H = H + problem.function("dynamics_hess")(x, u, Vx)  # V_x'·∇²f of eq. (23)–(25)
    Q_x = g[:n] + fx.T @ Vx  # (21)
    Q_u = g[n:] + fu.T @ Vx  # (22)
    Q_xx = H[:n, :n] + fx.T @ Vxx @ fx  # (23)
    Q_ux = H[n:, :n] + fu.T @ Vxx @ fx  # (24)
    Q_uu = _symmetric(H[n:, n:] + fu.T @ Vxx @ fu + mu * ca.SX.eye(m), m)  # (25) + μI
    L, min_pivot = _cholesky(Q_uu)
    Ww = _lower_solve(L, ca.horzcat(Q_u, Q_ux))
    w, W = Ww[:, 0], Ww[:, 1:]
    kK = -_upper_solve(L, Ww)  # (28)–(29)
    Vxx_prev = _symmetric(Q_xx - W.T @ W, n)  # (27)
    Vx_prev = Q_x - W.T @ w  # (26)
    backward = ca.Function(
        "backward", [x, u, p, tau, Vx, Vxx_u, mu],
        [Vx_prev, Vxx_prev, kK[:, 0], kK[:, 1:], 0.5 * ca.dot(w, w), min_pivot],
    )

    u_new = u + alpha * k_in + K_in @ (xhat - x)  # (30)–(31)
    forward = ca.Function(
        "forward", [x, u, xhat, k_in, K_in, alpha, p, tau],
        [problem.function("dynamics")(xhat, u_new), u_new,
         problem.function("running_cost")(xhat, u_new, p, tau)],
    )
    rollout = ca.Function(
        "rollout", [x, u, p, tau],
        [problem.function("dynamics")(x, u), problem.function("running_cost")(x, u, p, tau)],
    )
    return {
        "backward": backward,
        "forward": forward,
        "rollout": rollout,
        "terminal": problem.function("terminal_derivs"),
        "terminal_cost": problem.function("terminal_cost"),
    }


def build_pass_function(problem: LandingProblem, sym: Any = ca.SX) -> ca.Function:
    """``ddp_pass(z) -> out``: one whole DDP pass as one Function.

    Input z = [U (3N, column-major), p (17), μ, α]; output out = [J0, J, dV, min_pivot,
    X0 (6(N+1)), X (6(N+1)), U_new (3N)] (one vector each way: every extra argument costs
    a conversion in Python). With ``sym = ca.SX`` the node functions are inlined into one flat
    graph (fastest on CasADi's virtual machine); with ``ca.MX`` they stay calls, which keeps the
    generated C small and quick to compile.
    """
    N, n, m = problem.n_steps, N_STATE, N_CONTROL
    fns = node_functions(problem)
    z = sym.sym("z", m * N + N_PARAM + 2)
    U = ca.reshape(z[: m * N], m, N)
    p = z[m * N : m * N + N_PARAM]
    mu, alpha = z[m * N + N_PARAM], z[m * N + N_PARAM + 1]
    taus = [k / N for k in range(N)]

    xs = [p[0:n]]
    J0: Any = 0.0
    for k in range(N):
        x_next, l_k = fns["rollout"](xs[k], U[:, k], p, taus[k])
        xs.append(x_next)
        J0 += l_k
    J0 += fns["terminal_cost"](xs[N], p)

    _, Vx, Vxx = fns["terminal"](xs[N], p)
    kff: list[Any] = [sym()] * N
    Kfb: list[Any] = [sym()] * N
    dV: Any = 0.0
    min_pivot: Any = np.inf
    for k in range(N - 1, -1, -1):
        Vx, Vxx, kff[k], Kfb[k], dV_k, piv = fns["backward"](xs[k], U[:, k], p, taus[k], Vx,
                                                               Vxx, mu)
        dV += dV_k
        min_pivot = ca.fmin(min_pivot, piv)

    xn = [xs[0]]
    un = []
    J: Any = 0.0
    for k in range(N):
        x_next, u_k, l_k = fns["forward"](xs[k], U[:, k], xn[k], kff[k], Kfb[k], alpha, p,
                                          taus[k])
        xn.append(x_next)
        un.append(u_k)
        J += l_k
    J += fns["terminal_cost"](xn[N], p)
    out = ca.vertcat(J0, J, dV, min_pivot, ca.vec(ca.horzcat(*xs)), ca.vec(ca.horzcat(*xn)),
                     ca.vec(ca.horzcat(*un)))
    return ca.Function("ddp_pass", [z], [out], ["z"], ["out"])


def cache_key(problem: LandingProblem) -> str:
    h = hashlib.sha256()
    h.update(problem.structure_key().encode())
    h.update(ca.CasadiMeta.version().encode())
    here = Path(__file__).resolve().parent
    for name in _SOURCES:
        h.update((here / name).read_bytes())
    return h.hexdigest()[:20]


def find_compiler() -> str | None:
    for name in ("gcc", "cc", "clang"):
        path = shutil.which(name)
        if path:
            return path
    return None


def compile_function(problem: LandingProblem, cache_dir: Path, compiler: str) -> Path:
    """C code of the problem's pass compiled into ``cache_dir/ddp_pass_<key>.so``, built only
    when that file is missing (written atomically, so concurrent builders are safe)."""
    so_path = cache_dir / f"ddp_pass_{cache_key(problem)}.so"
    if so_path.exists():
        return so_path
    fn = build_pass_function(problem, ca.MX)
    cache_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache_dir) as tmp:
        cg = ca.CodeGenerator("ddp_pass.c", {"with_header": False})
        cg.add(fn)
        c_file = cg.generate(tmp + os.sep)
        tmp_so = Path(tmp) / so_path.name
        subprocess.run(
            [compiler, "-O3", "-shared", "-fPIC", "-o", str(tmp_so), c_file, "-lm"],
            check=True, capture_output=True, timeout=600,
        )
        os.replace(tmp_so, so_path)
    return so_path


@dataclass(frozen=True)
class CompileInfo:
    path: Literal["compiled", "fallback"]
    library: Path | None
    reason: str


class CasadiPass:
    """The generated pass (``path`` is ``compiled`` or ``fallback``)."""

    def __init__(self, problem: LandingProblem, mode: CodegenMode = "auto",
                 cache_dir: Path | None = None) -> None:
        self.problem = problem
        self.info = self._load(problem, mode, cache_dir or default_cache_dir())
        self.path: str = self.info.path
        if self.info.library is None:
            self._fn = build_pass_function(problem, ca.SX)
        else:
            self._fn = ca.external("ddp_pass", str(self.info.library))
        N = problem.n_steps
        self._z = np.zeros(N_CONTROL * N + N_PARAM + 2)
        self._out = np.zeros(self._fn.size1_out(0))
        self._n_u = N_CONTROL * N
        self._n_x = N_STATE * (N + 1)
        # zero-copy evaluation: CasADi reads z and writes out in place (a plain call would
        # convert through DM, which costs more than the whole pass)
        self._buffer, self._eval = self._fn.buffer()
        self._buffer.set_arg(0, memoryview(self._z))  # type: ignore[call-arg, arg-type]
        self._buffer.set_res(0, memoryview(self._out))  # type: ignore[call-arg, arg-type]

    @staticmethod
    def _load(problem: LandingProblem, mode: CodegenMode, cache_dir: Path) -> CompileInfo:
        if mode == "fallback":
            return CompileInfo("fallback", None, "fallback requested")
        compiler = find_compiler()
        if compiler is None:
            if mode == "compiled":
                raise RuntimeError("codegen 'compiled' requested but no C compiler was found")
            return CompileInfo("fallback", None, "no C compiler found")
        try:
            lib = compile_function(problem, cache_dir, compiler)
        except (OSError, subprocess.SubprocessError) as e:
            if mode == "compiled":
                raise RuntimeError(f"compiling the DDP pass failed: {e}") from e
            return CompileInfo("fallback", None, f"compiling failed: {e}")
        return CompileInfo("compiled", lib, f"compiled with {compiler}")

    def run(self, U: FloatArray, p: FloatArray, mu: float, alpha: float) -> PassResult:
        z = self._z
        z[: self._n_u] = U.ravel(order="F")
        z[self._n_u : self._n_u + N_PARAM] = p
        z[-2], z[-1] = mu, alpha
        self._eval()
        out = self._out.copy()
        nx, nu, N = self._n_x, self._n_u, self.problem.n_steps
        i = 4
        X0 = out[i : i + nx].reshape((N_STATE, N + 1), order="F")
        X = out[i + nx : i + 2 * nx].reshape((N_STATE, N + 1), order="F")
        Un = out[i + 2 * nx : i + 2 * nx + nu].reshape((N_CONTROL, N), order="F")
        dV = float(out[2])
        return PassResult(
            cost_before=float(out[0]),
            states_before=X0,
            states=X,
            controls=Un,
            cost=float(out[1]),
            d1=-2.0 * dV,
            d2=dV,
            min_pivot=float(out[3]),
        )
