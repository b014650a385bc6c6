"""The recorder's one-check encoders and its batches write what the element-wise ones wrote.

``codec.encode_*`` build a message from plain floats and check its numbers once (their sum is
finite only when each is); a message that fails goes through ``codec.json_safe``. The
references below are those encoders as they were before (every float through ``codec.num``,
every array through ``codec.arr``): every message must be the same bytes, also when any single
number of it is NaN or ±inf, and when the numbers' sum overflows. The recorder writes its
messages in batches (``RecorderOptions.batch_periods``): the file must be the one written
period by period.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader
from test_record import _Pad, synthetic_flight

from companion.control.setpoint import SetpointKind
from companion.geometry import quat_to_euler
from companion.messages import Candidate, Detections
from companion.mission.pipeline import PipelineInputs, PipelineOutput
from companion.mission.supervisor import StartMode
from companion.profile import load_named_profile
from companion.record import codec
from companion.record.reader import read_flight
from companion.record.recorder import TOPIC_TRUTH, FlightRecorder, RecorderOptions
from companion.record.replay import replay

num, arr = codec.num, codec.arr


def opt_arr(a: Any) -> Any:  # the old encoders' (no longer in codec)
    return None if a is None else arr(a)


# --- the references: the element-wise encoders (session 4) ------------------------------------


def ref_vehicle(v: Any) -> dict[str, Any]:
    return {"t_s": num(v.t_s), "pos_ned_m": arr(v.pos_ned_m), "vel_ned_mps": arr(v.vel_ned_mps),
            "q_world_body": arr(v.q_world_body), "omega_body_radps": arr(v.omega_body_radps),
            "armed": bool(v.armed), "landed": bool(v.landed)}


def ref_candidate(c: Any) -> dict[str, Any]:
    return {"u_px": num(c.u_px), "v_px": num(c.v_px), "width_px": num(c.width_px),
            "height_px": num(c.height_px), "score": num(c.score),
            "heading_rad": None if c.heading_rad is None else num(c.heading_rad)}


def ref_detections(d: Any) -> dict[str, Any]:
    return {"t_s": num(d.t_s), "frame_id": int(d.frame_id),
            "candidates": [ref_candidate(c) for c in d.candidates]}


def ref_inputs(period: int, inp: Any) -> dict[str, Any]:
    return {"period": period, "t_s": num(inp.t_s),
            "vehicle": None if inp.vehicle is None else ref_vehicle(inp.vehicle),
            "detections": [ref_detections(d) for d in inp.detections],
            "commands": [c.value for c in inp.commands], "contact": bool(inp.contact),
            "link_ok": bool(inp.link_ok), "camera_ok": bool(inp.camera_ok)}


def ref_target(e: Any) -> dict[str, Any]:
    return {"t_s": num(e.t_s), "pos_ned_m": arr(e.pos_ned_m), "vel_ned_mps": arr(e.vel_ned_mps),
            "heading_rad": num(e.heading_rad), "speed_mps": num(e.speed_mps),
            "turn_rate_radps": num(e.turn_rate_radps), "covariance": arr(e.covariance),
            "state_names": list(e.state_names), "track_id": int(e.track_id),
            "age_s": num(e.age_s), "since_update_s": num(e.since_update_s),
            "confidence": num(e.confidence), "confirmed": bool(e.confirmed)}


def ref_estimate(period: int, t_s: float, est: Any, bank: Any) -> dict[str, Any]:
    return {"period": period, "t_s": num(t_s),
            "estimate": None if est is None else ref_target(est),
            "bank": None if bank is None else {
                "confidence": num(bank.confidence), "confident": bool(bank.confident),
                "primary_updated": bool(bank.primary_updated), "tracks": len(bank.tracks),
                "rejections": bank.rejections.as_dict()}}


def ref_plan(period: int, p: Any) -> dict[str, Any]:
    solved = p.solve is not None
    return {
        "period": period, "t_s": num(p.t_s), "status": p.status.value, "latched": bool(p.latched),
        "plan_t0_s": num(p.plan_t0_s), "accel_cmd_ned_mps2": arr(p.accel_cmd_ned_mps2),
        "solve": None if p.solve is None else {
            "status": p.solve.status.value, "iterations": int(p.solve.iterations),
            "solve_time_s": num(p.solve.solve_time_s), "cost": num(p.solve.cost),
            "path": p.solve.path, "message": p.solve.message},
        "plan": None if (p.plan is None or not solved) else {
            "times_s": arr(p.plan.times_s), "states": arr(p.plan.states),
            "controls": arr(p.plan.controls)}}


def ref_supervisor(period: int, o: Any) -> dict[str, Any]:
    sp = o.setpoint
    return {
        "period": period, "t_s": num(o.t_s), "state": o.state.value,
        "phase": None if o.phase is None else o.phase.value,
        "setpoint": None if sp is None else {
            "t_s": num(sp.t_s), "kind": sp.kind.value, "accel_ned_mps2": arr(sp.accel_ned_mps2),
            "yaw_rad": num(sp.yaw_rad), "pos_ned_m": opt_arr(sp.pos_ned_m),
            "vel_ned_mps": opt_arr(sp.vel_ned_mps)},
        "flags": sorted(f.value for f in o.setpoint_flags),
        "motors_armed": bool(o.motors_armed), "run_planner": bool(o.run_planner),
        "land_pending": bool(o.land_pending), "events": [e.value for e in o.events],
        "command_results": [
            {"t_s": num(c.t_s), "command": c.command.value, "accepted": bool(c.accepted),
             "refusal": None if c.refusal is None else c.refusal.value, "pending": bool(c.pending)}
            for c in o.command_results]}


def ref_transition(period: int, tr: Any) -> dict[str, Any]:
    return {"period": period, "t_s": num(tr.t_s), "from": tr.from_state.value,
            "to": tr.to_state.value, "reason": tr.reason.value}


def ref_telemetry(period: int, inp: Any, o: Any) -> dict[str, Any]:
    v = inp.vehicle
    rpy = quat_to_euler(v.q_world_body) if v is not None else (math.nan,) * 3
    return {
        "period": period, "t_s": num(inp.t_s), "state": o.state.value,
        "pos_ned_m": arr(v.pos_ned_m) if v is not None else None,
        "vel_ned_mps": arr(v.vel_ned_mps) if v is not None else None,
        "roll_rad": num(rpy[0]), "pitch_rad": num(rpy[1]), "yaw_rad": num(rpy[2]),
        "armed": None if v is None else bool(v.armed), "landed": None if v is None else bool(v.landed),
        "link_ok": bool(inp.link_ok), "camera_ok": bool(inp.camera_ok), "contact": bool(inp.contact)}


def ref_truth(period: int, t_s: float, vehicle: Any, pad: Any) -> dict[str, Any]:
    return {"period": period, "t_s": num(t_s),
            "vehicle": {"pos_ned_m": arr(vehicle.pos_ned_m), "vel_ned_mps": arr(vehicle.vel_ned_mps),
                        "q_world_body": arr(vehicle.q_world_body)},
            "pad": {"pos_ned_m": arr(pad.pos_ned_m), "vel_ned_mps": arr(pad.vel_ned_mps),
                    "yaw_rad": num(pad.yaw_rad)}}


def messages(k: int, inp: PipelineInputs, out: PipelineOutput) -> Iterator[tuple[str, bytes, bytes]]:
    """(what, new bytes, reference bytes) for every message of a period."""
    sup = out.supervisor
    yield "inputs", codec.dumps(codec.encode_inputs(k, inp)), orjson.dumps(ref_inputs(k, inp))
    for d in inp.detections:
        yield ("detections", codec.dumps(codec.encode_detections(d, period=k)),
               orjson.dumps({"period": k, **ref_detections(d)}))
    yield ("estimate", codec.dumps(codec.encode_estimate(k, inp.t_s, out.estimate, out.bank)),
           orjson.dumps(ref_estimate(k, inp.t_s, out.estimate, out.bank)))
    if out.planner is not None:
        yield ("plan", codec.dumps(codec.encode_plan(k, out.planner)),
               orjson.dumps(ref_plan(k, out.planner)))
    for tr in sup.transitions:
        yield ("transition", codec.dumps(codec.encode_transition(k, tr)),
               orjson.dumps(ref_transition(k, tr)))
    yield ("setpoint", codec.dumps(codec.encode_supervisor(k, sup)),
           orjson.dumps(ref_supervisor(k, sup)))
    yield ("telemetry", codec.dumps(codec.encode_telemetry(k, inp, sup)),
           orjson.dumps(ref_telemetry(k, inp, sup)))


# --- a synthetic flight's periods, and every number of one poisoned in turn ------------------


class _Capture:
    """A recorder stand-in that keeps the pipeline's inputs and outputs."""

    def __init__(self) -> None:
        self.periods: list[tuple[PipelineInputs, PipelineOutput]] = []

    def period(self, inp: PipelineInputs, out: PipelineOutput) -> None:
        self.periods.append((inp, out))

    def truth(self, *args: object) -> None:
        pass


@pytest.fixture(scope="module")
def flight() -> list[tuple[PipelineInputs, PipelineOutput]]:
    cap = _Capture()
    synthetic_flight(cap, duration_s=3.0)  # type: ignore[arg-type]
    return cap.periods


def _rich_period(periods: list[tuple[PipelineInputs, PipelineOutput]]
                 ) -> tuple[PipelineInputs, PipelineOutput]:
    """A period with every optional part present: a vehicle, a frame with a candidate (given a
    heading), an estimate, a solved plan, a PVA setpoint, a command result and a transition."""
    inp, out = next((i, o) for i, o in periods
                    if o.planner is not None and o.planner.solve is not None
                    and o.planner.plan is not None and o.estimate is not None
                    and o.supervisor.setpoint is not None)
    seen = next(i.detections[0] for i, _ in periods if i.detections and i.detections[0].candidates)
    with_commands = next(o.supervisor for _, o in periods if o.supervisor.command_results)
    with_transition = next(o.supervisor for _, o in periods if o.supervisor.transitions)
    cand = dataclasses.replace(seen.candidates[0], heading_rad=0.25)
    det = dataclasses.replace(seen, candidates=(cand, cand))
    inp = dataclasses.replace(inp, detections=(det,))
    sp = out.supervisor.setpoint
    assert sp is not None
    sp = dataclasses.replace(sp, kind=SetpointKind.PVA, pos_ned_m=np.array([1.0, 2.0, -3.0]),
                             vel_ned_mps=np.array([0.5, -0.5, 0.1]))
    sup = dataclasses.replace(out.supervisor, setpoint=sp,
                              command_results=with_commands.command_results,
                              transitions=with_transition.transitions)
    return inp, dataclasses.replace(out, supervisor=sup)


def _leaves(obj: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    """Paths to every float and every float array's first and last element, in dataclasses
    and tuples of them."""
    if type(obj) is float:
        yield path
    elif isinstance(obj, np.ndarray) and obj.dtype == np.float64 and obj.size:
        yield from {(*path, 0), (*path, obj.size - 1)}
    elif isinstance(obj, tuple):
        for i, x in enumerate(obj):
            yield from _leaves(x, (*path, i))
    elif dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            yield from _leaves(getattr(obj, f.name), (*path, f.name))


def _poison(obj: Any, path: tuple[Any, ...], value: float) -> Any:
    """``obj`` with the number at ``path`` set to ``value`` (fresh objects along the path)."""
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(obj, np.ndarray):
        a = obj.copy()
        a.flat[head] = value
        return a
    if isinstance(obj, tuple):
        return (*obj[:head], _poison(obj[head], rest, value), *obj[head + 1:])
    return dataclasses.replace(obj, **{head: _poison(getattr(obj, head), rest, value)})


def test_every_message_of_a_flight_is_the_reference_bytes(
        flight: list[tuple[PipelineInputs, PipelineOutput]]) -> None:
    kinds: set[str] = set()
    n = 0
    for k, (inp, out) in enumerate(flight):
        for what, new, ref in messages(k, inp, out):
            assert new == ref, (k, what)
            kinds.add(what)
            n += 1
    assert kinds == {"inputs", "detections", "estimate", "plan", "transition", "setpoint",
                     "telemetry"}
    assert n > 4 * len(flight)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_any_one_non_finite_number_is_written_as_its_string(
        flight: list[tuple[PipelineInputs, PipelineOutput]], value: float) -> None:
    inp, out = _rich_period(flight)
    assert all(new == ref for _, new, ref in messages(7, inp, out))
    base = [ref for _, _, ref in messages(7, inp, out)]
    paths_in, paths_out = list(_leaves(inp)), list(_leaves(out))
    assert len(paths_in) > 20 and len(paths_out) > 60
    changed = 0
    for side, path in [("inputs", p) for p in paths_in] + [("output", p) for p in paths_out]:
        bad_in = _poison(inp, path, value) if side == "inputs" else inp
        bad_out = _poison(out, path, value) if side == "output" else out
        refs = []
        for what, new, ref in messages(7, bad_in, bad_out):
            assert new == ref, (what, side, path)
            assert b"NaN" not in new and b"Infinity" not in new
            refs.append(ref)
        changed += refs != base
    # most numbers are written (not: the bank's other tracks, the plan's own cost and times, ...)
    assert changed >= 50, (changed, len(paths_in), len(paths_out))


@settings(max_examples=40, deadline=None)
@given(value=st.sampled_from([1e308, -1e308, 1.7e308]),
       share=st.floats(0.1, 1.0))
def test_numbers_whose_sum_overflows_are_written_as_they_are(
        flight: list[tuple[PipelineInputs, PipelineOutput]], value: float, share: float) -> None:
    """Finite numbers whose sum is ±inf: the one check fails, the general walk keeps them."""
    inp, out = _rich_period(flight)
    paths = list(_leaves(out))
    for path in paths[: max(2, int(share * len(paths)))]:
        out = _poison(out, path, value)
    for what, new, ref in messages(3, inp, out):
        assert new == ref, what


def test_odd_array_types_and_shapes_are_the_reference(
        flight: list[tuple[PipelineInputs, PipelineOutput]]) -> None:
    """Lists, integer and float32 arrays, a matrix where a vector belongs: as ``arr`` wrote."""
    inp, out = _rich_period(flight)
    v = inp.vehicle
    assert v is not None
    for odd in ([1, 2, 3], np.array([1, 2, 3]), np.array([0.1, 0.2, 0.3], np.float32),
                np.array([[0.1, math.nan], [2.0, 3.0]]), np.float64(0.5)):
        bad = dataclasses.replace(inp, vehicle=dataclasses.replace(v, vel_ned_mps=odd))
        for what, new, ref in messages(1, bad, out):
            assert new == ref, (what, odd)
    assert codec.floats(np.array([1, 2])) == [1.0, 2.0]
    assert codec.json_safe({"a": [1.0, [math.nan, -math.inf]], "b": None, "c": "x"}) == {
        "a": [1.0, ["nan", "-inf"]], "b": None, "c": "x"}


# --- the recorder: truth, batches ---------------------------------------------------------------


def _json_messages(path: Path) -> list[tuple[str, int, bytes]]:
    """Every message in file order; the planner's wall-clock solve time blanked."""
    with path.open("rb") as f:
        return [(c.topic, m.log_time,
                 re.sub(rb'"solve_time_s":[^,]*,', b'"solve_time_s":0,', m.data))
                for _, c, m in make_reader(f).iter_messages(log_time_order=False)]


def test_truth_with_non_finite_numbers_is_the_reference(tmp_path: Path,
                                                        flight: list[tuple[PipelineInputs, PipelineOutput]]) -> None:
    inp, out = flight[10]
    v = inp.vehicle
    assert v is not None
    cases = [(v, _Pad(np.array([1.0, 2.0, -0.5]), np.array([0.3, 0.0, 0.0]), 0.1)),
             (dataclasses.replace(v, pos_ned_m=np.array([math.nan, 0.0, 1.0])),
              _Pad(np.array([1.0, math.inf, -0.5]), np.array([0.3, 0.0, 0.0]), -math.inf)),
             (v, _Pad(np.array([1e308, 1e308, -0.5]), np.array([0.3, 0.0, 0.0]), math.nan))]
    path = tmp_path / "truth.mcap"
    with FlightRecorder(path, load_named_profile("paper"), start=StartMode.HOVER) as rec:
        for i, (veh, pad) in enumerate(cases):
            rec.period(dataclasses.replace(inp, t_s=0.01 * i), out)
            rec.truth(0.01 * i + 0.01, veh, pad)
    got = [data for topic, _, data in _json_messages(path) if topic == TOPIC_TRUTH]
    assert got == [orjson.dumps(ref_truth(i, 0.01 * i + 0.01, veh, pad))
                   for i, (veh, pad) in enumerate(cases)]


@pytest.mark.parametrize("batch", [7, 25, 1000])
def test_a_batched_recorder_writes_the_file_of_one_written_period_by_period(
        tmp_path: Path, batch: int) -> None:
    paths = {}
    for b in sorted({1, batch}):
        paths[b] = tmp_path / f"b{b}.mcap"
        with FlightRecorder(paths[b], load_named_profile("paper"), start=StartMode.HOVER,
                            options=RecorderOptions(image_rate_hz=10.0, flush_period_s=0.5,
                                                    batch_periods=b)) as rec:
            synthetic_flight(rec, duration_s=2.0, images=True)
        assert rec.periods == 200 and rec.images == 20
    one, other = _json_messages(paths[1]), _json_messages(paths[batch])
    assert len(one) > 1200  # ≈ 6 a period, the frames and the /tf
    assert other == one
    flight = read_flight(paths[batch])
    assert flight.periods == 200 and flight.truncated is None
    assert replay(flight).ok


def test_flush_and_write_at_once_leave_nothing_pending(tmp_path: Path,
                                                       flight: list[tuple[PipelineInputs, PipelineOutput]]) -> None:
    path = tmp_path / "f.mcap"
    rec = FlightRecorder(path, load_named_profile("paper"), start=StartMode.HOVER,
                         options=RecorderOptions(batch_periods=50, flush_period_s=100.0))
    for inp, out in flight[:3]:
        rec.period(inp, out)
    assert len(rec._pending) == 3
    rec.flush()  # a flushed file holds the three periods (read record by record while open)
    assert rec._pending == [] and read_flight(path).periods == 3
    rec.write_at_once()
    for inp, out in flight[3:5]:
        rec.period(inp, out)
        assert rec._pending == []
    rec.close()
    assert read_flight(path).periods == 5
    with pytest.raises(RuntimeError, match="closed"):
        rec.period(*flight[5])
    with pytest.raises(RuntimeError, match="closed"):
        rec.truth(1.0, flight[5][0].vehicle, _Pad(np.zeros(3), np.zeros(3), 0.0))  # type: ignore[arg-type]


@pytest.mark.parametrize("bad", [0, -3, 2.5, True, "4"])
def test_a_bad_batch_size_is_refused(bad: object) -> None:
    with pytest.raises(ValueError, match="batch_periods must be an integer ≥ 1"):
        RecorderOptions(batch_periods=bad)  # type: ignore[arg-type]


def test_the_detections_message_keeps_period_first() -> None:
    d = Detections(0.5, 3, (Candidate(1.0, 2.0, 3.0, 4.0, 0.9),))
    assert list(codec.encode_detections(d, period=9)) == ["period", "t_s", "frame_id", "candidates"]
    assert codec.encode_detections(d) == ref_detections(d)
