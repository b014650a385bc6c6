"""The far-range search's verifier, trained on its own candidates in rendered frames (session 4).

At 8–15 m the 0.30 m pad is 5–17 px. The far-range cascade (12 px window) finds it in 98 % of
the validation frames with ``far_max_upscale`` 3, but also passes about 0.6 false windows a
frame. The verifier of :mod:`companion.vision.verify`, trained on synthetic clutter scenes
(``pad_scene``) and on windows mined from pad-free photographs, separates those only partly:
at 5–17 px its positives and negatives do not look like the far search's candidates in flight
(ground textures, distractor rings and discs on the ground, a pad on its platform top, seen
under a 30° tilt). This one is trained on exactly those: frames of the simulator's renderer
(:func:`companion.vision.bench.render_frames`, with seeds of its own: never the test seed 2026
nor the validation seeds 99, 98 and 97), searched by the detector gated at the true height with
verification off; the far-range cascade's candidates that match the pad are its positives, the
others its negatives. Its features are the main verifier's (:data:`FAR_SPEC`, the 24 px
``PolarSpec``): read at the windows' own scale (12 or 16 px patches, 6–8 circles) they separated
the validation frames' candidates no better (docs/detector.md); the training data is what counts.

The file is an ordinary verifier (``companion-verifier-1``, :func:`~companion.vision.verify.
read_verifier`), shipped as ``companion/data/cascade/far/verifier_rendered_s5.json`` (session 5;
session 4's ``verifier_rendered.json`` stays): the detector uses it for the shipped far-range
cascade (``Detector.far_verifier_path`` names another).

``python3 -m companion.vision.far_verify --out V [--seed N] [--frames K] [--frames-per-scene S]
[--pad-free-frames F]`` trains one (seeded: the same seed gives the same file; the CPU time is
printed, not written). Session 5: scenes of 10 frames instead of 50 (8000 frames: 800 grounds,
lightings and clutter draws), plus hard negatives from 2000 pad-free frames at 8–15 m, and only
the far search runs, so its candidates are told from the main search's by which search found
them, not by their size (session 4's rule dropped its 14.0–14.4 px candidates).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import asdict, dataclass, field

import cv2
import numpy as np
from numpy.typing import NDArray

from companion.messages import Candidate
from companion.profile import Profile
from companion.vision.cascade.boost import train_stage
from companion.vision.detect import CascadeDetector, search_window
from companion.vision.verify import PolarSpec, Verifier, candidate_patches, polar_features

FAR_SPEC = PolarSpec()
RESERVED_SEEDS = {2026: "the held-out rendered test set", 2027: "a held-out rendered test set",
                  99: "a validation set", 98: "a validation set", 97: "a validation set",
                  96: "a validation set", 95: "a validation set", 94: "a validation set"}
CHUNK = 250  # frames rendered at a time


@dataclass(frozen=True)
class FarVerifierConfig:
    frames: int = 8000  # rendered frames with the pad in view, searched
    heights_m: tuple[float, float] = (5.0, 15.0)  # the far-range search runs from about 5 m
    frames_per_scene: int = 10  # a new ground, lighting and clutter every this many frames
    # hard negatives: pad-free rendered ground (the platform out of view), same scene draws
    pad_free_frames: int = 2000
    pad_free_heights_m: tuple[float, float] = (8.0, 15.0)
    far_max_upscale: float = 3.0  # the detector's, as it searches in flight
    spec: PolarSpec = field(default_factory=lambda: FAR_SPEC)
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.02
    max_weak_count: int = 200


@dataclass(frozen=True)
class FarWindows:
    """The far search's candidate windows (resampled to the spec's patch) and the frame count
    (pad-free frames included)."""

    positives: NDArray[np.uint8]
    negatives: NDArray[np.uint8]
    frames: int


def far_candidates(det: CascadeDetector, image: NDArray[np.uint8], height_m: float
                   ) -> list[Candidate]:
    """The far-range search's own candidates in a frame, unverified: the searches the detector
    plans at this height (:meth:`CascadeDetector._planned`), the far one alone; none when the
    gate leaves the far cascade nothing. Told by the search that found them, not by their size
    (at ``far_max_upscale`` 3 the far search reports pads up to 14.4 px, the main one from 14)."""
    far = det.far
    if far is None:
        return []
    sw = search_window(det.camera, det.pad_size_m, det.config, height_m)
    return [c for search, gate, scale in det._planned(sw, height_m) if search is far
            for c, _ in det._search(far, image, gate, scale)]


def far_search_windows(profile: Profile, seed: int, config: FarVerifierConfig) -> FarWindows:
    """Render frames (seeded) and collect the far-range cascade's candidates.

    ``config.frames`` frames with the pad in view and ``config.pad_free_frames`` without it, a
    scene every ``config.frames_per_scene`` frames, rendered CHUNK at a time, each chunk from
    its own seed. Only the far-range search runs (the split gate's part below
    ``far_cascade_below_px``, as the detector plans it), so every window is the far
    cascade's. A candidate matches the pad when within a quarter of the pad's size of its
    centre and a factor 2 of its size, as the bench scores; all others, and every candidate
    of a pad-free frame, are negatives."""
    from companion.geometry import PinholeCamera
    from companion.vision.bench import render_frames

    if seed in RESERVED_SEEDS:
        raise ValueError(f"seed {seed} renders {RESERVED_SEEDS[seed]}: train on other seeds")
    cam = PinholeCamera.from_config(profile.camera)
    cfg = profile.detector.model_copy(update={
        "verify": False, "far_gate": "split", "far_max_upscale": config.far_max_upscale})
    det = CascadeDetector(cam, profile.pad.size_m, cfg)
    if det.far is None:
        raise ValueError("the profile's detector has no far-range cascade to train a verifier for")
    n = config.spec.patch_px
    pos: list[NDArray[np.uint8]] = []
    neg: list[NDArray[np.uint8]] = []
    jobs = [(config.frames, config.heights_m, True),
            (config.pad_free_frames, config.pad_free_heights_m, False)]
    chunks = [(k, count, heights, pad) for count, heights, pad in jobs
              for k in range(-(-count // CHUNK))]
    seeds = np.random.SeedSequence(seed).generate_state(len(chunks))
    # one OpenCV thread: with several, detectMultiScale's candidates come in a varying order,
    # and so would the windows (the fit's held-out draw depends on their order)
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        for (k, count, heights, pad), chunk_seed in zip(chunks, seeds, strict=True):
            frames = render_frames(profile, min(CHUNK, count - k * CHUNK), int(chunk_seed),
                                   heights_m=heights, per_scene=config.frames_per_scene,
                                   pad_in_view=pad)
            for f in frames:
                cands = far_candidates(det, f.image, f.height_m)
                if not cands:
                    continue
                patches = candidate_patches(f.image, cands, n)
                for c, p in zip(cands, patches, strict=True):
                    ok = pad and (math.hypot(c.u_px - f.u_px, c.v_px - f.v_px)
                                  <= 0.25 * f.size_px
                                  and 0.5 <= max(c.width_px, c.height_px) / f.size_px <= 2.0)
                    (pos if ok else neg).append(p)
    finally:
        cv2.setNumThreads(threads)
    empty = np.empty((0, n, n), np.uint8)
    return FarWindows(np.stack(pos) if pos else empty, np.stack(neg) if neg else empty,
                      config.frames + config.pad_free_frames)


def train_far_verifier(profile: Profile, seed: int,
                       config: FarVerifierConfig = FarVerifierConfig(),
                       ) -> tuple[Verifier, dict[str, object]]:
    """:func:`fit_far_verifier` on :func:`far_search_windows`. Seeded: the same seed and
    config give the same verifier."""
    t0 = time.process_time()
    ver, report = fit_far_verifier(far_search_windows(profile, seed, config), seed, config)
    return ver, report | {"cpu_seconds": round(time.process_time() - t0, 1)}


def fit_far_verifier(w: FarWindows, seed: int, config: FarVerifierConfig = FarVerifierConfig(),
                     ) -> tuple[Verifier, dict[str, object]]:
    """One boosted stage on the windows; a fifth of each set (seeded draw) held out for the
    report."""
    if len(w.positives) < 50 or len(w.negatives) < 50:
        raise ValueError(f"{len(w.positives)} pad and {len(w.negatives)} other far-range windows "
                         f"in {w.frames} frames: too few to train a verifier (render more frames)")
    rng = np.random.default_rng(seed)
    pos = w.positives[rng.permutation(len(w.positives))]
    neg = w.negatives[rng.permutation(len(w.negatives))]
    k_pos, k_neg = len(pos) // 5, len(neg) // 5
    spec = config.spec
    fit = train_stage(polar_features(pos[k_pos:], spec), polar_features(neg[k_neg:], spec),
                      config.min_hit_rate, config.max_false_alarm, config.max_weak_count)
    ver = Verifier(spec, fit.stumps, fit.threshold)
    report: dict[str, object] = {
        "trained_on": "far-range cascade candidates in rendered frames", "seed": seed,
        "config": asdict(config), "frames": w.frames, "positives": len(pos),
        "negatives": len(neg), "stumps": len(fit.stumps), "train_hit_rate": fit.hit_rate,
        "train_false_alarm": fit.false_alarm,
        "held_out_hit_rate": float(np.mean(ver.scores(pos[:k_pos]) >= ver.threshold)),
        "held_out_false_alarm": float(np.mean(ver.scores(neg[:k_neg]) >= ver.threshold)),
    }
    return ver, report


def main(argv: list[str] | None = None) -> int:
    from companion.profile import load_named_profile

    ap = argparse.ArgumentParser(prog="python3 -m companion.vision.far_verify")
    ap.add_argument("--out", required=True, help="verifier JSON to write")
    ap.add_argument("--seed", type=int, default=1001)
    ap.add_argument("--frames", type=int, default=FarVerifierConfig.frames)
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--frames-per-scene", type=int, default=FarVerifierConfig.frames_per_scene)
    ap.add_argument("--pad-free-frames", type=int, default=FarVerifierConfig.pad_free_frames)
    ap.add_argument("--max-weak-count", type=int, default=FarVerifierConfig.max_weak_count)
    args = ap.parse_args(argv)
    cv2.setNumThreads(1)
    cfg = FarVerifierConfig(frames=args.frames, frames_per_scene=args.frames_per_scene,
                            pad_free_frames=args.pad_free_frames,
                            max_weak_count=args.max_weak_count)
    ver, report = train_far_verifier(load_named_profile(args.profile), args.seed, cfg)
    # the file without the CPU time, so that the same seed writes the same bytes
    ver.write(args.out, {k: v for k, v in report.items() if k != "cpu_seconds"}
              | {"profile": args.profile})
    print(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
