"""Textures of the simulated world: ground photographs, the platform top, distractors, mip levels.

Everything here runs once, when a :class:`companion.sim.render.Renderer` is built; nothing
here runs per frame. Random choices come from the ``numpy.random.Generator`` passed in.

Canvas convention (the ground and the platform top alike): a canvas is a grayscale image whose
pixel *centres* sit at integer coordinates (OpenCV's convention). Each canvas comes with a 3×3
matrix ``A`` mapping canvas pixel coordinates ``(col, row, 1)`` to plane coordinates
``(north_m, east_m, 1)`` (ground) or ``(forward_m, right_m, 1)`` (platform top).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import cv2
import numpy as np
from numpy.typing import NDArray

Gray = NDArray[np.uint8]
FloatArray = NDArray[np.float64]

TextureName = Literal["grass", "gravel", "brick", "asphalt", "flat"]
DistractorKind = Literal["ring", "disc", "letter", "square"]

# letters that are not the pad's H
DISTRACTOR_LETTERS = "AEFKLMNTVXYZ"


def base_texture(name: TextureName, gray: int, rng: np.random.Generator, size_px: int = 512) -> Gray:
    """A square texture tile: a real photograph from scikit-image, synthetic asphalt, or flat.

    Photographs are shifted to have mean ``gray``; their local contrast is kept.
    """
    if name == "flat":
        return np.full((size_px, size_px), gray, dtype=np.uint8)
    if name == "asphalt":
        # fine grain of ~16 DN over blotches of ~10 DN a few centimetres across
        fine = rng.normal(0.0, 16.0, (size_px, size_px))
        coarse = cv2.GaussianBlur(rng.normal(0.0, 1.0, (size_px, size_px)), (0, 0), 6.0,
                                  borderType=cv2.BORDER_REFLECT)
        img = gray + fine + 10.0 * coarse / max(1e-9, float(coarse.std()))
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)
    import skimage.data

    photo = np.asarray(getattr(skimage.data, name)(), dtype=np.float64)
    if photo.ndim == 3:
        photo = photo.mean(axis=2)
    # remove the photograph's uneven illumination (scales above ~1/16 of the tile), which
    # would otherwise show the mirror tiling from high up as a regular pattern
    low = cv2.GaussianBlur(photo, (0, 0), photo.shape[0] / 16.0, borderType=cv2.BORDER_REFLECT)
    img = photo - low + gray
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def mirror_tile(tile: Gray, rows: int, cols: int) -> Gray:
    """Fill rows×cols with a tile and its mirror images, so the tiling has no seams."""
    period = np.block([[tile, tile[:, ::-1]], [tile[::-1, :], tile[::-1, ::-1]]])
    reps_r = -(-rows // period.shape[0])
    reps_c = -(-cols // period.shape[1])
    return np.ascontiguousarray(np.tile(period, (reps_r, reps_c))[:rows, :cols])


def halve(img: Gray) -> Gray:
    """Exact 2×2 box average (INTER_AREA at factor 2): pixel i covers source pixels 2i, 2i+1."""
    h, w = img.shape
    return np.asarray(cv2.resize(img, (w // 2, h // 2), interpolation=cv2.INTER_AREA))


def level_matrix(level: int) -> FloatArray:
    """Level-l pixel coordinates to level-0 pixel coordinates, for exact halvings.

    Level-l pixel i averages level-0 pixels 2^l·i … 2^l·i + 2^l − 1, whose centre is
    2^l·i + (2^l − 1)/2.
    """
    f = float(1 << level)
    o = (f - 1.0) / 2.0
    return np.array([[f, 0.0, o], [0.0, f, o], [0.0, 0.0, 1.0]])


# --- distractors ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Distractor:
    """One mark painted on a plane: centre and size in canvas pixels, rotation, gray level."""

    kind: DistractorKind
    col: float
    row: float
    size_px: float
    angle_rad: float
    gray: int
    letter: str = ""


def random_distractor(
    rng: np.random.Generator,
    kinds: Sequence[DistractorKind],
    col: float,
    row: float,
    size_px: float,
) -> Distractor:
    kind = kinds[int(rng.integers(len(kinds)))]
    light = rng.random() < 0.7
    gray = int(rng.integers(200, 251)) if light else int(rng.integers(5, 41))
    angle = float(rng.uniform(0.0, 2.0 * math.pi))
    letter = DISTRACTOR_LETTERS[int(rng.integers(len(DISTRACTOR_LETTERS)))]
    return Distractor(kind, col, row, size_px, angle, gray, letter)


_SHIFT = 4
_SCALE = 1 << _SHIFT


def _pt(x: float, y: float) -> tuple[int, int]:
    return round(x * _SCALE), round(y * _SCALE)


def draw_distractor(canvas: Gray, d: Distractor) -> None:
    """Paint a distractor into a canvas in place (anti-aliased, sub-pixel placed)."""
    s = d.size_px
    if d.kind == "ring":
        width = max(1.0, 0.08 * s)
        cv2.circle(canvas, _pt(d.col, d.row), round((s - width) / 2.0 * _SCALE), d.gray,
                   thickness=max(1, round(width)), lineType=cv2.LINE_AA, shift=_SHIFT)
    elif d.kind == "disc":
        cv2.circle(canvas, _pt(d.col, d.row), round(s / 2.0 * _SCALE), d.gray,
                   thickness=-1, lineType=cv2.LINE_AA, shift=_SHIFT)
    elif d.kind == "square":
        box = cv2.boxPoints(((d.col, d.row), (s / math.sqrt(2.0),) * 2, math.degrees(d.angle_rad)))
        poly = np.array([_pt(float(x), float(y)) for x, y in box], dtype=np.int32)
        cv2.fillConvexPoly(canvas, poly, d.gray, lineType=cv2.LINE_AA, shift=_SHIFT)
    else:
        _draw_letter(canvas, d)


def _draw_letter(canvas: Gray, d: Distractor) -> None:
    side = max(8, math.ceil(d.size_px))
    patch = np.zeros((side, side), dtype=np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    (tw, th), _ = cv2.getTextSize(d.letter, font, 1.0, 1)
    scale = 0.6 * side / max(tw, th)  # the glyph's box, rotated, stays inside the patch
    thickness = max(1, round(side / 10))
    (tw, th), _ = cv2.getTextSize(d.letter, font, scale, thickness)
    cv2.putText(patch, d.letter, ((side - tw) // 2, (side + th) // 2), font, scale, 255,
                thickness, cv2.LINE_AA)
    c = (side - 1) / 2.0
    M = cv2.getRotationMatrix2D((c, c), math.degrees(d.angle_rad), 1.0)
    # move the patch centre onto the distractor centre
    x0, y0 = math.floor(d.col - c), math.floor(d.row - c)
    M[0, 2] += d.col - c - x0
    M[1, 2] += d.row - c - y0
    alpha = cv2.warpAffine(patch, M, (side + 1, side + 1), flags=cv2.INTER_LINEAR)
    h, w = canvas.shape
    r0, r1 = max(0, y0), min(h, y0 + side + 1)
    c0, c1 = max(0, x0), min(w, x0 + side + 1)
    if r0 >= r1 or c0 >= c1:
        return
    a = alpha[r0 - y0 : r1 - y0, c0 - x0 : c1 - x0].astype(np.float32) / 255.0
    region = canvas[r0:r1, c0:c1].astype(np.float32)
    canvas[r0:r1, c0:c1] = np.rint(region * (1.0 - a) + d.gray * a).astype(np.uint8)


# --- the ground ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Ground:
    """The ground plane's textures, with their exact halvings (mip levels).

    ``bare`` is the mirror-tiled photograph, at least two whole periods of it and at least
    ``min_bare_px`` wide at every level (so a frame rarely needs the slow wrapped border): with ``BORDER_WRAP``
    it covers the whole plane seamlessly. ``clutter``, when there are distractors, is a finite canvas of the
    same tiling (pixel (col, row) of the canvas equals bare pixel (col, row) modulo the period)
    with the distractors painted on; outside it the ground is bare. ``A0`` maps level-0 pixels
    of both to (north_m, east_m): a map with north up, column = east, row = −north.
    """

    bare: tuple[Gray, ...]
    periods_px: tuple[int, ...]  # the bare texture's period at each level
    clutter: tuple[Gray, ...] | None
    A0: FloatArray
    texel_m: float

    def A(self, level: int) -> FloatArray:
        """Level pixels to plane coordinates."""
        return self.A0 @ level_matrix(level)

    def level_for(self, footprint_m: float) -> int:
        """The coarsest level whose texel is no larger than the footprint of a pixel."""
        if not footprint_m > self.texel_m:
            return 0
        return min(len(self.bare) - 1, math.floor(math.log2(footprint_m / self.texel_m)))


def ground_textures(
    texture: Gray,
    texel_m: float,
    centre_ne_m: tuple[float, float],
    radius_m: float,
    distractors: Sequence[tuple[float, float, float]],
    kinds: Sequence[DistractorKind],
    rng: np.random.Generator,
    min_level_px: int = 16,
    min_bare_px: int = 1024,
) -> Ground:
    """The ground: a mirror-tiled photograph, with ``distractors`` (north_m, east_m, size_m)
    painted on a canvas covering the disc of ``radius_m`` around ``centre_ne_m``."""
    period = np.ascontiguousarray(mirror_tile(texture, 2 * texture.shape[0], 2 * texture.shape[1]))
    p = min(period.shape)
    n_levels = 1
    while p % 2 == 0 and p // 2 >= min_level_px:
        p //= 2
        n_levels += 1
    unit = 1 << (n_levels - 1)
    # canvas side: the disc, rounded up so every level halves exactly
    n0 = max(unit, -(-math.ceil(2.0 * radius_m / texel_m) // unit) * unit) if distractors else unit
    c = (n0 - 1) / 2.0
    north0, east0 = centre_ne_m
    # (col, row) -> (north, east): north = north0 − (row − c)·s, east = east0 + (col − c)·s
    A0 = np.array(
        [[0.0, -texel_m, north0 + c * texel_m], [texel_m, 0.0, east0 - c * texel_m], [0.0, 0.0, 1.0]]
    )
    periods = [period]
    for _ in range(n_levels - 1):
        periods.append(halve(periods[-1]))
    # two periods at least, so that shifting by whole periods can centre any view in the tile
    bare = [np.ascontiguousarray(np.tile(q, (max(2, -(-min_bare_px // q.shape[0])),
                                             max(2, -(-min_bare_px // q.shape[1])))))
            for q in periods]
    clutter: list[Gray] | None = None
    if distractors:
        canvas = mirror_tile(texture, n0, n0)
        for north, east, size_m in distractors:
            col = c + (east - east0) / texel_m
            row = c - (north - north0) / texel_m
            draw_distractor(canvas, random_distractor(rng, kinds, col, row, size_m / texel_m))
        clutter = [canvas]
        for _ in range(n_levels - 1):
            clutter.append(halve(clutter[-1]))
    return Ground(tuple(bare), tuple(q.shape[0] for q in periods),
                  None if clutter is None else tuple(clutter), A0, texel_m)


# --- the platform top ----------------------------------------------------------------------


@dataclass(frozen=True)
class PlatformLevel:
    """The platform top at one resolution; ``A`` maps pixels to (forward_m, right_m)."""

    image: Gray
    A: FloatArray
    texel_m: float


def _parity(n: int, like: int) -> int:
    n = max(n, like)
    return n if (n - like) % 2 == 0 else n + 1


def platform_levels(
    artwork: Gray,
    pad_size_m: float,
    length_m: float,
    width_m: float,
    top: Gray,
    distractors: Sequence[tuple[float, float, float]],
    kinds: Sequence[DistractorKind],
    rng: np.random.Generator,
    min_pad_px: int = 4,
) -> tuple[PlatformLevel, ...]:
    """The platform top with the pad artwork centred on it, from fine to coarse.

    Orientation: the artwork's top (row 0) points along the platform's heading (forward) and its
    columns increase to the platform's right, so a camera looking straight down with its image
    top along the heading sees the artwork unmirrored and upright. Canvas rows run along
    −forward (length), columns along right (width). ``top`` is a texture for the bare top at the
    finest resolution; ``distractors`` (forward_m, right_m, size_m) are painted on it.
    Each level halves the artwork exactly (box filter), so the pad's centre stays at the centre
    of every level.
    """
    n0 = artwork.shape[0]
    if artwork.ndim != 2 or artwork.shape[1] != n0:
        raise ValueError(f"pad artwork must be a square grayscale image, got shape {artwork.shape}")
    texel0 = pad_size_m / n0
    rows0 = _parity(round(length_m / texel0), n0)
    cols0 = _parity(round(width_m / texel0), n0)
    bare0 = np.ascontiguousarray(mirror_tile(top, rows0, cols0))
    for forward, right, size_m in distractors:
        col = (cols0 - 1) / 2.0 + right / texel0
        row = (rows0 - 1) / 2.0 - forward / texel0
        draw_distractor(bare0, random_distractor(rng, kinds, col, row, size_m / texel0))
    levels = []
    art = artwork
    level = 0
    while True:
        n = art.shape[0]
        s = pad_size_m / n
        rows = _parity(round(length_m / s), n)
        cols = _parity(round(width_m / s), n)
        img = (bare0 if level == 0 else
               cv2.resize(bare0, (cols, rows), interpolation=cv2.INTER_AREA)).copy()
        r0, c0 = (rows - n) // 2, (cols - n) // 2
        img[r0 : r0 + n, c0 : c0 + n] = art
        rc, cc = (rows - 1) / 2.0, (cols - 1) / 2.0
        # (col, row) -> (forward, right): forward = −(row − rc)·s, right = (col − cc)·s
        A = np.array([[0.0, -s, rc * s], [s, 0.0, -cc * s], [0.0, 0.0, 1.0]])
        levels.append(PlatformLevel(np.ascontiguousarray(img), A, s))
        if n % 2 or n // 2 < min_pad_px:
            break
        art = halve(art)
        level += 1
    return tuple(levels)


def platform_level_for(levels: Sequence[PlatformLevel], footprint_m: float) -> PlatformLevel:
    """The coarsest level whose texel is no larger than a pixel's footprint."""
    chosen = levels[0]
    for lv in levels:
        if lv.texel_m <= footprint_m:
            chosen = lv
    return chosen
