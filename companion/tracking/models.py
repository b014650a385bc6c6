"""Motion models of the target: the paper's constant-speed model (eq. 2–3) and two extensions.

All three are prefixes of one state ``[X, Y, ψ, V, ω]`` (north, east in NED metres; heading
from north towards east; speed along the heading; turn rate):

- ``known_speed``      ``[X, Y, ψ]``        V is the profile's known speed, ω = 0 (eq. 2);
- ``estimated_speed``  ``[X, Y, ψ, V]``     V in the state, ω = 0;
- ``turn_rate``        ``[X, Y, ψ, V, ω]``  constant turn rate and velocity (CTRV).

The paper's state also holds Z (eq. 3). We fix Z from the known platform height instead
(docs/tracker.md): through one pixel measurement the depth is observable only through the
weak scale of the pinhole geometry, so keeping Z in the state only adds a badly conditioned
direction. The deterministic part of every model is integrated exactly; process noise is
white noise on the derivatives of X, Y (a small unmodelled velocity), ψ, V and ω.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

ModelKind = Literal["known_speed", "estimated_speed", "turn_rate"]

IX, IY, IPSI, IV, IW = 0, 1, 2, 3, 4
FULL_STATE_NAMES = ("north_m", "east_m", "heading_rad", "speed_mps", "turn_rate_radps")
_DIMENSION: dict[str, int] = {"known_speed": 3, "estimated_speed": 4, "turn_rate": 5}
_SMALL_TURN = 1e-5  # |ω·dt| below which the series form of the CTRV step is used


def ctrv_step(
    north_m: float, east_m: float, psi_rad: float, speed_mps: float, turn_radps: float, dt_s: float
) -> tuple[FloatArray, FloatArray]:
    """Exact CTRV step of the full state and its 5×5 Jacobian ∂x'/∂x (eq. 2 with ψ̇ = ω).

    With ω = 0 this is the paper's constant-speed model: X' = X + V cos ψ dt, Y' = Y + V sin ψ dt.
    """
    V, w, dt = speed_mps, turn_radps, dt_s
    s0, c0 = math.sin(psi_rad), math.cos(psi_rad)
    J = np.eye(5)
    if abs(w * dt) > _SMALL_TURN:
        psi1 = psi_rad + w * dt
        s1, c1 = math.sin(psi1), math.cos(psi1)
        ds, dc = s1 - s0, c0 - c1  # X' − X = V/ω·ds, Y' − Y = V/ω·dc
        dx, dy = V / w * ds, V / w * dc
        J[IX, IPSI] = V / w * (c1 - c0)
        J[IY, IPSI] = V / w * (s1 - s0)
        J[IX, IV] = ds / w
        J[IY, IV] = dc / w
        J[IX, IW] = V / w * dt * c1 - dx / w
        J[IY, IW] = V / w * dt * s1 - dy / w
    else:  # second-order series in ω·dt, accurate to O(V dt (ω dt)²)
        h = 0.5 * w * dt * dt
        dx = V * (dt * c0 - h * s0)
        dy = V * (dt * s0 + h * c0)
        J[IX, IPSI] = -V * (dt * s0 + h * c0)
        J[IY, IPSI] = V * (dt * c0 - h * s0)
        J[IX, IV] = dt * c0 - h * s0
        J[IY, IV] = dt * s0 + h * c0
        J[IX, IW] = -0.5 * V * dt * dt * s0
        J[IY, IW] = 0.5 * V * dt * dt * c0
    J[IPSI, IW] = dt
    x1 = np.array([north_m + dx, east_m + dy, psi_rad + w * dt, V, w])
    return x1, J


@dataclass(frozen=True)
class MotionModel:
    """One of the three target models, with its process-noise intensities.

    ``noise_density`` holds the continuous white-noise intensities of the full state's
    derivatives: m²/s for X and Y, rad²/s for ψ, m²/s³ for V, rad²/s³ for ω.
    """

    kind: ModelKind
    known_speed_mps: float
    noise_density: tuple[float, float, float, float, float]

    def __post_init__(self) -> None:
        if self.kind not in _DIMENSION:
            raise ValueError(f"unknown motion model {self.kind!r}")
        if not (math.isfinite(self.known_speed_mps) and self.known_speed_mps >= 0.0):
            raise ValueError(f"known_speed_mps must be finite and ≥ 0, got {self.known_speed_mps}")
        if len(self.noise_density) != 5 or not all(
            math.isfinite(q) and q >= 0.0 for q in self.noise_density
        ):
            raise ValueError(f"noise_density must be 5 finite values ≥ 0, got {self.noise_density}")

    @property
    def n(self) -> int:
        return _DIMENSION[self.kind]

    @property
    def state_names(self) -> tuple[str, ...]:
        return FULL_STATE_NAMES[: self.n]

    def speed(self, x: FloatArray) -> float:
        return float(x[IV]) if self.n > IV else self.known_speed_mps

    def turn_rate(self, x: FloatArray) -> float:
        return float(x[IW]) if self.n > IW else 0.0

    def step(self, x: FloatArray, dt_s: float) -> tuple[FloatArray, FloatArray]:
        """x' = f(x, dt) and F = ∂f/∂x, both for this model's state (eq. 2)."""
        x_full, J = ctrv_step(
            float(x[IX]), float(x[IY]), float(x[IPSI]), self.speed(x), self.turn_rate(x), dt_s
        )
        n = self.n
        return x_full[:n], J[:n, :n]

    def continuous_jacobian(self, x: FloatArray) -> FloatArray:
        """A = ∂ẋ/∂x of ẋ = [V cos ψ, V sin ψ, ω, 0, 0], for this model's state."""
        n = self.n
        A = np.zeros((n, n))
        psi, V = float(x[IPSI]), self.speed(x)
        A[IX, IPSI] = -V * math.sin(psi)
        A[IY, IPSI] = V * math.cos(psi)
        if n > IV:
            A[IX, IV] = math.cos(psi)
            A[IY, IV] = math.sin(psi)
        if n > IW:
            A[IPSI, IW] = 1.0
        return A

    def process_noise(self, x: FloatArray, dt_s: float) -> FloatArray:
        """Q(dt) = ∫₀^dt (I + Aτ) M (I + Aτ)ᵀ dτ, M = diag(noise_density): symmetric PSD.

        = M dt + (AM + MAᵀ) dt²/2 + A M Aᵀ dt³/3. The first-order transition inside the
        integral is the usual discrete white-noise approximation; it couples the heading and
        speed noise into the position. Written out (A is sparse) because it runs per frame.
        """
        dt = abs(dt_s)
        n = self.n
        qx, qy, qpsi, qv, qw = self.noise_density
        psi, V = float(x[IPSI]), self.speed(x)
        s, c = math.sin(psi), math.cos(psi)
        d2, d3 = 0.5 * dt * dt, dt**3 / 3.0
        Q = np.zeros((n, n))
        # A: Ẋ row (−V s, c) on (ψ, V); Ẏ row (V c, s) on (ψ, V); ψ̇ row 1 on ω
        a_xp, a_yp = -V * s, V * c
        Q[IX, IX] = qx * dt + d3 * a_xp * a_xp * qpsi
        Q[IY, IY] = qy * dt + d3 * a_yp * a_yp * qpsi
        Q[IX, IY] = Q[IY, IX] = d3 * a_xp * a_yp * qpsi
        Q[IPSI, IPSI] = qpsi * dt
        Q[IX, IPSI] = Q[IPSI, IX] = d2 * a_xp * qpsi
        Q[IY, IPSI] = Q[IPSI, IY] = d2 * a_yp * qpsi
        if n > IV:
            Q[IX, IX] += d3 * c * c * qv
            Q[IY, IY] += d3 * s * s * qv
            Q[IX, IY] += d3 * c * s * qv
            Q[IY, IX] = Q[IX, IY]
            Q[IV, IV] = qv * dt
            Q[IX, IV] = Q[IV, IX] = d2 * c * qv
            Q[IY, IV] = Q[IV, IY] = d2 * s * qv
        if n > IW:
            Q[IPSI, IPSI] += d3 * qw
            Q[IW, IW] = qw * dt
            Q[IPSI, IW] = Q[IW, IPSI] = d2 * qw
        return Q

    def process_noise_reference(self, x: FloatArray, dt_s: float) -> FloatArray:
        """The same Q from the matrix formula (a plain reference for the tests)."""
        dt = abs(dt_s)
        M = np.diag(self.noise_density[: self.n])
        A = self.continuous_jacobian(x)
        AM = A @ M
        return dt * M + 0.5 * dt * dt * (AM + AM.T) + (dt**3 / 3.0) * (AM @ A.T)

    def normalise(self, x: FloatArray, P: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Wrap ψ to [-π, π) and keep V ≥ 0 (a negative speed is the same motion at ψ + π).

        Changes and returns the arrays it is given.
        """
        psi = float(x[IPSI])
        if self.n > IV and x[IV] < 0.0:
            x[IV] = -x[IV]
            psi += math.pi
            J = np.ones(self.n)
            J[IV] = -1.0
            P = P * np.outer(J, J)
        if not -math.pi <= psi < math.pi:
            psi = (psi + math.pi) % (2.0 * math.pi) - math.pi
        x[IPSI] = psi
        return x, P
