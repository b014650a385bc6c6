"""Choose detector settings on VALIDATION frames (never the seed-2026 test frames).

    python3 tools/detector_validation.py frames --seed 98 --count 600 --heights 8 15 --out v98.npz
    python3 tools/detector_validation.py frames --seed 96 --count 1500 --per-scene 10 --out v96.npz
    python3 tools/detector_validation.py record v98.npz run.pkl '{"far_gate": "split"}'
    python3 tools/detector_validation.py margins run.pkl --far 0,0.5,1

``record`` runs ``CascadeDetector`` with the given ``detector:`` settings but without
verification, and stores every candidate's verifier margin (score − threshold, by the verifier of
the search that found it: the main or the far-range one); ``margins`` then applies verifier margins afterwards, so a sweep
over margins needs one detection run. Recall / false positives per frame, as the bench scores
them (``companion.vision.bench.score_frame``).
"""

from __future__ import annotations

import argparse
import json
import math
import pickle
import time

import cv2
import numpy as np

from companion.geometry import PinholeCamera
from companion.profile import load_named_profile
from companion.vision.bench import render_frames
from companion.vision.detect import CascadeDetector, search_window
from companion.vision.verify import candidate_patches, read_verifier


def frames(args: argparse.Namespace) -> None:
    p = load_named_profile(args.profile)
    fr = render_frames(p, args.count, args.seed, heights_m=(args.heights[0], args.heights[1]),
                       per_scene=args.per_scene)
    np.savez_compressed(args.out, img=np.stack([f.image for f in fr]), meta=np.array(
        [[f.height_m, f.u_px, f.v_px, f.size_px, f.tilt_deg] for f in fr]))


def record(args: argparse.Namespace) -> None:
    z = np.load(args.frames)
    p = load_named_profile(args.profile)
    cam = PinholeCamera.from_config(p.camera)
    cfg = p.detector.model_copy(update={**json.loads(args.settings), "verify": False})
    det = CascadeDetector(cam, p.pad.size_m, cfg)
    shipped = CascadeDetector(cam, p.pad.size_m, cfg.model_copy(update={"verify": True}))
    main_v = read_verifier(args.main_verifier) if args.main_verifier else shipped.main.verifier
    far_v = read_verifier(args.far_verifier) if args.far_verifier else (
        shipped.far.verifier if shipped.far is not None else None)
    rows = []
    for im, m in zip(z["img"], z["meta"], strict=True):
        h, u, v, s, _ = (float(x) for x in m)
        t0 = time.process_time()
        # each search on its own, so every candidate is known to be the far or the main
        # cascade's (by size it is not: at far_max_upscale 3 the far search reports pads up to
        # 14.3 px, the main one from 14.0 px); as detect() does, less its sort and its cut
        sw = search_window(cam, p.pad.size_m, cfg, h)
        found = [(x, search is det.far) for search, gate, scale in det._planned(sw, h)
                 for x, _ in det._search(search, im, gate, scale)]
        dt = time.process_time() - t0
        c = [x for x, _ in found]
        far = np.array([f for _, f in found], bool)
        margin = np.zeros(len(c))
        if len(c):  # each verifier reads the windows at its own patch size
            if main_v is not None:
                patches = candidate_patches(im, c, main_v.spec.patch_px)
                margin = np.where(~far, main_v.scores(patches) - main_v.threshold, margin)
            if far_v is not None and det.far is not None:
                patches = candidate_patches(im, c, far_v.spec.patch_px)
                margin = np.where(far, far_v.scores(patches) - far_v.threshold, margin)
        ok = np.array([math.hypot(x.u_px - u, x.v_px - v) <= 0.25 * s
                       and 0.5 <= max(x.width_px, x.height_px) / s <= 2.0 for x in c], bool)
        rows.append({"h": h, "ok": ok, "far": far, "margin": margin, "cpu_s": dt})
    with open(args.out, "wb") as fh:
        pickle.dump({"settings": args.settings, "rows": rows}, fh)


def margins(args: argparse.Namespace) -> None:
    with open(args.run, "rb") as fh:
        run = pickle.load(fh)
    rows = run["rows"]
    print(run["settings"], f"median CPU {1e3 * np.median([r['cpu_s'] for r in rows]):.1f} ms/frame")
    for mm in (float(x) for x in args.main.split(",")):
        for mf in (float(x) for x in args.far.split(",")):
            hit = np.zeros(len(rows), bool)
            fp = np.zeros(len(rows), int)
            for i, r in enumerate(rows):
                keep = r["margin"] >= np.where(r["far"], mf, mm)
                hit[i] = bool(np.any(keep & r["ok"]))
                fp[i] = int(np.sum(keep & ~r["ok"]))
            line = (f"  main margin {mm:+.2f}, far margin {mf:+.2f}: recall "
                    f"{100 * hit.mean():.1f} %, {fp.mean():.3f} false positives/frame")
            if args.scene_frames:  # how much the scenes' draw moves the false positives
                k = args.scene_frames
                per_scene = np.add.reduceat(fp, np.arange(0, len(fp), k))
                sizes = np.diff(np.r_[np.arange(0, len(fp), k), len(fp)])
                rng = np.random.default_rng(0)
                pick = rng.integers(0, len(per_scene), (2000, len(per_scene)))
                boot = per_scene[pick].sum(axis=1) / sizes[pick].sum(axis=1)
                line += (f" (worst scene {per_scene.max()} of {fp.sum()}; scene bootstrap "
                         f"p95 {np.percentile(boot, 95):.3f}, p99 {np.percentile(boot, 99):.3f})")
            print(line)


def main() -> None:
    cv2.setNumThreads(1)
    ap = argparse.ArgumentParser(prog="tools/detector_validation.py")
    ap.add_argument("--profile", default="paper")
    sub = ap.add_subparsers(dest="what", required=True)
    f = sub.add_parser("frames")
    f.add_argument("--seed", type=int, required=True)
    f.add_argument("--count", type=int, default=600)
    f.add_argument("--heights", type=float, nargs=2, default=(0.5, 15.0))
    f.add_argument("--per-scene", type=int, default=50, help="frames per rendered scene")
    f.add_argument("--out", required=True)
    r = sub.add_parser("record")
    r.add_argument("frames")
    r.add_argument("out")
    r.add_argument("settings", nargs="?", default="{}")
    r.add_argument("--main-verifier", default=None)
    r.add_argument("--far-verifier", default=None)
    m = sub.add_parser("margins")
    m.add_argument("run")
    m.add_argument("--main", default="0")
    m.add_argument("--far", default="0,0.5,1,2")
    m.add_argument("--scene-frames", type=int, default=0,
                   help="frames per scene of the run's frames: add the worst scene's false "
                   "positives and a bootstrap over scenes")
    args = ap.parse_args()
    if args.what == "frames" and args.seed in (2026, 2027):
        raise SystemExit(f"seed {args.seed} is a held-out test set: choose settings on other seeds")
    {"frames": frames, "record": record, "margins": margins}[args.what](args)


if __name__ == "__main__":
    main()
