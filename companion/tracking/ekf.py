"""The target EKF: the paper's filter (eq. 2–13) over one of the motion models.

The filter is a tiny interface the bank composes (STYLE 8): ``x``, ``P``, ``t_s``,
``prior(t)`` (the predicted state and covariance, without changing the filter),
``measure(...)`` (predicted pixel, H and innovation covariance S, eq. 8–12) and ``update(...)``
(eq. 5–7, Joseph form). The filter keeps its state at the time of its last measurement; the
bank predicts it forward for outputs (eq. 20), so a frame that arrives late (camera latency)
is still applied at its capture time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.geometry import PinholeCamera
from companion.tracking.models import IPSI, IX, IY, MotionModel
from companion.tracking.pose_history import FramePose

FloatArray = NDArray[np.float64]

MIN_DEPTH_M = 0.05  # a pad closer to the camera plane than this is not measurable


@dataclass(frozen=True)
class PixelPrediction:
    """h(x̂) and its linearisation at one state and one vehicle pose (eq. 4, 8–10)."""

    uv_px: FloatArray  # (2,)
    H: FloatArray  # (2, n)
    p_cam_m: FloatArray  # (3,) the pad centre in the camera frame


@dataclass(frozen=True)
class FrameGeometry:
    """The camera's pose in the world at one frame: L_ci and the camera centre (NED)."""

    L_ci: FloatArray  # (3, 3) world → camera, (R_world_body R_body_cam)ᵀ
    origin_ned_m: FloatArray  # (3,)
    distorted: bool  # the camera has lens distortion

    @staticmethod
    def of(camera: PinholeCamera, pose: FramePose, distorted: bool | None = None) -> FrameGeometry:
        """``distorted``: ``camera.has_distortion`` when the caller keeps it (≈ 3 µs a call)."""
        return FrameGeometry(
            L_ci=camera.R_world_cam(pose.R_world_body).T,
            origin_ned_m=camera.cam_position_world(pose.pos_ned_m, pose.R_world_body),
            distorted=camera.has_distortion if distorted is None else distorted,
        )

    def rays_ned(self, camera: PinholeCamera, uv: FloatArray) -> FloatArray:
        """Unit-depth rays (m, 3) in NED through pixels (m, 2): L_ic [x_n, y_n, 1]."""
        if self.distorted:
            return camera.ray_cam(uv) @ self.L_ci
        L = self.L_ci
        xn = (uv - (camera.cx, camera.cy)) / (camera.fx, camera.fy)
        return xn @ L[:2] + L[2]


def predict_pixel(
    camera: PinholeCamera, x: FloatArray, pad_down_m: float, frame: FrameGeometry
) -> PixelPrediction | None:
    """Project the pad centre [X, Y, pad_down] of state x through the camera (eq. 4).

    H = ∂z/∂r_c · ∂r_c/∂r_i · ∂r_i/∂x (eq. 8): the pinhole (with distortion) Jacobian, then
    L_ci, then the selection of X and Y (Z is the known height; ψ, V, ω do not enter the
    measurement). None when the pad is not in front of the camera.
    """
    L = frame.L_ci
    d = np.array([x[IX], x[IY], pad_down_m]) - frame.origin_ned_m
    p_cam = L @ d  # r_c = L_ci (r_i − r_cam)
    z = float(p_cam[2])
    if not z > MIN_DEPTH_M:
        return None
    H = np.zeros((2, x.shape[0]))
    if frame.distorted:
        uv = camera.project(p_cam)
        H[:, :2] = camera.project_jacobian(p_cam) @ L[:, :2]
        return PixelPrediction(uv, H, p_cam)
    # eq. (4) in OpenCV's convention (READING.md): u = fx x/z + cx, v = fy y/z + cy
    xc, yc = float(p_cam[0]), float(p_cam[1])
    fx_z, fy_z = camera.fx / z, camera.fy / z
    uv = np.array([fx_z * xc + camera.cx, fy_z * yc + camera.cy])
    # eq. (9)–(10), corrected: ∂u/∂r_c = fx/z (1, 0, −x/z), ∂v/∂r_c = fy/z (0, 1, −y/z)
    xn, yn = xc / z, yc / z
    H[0, :2] = fx_z * (L[0, :2] - xn * L[2, :2])
    H[1, :2] = fy_z * (L[1, :2] - yn * L[2, :2])
    return PixelPrediction(uv, H, p_cam)


def inv2(S: FloatArray) -> FloatArray | None:
    """Inverse of a symmetric 2×2 matrix, None unless it is positive definite."""
    a, b, d = float(S[0, 0]), float(S[0, 1]), float(S[1, 1])
    det = a * d - b * b
    if not (a > 0.0 and det > 0.0 and math.isfinite(det)):
        return None
    return np.array([[d, -b], [-b, a]]) / det


class TargetEKF:
    """One EKF over a :class:`MotionModel`; state x (n,), covariance P (n, n) at ``t_s``."""

    def __init__(self, model: MotionModel, x0: FloatArray, P0: FloatArray, t_s: float) -> None:
        x0 = np.array(x0, dtype=np.float64)
        P0 = np.array(P0, dtype=np.float64)
        n = model.n
        if x0.shape != (n,) or P0.shape != (n, n):
            raise ValueError(f"{model.kind}: x0 must be ({n},) and P0 ({n}, {n}), got "
                             f"{x0.shape} and {P0.shape}")
        if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(P0)) and math.isfinite(t_s)):
            raise ValueError("x0, P0 and t_s must be finite")
        P0 = 0.5 * (P0 + P0.T)
        try:
            np.linalg.cholesky(P0)
        except np.linalg.LinAlgError as e:
            raise ValueError("P0 must be positive definite") from e
        self.model = model
        self.x, self.P = model.normalise(x0, P0)
        self.t_s = float(t_s)

    def prior(self, t_s: float) -> tuple[FloatArray, FloatArray]:
        """x⁻, P⁻ at ``t_s`` (eq. 2 and P⁻ = F P Fᵀ + Q), without changing the filter.

        Prediction backwards in time (t_s < self.t_s) is deterministic (no Q).
        """
        dt = t_s - self.t_s
        if dt == 0.0:
            return self.x, self.P
        x, F = self.model.step(self.x, dt)
        P = F @ self.P @ F.T
        if dt > 0.0:
            P += self.model.process_noise(self.x, dt)
        return x, P

    def accept(self, t_s: float, x: FloatArray, P: FloatArray) -> bool:
        """Take a state from the compiled update (``kernel.py``), which has already checked it
        (finite, positive definite, normalised) as :meth:`update` does."""
        self.x, self.P, self.t_s = x, P, float(t_s)
        return True

    def innovation_covariance(self, H: FloatArray, P: FloatArray, R: FloatArray) -> FloatArray:
        """S = H P⁻ Hᵀ + R (eq. 12)."""
        return H @ P @ H.T + R

    def update(
        self,
        t_s: float,
        x_prior: FloatArray,
        P_prior: FloatArray,
        residual: FloatArray,
        H: FloatArray,
        R: FloatArray,
        S_inv: FloatArray,
    ) -> bool:
        """Apply one measurement (eq. 5–7) at ``t_s``; False (filter unchanged) if the result
        would not be finite or positive definite.

        ``residual`` = z − h(x⁻) is computed with the nonlinear h, as the paper does.
        """
        if not all(math.isfinite(float(v)) for v in residual):
            return False
        PHt = P_prior @ H.T
        K = PHt @ S_inv  # eq. (5)
        x = x_prior + K @ residual  # eq. (6)
        # eq. (7) in Joseph form, (I − KH) P⁻ (I − KH)ᵀ + K R Kᵀ, expanded with
        # A = (I − KH) P⁻ = P⁻ − K (P⁻Hᵀ)ᵀ so that no n×n identity is built
        A = P_prior - K @ PHt.T
        P = A - (A @ H.T) @ K.T + K @ R @ K.T
        P = 0.5 * (P + P.T)
        # NaN or ±inf anywhere makes the sum non-finite; Cholesky proves P positive definite
        if not math.isfinite(float(x.sum()) + float(P.sum())):
            return False
        try:
            np.linalg.cholesky(P)
        except np.linalg.LinAlgError:
            return False
        self.x, self.P = self.model.normalise(x, P)
        self.t_s = float(t_s)
        return True


def position_std_m(P: FloatArray) -> float:
    """Square root of the largest eigenvalue of the horizontal position block P[:2, :2]."""
    return position_std_of(float(P[0, 0]), float(P[0, 1]), float(P[1, 1]))


def position_std_of(a: float, b: float, d: float) -> float:
    """:func:`position_std_m` of the block [[a, b], [b, d]] given as floats."""
    disc = math.sqrt(max(0.0, 0.25 * (a - d) ** 2 + b * b))
    return math.sqrt(max(0.0, 0.5 * (a + d) + disc))


def heading_error(a_rad: float, b_rad: float) -> float:
    """a − b wrapped to [-π, π)."""
    return (a_rad - b_rad + math.pi) % (2.0 * math.pi) - math.pi


__all__ = ["IPSI", "FrameGeometry", "PixelPrediction", "TargetEKF", "heading_error", "inv2",
           "position_std_m", "position_std_of", "predict_pixel"]
