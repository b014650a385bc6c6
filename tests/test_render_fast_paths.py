"""The renderer's shortcuts change no pixel (session 4): the ground is not drawn where the
platform top hides it, a region draws the platform only where the region reads it, and a
drifting light relights only the texels a warp samples. Each is checked against the renderer
with the shortcut switched off, and each is checked to have been taken."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import cv2
import numpy as np
import pytest

from companion.geometry import PinholeCamera, euler_to_rot
from companion.profile import load_named_profile
from companion.sim import render as render_mod
from companion.sim.render import Renderer, RenderOptions

PROFILES = {name: load_named_profile(name) for name in ("paper", "px4_x500")}


Pose = tuple[Any, Any, Any, float, dict[str, Any], np.random.Generator]


def _low_poses(profile_name: str, n: int, seed: int, heights: tuple[float, float] = (0.6, 2.5),
               speed_mps: float = 3.0) -> Iterator[Pose]:
    """Low over the platform (its top fills much of the view), tilted, moving (blur on)."""
    prof = PROFILES[profile_name]
    top = prof.pad.platform_height_m
    side = min(prof.pad.platform_length_m, prof.pad.platform_width_m)
    rng = np.random.default_rng(seed)
    for i in range(n):
        h = side * float(rng.uniform(*heights))  # in units of the top's side
        pos = np.array([rng.normal(0, 0.1 * side), rng.normal(0, 0.1 * side), -(h + top)])
        R = euler_to_rot(rng.normal(0, 0.08), rng.normal(0, 0.08), rng.uniform(-3.2, 3.2))
        kw: dict[str, Any] = {
            "vel_ned_mps": rng.normal(0, speed_mps * [0.03, 0.3, 1.0][i % 3], 3),
            "omega_body_radps": rng.normal(0, 0.2, 3), "t_s": 0.37 * i,
            "platform_vel_ned_mps": rng.normal(0, 0.5, 3), "noise_pick": int(rng.integers(1 << 30))}
        plat = np.array([0.0, 0.0, -top])
        yaw = float(rng.uniform(-math.pi, math.pi))
        yield pos, R, plat, yaw, kw, rng


def _pair(profile_name: str, options: RenderOptions) -> tuple[Renderer, Renderer, PinholeCamera]:
    prof = PROFILES[profile_name]
    cam = PinholeCamera.from_config(prof.camera)
    return (Renderer(cam, prof.pad, options, np.random.default_rng(3)),
            Renderer(cam, prof.pad, options, np.random.default_rng(3)), cam)


def _region_at_pad(cam: PinholeCamera, pos: Any, R: Any, plat: Any, size: int
                   ) -> tuple[int, int, int, int]:
    u, v = cam.project(cam.world_to_cam(plat, pos, R))
    return (round(u) - size // 2, round(v) - size // 2, round(u) + size // 2, round(v) + size // 2)


@pytest.mark.parametrize("profile_name", ["paper", "px4_x500"])
def test_ground_hidden_by_the_top_is_not_drawn_and_no_pixel_changes(
        profile_name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    fast, plain, cam = _pair(profile_name, RenderOptions(light_period_s=2.0))
    plain._ground_hole = lambda *a, **k: None  # type: ignore[method-assign]
    holes: list[object] = []
    find = fast._ground_hole

    def spy(*a: Any, **k: Any) -> Any:
        hole = find(*a, **k)
        holes.append(hole)
        return hole

    fast._ground_hole = spy  # type: ignore[method-assign]
    warp_around = render_mod._warp_around  # the hole's content must not matter: poison it

    def poisoned(src: Any, Minv: Any, size: Any, hole: Any, fill: int) -> Any:
        return warp_around(src, Minv, size, hole, 255 - fill)

    monkeypatch.setattr(render_mod, "_warp_around", poisoned)
    for pos, R, plat, yaw, kw, rng in _low_poses(profile_name, 24, seed=1,
                                                 heights=(0.5, 1.5), speed_mps=0.5):
        region = None if len(holes) % 2 else _region_at_pad(cam, pos, R, plat,
                                                            int(rng.integers(150, 500)))
        a = fast.render(pos, R, plat, yaw, region=region, **kw)
        b = plain.render(pos, R, plat, yaw, region=region, **kw)
        assert np.array_equal(a, b), f"pose {pos}, region {region}"
    used = sum(h is not None for h in holes)
    assert used >= 8, f"the hole was used in {used} of {len(holes)} frames"


class _Cv2Spy:
    """companion.sim.render's cv2, with one function wrapped."""

    def __init__(self, name: str, wrapper: Any) -> None:
        self._name, self._wrapper = name, wrapper

    def __getattr__(self, name: str) -> Any:
        return self._wrapper if name == self._name else getattr(cv2, name)


@pytest.mark.parametrize("profile_name", ["paper", "px4_x500"])
def test_region_draws_only_what_it_reads_and_equals_the_full_frame(
        profile_name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Low over a large top: regions inside it (blur on, some at the frame's right edge) warp
    fewer platform pixels than the whole ROI and equal the full frame there."""
    full_r, region_r, cam = _pair(profile_name, RenderOptions())
    warped: list[int] = []

    def warp(src: Any, M: Any, size: tuple[int, int], **kw: Any) -> Any:
        if kw.get("borderMode") != cv2.BORDER_WRAP:  # the platform's, not the ground's
            warped.append(size[0] * size[1])
        return cv2.warpPerspective(src, M, size, **kw)

    monkeypatch.setattr(render_mod, "cv2", _Cv2Spy("warpPerspective", warp))
    H, W = cam.height_px, cam.width_px
    full_px = region_px = 0
    for i, (pos, R, plat, yaw, kw, rng) in enumerate(_low_poses(profile_name, 30, seed=2)):
        warped.clear()
        full = full_r.render(pos, R, plat, yaw, **kw)
        full_px += sum(warped)
        size = int(rng.integers(40, 200))
        x0 = W - size if i % 4 == 0 else int(rng.integers(0, W - size))
        y0 = int(rng.integers(0, H - size))
        region = (x0, y0, x0 + size, y0 + size)
        warped.clear()
        part = region_r.render(pos, R, plat, yaw, region=region, **kw)
        region_px += sum(warped)
        assert np.array_equal(part[y0 : y0 + size, x0 : x0 + size],
                              full[y0 : y0 + size, x0 : x0 + size]), f"region {region} at {pos}"
        assert not part[:y0].any() and not part[y0 + size :].any()
    assert region_px < 0.6 * full_px, (region_px, full_px)


def test_drifting_light_relights_only_the_sampled_texels(monkeypatch: pytest.MonkeyPatch
                                                         ) -> None:
    """The light changes every frame (a table per frame): regions inside the top relight only
    part of the platform level, and equal the full frame."""
    opts = RenderOptions(light_period_s=0.3, light_gain_amplitude=0.4,
                         light_offset_amplitude_dn=30.0, motion_blur=False)
    full_r, region_r, cam = _pair("px4_x500", opts)
    level_images = [lv.image for lv in region_r._platform]
    relit: list[bool] = []

    def lut(img: Any, table: Any) -> Any:
        for level in level_images:
            if np.shares_memory(img, level):
                relit.append(img.size < level.size)
        return cv2.LUT(img, table)

    monkeypatch.setattr(render_mod, "cv2", _Cv2Spy("LUT", lut))
    W, H = cam.width_px, cam.height_px
    for pos, R, plat, yaw, kw, _rng in _low_poses("px4_x500", 16, seed=3):
        full = full_r.render(pos, R, plat, yaw, **kw)
        region = _region_at_pad(cam, pos, R, plat, 64)
        part = region_r.render(pos, R, plat, yaw, region=region, **kw)
        x0, y0 = min(max(region[0], 0), W), min(max(region[1], 0), H)
        x1, y1 = min(max(region[2], 0), W), min(max(region[3], 0), H)
        assert np.array_equal(part[y0:y1, x0:x1], full[y0:y1, x0:x1])
    assert sum(relit) >= 8, f"{sum(relit)} partial relights of {len(relit)}"


def test_opencv_properties_the_shortcuts_rely_on() -> None:
    """warpPerspective with the matrix shifted onto a part of the destination computes that
    part exactly (any offset and width, every border mode used); filter2D of a row suffix that
    starts a whole number of 64-px vectors in computes it exactly, to the row's last pixel."""
    rng = np.random.default_rng(7)
    src = cv2.GaussianBlur(rng.integers(0, 256, (512, 512), dtype=np.uint8), (5, 5), 1.0)
    flags = cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP
    for _ in range(60):
        a, th = rng.uniform(0.3, 2.0), rng.uniform(0.0, 2 * math.pi)
        M = np.array([[a * math.cos(th), -a * math.sin(th), rng.uniform(0, 200)],
                      [a * math.sin(th), a * math.cos(th), rng.uniform(0, 200)],
                      [rng.normal(0, 3e-4), rng.normal(0, 3e-4), 1.0]])
        sx, sy = int(rng.integers(0, 200)), int(rng.integers(0, 150))
        w, h = int(rng.integers(1, 180)), int(rng.integers(1, 140))
        T = np.array([[1.0, 0.0, sx], [0.0, 1.0, sy], [0.0, 0.0, 1.0]])
        for border in (cv2.BORDER_WRAP, cv2.BORDER_CONSTANT, cv2.BORDER_TRANSPARENT):
            whole = cv2.warpPerspective(src, M, (384, 300), dst=np.zeros((300, 384), np.uint8),
                                        flags=flags, borderMode=border)
            part = cv2.warpPerspective(src, M @ T, (w, h), dst=np.zeros((h, w), np.uint8),
                                       flags=flags, borderMode=border)
            assert np.array_equal(part, whole[sy : sy + h, sx : sx + w])
    for _ in range(200):
        width = int(rng.integers(70, 700))
        img = cv2.GaussianBlur(rng.integers(0, 256, (24, width), dtype=np.uint8), (3, 3), 0.8)
        kernel = render_mod.blur_kernel(render_mod.MotionBlur(*rng.normal(0, 3, 2)), 12.0)
        if kernel.size >= render_mod._DFT_KERNEL_SIZE:
            continue
        x0 = int(rng.integers(1, width - 30)) // render_mod._SIMD_PX * render_mod._SIMD_PX
        reach = kernel.shape[0] // 2 + 1
        whole = cv2.filter2D(img, -1, kernel, borderType=cv2.BORDER_REPLICATE)
        suffix = cv2.filter2D(img[:, x0:].copy(), -1, kernel, borderType=cv2.BORDER_REPLICATE)
        assert np.array_equal(suffix[:, reach:], whole[:, x0 + reach :])


# -- session 5 (H4): the per-frame glue in floats and ndarray.dot, every pixel the same --------


def test_ndarray_dot_gives_the_bits_of_matmul_for_the_renderers_shapes() -> None:
    """The renderer's small products use ndarray.dot (≈ 0.5 µs against ≈ 1.2 µs for @): the
    same BLAS routines, so the same bits (with FMA: no Python float expression would do)."""
    rng = np.random.default_rng(11)
    for _ in range(3000):
        A = rng.normal(size=(3, 3)) * rng.uniform(0.01, 500.0)
        B = rng.normal(size=(3, 3)) * rng.uniform(0.01, 500.0)
        x = rng.normal(size=3) * rng.uniform(0.01, 50.0)
        P = rng.normal(size=(4, 3)) * 3.0
        Q = rng.normal(size=(4, 2))
        pairs = [(A, B), (A, B.T), (A, x), (A.T, x), (x, A), (P, A.T), (Q, B[:2, :2].T), (x, B[:, 2])]
        for a, b in pairs:
            assert np.array_equal(a.dot(b), a @ b), (a.shape, b.shape)


@pytest.mark.parametrize("profile_name", ["paper", "px4_x500"])
def test_float_pixels_and_the_scaled_homography_are_the_matrix_products(profile_name: str) -> None:
    """(x/z·f_x + c_x, y/z·f_y + c_y) in floats equals (x/z, y/z)·K[:2, :2]ᵀ + K[:2, 2] for the
    renderer's K at every divisor (no skew), and (S K)[r1 r2 t] equals S (K [r1 r2 t])."""
    r, _, _ = _pair(profile_name, RenderOptions())
    rng = np.random.default_rng(12)
    for scale, K in ((1, r._K), (2, r._SK[2]), (4, r._SK[4])):
        assert r._K_diag[scale] is not None
        pts = rng.normal(size=(400, 3)) * [3.0, 3.0, 1.0] + [0.0, 0.0, 0.5]
        pts[:, 2] = np.abs(pts[:, 2]) + 0.01
        ref = (pts[:, :2] / pts[:, 2:3]) @ K[:2, :2].T + K[:2, 2]
        assert np.array_equal(np.array(r._pixels(pts.tolist(), scale)), ref)
    for _ in range(300):
        R_cw = euler_to_rot(*rng.normal(0, 0.5, 3))
        c = rng.normal(0, 5.0, 3)
        for d in (2, 4):
            z = float(rng.normal())
            assert np.array_equal(r._plane_homography(r._SK[d], c, R_cw, z),
                                  r._S[d] @ r._plane_homography(r._K, c, R_cw, z))


def _mixed_poses(profile_name: str, n: int, seed: int) -> Iterator[Pose]:
    """High and low, tilted (some towards the horizon), moving: what a flight shows."""
    prof = PROFILES[profile_name]
    top = prof.pad.platform_height_m
    rng = np.random.default_rng(seed)
    for i in range(n):
        h = float(np.exp(rng.uniform(math.log(0.2), math.log(15.0))))
        pos = np.array([rng.normal(0, 0.2 * h), rng.normal(0, 0.2 * h), -(h + top)])
        pitch = rng.normal(0, 0.1) + (1.3 if i % 9 == 0 else 0.0)  # some with the sky in view
        R = euler_to_rot(rng.normal(0, 0.1), pitch, rng.uniform(-3.2, 3.2))
        kw: dict[str, Any] = {
            "vel_ned_mps": rng.normal(0, 2.0, 3), "omega_body_radps": rng.normal(0, 0.3, 3),
            "t_s": 0.02 * i, "platform_vel_ned_mps": rng.normal(0, 1.0, 3),
            "noise_pick": int(rng.integers(1 << 30))}
        yield pos, R, np.array([0.0, 0.0, -top]), float(rng.uniform(-3.2, 3.2)), kw, rng


@pytest.mark.parametrize("profile_name", ["paper", "px4_x500"])
def test_float_shortcuts_change_no_pixel(profile_name: str) -> None:
    """The renderer with session 5's shortcuts switched off (projections through the matrix
    product, the sky test without its float pre-check, the texel box always computed) draws
    the same frames, full and regions, and each shortcut is taken."""
    fast, plain, cam = _pair(profile_name, RenderOptions(light_period_s=2.0))
    plain._K_diag = dict.fromkeys(plain._K_diag)  # type: ignore[assignment]
    plain._sky_precheck_margin = math.inf
    plain._skip_whole_relight = False
    skipped: list[bool] = []
    lit = fast._lit_platform

    def spy(lv: Any, lut: Any, Minv: Any, size: Any) -> Any:
        skipped.append(size is None)
        return lit(lv, lut, Minv, size)

    fast._lit_platform = spy  # type: ignore[method-assign]
    for i, (pos, R, plat, yaw, kw, rng) in enumerate(_mixed_poses(profile_name, 40, seed=13)):
        size = int(rng.integers(60, 400))
        for region in (None, _region_at_pad(cam, pos, R, plat, size) if i % 9 else (0, 0, 200, 90)):
            a = fast.render(pos, R, plat, yaw, region=region, **kw)
            b = plain.render(pos, R, plat, yaw, region=region, **kw)
            assert np.array_equal(a, b), f"pose {i}, region {region}"
    assert sum(skipped) >= 20, f"the texel box was skipped {sum(skipped)} times of {len(skipped)}"
