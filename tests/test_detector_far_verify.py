"""The far-range verifier trained on the far search's own candidates (session 4, issue 3)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from companion.geometry import PinholeCamera
from companion.profile import load_named_profile
from companion.vision.detect import SHIPPED_FAR_CASCADE, SHIPPED_FAR_VERIFIER, CascadeDetector
from companion.vision.far_verify import (
    FAR_SPEC,
    FarVerifierConfig,
    FarWindows,
    far_search_windows,
    fit_far_verifier,
)
from companion.vision.verify import VERIFIER_FILE, read_verifier

PROFILE = load_named_profile("paper")
CAMERA = PinholeCamera.from_config(PROFILE.camera)
SMALL = FarVerifierConfig(frames=10, pad_free_frames=0)


def _detector(**update: object) -> CascadeDetector:
    return CascadeDetector(CAMERA, PROFILE.pad.size_m, PROFILE.detector.model_copy(update=update))


def test_the_shipped_far_cascade_gets_the_rendered_verifier_and_others_do_not() -> None:
    det = _detector()
    assert det.far is not None and det.far.verifier is not None
    assert det.far.verifier.spec == FAR_SPEC and det.far.window_px == 12
    assert det.far.verifier == read_verifier(SHIPPED_FAR_VERIFIER)
    # the session-3 verifier beside the far cascade, on request
    old = _detector(far_verifier_path=str(SHIPPED_FAR_CASCADE.parent / VERIFIER_FILE))
    assert old.far is not None and old.far.verifier is not None
    assert old.far.verifier != det.far.verifier
    # the main cascade keeps its own
    assert det.main.verifier is not None and det.main.verifier.spec.patch_px == 24


def test_bad_far_verifier_files_are_refused_by_name(tmp_path: Path) -> None:
    missing = tmp_path / "nope.json"
    with pytest.raises(ValueError, match=r"nope\.json.*not found"):
        _detector(far_verifier_path=str(missing))
    doc = json.loads(SHIPPED_FAR_VERIFIER.read_text(encoding="utf-8"))
    cases = {
        "empty.json": "",
        "garbage.json": "{not json",
        "format.json": json.dumps(doc | {"format": "something-else"}),
        "range.json": json.dumps(doc | {"stumps": [[FAR_SPEC.feature_count, 0.0, -1.0, 1.0]]}),
        "nan.json": json.dumps(doc | {"threshold": float("nan")}),
        "spec.json": json.dumps(doc | {"spec": {"patch_px": 16, "rings": 3}}),
    }
    for name, text in cases.items():
        p = tmp_path / name
        p.write_text(text, encoding="utf-8")
        with pytest.raises(ValueError, match=re.escape(name)):
            _detector(far_verifier_path=str(p))


def test_training_refuses_the_test_and_validation_seeds() -> None:
    for seed in (2026, 99, 98, 97):
        with pytest.raises(ValueError, match=f"seed {seed}"):
            far_search_windows(PROFILE, seed, SMALL)


@pytest.fixture(scope="module")
def fresh() -> FarWindows:
    """The far search's windows in frames no verifier was trained on (seed 4242, 8–15 m)."""
    return far_search_windows(PROFILE, 4242, FarVerifierConfig(
        frames=150, heights_m=(8.0, 15.0), frames_per_scene=50, pad_free_frames=0))


def test_the_window_collection_is_seeded() -> None:
    cfg = FarVerifierConfig(frames=30, heights_m=(8.0, 15.0), pad_free_frames=0)
    a, b = far_search_windows(PROFILE, 5, cfg), far_search_windows(PROFILE, 5, cfg)
    assert len(a.positives) >= 20 and a.positives.shape[1:] == (FAR_SPEC.patch_px,) * 2
    np.testing.assert_array_equal(a.positives, b.positives)
    np.testing.assert_array_equal(a.negatives, b.negatives)


def test_fitting_is_seeded_and_meets_its_hit_rate(fresh: FarWindows) -> None:
    cfg = FarVerifierConfig(max_weak_count=20)
    a, rep = fit_far_verifier(fresh, 7, cfg)
    b, _ = fit_far_verifier(fresh, 7, cfg)
    assert a.to_json() == b.to_json()
    assert a.spec == FAR_SPEC and 1 <= len(a.stumps) <= 20
    # on its own training windows the stage keeps ≥ 99.5 % of the pads (its hit-rate target)
    assert float(rep["train_hit_rate"]) >= 0.995  # type: ignore[arg-type]
    assert float(rep["train_false_alarm"]) < 0.5  # type: ignore[arg-type]
    few = FarWindows(fresh.positives[:10], fresh.negatives, fresh.frames)
    with pytest.raises(ValueError, match="too few"):
        fit_far_verifier(few, 7, cfg)


def test_the_shipped_far_verifier_separates_fresh_far_range_windows(fresh: FarWindows) -> None:
    """Most pads kept, most false hits dropped, at the default margin; compiled = reference."""
    ver = read_verifier(SHIPPED_FAR_VERIFIER)
    assert len(fresh.positives) >= 60 and len(fresh.negatives) >= 30
    margin = PROFILE.detector.far_verify_margin
    kept = np.mean(ver.scores(fresh.positives) >= ver.threshold + margin)
    passed = np.mean(ver.scores(fresh.negatives) >= ver.threshold + margin)
    assert kept >= 0.95 and passed <= 0.10  # measured: 99.3 % and 2.5 % (session 5's, +0.25)
    # session 3's far verifier at its margin (0.5) on the same windows keeps far fewer pads
    s3 = read_verifier(SHIPPED_FAR_CASCADE.parent / VERIFIER_FILE)
    kept_s3 = np.mean(s3.scores(fresh.positives) >= s3.threshold + 0.5)
    assert kept >= kept_s3 + 0.2  # measured: 57.7 %
    np.testing.assert_allclose(ver.scores(fresh.positives),
                               ver.scores(fresh.positives, compiled=False), atol=1e-9)
