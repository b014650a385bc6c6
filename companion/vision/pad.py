"""Pad artwork: the image printed on the landing pad, as a square grayscale picture.

The default is the paper's pad, a white letter H inside a white ring on a dark square. The
artwork's centre is the pad's centre; its side spans ``Pad.size_m`` (the circle's outer
diameter), so one pixel of an N-pixel artwork is ``size_m / N`` metres.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from companion.profile import Pad

Gray = NDArray[np.uint8]

PAD_DARK = 40
PAD_LIGHT = 235


def h_circle_pad(size_px: int = 256, dark: int = PAD_DARK, light: int = PAD_LIGHT) -> Gray:
    """A white H in a white ring on a dark square; the ring's outer edge touches the sides."""
    if size_px < 16:
        raise ValueError(f"pad artwork of {size_px} px is too small (16 px at least)")
    s = size_px
    img = np.full((s, s), dark, dtype=np.uint8)
    c = (s - 1) / 2.0
    # draw at 16x sub-pixel precision so small artworks stay centred
    shift = 4
    scale = 1 << shift

    def pt(x: float, y: float) -> tuple[int, int]:
        return round(x * scale), round(y * scale)

    ring_outer = s / 2.0
    ring_width = 0.08 * s
    radius = ring_outer - ring_width / 2.0
    cv2.circle(img, pt(c, c), round(radius * scale), int(light),
               thickness=max(1, round(ring_width)), lineType=cv2.LINE_AA, shift=shift)
    # the H: two posts and a bar, 0.46 s tall, 0.34 s wide
    h, w, t = 0.46 * s, 0.34 * s, 0.09 * s
    x0, x1 = c - w / 2.0, c + w / 2.0
    y0, y1 = c - h / 2.0, c + h / 2.0
    for (ax, ay, bx, by) in [
        (x0, y0, x0 + t, y1),
        (x1 - t, y0, x1, y1),
        (x0, c - t / 2.0, x1, c + t / 2.0),
    ]:
        poly = np.array([pt(ax, ay), pt(bx, ay), pt(bx, by), pt(ax, by)], dtype=np.int32)
        cv2.fillConvexPoly(img, poly, int(light), lineType=cv2.LINE_AA, shift=shift)
    return img


def fiducial_pad(dictionary: str, marker_id: int, size_px: int = 256) -> Gray:
    """An ArUco or AprilTag marker with a one-cell white border, filling the square."""
    try:
        dict_id = getattr(cv2.aruco, dictionary)
    except AttributeError as e:
        raise ValueError(f"unknown fiducial dictionary {dictionary!r}") from e
    d = cv2.aruco.getPredefinedDictionary(dict_id)
    cells = d.markerSize + 2
    inner = max(cells, (size_px * cells) // (cells + 2))
    marker = cv2.aruco.generateImageMarker(d, marker_id, inner)
    pad = np.full((size_px, size_px), 255, dtype=np.uint8)
    off = (size_px - inner) // 2
    pad[off : off + inner, off : off + inner] = marker
    return pad


def load_pad_image(path: str | Path, size_px: int = 256) -> Gray:
    """User artwork, converted to grayscale and resized to a square; errors name the file."""
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise ValueError(f"{path}: cannot read the pad image")
    if min(img.shape) < 24:
        raise ValueError(f"{path}: pad image {img.shape[1]}x{img.shape[0]} is too small (24 px)")
    return np.asarray(cv2.resize(img, (size_px, size_px), interpolation=cv2.INTER_AREA))


def pad_artwork(pad: Pad, size_px: int = 256) -> Gray:
    """The artwork a profile's pad carries."""
    if pad.pattern == "h_circle":
        return h_circle_pad(size_px)
    if pad.pattern in ("aruco", "apriltag"):
        return fiducial_pad(pad.fiducial_dictionary, pad.fiducial_id, size_px)
    assert pad.image_path is not None
    return load_pad_image(pad.image_path, size_px)
