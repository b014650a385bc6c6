"""Session 5's far-verifier data (issue 3): short scenes, pad-free hard negatives, and the far
search's candidates taken from the far search itself (not told apart by size)."""

from __future__ import annotations

import numpy as np
import pytest

from companion.geometry import PinholeCamera
from companion.messages import Candidate
from companion.profile import load_named_profile
from companion.vision.bench import render_frames
from companion.vision.detect import CascadeDetector, search_window
from companion.vision.far_verify import (
    RESERVED_SEEDS,
    FarVerifierConfig,
    far_candidates,
    far_search_windows,
)

PROFILE = load_named_profile("paper")
CAMERA = PinholeCamera.from_config(PROFILE.camera)


def test_scenes_last_per_scene_frames() -> None:
    """The scene (ground, lighting, clutter) is drawn every per_scene frames: the first 3
    frames of scenes of 3 equal those of scenes of 50 (same draws), the 4th does not."""
    a = render_frames(PROFILE, 4, 31, heights_m=(8.0, 15.0), per_scene=3)
    b = render_frames(PROFILE, 4, 31, heights_m=(8.0, 15.0))
    for fa, fb in zip(a[:3], b[:3], strict=True):
        np.testing.assert_array_equal(fa.image, fb.image)
    assert not np.array_equal(a[3].image, b[3].image)
    with pytest.raises(ValueError, match="per_scene"):
        render_frames(PROFILE, 1, 31, per_scene=0)


def test_pad_free_frames_differ_only_where_the_pad_was() -> None:
    with_pad = render_frames(PROFILE, 3, 32, heights_m=(8.0, 15.0), per_scene=3)
    without = render_frames(PROFILE, 3, 32, heights_m=(8.0, 15.0), per_scene=3,
                            pad_in_view=False)
    vv, uu = np.mgrid[0:CAMERA.height_px, 0:CAMERA.width_px]
    for f, g in zip(with_pad, without, strict=True):
        assert (f.u_px, f.v_px, f.height_m) == (g.u_px, g.v_px, g.height_m)
        diff = np.abs(f.image.astype(int) - g.image.astype(int)) > 0
        # the platform top (0.34 m across for the 0.30 m pad) and JPEG's 8 px blocks around it
        near = np.hypot(uu - f.u_px, vv - f.v_px) <= 1.0 * f.size_px + 24
        assert diff.sum() >= 0.3 * f.size_px ** 2  # the pad is gone
        assert not np.any(diff & ~near)  # and nothing else changed


def test_far_candidates_are_the_far_search_alone() -> None:
    """At 8.5-9.5 m the gate spans both cascades: the far search's candidates plus the main
    search's are the unverified detector's, and the far ones include pads above 14 px (the
    size rule of session 4 dropped them)."""
    cfg = PROFILE.detector.model_copy(update={"verify": False, "max_candidates": 1000})
    det = CascadeDetector(CAMERA, PROFILE.pad.size_m, cfg)
    assert det.far is not None
    above = n_far = n_main = 0
    for f in render_frames(PROFILE, 30, 33, heights_m=(8.5, 9.5), per_scene=10):
        far = far_candidates(det, f.image, f.height_m)
        sw = search_window(CAMERA, PROFILE.pad.size_m, cfg, f.height_m)
        main = [c for s, g, k in det._planned(sw, f.height_m) if s is det.main
                for c, _ in det._search(s, f.image, g, k)]
        whole = det.detect(f.image, 0.0, 0, f.height_m).candidates
        def key(c: Candidate) -> tuple[float, ...]:
            return (c.u_px, c.v_px, c.width_px, c.height_px, c.score)

        assert sorted(far + main, key=key) == sorted(whole, key=key)  # each search on its own
        assert all(max(c.width_px, c.height_px) < 14.0 * 1.05 for c in far)
        n_far, n_main = n_far + len(far), n_main + len(main)
        above += sum(max(c.width_px, c.height_px) > cfg.far_cascade_below_px for c in far)
    assert n_far >= 30 and n_main >= 1 and above >= 1


def test_pad_free_frames_give_only_negatives() -> None:
    cfg = FarVerifierConfig(frames=0, pad_free_frames=12, frames_per_scene=4)
    w = far_search_windows(PROFILE, 34, cfg)
    assert len(w.positives) == 0 and len(w.negatives) >= 1 and w.frames == 12
    w2 = far_search_windows(PROFILE, 34, cfg)
    np.testing.assert_array_equal(w.negatives, w2.negatives)


def test_the_new_validation_and_test_seeds_are_refused_too() -> None:
    assert {2026, 2027, 99, 98, 97, 96, 95, 94} <= set(RESERVED_SEEDS)
    for seed in (2027, 96, 95, 94):
        with pytest.raises(ValueError, match=f"seed {seed}"):
            far_search_windows(PROFILE, seed, FarVerifierConfig(frames=1, pad_free_frames=0))
