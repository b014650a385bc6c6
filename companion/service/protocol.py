"""The control socket's protocol: one JSON object per line, each way, validated by pydantic.

A client sends a :class:`Request` (``{"id": 7, "command": "land"}``) and gets exactly one reply
carrying the same ``id``: :class:`Accepted`, :class:`Refused` (with a typed ``reason``) or, for
``status``, :class:`StatusReply`. A line longer than :data:`MAX_LINE_BYTES` (newline included),
not UTF-8, not JSON, or not a valid request is answered with a :class:`Refused` whose ``id`` is
None when it could not be read. Every model forbids unknown keys and non-finite numbers.

The command names are those of :class:`companion.mission.events.Command` plus ``status``;
refusals are either the supervisor's (:class:`~companion.mission.events.Refusal`) or the
service's own (:class:`ServiceRefusal`: the line, the client or the service's plumbing).
"""

from __future__ import annotations

import json
from enum import Enum
from typing import Annotated, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StrictInt,
    StrictStr,
    TypeAdapter,
    ValidationError,
    field_validator,
)

from companion.mission.events import Command, Reason, Refusal, State, TrackingPhase

PROTOCOL_VERSION = 1
MAX_LINE_BYTES = 4096  # one line, newline included, either way
MAX_TRANSITIONS = 10  # in a status reply, newest last


class RequestCommand(Enum):
    ARM = Command.ARM.value
    TAKEOFF = Command.TAKEOFF.value
    TRACK = Command.TRACK.value
    LAND = Command.LAND.value
    ABORT = Command.ABORT.value
    STATUS = "status"

    def supervisor_command(self) -> Command | None:
        """The supervisor's command, or None for ``status``."""
        return None if self is RequestCommand.STATUS else Command(self.value)


class ServiceRefusal(Enum):
    """Why the service itself refused a line (the supervisor never saw it)."""

    MALFORMED = "malformed"  # not UTF-8, not JSON, or not a valid request
    OVERSIZED = "oversized"  # longer than MAX_LINE_BYTES: the client is dropped
    RATE_LIMITED = "rate_limited"  # too many lines too fast (abort is never rate-limited)
    BUSY = "busy"  # too many commands waiting for the supervisor, or too many clients
    NOT_PERMITTED = "not_permitted"  # the peer's uid/gid is not allowed: the client is dropped
    NO_ANSWER = "no_answer"  # the runner did not answer in time; the command was withdrawn
    UNAVAILABLE = "unavailable"  # the runner is not taking commands (starting or stopping)


class _Message(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


# an integer a JSON number holds exactly (not a bool, not 1.0), or a short string
RequestId = Annotated[StrictInt, Field(ge=0, le=2**53)] | Annotated[
    StrictStr, Field(min_length=1, max_length=64)]


class Request(_Message):
    id: RequestId
    command: RequestCommand
    version: Literal[1] = 1  # PROTOCOL_VERSION


class Accepted(_Message):
    """The command was taken. ``pending``: a land that waits for a confident track.
    ``state``: the supervisor's state as last published after the command."""

    type: Literal["accepted"] = "accepted"
    id: RequestId
    command: RequestCommand
    pending: bool = False
    state: State | None = None


class Refused(_Message):
    """Refused with no side effect (``reason``: the supervisor's or the service's)."""

    type: Literal["refused"] = "refused"
    id: RequestId | None = None
    command: RequestCommand | None = None
    reason: Refusal | ServiceRefusal
    detail: str = Field(default="", max_length=512)


class TransitionInfo(_Message):
    t_s: float
    from_state: State
    to_state: State
    reason: Reason


HEALTH_DETAIL_CHARS = 100  # the largest status still fits in one line


class Health(_Message):
    """An adapter's health; a longer ``detail`` is cut (a runner must not fail on a message)."""

    ok: bool
    detail: str = Field(default="", max_length=HEALTH_DETAIL_CHARS)

    @field_validator("detail", mode="before")
    @classmethod
    def _cut(cls, v: object) -> object:
        return v[:HEALTH_DETAIL_CHARS] if isinstance(v, str) else v


class ServiceStatus(_Message):
    """What the runner publishes for ``status`` (times on the service's monotonic clock)."""

    t_s: float
    state: State
    phase: TrackingPhase | None = None
    land_pending: bool = False
    track_confidence: float | None = Field(default=None, ge=0.0, le=1.0)
    vehicle_pos_ned_m: tuple[float, float, float] | None = None
    vehicle_vel_ned_mps: tuple[float, float, float] | None = None
    armed: bool | None = None
    link: Health
    camera: Health
    last_transitions: tuple[TransitionInfo, ...] = Field(default=(), max_length=MAX_TRANSITIONS)


class StatusReply(_Message):
    type: Literal["status"] = "status"
    id: RequestId
    status: ServiceStatus


Reply = Annotated[Accepted | Refused | StatusReply, Field(discriminator="type")]
_REPLY: TypeAdapter[Accepted | Refused | StatusReply] = TypeAdapter(Reply)


class ProtocolError(ValueError):
    """A line that is not a valid message; ``reason`` says which way, ``id`` if it was readable."""

    def __init__(self, reason: ServiceRefusal, detail: str, request_id: int | str | None = None):
        super().__init__(detail)
        self.reason = reason
        self.detail = detail
        self.request_id = request_id

    def reply(self) -> Refused:
        return Refused(id=self.request_id, reason=self.reason, detail=self.detail[:512])


def encode(message: BaseModel) -> bytes:
    """One JSON line (compact, ``\\n``-terminated). Raises ValueError if it would be oversized."""
    line = message.model_dump_json().encode("utf-8") + b"\n"
    if len(line) > MAX_LINE_BYTES:
        raise ValueError(f"{type(message).__name__} encodes to {len(line)} bytes > {MAX_LINE_BYTES}")
    return line


def _load_json(line: bytes) -> object:
    if len(line) > MAX_LINE_BYTES:
        raise ProtocolError(ServiceRefusal.OVERSIZED,
                            f"line of {len(line)} bytes exceeds {MAX_LINE_BYTES} bytes")
    try:
        return json.loads(line.decode("utf-8"))
    except UnicodeDecodeError as e:
        raise ProtocolError(ServiceRefusal.MALFORMED, f"not UTF-8: {e.reason}") from e
    except json.JSONDecodeError as e:
        raise ProtocolError(ServiceRefusal.MALFORMED, f"not JSON: {e.msg} at column {e.colno}") from e


def _errors(e: ValidationError) -> str:
    return "; ".join(
        f"{'.'.join(str(p) for p in err['loc']) or '(top level)'}: "
        f"{'unknown key' if err['type'] == 'extra_forbidden' else err['msg']}"
        for err in e.errors()[:5]
    )


def parse_request(line: bytes) -> Request:
    """A request from one line. Raises :class:`ProtocolError`."""
    data = _load_json(line)
    try:
        return Request.model_validate(data)
    except ValidationError as e:
        rid = data.get("id") if isinstance(data, dict) else None
        ok_id = (isinstance(rid, int) and not isinstance(rid, bool) and 0 <= rid <= 2**53) or (
            isinstance(rid, str) and 0 < len(rid) <= 64)
        raise ProtocolError(ServiceRefusal.MALFORMED, _errors(e),
                            rid if ok_id else None) from e


def parse_reply(line: bytes) -> Accepted | Refused | StatusReply:
    """A reply from one line. Raises :class:`ProtocolError`."""
    data = _load_json(line)
    try:
        return _REPLY.validate_python(data)
    except ValidationError as e:
        raise ProtocolError(ServiceRefusal.MALFORMED, _errors(e)) from e
