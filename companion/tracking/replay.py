"""Offline replay: ``companion track --detections FILE.jsonl [--profile P] [--json]``.

The input is JSON lines, one input per line, in the order the companion received them:

    {"type": "pose", "t_s": 1.23, "pos_ned_m": [n, e, d], "q_world_body": [w, x, y, z],
     "vel_ned_mps": [..], "omega_body_radps": [..]}            (velocity, rates optional)
    {"type": "detections", "t_s": 1.20, "frame_id": 60, "received_t_s": 1.25,
     "candidates": [{"u_px": 320.1, "v_px": 241.7, "width_px": 40, "height_px": 40,
                     "score": 0.9}]}

``t_s`` of a detections line is the frame's capture time; ``received_t_s`` (default: capture
time + the profile's camera latency) is when the tracker steps. Each detections line gives one
JSON line on stdout with the primary estimate at ``received_t_s`` (or null). A summary goes to
stderr, or as a last ``{"summary": ...}`` line on stdout with ``--json``.

``python -m companion.tracking.replay --write-example FILE`` writes a synthetic input file.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import IO, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

from companion.messages import Candidate, Detections, VehicleState
from companion.profile import ProfileError, format_validation_error, load_named_profile
from companion.tracking.bank import BankOutput, EKFBank, TargetEstimate
from companion.tracking.synth import Event

EXIT_OK, EXIT_FAILED, EXIT_CONFIG = 0, 1, 78


class _In(BaseModel):
    # non-finite numbers are let through on purpose: the bank rejects and counts them
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=True)


class PoseLine(_In):
    type: Literal["pose"]
    t_s: float
    pos_ned_m: tuple[float, float, float]
    q_world_body: tuple[float, float, float, float]
    vel_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)
    omega_body_radps: tuple[float, float, float] = (0.0, 0.0, 0.0)


class CandidateIn(_In):
    u_px: float
    v_px: float
    width_px: float = 0.0
    height_px: float = 0.0
    score: float = 1.0


class DetectionsLine(_In):
    type: Literal["detections"]
    t_s: float
    frame_id: int = 0
    received_t_s: float | None = None
    candidates: list[CandidateIn] = Field(default_factory=list)


_LINE: TypeAdapter[PoseLine | DetectionsLine] = TypeAdapter(PoseLine | DetectionsLine)


class ReplayError(ValueError):
    """A line of the input that cannot be read; the message names the file and line."""


def read_events(path: Path, default_latency_s: float) -> Iterator[Event]:
    """Parse the input file into events (raises :class:`ReplayError` naming file and line)."""
    try:
        fh = path.open(encoding="utf-8")
    except OSError as e:
        raise ReplayError(f"{path}: cannot read: {e.strerror or e}") from e
    with fh:
        for no, text in enumerate(fh, start=1):
            if not text.strip():
                continue
            try:
                line = _LINE.validate_json(text)
            except ValidationError as e:
                raise ReplayError(format_validation_error(f"{path}:{no}", e)) from e
            if isinstance(line, PoseLine):
                yield Event(line.t_s, pose=VehicleState(
                    t_s=line.t_s, pos_ned_m=np.array(line.pos_ned_m),
                    vel_ned_mps=np.array(line.vel_ned_mps),
                    q_world_body=np.array(line.q_world_body),
                    omega_body_radps=np.array(line.omega_body_radps)))
            else:
                cands = tuple(Candidate(c.u_px, c.v_px, c.width_px, c.height_px, c.score)
                              for c in line.candidates)
                received = (line.received_t_s if line.received_t_s is not None
                            else line.t_s + default_latency_s)
                yield Event(received, detections=Detections(line.t_s, line.frame_id, cands))


def _finite_list(a: np.ndarray) -> list[Any]:
    return [float(v) if math.isfinite(float(v)) else None for v in np.ravel(a)]


def estimate_to_json(e: TargetEstimate) -> dict[str, Any]:
    n = len(e.state_names)
    return {
        "t_s": e.t_s, "track_id": e.track_id,
        "pos_ned_m": _finite_list(e.pos_ned_m), "vel_ned_mps": _finite_list(e.vel_ned_mps),
        "heading_rad": e.heading_rad, "speed_mps": e.speed_mps,
        "turn_rate_radps": e.turn_rate_radps, "position_std_m": e.position_std_m,
        "age_s": e.age_s, "since_update_s": e.since_update_s,
        "confidence": e.confidence, "confirmed": e.confirmed,
        "state_names": list(e.state_names),
        "covariance": [_finite_list(e.covariance[i]) for i in range(n)],
    }


def output_to_json(out: BankOutput, det: Detections) -> dict[str, Any]:
    return {
        "t_s": out.t_s, "frame_t_s": det.t_s, "frame_id": det.frame_id,
        "primary": estimate_to_json(out.primary) if out.primary is not None else None,
        "confidence": out.confidence, "confident": out.confident,
        "primary_updated": out.primary_updated, "tracks": len(out.tracks),
        "rejected": out.rejections.total,
    }


def replay(bank: EKFBank, events: Iterable[Event], out: IO[str]) -> dict[str, Any]:
    """Run the events through the bank, writing one JSON line per frame; returns a summary."""
    frames = with_primary = poses = 0
    last: BankOutput | None = None
    for ev in events:
        if ev.pose is not None:
            bank.add_pose(ev.pose)
            poses += 1
        elif ev.detections is not None:
            last = bank.step(ev.detections, ev.t_s)
            frames += 1
            with_primary += int(last.primary is not None)
            out.write(json.dumps(output_to_json(last, ev.detections)) + "\n")
    return {
        "frames": frames, "poses": poses, "frames_with_primary": with_primary,
        "tracks_at_end": len(last.tracks) if last is not None else 0,
        "rejections": bank.rejections.as_dict(),
    }


def track_command(args: argparse.Namespace) -> int:
    """``companion track --detections FILE.jsonl [--profile P] [--json]``."""
    try:
        profile = load_named_profile(args.profile)
    except ProfileError as e:
        print(e, file=sys.stderr)
        return EXIT_CONFIG
    bank = EKFBank(profile)
    try:
        summary = replay(bank, read_events(Path(args.detections), profile.camera.latency_s),
                         sys.stdout)
    except ReplayError as e:
        print(e, file=sys.stderr)
        return EXIT_FAILED
    if getattr(args, "json", False):
        print(json.dumps({"summary": summary}))
    else:
        rej = {k: v for k, v in summary["rejections"].items() if v}
        print(f"{summary['frames']} frames, {summary['poses']} poses, primary in "
              f"{summary['frames_with_primary']} frames; rejected: {rej or 'none'}",
              file=sys.stderr)
    return EXIT_OK


def events_to_jsonl(events: Iterable[Event], out: IO[str]) -> None:
    """Write events in the replay input format."""
    for ev in events:
        if ev.pose is not None:
            p = ev.pose
            out.write(json.dumps({
                "type": "pose", "t_s": p.t_s, "pos_ned_m": list(map(float, p.pos_ned_m)),
                "q_world_body": list(map(float, p.q_world_body)),
                "vel_ned_mps": list(map(float, p.vel_ned_mps)),
                "omega_body_radps": list(map(float, p.omega_body_radps))}) + "\n")
        elif ev.detections is not None:
            d = ev.detections
            out.write(json.dumps({
                "type": "detections", "t_s": d.t_s, "frame_id": d.frame_id,
                "received_t_s": ev.t_s,
                "candidates": [{"u_px": c.u_px, "v_px": c.v_px, "width_px": c.width_px,
                                "height_px": c.height_px, "score": c.score}
                               for c in d.candidates]}) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    from companion.tracking.synth import ctrv_truth, scenario

    ap = argparse.ArgumentParser(prog="python -m companion.tracking.replay")
    ap.add_argument("--write-example", required=True, metavar="FILE")
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--seconds", type=float, default=6.0)
    ap.add_argument("--clutter", type=int, default=3)
    ap.add_argument("--latency-s", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    profile = load_named_profile(args.profile)
    bank = EKFBank(profile)
    # a platform the profile's model describes: its expected speed, turning if it can turn
    turn = 0.1 if profile.tracker.model == "turn_rate" else 0.0
    truth = ctrv_truth(args.seconds, 1.0 / profile.camera.rate_hz,
                       profile.target.expected_speed_mps, turn, heading_rad=0.4)
    events = scenario(bank.camera, truth, bank.pad_down_m, np.random.default_rng(args.seed),
                      noise_px=1.0, n_clutter=args.clutter, latency_s=args.latency_s,
                      p_detect=0.9)
    with open(args.write_example, "w", encoding="utf-8") as fh:
        events_to_jsonl(events, fh)
    return EXIT_OK


if __name__ == "__main__":
    raise SystemExit(main())
