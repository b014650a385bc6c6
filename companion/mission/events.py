"""The landing supervisor's vocabulary and its two tables (docs/supervisor.md).

States, operator commands, events (categorised from the inputs), the reasons every transition
carries and the reasons a command is refused. :data:`EVENT_TRANSITIONS` and
:func:`command_decision` are the whole state machine; ``supervisor.py`` only detects events,
applies these tables and produces setpoints. Both tables are walked exhaustively by
``tests/test_mission_supervisor.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class State(Enum):
    IDLE = "idle"
    ARMED = "armed"
    TAKEOFF = "takeoff"
    HOVER = "hover"
    TRACKING = "tracking"  # search, then chase at the station until the track is confident
    APPROACH = "approach"  # receding-horizon DDP
    FINAL = "final"  # the latched plan, flown on the tracker's prediction
    TOUCHDOWN = "touchdown"  # contact: motors cut
    LANDED = "landed"
    ABORTING = "aborting"  # brake and climb by safety.abort_climb_m
    ABORT_HOLD = "abort_hold"


AIRBORNE = frozenset(
    {State.TAKEOFF, State.HOVER, State.TRACKING, State.APPROACH, State.FINAL,
     State.ABORTING, State.ABORT_HOLD}
)
MISSION_AIRBORNE = AIRBORNE - {State.ABORTING, State.ABORT_HOLD}  # states an abort leaves
TRACKED = frozenset({State.TRACKING, State.APPROACH, State.FINAL})  # states that follow a pad


class TrackingPhase(Enum):
    SEARCH = "search"  # no track yet: hold the hover station
    CHASE = "chase"  # a track: fly the station beside the pad


class Command(Enum):
    ARM = "arm"
    TAKEOFF = "takeoff"
    TRACK = "track"
    LAND = "land"
    ABORT = "abort"


class Event(Enum):
    """Categorised from the inputs by ``Supervisor``; listed in priority order (first wins)."""

    CONTACT = "contact"
    TELEMETRY_INVALID = "telemetry_invalid"  # no vehicle state, or a non-finite one
    LINK_LOST = "link_lost"
    NO_PAD_BELOW = "no_pad_below"  # the vehicle would descend with no platform under it
    PLATFORM_OUT_OF_ENVELOPE = "platform_out_of_envelope"
    TRACK_LOST = "track_lost"
    TRACK_UNCERTAIN = "track_uncertain"
    PLAN_FAILED = "plan_failed"
    CAMERA_LOST = "camera_lost"
    PLAN_LATCHED = "plan_latched"
    TRACK_CONFIDENT = "track_confident"
    TAKEOFF_REACHED = "takeoff_reached"
    ABORT_CLIMB_DONE = "abort_climb_done"
    TOUCHDOWN_SETTLED = "touchdown_settled"


EVENT_PRIORITY: tuple[Event, ...] = tuple(Event)


class Reason(Enum):
    """Why a transition happened: an operator command or an event."""

    OPERATOR_ARM = "operator_arm"
    OPERATOR_TAKEOFF = "operator_takeoff"
    OPERATOR_TRACK = "operator_track"
    OPERATOR_LAND = "operator_land"
    OPERATOR_CANCEL_LANDING = "operator_cancel_landing"  # track during the approach
    OPERATOR_ABORT = "operator_abort"
    CONTACT = "contact"
    TELEMETRY_INVALID = "telemetry_invalid"
    LINK_LOST = "link_lost"
    NO_PAD_BELOW = "no_pad_below"
    PLATFORM_OUT_OF_ENVELOPE = "platform_out_of_envelope"
    TRACK_LOST = "track_lost"
    TRACK_UNCERTAIN = "track_uncertain"
    PLAN_FAILED = "plan_failed"
    CAMERA_LOST = "camera_lost"
    PLAN_LATCHED = "plan_latched"
    TRACK_CONFIDENT = "track_confident"  # with a land command pending
    TAKEOFF_REACHED = "takeoff_reached"
    ABORT_CLIMB_DONE = "abort_climb_done"
    TOUCHDOWN_SETTLED = "touchdown_settled"

    @staticmethod
    def of(event: Event) -> Reason:
        return Reason[event.name]


class Refusal(Enum):
    """Why a command was refused (and nothing changed)."""

    NOT_ARMED = "not_armed"
    ALREADY_ARMED = "already_armed"
    NOT_AIRBORNE = "not_airborne"
    ALREADY_AIRBORNE = "already_airborne"
    TAKEOFF_NOT_FINISHED = "takeoff_not_finished"
    ABORT_NOT_FINISHED = "abort_not_finished"
    NOT_TRACKING = "not_tracking"
    ALREADY_DOING_IT = "already_doing_it"
    LANDING_COMMITTED = "landing_committed"  # final: the latched plan is flown to the end
    MOTORS_CUT = "motors_cut"
    LINK_DOWN = "link_down"
    CAMERA_DOWN = "camera_down"
    TELEMETRY_INVALID = "telemetry_invalid"


# --- the event table -------------------------------------------------------------------------


def _rows(states: frozenset[State] | set[State], event: Event, to: State) -> dict[
    tuple[State, Event], State
]:
    return {(s, event): to for s in states}


EVENT_TRANSITIONS: dict[tuple[State, Event], State] = {
    (State.TAKEOFF, Event.TAKEOFF_REACHED): State.HOVER,
    (State.TRACKING, Event.TRACK_CONFIDENT): State.APPROACH,  # guarded: a land command pending
    (State.APPROACH, Event.PLAN_LATCHED): State.FINAL,
    (State.APPROACH, Event.CONTACT): State.TOUCHDOWN,
    (State.FINAL, Event.CONTACT): State.TOUCHDOWN,
    (State.ABORTING, Event.ABORT_CLIMB_DONE): State.ABORT_HOLD,
    (State.TOUCHDOWN, Event.TOUCHDOWN_SETTLED): State.LANDED,
    (State.ARMED, Event.LINK_LOST): State.IDLE,
    (State.ARMED, Event.TELEMETRY_INVALID): State.IDLE,
    **_rows(MISSION_AIRBORNE, Event.LINK_LOST, State.ABORTING),
    **_rows(MISSION_AIRBORNE, Event.TELEMETRY_INVALID, State.ABORTING),
    **_rows(TRACKED, Event.TRACK_LOST, State.ABORTING),
    **_rows(TRACKED, Event.TRACK_UNCERTAIN, State.ABORTING),
    **_rows(TRACKED, Event.PLATFORM_OUT_OF_ENVELOPE, State.ABORTING),
    **_rows({State.APPROACH, State.FINAL}, Event.NO_PAD_BELOW, State.ABORTING),
    **_rows({State.APPROACH, State.FINAL}, Event.PLAN_FAILED, State.ABORTING),
    # final flies the latched plan on the tracker's prediction: a dead camera does not stop it
    **_rows({State.TRACKING, State.APPROACH}, Event.CAMERA_LOST, State.ABORTING),
}

GUARDED_BY_LAND_PENDING = frozenset({(State.TRACKING, Event.TRACK_CONFIDENT)})


def event_transition(state: State, event: Event, land_pending: bool) -> State | None:
    """The state ``event`` leads to from ``state``, or None when the event changes nothing."""
    if (state, event) in GUARDED_BY_LAND_PENDING and not land_pending:
        return None
    return EVENT_TRANSITIONS.get((state, event))


# --- the command table -----------------------------------------------------------------------


@dataclass(frozen=True)
class Conditions:
    """What the command preconditions look at."""

    link_ok: bool = True
    camera_ok: bool = True
    telemetry_ok: bool = True
    track_confident: bool = False
    land_pending: bool = False


@dataclass(frozen=True)
class CommandDecision:
    """Accepted (``to`` is the next state, or None for no change; ``pending`` for a land that
    waits for a confident track) or refused (``refusal``; nothing changes)."""

    accepted: bool
    to: State | None = None
    reason: Reason | None = None
    refusal: Refusal | None = None
    pending: bool = False


def _refuse(refusal: Refusal) -> CommandDecision:
    return CommandDecision(False, refusal=refusal)


def _go(to: State, reason: Reason) -> CommandDecision:
    return CommandDecision(True, to=to, reason=reason)


_ALREADY_UP = {State.TAKEOFF, State.HOVER, State.TRACKING, State.APPROACH, State.FINAL,
               State.ABORTING, State.ABORT_HOLD}


def _unhealthy(c: Conditions) -> CommandDecision | None:
    """The refusal of a command that needs the link and valid telemetry, or None."""
    if not c.link_ok:
        return _refuse(Refusal.LINK_DOWN)
    if not c.telemetry_ok:
        return _refuse(Refusal.TELEMETRY_INVALID)
    return None


def command_decision(state: State, command: Command, c: Conditions) -> CommandDecision:
    """What ``command`` does in ``state`` (the command table of docs/supervisor.md)."""
    if command is Command.ABORT:
        if state in MISSION_AIRBORNE:
            return _go(State.ABORTING, Reason.OPERATOR_ABORT)
        if state is State.ARMED:
            return _go(State.IDLE, Reason.OPERATOR_ABORT)  # disarm on the ground
        # always accepted and idempotent: already aborting, or on the ground (idle, touchdown,
        # landed) where the motors are off or being cut: nothing to change
        return CommandDecision(True)

    if command is Command.ARM:
        if state in (State.IDLE, State.LANDED):
            return _unhealthy(c) or _go(State.ARMED, Reason.OPERATOR_ARM)
        if state is State.TOUCHDOWN:
            return _refuse(Refusal.MOTORS_CUT)
        return _refuse(Refusal.ALREADY_ARMED)

    if command is Command.TAKEOFF:
        if state is State.ARMED:
            return _unhealthy(c) or _go(State.TAKEOFF, Reason.OPERATOR_TAKEOFF)
        if state in _ALREADY_UP:
            return _refuse(Refusal.ALREADY_AIRBORNE)
        if state is State.TOUCHDOWN:
            return _refuse(Refusal.MOTORS_CUT)
        return _refuse(Refusal.NOT_ARMED)  # idle, landed

    if command is Command.TRACK:
        if state in (State.HOVER, State.ABORT_HOLD):
            if not c.link_ok:
                return _refuse(Refusal.LINK_DOWN)
            if not c.camera_ok:
                return _refuse(Refusal.CAMERA_DOWN)
            return _go(State.TRACKING, Reason.OPERATOR_TRACK)
        if state is State.APPROACH:
            return _go(State.TRACKING, Reason.OPERATOR_CANCEL_LANDING)
        if state is State.TRACKING:
            return _refuse(Refusal.ALREADY_DOING_IT)
        if state is State.FINAL:
            return _refuse(Refusal.LANDING_COMMITTED)
        if state is State.TAKEOFF:
            return _refuse(Refusal.TAKEOFF_NOT_FINISHED)
        if state is State.ABORTING:
            return _refuse(Refusal.ABORT_NOT_FINISHED)
        return _refuse(Refusal.NOT_AIRBORNE)  # idle, armed, touchdown, landed

    # Command.LAND
    if state is State.TRACKING:
        if c.land_pending:
            return _refuse(Refusal.ALREADY_DOING_IT)
        if not c.link_ok:
            return _refuse(Refusal.LINK_DOWN)
        if not c.camera_ok:
            return _refuse(Refusal.CAMERA_DOWN)
        if c.track_confident:
            return _go(State.APPROACH, Reason.OPERATOR_LAND)
        return CommandDecision(True, pending=True)  # approach starts once the track is confident
    if state in (State.APPROACH, State.FINAL, State.TOUCHDOWN):
        return _refuse(Refusal.ALREADY_DOING_IT)
    if state in (State.HOVER, State.ABORT_HOLD, State.ABORTING, State.TAKEOFF):
        return _refuse(Refusal.NOT_TRACKING)
    return _refuse(Refusal.NOT_AIRBORNE)  # idle, armed, landed
