"""Haar-like features on integral images, evaluated exactly as OpenCV's HAAR cascade does.

OpenCV 4.x (``cascadedetect.cpp``, ``HaarEvaluator``) evaluates a window of the original
window size W×H in an image scaled down to the search scale:

- the normalisation factor uses the window shrunk by one pixel on every side (area A =
  (W−2)(H−2)): ``nf = sqrt(A·sqsum − sum²)``, or 1 when that is not positive;
- a feature's value is ``Σ weight_r · rectsum_r / nf`` over its (up to 3) weighted rectangles;
- a stump sends the value left (leaf 0) when ``value < threshold``;
- a window whose ``A / nf ≥ 0.1`` (standard deviation of the shrunk window ≤ 10 grey levels),
  or whose ``nf`` is not positive, is rejected before any stage runs (``setWindow`` returns
  false). Such flat windows can never be detected, so the trainer leaves them out.

A feature here is the ``(x, y, w, h, weight)`` rectangles OpenCV's XML stores. Because a rectangle
sum is four corners of the integral image, a feature's raw value is a linear map of the
integral image; all features of all samples come out of one sparse matrix product.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
Gray = NDArray[np.uint8]

WINDOW_PX = 24


@dataclass(frozen=True)
class HaarFeature:
    """Up to three weighted rectangles ``(x, y, w, h, weight)`` inside the window."""

    rects: tuple[tuple[int, int, int, int, float], ...]

    def __post_init__(self) -> None:
        if not 1 <= len(self.rects) <= 3:
            raise ValueError(f"a HAAR feature has 1 to 3 rectangles, got {len(self.rects)}")


def basic_features(window_w: int = WINDOW_PX, window_h: int = WINDOW_PX) -> list[HaarFeature]:
    """All upright Haar-like features of OpenCV's BASIC set plus the centre-surround (CORE) one,
    in traincascade's weighted form (a whole rectangle at −1 and a sub-rectangle at +2, +3, +9).
    """
    feats: list[HaarFeature] = []
    W, H = window_w, window_h
    for x in range(W):
        for y in range(H):
            for dx in range(1, W + 1):
                for dy in range(1, H + 1):
                    # two halves side by side: right half brighter is positive
                    if x + 2 * dx <= W and y + dy <= H:
                        feats.append(HaarFeature(((x, y, 2 * dx, dy, -1.0), (x + dx, y, dx, dy, 2.0))))
                    # two halves stacked
                    if x + dx <= W and y + 2 * dy <= H:
                        feats.append(HaarFeature(((x, y, dx, 2 * dy, -1.0), (x, y + dy, dx, dy, 2.0))))
                    # three bands, middle one against the whole
                    if x + 3 * dx <= W and y + dy <= H:
                        feats.append(HaarFeature(((x, y, 3 * dx, dy, -1.0), (x + dx, y, dx, dy, 3.0))))
                    if x + dx <= W and y + 3 * dy <= H:
                        feats.append(HaarFeature(((x, y, dx, 3 * dy, -1.0), (x, y + dy, dx, dy, 3.0))))
                    # checkerboard
                    if x + 2 * dx <= W and y + 2 * dy <= H:
                        feats.append(HaarFeature((
                            (x, y, 2 * dx, 2 * dy, -1.0),
                            (x, y, dx, dy, 2.0),
                            (x + dx, y + dy, dx, dy, 2.0),
                        )))
                    # centre against the 3×3 block around it
                    if x + 3 * dx <= W and y + 3 * dy <= H:
                        feats.append(HaarFeature((
                            (x, y, 3 * dx, 3 * dy, -1.0),
                            (x + dx, y + dy, dx, dy, 9.0),
                        )))
    return feats


def integral_images(patches: NDArray[np.uint8]) -> tuple[FloatArray, FloatArray]:
    """Sum and squared-sum integral images (N, H+1, W+1) of patches (N, H, W), as cv2.integral."""
    p = np.asarray(patches, dtype=np.float64)
    n, h, w = p.shape
    ii = np.zeros((n, h + 1, w + 1))
    ii2 = np.zeros((n, h + 1, w + 1))
    ii[:, 1:, 1:] = p.cumsum(1).cumsum(2)
    ii2[:, 1:, 1:] = (p * p).cumsum(1).cumsum(2)
    return ii, ii2


def norm_factors(patches: NDArray[np.uint8]) -> FloatArray:
    """OpenCV's variance normalisation nf per window (N,), over the window shrunk by 1 px."""
    p = np.asarray(patches, dtype=np.float64)[:, 1:-1, 1:-1]
    area = p.shape[1] * p.shape[2]
    s = p.sum(axis=(1, 2))
    s2 = (p * p).sum(axis=(1, 2))
    v = area * s2 - s * s
    return np.where(v > 0.0, np.sqrt(np.maximum(v, 0.0)), 1.0)


def windows_evaluable(patches: NDArray[np.uint8]) -> NDArray[np.bool_]:
    """Whether OpenCV evaluates each window at all (``HaarEvaluator::setWindow``)."""
    p = np.asarray(patches, dtype=np.float64)[:, 1:-1, 1:-1]
    area = p.shape[1] * p.shape[2]
    s = p.sum(axis=(1, 2))
    s2 = (p * p).sum(axis=(1, 2))
    v = area * s2 - s * s
    nf = np.sqrt(np.maximum(v, 0.0))
    with np.errstate(divide="ignore"):
        return (v > 0.0) & (area * np.float32(1.0) / np.where(nf > 0, nf, 1.0) < 0.1)


def feature_matrix(features: list[HaarFeature], window_w: int, window_h: int) -> sp.csc_matrix:
    """Sparse ((H+1)(W+1), F) matrix M with raw feature values = flattened integral @ M."""
    stride = window_w + 1
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    for j, f in enumerate(features):
        for x, y, w, h, wt in f.rects:
            for (cx, cy), sign in (
                ((x, y), 1.0), ((x + w, y), -1.0), ((x, y + h), -1.0), ((x + w, y + h), 1.0)
            ):
                rows.append(cy * stride + cx)
                cols.append(j)
                vals.append(sign * wt)
    shape = ((window_h + 1) * stride, len(features))
    return sp.csc_matrix((vals, (rows, cols)), shape=shape)


def feature_values(patches: NDArray[np.uint8], features: list[HaarFeature]) -> FloatArray:
    """Normalised feature values (N, F) of 8-bit patches (N, H, W), as OpenCV computes them."""
    patches = np.asarray(patches)
    if patches.ndim != 3 or patches.dtype != np.uint8:
        raise ValueError(f"patches must be uint8 (N, H, W), got {patches.dtype} {patches.shape}")
    n, h, w = patches.shape
    ii, _ = integral_images(patches)
    M = feature_matrix(features, w, h)
    raw = np.asarray(M.T @ ii.reshape(n, -1).T).T  # (F, P) @ (P, N), sparse times dense
    return raw / norm_factors(patches)[:, None]
