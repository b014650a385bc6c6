"""The compiled fast path of the target EKF (``kernel.c``), loaded with ctypes.

For states of 3–6 numbers a numpy call (≈ 0.7 µs) costs far more than its arithmetic; one
frame's prediction, measurement, gating (eq. 2, 4, 8–13) and update (eq. 5–7) of a filter are
two C calls here instead of ≈ 40 numpy calls, and the buffer of unassigned candidates (pad-plane
points, support, eviction, the new-track line search of ``EKFBank._buffer`` / ``_try_start``)
two more per frame. ``kernel.c`` is compiled once with the system C compiler
(``gcc -O2 -ffp-contract=off -shared -fPIC``) into the cache directory the planner uses
(``…/companion/tracker/kernel_<hash>.so``, keyed by the source) and loaded with ctypes. Without
a compiler, or when compiling or loading fails, :func:`load_kernel` returns None and the bank
runs the numpy reference (``ekf.py``, ``bank.py``); ``tests/test_tracking_kernel.py`` checks
that both agree to 1e-9.

:class:`EKFKernel` keeps its own scratch arrays (their addresses are passed to C), so one
instance serves one bank, from one thread.
"""

from __future__ import annotations

import ctypes
import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from companion import native
from companion.tracking.models import MotionModel

FloatArray = NDArray[np.float64]

SOURCE = Path(__file__).with_name("kernel.c")
_P, _I, _D = ctypes.c_void_p, ctypes.c_int, ctypes.c_double
MAX_BUFFER, MAX_SEEDS = 512, 8  # as in kernel.c
_NX = 6  # the largest state: x at [0, 6), P at [6, 42) of the scratch arrays
_XP = _NX + _NX * _NX
_OFF_P, _OFF_MEAS = 8 * _NX, 8 * _XP  # byte offsets of P and of meas


@functools.cache
def _library() -> ctypes.CDLL | None:
    lib = native.load(SOURCE, "tracker")
    if lib is None:
        return None
    lib.tracker_prior.argtypes = [_I, _P, _P, _P, _D, _P, _P]
    lib.tracker_gate.argtypes = [_I, _P, _P, _P, _D, _P, _P, _I, _P, _P, _P, _P]
    lib.tracker_update.argtypes = [_I, _P, _P, _D, _D, _P, _P, _P, _P]
    lib.tracker_buffer.argtypes = [_I, _P, _P, _D, _D, _D, _I, _I, _I, _I, _D, _P, _P, _P, _P]
    lib.tracker_plane.argtypes = [_I, _P, _P, _D, _D, _I, _P, _P, _P, _P, _P]
    for f in (lib.tracker_prior, lib.tracker_gate, lib.tracker_update, lib.tracker_buffer,
              lib.tracker_plane):
        f.restype = _I
    return lib


@dataclass(frozen=True)
class Gate:
    """One filter's prior at a frame and its measurement: h(x⁻), H's X, Y columns, S⁻¹ and
    Z of every candidate (eq. 4, 8–13)."""

    x: FloatArray  # (n,) x⁻
    P: FloatArray  # (n, n) P⁻
    meas: FloatArray  # (9,) u, v, H[0, 0], H[0, 1], H[1, 0], H[1, 1], S⁻¹ a, b, d
    d2: FloatArray  # (m,) Z = rᵀ S⁻¹ r of every candidate


class EKFKernel:
    """The C functions with scratch buffers for one bank's model and measurement noise.

    The addresses of the scratch arrays are taken once (``ndarray.ctypes`` costs ≈ 1 µs a
    call); results are copied out of them.
    """

    def __init__(self, lib: ctypes.CDLL, model: MotionModel, R: FloatArray) -> None:
        self._lib = lib
        self.n = model.n
        self._model = np.array([model.known_speed_mps, *model.noise_density,
                                model.accel_noise_density, model.accel_decay_s], dtype=np.float64)
        self._R = np.ascontiguousarray(R, dtype=np.float64).reshape(4).copy()
        self._in = np.zeros(_XP)  # x (6), P (36)
        self._out = np.zeros(_XP + 9)  # x (6), P (36), meas (9)
        self._upd = np.zeros(_XP)  # x (6), P (36)
        self._frame = np.zeros(20)
        self._frame[17:20] = self._R[0], self._R[1], self._R[3]
        self._zs = np.zeros(0)
        self._d2 = np.zeros(0)
        self._m = 0
        self._ptr_in, self._ptr_out, self._ptr_upd = (a.ctypes.data for a in (self._in, self._out,
                                                                              self._upd))
        self._ptr_model, self._ptr_frame, self._ptr_R = (a.ctypes.data for a in (
            self._model, self._frame, self._R))
        self._ptr_zs = self._ptr_d2 = 0
        self._ints = np.zeros(3 * MAX_BUFFER + 2, dtype=np.intc)  # score, order, best, n_best, n_ok
        self._bt = np.zeros(MAX_BUFFER)
        self._bz = np.zeros(MAX_BUFFER, dtype=np.complex128)
        self._ptr_bt, self._ptr_bz = self._bt.ctypes.data, self._bz.ctypes.data
        self._ptr_ints = self._ints.ctypes.data

    def set_noise(self, R: FloatArray) -> None:
        """The measurement noise R (2×2) of the following :meth:`gate` and :meth:`update` calls."""
        r = np.asarray(R, dtype=np.float64).reshape(4).tolist()  # (floats: fewer NumPy calls)
        self._R[:] = r
        self._frame[17:20] = r[0], r[1], r[3]

    def set_frame(self, L_ci: FloatArray, origin_ned_m: FloatArray, pad_down_m: float,
                  fx: float, fy: float, cx: float, cy: float, zs: FloatArray) -> None:
        """The camera's pose and intrinsics and the candidates' pixels ``zs`` (m, 2) for the
        following :meth:`gate` calls."""
        # one assignment of plain floats instead of three of arrays and scalars
        self._frame[0:17] = [*L_ci.reshape(9).tolist(), *np.asarray(origin_ned_m).tolist(),
                             pad_down_m, fx, fy, cx, cy]
        m = zs.shape[0]
        if self._zs.shape[0] < 2 * m:
            self._zs, self._d2 = np.zeros(2 * m), np.zeros(m)
            self._ptr_zs, self._ptr_d2 = self._zs.ctypes.data, self._d2.ctypes.data
        self._zs[: 2 * m] = zs.reshape(2 * m)
        self._m = m

    def _load(self, x: FloatArray, P: FloatArray) -> None:
        n = self.n
        self._in[:n] = x
        self._in[_NX:_NX + n * n] = P.reshape(n * n)

    def _result(self, buf: FloatArray) -> tuple[FloatArray, FloatArray]:
        n = self.n
        return buf[:n].copy(), buf[_NX:_NX + n * n].reshape(n, n).copy()

    def prior(self, x: FloatArray, P: FloatArray, dt_s: float) -> tuple[FloatArray, FloatArray]:
        """x⁻, P⁻ after ``dt_s`` (eq. 2, P⁻ = F P Fᵀ + Q; no Q backwards)."""
        self._run_prior(x, P, dt_s)
        return self._result(self._out)

    def _run_prior(self, x: FloatArray, P: FloatArray, dt_s: float) -> None:
        self._load(x, P)
        p_in, p_out = self._ptr_in, self._ptr_out
        self._lib.tracker_prior(self.n, self._ptr_model, p_in, p_in + _OFF_P, dt_s, p_out,
                                p_out + _OFF_P)

    def prior_state(self, x: FloatArray, P: FloatArray, dt_s: float) -> list[float]:
        """:meth:`prior`'s x⁻ alone, as Python floats."""
        self._run_prior(x, P, dt_s)
        return self._out[:self.n].tolist()

    def prior_parts(self, x: FloatArray, P: FloatArray, dt_s: float
                    ) -> tuple[list[float], list[float], FloatArray]:
        """:meth:`prior` as an estimate needs it: x⁻ and P⁻'s first n + 2 numbers (row-major:
        P[0, 0], P[0, 1], …, P[1, 0], P[1, 1]) as Python floats, and the symmetrised
        ½ (P⁻ + P⁻ᵀ), a fresh array (the same doubles, two copies fewer)."""
        self._run_prior(x, P, dt_s)
        n = self.n
        P_p = self._out[_NX:_NX + n * n].reshape(n, n)
        cov = P_p + P_p.T
        cov *= 0.5
        return self._out[:n].tolist(), self._out[_NX:_NX + n + 2].tolist(), cov

    def gate(self, x: FloatArray, P: FloatArray, dt_s: float) -> tuple[int, Gate]:
        """Prior, measurement and Z of the candidates at the frame of :meth:`set_frame`:
        status 0, 1 (the pad is not in front of the camera) or 2 (S is not positive
        definite), and the results (``meas`` and ``d2`` meaningful only with status 0)."""
        self._load(x, P)
        p_in, p_out = self._ptr_in, self._ptr_out
        status = self._lib.tracker_gate(self.n, self._ptr_model, p_in, p_in + _OFF_P, dt_s,
                                        self._ptr_frame, self._ptr_zs, self._m, p_out,
                                        p_out + _OFF_P, p_out + _OFF_MEAS, self._ptr_d2)
        x_p, P_p = self._result(self._out)
        return status, Gate(x_p, P_p, self._out[_XP:_XP + 9].copy(), self._d2[: self._m].copy())

    def update(self, g: Gate, r0: float, r1: float) -> tuple[FloatArray, FloatArray] | None:
        """x, P after one measurement (eq. 5–7, Joseph form, normalised), None when refused."""
        self._load(g.x, g.P)
        self._out[_XP:_XP + 9] = g.meas
        p_in, p_up = self._ptr_in, self._ptr_upd
        status = self._lib.tracker_update(self.n, p_in, p_in + _OFF_P, r0, r1,
                                          self._ptr_out + _OFF_MEAS, self._ptr_R, p_up,
                                          p_up + _OFF_P)
        return self._result(self._upd) if status == 0 else None


    def buffer(self, t_buf: FloatArray, z_buf: NDArray[np.complex128], uv: FloatArray,
               t_s: float, window_s: float, tol_m: float, max_speed_mps: float,
               max_buffered: int, search: bool, need: int, max_seeds: int, rate_hz: float
               ) -> tuple[int, FloatArray, NDArray[np.complex128], list[int]] | None:
        """``EKFBank._buffer`` and ``_try_start`` at the frame of :meth:`set_frame` (an
        undistorted camera): the pixels ``uv`` (m, 2) onto the pad plane, the buffer
        (``t_buf``, ``z_buf``) cut to the window, the new points' support, eviction and, with
        ``search``, the new-track line search. Returns the number of candidates that met the
        plane (0: the buffer is unchanged), the new buffer, and the best line's points
        (indices into it, ascending; empty for none); None when too large for C."""
        N_old, m = t_buf.shape[0], uv.shape[0]
        if N_old + m > MAX_BUFFER or not 1 <= max_seeds <= MAX_SEEDS:
            return None
        p = self._ptr_ints
        size = ctypes.sizeof(ctypes.c_int)
        uv = np.ascontiguousarray(uv, dtype=np.float64)
        N = self._lib.tracker_plane(m, uv.ctypes.data, self._ptr_frame, t_s, t_s - window_s,
                                    N_old, t_buf.ctypes.data, z_buf.ctypes.data, self._ptr_bt,
                                    self._ptr_bz, p + (3 * MAX_BUFFER + 1) * size)
        n_ok = int(self._ints[3 * MAX_BUFFER + 1])
        if n_ok == 0:
            return 0, t_buf, z_buf, []
        kept = self._lib.tracker_buffer(N, self._ptr_bt, self._ptr_bz, t_s, tol_m,
                                        max_speed_mps, max_buffered, int(search), need,
                                        max_seeds, rate_hz, p, p + MAX_BUFFER * size,
                                        p + 2 * MAX_BUFFER * size, p + 3 * MAX_BUFFER * size)
        n_best = int(self._ints[3 * MAX_BUFFER])
        return (n_ok, self._bt[:kept].copy(), self._bz[:kept].copy(),
                self._ints[2 * MAX_BUFFER: 2 * MAX_BUFFER + n_best].tolist())


def load_kernel(model: MotionModel, R: FloatArray) -> EKFKernel | None:
    """The compiled kernel for this model, or None when it cannot be built here."""
    lib = _library()
    return None if lib is None else EKFKernel(lib, model, R)
