"""The flight log's own messages: stage inputs and outputs to JSON-ready dicts and back.

Floats go out as JSON numbers in their shortest round-trip form (``orjson``, the digits of
Python's ``repr``), which reads back to the very same double, so
:class:`~companion.mission.pipeline.PipelineInputs` round-trip exactly. JSON has no NaN or
infinity: those go out as the strings ``"nan"``, ``"inf"`` and ``"-inf"`` (the schemas allow a
number or one of those strings) and come back as floats. Every float reaches :func:`dumps`
either through :func:`num` or :func:`arr`, which make that conversion, or in a message whose
numbers were all checked finite at once (the encoders below: the sum of a message's numbers is
finite only when each is; a message that fails goes through :func:`json_safe`, which converts
as :func:`num` does). orjson itself would write a bare NaN as ``null``.

Every per-period message carries ``period``, the index of the pipeline step it belongs to, so
the reader and replay can line the topics up without relying on timestamps.
"""

from __future__ import annotations

import math
from math import isfinite
from typing import Any

import numpy as np
import orjson

from companion.geometry import rot_to_euler
from companion.messages import Candidate, Detections, VehicleState
from companion.mission.events import Command
from companion.mission.pipeline import PipelineInputs
from companion.mission.supervisor import SupervisorOutput, Transition
from companion.planning.receding import PlannerOutput
from companion.tracking.bank import BankOutput, TargetEstimate

JsonDict = dict[str, Any]

_NON_FINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


class RecordFormatError(ValueError):
    """A flight-log message that does not have the shape this version writes."""


def num(x: float) -> float | str:
    """A float as JSON: itself when finite, else ``"nan"``/``"inf"``/``"-inf"``."""
    v = float(x)
    if math.isfinite(v):
        return v
    return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")


def arr(a: Any) -> Any:
    """An array (any shape) as nested lists of :func:`num`."""
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 1 and a.size <= 64:  # vectors: math.isfinite on the list, cheaper than NumPy's
        out = a.tolist()
        if all(map(math.isfinite, out)):
            return out
    elif np.isfinite(a).all():  # the usual case, in one call: the same doubles as num()
        return a.tolist()
    if a.ndim == 0:
        return num(float(a))
    return [arr(x) for x in a]


_F64 = np.dtype(np.float64)


def floats(a: Any) -> Any:
    """An array (any shape) as nested lists of Python floats, non-finite ones left as they are:
    the encoders below check a message's numbers once (the sum of them all is finite only when
    every one is) and give the rare message with NaN or ±inf to :func:`json_safe`."""
    if type(a) is np.ndarray and (a.dtype is _F64 or a.dtype == _F64):  # (unpickled: a copy)
        return a.tolist()
    return np.asarray(a, dtype=np.float64).tolist()


def json_safe(o: Any) -> Any:
    """A message built from :func:`floats` and plain floats, with every non-finite float
    replaced by its string (:func:`num`): what the element-wise :func:`arr` and :func:`num`
    give. The slow path, for the messages whose check failed."""
    if type(o) is float:
        return o if isfinite(o) else num(o)
    if type(o) is list:
        return [json_safe(x) for x in o]
    if type(o) is dict:
        return {k: json_safe(v) for k, v in o.items()}
    return o


def to_float(v: Any, where: str) -> float:
    if isinstance(v, bool):
        raise RecordFormatError(f"{where}: expected a number, got {v!r}")
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str) and v in _NON_FINITE:
        return _NON_FINITE[v]
    raise RecordFormatError(f"{where}: expected a number, got {v!r}")


def to_array(v: Any, where: str) -> np.ndarray:
    if not isinstance(v, list):
        raise RecordFormatError(f"{where}: expected a list of numbers, got {v!r}")
    if v and isinstance(v[0], list):
        return np.array([to_array(x, f"{where}[{i}]") for i, x in enumerate(v)], dtype=np.float64)
    return np.array([to_float(x, f"{where}[{i}]") for i, x in enumerate(v)], dtype=np.float64)


def dumps(msg: JsonDict) -> bytes:
    """Compact UTF-8 JSON, floats at repr precision (≈ 15× faster than ``json``'s encoder on
    a solved plan, docs/recording.md). Raises ``TypeError`` for anything but JSON's own
    Python types (a NumPy scalar or array that skipped :func:`num`/:func:`arr`)."""
    return orjson.dumps(msg)


def _get(d: Any, key: str, where: str) -> Any:
    if not isinstance(d, dict) or key not in d:
        raise RecordFormatError(f"{where}: missing {key!r}")
    return d[key]


# --- the inputs (lossless) --------------------------------------------------------------------


def encode_vehicle(v: VehicleState) -> JsonDict:
    d = {"t_s": float(v.t_s), "pos_ned_m": floats(v.pos_ned_m),
         "vel_ned_mps": floats(v.vel_ned_mps), "q_world_body": floats(v.q_world_body),
         "omega_body_radps": floats(v.omega_body_radps),
         "armed": bool(v.armed), "landed": bool(v.landed)}
    return d if v.is_finite() else json_safe(d)  # is_finite: cached in the state


def decode_vehicle(d: Any, where: str = "vehicle") -> VehicleState:
    g = lambda k: _get(d, k, where)  # noqa: E731
    return VehicleState(
        t_s=to_float(g("t_s"), f"{where}.t_s"),
        pos_ned_m=to_array(g("pos_ned_m"), f"{where}.pos_ned_m"),
        vel_ned_mps=to_array(g("vel_ned_mps"), f"{where}.vel_ned_mps"),
        q_world_body=to_array(g("q_world_body"), f"{where}.q_world_body"),
        omega_body_radps=to_array(g("omega_body_radps"), f"{where}.omega_body_radps"),
        armed=bool(g("armed")), landed=bool(g("landed")),
    )


def _candidate(c: Candidate) -> tuple[JsonDict, float]:
    """A candidate's message and the sum of its numbers (finite only when every one is)."""
    u, v, w, h, s = float(c.u_px), float(c.v_px), float(c.width_px), float(c.height_px), float(c.score)
    hd = None if c.heading_rad is None else float(c.heading_rad)
    return ({"u_px": u, "v_px": v, "width_px": w, "height_px": h, "score": s, "heading_rad": hd},
            u + v + w + h + s + (0.0 if hd is None else hd))


def encode_detections(d: Detections, period: int | None = None) -> JsonDict:
    """One frame's candidates; with ``period`` first when given (the detections topic's
    message, the same keys in the same order as ``{"period": k, **encode_detections(d)}``)."""
    t = float(d.t_s)
    total = t
    cands = []
    for c in d.candidates:
        m, s = _candidate(c)
        cands.append(m)
        total += s
    msg: JsonDict = {"t_s": t, "frame_id": int(d.frame_id), "candidates": cands}
    if period is not None:
        msg = {"period": period, **msg}
    return msg if isfinite(total) else json_safe(msg)


def decode_detections(d: Any, where: str = "detections") -> Detections:
    cands = []
    for i, c in enumerate(_get(d, "candidates", where)):
        w = f"{where}.candidates[{i}]"
        h = _get(c, "heading_rad", w)
        cands.append(Candidate(
            u_px=to_float(_get(c, "u_px", w), f"{w}.u_px"),
            v_px=to_float(_get(c, "v_px", w), f"{w}.v_px"),
            width_px=to_float(_get(c, "width_px", w), f"{w}.width_px"),
            height_px=to_float(_get(c, "height_px", w), f"{w}.height_px"),
            score=to_float(_get(c, "score", w), f"{w}.score"),
            heading_rad=None if h is None else to_float(h, f"{w}.heading_rad"),
        ))
    return Detections(t_s=to_float(_get(d, "t_s", where), f"{where}.t_s"),
                      frame_id=int(_get(d, "frame_id", where)), candidates=tuple(cands))


def encode_inputs(period: int, inp: PipelineInputs) -> JsonDict:
    t = float(inp.t_s)
    d = {
        "period": period,
        "t_s": t,
        "vehicle": None if inp.vehicle is None else encode_vehicle(inp.vehicle),
        "detections": [encode_detections(x) for x in inp.detections],
        "commands": [c.value for c in inp.commands],
        "contact": bool(inp.contact),
        "link_ok": bool(inp.link_ok),
        "camera_ok": bool(inp.camera_ok),
    }
    return d if isfinite(t) else json_safe(d)  # the parts made themselves safe


def decode_inputs(d: Any, where: str = "inputs") -> PipelineInputs:
    veh = _get(d, "vehicle", where)
    try:
        commands = tuple(Command(c) for c in _get(d, "commands", where))
    except ValueError as e:
        raise RecordFormatError(f"{where}.commands: {e}") from e
    return PipelineInputs(
        t_s=to_float(_get(d, "t_s", where), f"{where}.t_s"),
        vehicle=None if veh is None else decode_vehicle(veh, f"{where}.vehicle"),
        detections=tuple(decode_detections(x, f"{where}.detections[{i}]")
                         for i, x in enumerate(_get(d, "detections", where))),
        commands=commands,
        contact=bool(_get(d, "contact", where)),
        link_ok=bool(_get(d, "link_ok", where)),
        camera_ok=bool(_get(d, "camera_ok", where)),
    )


# --- the outputs ------------------------------------------------------------------------------


def encode_target(e: TargetEstimate) -> JsonDict:
    pos, vel, cov = floats(e.pos_ned_m), floats(e.vel_ned_mps), floats(e.covariance)
    t, hd, sp, tr = float(e.t_s), float(e.heading_rad), float(e.speed_mps), float(e.turn_rate_radps)
    age, since, conf = float(e.age_s), float(e.since_update_s), float(e.confidence)
    d = {"t_s": t, "pos_ned_m": pos, "vel_ned_mps": vel, "heading_rad": hd, "speed_mps": sp,
         "turn_rate_radps": tr, "covariance": cov, "state_names": list(e.state_names),
         "track_id": int(e.track_id), "age_s": age, "since_update_s": since,
         "confidence": conf, "confirmed": bool(e.confirmed)}
    try:
        ok = isfinite(t + hd + sp + tr + age + since + conf + sum(pos) + sum(vel)
                      + sum(map(sum, cov)))
    except TypeError:  # not vectors and a matrix: the general walk decides
        ok = False
    return d if ok else json_safe(d)


def encode_estimate(period: int, t_s: float, est: TargetEstimate | None,
                    bank: BankOutput | None) -> JsonDict:
    """The estimate the supervisor used (predicted to ``t_s``) and the bank's summary."""
    t = float(t_s)
    conf = 0.0 if bank is None else float(bank.confidence)
    d = {
        "period": period, "t_s": t,
        "estimate": None if est is None else encode_target(est),
        "bank": None if bank is None else {
            "confidence": conf, "confident": bool(bank.confident),
            "primary_updated": bool(bank.primary_updated), "tracks": len(bank.tracks),
            "rejections": bank.rejections.as_dict(),
        },
    }
    return d if isfinite(t + conf) else json_safe(d)


def encode_plan(period: int, p: PlannerOutput) -> JsonDict:
    """A planner output; the plan's arrays only when a solve was made this period."""
    t, t0, accel = float(p.t_s), float(p.plan_t0_s), floats(p.accel_cmd_ned_mps2)
    st = p.solve
    total = t + t0
    solve = None
    if st is not None:
        solve_s, cost = float(st.solve_time_s), float(st.cost)
        total += solve_s + cost
        solve = {"status": st.status.value, "iterations": int(st.iterations),
                 "solve_time_s": solve_s, "cost": cost, "path": st.path, "message": st.message}
    plan = None
    try:
        total += sum(accel)
        if p.plan is not None and st is not None:
            times, states, controls = (floats(p.plan.times_s), floats(p.plan.states),
                                       floats(p.plan.controls))
            plan = {"times_s": times, "states": states, "controls": controls}
            total += sum(times) + sum(map(sum, states)) + sum(map(sum, controls))
        ok = isfinite(total)
    except TypeError:  # other shapes than vectors and matrices: the general walk decides
        ok = False
    d = {"period": period, "t_s": t, "status": p.status.value, "latched": bool(p.latched),
         "plan_t0_s": t0, "accel_cmd_ned_mps2": accel, "solve": solve, "plan": plan}
    return d if ok else json_safe(d)


def encode_supervisor(period: int, o: SupervisorOutput) -> JsonDict:
    """The supervisor's decision of one period: state, setpoint, events and command results."""
    sp = o.setpoint
    t = float(o.t_s)
    total = t
    setpoint = None
    try:
        if sp is not None:
            st, yaw, acc = float(sp.t_s), float(sp.yaw_rad), floats(sp.accel_ned_mps2)
            pos = None if sp.pos_ned_m is None else floats(sp.pos_ned_m)
            vel = None if sp.vel_ned_mps is None else floats(sp.vel_ned_mps)
            setpoint = {"t_s": st, "kind": sp.kind.value, "accel_ned_mps2": acc, "yaw_rad": yaw,
                        "pos_ned_m": pos, "vel_ned_mps": vel}
            total += st + yaw + sum(acc) + (0.0 if pos is None else sum(pos)) + (
                0.0 if vel is None else sum(vel))
        results = []
        for c in o.command_results:
            ct = float(c.t_s)
            total += ct
            results.append({"t_s": ct, "command": c.command.value, "accepted": bool(c.accepted),
                            "refusal": None if c.refusal is None else c.refusal.value,
                            "pending": bool(c.pending)})
        ok = isfinite(total)
    except TypeError:  # other shapes than vectors: the general walk decides
        ok = False
    d = {
        "period": period, "t_s": t, "state": o.state.value,
        "phase": None if o.phase is None else o.phase.value,
        "setpoint": setpoint,
        "flags": sorted(f.value for f in o.setpoint_flags),
        "motors_armed": bool(o.motors_armed), "run_planner": bool(o.run_planner),
        "land_pending": bool(o.land_pending),
        "events": [e.value for e in o.events],
        "command_results": results,
    }
    return d if ok else json_safe(d)


def encode_transition(period: int, tr: Transition) -> JsonDict:
    return {"period": period, "t_s": num(tr.t_s), "from": tr.from_state.value,
            "to": tr.to_state.value, "reason": tr.reason.value}


def encode_telemetry(period: int, inp: PipelineInputs, o: SupervisorOutput) -> JsonDict:
    """The vehicle as reported, in the units a person reads (Foxglove plots)."""
    v = inp.vehicle
    t = float(inp.t_s)
    if v is None:
        pos = vel = None
        roll = pitch = yaw = math.nan
    else:  # the state's rotation is cached (the same numbers as quat_to_euler's)
        roll, pitch, yaw = rot_to_euler(v.R_world_body)
        pos, vel = floats(v.pos_ned_m), floats(v.vel_ned_mps)
    d = {
        "period": period, "t_s": t, "state": o.state.value,
        "pos_ned_m": pos, "vel_ned_mps": vel,
        "roll_rad": roll, "pitch_rad": pitch, "yaw_rad": yaw,
        "armed": None if v is None else bool(v.armed), "landed": None if v is None else bool(v.landed),
        "link_ok": bool(inp.link_ok), "camera_ok": bool(inp.camera_ok), "contact": bool(inp.contact),
    }
    ok = isfinite(t + roll + pitch + yaw) and v is not None and v.is_finite()
    return d if ok else json_safe(d)


# --- JSON Schemas (what Foxglove shows for each channel) ---------------------------------------

NUM: JsonDict = {"anyOf": [{"type": "number"}, {"enum": ["nan", "inf", "-inf"]}]}
VEC: JsonDict = {"type": "array", "items": NUM}
MAT: JsonDict = {"type": "array", "items": VEC}


def _opt(s: JsonDict) -> JsonDict:
    return {"anyOf": [s, {"type": "null"}]}


def _obj(title: str | None = None, **props: JsonDict) -> JsonDict:
    s: JsonDict = {"type": "object", "properties": props, "required": sorted(props)}
    if title:
        s["title"] = title
    return s


_INT: JsonDict = {"type": "integer"}
_STR: JsonDict = {"type": "string"}
_BOOL: JsonDict = {"type": "boolean"}
_VEHICLE = _obj(t_s=NUM, pos_ned_m=VEC, vel_ned_mps=VEC, q_world_body=VEC, omega_body_radps=VEC,
                armed=_BOOL, landed=_BOOL)
_DETECTIONS = _obj(t_s=NUM, frame_id=_INT, candidates={"type": "array", "items": _obj(
    u_px=NUM, v_px=NUM, width_px=NUM, height_px=NUM, score=NUM, heading_rad=_opt(NUM))})

SCHEMAS: dict[str, JsonDict] = {
    "companion.PipelineInputs": _obj(
        "everything the cores read in one period", period=_INT, t_s=NUM, vehicle=_opt(_VEHICLE),
        detections={"type": "array", "items": _DETECTIONS},
        commands={"type": "array", "items": _STR}, contact=_BOOL, link_ok=_BOOL, camera_ok=_BOOL),
    "companion.Detections": _obj("pad candidates of one frame", period=_INT, **_DETECTIONS["properties"]),
    "companion.Estimate": _obj(
        "the tracked pad", period=_INT, t_s=NUM,
        estimate=_opt(_obj(t_s=NUM, pos_ned_m=VEC, vel_ned_mps=VEC, heading_rad=NUM, speed_mps=NUM,
                           turn_rate_radps=NUM, covariance=MAT,
                           state_names={"type": "array", "items": _STR}, track_id=_INT,
                           age_s=NUM, since_update_s=NUM, confidence=NUM, confirmed=_BOOL)),
        bank=_opt(_obj(confidence=NUM, confident=_BOOL, primary_updated=_BOOL, tracks=_INT,
                       rejections={"type": "object"}))),
    "companion.Plan": _obj(
        "a receding-horizon planner output", period=_INT, t_s=NUM, status=_STR, latched=_BOOL,
        plan_t0_s=NUM, accel_cmd_ned_mps2=VEC, solve=_opt({"type": "object"}),
        plan=_opt(_obj(times_s=VEC, states=MAT, controls=MAT))),
    "companion.Setpoint": _obj(
        "the supervisor's decision", period=_INT, t_s=NUM, state=_STR, phase=_opt(_STR),
        setpoint=_opt(_obj(t_s=NUM, kind=_STR, accel_ned_mps2=VEC, yaw_rad=NUM,
                           pos_ned_m=_opt(VEC), vel_ned_mps=_opt(VEC))),
        flags={"type": "array", "items": _STR}, motors_armed=_BOOL, run_planner=_BOOL,
        land_pending=_BOOL, events={"type": "array", "items": _STR},
        command_results={"type": "array", "items": {"type": "object"}}),
    "companion.Telemetry": _obj(
        "the vehicle as reported", period=_INT, t_s=NUM, state=_STR, pos_ned_m=_opt(VEC),
        vel_ned_mps=_opt(VEC), roll_rad=NUM, pitch_rad=NUM, yaw_rad=NUM, armed=_opt(_BOOL),
        landed=_opt(_BOOL), link_ok=_BOOL, camera_ok=_BOOL, contact=_BOOL),
    "companion.Transition": _obj(
        "a supervisor state change", period=_INT, t_s=NUM, **{"from": _STR}, to=_STR, reason=_STR),
    "companion.Truth": _obj(
        "the simulator's true vehicle and pad", period=_INT, t_s=NUM,
        vehicle=_obj(pos_ned_m=VEC, vel_ned_mps=VEC, q_world_body=VEC),
        pad=_obj(pos_ned_m=VEC, vel_ned_mps=VEC, yaw_rad=NUM)),
}
