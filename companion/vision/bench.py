"""Detector figures: speed (``companion bench detector``) and accuracy on held-out sets.

- :func:`bench_detector`: gated (eq. 1 size gate, with and without a region around the pad)
  and ungated (full search) detection on rendered 640×480 frames, one core
  (``cv2.setNumThreads(1)``), median frames per second.
- ``python3 -m companion.vision.bench rendered``: recall, false positives per frame and centre
  error on frames of ``companion.sim.render`` (never used for training: the trainer synthesises
  its own positives), 0.5–15 m above the pad (log-uniform), tilt up to 30°, with clutter.
- ``python3 -m companion.vision.bench real``: the same figures on the real photographs in
  ``../shared/data/helipad_real`` (never trained on).

A candidate matches the pad when its centre is within a quarter of the pad's size of the true
centre and its size within a factor 2 of the true size; every other candidate is a false
positive. The centre error is that of the best-scored matching candidate.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import statistics
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from companion.geometry import PinholeCamera, euler_to_rot, ground_point_of_pixel
from companion.messages import Candidate
from companion.profile import Profile, load_named_profile
from companion.vision.detect import CascadeDetector

Gray = NDArray[np.uint8]

REAL_DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "helipad_real"


@dataclass(frozen=True)
class Frame:
    image: Gray
    height_m: float  # camera above the pad plane
    u_px: float
    v_px: float
    size_px: float  # apparent pad diameter (major axis), pixels
    tilt_deg: float


def render_frames(profile: Profile, count: int, seed: int, heights_m: tuple[float, float] = (0.5, 15.0),
                  max_tilt_deg: float = 30.0, clutter: bool = True, per_scene: int = 50,
                  pad_in_view: bool = True) -> list[Frame]:
    """Frames of the simulator's renderer with the pad somewhere in view (fully inside).

    A scene (ground texture and grey, platform grey, distractors, lighting, noise, JPEG) is
    drawn every ``per_scene`` frames (50: the test and validation sets of sessions 1-4).
    ``pad_in_view=False``: the same draws, but the platform is moved 1 km north, out of view
    (pad-free ground; the frame's pad truth, ``u_px``/``v_px``/``size_px``, is where the pad
    would have been)."""
    from companion.sim.render import Renderer, RenderOptions

    if per_scene < 1:
        raise ValueError(f"per_scene must be at least 1 frame, got {per_scene}")
    rng = np.random.default_rng(seed)
    cam = PinholeCamera.from_config(profile.camera)
    pad = profile.pad
    frames: list[Frame] = []
    away = np.zeros(3) if pad_in_view else np.array([1000.0, 0.0, 0.0])
    textures = ("grass", "gravel", "brick", "asphalt", "flat")
    while len(frames) < count:
        opts = RenderOptions(
            ground_texture=textures[int(rng.integers(len(textures)))],
            ground_gray=int(rng.integers(60, 180)),
            platform_gray=int(rng.integers(40, 160)),
            distractors=int(rng.integers(40, 200)) if clutter else 0,
            distractor_radius_m=8.0,
            distractor_size_m=(0.05, 0.6),
            light_gain=float(rng.uniform(0.6, 1.3)),
            light_offset_dn=float(rng.uniform(-20, 20)),
            gradient_strength=float(rng.uniform(0.0, 0.4)),
            noise_std_dn=float(rng.uniform(1.0, 5.0)),
            motion_blur=False,
            jpeg_quality=int(rng.integers(50, 95)) if rng.random() < 0.5 else None,
        )
        ren = Renderer(cam, pad, opts, rng)
        made = 0
        while made < per_scene and len(frames) < count:
            h = math.exp(rng.uniform(math.log(heights_m[0]), math.log(heights_m[1])))
            tilt = math.radians(max_tilt_deg) * math.sqrt(rng.uniform())
            az = rng.uniform(0, 2 * math.pi)
            R_wb = euler_to_rot(tilt * math.cos(az), tilt * math.sin(az), rng.uniform(-math.pi, math.pi))
            top_down = -pad.platform_height_m
            veh = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), top_down - h])
            # a pixel for the pad centre, then the platform under it
            a = cam.fx * pad.size_m / h
            margin = 0.75 * a + 2
            if 2 * margin >= min(cam.width_px, cam.height_px):
                continue
            uv = np.array([rng.uniform(margin, cam.width_px - margin),
                           rng.uniform(margin, cam.height_px - margin)])
            p = ground_point_of_pixel(cam, uv, veh, R_wb, top_down)
            if p is None:
                continue
            yaw = rng.uniform(-math.pi, math.pi)
            img = ren.render(veh, R_wb, p + away, yaw)
            # truth from the pad's circle as projected
            t = np.linspace(0, 2 * math.pi, 64, endpoint=False)
            ring = p + (pad.size_m / 2) * np.c_[np.cos(t), np.sin(t), np.zeros_like(t)]
            pc = cam.world_to_cam(np.vstack([p, ring]), veh, R_wb)
            if np.any(pc[:, 2] <= 0):
                continue
            px = cam.project(pc)
            if not np.all(cam.in_image(px[1:], 1.0)):
                continue
            size = float(np.max(px[1:].max(axis=0) - px[1:].min(axis=0)))
            frames.append(Frame(img, h, float(px[0, 0]), float(px[0, 1]), size, math.degrees(tilt)))
            made += 1
    return frames


@dataclass(frozen=True)
class FrameScore:
    found: bool
    false_positives: int
    centre_error_px: float | None


def score_frame(cands: tuple[Candidate, ...], u: float, v: float, size_px: float) -> FrameScore:
    def matches(c: Candidate) -> bool:
        d = math.hypot(c.u_px - u, c.v_px - v)
        s = max(c.width_px, c.height_px)
        return d <= 0.25 * size_px and 0.5 <= s / size_px <= 2.0

    ok = [c for c in cands if matches(c)]
    err = math.hypot(ok[0].u_px - u, ok[0].v_px - v) if ok else None
    return FrameScore(bool(ok), len(cands) - len(ok), err)


@dataclass(frozen=True)
class Summary:
    frames: int
    recall: float
    false_positives_per_frame: float
    median_centre_error_px: float | None
    p90_centre_error_px: float | None


def summarise(scores: list[FrameScore]) -> Summary:
    errs = sorted(s.centre_error_px for s in scores if s.centre_error_px is not None)
    return Summary(
        frames=len(scores),
        recall=sum(s.found for s in scores) / max(1, len(scores)),
        false_positives_per_frame=sum(s.false_positives for s in scores) / max(1, len(scores)),
        median_centre_error_px=statistics.median(errs) if errs else None,
        p90_centre_error_px=errs[int(0.9 * (len(errs) - 1))] if errs else None,
    )


def evaluate_rendered(profile: Profile, count: int, seed: int, cascade: str | None,
                      gated: bool = True) -> dict[str, object]:
    cam = PinholeCamera.from_config(profile.camera)
    det = CascadeDetector(cam, profile.pad.size_m, profile.detector, cascade)
    frames = render_frames(profile, count, seed)
    scores = []
    bins: dict[str, list[FrameScore]] = {}
    edges = (0.5, 1.0, 2.0, 4.0, 8.0, 15.0)
    for i, f in enumerate(frames):
        d = det.detect(f.image, 0.0, i, f.height_m if gated else None)
        s = score_frame(d.candidates, f.u_px, f.v_px, f.size_px)
        scores.append(s)
        for lo, hi in itertools.pairwise(edges):
            if lo <= f.height_m < hi or (hi == edges[-1] and f.height_m == hi):
                bins.setdefault(f"{lo:g}-{hi:g} m", []).append(s)
    return {
        "profile": profile.name, "seed": seed, "gated": gated,
        "overall": asdict(summarise(scores)),
        "by_height": {k: asdict(summarise(v)) for k, v in bins.items()},
    }


def evaluate_real(profile: Profile, cascade: str | None, polarity: str,
                  data: Path = REAL_DATA, x_scale: float = 1.0) -> dict[str, object]:
    """Full search (no height is known) on the real photographs; optional horizontal stretch."""
    labels: dict[str, list[tuple[float, float, float, float]]] = {}
    with open(data / "labels.csv", newline="") as fh:
        for row in csv.DictReader(fh):
            labels.setdefault(row["file"], []).append(
                (float(row["cx"]), float(row["cy"]), float(row["w"]), float(row["h"])))
    files = sorted(p.name for p in (data / "images").glob("*.jpg"))
    cfg = profile.detector.model_copy(update={"polarity": polarity})
    dets: dict[tuple[int, int], CascadeDetector] = {}
    pos_scores: list[FrameScore] = []
    neg_fp: list[int] = []
    per_file = []
    for name in files:
        img = cv2.imread(str(data / "images" / name), cv2.IMREAD_GRAYSCALE)
        assert img is not None, name
        if x_scale != 1.0:
            img = cv2.resize(img, None, fx=x_scale, fy=1.0, interpolation=cv2.INTER_AREA)
        h, w = img.shape
        if (w, h) not in dets:
            cam = PinholeCamera(width_px=w, height_px=h, fx=500.0, fy=500.0, cx=(w - 1) / 2, cy=(h - 1) / 2)
            dets[(w, h)] = CascadeDetector(cam, profile.pad.size_m, cfg, cascade)
        cands = dets[(w, h)].detect(np.ascontiguousarray(img), 0.0).candidates
        if name in labels:
            cx, cy, bw, bh = labels[name][0]
            s = score_frame(cands, cx * x_scale, cy, max(bw * x_scale, bh))
            pos_scores.append(s)
            per_file.append({"file": name, "found": s.found, "fp": s.false_positives,
                             "pad_w_px": bw * x_scale, "pad_h_px": bh})
        else:
            neg_fp.append(len(cands))
            per_file.append({"file": name, "found": None, "fp": len(cands)})
    fps = [s.false_positives for s in pos_scores] + neg_fp
    return {
        "polarity": polarity, "x_scale": x_scale,
        "positives": len(pos_scores), "negatives": len(neg_fp),
        "recall": sum(s.found for s in pos_scores) / max(1, len(pos_scores)),
        "false_positives_per_image": sum(fps) / max(1, len(fps)),
        "median_centre_error_px": summarise(pos_scores).median_centre_error_px,
        "per_file": per_file,
    }


def bench_detector(args: argparse.Namespace) -> dict[str, object]:
    """Median frames/s of gated (eq. 1) and ungated search at the profile's camera, one core."""
    cv2.setNumThreads(1)
    profile = load_named_profile(args.profile)
    cam = PinholeCamera.from_config(profile.camera)
    det = CascadeDetector(cam, profile.pad.size_m, profile.detector)
    frames = render_frames(profile, 20, seed=7, heights_m=(1.5, 3.0))
    repeats = max(1, int(args.repeats))

    far_frames = render_frames(profile, 20, seed=8, heights_m=(8.0, 15.0))

    def run(height: bool, roi: bool, far: bool = False) -> tuple[float, float, float]:
        cpu, wall = [], []
        found = 0
        for i in range(repeats):
            f = (far_frames if far else frames)[i % len(frames)]
            c0, t0 = time.process_time(), time.perf_counter()
            d = det.detect(f.image, 0.0, i, f.height_m if height else None,
                           (f.u_px + 3.0, f.v_px - 2.0) if roi else None)
            cpu.append(time.process_time() - c0)
            wall.append(time.perf_counter() - t0)
            found += score_frame(d.candidates, f.u_px, f.v_px, f.size_px).found
        # frames/s of one core: CPU time of this process (the machine is shared, so wall-clock
        # time also counts other jobs' turns on the core); wall-clock figures beside them
        return (1.0 / max(statistics.median(cpu), 1e-6), 1.0 / statistics.median(wall),
                found / repeats)

    gated_fps, gated_wall, gated_recall = run(True, False)
    roi_fps, roi_wall, roi_recall = run(True, True)
    ungated_fps, ungated_wall, ungated_recall = run(False, False)
    far_fps, _, far_recall = run(True, False, far=True)
    far_roi_fps, _, far_roi_recall = run(True, True, far=True)
    return {
        "frame": f"{cam.width_px}x{cam.height_px}",
        "profile": profile.name,
        "heights_m": "1.5-3.0",
        "repeats": repeats,
        "threads": cv2.getNumThreads(),
        "clock": "process CPU time (median per frame); *_wall_fps: wall-clock",
        "gated_fps": round(gated_fps, 1),
        "gated_roi_fps": round(roi_fps, 1),
        "ungated_fps": round(ungated_fps, 1),
        "gated_over_ungated": round(gated_fps / ungated_fps, 2),
        "gated_roi_over_ungated": round(roi_fps / ungated_fps, 2),
        "gated_wall_fps": round(gated_wall, 1),
        "gated_roi_wall_fps": round(roi_wall, 1),
        "ungated_wall_fps": round(ungated_wall, 1),
        "gated_far_8_15m_fps": round(far_fps, 1),
        "gated_roi_far_8_15m_fps": round(far_roi_fps, 1),
        "gated_recall": gated_recall,
        "gated_roi_recall": roi_recall,
        "ungated_recall": ungated_recall,
        "gated_far_recall": far_recall,
        "gated_roi_far_recall": far_roi_recall,
    }


def bench_verifier(repeats: int = 7) -> dict[str, object]:
    """CPU µs per call of the shipped verifier's :meth:`~companion.vision.verify.Verifier.scores`,
    numpy reference and compiled kernel in the same run, for N windows (median of ``repeats``),
    and of :func:`~companion.vision.verify.candidate_patches` for one window of several sides."""
    from companion.vision.detect import SHIPPED_CASCADE
    from companion.vision.verify import VERIFIER_FILE, candidate_patches, read_verifier

    cv2.setNumThreads(1)
    ver = read_verifier(SHIPPED_CASCADE.parent / VERIFIER_FILE)
    rng = np.random.default_rng(0)

    def us(call: object, calls: int) -> float:
        assert callable(call)
        runs = []
        for _ in range(repeats):
            t = time.process_time()
            for _ in range(calls):
                call()
            runs.append((time.process_time() - t) / calls * 1e6)
        return round(statistics.median(runs), 2)

    out: dict[str, object] = {"kernel": ver.kernel is not None}
    for n in (1, 3, 20, 1000):
        p = rng.integers(0, 256, (n, 24, 24)).astype(np.uint8)
        calls = max(3, 2000 // n)
        ref = us(lambda p=p: ver.scores(p, compiled=False), calls)
        fast = us(lambda p=p: ver.scores(p), calls)
        out[f"scores_us_n{n}"] = {"reference": ref, "compiled": fast,
                                  "speedup": round(ref / fast, 1)}
    frame = rng.integers(0, 256, (480, 640)).astype(np.uint8)
    for side in (24, 76, 150, 250):  # the window at about 6, 2, 1 and 0.6 m (paper camera)
        c = [Candidate(320.0, 240.0, side * 0.9, side * 0.9, 3.0)]
        out[f"candidate_patches_us_side{side}"] = us(lambda c=c: candidate_patches(frame, c, 24),
                                                     1000)
    return out


def verifier_decisions(profile: Profile, seed: int, count: int,
                       heights_m: tuple[float, float]) -> dict[str, object]:
    """Every candidate of the unverified detector on rendered frames (the validation frames of
    ``tools/detector_validation.py``), scored by both shipped verifiers with the compiled kernel
    and the numpy reference: the largest score difference, the reference score closest to
    threshold + the profile's margin, and how many keep/reject decisions differ."""
    from companion.vision.verify import candidate_patches

    cam = PinholeCamera.from_config(profile.camera)
    cfg = profile.detector.model_copy(update={"verify": False})
    det = CascadeDetector(cam, profile.pad.size_m, cfg)
    shipped = CascadeDetector(cam, profile.pad.size_m, cfg.model_copy(update={"verify": True}))
    checks = [("main", shipped.main.verifier, cfg.verify_margin)]
    if shipped.far is not None:
        checks.append(("far", shipped.far.verifier, cfg.far_verify_margin))
    n_cands = 0
    stats = {name: [0.0, math.inf, 0] for name, _, _ in checks}
    for i, f in enumerate(render_frames(profile, count, seed, heights_m=heights_m)):
        cands = det.detect(f.image, 0.0, i, f.height_m).candidates
        if not cands:
            continue
        patches = candidate_patches(f.image, cands, 24)
        n_cands += len(cands)
        for name, ver, margin in checks:
            if ver is None:
                continue
            fast, ref = ver.scores(patches), ver.scores(patches, compiled=False)
            cut = ver.threshold + margin
            st = stats[name]
            st[0] = max(st[0], float(np.max(np.abs(fast - ref))))
            st[1] = min(st[1], float(np.min(np.abs(ref - cut))))
            st[2] += int(np.sum((fast >= cut) != (ref >= cut)))
    out: dict[str, object] = {"seed": seed, "frames": count, "candidates": n_cands}
    for name, (diff, closest, flips) in stats.items():
        out[name] = {"max_abs_score_diff": diff, "closest_to_decision": closest,
                     "decisions_differ": flips}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m companion.vision.bench")
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("rendered")
    r.add_argument("--profile", default="paper")
    r.add_argument("--frames", type=int, default=2000)
    r.add_argument("--seed", type=int, default=2026)
    r.add_argument("--cascade", default=None)
    r.add_argument("--ungated", action="store_true")
    q = sub.add_parser("real")
    q.add_argument("--profile", default="paper")
    q.add_argument("--cascade", default=None)
    q.add_argument("--polarity", default="inverted")
    q.add_argument("--x-scale", type=float, default=1.0)
    q.add_argument("--per-file", action="store_true")
    w = sub.add_parser("verifier", help="verifier µs per call, numpy reference and compiled")
    w.add_argument("--repeats", type=int, default=7)
    w.add_argument("--decisions", action="store_true",
                   help="instead: compiled vs reference decisions on the validation frames")
    w.add_argument("--profile", default="paper")
    args = ap.parse_args(argv)
    cv2.setNumThreads(1)
    if args.what == "verifier" and args.decisions:
        prof = load_named_profile(args.profile)
        for seed, heights in ((99, (0.5, 15.0)), (98, (8.0, 15.0))):  # never 2026 (test set)
            print(json.dumps(verifier_decisions(prof, seed, 600, heights)), flush=True)
        return 0
    if args.what == "verifier":
        print(json.dumps(bench_verifier(args.repeats), indent=2))
        return 0
    profile = load_named_profile(args.profile)
    if args.what == "rendered":
        out = evaluate_rendered(profile, args.frames, args.seed, args.cascade, not args.ungated)
    else:
        out = evaluate_real(profile, args.cascade, args.polarity, x_scale=args.x_scale)
        if not args.per_file:
            out.pop("per_file")
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
