"""The paper's flight stack for a custom airframe: acceleration → attitude → rotor speeds.

Pure, scalar (Python floats and ``math``) so the same code runs in the product's
custom-airframe mode and in the simulator's 1000 Hz inner loop at a few microseconds a step.

- :func:`attitude_from_accel`: eq. (41)–(46) derived for NED/FRD. With small angles the thrust
  tilt gives a_N = −g(θ cosψ + φ sinψ), a_E = −g(θ sinψ − φ cosψ), so
  θ_d = −(a_N cosψ + a_E sinψ)/g and φ_d = (−a_N sinψ + a_E cosψ)/g, and the collective is
  Δω_F = −m a_D / (8 k_F ω_h) (eq. 43/46; a_D the commanded down acceleration, 0 = hover).
  ``exact=True`` solves the same map without small angles (thrust direction and magnitude).
- :class:`AttitudeController`: the PD loops (eq. 47–49) in rotor-speed units and the mixer
  (eq. 50, :mod:`companion.control.mixer`).
- :func:`accel_from_pva`: a position/velocity/acceleration setpoint mode, a PD on the position
  and velocity errors plus the acceleration feed-forward, like an autopilot's offboard
  position loop (gains ``control.pva_kp``, ``control.pva_kd``).

The setpoints themselves are :class:`companion.control.setpoint.Setpoint` (ACCELERATION or PVA).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from companion.control.mixer import Mixer, RotorSpeeds
from companion.frozen import positional_builder
from companion.geometry import wrap_angle
from companion.profile import GRAVITY_MPS2, Profile

FloatArray = NDArray[np.float64]


class Euler(NamedTuple):
    """ZYX Euler angles in radians."""

    roll_rad: float
    pitch_rad: float
    yaw_rad: float


def euler_from_quat(w: float, x: float, y: float, z: float) -> Euler:
    """ZYX Euler angles of the unit quaternion q_world_body (scalar twin of geometry.quat_to_euler)."""
    s = 2.0 * (w * y - x * z)  # −R[2, 0]
    pitch = math.asin(1.0 if s > 1.0 else (-1.0 if s < -1.0 else s))
    roll = math.atan2(2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y))
    yaw = math.atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z))
    return Euler(roll, pitch, yaw)


@dataclass(frozen=True)
class AttitudeSetpoint:
    """Desired roll, pitch, yaw (ZYX, rad), collective Δω_F (rad/s) and body-rate feed-forward."""

    roll_rad: float
    pitch_rad: float
    yaw_rad: float
    collective_radps: float
    p_radps: float = 0.0
    q_radps: float = 0.0
    r_radps: float = 0.0


@dataclass(frozen=True)
class FlightStackParams:
    """What the flight stack needs from the profile, as plain floats (built once)."""

    mass_kg: float
    k_f_n_per_rad2ps2: float
    hover_rotor_speed_radps: float
    max_tilt_rad: float
    kp: tuple[float, float, float]
    kd: tuple[float, float, float]
    pva_kp: tuple[float, float, float]
    pva_kd: tuple[float, float, float]
    mixer: Mixer

    @staticmethod
    def from_profile(profile: Profile) -> FlightStackParams:
        af, c = profile.airframe, profile.control
        return FlightStackParams(
            mass_kg=af.mass_kg,
            k_f_n_per_rad2ps2=af.k_f_n_per_rad2ps2,
            hover_rotor_speed_radps=af.hover_rotor_speed_radps,
            max_tilt_rad=math.radians(profile.safety.max_tilt_deg),
            kp=c.attitude_kp,
            kd=c.attitude_kd,
            pva_kp=c.pva_kp,
            pva_kd=c.pva_kd,
            mixer=Mixer(af.configuration, af.rotor_speed_min_radps, af.rotor_speed_max_radps),
        )


MAX_COMMAND_MPS2 = 1000.0  # about 100 g: anything beyond is a bug upstream, not a manoeuvre


def _sane(v: float) -> float:
    """A command component: non-finite → 0, clipped to ±MAX_COMMAND_MPS2 (no overflow below)."""
    if not math.isfinite(v):
        return 0.0
    return max(-MAX_COMMAND_MPS2, min(MAX_COMMAND_MPS2, v))


def attitude_from_accel(
    params: FlightStackParams,
    a_n_mps2: float,
    a_e_mps2: float,
    a_d_mps2: float,
    yaw_rad: float,
    *,
    exact: bool = False,
) -> AttitudeSetpoint:
    """Desired attitude and collective for a commanded NED acceleration (eq. 41–46).

    The tilt is clamped to the profile's ``safety.max_tilt_deg`` keeping the direction of the
    horizontal acceleration. A non-finite component is treated as zero (hover), and components
    are clipped to ±``MAX_COMMAND_MPS2``, so the result is always finite.
    """
    # _sane of each component; the common case (strictly within: the number itself) inline
    m = MAX_COMMAND_MPS2
    a_n = a_n_mps2 if -m < a_n_mps2 < m else _sane(a_n_mps2)
    a_e = a_e_mps2 if -m < a_e_mps2 < m else _sane(a_e_mps2)
    a_d = a_d_mps2 if -m < a_d_mps2 < m else _sane(a_d_mps2)
    yaw = yaw_rad if math.isfinite(yaw_rad) else 0.0
    g = GRAVITY_MPS2
    c, s = math.cos(yaw), math.sin(yaw)
    max_tilt = params.max_tilt_rad
    w_h = params.hover_rotor_speed_radps
    if not exact:
        theta = -(a_n * c + a_e * s) / g  # eq. (45), NED/FRD
        phi = (-a_n * s + a_e * c) / g  # eq. (44), NED/FRD
        tilt = math.hypot(phi, theta)
        if tilt > max_tilt:
            phi, theta = phi * max_tilt / tilt, theta * max_tilt / tilt
        d_w_f = -params.mass_kg * a_d / (8.0 * params.k_f_n_per_rad2ps2 * w_h)  # eq. (46)
        return _setpoint(phi, theta, yaw, d_w_f)
    # exact: thrust T along −z_body with T·R e3 = m (g e3 − a); b = R_z(−ψ)(g e3 − a)
    fx = -(a_n * c + a_e * s)
    fy = -(-a_n * s + a_e * c)
    fz = max(g - a_d, 0.05 * g)  # never ask for downward thrust
    horiz = math.hypot(fx, fy)
    max_horiz = fz * math.tan(max_tilt)
    if horiz > max_horiz:
        fx, fy = fx * max_horiz / horiz, fy * max_horiz / horiz
    norm = math.sqrt(fx * fx + fy * fy + fz * fz)
    theta = math.atan2(fx, fz)
    phi = math.asin(-fy / norm)
    thrust_n = params.mass_kg * norm
    w_total = math.sqrt(thrust_n / (4.0 * params.k_f_n_per_rad2ps2))
    return _setpoint(phi, theta, yaw, w_total - w_h)


_build_attitude = positional_builder(AttitudeSetpoint)


def _setpoint(roll_rad: float, pitch_rad: float, yaw_rad: float,
              collective_radps: float) -> AttitudeSetpoint:
    """``AttitudeSetpoint(roll, pitch, yaw, collective)``, the rates at their defaults, built
    without the frozen dataclass's ``__init__`` (1000 Hz in the Python inner loop)."""
    return _build_attitude(roll_rad, pitch_rad, yaw_rad, collective_radps, 0.0, 0.0, 0.0)


def accel_from_pva(
    params: FlightStackParams,
    pos_sp_ned_m: FloatArray,
    vel_sp_ned_mps: FloatArray,
    accel_ff_ned_mps2: FloatArray,
    pos_ned_m: FloatArray,
    vel_ned_mps: FloatArray,
) -> FloatArray:
    """a = a_ff + K_p (p_sp − p) + K_d (v_sp − v), per NED axis; a non-finite axis gives 0."""
    with np.errstate(over="ignore", invalid="ignore"):  # overflow → inf → 0 below
        a = (
            np.asarray(accel_ff_ned_mps2, dtype=np.float64)
            + np.asarray(params.pva_kp) * (np.asarray(pos_sp_ned_m) - pos_ned_m)
            + np.asarray(params.pva_kd) * (np.asarray(vel_sp_ned_mps) - vel_ned_mps)
        )
    return np.where(np.isfinite(a), a, 0.0)


class AttitudeController:
    """PD attitude loops (eq. 47–49) and the mixer (eq. 50)."""

    __slots__ = ("_kd", "_kp", "_mixer", "_w_h")

    def __init__(self, params: FlightStackParams) -> None:
        self._kp = params.kp
        self._kd = params.kd
        self._mixer = params.mixer
        self._w_h = params.hover_rotor_speed_radps

    def rotor_speeds(
        self,
        sp: AttitudeSetpoint,
        roll_rad: float,
        pitch_rad: float,
        yaw_rad: float,
        p_radps: float,
        q_radps: float,
        r_radps: float,
    ) -> RotorSpeeds:
        kp, kd = self._kp, self._kd
        d_roll = kp[0] * (sp.roll_rad - roll_rad) + kd[0] * (sp.p_radps - p_radps)  # eq. (47)
        d_pitch = kp[1] * (sp.pitch_rad - pitch_rad) + kd[1] * (sp.q_radps - q_radps)  # eq. (48)
        e_yaw = sp.yaw_rad - yaw_rad
        if not -math.pi <= e_yaw < math.pi:
            e_yaw = wrap_angle(e_yaw)
        d_yaw = kp[2] * e_yaw + kd[2] * (sp.r_radps - r_radps)  # eq. (49)
        return self._mixer.mix(self._w_h + sp.collective_radps, d_roll, d_pitch, d_yaw)  # eq. (50)
