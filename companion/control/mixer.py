"""Rotor layouts and the mixer (eq. 50), shared by the product and the simulated airframe.

A layout is the geometry of the four rotors: each rotor's position in the body frame (FRD) in
units of the arm length, and the sign of the yaw reaction torque it produces about body z
(down). The mixer's coefficients are *derived* from that table, and the simulated vehicle
computes its torques from the same table, so mixer and plant cannot disagree on a sign.

"+" (the paper's GTQ-Mini, eq. 50): rotor 1 front (+x), 2 right (+y), 3 back, 4 left; rotors
2 and 4 give +k_M ω² about body z, rotors 1 and 3 give −k_M ω².

"x" (PX4's quad-x numbering): rotor 1 front-right, 2 back-left, 3 front-left, 4 back-right;
rotors 1 and 2 spin counter-clockwise seen from above and give +k_M ω² about body z (down),
rotors 3 and 4 give −k_M ω². Its roll and pitch coefficients are ±√2/2, so a Δω_φ or Δω_θ
gives the same torque as in "+" with the same arm length (PX4's quad_x mixer uses the same
0.707 scaling).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, NamedTuple


class RotorSpeeds(NamedTuple):
    """Four rotor speeds in rad/s, in the layout's rotor order (1..4)."""

    w1: float
    w2: float
    w3: float
    w4: float


@dataclass(frozen=True)
class Rotor:
    """One rotor: position in FRD in arm lengths, and the sign of its yaw reaction torque."""

    x: float
    y: float
    yaw_sign: float


_H = math.sqrt(0.5)

LAYOUTS: dict[str, tuple[Rotor, Rotor, Rotor, Rotor]] = {
    "+": (Rotor(1.0, 0.0, -1.0), Rotor(0.0, 1.0, 1.0), Rotor(-1.0, 0.0, -1.0), Rotor(0.0, -1.0, 1.0)),
    "x": (Rotor(_H, _H, 1.0), Rotor(-_H, -_H, 1.0), Rotor(_H, -_H, -1.0), Rotor(-_H, _H, -1.0)),
}


@dataclass(frozen=True)
class Mixer:
    """Eq. (50) generalised: ω_i = Ω + c_φ,i Δω_φ + c_θ,i Δω_θ + c_ψ,i Δω_ψ, clamped.

    A rotor at body (x, y) with thrust T along −z gives the moment (−y T, x T, 0), so the roll
    coefficient is −y, the pitch coefficient x and the yaw coefficient the reaction sign.
    For "+" this is exactly the paper's matrix [[1 0 1 −1], [1 −1 0 1], [1 0 −1 −1], [1 1 0 1]].
    """

    configuration: Literal["+", "x"]
    rotor_speed_min_radps: float
    rotor_speed_max_radps: float

    def coefficients(self) -> tuple[tuple[float, float, float], ...]:
        """(roll, pitch, yaw) coefficient of each rotor."""
        return tuple((-r.y, r.x, r.yaw_sign) for r in LAYOUTS[self.configuration])

    def mix(self, omega_radps: float, d_roll: float, d_pitch: float, d_yaw: float) -> RotorSpeeds:
        """Rotor speed commands from Ω = ω_h + Δω_F and the attitude deviations (eq. 50)."""
        lo, hi = self.rotor_speed_min_radps, self.rotor_speed_max_radps
        if self.configuration == "+":
            w1 = omega_radps + d_pitch - d_yaw
            w2 = omega_radps - d_roll + d_yaw
            w3 = omega_radps - d_pitch - d_yaw
            w4 = omega_radps + d_roll + d_yaw
        else:
            hr, hp = _H * d_roll, _H * d_pitch
            w1 = omega_radps - hr + hp + d_yaw
            w2 = omega_radps + hr - hp + d_yaw
            w3 = omega_radps + hr + hp - d_yaw
            w4 = omega_radps - hr - hp - d_yaw
        # a NaN command goes to the minimum: nothing non-finite reaches a motor
        return RotorSpeeds(
            w1 if lo <= w1 <= hi else (hi if w1 > hi else lo),
            w2 if lo <= w2 <= hi else (hi if w2 > hi else lo),
            w3 if lo <= w3 <= hi else (hi if w3 > hi else lo),
            w4 if lo <= w4 <= hi else (hi if w4 > hi else lo),
        )
