"""Pad detection: a size-gated Haar cascade search (eq. 1), and ``companion detect``.

The paper limits the cascade's search to the pad size expected at the current height: eq. (1)
as corrected, a = f_x·A/h and b = f_y·A/h pixels, searched from (a−k, b−k) to (a+k, b+k). Here
k = ``size_margin_px`` + ``size_margin_fraction``·a, because a tilted camera or a height error
changes the apparent size in proportion. Optionally only a region around the tracker's
predicted pad position is searched; with no height, the whole frame at every scale.

Up to ``max_candidates`` (20, as in the paper) candidates per frame are returned, false hits
included, best first; the tracker chooses. A candidate's score is OpenCV's neighbour count (how
many overlapping windows at nearby positions and scales accepted it).

The cascade window holds the pad's circle at :data:`PAD_FILL` of its side, so a window of side
s reports a pad of s·PAD_FILL pixels. The frame (or region) is resampled so that the gate's
smallest window is the cascade's own: enlarged (up to ``max_upscale``) for pads smaller than the
window, shrunk for larger ones (OpenCV then scans scale factors from 1 with 2 px steps). The
gate's pads under ``far_cascade_below_px`` are searched with the far-range (12 px) cascade, the
rest with the main one (``far_gate: split``; ``switch``: one cascade by eq. (1)'s size). Every
candidate is checked by its cascade's verifier (:mod:`companion.vision.verify`) when it has one.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Protocol

import cv2
import numpy as np
from numpy.typing import NDArray

from companion.geometry import PinholeCamera, expected_pad_size_px
from companion.messages import Candidate, Detections
from companion.profile import Detector as DetectorConfig
from companion.profile import Pad as PadConfig
from companion.vision.cascade.dataset import PAD_FILL
from companion.vision.cascade.model import read_cascade
from companion.vision.verify import VERIFIER_FILE, Verifier, candidate_patches, read_verifier

Gray = NDArray[np.uint8]

SHIPPED_CASCADE = Path(__file__).resolve().parent.parent / "data" / "cascade" / "cascade.xml"
SHIPPED_FAR_CASCADE = SHIPPED_CASCADE.parent / "far" / "cascade.xml"
# the shipped far-range cascade's verifier, trained on its own candidates (far_verify.py)
SHIPPED_FAR_VERIFIER = SHIPPED_FAR_CASCADE.parent / "verifier_rendered_s5.json"


def check_frame(frame: object, width_px: int, height_px: int) -> Gray:
    """The frame as a uint8 H×W array, or ValueError: nothing is converted or resized."""
    if not isinstance(frame, np.ndarray):
        raise ValueError(f"frame must be a numpy array, got {type(frame).__name__}")
    if frame.dtype != np.uint8:
        raise ValueError(f"frame must be uint8 grayscale, got dtype {frame.dtype}")
    if frame.shape != (height_px, width_px):
        raise ValueError(
            f"frame shape {frame.shape} does not match the camera: expected ({height_px}, {width_px})"
        )
    return frame


def load_cascade_classifier(path: str | Path) -> tuple[cv2.CascadeClassifier, int]:
    """OpenCV's classifier for a cascade XML and its window side; errors name the file."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"{p}: cascade file not found")
    if p.stat().st_size == 0:
        raise ValueError(f"{p}: cascade file is empty")
    cascade = read_cascade(p)  # clear messages for malformed files
    cc = cv2.CascadeClassifier(str(p))
    if cc.empty():
        raise ValueError(f"{p}: OpenCV cannot load this cascade")
    if cascade.window_w != cascade.window_h:
        raise ValueError(f"{p}: only square cascade windows are supported")
    return cc, cascade.window_w


def load_verifier(cfg: DetectorConfig, cascade_path: Path,
                  verifier_path: str | None) -> Verifier | None:
    """A cascade's candidate verifier: ``verifier_path``, else the one beside it if any."""
    if not cfg.verify:
        return None
    if verifier_path is not None:
        p = Path(verifier_path)
        if not p.is_file():
            raise ValueError(f"{p}: verifier file not found")
        return read_verifier(p)
    beside = cascade_path.parent / VERIFIER_FILE
    return read_verifier(beside) if beside.is_file() else None


@dataclass(frozen=True)
class SearchWindow:
    """What one search covers: a region of the frame and a range of window sides (pixels)."""

    x0: int
    y0: int
    x1: int
    y1: int
    min_window_px: float | None
    max_window_px: float | None


def search_window(
    camera: PinholeCamera,
    pad_size_m: float,
    cfg: DetectorConfig,
    height_m: float | None,
    predicted_px: tuple[float, float] | None = None,
) -> SearchWindow:
    """Eq. (1) gate: window sides for pads of (a−k, b−k)…(a+k, b+k), and the search region."""
    x0, y0, x1, y1 = 0, 0, camera.width_px, camera.height_px
    if height_m is None:
        return SearchWindow(x0, y0, x1, y1, None, None)
    if not (math.isfinite(height_m) and height_m > 0.0):
        raise ValueError(f"height above the pad must be positive and finite, got {height_m}")
    a, b = expected_pad_size_px(camera, pad_size_m, height_m)  # eq. (1), corrected
    below = (cfg.size_margin_fraction if cfg.size_margin_fraction_below is None
             else cfg.size_margin_fraction_below)  # far off-axis views look smaller (docs)
    lo = min(a - cfg.size_margin_px - below * a, b - cfg.size_margin_px - below * b)
    hi = max(a + cfg.size_margin_px + cfg.size_margin_fraction * a,
             b + cfg.size_margin_px + cfg.size_margin_fraction * b)
    if predicted_px is not None:
        u, v = predicted_px
        if not (math.isfinite(u) and math.isfinite(v)):
            raise ValueError(f"predicted pad position must be finite, got {predicted_px}")
        half = cfg.roi_size_factor * max(a, b) + cfg.roi_margin_px
        x0 = min(max(0, math.floor(u - half)), camera.width_px)
        y0 = min(max(0, math.floor(v - half)), camera.height_px)
        x1 = max(min(camera.width_px, math.ceil(u + half) + 1), x0)
        y1 = max(min(camera.height_px, math.ceil(v + half) + 1), y0)
    return SearchWindow(x0, y0, x1, y1, max(lo, 1.0) / PAD_FILL, hi / PAD_FILL)


def frame_search_window(
    frame: object,
    t_s: float,
    camera: PinholeCamera,
    pad_size_m: float,
    cfg: DetectorConfig,
    height_m: float | None,
    predicted_px: tuple[float, float] | None,
) -> SearchWindow:
    """What every detector does first: refuse a bad frame or time, then the eq. (1) gate."""
    if not math.isfinite(t_s):
        raise ValueError(f"frame time must be finite, got {t_s}")
    check_frame(frame, camera.width_px, camera.height_px)
    return search_window(camera, pad_size_m, cfg, height_m, predicted_px)


@dataclass(frozen=True)
class CascadeSearch:
    """One cascade, its window side and the verifier of its candidates (None: none)."""

    path: Path
    classifier: cv2.CascadeClassifier
    window_px: int
    max_upscale: float
    verifier: Verifier | None

    @classmethod
    def load(cls, path: Path, config: DetectorConfig, verifier_path: str | None,
             max_upscale: float) -> CascadeSearch:
        cc, window = load_cascade_classifier(path)
        return cls(path, cc, window, max_upscale, load_verifier(config, path, verifier_path))


class CascadeDetector:
    """Size-gated cascade search on frames of one camera. Pure: no clock, no state between frames.

    Two cascades: the main one (24 px window) and, for pads seen smaller than
    ``far_cascade_below_px`` at the gated height, the far-range one (12 px window), so that a
    pad of 6–20 px is searched at about its own size instead of enlarged 2–3×.
    """

    def __init__(
        self,
        camera: PinholeCamera,
        pad_size_m: float,
        config: DetectorConfig | None = None,
        cascade_path: str | Path | None = None,
    ) -> None:
        if not (math.isfinite(pad_size_m) and pad_size_m > 0.0):
            raise ValueError(f"pad size must be positive and finite, got {pad_size_m}")
        self.camera = camera
        self.pad_size_m = pad_size_m
        self.config = config if config is not None else DetectorConfig()
        path = cascade_path or self.config.cascade_path or SHIPPED_CASCADE
        self.cascade_path = Path(path)
        self.main = CascadeSearch.load(self.cascade_path, self.config, self.config.verifier_path,
                                       self.config.max_upscale)
        self.window_px = self.main.window_px
        # the far-range cascade: the configured one, else the shipped one with the shipped main
        far_path = self.config.far_cascade_path
        if far_path is None and self.cascade_path.resolve() == SHIPPED_CASCADE and \
                SHIPPED_FAR_CASCADE.is_file():
            far_path = str(SHIPPED_FAR_CASCADE)
        far_verifier = self.config.far_verifier_path
        if far_verifier is None and far_path is not None and SHIPPED_FAR_VERIFIER.is_file() \
                and Path(far_path).resolve() == SHIPPED_FAR_CASCADE:
            far_verifier = str(SHIPPED_FAR_VERIFIER)
        self.far = (CascadeSearch.load(Path(far_path), self.config, far_verifier,
                                       self.config.far_max_upscale)
                    if far_path is not None and self.config.far_cascade_below_px > 0.0 else None)

    # --- detection -----------------------------------------------------------------------

    def detect(
        self,
        frame: Gray,
        t_s: float,
        frame_id: int = 0,
        height_m: float | None = None,
        predicted_px: tuple[float, float] | None = None,
    ) -> Detections:
        """Candidates in one frame, best first, stamped with the frame's capture time ``t_s``."""
        sw = frame_search_window(frame, t_s, self.camera, self.pad_size_m, self.config,
                                 height_m, predicted_px)
        cands: list[Candidate] = []
        for search, gate, scale in self._planned(sw, height_m):
            cands += self._verified(search, frame, self._search(search, frame, gate, scale))
        cands.sort(key=lambda c: (-c.score, c.v_px, c.u_px))
        return Detections(t_s=t_s, frame_id=frame_id,
                          candidates=tuple(cands[: self.config.max_candidates]))

    def can_find(self, height_m: float | None = None,
                 predicted_px: tuple[float, float] | None = None) -> bool:
        """Whether a frame with these gates can give a candidate at all: False when every
        search's region is smaller than its smallest window (a pad this close is larger than
        the image or the region), so the frame need not be read, or rendered."""
        sw = search_window(self.camera, self.pad_size_m, self.config, height_m, predicted_px)
        return bool(self._planned(sw, height_m))

    def _planned(self, sw: SearchWindow, height_m: float | None
                 ) -> list[tuple[CascadeSearch, SearchWindow, float]]:
        """The searches a gate makes, each with its resampling of the region (:meth:`_scale`);
        those whose region cannot hold one window are left out."""
        if sw.max_window_px is not None and sw.max_window_px < 2:
            return []
        out = []
        for search, gate in self._searches(sw, height_m):
            scale = self._scale(search, gate)
            if scale is not None:
                out.append((search, gate, scale))
        return out

    def _scale(self, search: CascadeSearch, sw: SearchWindow) -> float | None:
        """How the region is resampled for the cascade: so that the gate's smallest window is
        the cascade's own. A pad below the window is enlarged (up to max_upscale); a larger
        one is shrunk, so that OpenCV scans only scale factors 1 … hi/lo of a smaller image
        (2 px steps; above a factor of 2 it would step 1 px of its pyramid, 4× the windows, for
        the same pad sizes). None when the region is smaller than one window."""
        window = search.window_px
        scale = 1.0
        if sw.min_window_px is not None:
            scale = window / sw.min_window_px
            if scale > 1.0:
                scale = min(search.max_upscale, scale)
            elif scale > 1.0 / self.config.shrink_min_factor:
                scale = 1.0
        h, w = sw.y1 - sw.y0, sw.x1 - sw.x0  # the region lies inside the (checked) frame
        if h <= 0 or w <= 0 or min(h, w) * scale < window:
            return None
        return scale

    def _searches(self, sw: SearchWindow,
                  height_m: float | None) -> list[tuple[CascadeSearch, SearchWindow]]:
        """Which cascade searches which part of the gate. ``far_gate: switch``: the far-range
        cascade alone when eq. (1)'s pad is below ``far_cascade_below_px``; ``split``: it takes
        the gate's pads below that size and the main cascade the rest (docs/detector.md)."""
        if self.far is None or height_m is None or sw.min_window_px is None \
                or sw.max_window_px is None:
            return [(self.main, sw)]
        below_px = self.config.far_cascade_below_px
        if self.config.far_gate == "switch":
            a, b = expected_pad_size_px(self.camera, self.pad_size_m, height_m)  # eq. (1)
            return [(self.far, sw)] if max(a, b) < below_px else [(self.main, sw)]
        split = below_px / PAD_FILL  # window side of the largest pad left to the far cascade
        if sw.min_window_px >= split:
            return [(self.main, sw)]
        out = [(self.far, replace(sw, max_window_px=min(sw.max_window_px, split)))]
        if sw.max_window_px > split:
            out.append((self.main, replace(sw, min_window_px=split)))
        return out

    def _verified(self, search: CascadeSearch, frame: Gray,
                  found: list[tuple[Candidate, bool]]) -> list[Candidate]:
        """The candidates its verifier keeps (all if it has none): a second look at the few
        survivors (companion/vision/verify.py), in the polarity the cascade saw them."""
        cands = [c for c, _ in found]
        ver = search.verifier
        if ver is None or not cands:
            return cands
        patches = candidate_patches(frame, cands, ver.spec.patch_px)
        inverted = np.array([inv for _, inv in found])
        if inverted.any():
            patches[inverted] = 255 - patches[inverted]
        margin = (self.config.far_verify_margin if search is self.far
                  else self.config.verify_margin)
        keep = ver.scores(patches) >= ver.threshold + margin
        return [c for c, k in zip(cands, keep, strict=True) if k]

    def _search(self, search: CascadeSearch, frame: Gray, sw: SearchWindow,
                scale: float) -> list[tuple[Candidate, bool]]:
        """OpenCV's multi-scale search of the gate's region and window sizes, the region
        resampled by ``scale`` (:meth:`_scale`), in frame pixels; each candidate with whether
        it was found in the inverted image."""
        roi = frame[sw.y0 : sw.y1, sw.x0 : sw.x1]
        window = search.window_px
        if scale != 1.0:
            # shrinking: INTER_LINEAR, as OpenCV builds its own pyramid (INTER_AREA is
            # 3-5x slower at non-integer factors: 0.4-0.6 ms of a 640x480 frame)
            interp = (cv2.INTER_AREA if scale < 1.0 and self.config.shrink_interpolation == "area"
                      else cv2.INTER_LINEAR)
            roi = np.asarray(cv2.resize(roi, None, fx=scale, fy=scale, interpolation=interp),
                             dtype=np.uint8)
        images: list[tuple[Gray, bool]] = []  # (image, inverted)
        if self.config.polarity in ("as_trained", "both"):
            images.append((roi, False))
        if self.config.polarity in ("inverted", "both"):
            images.append((np.asarray(cv2.bitwise_not(roi), dtype=np.uint8), True))
        # an enlarged frame is sampled more densely: a true pad collects more raw windows
        min_neighbors = round(self.config.min_neighbors
                              * max(1.0, scale) ** self.config.neighbors_upscale_power)
        cands: list[tuple[Candidate, bool]] = []
        for img, inverted in images:
            kw: dict[str, tuple[int, int]] = {}
            if sw.min_window_px is not None and sw.max_window_px is not None:
                lo = max(window, math.floor(sw.min_window_px * scale))
                hi = max(lo, math.ceil(sw.max_window_px * scale))
                kw = {"minSize": (lo, lo), "maxSize": (hi, hi)}
            factor = self.config.gated_scale_factor if kw else self.config.scale_factor
            rects, neighbours = search.classifier.detectMultiScale2(  # type: ignore[call-overload]
                img, scaleFactor=factor, minNeighbors=min_neighbors, **kw
            )
            # as Python numbers: NumPy scalars make the arithmetic below 3x slower (same doubles)
            for (x, y, w, h), n in zip(np.asarray(rects).reshape(-1, 4).tolist(),
                                       np.ravel(neighbours).tolist(), strict=True):
                # (0, 0) is the centre of the top-left pixel: a w-wide box from x spans x … x+w−1
                u = sw.x0 + (x + (w - 1) / 2.0 + 0.5) / scale - 0.5
                v = sw.y0 + (y + (h - 1) / 2.0 + 0.5) / scale - 0.5
                cands.append((Candidate(u_px=float(u), v_px=float(v),
                                        width_px=float(w * PAD_FILL / scale),
                                        height_px=float(h * PAD_FILL / scale),
                                        score=float(n)), inverted))
        return cands


class PadDetector(Protocol):
    """What the tracker needs of a detector (cascade or fiducial)."""

    def detect(
        self,
        frame: Gray,
        t_s: float,
        frame_id: int = 0,
        height_m: float | None = None,
        predicted_px: tuple[float, float] | None = None,
    ) -> Detections: ...


def make_detector(
    camera: PinholeCamera, pad: PadConfig, config: DetectorConfig,
    cascade_path: str | Path | None = None,
) -> PadDetector:
    """The detector a pad asks for: fiducial for ArUco/AprilTag pads, else the Haar cascade."""
    if pad.pattern in ("aruco", "apriltag"):
        from companion.vision.fiducial import FiducialDetector

        return FiducialDetector(camera, pad.size_m, pad.fiducial_dictionary, pad.fiducial_id,
                                config)
    return CascadeDetector(camera, pad.size_m, config, cascade_path)


# --- the command ---------------------------------------------------------------------------


def _camera_for_image(profile_camera: PinholeCamera, width_px: int, height_px: int) -> PinholeCamera:
    """A full search needs no intrinsics: the profile's camera, resized to the image."""
    return PinholeCamera(width_px=width_px, height_px=height_px, fx=profile_camera.fx,
                         fy=profile_camera.fy, cx=(width_px - 1) / 2.0, cy=(height_px - 1) / 2.0)


def detect_command(args: argparse.Namespace) -> int:
    """``companion detect IMAGE... [--height-m H] [--profile P] [--cascade XML] [--json]``.

    With ``--height-m`` the images must have the profile camera's size (the gate needs its
    intrinsics); without it any size is searched in full.
    """
    from companion.profile import load_named_profile

    profile = load_named_profile(args.profile)
    camera = PinholeCamera.from_config(profile.camera)
    status = 0
    detectors: dict[tuple[int, int], PadDetector] = {}
    for i, path in enumerate(args.images):
        image = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        if image is None:
            print(f"companion detect: {path}: cannot read the image", file=sys.stderr)
            status = 1
            continue
        frame = np.asarray(image, dtype=np.uint8)
        h, w = frame.shape
        if args.height_m is not None and (w, h) != (camera.width_px, camera.height_px):
            print(f"companion detect: {path}: image is {w}x{h} but the profile camera is "
                  f"{camera.width_px}x{camera.height_px}: --height-m needs the camera's "
                  "intrinsics", file=sys.stderr)
            status = 1
            continue
        if (w, h) not in detectors:
            cam = camera if (w, h) == (camera.width_px, camera.height_px) else \
                _camera_for_image(camera, w, h)
            try:
                detectors[(w, h)] = make_detector(cam, profile.pad, profile.detector, args.cascade)
            except ValueError as e:  # the cascade file: no image can be searched
                print(f"companion detect: {e}", file=sys.stderr)
                return 1
        try:
            result = detectors[(w, h)].detect(frame, 0.0, i, args.height_m)
        except ValueError as e:
            print(f"companion detect: {path}: {e}", file=sys.stderr)
            status = 1
            continue
        cands = [
            {"u": round(c.u_px, 2), "v": round(c.v_px, 2), "width": round(c.width_px, 2),
             "height": round(c.height_px, 2), "score": c.score}
            | ({"heading_rad": round(c.heading_rad, 4)} if c.heading_rad is not None else {})
            for c in result.candidates
        ]
        if args.json:
            print(json.dumps({"file": path, "candidates": cands}))
        else:
            print(f"{path}: {len(cands)} candidate(s)")
            for c in cands:
                print("  " + "  ".join(f"{k} {v}" for k, v in c.items()))
    return status
