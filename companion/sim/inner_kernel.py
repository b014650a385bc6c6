"""The world's inner loop compiled (``inner.c``), loaded with ctypes.

In Python one inner step (Euler angles, the PD loops of eq. 47–49, the mixer of eq. 50 and
the rigid body) costs ≈ 3.4 µs, 1000 times per simulated second; ``inner.c`` runs the same
operations in the same order for a whole stretch of steps (up to the next camera capture or
the end of the outer period) in one call, bit-identical to the Python code (compiled with
``-ffp-contract=off`` against the same libm; ``tests/test_sim_world.py`` compares whole
flights). It is compiled once with the system C compiler into the cache directory the
planner and tracker use (``…/companion/sim/inner_<hash>.so``, keyed by the source). Without a
compiler, or when compiling or loading fails, :func:`load_inner_kernel` returns None and the
world runs the Python code.
"""

from __future__ import annotations

import ctypes
import functools
import struct
from pathlib import Path

from companion import native
from companion.control.attitude import AttitudeSetpoint, FlightStackParams
from companion.control.mixer import RotorSpeeds
from companion.profile import GRAVITY_MPS2
from companion.sim.vehicle import Vehicle

SOURCE = Path(__file__).with_name("inner.c")
_P, _I, _D = ctypes.c_void_p, ctypes.c_int, ctypes.c_double
N_STATE, N_PAR = 21, 37  # as in inner.c


@functools.cache
def _library() -> ctypes.CDLL | None:
    lib = native.load(SOURCE, "sim")
    if lib is None:
        return None
    lib.inner_fly.argtypes = [_P, _P, _P, _I, _I, _D, _D, _D, _D]
    lib.inner_fly.restype = _I
    return lib


_STATE = struct.Struct(f"{N_STATE}d")  # the state as inner.c reads it (native doubles)
_SETPOINT = struct.Struct("7d")  # roll, pitch, yaw, collective, p, q, r
_ROTORS = struct.Struct("4d")  # the rotor command, when there is no setpoint


class InnerKernel:
    """The compiled inner loop for one vehicle and flight stack (one world, one thread).

    The buffers are ctypes arrays made once, filled and read with ``struct`` (the same
    doubles as NumPy's element assignment and ``tolist``), and ``inner_fly`` is called through
    a function object of its own without ``argtypes``: its arguments are ctypes objects made
    once (the three buffers' addresses, four doubles whose ``value`` is set per call) and two
    Python ints (passed as C ints), which ctypes passes without converting each (≈ 0.55 µs a
    call instead of ≈ 1.2 µs with ``argtypes``)."""

    def __init__(self, lib: ctypes.CDLL, vehicle: Vehicle, params: FlightStackParams,
                 gear_height_m: float, top_down_m: float) -> None:
        self._fly = lib["inner_fly"]  # (a new function object: lib.inner_fly keeps argtypes)
        self._fly.restype = _I
        v = vehicle
        mix = params.mixer
        par = [v._mass, v._kf, *v._inertia, v._lo, v._hi, 0.0, *v._drag,
               1.0 if v._drag_iso else 0.0, *v._cx, *v._cy, *v._cz, GRAVITY_MPS2,
               *params.kp, *params.kd, params.hover_rotor_speed_radps,
               1.0 if mix.configuration == "+" else 0.0, mix.rotor_speed_min_radps,
               mix.rotor_speed_max_radps, gear_height_m, top_down_m]
        if len(par) != N_PAR:
            raise AssertionError("inner.c's parameter layout changed")
        self._par = (_D * N_PAR)(*par)
        self._lo = v._lo
        self._state = (_D * N_STATE)()
        self._sp = (_D * 7)()
        self._ptr_state, self._ptr_par, self._ptr_sp = (
            ctypes.c_void_p(ctypes.addressof(a)) for a in (self._state, self._par, self._sp))
        self._dt, self._wn, self._we, self._wd = _D(), _D(), _D(), _D()

    def fly(self, v: Vehicle, sp: AttitudeSetpoint | None, rotor_cmd: RotorSpeeds, n: int,
            dt_s: float, wind_n: float, wind_e: float, wind_d: float,
            prev_bottom_m: float) -> tuple[int, float]:
        """Up to ``n`` inner steps; stops after a step that brings the gear's bottom to the top's
        level. Returns (steps done, the bottom before the last step)."""
        par = self._par
        par[5] = self._lo if v.armed else 0.0  # disarmed, the motors may spin down to 0
        par[7] = v.motor_alpha(dt_s)
        if sp is not None:
            _SETPOINT.pack_into(self._sp, 0, sp.roll_rad, sp.pitch_rad, sp.yaw_rad,
                                sp.collective_radps, sp.p_radps, sp.q_radps, sp.r_radps)
        else:
            _ROTORS.pack_into(self._sp, 0, *rotor_cmd)
        _STATE.pack_into(self._state, 0, v.pn, v.pe, v.pd, v.vn, v.ve, v.vd, v.qw, v.qx, v.qy,
                         v.qz, v.p, v.q, v.r, v.w1, v.w2, v.w3, v.w4, v.accel_n, v.accel_e,
                         v.accel_d, prev_bottom_m)
        self._dt.value, self._wn.value, self._we.value, self._wd.value = (
            dt_s, wind_n, wind_e, wind_d)
        done: int = self._fly(self._ptr_state, self._ptr_par, self._ptr_sp,
                              0 if sp is None else 1, n, self._dt, self._wn, self._we, self._wd)
        (v.pn, v.pe, v.pd, v.vn, v.ve, v.vd, v.qw, v.qx, v.qy, v.qz, v.p, v.q, v.r,
         v.w1, v.w2, v.w3, v.w4, v.accel_n, v.accel_e, v.accel_d, prev) = _STATE.unpack_from(
            self._state)
        return done, prev


def load_inner_kernel(vehicle: Vehicle, params: FlightStackParams, gear_height_m: float,
                      top_down_m: float) -> InnerKernel | None:
    """The compiled inner loop, or None when it cannot be built or loaded here."""
    lib = _library()
    return None if lib is None else InnerKernel(lib, vehicle, params, gear_height_m, top_down_m)
