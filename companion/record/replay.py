"""Process replay: a flight log's recorded inputs through the cores, diffed against its outputs.

The pipeline is rebuilt from the profile, start mode and ground height recorded in the file and
fed every recorded :class:`~companion.mission.pipeline.PipelineInputs` in order. Each period's
outputs are encoded exactly as the recorder encodes them and compared with what was recorded,
field by field: numbers by absolute difference (NaN equals NaN), everything else (states,
events, reasons, flags, statuses, list lengths) for equality. Two fields are not compared:
``solve_time_s`` (a wall-clock figure) and ``path`` (which build of the solver ran).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from companion.messages import Detections
from companion.mission.pipeline import LandingPipeline, PipelineOutput
from companion.record import codec
from companion.record.reader import FlightLogError, RecordedFlight, read_flight

TOLERANCE = 1e-9
IGNORED_KEYS = frozenset({"solve_time_s", "path"})
COMPARED = ("setpoint", "estimate", "plan", "transitions")


@dataclass(frozen=True)
class Mismatch:
    """A non-numeric difference (or a number beyond the tolerance) at ``where``."""

    period: int
    topic: str
    where: str
    recorded: str
    replayed: str


@dataclass(frozen=True)
class ReplayReport:
    periods: int
    tolerance: float
    max_abs_diff: dict[str, float]  # per compared topic
    worst_where: dict[str, str]  # the field with the largest difference, per topic
    mismatches: tuple[Mismatch, ...]  # the first few
    mismatch_count: int
    states_identical: bool
    truncated: str | None = None
    extra: dict[str, int] = field(default_factory=dict)

    @property
    def max_diff(self) -> float:
        return max(self.max_abs_diff.values(), default=0.0)

    @property
    def ok(self) -> bool:
        return self.max_diff <= self.tolerance and self.mismatch_count == 0 and self.states_identical


def _is_num(v: Any) -> bool:
    return (isinstance(v, (int, float)) and not isinstance(v, bool)) or (
        isinstance(v, str) and v in ("nan", "inf", "-inf"))


def diff_tree(rec: Any, rep: Any, where: str = "") -> Iterator[tuple[str, float | None, Any, Any]]:
    """Every difference between two decoded JSON trees: ``(where, |Δ| or None, rec, rep)``;
    numbers always yield their difference (0 when equal), non-numbers only when they differ."""
    if _is_num(rec) and _is_num(rep):
        a, b = codec.to_float(rec, where), codec.to_float(rep, where)
        if math.isnan(a) and math.isnan(b):
            yield where, 0.0, rec, rep
        elif math.isfinite(a) and math.isfinite(b):
            yield where, abs(a - b), rec, rep
        else:
            yield where, 0.0 if a == b else math.inf, rec, rep
    elif isinstance(rec, dict) and isinstance(rep, dict):
        for k in sorted(set(rec) | set(rep)):
            if k in IGNORED_KEYS:
                continue
            if k not in rec or k not in rep:
                yield f"{where}.{k}", None, rec.get(k, "<absent>"), rep.get(k, "<absent>")
            else:
                yield from diff_tree(rec[k], rep[k], f"{where}.{k}")
    elif isinstance(rec, list) and isinstance(rep, list):
        if len(rec) != len(rep):
            yield f"{where}[len]", None, len(rec), len(rep)
        else:
            for i, (x, y) in enumerate(zip(rec, rep, strict=True)):
                yield from diff_tree(x, y, f"{where}[{i}]")
    elif rec != rep or type(rec) is not type(rep):
        yield where, None, rec, rep


def encode_outputs(period: int, out: PipelineOutput) -> dict[str, Any]:
    """One period's outputs as the recorder writes them, keyed by compared topic."""
    return {
        "setpoint": codec.encode_supervisor(period, out.supervisor),
        "estimate": codec.encode_estimate(period, out.t_s, out.estimate, out.bank),
        "plan": None if out.planner is None else codec.encode_plan(period, out.planner),
        "transitions": [codec.encode_transition(period, tr) for tr in out.supervisor.transitions],
    }


def recorded_outputs(flight: RecordedFlight, period: int) -> dict[str, Any]:
    return {
        "setpoint": flight.setpoints[period],
        "estimate": flight.estimates[period],
        "plan": flight.plans.get(period),
        "transitions": flight.transitions.get(period, []),
    }


class _NoDetector:
    """Replay feeds the recorded detections: no image is detected, no cascade is loaded."""

    def detect(self, frame: Any, t_s: float, frame_id: int = 0, height_m: float | None = None,
               predicted_px: tuple[float, float] | None = None) -> Detections:
        raise RuntimeError("replay runs on recorded detections; it detects no image")


def replay(flight: RecordedFlight, *, tolerance: float = TOLERANCE,
           keep_mismatches: int = 20) -> ReplayReport:
    """Run the recorded inputs through a fresh pipeline and compare with the recorded outputs."""
    pipeline = LandingPipeline(flight.profile, start=flight.start, ground_down_m=flight.ground_down_m,
                               detector=_NoDetector())
    worst = dict.fromkeys(COMPARED, 0.0)
    worst_where = dict.fromkeys(COMPARED, "")
    mismatches: list[Mismatch] = []
    count = 0
    states_identical = True
    for k, inputs in enumerate(flight.inputs):
        replayed = encode_outputs(k, pipeline.step(inputs))
        recorded = recorded_outputs(flight, k)
        for topic in COMPARED:
            for where, d, a, b in diff_tree(recorded[topic], replayed[topic], topic):
                if d is not None and d <= tolerance:
                    if d > worst[topic]:
                        worst[topic], worst_where[topic] = d, f"period {k} {where}"
                    continue
                if d is not None and d > worst[topic]:
                    worst[topic], worst_where[topic] = d, f"period {k} {where}"
                count += 1
                if topic == "transitions" or where in ("setpoint.state",):
                    states_identical = False
                if len(mismatches) < keep_mismatches:
                    mismatches.append(Mismatch(k, topic, where, repr(a), repr(b)))
    return ReplayReport(periods=flight.periods, tolerance=tolerance, max_abs_diff=worst,
                        worst_where=worst_where, mismatches=tuple(mismatches),
                        mismatch_count=count, states_identical=states_identical,
                        truncated=flight.truncated)


def format_report(report: ReplayReport) -> str:
    lines = [f"replayed {report.periods} periods"
             + (f" (the file was cut short: {report.truncated})" if report.truncated else "")]
    for topic in COMPARED:
        w = report.worst_where[topic]
        lines.append(f"  {topic:12s} max |Δ| {report.max_abs_diff[topic]:.3g}" + (f"  at {w}" if w else ""))
    lines.append(f"  states and transitions identical: {'yes' if report.states_identical else 'no'}")
    if report.mismatch_count:
        lines.append(f"  {report.mismatch_count} differences beyond {report.tolerance:g}; the first:")
        lines += [f"    period {m.period} {m.where}: recorded {m.recorded}, replayed {m.replayed}"
                  for m in report.mismatches]
    lines.append(f"{'OK' if report.ok else 'DIFFERENT'}: max |Δ| {report.max_diff:.3g} "
                 f"(tolerance {report.tolerance:g})")
    return "\n".join(lines)


def replay_command(args: argparse.Namespace) -> int:
    """``companion replay FLIGHT.mcap``: 0 when the cores reproduce the flight, else 1."""
    try:
        flight = read_flight(args.flight)
    except FlightLogError as e:
        print(f"companion replay: {e}", file=sys.stderr)
        return 1
    report = replay(flight)
    print(format_report(report))
    return 0 if report.ok else 1
