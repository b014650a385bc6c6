"""Gentle AdaBoost of regression stumps, one cascade stage at a time (vectorised numpy).

Gentle AdaBoost (Friedman, Hastie, Tibshirani 2000), as opencv_traincascade's GAB: labels
y ∈ {−1, +1}, weights w; each round fits the stump f(x) = mean of y in each leaf (weighted)
that minimises Σ w (y − f(x))², i.e. maximises S_L²/W_L + S_R²/W_R with S = Σ w y and W = Σ w
on each side of the threshold; then w ← w · exp(−y f(x)), renormalised. The stage threshold is
set so that at least ``min_hit_rate`` of the positives pass; rounds stop when no more than
``max_false_alarm`` of the negatives pass.

Thresholds of all features are searched at once: the samples are sorted once per feature and
per stage (feature values do not change within a stage, only weights do), and each round is a
cumulative sum along the sorted order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from companion.vision.cascade.haar import FloatArray


@dataclass(frozen=True)
class StumpFit:
    feature: int  # column in the stage's feature matrix
    threshold: float
    left: float
    right: float


@dataclass(frozen=True)
class StageFit:
    stumps: tuple[StumpFit, ...]
    threshold: float
    hit_rate: float
    false_alarm: float


def train_stage(
    values_pos: NDArray[np.float32],
    values_neg: NDArray[np.float32],
    min_hit_rate: float,
    max_false_alarm: float,
    max_weak_count: int,
) -> StageFit:
    """Boost stumps on feature matrices (P, F) and (N, F) until the stage meets its rates."""
    P, F = values_pos.shape
    N = values_neg.shape[0]
    if values_neg.shape[1] != F or P == 0 or N == 0:
        raise ValueError(f"need positives and negatives with equal features: {values_pos.shape}, "
                         f"{values_neg.shape}")
    X = np.vstack([values_pos, values_neg]).astype(np.float32)
    y = np.r_[np.ones(P), -np.ones(N)]
    w = np.r_[np.full(P, 0.5 / P), np.full(N, 0.5 / N)]
    order = np.argsort(X, axis=0, kind="stable").astype(np.int32)  # (n, F)
    Xs = np.take_along_axis(X, order, axis=0)
    # a split between sorted rows k and k+1 is possible only where the values differ
    splittable = Xs[1:] > Xs[:-1]  # (n-1, F)
    stumps: list[StumpFit] = []
    F_pos = np.zeros(P)
    F_neg = np.zeros(N)
    thr = 0.0
    fa = 1.0
    hit = 1.0
    for _ in range(max_weak_count):
        ws = w.astype(np.float32)[order]
        wys = (w * y).astype(np.float32)[order]
        WL = np.cumsum(ws, axis=0)[:-1]
        SL = np.cumsum(wys, axis=0)[:-1]
        Wt = np.float32(w.sum())
        St = np.float32((w * y).sum())
        WR = Wt - WL
        SR = St - SL
        with np.errstate(divide="ignore", invalid="ignore"):
            score = SL * SL / WL + SR * SR / WR
        score = np.where(splittable & (WL > 0) & (WR > 0), score, -np.inf)
        k, j = np.unravel_index(int(np.argmax(score)), score.shape)
        if not np.isfinite(score[k, j]):
            break
        t = float(0.5 * (float(Xs[k, j]) + float(Xs[k + 1, j])))
        t32 = float(np.float32(t))
        # leaf values in float64 from the exact split (as OpenCV will decide it, in float32)
        go_left = X[:, j] < np.float32(t32)
        wl, wr = w[go_left].sum(), w[~go_left].sum()
        left = float((w * y)[go_left].sum() / wl) if wl > 0 else 0.0
        right = float((w * y)[~go_left].sum() / wr) if wr > 0 else 0.0
        fx = np.where(go_left, left, right)
        stumps.append(StumpFit(int(j), t32, left, right))
        F_pos += fx[:P]
        F_neg += fx[P:]
        w = w * np.exp(-y * fx)
        w /= w.sum()
        # stage threshold: the min_hit_rate quantile of the positives' sums, a hair below
        srt = np.sort(F_pos)
        idx = int(np.floor((1.0 - min_hit_rate) * P))
        thr = float(srt[idx]) - 1e-4
        hit = float(np.mean(F_pos >= thr))
        fa = float(np.mean(F_neg >= thr))
        if fa <= max_false_alarm:
            break
    return StageFit(tuple(stumps), thr, hit, fa)


def stage_sums(values: FloatArray, stumps: tuple[StumpFit, ...]) -> FloatArray:
    """Sum of the stumps' leaf values for feature rows (n, F)."""
    out = np.zeros(values.shape[0])
    for st in stumps:
        out += np.where(values[:, st.feature] < np.float32(st.threshold), st.left, st.right)
    return out
