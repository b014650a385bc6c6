"""Frames, rotations and the pinhole camera.

Conventions (see docs/frames.md):

- world: NED (x north, y east, z down), metres;
- body: FRD (x forward, y right, z down), attached at the centre of mass;
- camera: OpenCV's (x right in the image, y down in the image, z along the optical axis).

Rotation matrices are written ``R_a_b``: they map coordinates in frame b to frame a
(``v_a = R_a_b @ v_b``). Quaternions are Hamilton, scalar first ``(w, x, y, z)``, and a
quaternion ``q_a_b`` has the rotation matrix ``R_a_b``. Euler angles are ZYX (yaw, pitch, roll)
as PX4 and ArduPilot report them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from companion.profile import Camera as CameraConfig

FloatArray = NDArray[np.float64]

# The camera looking straight down with the image top towards the body's nose:
# camera x (image right) = body y, camera y (image down) = -body x, camera z (axis) = body z.
R_BODY_CAM_DOWN: FloatArray = np.array(
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], dtype=np.float64
)


# --- rotations -------------------------------------------------------------------------------


def rot_x(a: float) -> FloatArray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> FloatArray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> FloatArray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def euler_to_rot(roll_rad: float, pitch_rad: float, yaw_rad: float) -> FloatArray:
    """R_world_body for ZYX Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return rot_z(yaw_rad) @ rot_y(pitch_rad) @ rot_x(roll_rad)


def rot_to_euler(R: FloatArray) -> tuple[float, float, float]:
    """(roll, pitch, yaw) in radians of R_world_body, ZYX convention."""
    pitch = math.asin(max(-1.0, min(1.0, -float(R[2, 0]))))
    roll = math.atan2(float(R[2, 1]), float(R[2, 2]))
    yaw = math.atan2(float(R[1, 0]), float(R[0, 0]))
    return roll, pitch, yaw


_F64 = np.dtype(np.float64)
_F64_NUM = _F64.num  # (an unpickled array has a dtype of its own, equal, not the same)


def _floats4(q: FloatArray) -> Iterable[float]:
    """A quaternion's numbers as floats, to unpack: a float64 4-vector by one ``tolist`` (the
    same doubles), anything else as ``(float(v) for v in q)`` did (lazily, the same errors)."""
    if type(q) is np.ndarray and (q.dtype is _F64 or q.dtype.num == _F64_NUM) and q.shape == (4,):
        return q.tolist()
    return map(float, q)


def quat_to_rot(q: FloatArray) -> FloatArray:
    """Rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = _floats4(q)
    # built flat and reshaped (a nested list costs NumPy ≈ 0.4 µs more): the same doubles
    return np.array([
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    ]).reshape(3, 3)


def rot_to_quat(R: FloatArray) -> FloatArray:
    """Unit quaternion (w, x, y, z) with w ≥ 0 of a rotation matrix (Shepperd's method)."""
    m = np.asarray(R, dtype=np.float64)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = np.array([0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s,
                      (m[1, 0] - m[0, 1]) / s])
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = np.array([(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s,
                      (m[0, 2] + m[2, 0]) / s])
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = np.array([(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s,
                      (m[1, 2] + m[2, 1]) / s])
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = np.array([(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s,
                      (m[1, 2] + m[2, 1]) / s, 0.25 * s])
    q /= np.linalg.norm(q)
    return q if q[0] >= 0.0 else -q


def quat_mul(a: FloatArray, b: FloatArray) -> FloatArray:
    """Hamilton product a ⊗ b (so R(a ⊗ b) = R(a) R(b))."""
    # _floats4 of each, inline (the sensors' every period: two lists of floats)
    aw, ax, ay, az = (a.tolist() if type(a) is np.ndarray and (a.dtype is _F64 or a.dtype.num
                      == _F64_NUM) and a.shape == (4,) else map(float, a))
    bw, bx, by, bz = (b.tolist() if type(b) is np.ndarray and (b.dtype is _F64 or b.dtype.num
                      == _F64_NUM) and b.shape == (4,) else map(float, b))
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def euler_to_quat(roll_rad: float, pitch_rad: float, yaw_rad: float) -> FloatArray:
    cr, sr = math.cos(roll_rad / 2), math.sin(roll_rad / 2)
    cp, sp = math.cos(pitch_rad / 2), math.sin(pitch_rad / 2)
    cy, sy = math.cos(yaw_rad / 2), math.sin(yaw_rad / 2)
    return np.array(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ]
    )


def quat_to_euler(q: FloatArray) -> tuple[float, float, float]:
    return rot_to_euler(quat_to_rot(q))


def wrap_angle(a_rad: float) -> float:
    """Wrap an angle to [-π, π)."""
    return (a_rad + math.pi) % (2.0 * math.pi) - math.pi


# --- the pinhole camera --------------------------------------------------------------------


@dataclass(frozen=True)
class PinholeCamera:
    """Intrinsics and mounting of a camera, with OpenCV's distortion model (k1 k2 p1 p2 k3).

    Pixel coordinates follow OpenCV: (0, 0) is the centre of the top-left pixel.
    """

    width_px: int
    height_px: int
    fx: float
    fy: float
    cx: float
    cy: float
    dist: tuple[float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0)
    R_body_cam: FloatArray = field(default_factory=lambda: R_BODY_CAM_DOWN.copy())
    t_body_cam_m: FloatArray = field(default_factory=lambda: np.zeros(3))

    @staticmethod
    def from_config(cfg: CameraConfig) -> PinholeCamera:
        roll, pitch, yaw = (math.radians(a) for a in cfg.mount_rpy_deg)
        R_body_cam = euler_to_rot(roll, pitch, yaw) @ R_BODY_CAM_DOWN
        d = cfg.distortion
        return PinholeCamera(
            width_px=cfg.width_px,
            height_px=cfg.height_px,
            fx=cfg.fx,
            fy=cfg.fy,
            cx=cfg.cx,
            cy=cfg.cy,
            dist=(d[0], d[1], d[2], d[3], d[4]),
            R_body_cam=R_body_cam,
            t_body_cam_m=np.asarray(cfg.mount_position_body_m, dtype=np.float64),
        )

    @property
    def K(self) -> FloatArray:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @cached_property
    def has_distortion(self) -> bool:
        """Any distortion coefficient non-zero; scanned once per camera (``dist`` is a tuple of
        a frozen camera), not on every projection."""
        return any(c != 0.0 for c in self.dist)

    @property
    def fov_x_rad(self) -> float:
        return 2.0 * math.atan(self.width_px / (2.0 * self.fx))

    @property
    def fov_y_rad(self) -> float:
        return 2.0 * math.atan(self.height_px / (2.0 * self.fy))

    # -- frames --

    def world_to_cam(
        self, p_world: FloatArray, vehicle_pos_ned: FloatArray, R_world_body: FloatArray
    ) -> FloatArray:
        """Points (..., 3) in NED to the camera frame, for a vehicle at the given pose."""
        p_body = (np.asarray(p_world) - vehicle_pos_ned) @ R_world_body  # R_wbᵀ (p − r)
        return (p_body - self.t_body_cam_m) @ self.R_body_cam  # R_bcᵀ (p_b − t)

    def R_world_cam(self, R_world_body: FloatArray) -> FloatArray:
        """L_ic in the paper's notation (camera to inertial)."""
        return R_world_body @ self.R_body_cam

    def cam_position_world(self, vehicle_pos_ned: FloatArray, R_world_body: FloatArray) -> FloatArray:
        return np.asarray(vehicle_pos_ned) + R_world_body @ self.t_body_cam_m

    # -- projection (eq. 4 in OpenCV's convention, see READING.md) --

    def project(self, p_cam: FloatArray) -> FloatArray:
        """Pixels (..., 2) of camera-frame points (..., 3). Points must have z > 0."""
        p = np.asarray(p_cam, dtype=np.float64)
        xn = p[..., 0] / p[..., 2]
        yn = p[..., 1] / p[..., 2]
        if self.has_distortion:
            xn, yn = self._distort(xn, yn)
        return np.stack([self.fx * xn + self.cx, self.fy * yn + self.cy], axis=-1)

    def _distort(self, xn: FloatArray, yn: FloatArray) -> tuple[FloatArray, FloatArray]:
        k1, k2, p1, p2, k3 = self.dist
        r2 = xn * xn + yn * yn
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = xn * radial + 2.0 * p1 * xn * yn + p2 * (r2 + 2.0 * xn * xn)
        yd = yn * radial + p1 * (r2 + 2.0 * yn * yn) + 2.0 * p2 * xn * yn
        return xd, yd

    def project_jacobian(self, p_cam: FloatArray) -> FloatArray:
        """∂(u, v)/∂p_cam, a 2×3 matrix, at one camera-frame point (eq. 9–10, corrected)."""
        x, y, z = (float(v) for v in p_cam)
        xn, yn = x / z, y / z
        dn = np.array([[1.0 / z, 0.0, -x / (z * z)], [0.0, 1.0 / z, -y / (z * z)]])
        if not self.has_distortion:
            return np.array([[self.fx, 0.0], [0.0, self.fy]]) @ dn
        k1, k2, p1, p2, k3 = self.dist
        r2 = xn * xn + yn * yn
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        dradial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2)  # d radial / d r2
        dxd_dxn = radial + xn * dradial * 2.0 * xn + 2.0 * p1 * yn + p2 * 6.0 * xn
        dxd_dyn = xn * dradial * 2.0 * yn + 2.0 * p1 * xn + p2 * 2.0 * yn
        dyd_dxn = yn * dradial * 2.0 * xn + p1 * 2.0 * xn + 2.0 * p2 * yn
        dyd_dyn = radial + yn * dradial * 2.0 * yn + p1 * 6.0 * yn + 2.0 * p2 * xn
        dd = np.array([[dxd_dxn, dxd_dyn], [dyd_dxn, dyd_dyn]])
        return np.diag([self.fx, self.fy]) @ dd @ dn

    def undistort_pixels(self, uv: FloatArray) -> FloatArray:
        """Undistorted pixel coordinates (same intrinsics) of distorted ones (..., 2)."""
        if not self.has_distortion:
            return np.asarray(uv, dtype=np.float64)
        import cv2

        pts = np.asarray(uv, dtype=np.float64).reshape(-1, 1, 2)
        out = cv2.undistortPoints(pts, self.K, np.asarray(self.dist), P=self.K)
        return np.asarray(out.reshape(np.shape(uv)), dtype=np.float64)

    def ray_cam(self, uv: FloatArray) -> FloatArray:
        """Unit-depth rays (..., 3) in the camera frame through pixels (..., 2)."""
        und = self.undistort_pixels(uv)
        xn = (und[..., 0] - self.cx) / self.fx
        yn = (und[..., 1] - self.cy) / self.fy
        return np.stack([xn, yn, np.ones_like(xn)], axis=-1)

    def in_image(self, uv: FloatArray, margin_px: float = 0.0) -> NDArray[np.bool_]:
        uv = np.asarray(uv)
        return (
            (uv[..., 0] >= -0.5 + margin_px)
            & (uv[..., 0] <= self.width_px - 0.5 - margin_px)
            & (uv[..., 1] >= -0.5 + margin_px)
            & (uv[..., 1] <= self.height_px - 0.5 - margin_px)
        )


def expected_pad_size_px(camera: PinholeCamera, pad_size_m: float, height_m: float) -> tuple[float, float]:
    """Eq. (1) as corrected in READING.md: the pad's size in pixels at a height above it.

    a = W_px · A / (2 h tan(γ_x/2)) = f_x · A / h, and b likewise with f_y.
    """
    if not height_m > 0.0:
        raise ValueError(f"height above the pad must be positive, got {height_m}")
    return camera.fx * pad_size_m / height_m, camera.fy * pad_size_m / height_m


def ground_point_of_pixel(
    camera: PinholeCamera,
    uv: FloatArray,
    vehicle_pos_ned: FloatArray,
    R_world_body: FloatArray,
    plane_down_m: float,
) -> FloatArray | None:
    """Intersect the ray through a pixel with the horizontal plane z = plane_down_m (NED).

    Returns the NED point, or None when the ray does not hit the plane in front of the camera.
    """
    ray_w = camera.R_world_cam(R_world_body) @ camera.ray_cam(np.asarray(uv, dtype=np.float64))
    origin = camera.cam_position_world(vehicle_pos_ned, R_world_body)
    if ray_w[2] <= 1e-9:
        return None
    s = (plane_down_m - origin[2]) / ray_w[2]
    if s <= 0.0:
        return None
    return np.asarray(origin + s * ray_w, dtype=np.float64)
