"""Camera renderer: geometry against the pinhole model, orientation, clutter, sensor effects."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from companion.geometry import PinholeCamera, euler_to_rot
from companion.profile import load_named_profile
from companion.sim.render import (
    MotionBlur,
    Renderer,
    RenderOptions,
    blur_kernel,
    measure_render_fps,
)
from companion.vision.pad import PAD_DARK, h_circle_pad

PROFILE = load_named_profile("paper")
PAD = PROFILE.pad
CAM = PinholeCamera.from_config(PROFILE.camera)
TOP_Z = -PAD.platform_height_m
PLAT = np.array([0.0, 0.0, TOP_Z])
LEVEL = np.eye(3)

# everything but the pad's light parts has the pad's dark gray: the centroid of (I − dark)
# is the centroid of the rendered light artwork
CLEAN = RenderOptions(
    ground_texture="flat", ground_gray=PAD_DARK, platform_gray=PAD_DARK,
    platform_side_gray=PAD_DARK, noise_std_dn=0.0, motion_blur=False,
    light_gain_amplitude=0.0, light_offset_amplitude_dn=0.0,
)
FLAT = CLEAN.model_copy(update={"ground_gray": 110})


def renderer(options: RenderOptions = CLEAN, seed: int = 0, camera: PinholeCamera = CAM,
             **kw: object) -> Renderer:
    return Renderer(camera, PAD, options, np.random.default_rng(seed), **kw)  # type: ignore[arg-type]


CLEAN_RENDERER = renderer()


def weighted_centroid(img: np.ndarray, background: float = PAD_DARK) -> np.ndarray:
    w = np.clip(img.astype(np.float64) - background, 0.0, None)
    vv, uu = np.mgrid[0 : img.shape[0], 0 : img.shape[1]]
    return np.array([(w * uu).sum(), (w * vv).sum()]) / w.sum()


def reference_centroid(camera: PinholeCamera, pos: np.ndarray, R_wb: np.ndarray,
                       plat: np.ndarray, yaw: float, n: int = 256) -> np.ndarray:
    """Independent of the renderer: project every artwork texel with PinholeCamera.project,
    weighted by its light level and by its projected area."""
    art = h_circle_pad(n).astype(np.float64) - PAD_DARK
    s = PAD.size_m / n
    idx = np.arange(n + 1) - n / 2.0  # texel corners, centred
    cc, rr = np.meshgrid(idx, idx)
    forward, right = -rr * s, cc * s  # artwork row 0 points forward
    fwd = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    rgt = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    pts = plat + forward[..., None] * fwd + right[..., None] * rgt
    uv = camera.project(camera.world_to_cam(pts, pos, R_wb))
    a, b, c, d = uv[:-1, :-1], uv[:-1, 1:], uv[1:, 1:], uv[1:, :-1]
    p, q = c - a, d - b
    area = 0.5 * np.abs(p[..., 0] * q[..., 1] - p[..., 1] * q[...,0])
    centre = (a + b + c + d) / 4.0
    w = art * area
    return np.asarray((w[..., None] * centre).sum(axis=(0, 1)) / w.sum())


def pad_in_view(pos: np.ndarray, R_wb: np.ndarray, plat: np.ndarray, yaw: float,
                margin_px: float = 3.0) -> bool:
    half = PAD.platform_length_m / 2 + 0.01
    corners = plat + np.array([[a * half, b * half, 0.0] for a in (-1, 1) for b in (-1, 1)])
    pc = CAM.world_to_cam(corners, pos, R_wb)
    if np.any(pc[:, 2] <= 0.05):
        return False
    return bool(np.all(CAM.in_image(CAM.project(pc), margin_px)))


def place_platform(pos: np.ndarray, R_wb: np.ndarray, u: float, v: float) -> np.ndarray:
    """The pad centre seen at pixel (u, v) on the platform-top plane."""
    ray = CAM.R_world_cam(R_wb) @ CAM.ray_cam(np.array([u, v]))
    o = CAM.cam_position_world(pos, R_wb)
    return np.asarray(o + (TOP_Z - o[2]) / ray[2] * ray)


# --- frame basics ---------------------------------------------------------------------------


def test_frame_shape_and_dtype() -> None:
    img = renderer(RenderOptions()).render(np.array([0.0, 0.0, -3.0]), LEVEL, PLAT, 0.0)
    assert img.shape == (CAM.height_px, CAM.width_px)
    assert img.dtype == np.uint8


def test_deterministic_for_a_seed() -> None:
    opts = RenderOptions(distractors=40, gradient_strength=0.3, jpeg_quality=80)
    poses = [(np.array([0.1 * i, 0.0, -2.0 - i]), euler_to_rot(0.05 * i, -0.03, 0.4 * i))
             for i in range(4)]
    a, b, c = renderer(opts, 7), renderer(opts, 7), renderer(opts, 8)
    for i, (p, R) in enumerate(poses):
        kw = {"vel_ned_mps": np.array([2.0, 1.0, 0.0]), "t_s": 0.02 * i}
        fa, fb, fc = (r.render(p, R, PLAT, 0.3, **kw) for r in (a, b, c))  # type: ignore[arg-type]
        assert np.array_equal(fa, fb)
        assert not np.array_equal(fa, fc)


def test_bad_inputs_are_named() -> None:
    r = CLEAN_RENDERER
    with pytest.raises(ValueError, match="vehicle_pos_ned"):
        r.render(np.array([0.0, math.nan, -2.0]), LEVEL, PLAT, 0.0)
    with pytest.raises(ValueError, match="R_world_body"):
        r.render(np.array([0.0, 0.0, -2.0]), np.eye(2), PLAT, 0.0)
    with pytest.raises(ValueError, match="platform_yaw_rad"):
        r.render(np.array([0.0, 0.0, -2.0]), LEVEL, PLAT, math.inf)
    with pytest.raises(ValidationError, match="power of two"):
        RenderOptions(pad_resolution_px=500)
    with pytest.raises(ValidationError):
        RenderOptions(no_such_option=1)  # type: ignore[call-arg]


# --- geometry -------------------------------------------------------------------------------


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(
    height=st.floats(0.5, 15.0),
    tilt=st.floats(0.0, math.radians(30.0)),
    tilt_dir=st.floats(-math.pi, math.pi),
    yaw=st.floats(-math.pi, math.pi),
    plat_yaw=st.floats(-math.pi, math.pi),
    u=st.floats(0.1, 0.9),
    v=st.floats(0.1, 0.9),
)
def test_pad_centroid_matches_pinhole_projection(height: float, tilt: float, tilt_dir: float,
                                                 yaw: float, plat_yaw: float, u: float,
                                                 v: float) -> None:
    """Random poses: the rendered pad's light-weighted centroid agrees within 0.5 px with the
    perspective centroid computed independently from PinholeCamera.project (heights above the
    pad 0.5-15 m, tilt up to 30 deg, any yaw, pad anywhere in view)."""
    R = euler_to_rot(tilt * math.cos(tilt_dir), tilt * math.sin(tilt_dir), yaw)
    pos = np.array([0.0, 0.0, TOP_Z - height / max(0.3, float(R[2, 2]))])
    plat = place_platform(pos, R, u * (CAM.width_px - 1), v * (CAM.height_px - 1))
    assume(-(pos[2] - TOP_Z) > 0.45 and pad_in_view(pos, R, plat, plat_yaw))
    img = CLEAN_RENDERER.render(pos, R, plat, plat_yaw)
    err = np.linalg.norm(weighted_centroid(img) - reference_centroid(CAM, pos, R, plat, plat_yaw))
    assert err < 0.5


@pytest.mark.parametrize("height", [0.5, 1.0, 3.0, 8.0, 15.0])
def test_pad_centre_is_the_projection_when_level(height: float) -> None:
    """Camera parallel to the pad: the image of the pad is a similarity of the artwork, so its
    centroid is exactly the projection of the pad centre."""
    rng = np.random.default_rng(int(height * 10))
    for _ in range(4):
        R = euler_to_rot(0.0, 0.0, rng.uniform(-math.pi, math.pi))
        pos = np.array([0.0, 0.0, TOP_Z - height])
        lim = max(0.0, 0.5 - 0.55 * CAM.fx * PAD.platform_length_m / height / CAM.height_px)
        u, v = rng.uniform(0.5 - lim, 0.5 + lim, 2)
        plat = place_platform(pos, R, u * (CAM.width_px - 1), v * (CAM.height_px - 1))
        yaw = float(rng.uniform(-math.pi, math.pi))
        img = CLEAN_RENDERER.render(pos, R, plat, yaw)
        expected = CAM.project(CAM.world_to_cam(plat, pos, R))
        assert np.linalg.norm(weighted_centroid(img) - expected) < 0.5


def test_pad_centroid_with_lens_distortion() -> None:
    cfg = PROFILE.camera.model_copy(update={"distortion": (-0.25, 0.08, 0.001, -0.001, 0.0)})
    cam = PinholeCamera.from_config(cfg)
    r = renderer(camera=cam)
    pos = np.array([0.0, 0.0, TOP_Z - 6.0])
    for uv in ([80.0, 60.0], [560.0, 400.0], [320.0, 240.0]):
        ray = cam.R_world_cam(LEVEL) @ cam.ray_cam(np.array(uv))
        plat = pos + (TOP_Z - pos[2]) / ray[2] * ray
        img = r.render(pos, LEVEL, plat, 0.7)
        expected = cam.project(cam.world_to_cam(plat, pos, LEVEL))
        assert np.linalg.norm(expected - uv) < 0.05  # the placement put the pad there
        assert np.linalg.norm(weighted_centroid(img) - expected) < 0.5
    # corners of a barrel-distorted frame are rendered, not left empty
    assert img[0, 0] == PAD_DARK and img[-1, -1] == PAD_DARK


def _quadrant_centroid(plat_yaw: float, body_yaw: float) -> np.ndarray:
    """Artwork with one light square in its top-left quadrant; its image relative to the pad."""
    art = np.full((256, 256), PAD_DARK, dtype=np.uint8)
    art[16:96, 16:96] = 250
    r = renderer(artwork=art)
    pos = np.array([0.0, 0.0, TOP_Z - 1.0])
    R = euler_to_rot(0.0, 0.0, body_yaw)
    img = r.render(pos, R, PLAT, plat_yaw)
    centre = CAM.project(CAM.world_to_cam(PLAT, pos, R))
    return np.asarray(weighted_centroid(img) - centre)


def test_artwork_top_points_along_the_heading() -> None:
    # heading north, image top north: the top-left quadrant shows up and left
    d = _quadrant_centroid(0.0, 0.0)
    assert d[0] < -20 and d[1] < -20
    # heading east, image top north: forward = image right, left = image up
    d = _quadrant_centroid(math.pi / 2, 0.0)
    assert d[0] > 20 and d[1] < -20
    # heading east and the vehicle facing east: upright again
    d = _quadrant_centroid(math.pi / 2, math.pi / 2)
    assert d[0] < -20 and d[1] < -20


# --- visibility and degenerate poses ---------------------------------------------------------


def test_pad_absent_when_out_of_view() -> None:
    r = renderer(FLAT)
    pos = np.array([0.0, 0.0, -3.0])
    far = r.render(pos, LEVEL, np.array([50.0, 0.0, TOP_Z]), 0.0)
    assert np.all(far == 110)
    behind = r.render(pos, euler_to_rot(0.0, math.radians(40), 0.0),
                      np.array([-6.0, 0.0, TOP_Z]), 0.0)
    assert behind.max() <= 200 and not np.any(behind == 235)  # no pad light
    seen = r.render(pos, LEVEL, PLAT, 0.0)
    assert np.count_nonzero(seen > 200) > 500


def test_pad_partly_out_of_view() -> None:
    r = renderer(FLAT)
    pos = np.array([0.0, 0.0, TOP_Z - 1.0])
    # pad centre on the right image edge: about half of its light pixels remain
    plat = place_platform(pos, LEVEL, CAM.width_px - 1.0, CAM.cy)
    half = np.count_nonzero(r.render(pos, LEVEL, plat, 0.0) > 200)
    full = np.count_nonzero(r.render(pos, LEVEL, PLAT, 0.0) > 200)
    assert 0.35 * full < half < 0.65 * full


def test_close_to_the_pad_and_degenerate_poses() -> None:
    r = renderer(FLAT)
    # 0.3 m above the pad, the artwork fills the view; its light H crosses the centre
    img = r.render(np.array([0.0, 0.0, TOP_Z - 0.3]), LEVEL, PLAT, 0.0)
    assert img[int(CAM.cy), int(CAM.cx)] > 200
    # the horizon in view: the sky is painted where rays point up
    R = euler_to_rot(0.0, math.radians(75.0), 0.0)  # nose up 75°: the image top looks far ahead
    img = r.render(np.array([0.0, 0.0, -5.0]), R, PLAT, 0.0)
    assert np.all(img[0] == FLAT.sky_gray) and np.all(img[-1] == 110)
    # camera level with the top, below the top, at and under the ground: no crash, sane frames
    for z in (TOP_Z, TOP_Z + 0.05, 0.0, 1.0):
        img = r.render(np.array([0.0, 0.0, z]), LEVEL, PLAT, 0.0)
        assert img.shape == (CAM.height_px, CAM.width_px)
    # upside down, looking at the sky
    img = r.render(np.array([0.0, 0.0, -5.0]), euler_to_rot(math.pi, 0.0, 0.0), PLAT, 0.0)
    assert np.all(img == FLAT.sky_gray)


FUZZ_RENDERER = renderer(RenderOptions(distractors=30, distractor_radius_m=3.0,
                                       platform_distractors=2))


@settings(max_examples=150, deadline=None, derandomize=True)
@given(
    pos=st.tuples(st.floats(-20, 20), st.floats(-20, 20), st.floats(-40, 2)),
    rpy=st.tuples(st.floats(-math.pi, math.pi), st.floats(-1.57, 1.57),
                  st.floats(-math.pi, math.pi)),
    plat=st.tuples(st.floats(-20, 20), st.floats(-20, 20)),
    yaw=st.floats(-10, 10),
    vel=st.tuples(st.floats(-30, 30), st.floats(-30, 30), st.floats(-10, 10)),
    omega=st.tuples(st.floats(-20, 20), st.floats(-20, 20), st.floats(-20, 20)),
)
def test_any_pose_gives_a_full_frame(pos: tuple[float, float, float],
                                     rpy: tuple[float, float, float], plat: tuple[float, float],
                                     yaw: float, vel: tuple[float, float, float],
                                     omega: tuple[float, float, float]) -> None:
    img = FUZZ_RENDERER.render(np.array(pos), euler_to_rot(*rpy), np.array([*plat, TOP_Z]), yaw,
                               vel_ned_mps=np.array(vel), omega_body_radps=np.array(omega),
                               t_s=1.0)
    assert img.shape == (CAM.height_px, CAM.width_px) and img.dtype == np.uint8


def test_very_close_to_the_pad_half_resolution_path() -> None:
    """Within ~0.27 m the pad's finest texels span ≥ 2 px: it is drawn at half resolution
    with the ground (which its top hides); the frame matches the full-resolution drawing."""
    pos = np.array([0.01, -0.02, TOP_Z - 0.12])
    R = euler_to_rot(0.05, -0.03, 0.4)
    frames = {}
    for name in ("grass", "gravel"):
        for d in (1, 2):
            opts = FLAT.model_copy(update={"ground_texture": name, "ground_downscale": d})
            frames[name, d] = renderer(opts).render(pos, R, PLAT, 0.2).astype(float)
    assert np.array_equal(frames["grass", 2], frames["gravel", 2])  # no ground drawn
    full, half = frames["grass", 1], frames["grass", 2]
    assert full.max() > 200 and full.min() < 60  # the H's edges are in view
    assert np.abs(full - half).mean() < 1.5
    assert np.linalg.norm(weighted_centroid(full) - weighted_centroid(half)) < 0.3


@settings(max_examples=100, deadline=None, derandomize=True)
@given(
    offset=st.tuples(st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(-0.6, 0.05)),
    rpy=st.tuples(st.floats(-1.2, 1.2), st.floats(-1.2, 1.2), st.floats(-math.pi, math.pi)),
    yaw=st.floats(-math.pi, math.pi),
)
def test_any_pose_close_to_the_platform(offset: tuple[float, float, float],
                                        rpy: tuple[float, float, float], yaw: float) -> None:
    img = FUZZ_RENDERER.render(PLAT + np.array(offset), euler_to_rot(*rpy), PLAT, yaw,
                               vel_ned_mps=np.array([1.0, -2.0, 0.5]),
                               omega_body_radps=np.array([0.5, 0.2, -1.0]))
    assert img.shape == (CAM.height_px, CAM.width_px) and img.dtype == np.uint8


def test_platform_top_partly_behind_the_camera() -> None:
    """A big tilt close to a wide platform: part of its top lies behind the camera."""
    pad = PAD.model_copy(update={"platform_length_m": 6.0, "platform_width_m": 6.0})
    r = Renderer(CAM, pad, FLAT, np.random.default_rng(0))
    R = euler_to_rot(0.0, math.radians(70.0), 0.0)
    img = r.render(np.array([0.0, 0.0, TOP_Z - 0.3]), R, PLAT, 0.0)
    # the top (platform gray == pad dark) fills the lower image, the sky is never drawn over it
    assert np.mean(img[-50:] <= PAD_DARK + 5) > 0.8


# --- clutter and the sensor ---------------------------------------------------------------------


def test_distractors_are_painted_on_the_ground() -> None:
    opts = FLAT.model_copy(update={"distractors": 60, "distractor_radius_m": 4.0})
    pos = np.array([0.0, 0.0, -8.0])
    far_plat = np.array([100.0, 0.0, TOP_Z])
    clutter = renderer(opts).render(pos, LEVEL, far_plat, 0.0)
    plain = renderer(FLAT).render(pos, LEVEL, far_plat, 0.0)
    assert np.all(plain == 110)
    changed = np.count_nonzero(np.abs(clutter.astype(int) - 110) > 40)
    assert changed > 2000
    # light and dark marks both occur
    assert np.count_nonzero(clutter > 190) > 200 and np.count_nonzero(clutter < 50) > 50
    # none beyond the clutter radius
    away = renderer(opts).render(np.array([30.0, 0.0, -3.0]), LEVEL, far_plat, 0.0)
    assert np.all(away == 110)


def test_distractors_on_the_platform_top() -> None:
    pad = PAD.model_copy(update={"platform_length_m": 1.2, "platform_width_m": 0.8})
    opts = FLAT.model_copy(update={"platform_distractors": 6, "distractor_size_m": (0.08, 0.15)})
    pos = np.array([0.0, 0.0, TOP_Z - 1.5])
    with_marks = Renderer(CAM, pad, opts, np.random.default_rng(3)).render(pos, LEVEL, PLAT, 0.0)
    without = Renderer(CAM, pad, FLAT, np.random.default_rng(3)).render(pos, LEVEL, PLAT, 0.0)
    diff = np.abs(with_marks.astype(int) - without.astype(int)) > 40
    assert np.count_nonzero(diff) > 300
    # the pad itself is untouched: its square in the image is identical
    half = 0.5 * CAM.fx * PAD.size_m / 1.5 - 2
    cu, cv = int(CAM.cx), int(CAM.cy)
    assert not np.any(diff[int(cv - half) : int(cv + half), int(cu - half) : int(cu + half)])


def test_noise_statistics() -> None:
    std = 3.0
    r = renderer(FLAT.model_copy(update={"noise_std_dn": std}), seed=5)
    pos = np.array([0.0, 0.0, -3.0])
    frames = [r.render(pos, LEVEL, np.array([50.0, 0.0, TOP_Z]), 0.0).astype(float) - 110
              for _ in range(6)]
    stack = np.stack(frames)
    assert abs(stack.mean()) < 0.05
    assert abs(stack.std() - std) < 0.1 * std
    # frames differ (shifted/picked noise), neighbouring pixels are uncorrelated
    assert not np.array_equal(frames[0], frames[1])
    f = frames[0]
    corr = np.corrcoef(f[:, :-1].ravel(), f[:, 1:].ravel())[0, 1]
    assert abs(corr) < 0.05


def test_lighting_drifts_with_time() -> None:
    opts = FLAT.model_copy(update={"light_gain_amplitude": 0.2, "light_period_s": 10.0})
    r = renderer(opts)
    pos, far = np.array([0.0, 0.0, -3.0]), np.array([50.0, 0.0, TOP_Z])
    means = [float(r.render(pos, LEVEL, far, 0.0, t_s=t).mean()) for t in np.arange(0, 10, 0.5)]
    assert 110 * 0.35 < max(means) - min(means) < 110 * 0.45  # gain 1 ± 0.2
    gain, _ = r.lighting(3.0)
    assert abs(float(r.render(pos, LEVEL, far, 0.0, t_s=3.0)[0, 0]) - 110 * gain) <= 0.5


def test_gradient_darkens_one_side() -> None:
    r = renderer(FLAT.model_copy(update={"gradient_strength": 0.5}))
    img = r.render(np.array([0.0, 0.0, -3.0]), LEVEL, np.array([50.0, 0.0, TOP_Z]), 0.0)
    assert img.max() >= 108 and img.min() <= 57


def test_motion_blur_from_velocity_and_rate() -> None:
    opts = CLEAN.model_copy(update={"motion_blur": True, "exposure_s": 0.01})
    r = renderer(opts)
    pos = np.array([0.0, 0.0, -10.0])
    c = CAM.cam_position_world(pos, LEVEL)
    R_cw = CAM.R_world_cam(LEVEL).T
    # image top is north: flying north at 5 m/s, the ground slides down the image
    b = r.motion_blur(c, R_cw, np.array([5.0, 0.0, 0.0]), None, 0.0)
    assert b.du_px == pytest.approx(0.0, abs=1e-9)
    assert b.dv_px == pytest.approx(CAM.fy * 5.0 / 10.0 * 0.01)
    # a plane 2 m higher is nearer: more image motion
    b = r.motion_blur(c, R_cw, np.array([5.0, 0.0, 0.0]), None, -2.0)
    assert b.dv_px == pytest.approx(CAM.fy * 5.0 / 8.0 * 0.01)
    # rolling right (body x rate) turns the camera's axis to the left: the scene slides right
    b = r.motion_blur(c, R_cw, np.zeros(3), np.array([1.0, 0.0, 0.0]), 0.0)
    assert b.du_px == pytest.approx(CAM.fx * 0.01) and b.dv_px == pytest.approx(0.0, abs=1e-9)


def test_blur_kernel_is_centred_and_normalised() -> None:
    for du, dv in ((3.0, 0.0), (2.2, -1.7), (0.0, 6.5), (30.0, 30.0)):
        k = blur_kernel(MotionBlur(du, dv), max_px=12.0).astype(np.float64)
        assert k.sum() == pytest.approx(1.0, abs=1e-6)
        half = k.shape[0] // 2
        yy, xx = np.mgrid[-half : half + 1, -half : half + 1]
        assert (k * xx).sum() == pytest.approx(0.0, abs=1e-6)
        assert (k * yy).sum() == pytest.approx(0.0, abs=1e-6)
        # a uniform segment has variance L²/12; splatting adds at most 1/4 per axis
        var = (k * (xx**2 + yy**2)).sum()
        length = min(12.0, math.hypot(du, dv))
        assert length**2 / 12.0 <= var <= 1.05 * length**2 / 12.0 + 0.5  # n points, ends incl.


def test_motion_blur_keeps_the_pad_centre() -> None:
    opts = CLEAN.model_copy(update={"motion_blur": True, "exposure_s": 0.02})
    r = renderer(opts)
    pos = np.array([0.0, 0.0, TOP_Z - 2.0])
    sharp = CLEAN_RENDERER.render(pos, LEVEL, PLAT, 0.4)
    blurred = r.render(pos, LEVEL, PLAT, 0.4, vel_ned_mps=np.array([3.0, 2.0, 0.0]))
    assert np.abs(np.diff(blurred.astype(float), axis=0)).sum() < 0.8 * np.abs(
        np.diff(sharp.astype(float), axis=0)).sum()
    assert np.linalg.norm(weighted_centroid(blurred) - weighted_centroid(sharp)) < 0.3


def test_platform_moving_with_the_vehicle_stays_sharp() -> None:
    """Chasing the platform: the ground streams (blurred), the pad does not."""
    opts = FLAT.model_copy(update={"ground_texture": "gravel", "motion_blur": True,
                                   "exposure_s": 0.02})
    r = renderer(opts)
    pos = np.array([0.0, 0.0, TOP_Z - 2.0])
    v = np.array([3.0, 0.0, 0.0])
    sharp = r.render(pos, LEVEL, PLAT, 0.4)
    chase = r.render(pos, LEVEL, PLAT, 0.4, vel_ned_mps=v, platform_vel_ned_mps=v)
    still = r.render(pos, LEVEL, PLAT, 0.4, vel_ned_mps=v)
    half = int(CAM.fx * PAD.size_m / 2.0 / 2.0 / math.sqrt(2.0)) - 3  # inside the pad's circle
    cu, cv = int(CAM.cx), int(CAM.cy)
    pad_box = (slice(cv - half, cv + half), slice(cu - half, cu + half))
    assert np.array_equal(chase[pad_box], sharp[pad_box])
    assert not np.array_equal(still[pad_box], sharp[pad_box])
    # the ground is blurred along the motion (image vertical) in both
    edge = (slice(0, 100), slice(0, 200))
    for img in (chase, still):
        dv = np.abs(np.diff(img[edge].astype(float), axis=0)).mean()
        dv_sharp = np.abs(np.diff(sharp[edge].astype(float), axis=0)).mean()
        assert dv < 0.8 * dv_sharp


def test_jpeg_artefacts_change_the_frame_a_little() -> None:
    pos = np.array([0.0, 0.0, TOP_Z - 2.0])
    a = renderer(CLEAN).render(pos, LEVEL, PLAT, 0.0).astype(int)
    b = renderer(CLEAN.model_copy(update={"jpeg_quality": 30})).render(pos, LEVEL, PLAT, 0.0)
    d = np.abs(a - b.astype(int))
    assert d.max() > 5 and d.mean() < 3.0


def test_ground_textures_are_real_photographs() -> None:
    pos = np.array([0.0, 0.0, -2.0])
    for name in ("grass", "gravel", "brick", "asphalt"):
        opts = FLAT.model_copy(update={"ground_texture": name})
        img = renderer(opts).render(pos, LEVEL, np.array([50.0, 0.0, TOP_Z]), 0.0)
        assert 5.0 < img.std() < 80.0 and abs(img.mean() - 110) < 15, name


def test_measure_render_fps_runs() -> None:
    fps = measure_render_fps(CAM, PAD, RenderOptions(), 6)
    assert math.isfinite(fps) and fps > 10.0


def test_clutter_canvas_continues_the_bare_ground() -> None:
    """The clutter canvas is the bare tiling plus marks: outside the marks they agree pixel for
    pixel at every level, so the ground has no seam where the canvas ends."""
    from companion.sim.textures import base_texture, ground_textures

    rng = np.random.default_rng(0)
    tex = base_texture("grass", 110, rng)
    g = ground_textures(tex, 0.01, (5.0, -3.0), 4.0, [(5.0 + 3.5, -3.0 + 3.5, 0.3)], ("disc",), rng)
    assert g.clutter is not None
    for level, (canvas, bare) in enumerate(zip(g.clutter, g.bare, strict=True)):
        p = g.periods_px[level]
        n = canvas.shape[0]
        reps = -(-n // p)
        tiled = np.tile(bare[:p, :p], (reps, reps))[:n, :n]
        differs = canvas != tiled
        assert differs.any()  # the mark
        rows, cols = np.nonzero(differs)
        # all differences sit in one corner, around the mark (north-east: low row, high col)
        assert rows.max() < 0.25 * n and cols.min() > 0.75 * n
    # A0 puts the canvas centre on the clutter centre
    c = (g.clutter[0].shape[0] - 1) / 2.0
    assert np.allclose(g.A(0) @ [c, c, 1.0], [5.0, -3.0, 1.0])


def _accuracy_figures(n: int = 200, seed: int = 0) -> None:
    """Centroid errors over random poses, for docs/renderer.md."""
    rng = np.random.default_rng(seed)
    errs, bias = [], []
    while len(errs) < n:
        h, tilt = rng.uniform(0.5, 15.0), rng.uniform(0.0, math.radians(30.0))
        td = rng.uniform(-math.pi, math.pi)
        R = euler_to_rot(tilt * math.cos(td), tilt * math.sin(td), rng.uniform(-math.pi, math.pi))
        pos = np.array([0.0, 0.0, TOP_Z - h / max(0.3, float(R[2, 2]))])
        plat = place_platform(pos, R, rng.uniform(0.1, 0.9) * (CAM.width_px - 1),
                              rng.uniform(0.1, 0.9) * (CAM.height_px - 1))
        yaw = float(rng.uniform(-math.pi, math.pi))
        if not pad_in_view(pos, R, plat, yaw):
            continue
        ref = reference_centroid(CAM, pos, R, plat, yaw)
        errs.append(np.linalg.norm(weighted_centroid(CLEAN_RENDERER.render(pos, R, plat, yaw)) - ref))
        bias.append(np.linalg.norm(ref - CAM.project(CAM.world_to_cam(plat, pos, R))))
    e, b = np.array(errs), np.array(bias)
    print(f"{n} poses: centroid error median {np.median(e):.3f} px, p95 "
          f"{np.percentile(e, 95):.3f}, max {e.max():.3f}; perspective bias of the centroid "
          f"(reference vs projected centre) median {np.median(b):.3f} px, max {b.max():.3f}")


if __name__ == "__main__":
    _accuracy_figures()
