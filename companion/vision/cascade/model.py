"""A boosted cascade of Haar stumps: evaluation (OpenCV's rules) and OpenCV's cascade XML.

The XML is what ``opencv_traincascade`` writes (stageType BOOST, featureType HAAR); OpenCV 4.x
``cv2.CascadeClassifier`` loads it. At load time OpenCV subtracts 1e-5 from every stage threshold
(``THRESHOLD_EPS`` in ``cascadedetect.cpp``); :meth:`Cascade.stage_sums` applies the same rule.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from companion.vision.cascade.haar import (
    FloatArray,
    HaarFeature,
    feature_values,
    windows_evaluable,
)

OPENCV_THRESHOLD_EPS = 1e-5


@dataclass(frozen=True)
class Stump:
    """One weak classifier: ``left`` when feature value < threshold, else ``right``."""

    feature: int
    threshold: float
    left: float
    right: float


@dataclass(frozen=True)
class Stage:
    stumps: tuple[Stump, ...]
    threshold: float


@dataclass(frozen=True)
class TrainParams:
    """What the XML's stageParams record (informational for OpenCV)."""

    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    max_weak_count: int = 100


@dataclass(frozen=True)
class Cascade:
    window_w: int
    window_h: int
    features: tuple[HaarFeature, ...]
    stages: tuple[Stage, ...]
    params: TrainParams = TrainParams()

    def stage_sums(self, patches: NDArray[np.uint8]) -> FloatArray:
        """Sum of leaf values of every stage for every patch, (N, S) (all stages, no early exit)."""
        vals = feature_values(patches, list(self.features))
        sums = np.zeros((vals.shape[0], len(self.stages)))
        for s, stage in enumerate(self.stages):
            for st in stage.stumps:
                v = vals[:, st.feature]
                sums[:, s] += np.where(v < np.float32(st.threshold), st.left, st.right)
        return sums

    def passes(self, patches: NDArray[np.uint8]) -> NDArray[np.bool_]:
        """Whether each 8-bit window (N, H, W) passes every stage, as cv2 decides."""
        ok = windows_evaluable(patches)
        if not self.stages:
            return ok
        thr = np.array([np.float32(s.threshold) - OPENCV_THRESHOLD_EPS for s in self.stages])
        return ok & np.all(self.stage_sums(patches) >= thr[None, :], axis=1)

    def with_stage(self, stage: Stage, features: tuple[HaarFeature, ...]) -> Cascade:
        return Cascade(self.window_w, self.window_h, features, (*self.stages, stage), self.params)

    # --- OpenCV cascade XML -------------------------------------------------------------

    def to_xml(self) -> str:
        p = self.params
        lines = [
            '<?xml version="1.0"?>',
            "<opencv_storage>",
            '<cascade type_id="opencv-cascade-classifier">',
            "  <stageType>BOOST</stageType>",
            "  <featureType>HAAR</featureType>",
            f"  <height>{self.window_h}</height>",
            f"  <width>{self.window_w}</width>",
            "  <stageParams>",
            "    <boostType>GAB</boostType>",
            f"    <minHitRate>{p.min_hit_rate:.9g}</minHitRate>",
            f"    <maxFalseAlarm>{p.max_false_alarm:.9g}</maxFalseAlarm>",
            "    <weightTrimRate>1.</weightTrimRate>",
            "    <maxDepth>1</maxDepth>",
            f"    <maxWeakCount>{p.max_weak_count}</maxWeakCount></stageParams>",
            "  <featureParams>",
            "    <maxCatCount>0</maxCatCount>",
            "    <featSize>1</featSize>",
            "    <mode>CORE</mode></featureParams>",
            f"  <stageNum>{len(self.stages)}</stageNum>",
            "  <stages>",
        ]
        for i, stage in enumerate(self.stages):
            lines += [
                f"    <!-- stage {i} -->",
                "    <_>",
                f"      <maxWeakCount>{len(stage.stumps)}</maxWeakCount>",
                f"      <stageThreshold>{float(np.float32(stage.threshold))!r}</stageThreshold>",
                "      <weakClassifiers>",
            ]
            for st in stage.stumps:
                lines += [
                    "        <_>",
                    f"          <internalNodes>0 -1 {st.feature} "
                    f"{float(np.float32(st.threshold))!r}</internalNodes>",
                    f"          <leafValues>{float(np.float32(st.left))!r} "
                    f"{float(np.float32(st.right))!r}</leafValues></_>",
                ]
            lines += ["      </weakClassifiers></_>"]
        lines += ["  </stages>", "  <features>"]
        for f in self.features:
            lines.append("    <_>")
            lines.append("      <rects>")
            for x, y, w, h, wt in f.rects:
                lines.append(f"        <_>{x} {y} {w} {h} {wt:.1f}</_>")
            lines.append("      </rects></_>")
        lines += ["  </features>", "</cascade>", "</opencv_storage>", ""]
        return "\n".join(lines)

    def write(self, path: str | Path) -> None:
        Path(path).write_text(self.to_xml(), encoding="utf-8")


def read_cascade(path: str | Path) -> Cascade:
    """Read a HAAR/BOOST stump cascade XML (ours or opencv_traincascade's). Errors name the file."""
    p = Path(path)
    try:
        root = ET.parse(p).getroot()
    except (OSError, ET.ParseError) as e:
        raise ValueError(f"{p}: not a readable cascade XML file: {e}") from e
    c = root.find("cascade")
    try:
        if c is None:
            raise ValueError("no <cascade> element")
        if (c.findtext("stageType") or "").strip() != "BOOST" or (
            c.findtext("featureType") or ""
        ).strip() != "HAAR":
            raise ValueError("only stageType BOOST with featureType HAAR is supported")
        w = int((c.findtext("width") or "").strip())
        h = int((c.findtext("height") or "").strip())
        features = []
        for f in c.findall("features/_"):
            rects = []
            for r in f.findall("rects/_"):
                x, y, rw, rh, wt = (r.text or "").split()
                rects.append((int(x), int(y), int(rw), int(rh), float(wt.rstrip("."))))
            features.append(HaarFeature(tuple(rects)))
        stages = []
        for s in c.findall("stages/_"):
            stumps = []
            for wc in s.findall("weakClassifiers/_"):
                nodes = (wc.findtext("internalNodes") or "").split()
                leaves = (wc.findtext("leafValues") or "").split()
                if len(nodes) != 4 or len(leaves) != 2:
                    raise ValueError("only stumps (one internal node, two leaves) are supported")
                stumps.append(Stump(int(nodes[2]), float(nodes[3]), float(leaves[0]), float(leaves[1])))
            stages.append(Stage(tuple(stumps), float((s.findtext("stageThreshold") or "").strip())))
    except ValueError as e:
        raise ValueError(f"{p}: malformed cascade: {e}") from e
    if not stages:
        raise ValueError(f"{p}: malformed cascade: no stages")
    n = len(features)
    if any(not 0 <= st.feature < n for s in stages for st in s.stumps):
        raise ValueError(f"{p}: malformed cascade: a feature index is out of range")
    return Cascade(w, h, tuple(features), tuple(stages))
