"""The cascade trainer: our evaluator agrees with cv2.CascadeClassifier, training is seeded and
its cascade finds the pad it was trained on, the XML round-trips, bad input is refused."""

from __future__ import annotations

import argparse
from pathlib import Path

import cv2
import numpy as np
import pytest

from companion.vision.cascade.dataset import PAD_FILL, view_homography
from companion.vision.cascade.haar import (
    basic_features,
    feature_values,
    norm_factors,
    windows_evaluable,
)
from companion.vision.cascade.model import Cascade, Stage, Stump, read_cascade
from companion.vision.cascade.train import QUICK, train_cascade, train_command
from companion.vision.pad import h_circle_pad

FEATURES = basic_features()


def _opencv_passes(cascade: Cascade, patches: np.ndarray, tmp: Path) -> np.ndarray:
    """OpenCV's verdict on each 24×24 patch, stacked one per row at x = 0.

    The first window of a row is always evaluated; later ones are not (detectMultiScale skips the
    window after one that fails the first stage), so each patch starts its own row.
    """
    path = tmp / "c.xml"
    cascade.write(path)
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty()
    n = len(patches)
    mosaic = np.zeros((n * 24 + 1, 25), np.uint8)
    for i, p in enumerate(patches):
        mosaic[i * 24 : i * 24 + 24, :24] = p
    rects = cc.detectMultiScale(mosaic, 1.1, 0, minSize=(24, 24), maxSize=(24, 24))
    hit = {(int(x), int(y)) for x, y, _, _ in np.asarray(rects).reshape(-1, 4)}
    return np.array([(0, i * 24) in hit for i in range(n)])


def _random_patches(rng: np.random.Generator, n: int) -> np.ndarray:
    p = rng.random((n, 24, 24)) * 255 * rng.uniform(0.1, 1.0, size=(n, 1, 1))
    p[::2] = np.stack([cv2.GaussianBlur(q, (5, 5), 2) for q in p[::2]])
    return p.astype(np.uint8)


def test_feature_values_match_a_direct_sum() -> None:
    rng = np.random.default_rng(3)
    p = _random_patches(rng, 5)
    f = FEATURES[12345]
    direct = np.array([
        sum(wt * float(q[y : y + h, x : x + w].astype(np.float64).sum()) for x, y, w, h, wt in f.rects)
        for q in p
    ])
    inner = p[:, 1:-1, 1:-1].astype(np.float64)
    nf = np.sqrt(inner[0].size * (inner**2).sum((1, 2)) - inner.sum((1, 2)) ** 2)
    np.testing.assert_allclose(norm_factors(p), nf)
    np.testing.assert_allclose(feature_values(p, [f])[:, 0], direct / nf, rtol=1e-12)


def test_one_stump_threshold_sweep_decides_like_opencv(tmp_path: Path) -> None:
    """Thresholds just below and just above our value flip OpenCV's decision exactly."""
    rng = np.random.default_rng(0)
    patches = _random_patches(rng, 40)
    for k in range(40):
        f = FEATURES[int(rng.integers(len(FEATURES)))]
        v = float(feature_values(patches[k : k + 1], [f])[0, 0])
        for delta in (-2e-4, 2e-4):
            c = Cascade(24, 24, (f,), (Stage((Stump(0, v + delta, -1.0, 1.0),), 0.0),))
            ours = bool(c.passes(patches[k : k + 1])[0])
            theirs = bool(_opencv_passes(c, patches[k : k + 1], tmp_path)[0])
            assert ours == theirs, (k, delta, v)
            if windows_evaluable(patches[k : k + 1])[0]:
                assert ours == (delta < 0)


def test_flat_windows_are_never_evaluated_by_opencv(tmp_path: Path) -> None:
    flat = np.full((1, 24, 24), 128, np.uint8)
    low = (np.random.default_rng(1).random((1, 24, 24)) * 20 + 100).astype(np.uint8)  # std ≈ 6
    assert not windows_evaluable(flat)[0] and not windows_evaluable(low)[0]
    c = Cascade(24, 24, (FEATURES[0],), (Stage((Stump(0, -1e9, 1.0, 1.0),), -1.0),))
    assert not _opencv_passes(c, np.concatenate([flat, low]), tmp_path).any()


@pytest.fixture(scope="module")
def quick_run():  # type: ignore[no-untyped-def]
    return train_cascade(h_circle_pad(256), QUICK, seed=11, log=False)


def test_quick_training_is_seeded(quick_run) -> None:  # type: ignore[no-untyped-def]
    again = train_cascade(h_circle_pad(256), QUICK, seed=11, log=False)
    assert again.cascade.to_xml() == quick_run.cascade.to_xml()
    other = train_cascade(h_circle_pad(256), QUICK.__class__(**{**QUICK.__dict__, "stages": 2}),
                          seed=12, log=False)
    assert other.cascade.to_xml() != quick_run.cascade.to_xml()


def test_trained_cascade_matches_opencv_window_by_window(quick_run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from companion.vision.cascade.dataset import synth_positives

    rng = np.random.default_rng(5)
    patches = np.concatenate([synth_positives(rng, h_circle_pad(256), 100), _random_patches(rng, 200)])
    ours = quick_run.cascade.passes(patches)
    theirs = _opencv_passes(quick_run.cascade, patches, tmp_path)
    assert ours[:100].mean() > 0.8  # it passes most positives...
    assert ours[100:].mean() < 0.2  # ...and rejects most noise
    np.testing.assert_array_equal(ours, theirs)


def test_quick_cascade_detects_the_pad_it_was_trained_on(quick_run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "q.xml"
    quick_run.cascade.write(path)
    cc = cv2.CascadeClassifier(str(path))
    rng = np.random.default_rng(8)
    art = h_circle_pad(256)
    found = 0
    for _ in range(20):
        bg = (100 + rng.normal(0, 12, (480, 640))).clip(0, 255).astype(np.uint8)
        d = rng.uniform(40, 120)
        c = np.array([rng.uniform(d, 640 - d), rng.uniform(d, 480 - d)])
        H = view_homography(rng, 256, 640, d, c, 20.0)
        pad = cv2.warpPerspective(art, H, (640, 480))
        m = cv2.warpPerspective(np.full_like(art, 255), H, (640, 480)) / 255.0
        img = (pad * m + bg * (1 - m)).astype(np.uint8)
        w = d / PAD_FILL
        r = cc.detectMultiScale(img, 1.1, 2, minSize=(int(w * 0.75), int(w * 0.75)),
                                maxSize=(int(w * 1.3), int(w * 1.3)))
        found += any(abs(x + ww / 2 - c[0]) < 0.2 * d and abs(y + hh / 2 - c[1]) < 0.2 * d
                     for x, y, ww, hh in r)
    assert found >= 18


def test_xml_round_trip(quick_run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "c.xml"
    quick_run.cascade.write(path)
    back = read_cascade(path)
    assert back.features == quick_run.cascade.features
    assert len(back.stages) == len(quick_run.cascade.stages)
    for a, b in zip(back.stages, quick_run.cascade.stages, strict=True):
        assert a.threshold == pytest.approx(b.threshold, rel=1e-6)
        assert [s.feature for s in a.stumps] == [s.feature for s in b.stumps]


@pytest.mark.parametrize("content", ["", "not xml at all", "<opencv_storage><cascade>"
                                     "<stageType>BOOST</stageType><featureType>LBP</featureType>"
                                     "</cascade></opencv_storage>"])
def test_malformed_cascade_is_refused_naming_the_file(tmp_path: Path, content: str) -> None:
    path = tmp_path / "bad.xml"
    path.write_text(content)
    with pytest.raises(ValueError, match=r"bad\.xml"):
        read_cascade(path)


def _train_args(tmp_path: Path, pad_image: str | None) -> argparse.Namespace:
    return argparse.Namespace(pad_image=pad_image, out=str(tmp_path / "out"), seed=0, stages=1,
                              quick=True)


def test_train_command_refuses_a_tiny_or_unreadable_pad_image(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    tiny = tmp_path / "tiny.png"
    cv2.imwrite(str(tiny), np.zeros((10, 10), np.uint8))
    assert train_command(_train_args(tmp_path, str(tiny))) == 1
    assert "tiny.png" in capsys.readouterr().err
    assert train_command(_train_args(tmp_path, str(tmp_path / "missing.png"))) == 1
    assert "missing.png" in capsys.readouterr().err


def test_train_command_writes_cascade_and_report(tmp_path: Path) -> None:
    import json

    art = tmp_path / "mine.png"
    cv2.imwrite(str(art), h_circle_pad(128))
    assert train_command(_train_args(tmp_path, str(art))) == 0
    out = tmp_path / "out"
    assert not cv2.CascadeClassifier(str(out / "cascade.xml")).empty()
    report = json.loads((out / "report.json").read_text())
    assert len(report["stages"]) == 1
    st = report["stages"][0]
    assert st["train_hit_rate"] >= QUICK.min_hit_rate
    assert st["train_false_alarm"] <= QUICK.max_false_alarm
