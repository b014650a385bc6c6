"""The onboard camera of the simulated world: a fast plane-homography renderer.

The world is the ground plane z = 0 (NED) and the platform: a box whose top is a rectangle
``platform_length_m`` along its heading × ``platform_width_m`` across, at the height given by
``platform_pos_ned`` (the pad centre on the top), with the pad artwork centred on it.

Pad orientation (the detector's and tracker's heading depend on it): at ``platform_yaw_rad`` ψ
the platform's heading is (cos ψ, sin ψ, 0) in NED (north at ψ = 0, east at ψ = π/2). The
artwork's top edge (image row 0) points along the heading and its columns increase towards
the platform's right (starboard, (−sin ψ, cos ψ, 0)). A camera looking straight down whose image
top points along the heading therefore sees the artwork upright and unmirrored, exactly as
``pad_artwork`` returns it.

Method (docs/renderer.md): for a plane z = z0, plane coordinates (north, east) map to pixels by
the homography H = K [r1 r2 t] with r1, r2 the first two columns of R_cam_world and
t = R_cam_world ((0, 0, z0) − c), c the camera centre. The ground is warped from a mip-mapped
canvas at a reduced resolution and upsampled; the platform top is warped at full resolution,
only inside its bounding box, from the mip level matching the pixel footprint, and composited
by OpenCV's transparent border (within ~0.27 m of the pad, where its finest texels span two
pixels or more, it is drawn at the ground's resolution instead). Pixel centres are at integer coordinates throughout (OpenCV's
convention, c_x = (W − 1)/2 for a centred principal point), so the rendered pad agrees with
``PinholeCamera.project``.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, NamedTuple

import cv2
import numpy as np
from numpy.typing import NDArray
from pydantic import Field, model_validator

from companion.geometry import PinholeCamera, euler_to_rot
from companion.profile import Model, NonNeg, Pad, Pos
from companion.sim import textures
from companion.sim.textures import DistractorKind, TextureName
from companion.vision.pad import pad_artwork

Gray = NDArray[np.uint8]
FloatArray = NDArray[np.float64]

NEAR_M = 0.01  # nearest depth drawn
HORIZON_DOWN = 0.02  # rays pointing less than this far down (per unit depth) show the sky
# corners of the platform top in units of half its length (forward) and half its width (right)
_ALONG = np.array([1.0, 1.0, -1.0, -1.0])
_ACROSS = np.array([-1.0, 1.0, 1.0, -1.0])


class RenderOptions(Model):
    """What the simulated camera sees and how it degrades the picture."""

    ground_texture: TextureName = "grass"
    ground_m_per_px: Pos = Field(default=0.005, le=1.0, description="ground texture pixel size")
    ground_gray: int = Field(default=110, ge=0, le=255, description="mean gray of the ground")
    ground_downscale: Literal[1, 2, 4] = Field(
        default=2, description="the ground is warped at 1/n resolution and upsampled"
    )
    sky_gray: int = Field(default=200, ge=0, le=255)

    platform_texture: TextureName = "flat"
    platform_gray: int = Field(default=70, ge=0, le=255, description="mean gray of the top")
    platform_side_gray: int = Field(default=50, ge=0, le=255)
    pad_resolution_px: int = Field(default=512, ge=64, le=4096, description="power of two")

    distractors: int = Field(default=0, ge=0, le=2000, description="marks on the ground")
    distractor_kinds: tuple[DistractorKind, ...] = ("ring", "disc", "letter", "square")
    distractor_radius_m: Pos = Field(default=6.0, description="around the clutter centre")
    distractor_size_m: tuple[Pos, Pos] = (0.15, 0.6)
    platform_distractors: int = Field(
        default=0, ge=0, le=50, description="marks on the platform top, outside the pad"
    )

    light_gain: Pos = Field(default=1.0, le=4.0)
    light_offset_dn: float = Field(default=0.0, ge=-255.0, le=255.0)
    light_gain_amplitude: NonNeg = Field(default=0.05, le=0.9, description="slow gain drift")
    light_offset_amplitude_dn: NonNeg = Field(default=3.0, le=128.0)
    light_period_s: Pos = 30.0
    gradient_strength: NonNeg = Field(
        default=0.0, le=1.0, description="soft shadow: darkening across the image, 0 = none"
    )

    noise_std_dn: NonNeg = Field(default=2.0, le=50.0)
    noise_frames: int = Field(default=4, ge=1, le=64)
    exposure_s: NonNeg = Field(default=0.004, le=0.1)
    motion_blur: bool = True
    blur_threshold_px: NonNeg = 0.5
    max_blur_px: Pos = Field(default=12.0, le=64.0)
    jpeg_quality: int | None = Field(default=None, ge=1, le=100)

    @model_validator(mode="after")
    def _consistent(self) -> RenderOptions:
        n = self.pad_resolution_px
        if n & (n - 1):
            raise ValueError(f"pad_resolution_px = {n} must be a power of two")
        lo, hi = self.distractor_size_m
        if lo > hi:
            raise ValueError("distractor_size_m must be (smallest, largest)")
        if self.distractors and not self.distractor_kinds:
            raise ValueError("distractors need at least one of distractor_kinds")
        return self


@dataclass(frozen=True)
class MotionBlur:
    """The blur of one frame: image motion over the exposure, in pixels."""

    du_px: float
    dv_px: float


class _Window(NamedTuple):
    """The part of the canvas one render draws: [x0, x1) × [y0, y1) (full-resolution pixels,
    x0 and y0 multiples of the ground's divisor); ``inner`` the region asked for. (An
    immutable named tuple rather than a frozen dataclass: one is made per frame, and a frozen
    dataclass' field-by-field construction cost a few µs.)"""

    x0: int
    y0: int
    x1: int
    y1: int
    canvas_w: int
    canvas_h: int
    inner: tuple[int, int, int, int]

    @property
    def full(self) -> bool:
        return (self.x0, self.y0, self.x1, self.y1) == (0, 0, self.canvas_w, self.canvas_h)

    def size(self, q: int) -> tuple[int, int]:
        """(width, height) at 1/q resolution: the canvas' pixels ⌊x0/q⌋ … ⌈x1/q⌉."""
        return -(-self.x1 // q) - self.x0 // q, -(-self.y1 // q) - self.y0 // q



def _vec3(name: str, v: object) -> FloatArray:
    a = np.asarray(v, dtype=np.float64)
    if a.shape == (3,):
        x, y, z = a.tolist()
        if math.isfinite(x) and math.isfinite(y) and math.isfinite(z):
            return a
    raise ValueError(f"{name} must be 3 finite numbers, got {v!r}")


def _clip_polygon(poly: FloatArray, normal: FloatArray, offset: float) -> FloatArray:
    """Sutherland–Hodgman: the part of a convex polygon (N×D) where normal·p + offset ≥ 0."""
    out: list[FloatArray] = []
    n = len(poly)
    d = poly.dot(normal) + offset
    for i in range(n):
        j = (i + 1) % n
        if d[i] >= 0.0:
            out.append(poly[i])
        if (d[i] >= 0.0) != (d[j] >= 0.0):
            s = d[i] / (d[i] - d[j])
            out.append(poly[i] + s * (poly[j] - poly[i]))
    return np.array(out).reshape(-1, poly.shape[1])


def _inv3(M: FloatArray) -> FloatArray:
    """Inverse of a 3×3 homography (cv2.invert is several times quicker than numpy here)."""
    ok, inv = cv2.invert(M)
    if not ok:
        raise ValueError("singular homography: the plane is seen edge-on")
    return np.asarray(inv)


def _lit(gray: int, lut: Gray | None) -> int:
    return gray if lut is None else int(lut[gray])


_EYE3 = np.eye(3)


def _translation(dx: float, dy: float) -> FloatArray:
    t = _EYE3.copy()  # quicker than np.array of nested lists
    t[0, 2] = dx
    t[1, 2] = dy
    return t


def _warp_around(src: Gray, Minv: FloatArray, size: tuple[int, int],
                 hole: tuple[int, int, int, int] | None, fill: int) -> Gray:
    """cv2.warpPerspective (bilinear, inverse map, wrapping border) of a destination of
    ``size``, except inside ``hole`` = (x0, y0, x1, y1), filled with ``fill``: the parts
    around it are warped with the matrix shifted onto them, which computes every pixel as the
    single warp does."""
    flags = cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP
    if hole is None:
        return np.asarray(cv2.warpPerspective(src, Minv, size, flags=flags,
                                              borderMode=cv2.BORDER_WRAP), dtype=np.uint8)
    w, h = size
    x0, y0, x1, y1 = hole
    out = np.empty((h, w), dtype=np.uint8)
    for r0, r1 in ((0, y0), (y1, h)):  # whole rows above and below: contiguous, in place
        if r1 > r0:
            cv2.warpPerspective(src, Minv.dot(_translation(0.0, r0)), (w, r1 - r0), dst=out[r0:r1],
                                flags=flags, borderMode=cv2.BORDER_WRAP)
    for c0, c1 in ((0, x0), (x1, w)):
        if c1 > c0:
            out[y0:y1, c0:c1] = cv2.warpPerspective(src, Minv.dot(_translation(c0, y0)),
                                                    (c1 - c0, y1 - y0), flags=flags,
                                                    borderMode=cv2.BORDER_WRAP)
    out[y0:y1, x0:x1] = fill
    return out


class Renderer:
    """Renders the downward camera's grayscale frame for a vehicle and platform pose.

    All randomness (textures, distractor placement, lighting phases, sensor noise) comes from
    ``rng``; the same seed and the same sequence of calls give the same frames.
    """

    def __init__(
        self,
        camera: PinholeCamera,
        pad: Pad,
        options: RenderOptions,
        rng: np.random.Generator,
        *,
        clutter_centre_ne_m: tuple[float, float] = (0.0, 0.0),
        artwork: Gray | None = None,
    ) -> None:
        self.camera = camera
        self._R_cam_body = camera.R_body_cam.T  # a view, as R_body_cam.T was taken per frame
        self.pad = pad
        self.options = o = options
        self._rng = rng
        W, H = camera.width_px, camera.height_px

        # render canvas: the undistorted pinhole image (larger than the frame when distorted)
        self._K = camera.K
        self._canvas_wh = (W, H)
        self._distort_maps: tuple[NDArray[Any], NDArray[Any]] | None = None
        if camera.has_distortion:
            self._setup_distortion()

        # ground
        ground_tex = textures.base_texture(o.ground_texture, o.ground_gray, rng)
        cn, ce = clutter_centre_ne_m
        marks = []
        for _ in range(o.distractors):
            r = o.distractor_radius_m * math.sqrt(rng.random())
            a = rng.uniform(0.0, 2.0 * math.pi)
            marks.append((cn + r * math.cos(a), ce + r * math.sin(a),
                          float(rng.uniform(*o.distractor_size_m))))
        self._ground = textures.ground_textures(
            ground_tex, o.ground_m_per_px, (cn, ce), o.distractor_radius_m + o.distractor_size_m[1],
            marks, o.distractor_kinds, rng,
        )

        # platform top with the pad
        art = pad_artwork(pad, o.pad_resolution_px) if artwork is None else np.asarray(artwork)
        if art.dtype != np.uint8 or art.ndim != 2 or art.shape[0] != art.shape[1]:
            raise ValueError("artwork must be a square uint8 grayscale image")
        top_tex = textures.base_texture(o.platform_texture, o.platform_gray, rng)
        self._platform = textures.platform_levels(
            art, pad.size_m, pad.platform_length_m, pad.platform_width_m, top_tex,
            self._platform_marks(rng), o.distractor_kinds, rng,
        )

        Wc, Hc = self._canvas_wh
        # the top's corners along the platform's heading and to its right (m)
        self._corner_offsets_m = np.column_stack([_ALONG * (pad.platform_length_m / 2),
                                                  _ACROSS * (pad.platform_width_m / 2)])
        self._K_inv = np.linalg.inv(self._K)
        self._fx_canvas = float(self._K[0, 0])
        self._K_inv_rows = tuple(tuple(r) for r in self._K_inv.tolist())
        self._corners = np.array([[-0.5, -0.5], [Wc - 0.5, -0.5], [Wc - 0.5, Hc - 0.5],
                                  [-0.5, Hc - 0.5]])
        self._corner_uv = ((-0.5, Wc - 0.5), (-0.5, Hc - 0.5))  # (left, right), (top, bottom)
        # session 5's float shortcuts (the tests switch them off and compare): the sky test's
        # margin over the floats' rounding, and skipping the texel box when S holds the top
        self._sky_precheck_margin = 1e-9
        self._skip_whole_relight = True
        self._small_corners = {}
        self._small_centre = {}
        # per-frame constants, built once: full-resolution pixels → 1/d, the intrinsics at
        # 1/d, the ground's level pixels → plane metres
        self._S = {d: np.diag([1.0 / d, 1.0 / d, 1.0]) for d in (1, 2, 4)}
        self._SK = {d: self._S[d] @ self._K for d in (1, 2, 4)}
        self._ground_A = [self._ground.A(lv) for lv in range(len(self._ground.bare))]
        # the platform's intrinsics by its resolution divisor: K[:2, :2].T and K[:2, 2] (the
        # same views as taken per frame), and the canvas' f_x over theirs
        Ks = {1: self._K, **{d: self._SK[d] for d in (2, 4)}}
        self._K_xy = {s: (K[:2, :2].T, K[:2, 2]) for s, K in Ks.items()}
        self._K_diag = {s: ((float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]))
                            if K[0, 1] == 0.0 and K[1, 0] == 0.0 else None) for s, K in Ks.items()}
        self._fx_ratio = {s: float(self._K[0, 0] / K[0, 0]) for s, K in Ks.items()}
        for d in (1, 2, 4):
            ws, hs = -(-Wc // d) - 1.0, -(-Hc // d) - 1.0
            self._small_corners[d] = np.array([[0.0, 0.0, 1.0], [ws, 0.0, 1.0], [ws, hs, 1.0],
                                               [0.0, hs, 1.0]])
            self._small_centre[d] = np.array([ws / 2.0, hs / 2.0, 1.0])
        self._levels = np.arange(256, dtype=np.float64)
        self._lit_cache: dict[int, tuple[Gray, Gray]] = {}
        self._last_lut: Gray | None = None
        self._last_lut_bytes = b""

        # sensor: lighting phases, gradient, noise frames (positive and negative parts)
        self._light_phase = rng.uniform(0.0, 2.0 * math.pi, 2)
        self._light_phase_f = tuple(self._light_phase.tolist())  # the same doubles, as floats
        self._gradient: Gray | None = None
        if o.gradient_strength > 0.0:
            ang = rng.uniform(0.0, 2.0 * math.pi)
            yy, xx = np.mgrid[0:H, 0:W].astype(np.float64)
            ramp = (xx - (W - 1) / 2) * math.cos(ang) + (yy - (H - 1) / 2) * math.sin(ang)
            ramp = (ramp - ramp.min()) / max(1e-9, float(np.ptp(ramp)))
            self._gradient = np.rint(255.0 * (1.0 - o.gradient_strength * ramp)).astype(np.uint8)
        self._noise_margin = 32
        self._noise: list[tuple[Gray, Gray]] = []
        if o.noise_std_dn > 0.0:
            m = self._noise_margin
            for _ in range(o.noise_frames):
                n = np.rint(rng.normal(0.0, o.noise_std_dn, (H + m, W + m)))
                n = np.clip(n, -255, 255)
                self._noise.append((np.maximum(n, 0).astype(np.uint8),
                                    np.maximum(-n, 0).astype(np.uint8)))

    # -- construction helpers --

    def _setup_distortion(self) -> None:
        """Map each distorted frame pixel to the undistorted canvas it samples from."""
        cam = self.camera
        W, H = cam.width_px, cam.height_px
        vv, uu = np.mgrid[0:H, 0:W].astype(np.float64)
        pts = np.stack([uu, vv], axis=-1).reshape(-1, 1, 2)
        criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-12)
        und = cv2.undistortPointsIter(pts, cam.K, np.asarray(cam.dist), np.eye(3), cam.K, criteria)
        und = und.reshape(H, W, 2)
        lo = np.floor(np.nanmin(und.reshape(-1, 2), axis=0)) - 2.0
        hi = np.ceil(np.nanmax(und.reshape(-1, 2), axis=0)) + 2.0
        lo = np.maximum(lo, [-W, -H])  # a guard against wild distortion models
        hi = np.minimum(hi, [2 * W, 2 * H])
        ox, oy = float(lo[0]), float(lo[1])
        self._canvas_wh = (int(hi[0] - lo[0]) + 1, int(hi[1] - lo[1]) + 1)
        self._K = cam.K.copy()
        self._K[0, 2] -= ox
        self._K[1, 2] -= oy
        mx = (und[..., 0] - ox).astype(np.float32)
        my = (und[..., 1] - oy).astype(np.float32)
        m1, m2 = cv2.convertMaps(mx, my, cv2.CV_16SC2)
        self._distort_maps = (np.asarray(m1), np.asarray(m2))

    def _platform_marks(self, rng: np.random.Generator) -> list[tuple[float, float, float]]:
        """Marks on the platform top that fit outside the pad's square; skipped if none fit."""
        o, p = self.options, self.pad
        half_l, half_w, half_pad = p.platform_length_m / 2, p.platform_width_m / 2, p.size_m / 2
        marks: list[tuple[float, float, float]] = []
        for _ in range(o.platform_distractors):
            for _try in range(20):
                size = float(rng.uniform(*o.distractor_size_m))
                room_l, room_w = half_l - size / 2, half_w - size / 2
                if room_l <= 0.0 or room_w <= 0.0:
                    continue  # larger than the top
                f = float(rng.uniform(-room_l, room_l))
                r = float(rng.uniform(-room_w, room_w))
                if max(abs(f), abs(r)) - size / 2 > half_pad:  # clear of the pad's square
                    marks.append((f, r, size))
                    break
        return marks

    # -- per frame --

    def render(
        self,
        vehicle_pos_ned: FloatArray,
        R_world_body: FloatArray,
        platform_pos_ned: FloatArray,
        platform_yaw_rad: float,
        *,
        vel_ned_mps: FloatArray | None = None,
        omega_body_radps: FloatArray | None = None,
        t_s: float = 0.0,
        platform_vel_ned_mps: FloatArray | None = None,
        region: tuple[int, int, int, int] | None = None,
        noise_pick: int | None = None,
    ) -> Gray:
        """The camera frame (height_px, width_px) uint8 at time t_s (mid-exposure).

        ``vel_ned_mps`` and ``omega_body_radps`` (the vehicle's) blur the frame over the
        exposure; the platform is blurred by the motion relative to it, using
        ``platform_vel_ned_mps`` (None: the platform stands still).

        ``region`` = (x0, y0, x1, y1) renders only the pixels x0 ≤ u < x1, y0 ≤ v < y1 (and a
        margin around them, so that every filter sees the same neighbours): they equal the full
        frame's there; the rest of the returned frame is 0. Whole-frame effects (lens distortion,
        JPEG, a blur kernel large enough for OpenCV to filter by DFT) render the full frame
        (then cropped the same way). ``noise_pick`` (from :meth:`draw_noise_pick`)
        is the sensor noise of this frame; None draws it now from the generator.
        """
        if noise_pick is None:
            noise_pick = self.draw_noise_pick()
        crop = region  # the part returned (the window drawn may be all of the frame)
        pos = _vec3("vehicle_pos_ned", vehicle_pos_ned)
        R_wb = np.asarray(R_world_body, dtype=np.float64)
        if R_wb.shape != (3, 3) or not math.isfinite(sum(R_wb.ravel().tolist())):  # NaN, ±inf propagate
            raise ValueError("R_world_body must be a finite 3x3 rotation matrix")
        plat = _vec3("platform_pos_ned", platform_pos_ned)
        if not math.isfinite(platform_yaw_rad) or not math.isfinite(t_s):
            raise ValueError("platform_yaw_rad and t_s must be finite")
        cam = self.camera
        c = cam.cam_position_world(pos, R_wb)
        R_cw = cam.R_world_cam(R_wb).T
        lut = self._lut(t_s)
        o = self.options
        yaw = float(platform_yaw_rad)
        d: int = o.ground_downscale
        Wc, Hc = self._canvas_wh
        # the top's corners in the camera frame, once a frame (None: the camera is not above it)
        top_cam = (None if c[2] >= float(plat[2]) - NEAR_M
                   else (self._top_corners(plat, yaw) - c).dot(R_cw.T))
        # Close to the pad its finest texels span ≥ d pixels: the platform then loses nothing
        # drawn at 1/d resolution with the ground, and when its top fills the view, the ground
        # is not drawn at all.
        footprint = self._pad_footprint(c, R_cw, plat)
        platform_small = d > 1 and self._platform[0].texel_m >= d * footprint
        plat_scale = d if platform_small else 1  # the resolution divisor the platform is drawn at

        # motion blur kernels (in the pixels each layer is drawn at)
        k_ground = k_plat = None
        if o.motion_blur and (vel_ned_mps is not None or omega_body_radps is not None):
            vel = np.zeros(3) if vel_ned_mps is None else _vec3("vel_ned_mps", vel_ned_mps)
            w_cam = (None if omega_body_radps is None  # the rate in the camera frame, once
                     else self._R_cam_body.dot(_vec3("omega_body_radps", omega_body_radps)))
            du, dv = self._image_motion(c, R_cw, vel, w_cam, 0.0)
            if math.hypot(du, dv) > o.blur_threshold_px:
                k_ground = _kernel_for(du, dv, 1.0 / d, o.max_blur_px / d)
            if platform_vel_ned_mps is not None:  # the platform blurs by the relative motion
                vel = vel - _vec3("platform_vel_ned_mps", platform_vel_ned_mps)
            du, dv = self._image_motion(c, R_cw, vel, w_cam, float(plat[2]))
            if math.hypot(du, dv) > o.blur_threshold_px:
                k_plat = _kernel_for(du, dv, 1.0 / plat_scale, o.max_blur_px / plat_scale)

        if ((k_ground is not None and k_ground.size >= _DFT_KERNEL_SIZE)
                or (k_plat is not None and k_plat.size >= _DFT_KERNEL_SIZE)):
            region = None  # OpenCV filters by DFT: every pixel reads all of them (then cropped)
        win = self._window(region, d, self._margin(d, k_ground, k_plat, plat_scale))
        small: NDArray[Any]
        w_s, h_s = win.size(d)
        top_gray = _lit(o.platform_gray, lut)
        hole = None
        if platform_small and self._top_covers_view(c, R_cw, plat, footprint, top_cam):
            small = np.full((h_s, w_s), top_gray, dtype=np.uint8)
        else:
            hkg = 0 if k_ground is None else k_ground.shape[0] // 2
            hole = self._ground_hole(c, R_cw, plat, yaw, footprint * plat_scale, win, hkg,
                                     top_cam)
            small = self._render_ground(c, R_cw, lut, k_ground, win, hole)
        if platform_small:
            self._render_platform(small, self._SK[d], (-(-Wc // d), -(-Hc // d)),
                                  (win.x0 // d, win.y0 // d), c, R_cw, plat, yaw, footprint,
                                  lut, k_plat, win.inner, d, top_cam)
        img: NDArray[Any] = small
        if not platform_small and hole == (0, 0, w_s, h_s):
            # the top covers the window: every pixel is drawn by the platform
            img = np.full(win.size(1)[::-1], top_gray, dtype=np.uint8)
        up = 1 if img is not small else d
        while up > 1:  # Gaussian 2x upsampling, cheaper than cv2.resize here
            up //= 2
            img = cv2.pyrUp(img, dstsize=win.size(up))
        frame = np.asarray(img, dtype=np.uint8)
        self._fill_sky(frame, R_cw, lut, win)
        if not platform_small:
            self._render_platform(frame, self._K, (Wc, Hc), (win.x0, win.y0), c, R_cw, plat,
                                  yaw, footprint, lut, k_plat, win.inner, 1, top_cam)
        if self._distort_maps is not None:
            frame = np.asarray(cv2.remap(frame, *self._distort_maps, cv2.INTER_LINEAR,
                                         borderMode=cv2.BORDER_CONSTANT,
                                         borderValue=_lit(o.sky_gray, lut)), dtype=np.uint8)
        if crop is None or o.jpeg_quality is not None:  # JPEG: a whole-frame effect
            # in place: frame is this call's own array (pyrUp's, remap's, the ground's or a fill)
            frame = self._sensor(frame, noise_pick, win.x0, win.y0, dst=frame)
            if crop is None:
                return frame
        region = crop
        H, W = cam.height_px, cam.width_px  # the frame's (the canvas' unless distorted)
        x0, y0 = min(max(0, int(region[0])), W), min(max(0, int(region[1])), H)
        x1, y1 = min(max(x0, int(region[2])), W), min(max(y0, int(region[3])), H)
        out = np.zeros((H, W), dtype=np.uint8)
        part = frame[y0 - win.y0 : y1 - win.y0, x0 - win.x0 : x1 - win.x0]
        if o.jpeg_quality is not None:
            out[y0:y1, x0:x1] = part
        elif part.size:  # the sensor's pixel-wise effects on the region only, into the frame
            self._sensor(part, noise_pick, x0, y0, dst=out[y0:y1, x0:x1])
        return out

    @staticmethod
    def _margin(d: int, k_ground: NDArray[np.float32] | None, k_plat: NDArray[np.float32] | None,
                plat_scale: int) -> int:
        """Full-resolution pixels around a region that its pixels depend on: the ground's blur
        (its half kernel, in ground pixels) and upsampling (≤ 2 ground pixels, with its border),
        cv2.filter2D's last ≤ 3 px of a row (they depend on where the row starts), and the
        platform's reach (``_render_platform``); 2 px more."""
        hg = 0 if k_ground is None else k_ground.shape[0] // 2 + 3
        ground = d * (hg + (2 if d > 1 else 0))
        hp = 0 if k_plat is None else k_plat.shape[0] // 2 + 4
        platform = plat_scale * (hp + (3 if plat_scale > 1 else 0))
        return max(ground, platform) + 2

    def _window(self, region: tuple[int, int, int, int] | None, d: int, m: int = 0) -> _Window:
        """The part of the canvas to draw: all of it, or the region with a margin of m px,
        aligned to the ground's resolution divisor so that its pixels fall on the same grid."""
        Wc, Hc = self._canvas_wh
        if region is None or self._distort_maps is not None or self.options.jpeg_quality:
            return _Window(0, 0, Wc, Hc, Wc, Hc, (0, 0, Wc, Hc))
        x0, y0, x1, y1 = int(region[0]), int(region[1]), int(region[2]), int(region[3])
        x0, y0 = min(max(0, x0), Wc), min(max(0, y0), Hc)
        x1, y1 = min(max(x0, x1), Wc), min(max(y0, y1), Hc)
        ey0, ey1 = max(0, (y0 - m) // d * d), min(Hc, -(-(y1 + m) // d) * d)
        ex0, ex1 = max(0, (x0 - m) // d * d), min(Wc, -(-(x1 + m) // d) * d)
        if ex1 == Wc:
            # a row ending at the canvas' edge: filter2D computes its last pixels as the
            # canvas' own row does only if it starts a whole number of SIMD vectors (64 px at
            # every resolution) from the canvas' start
            ex0 = ex0 // (_SIMD_PX * d) * (_SIMD_PX * d)
        return _Window(ex0, ey0, ex1, ey1, Wc, Hc, (x0, y0, x1, y1))

    @staticmethod
    def _plane_homography(K: FloatArray, c: FloatArray, R_cw: FloatArray, z_m: float
                          ) -> FloatArray:
        """Plane (north, east) at z = z_m → pixels: H = K [r1 r2 t].

        This is the pinhole projection of eq. (4) (in OpenCV's camera frame, READING.md) of the
        points (north, east, z_m): p_cam = R_cam_world (p − c) = north·r1 + east·r2 + t."""
        Rt = R_cw.copy()
        Rt[:, 2] = R_cw.dot(np.array([0.0, 0.0, z_m]) - c)  # [r1 r2 t]
        return np.asarray(K.dot(Rt))

    def _pad_footprint(self, c: FloatArray, R_cw: FloatArray, plat: FloatArray) -> float:
        """Size on the top of one full-resolution pixel at the pad: dist / (f·sqrt(cos i))."""
        pc = R_cw.dot(plat - c)
        x, y, z = pc.tolist()
        dist = max(NEAR_M, math.sqrt(x * x + y * y + z * z))
        cos_inc = max(0.05, abs(float(pc.dot(R_cw[:, 2]))) / dist)
        return dist / (self._fx_canvas * math.sqrt(cos_inc))

    def _pixels(self, rows: list[Any], scale: int) -> list[tuple[float, float]]:
        """Pixels (u, v) of camera-frame points (x, y, z), z > 0, with the intrinsics at
        1/``scale``: (x/z·f_x + c_x, y/z·f_y + c_y) in floats, the same operations and bits as
        the matrix product (x/z, y/z)·K[:2, :2]ᵀ + K[:2, 2] of a K without skew (each of its
        elements is one product plus an exact zero); with skew, that product."""
        fc = self._K_diag[scale]
        if fc is None:
            K_xy_T, K_c = self._K_xy[scale]
            pts = np.array(rows)
            return [(u, v) for u, v in ((pts[:, :2] / pts[:, 2:3]).dot(K_xy_T) + K_c).tolist()]
        fx, fy, cx, cy = fc
        return [(x / z * fx + cx, y / z * fy + cy) for x, y, z in rows]

    def _top_corners(self, plat: FloatArray, yaw: float) -> FloatArray:
        """The top's corners (4×3, NED): forward (cos ψ, sin ψ, 0), right (−sin ψ, cos ψ, 0)."""
        cy_, sy_ = math.cos(yaw), math.sin(yaw)
        axes = np.array([[cy_, sy_, 0.0], [-sy_, cy_, 0.0]])
        return np.asarray(self._corner_offsets_m.dot(axes) + plat)

    def _top_covers_view(self, c: FloatArray, R_cw: FloatArray, plat: FloatArray,
                         footprint: float, top_cam: FloatArray | None) -> bool:
        """Whether the platform top hides the whole frame (then the ground is not drawn)."""
        p = self.pad
        Wc, Hc = self._canvas_wh
        if min(p.platform_length_m, p.platform_width_m) / footprint < min(Wc, Hc):
            return False  # too small to cover the frame
        if top_cam is None:
            return False
        if (top_cam[:, 2] < NEAR_M).any():
            return False
        q = np.array(self._pixels(top_cam.tolist(), 1))
        # every frame corner (2 px outside) on the inner side of every edge of the convex top
        corners = self._corners * 1.0 + np.sign(self._corners - self._corners.mean(axis=0)) * 2
        edges = np.roll(q, -1, axis=0) - q
        rel = corners[:, None, :] - q[None, :, :]
        cross = edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0]
        return bool((cross > 0.0).all() or (cross < 0.0).all())

    def _ground_hole(self, c: FloatArray, R_cw: FloatArray, plat: FloatArray, yaw: float,
                     level_footprint_m: float, win: _Window, hkg: int,
                     top_cam: FloatArray | None) -> tuple[int, int, int, int] | None:
        """A rectangle of the window's ground pixels (1/d resolution, window coordinates,
        [x0, x1) × [y0, y1)) that no pixel of the frame depends on: the platform top's warp
        overwrites every full-resolution pixel that those ground pixels reach through the
        ground's blur (hkg px) and the upsampling (≤ 2 px), so the ground is not drawn there;
        None when there is none worth skipping.

        The rectangle is inscribed in the top's image, 3 px inside its edges, and its corners
        are checked to sample the platform level at least 2 texels inside (the homography maps
        the convex rectangle onto the convex quadrilateral of its corners' images)."""
        d: int = self.options.ground_downscale
        top_z = float(plat[2])
        m = hkg + 3  # in ground pixels
        side_px = min(self.pad.platform_length_m, self.pad.platform_width_m) / level_footprint_m
        if c[2] >= top_z - NEAR_M or max(0.0, side_px / d - 2 * m - 4) ** 2 < _MIN_HOLE_PX:
            return None  # the top's image (about side_px across) holds no hole worth it
        assert top_cam is not None  # the camera is above the top
        rows = top_cam.tolist()
        if min(r[2] for r in rows) < NEAR_M:
            return None
        K = self._K
        q = self._pixels(rows, 1)
        xs, ys = sorted(u for u, _ in q), sorted(v for _, v in q)
        rx0, rx1, ry0, ry1 = xs[1] + 3.0, xs[2] - 3.0, ys[1] + 3.0, ys[2] - 3.0
        # ground pixels i reach the full-resolution pixels d·(i ± m) ± d: all inside r
        hx0, hx1 = math.ceil(rx0 / d) + 1 + m, math.floor(rx1 / d) - m
        hy0, hy1 = math.ceil(ry0 / d) + 1 + m, math.floor(ry1 / d) - m
        # the part in the window (what it reaches outside the window is not drawn)
        cx0, cx1 = max(hx0, win.x0 // d), min(hx1, -(-win.x1 // d))
        cy0, cy1 = max(hy0, win.y0 // d), min(hy1, -(-win.y1 // d))
        w_s, h_s = win.size(d)
        area = (cx1 - cx0) * (cy1 - cy0) if cx1 > cx0 and cy1 > cy0 else 0
        if area < max(_MIN_HOLE_PX, _MIN_HOLE_FRACTION * w_s * h_s):
            return None  # not worth the extra warps
        lv = textures.platform_level_for(self._platform, level_footprint_m)
        cy_, sy_ = math.cos(yaw), math.sin(yaw)
        T_plat = np.array([[cy_, -sy_, plat[0]], [sy_, cy_, plat[1]], [0.0, 0.0, 1.0]])
        Minv = _inv3(self._plane_homography(K, c, R_cw, top_z).dot(T_plat).dot(lv.A))
        # the full-resolution pixels the hole reaches: its ground pixels ± m, times d
        ax0, ax1 = d * (hx0 - m) - d, d * (hx1 - 1 + m) + d
        ay0, ay1 = d * (hy0 - m) - d, d * (hy1 - 1 + m) + d
        t = np.array([[ax0, ay0, 1.0], [ax1, ay0, 1.0], [ax1, ay1, 1.0], [ax0, ay1, 1.0]]).dot(Minv.T)
        if min(t[:, 2].tolist()) <= 0.0:
            return None
        tx, ty = (t[:, 0] / t[:, 2]).tolist(), (t[:, 1] / t[:, 2]).tolist()
        th, tw = lv.image.shape
        if min(tx) < 2.0 or max(tx) > tw - 3.0 or min(ty) < 2.0 or max(ty) > th - 3.0:
            return None
        ox, oy = win.x0 // d, win.y0 // d
        return cx0 - ox, cy0 - oy, cx1 - ox, cy1 - oy

    def _render_ground(self, c: FloatArray, R_cw: FloatArray, lut: Gray | None,
                       blur: NDArray[np.float32] | None, win: _Window,
                       hole: tuple[int, int, int, int] | None = None) -> Gray:
        """The ground at 1/ground_downscale resolution (upsampled by the caller), inside the
        window (every decision is made for the whole canvas, so a window shows the same),
        except in ``hole`` (from :meth:`_ground_hole`: the platform covers what it reaches)."""
        o = self.options
        height_m = -float(c[2])
        d: int = o.ground_downscale
        w_s, h_s = win.size(d)
        if height_m <= NEAR_M:
            return np.full((h_s, w_s), _lit(o.ground_gray, lut), dtype=np.uint8)
        if hole == (0, 0, w_s, h_s):  # the platform covers all that this ground reaches
            return np.full((h_s, w_s), _lit(o.platform_gray, lut), dtype=np.uint8)
        # footprint of a (downscaled) pixel on the ground along the optical axis
        axis_down = max(0.05, float(R_cw[2, 2]))  # world z of the optical axis
        footprint = d * height_m / (self._fx_canvas * axis_down**1.5)
        g = self._ground
        level = g.level_for(footprint)
        # cv2.pyrUp puts its output pixel 2i on input pixel i: full-resolution u ↔ u/d
        Minv = _inv3(self._plane_homography(self._SK[d], c, R_cw, 0.0).dot(self._ground_A[level]))
        img: NDArray[Any]
        inside = outside = False
        if g.clutter is not None:
            # where the frame's corners fall on the clutter canvas (meaningless past the horizon)
            corners = self._small_corners[d].dot(Minv.T)
            n = g.clutter[level].shape[0]
            if (corners[:, 2] > 0.0).all():
                cr = corners[:, :2] / corners[:, 2:3]
                inside = bool(((cr >= 1.0) & (cr <= n - 2.0)).all())
                outside = bool((cr.max(axis=0) < -1.0).any() or (cr.min(axis=0) > n).any())
        shifted = bool(win.x0 or win.y0)
        # window pixels → canvas pixels (built only when used: a window inside the canvas, or
        # the clutter canvas)
        shift = (_translation(win.x0 // d, win.y0 // d) if shifted or g.clutter is not None
                 else _EYE3)
        if g.clutter is not None and inside:
            img = _warp_around(g.clutter[level], Minv.dot(shift) if shifted else Minv,
                               (w_s, h_s), hole, _lit(o.platform_gray, lut))
        else:
            # shift by whole periods so the frame centre samples the middle of the bare tile
            # (the same texture; warps whose taps fall inside the image take OpenCV's fast path)
            qx, qy, qw = Minv.dot(self._small_centre[d]).tolist()
            period = g.periods_px[level]
            if qw > 0.0:
                half = g.bare[level].shape[0] / 2.0
                kx = round((half - qx / qw) / period) * period
                ky = round((half - qy / qw) / period) * period
                Mbare = _translation(kx, ky).dot(Minv)
            else:
                Mbare = Minv
            if shifted:
                Mbare = Mbare.dot(shift)
            img = _warp_around(g.bare[level], Mbare, (w_s, h_s), hole,
                               _lit(o.platform_gray, lut))
            if g.clutter is not None and not outside:  # the canvas over the bare ground
                self._overlay_clutter(img, g.clutter[level], Minv.dot(shift))
        if blur is not None:  # motion blur, on the small image too
            img = cv2.filter2D(img, -1, blur, borderType=cv2.BORDER_REFLECT)
        if lut is not None:  # lighting, on the small image (it commutes with upsampling)
            img = cv2.LUT(img, lut)
        return np.asarray(img, dtype=np.uint8)

    @staticmethod
    def _overlay_clutter(img: NDArray[Any], canvas: Gray, Minv: FloatArray) -> None:
        """Warp the clutter canvas over the bare ground, only inside the canvas' image."""
        h_s, w_s = img.shape
        n = canvas.shape[0]
        x0, y0, x1, y1 = 0, 0, w_s, h_s
        corners = np.array([[-0.5, -0.5, 1.0], [n - 0.5, -0.5, 1.0], [n - 0.5, n - 0.5, 1.0],
                            [-0.5, n - 0.5, 1.0]]).dot(_inv3(Minv).T)
        if np.all(corners[:, 2] > 0.0):  # the whole canvas in front of the camera
            px = corners[:, :2] / corners[:, 2:3]
            lo, hi = px.min(axis=0), px.max(axis=0)
            x0, y0 = max(0, math.floor(lo[0]) - 1), max(0, math.floor(lo[1]) - 1)
            x1, y1 = min(w_s, math.ceil(hi[0]) + 2), min(h_s, math.ceil(hi[1]) + 2)
            if x0 >= x1 or y0 >= y1:
                return
        roi = img[y0:y1, x0:x1]
        out = roi if roi.flags.c_contiguous else roi.copy()
        cv2.warpPerspective(canvas, Minv.dot(_translation(x0, y0)), (x1 - x0, y1 - y0), dst=out,
                            flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                            borderMode=cv2.BORDER_TRANSPARENT)
        if out is not roi:
            img[y0:y1, x0:x1] = out

    def _fill_sky(self, img: Gray, R_cw: FloatArray, lut: Gray | None, win: _Window) -> None:
        """Paint where rays do not reach the ground (above the horizon) with the sky gray."""
        # world-down component of the ray through pixel (u, v): a·u + b·v + e. First in
        # floats, with a margin far above their rounding: when every frame corner's ray points
        # clearly down, there is no sky (the exact test below would say the same)
        r0, r1, r2 = R_cw[:, 2].tolist()
        (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = self._K_inv_rows
        a, b = r0 * i00 + r1 * i10 + r2 * i20, r0 * i01 + r1 * i11 + r2 * i21
        e = r0 * i02 + r1 * i12 + r2 * i22
        (u0, u1), (v0, v1) = self._corner_uv  # the frame's corners: a rectangle
        if min(a * u0, a * u1) + min(b * v0, b * v1) + e > HORIZON_DOWN + self._sky_precheck_margin:
            return
        row = R_cw[:, 2].dot(self._K_inv)
        down = self._corners.dot(row[:2]) + row[2]
        if (down > HORIZON_DOWN).all():  # the method: no Python-level wrapper per frame
            return
        sky = _clip_polygon(self._corners, -row[:2], HORIZON_DOWN - float(row[2]))
        if len(sky) >= 3:
            pts = np.rint(sky * 16.0).astype(np.int32)
            gray = _lit(self.options.sky_gray, lut)
            if win.full:
                cv2.fillPoly(img, [pts], gray, lineType=cv2.LINE_8, shift=4)
                return
            # a window: the whole canvas' polygon (OpenCV's clipping to the image is not
            # translation-invariant), then its part in the window
            Wc, Hc = self._canvas_wh
            mask = np.zeros((Hc, Wc), dtype=np.uint8)
            cv2.fillPoly(mask, [pts], 255, lineType=cv2.LINE_8, shift=4)
            h, w = img.shape
            img[mask[win.y0 : win.y0 + h, win.x0 : win.x0 + w] > 0] = gray

    def _render_platform(self, img: NDArray[Any], K: FloatArray, canvas_wh: tuple[int, int],
                         origin: tuple[int, int], c: FloatArray, R_cw: FloatArray,
                         plat: FloatArray, yaw: float, pad_footprint_m: float, lut: Gray | None,
                         blur: NDArray[np.float32] | None, need: tuple[int, int, int, int],
                         scale: int, top_cam: FloatArray | None) -> None:
        """Draw the platform into img, the part from ``origin`` of a canvas with intrinsics K
        and size canvas_wh (everything is computed on the whole canvas, as for a full frame, so
        a window shows the same pixels), at 1/``scale`` of the full resolution; only what the
        full-resolution pixels ``need`` = (x0, y0, x1, y1) depend on is drawn.

        ``pad_footprint_m`` is the size of a full-resolution pixel on the top at the pad."""
        p = self.pad
        Wc, Hc = canvas_wh
        top_z = float(plat[2])
        if c[2] >= top_z - NEAR_M:  # camera level with or below the top: not seen from above
            return
        cy_, sy_ = math.cos(yaw), math.sin(yaw)
        assert top_cam is not None  # the camera is above the top
        top_rows = top_cam.tolist()
        clipped = min(r[2] for r in top_rows) < NEAR_M
        if clipped:
            poly_cam = _clip_polygon(top_cam, np.array([0.0, 0.0, 1.0]), -NEAR_M)
            if len(poly_cam) < 3:
                return
            top_rows = poly_cam.tolist()
        poly_uv = self._pixels(top_rows, scale)
        xs, ys = [u for u, _ in poly_uv], [v for _, v in poly_uv]  # the silhouette's
        hull: NDArray[Any] | None = None  # the box's outline, 1/16 px, when its sides show
        if p.platform_height_m > 0.0 and not clipped:
            # the bottom's corners: top_cam + height · (the world's down in the camera frame)
            ex, ey, ez = (p.platform_height_m * R_cw[:, 2]).tolist()
            bottom_rows = [(x + ex, y + ey, z + ez) for x, y, z in top_rows]
            if min(r[2] for r in bottom_rows) >= NEAR_M:
                allpts = poly_uv + self._pixels(bottom_rows, scale)
                au, av = [u for u, _ in allpts], [v for _, v in allpts]
                if max(max(au), max(av)) < 1e5 and min(min(au), min(av)) > -1e5:
                    xs, ys = au, av
                    # np.rint and round() both round half to even
                    hull = cv2.convexHull(np.array(
                        [(round(u * 16.0), round(v * 16.0)) for u, v in allpts], dtype=np.int32))
        hk = 0 if blur is None else blur.shape[0] // 2
        bx0, by0 = math.floor(min(xs)) - 1 - hk, math.floor(min(ys)) - 1 - hk
        bx1, by1 = math.ceil(max(xs)) + 2 + hk, math.ceil(max(ys)) + 2 + hk
        x0, y0, x1, y1 = max(0, bx0), max(0, by0), min(Wc, bx1), min(Hc, by1)
        # the ROI holds the top's whole image (not clipped by the near plane or the canvas)
        whole_top = not clipped and (x0, y0, x1, y1) == (bx0, by0, bx1, by1)
        if x0 >= x1 or y0 >= y1:
            return
        # S, the part of the ROI that the region's pixels read (the region, and around it what
        # pyrUp and the blur read, inside the window img); when S is not the whole ROI, the
        # polygons are filled on a buffer of the whole ROI (OpenCV's polygon clipping is not
        # translation-invariant) but only S is warped and filtered: warpPerspective with the
        # shifted matrix computes every pixel as the whole ROI's does, and when S ends at the
        # ROI's end, its columns start a whole number of SIMD vectors from the ROI's, so that
        # filter2D's last pixels of a row are computed as the ROI's are
        ox, oy = origin
        reach = (3 if scale > 1 else 0) + (hk + 4 if blur is not None else 0)
        ix0 = max(x0, ox, need[0] // scale - reach)
        iy0 = max(y0, oy, need[1] // scale - reach)
        ix1 = min(x1, ox + img.shape[1], -(-need[2] // scale) + reach)
        iy1 = min(y1, oy + img.shape[0], -(-need[3] // scale) + reach)
        if ix0 >= ix1 or iy0 >= iy1:
            return
        wx0, wy0 = max(x0, ox), max(y0, oy)  # the ROI's part in the window
        wx1, wy1 = min(x1, ox + img.shape[1]), min(y1, oy + img.shape[0])
        if (ix1 - ix0) * (iy1 - iy0) > _MAX_PART_OF_ROI * (wx1 - wx0) * (wy1 - wy0):
            ix0, iy0, ix1, iy1 = wx0, wy0, wx1, wy1  # all of it: cheaper than the buffer
        roi = img[iy0 - oy : iy1 - oy, ix0 - ox : ix1 - ox]
        shift16 = np.array([16 * x0, 16 * y0], dtype=np.int32)
        side_gray = _lit(self.options.platform_side_gray, lut)
        buf: NDArray[Any] | None = None  # the whole ROI, when S is a part of it
        if (ix0, iy0, ix1, iy1) == (x0, y0, x1, y1):
            out = roi if roi.flags.c_contiguous else roi.copy()  # OpenCV writes into contiguous dst
            sx0, sy0 = 0, 0
        else:
            sx0, sy0, sx1 = ix0 - x0, iy0 - y0, ix1 - x0
            if blur is not None and ix1 == x1:
                sx0 = sx0 // _SIMD_PX * _SIMD_PX
            if hull is not None:
                buf = np.zeros((y1 - y0, x1 - x0), dtype=np.uint8)
                buf[sy0 : iy1 - y0, ix0 - x0 : ix1 - x0] = roi
                cv2.fillConvexPoly(buf, hull - shift16, side_gray, lineType=cv2.LINE_AA, shift=4)
                out = buf[sy0 : iy1 - y0, sx0:sx1].copy()
            else:
                out = np.zeros((iy1 - iy0, sx1 - sx0), dtype=np.uint8)
                out[:, ix0 - x0 - sx0 : ix1 - x0 - sx0] = roi
        if hull is not None and buf is None:  # the sides, as the box's silhouette
            cv2.fillConvexPoly(out, hull - shift16, side_gray, lineType=cv2.LINE_AA, shift=4)
        footprint = pad_footprint_m * self._fx_ratio[scale]
        lv = textures.platform_level_for(self._platform, footprint)
        pn, pe = float(plat[0]), float(plat[1])
        T_plat = np.array([[cy_, -sy_, pn], [sy_, cy_, pe], [0.0, 0.0, 1.0]])
        M = _translation(-x0, -y0).dot(self._plane_homography(K, c, R_cw, top_z)).dot(T_plat).dot(lv.A)
        Minv = _inv3(M)
        if sx0 or sy0:
            Minv = Minv.dot(_translation(sx0, sy0))  # S's pixels → the ROI's
        size = (out.shape[1], out.shape[0])
        # S holding the top's whole image samples every texel: _lit_platform would relight
        # the whole level anyway (its texel box would be the level), so it is not computed
        sampled = None if out is roi or (self._skip_whole_relight and whole_top and (
            sx0, sy0) == (0, 0) and size == (x1 - x0, y1 - y0)) else size
        src, Minv = self._lit_platform(lv, lut, Minv, sampled)
        roi_hw = (y1 - y0, x1 - x0)
        part = (slice(sy0, sy0 + size[1]), slice(sx0, sx0 + size[0]))  # S in the ROI
        flags = cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP
        poly16 = (np.rint(np.clip(np.array(poly_uv) - [x0, y0], -1e5, 1e5) * 16.0).astype(np.int32)
                  if clipped or (blur is not None and hull is None) else None)
        if not clipped:
            cv2.warpPerspective(src, Minv, size, dst=out, flags=flags,
                                borderMode=cv2.BORDER_TRANSPARENT)
        else:  # part of the top is behind the camera: composite through its visible polygon
            assert poly16 is not None
            warped = cv2.warpPerspective(src, Minv, size, flags=flags,
                                         borderMode=cv2.BORDER_CONSTANT)
            mask = np.zeros(roi_hw, dtype=np.uint8)
            cv2.fillPoly(mask, [poly16], 255, shift=4)
            np.copyto(out, warped, where=mask[part] > 0)
        if blur is not None:
            # the platform's own motion blur, inside its silhouette grown by the kernel's reach
            blurred = cv2.filter2D(out, -1, blur, borderType=cv2.BORDER_REPLICATE)
            mask = np.zeros(roi_hw, dtype=np.uint8)
            outline = hull - shift16 if hull is not None else poly16
            assert outline is not None
            outline = outline.reshape(-1, 2)
            cv2.fillPoly(mask, [outline], 255, shift=4)
            cv2.polylines(mask, [outline], True, 255, thickness=2 * hk + 1, shift=4)
            cv2.copyTo(blurred, mask[part], out)  # where the mask is set, in place
        if out is not roi:
            roi[...] = out[iy0 - y0 - sy0 : iy1 - y0 - sy0, ix0 - x0 - sx0 : ix1 - x0 - sx0]

    def _lit_platform(self, lv: textures.PlatformLevel, lut: Gray | None, Minv: FloatArray,
                      size: tuple[int, int] | None) -> tuple[Gray, FloatArray]:
        """The platform level under the current lighting and the warp matrix to sample it
        with ``Minv`` (destination → level pixels) into a destination of ``size`` (w, h).

        The level is relit whole, and kept while the LUT stays the same (``_lut`` returns the
        same table object then). A drifting light changes the table nearly every frame: when
        the destination is only a part of the platform's ROI (``size`` given), only the
        texels it samples are relit: the bounding box of its corners' images, 2 texels wider
        than the bilinear taps, and the matrix shifted onto it (each destination pixel samples
        the same texels from the same coordinates)."""
        if lut is None:
            return lv.image, Minv
        cached = self._lit_cache.get(id(lv))
        if cached is not None and cached[0] is lut:
            return cached[1], Minv
        th, tw = lv.image.shape
        q = None
        if size is not None:
            w, h = size
            q = np.array([[0.0, 0.0, 1.0], [w - 1.0, 0.0, 1.0], [w - 1.0, h - 1.0, 1.0],
                          [0.0, h - 1.0, 1.0]]).dot(Minv.T)
        if q is not None and min(q[:, 2].tolist()) > 0.0:  # all in front (w is affine)
            xs, ys = (q[:, 0] / q[:, 2]).tolist(), (q[:, 1] / q[:, 2]).tolist()
            if max(map(abs, xs + ys)) < 1e6:
                bx0, by0 = max(0, math.floor(min(xs)) - 2), max(0, math.floor(min(ys)) - 2)
                bx1, by1 = min(tw, math.ceil(max(xs)) + 3), min(th, math.ceil(max(ys)) + 3)
                if bx0 < bx1 and by0 < by1 and (bx1 - bx0) * (by1 - by0) < th * tw:
                    part = np.asarray(cv2.LUT(lv.image[by0:by1, bx0:bx1], lut), dtype=np.uint8)
                    return part, _translation(-bx0, -by0).dot(Minv)
        cached = (lut, np.asarray(cv2.LUT(lv.image, lut), dtype=np.uint8))
        self._lit_cache[id(lv)] = cached
        return cached[1], Minv

    # -- sensor effects --

    def motion_blur(
        self,
        c: FloatArray,
        R_cw: FloatArray,
        vel_ned_mps: FloatArray,
        omega_body_radps: FloatArray | None,
        plane_z_m: float,
    ) -> MotionBlur:
        """Image motion at the principal point over the exposure, for the plane z = plane_z_m.

        ``vel_ned_mps`` is the camera's velocity relative to the plane. Image velocity of a
        point at depth Z on the optical axis, for camera velocity v and angular rate ω in the
        camera frame: ẋ = −v_x/Z − ω_y, ẏ = −v_y/Z + ω_x (normalised coordinates; the
        interaction matrix at x = y = 0).
        """
        w_cam = None if omega_body_radps is None else self._R_cam_body.dot(omega_body_radps)
        return MotionBlur(*self._image_motion(c, R_cw, vel_ned_mps, w_cam, plane_z_m))

    def _image_motion(self, c: FloatArray, R_cw: FloatArray, vel_ned_mps: FloatArray,
                      w_cam: FloatArray | None, plane_z_m: float) -> tuple[float, float]:
        """:meth:`motion_blur`'s (du, dv) with the angular rate already in the camera frame."""
        T = self.options.exposure_s
        if T <= 0.0:
            return 0.0, 0.0
        xdot = ydot = 0.0
        axis_down = float(R_cw[2, 2])
        height = plane_z_m - float(c[2])
        if axis_down > 0.05 and height > NEAR_M:
            vx, vy, _ = R_cw.dot(vel_ned_mps).tolist()
            Z = height / axis_down
            xdot -= vx / Z
            ydot -= vy / Z
        if w_cam is not None:
            wx, wy, _ = w_cam.tolist()
            xdot -= wy
            ydot += wx
        return self.camera.fx * xdot * T, self.camera.fy * ydot * T

    def draw_noise_pick(self) -> int:
        """The random choice of one frame's sensor noise (a noise frame and an offset): one
        draw from the generator per frame, noise or not, so a caller rendering frames later or
        not at all keeps the stream in step."""
        span = self._noise_margin + 1
        return int(self._rng.integers(max(1, len(self._noise)) * span * span))

    def _sensor(self, frame: Gray, noise_pick: int, ox: int, oy: int,
                dst: Gray | None = None) -> Gray:
        """Gradient, noise and JPEG (lighting and blur are applied per layer) of ``frame``, the
        frame's part from pixel (ox, oy). With ``dst`` (the same shape, or ``frame`` itself)
        the gradient and the noise are written there (they are pixel-wise, so a region gets
        them alone, as in the whole frame); JPEG's result is a new image."""
        o = self.options
        img: NDArray[Any] = frame
        H, W = img.shape
        if self._gradient is not None:
            img = cv2.multiply(img, self._gradient[oy : oy + H, ox : ox + W], dst=dst,
                               scale=1.0 / 255.0)
        if self._noise:
            span = self._noise_margin + 1
            k, rest = divmod(noise_pick % (len(self._noise) * span * span), span * span)
            dy, dx = divmod(rest, span)
            dy, dx = dy + oy, dx + ox
            pos, neg = self._noise[k]
            img = cv2.add(img, pos[dy : dy + H, dx : dx + W], dst=dst)
            cv2.subtract(img, neg[dy : dy + H, dx : dx + W], dst=img)  # clip(I + n), in place
        elif dst is not None and img is not dst:
            dst[...] = img
            img = dst
        if o.jpeg_quality is not None:
            ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, o.jpeg_quality])
            decoded = cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE) if ok else None
            if decoded is not None:
                img = decoded
        return np.asarray(img, dtype=np.uint8)

    def _lut(self, t_s: float) -> Gray | None:
        """The lighting at t_s as a gray-level table; None when it changes nothing."""
        gain, offset = self.lighting(t_s)
        if gain == 1.0 and offset == 0.0:
            return None
        v = self._levels * gain
        v += offset
        np.rint(v, out=v)
        np.maximum(v, 0.0, out=v)  # clip, with two in-place ufuncs
        lut = np.minimum(v, 255.0, out=v).astype(np.uint8)
        key = lut.tobytes()  # comparing 256 bytes is quicker than (lut == last).all()
        if self._last_lut is not None and key == self._last_lut_bytes:
            return self._last_lut  # the same object: the relit platform levels stay cached
        self._last_lut, self._last_lut_bytes = lut, key
        return lut

    def lighting(self, t_s: float) -> tuple[float, float]:
        """Global gain and offset (DN) at time t_s: slow sinusoidal drifts with random phases."""
        o = self.options
        w = 2.0 * math.pi / o.light_period_s
        phase_gain, phase_offset = self._light_phase_f
        gain = o.light_gain * (1.0 + o.light_gain_amplitude * math.sin(w * t_s + phase_gain))
        offset = o.light_offset_dn + o.light_offset_amplitude_dn * math.sin(
            w * t_s / 1.618 + phase_offset)
        return gain, offset


BLUR_QUANTUM_PX = 1.0 / 16.0  # kernels are cached for motions rounded to this
# cv2.filter2D convolves uint8 images by DFT from 130 kernel elements (50 without SSE3): the
# result then depends on the whole image, so a region cannot be filtered on its own
_DFT_KERNEL_SIZE = 50
_SIMD_PX = 64  # the widest vector OpenCV dispatches to here (AVX-512: 64 uint8)
# a hole in the ground smaller than this (ground pixels, and fraction of the window) saves
# less than its extra warps and checks cost (measured: a hole of 41 % of a 140² window
# saves 13 %, one of 18 % loses 4 %)
_MIN_HOLE_PX = 4096
_MIN_HOLE_FRACTION = 0.3
# the platform is drawn only where the region needs it when that is at most this fraction of
# its ROI (the polygons are then filled on a buffer of the whole ROI, ≈ 1.5 ns a pixel,
# against ≈ 4.8 ns a warped pixel)
_MAX_PART_OF_ROI = 0.65


def blur_kernel(blur: MotionBlur, max_px: float) -> NDArray[np.float32]:
    """A normalised linear kernel from −d/2 to +d/2 (the frame time is mid-exposure).

    The motion is rounded to 1/16 px and kernels are cached (making one costs ~60 µs).
    """
    return _kernel_for(blur.du_px, blur.dv_px, 1.0, max_px)


def _kernel_for(du_px: float, dv_px: float, scale: float, max_px: float) -> NDArray[np.float32]:
    """:func:`blur_kernel` of the motion (du_px, dv_px)·scale, without a MotionBlur object."""
    q = BLUR_QUANTUM_PX
    return _blur_kernel(round(du_px * scale / q), round(dv_px * scale / q), round(max_px / q))


@functools.lru_cache(maxsize=4096)
def _blur_kernel(du_q: int, dv_q: int, max_q: int) -> NDArray[np.float32]:
    q = BLUR_QUANTUM_PX
    du, dv, max_px = du_q * q, dv_q * q, max_q * q
    length = math.hypot(du, dv)
    if length > max_px:
        du, dv = du * max_px / length, dv * max_px / length
        length = max_px
    half = math.ceil(max(abs(du), abs(dv)) / 2.0 + 1e-9)
    size = 2 * half + 1
    n = max(2, math.ceil(4.0 * length) + 1)
    steps = np.linspace(-0.5, 0.5, n)
    x, y = half + steps * du, half + steps * dv  # points along the segment, splatted bilinearly
    j0, i0 = np.floor(x).astype(np.intp), np.floor(y).astype(np.intp)
    fx, fy = x - j0, y - i0
    j1, i1 = np.minimum(j0 + 1, size - 1), np.minimum(i0 + 1, size - 1)  # weight 0 past the edge
    k = np.zeros((size, size), dtype=np.float64)
    np.add.at(k, (i0, j0), (1 - fy) * (1 - fx))
    np.add.at(k, (i0, j1), (1 - fy) * fx)
    np.add.at(k, (i1, j0), fy * (1 - fx))
    np.add.at(k, (i1, j1), fy * fx)
    kernel = (k / k.sum()).astype(np.float32)
    kernel.flags.writeable = False  # shared by the cache
    return kernel


# --- benchmarks and examples ---------------------------------------------------------------


def _hover_pose(rng: np.random.Generator, height_m: float, platform_top_m: float
                ) -> tuple[FloatArray, FloatArray, FloatArray, float, FloatArray, FloatArray]:
    pos = np.array([rng.normal(0, 0.1 * height_m), rng.normal(0, 0.1 * height_m),
                    -(height_m + platform_top_m)])
    R = euler_to_rot(rng.normal(0, 0.05), rng.normal(0, 0.05), rng.uniform(-math.pi, math.pi))
    plat = np.array([0.0, 0.0, -platform_top_m])
    # hover: velocity ~0.3 m/s and body rates ~0.1 rad/s per axis (1 sigma)
    return pos, R, plat, float(rng.uniform(-math.pi, math.pi)), rng.normal(0, 0.3, 3), \
        rng.normal(0, 0.1, 3)


def render_times_ms(camera: PinholeCamera, pad: Pad, options: RenderOptions, height_m: float,
                    n_frames: int, seed: int = 0, region_px: int | None = None) -> list[float]:
    """Wall time of each frame (ms), hovering height_m above the pad with small motions;
    with ``region_px``, only a region that size centred on the pad's image."""
    rng = np.random.default_rng(seed)
    r = Renderer(camera, pad, options, np.random.default_rng(seed))
    poses = [_hover_pose(rng, height_m, pad.platform_height_m) for _ in range(n_frames)]
    times = []
    for i, (pos, R, plat, yaw, vel, omega) in enumerate(poses):
        region = None
        if region_px is not None:
            p_cam = camera.world_to_cam(plat, pos, R)
            u, v = camera.project(p_cam)
            h = region_px // 2
            region = (round(u) - h, round(v) - h, round(u) + h, round(v) + h)
        t0 = time.perf_counter()
        r.render(pos, R, plat, yaw, vel_ned_mps=vel, omega_body_radps=omega, t_s=i * 0.02,
                 region=region)
        times.append((time.perf_counter() - t0) * 1e3)
    return times


def measure_render_fps(camera: PinholeCamera, pad: Pad, options: RenderOptions,
                       n_frames: int) -> float:
    """Frames per second on one OpenCV thread: 1 / median frame time over hovers at 1, 5, 15 m."""
    if n_frames < 3:
        raise ValueError("measure_render_fps needs at least 3 frames")
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        times: list[float] = []
        for h in (1.0, 5.0, 15.0):
            times += render_times_ms(camera, pad, options, h, max(1, n_frames // 3))
    finally:
        cv2.setNumThreads(threads)
    return 1e3 / float(np.median(times))


def save_examples(camera: PinholeCamera, pad: Pad, out_dir: str | Path, seed: int = 1) -> list[Path]:
    """Example frames at 1, 5 and 15 m, plain and cluttered, as render_*.png."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    plain = RenderOptions()
    clutter = RenderOptions(ground_texture="gravel", distractors=120, distractor_radius_m=8.0,
                            gradient_strength=0.4, noise_std_dn=4.0, jpeg_quality=70)
    paths = []
    for name, opts in (("plain", plain), ("clutter", clutter)):
        r = Renderer(camera, pad, opts, np.random.default_rng(seed))
        for h in (1.0, 5.0, 15.0):
            R = euler_to_rot(math.radians(5.0), math.radians(-8.0), math.radians(20.0))
            pos = np.array([-0.05 * h, 0.1 * h, -(h + pad.platform_height_m)])
            img = r.render(pos, R, np.array([0.0, 0.0, -pad.platform_height_m]), math.radians(30),
                           vel_ned_mps=np.array([1.0, 0.0, 0.0]), t_s=3.0)
            path = out / f"render_{name}_{h:.0f}m.png"
            cv2.imwrite(str(path), img)
            paths.append(path)
    return paths


def main(argv: list[str] | None = None) -> int:
    """``python -m companion.sim.render``: render-time figures and example frames."""
    import argparse

    from companion.profile import load_named_profile

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--frames", type=int, default=300, help="frames per height")
    ap.add_argument("--examples", default=None, help="directory for example PNGs")
    args = ap.parse_args(argv)
    prof = load_named_profile(args.profile)
    cam = PinholeCamera.from_config(prof.camera)
    cv2.setNumThreads(1)
    for label, opts in (("default", RenderOptions()),
                        ("no noise/blur/light", RenderOptions(noise_std_dn=0.0, motion_blur=False,
                                                              light_gain_amplitude=0.0,
                                                              light_offset_amplitude_dn=0.0)),
                        ("ground 1/4", RenderOptions(ground_downscale=4)),
                        ("clutter", RenderOptions(distractors=120, distractor_radius_m=8.0))):
        for h in (1.0, 5.0, 15.0):
            t = render_times_ms(cam, prof.pad, opts, h, args.frames)
            print(f"{label:22s} h = {h:4.1f} m: median {np.median(t):.3f} ms, "
                  f"min {np.min(t):.3f}, p90 {np.percentile(t, 90):.3f} -> "
                  f"{1e3 / np.median(t):.0f} fps")
        print(f"{label:22s} measure_render_fps: {measure_render_fps(cam, prof.pad, opts, 900):.0f}")
    for side in (128, 256):  # what the lockstep runner renders for a track-gated search
        for h in (1.0, 5.0, 15.0):
            t = render_times_ms(cam, prof.pad, RenderOptions(), h, args.frames, region_px=side)
            print(f"region {side}x{side}       h = {h:4.1f} m: median {np.median(t):.3f} ms, "
                  f"min {np.min(t):.3f}, p90 {np.percentile(t, 90):.3f}")
    if args.examples:
        for p in save_examples(cam, prof.pad, args.examples):
            print("wrote", p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
