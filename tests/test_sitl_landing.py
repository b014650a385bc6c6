"""Issue 7's "Show": real-time landings through the mock autopilot, the live runner of
``companion run`` and the operator's control socket, one per adapter (PX4/MAVSDK,
ArduPilot/pymavlink). Each flies for about 15 s of wall time."""

from __future__ import annotations

import asyncio
import fcntl
import tempfile
from pathlib import Path

import pytest

from companion.mission.events import State
from companion.service.sitl_flight import fly
from companion.sim.contact import ContactOutcome
from companion.sim.mock_autopilot import Flavour

EVERY_STATE = [State.IDLE, State.ARMED, State.TAKEOFF, State.HOVER, State.TRACKING,
               State.APPROACH, State.FINAL, State.TOUCHDOWN, State.LANDED]


@pytest.mark.slow
@pytest.mark.sitl
@pytest.mark.parametrize("flavour", [Flavour.PX4, Flavour.ARDUPILOT])
def test_a_real_time_landing_on_the_moving_platform(flavour: Flavour) -> None:
    # one real-time flight at a time on this machine, across pytest-xdist workers: a flight
    # (mock world + renderer + MJPEG + detector + adapter) needs about 1.5 of the 2 cores
    with (Path(tempfile.gettempdir()) / "companion-sitl-flight.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        flight = asyncio.run(fly(flavour, timeout_s=100.0))
    print("\n".join(flight.summary()))
    assert [r.command for r in flight.replies] == ["arm", "takeoff", "track", "land"]
    assert all(r.accepted for r in flight.replies), flight.replies
    assert flight.outcome is ContactOutcome.LANDED, flight.touchdown_reason
    assert flight.pad_offset_m is not None
    assert flight.pad_offset_m <= flight.profile.safety.touchdown_max_offset_m
    assert flight.violations == []
    # the supervisor went through every state of a landing, and `status` reported each
    assert flight.states_stepped == EVERY_STATE
    assert flight.states_reported == EVERY_STATE
    assert flight.runner_rc == 0
    stats = flight.stats
    assert stats is not None and stats.offboard_starts == 1 and stats.action_errors == 0
    # the setpoints streamed at the position-loop rate (100 Hz), not bunched
    period_s = 1.0 / flight.profile.control.position_rate_hz
    assert abs(stats.send_interval_p50_s - period_s) < 0.2 * period_s
    assert stats.latency_p50_s is not None and stats.latency_p50_s < 0.1
