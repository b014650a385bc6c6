"""Reading a flight log (MCAP) back: the recorded inputs and outputs, and a FlightLog for plots.

The file is read record by record (``mcap``'s stream reader), not through its summary, so a
file cut short by a killed recorder reads up to its last whole chunk; ``truncated`` then says
why reading stopped. A period counts when its ``/companion/setpoint`` message is in the file
(the recorder writes it last of the period's messages); later, partial periods are dropped.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from mcap.records import Channel, Message, Metadata
from mcap.stream_reader import StreamReader
from pydantic import ValidationError

from companion.mission.pipeline import PipelineInputs
from companion.mission.supervisor import StartMode
from companion.profile import Profile, format_validation_error
from companion.record import codec
from companion.record.log import NAN3, FlightLog, PlanRecord
from companion.record.recorder import (
    FORMAT,
    METADATA_NAME,
    TOPIC_DETECTIONS,
    TOPIC_ESTIMATE,
    TOPIC_INPUTS,
    TOPIC_PLAN,
    TOPIC_SETPOINT,
    TOPIC_TELEMETRY,
    TOPIC_TRANSITIONS,
    TOPIC_TRUTH,
)

JsonDict = codec.JsonDict


class FlightLogError(ValueError):
    """A file that is not a flight log this version can read; the message names the file."""


@dataclass
class RecordedFlight:
    """A flight log as read: metadata, the lossless inputs and every stage's recorded outputs.

    ``setpoints`` and ``estimates`` have one message per period; ``plans``, ``transitions`` and
    ``truth`` are keyed by period (present only for some periods); ``detections`` holds one
    message per frame.
    """

    path: Path
    profile: Profile
    start: StartMode
    ground_down_m: float
    scenario: str
    seed: int | None
    inputs: list[PipelineInputs]
    setpoints: list[JsonDict]
    estimates: list[JsonDict]
    telemetry: list[JsonDict]
    plans: dict[int, JsonDict]
    transitions: dict[int, list[JsonDict]]
    truth: dict[int, JsonDict]
    detections: list[JsonDict]
    message_counts: dict[str, int] = field(default_factory=dict)
    truncated: str | None = None  # why reading stopped before the file's end, if it did

    @property
    def periods(self) -> int:
        return len(self.inputs)


def _records(path: Path) -> tuple[list[Any], str | None]:
    out: list[Any] = []
    try:
        with path.open("rb") as f:
            reader = StreamReader(f, skip_magic=False, validate_crcs=True)
            try:
                for rec in reader.records:
                    out.append(rec)
            except Exception as e:  # a cut file ends in any kind of broken record
                if not out:
                    raise FlightLogError(f"{path}: not an MCAP file: {e}") from e
                return out, f"{type(e).__name__}: {e}".rstrip(": ")
    except OSError as e:
        raise FlightLogError(f"{path}: cannot read: {e.strerror or e}") from e
    return out, None


def read_flight(path: str | Path) -> RecordedFlight:
    """Read a flight log written by :class:`~companion.record.recorder.FlightRecorder`."""
    p = Path(path)
    try:
        return _read_flight(p)
    except (KeyError, TypeError, AttributeError) as e:
        raise FlightLogError(f"{p}: a message without the fields this version writes: {e!r}") from e


def _read_flight(p: Path) -> RecordedFlight:
    records, truncated = _records(p)
    channels: dict[int, str] = {}
    meta: dict[str, str] | None = None
    by_topic: dict[str, list[JsonDict]] = {}
    counts: dict[str, int] = {}
    for rec in records:
        if isinstance(rec, Channel):
            channels[rec.id] = rec.topic
        elif isinstance(rec, Metadata) and rec.name == METADATA_NAME:
            meta = dict(rec.metadata)
        elif isinstance(rec, Message):
            topic = channels.get(rec.channel_id)
            if topic is None:
                raise FlightLogError(f"{p}: a message on unknown channel {rec.channel_id}")
            counts[topic] = counts.get(topic, 0) + 1
            if topic.startswith("/companion/"):
                try:
                    by_topic.setdefault(topic, []).append(json.loads(rec.data))
                except (ValueError, UnicodeDecodeError) as e:
                    raise FlightLogError(f"{p}: {topic}: a message that is not JSON: {e}") from e
    if meta is None:
        raise FlightLogError(f"{p}: no '{METADATA_NAME}' metadata: not a companion flight log")
    if meta.get("format") != FORMAT:
        raise FlightLogError(f"{p}: format {meta.get('format')!r}, this version reads {FORMAT!r}")
    try:
        profile = Profile.model_validate_json(meta["profile_json"])
    except ValidationError as e:
        raise FlightLogError(format_validation_error(f"{p} (recorded profile)", e)) from e
    try:
        start = StartMode(meta["start"])
        ground_down_m = float(meta["ground_down_m"])
    except (KeyError, ValueError) as e:
        raise FlightLogError(f"{p}: bad metadata: {e}") from e

    setpoints = by_topic.get(TOPIC_SETPOINT, [])
    n = len(setpoints)
    raw_inputs = by_topic.get(TOPIC_INPUTS, [])
    estimates = by_topic.get(TOPIC_ESTIMATE, [])
    if len(raw_inputs) < n or len(estimates) < n:
        raise FlightLogError(f"{p}: {n} setpoints but {len(raw_inputs)} inputs and "
                             f"{len(estimates)} estimates: not a whole flight log")
    try:
        inputs = [codec.decode_inputs(d, f"{TOPIC_INPUTS}[{i}]")
                  for i, d in enumerate(raw_inputs[:n])]
    except codec.RecordFormatError as e:
        raise FlightLogError(f"{p}: {e}") from e
    for i, (d, s) in enumerate(zip(raw_inputs[:n], setpoints, strict=True)):
        if d.get("period") != i or s.get("period") != i:
            raise FlightLogError(f"{p}: period {i} out of order")

    def keyed(topic: str) -> dict[int, JsonDict]:
        return {m["period"]: m for m in by_topic.get(topic, []) if m["period"] < n}

    transitions: dict[int, list[JsonDict]] = {}
    for m in by_topic.get(TOPIC_TRANSITIONS, []):
        if m["period"] < n:
            transitions.setdefault(m["period"], []).append(m)
    seed = meta.get("seed", "")
    return RecordedFlight(
        path=p, profile=profile, start=start, ground_down_m=ground_down_m,
        scenario=meta.get("scenario", ""), seed=int(seed) if seed else None,
        inputs=inputs, setpoints=setpoints, estimates=estimates[:n],
        telemetry=by_topic.get(TOPIC_TELEMETRY, [])[:n], plans=keyed(TOPIC_PLAN),
        transitions=transitions, truth=keyed(TOPIC_TRUTH),
        detections=[m for m in by_topic.get(TOPIC_DETECTIONS, []) if m["period"] < n],
        message_counts=counts, truncated=truncated,
    )


def _vec(v: Any, where: str) -> tuple[float, float, float]:
    a = codec.to_array(v, where)
    return (float(a[0]), float(a[1]), float(a[2]))


def flight_log(flight: RecordedFlight) -> FlightLog:
    """The FlightLog of a recorded flight (as the lockstep runner fills it), for the figures.

    Rows are periods. With the simulator's truth a row is the end of its period, as the runner
    logs it: the truth after the world step and the reported vehicle state the next period
    starts with. Without truth (a real flight) a row is the period's start, with its reported
    state, and the true series are NaN.
    """
    log = FlightLog(side_band_m=flight.profile.planner.constraints.side_band_m,
                    scenario=flight.scenario or flight.path.stem)
    for k, inp in enumerate(flight.inputs):
        truth = flight.truth.get(k)
        est = flight.estimates[k]["estimate"]
        sp = flight.setpoints[k]
        log.t_s.append(codec.to_float(truth["t_s"], "truth.t_s") if truth else inp.t_s)
        log.vehicle_true_ned_m.append(_vec(truth["vehicle"]["pos_ned_m"], "truth") if truth else NAN3)
        # at the end of a simulated period: the reported state the next period starts with
        reported = (flight.inputs[k + 1].vehicle if truth and k + 1 < flight.periods
                    else inp.vehicle)
        log.vehicle_est_ned_m.append(_vec(codec.arr(reported.pos_ned_m), "vehicle")
                                     if reported is not None else NAN3)
        log.pad_true_ned_m.append(_vec(truth["pad"]["pos_ned_m"], "truth") if truth else NAN3)
        log.pad_true_yaw_rad.append(codec.to_float(truth["pad"]["yaw_rad"], "truth")
                                    if truth else math.nan)
        log.pad_est_ned_m.append(_vec(est["pos_ned_m"], "estimate") if est else NAN3)
        log.pad_est_yaw_rad.append(codec.to_float(est["heading_rad"], "estimate") if est else math.nan)
        armed = sp["setpoint"] is not None and sp["motors_armed"]
        log.accel_cmd_ned_mps2.append(_vec(sp["setpoint"]["accel_ned_mps2"], "setpoint")
                                      if armed else (0.0, 0.0, 0.0))
        log.state.append(sp["state"])
        plan = flight.plans.get(k)
        if plan is not None and plan["plan"] is not None and plan["status"] != "solve_failed":
            t0 = codec.to_float(plan["plan_t0_s"], "plan")
            states = codec.to_array(plan["plan"]["states"], "plan.states")
            log.plans.append(PlanRecord(t0, t0 + codec.to_array(plan["plan"]["times_s"], "plan"),
                                        states[0:3, :].T.copy(), bool(plan["latched"])))
        for tr in flight.transitions.get(k, []):
            log.transitions.append((codec.to_float(tr["t_s"], "transition"), tr["from"], tr["to"],
                                    tr["reason"]))
    return log


@dataclass(frozen=True)
class TrackingSeries:
    """What the tracking figure draws: per period (``t_s``) the estimated and true pad, the
    estimate's 1σ position (north, east) and heading standard deviations, and per frame the
    number of candidates."""

    t_s: np.ndarray
    pad_est_ned_m: np.ndarray  # (n, 3)
    pad_true_ned_m: np.ndarray  # (n, 3)
    heading_est_rad: np.ndarray
    heading_true_rad: np.ndarray
    pos_std_ne_m: np.ndarray  # (n, 2)
    heading_std_rad: np.ndarray
    frame_t_s: np.ndarray
    frame_candidates: np.ndarray


def tracking_series(flight: RecordedFlight) -> TrackingSeries:
    log = flight_log(flight)
    a = log.arrays()
    n = flight.periods
    std = np.full((n, 2), np.nan)
    hstd = np.full(n, np.nan)
    for k, m in enumerate(flight.estimates):
        est = m["estimate"]
        if est is None:
            continue
        P = codec.to_array(est["covariance"], "estimate.covariance")
        std[k] = np.sqrt(np.clip(np.diag(P)[:2], 0.0, None))
        names = est["state_names"]
        if "heading_rad" in names:
            i = names.index("heading_rad")
            hstd[k] = math.sqrt(max(0.0, float(P[i, i])))
    t_in = np.array([inp.t_s for inp in flight.inputs], dtype=np.float64)
    return TrackingSeries(
        t_s=t_in, pad_est_ned_m=a["pad_est_ned_m"], pad_true_ned_m=a["pad_true_ned_m"],
        heading_est_rad=a["pad_est_yaw_rad"], heading_true_rad=a["pad_true_yaw_rad"],
        pos_std_ne_m=std, heading_std_rad=hstd,
        frame_t_s=np.array([codec.to_float(d["t_s"], "detections") for d in flight.detections]),
        frame_candidates=np.array([len(d["candidates"]) for d in flight.detections], dtype=int),
    )
