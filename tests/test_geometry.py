"""Geometry: rotations round-trip, projection agrees with OpenCV, Jacobian with finite differences."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from companion.geometry import (
    R_BODY_CAM_DOWN,
    PinholeCamera,
    euler_to_quat,
    euler_to_rot,
    expected_pad_size_px,
    ground_point_of_pixel,
    quat_mul,
    quat_to_euler,
    quat_to_rot,
    rot_to_euler,
    rot_to_quat,
    wrap_angle,
)
from companion.profile import load_named_profile

angles = st.floats(-math.pi, math.pi, allow_nan=False)
pitches = st.floats(-1.5, 1.5, allow_nan=False)


@given(angles, pitches, angles)
def test_euler_quaternion_matrix_round_trip(roll: float, pitch: float, yaw: float) -> None:
    R = euler_to_rot(roll, pitch, yaw)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)
    q = euler_to_quat(roll, pitch, yaw)
    np.testing.assert_allclose(quat_to_rot(q), R, atol=1e-12)
    np.testing.assert_allclose(quat_to_rot(rot_to_quat(R)), R, atol=1e-12)
    r2, p2, y2 = rot_to_euler(R)
    np.testing.assert_allclose(euler_to_rot(r2, p2, y2), R, atol=1e-9)
    # the same angles up to whole turns (yaw = π and −π are one heading)
    diff = [wrap_angle(a - b) for a, b in zip(quat_to_euler(q), (r2, p2, y2), strict=True)]
    np.testing.assert_allclose(diff, 0.0, atol=1e-9)


@given(angles, pitches, angles, angles, pitches, angles)
def test_quaternion_product_composes_rotations(a, b, c, d, e, f) -> None:  # type: ignore[no-untyped-def]
    qa, qb = euler_to_quat(a, b, c), euler_to_quat(d, e, f)
    np.testing.assert_allclose(
        quat_to_rot(quat_mul(qa, qb)), quat_to_rot(qa) @ quat_to_rot(qb), atol=1e-12
    )


def test_ned_frd_conventions() -> None:
    # yaw +90° turns the nose from north to east
    R = euler_to_rot(0.0, 0.0, math.pi / 2)
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-12)
    # pitch up: the nose rises (negative down component)
    R = euler_to_rot(0.0, 0.1, 0.0)
    assert (R @ [1.0, 0.0, 0.0])[2] < 0.0
    # the downward camera: image right = body right, image down = body backwards
    np.testing.assert_allclose(R_BODY_CAM_DOWN @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    np.testing.assert_allclose(R_BODY_CAM_DOWN @ [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0])
    np.testing.assert_allclose(R_BODY_CAM_DOWN @ [0.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    assert wrap_angle(3 * math.pi) == pytest.approx(-math.pi)


def _camera(dist: tuple[float, ...]) -> PinholeCamera:
    cam = PinholeCamera.from_config(load_named_profile("paper").camera)
    return PinholeCamera(
        cam.width_px, cam.height_px, cam.fx, cam.fy * 1.02, cam.cx + 3.0, cam.cy - 2.0,
        dist=(dist[0], dist[1], dist[2], dist[3], dist[4]),
    )


@pytest.mark.parametrize(
    "dist", [(0.0, 0.0, 0.0, 0.0, 0.0), (-0.28, 0.09, 0.001, -0.0015, -0.01)]
)
def test_projection_agrees_with_opencv(dist: tuple[float, ...]) -> None:
    cam = _camera(dist)
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(-2, 2, 200), rng.uniform(-1.5, 1.5, 200), rng.uniform(1, 15, 200)])
    ours = cam.project(pts)
    theirs, _ = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), cam.K, np.asarray(dist))
    np.testing.assert_allclose(ours, theirs.reshape(-1, 2), atol=1e-9)


@pytest.mark.parametrize(
    "dist", [(0.0, 0.0, 0.0, 0.0, 0.0), (-0.28, 0.09, 0.001, -0.0015, -0.01)]
)
@settings(max_examples=50)
@given(x=st.floats(-1.0, 1.0), y=st.floats(-1.0, 1.0), z=st.floats(0.5, 15.0))
def test_projection_jacobian_matches_finite_differences(
    dist: tuple[float, ...], x: float, y: float, z: float
) -> None:
    cam = _camera(dist)
    p = np.array([x * z * 0.6, y * z * 0.45, z])
    J = cam.project_jacobian(p)
    h = 1e-6
    num = np.column_stack(
        [(cam.project(p + h * e) - cam.project(p - h * e)) / (2 * h) for e in np.eye(3)]
    )
    np.testing.assert_allclose(J, num, rtol=1e-5, atol=1e-5)


def test_ray_and_ground_intersection_invert_projection() -> None:
    cam = _camera((-0.2, 0.05, 0.0, 0.0, 0.0))
    R_wb = euler_to_rot(0.1, -0.05, 0.7)
    pos = np.array([3.0, -2.0, -6.0])
    target = np.array([4.0, -1.5, -0.1])
    uv = cam.project(cam.world_to_cam(target, pos, R_wb))
    hit = ground_point_of_pixel(cam, uv, pos, R_wb, plane_down_m=-0.1)
    assert hit is not None
    np.testing.assert_allclose(hit, target, atol=1e-6)


def test_expected_pad_size_is_eq1() -> None:
    cam = PinholeCamera.from_config(load_named_profile("paper").camera)
    a, b = expected_pad_size_px(cam, 0.3, 5.0)
    # eq. (1): a = W·A / (2 h tan(γx/2))
    assert a == pytest.approx(640 * 0.3 / (2 * 5.0 * math.tan(math.radians(70) / 2)))
    assert b == pytest.approx(a)
    with pytest.raises(ValueError, match="positive"):
        expected_pad_size_px(cam, 0.3, -1.0)
